"""Pictures of one per-run summary of a sweep (matplotlib, headless): a contour map over two
grid axes, or the summary against one swept name with its histogram."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .errors import UsageError


def grid_of(ds, z: str, x: str | None = None, y: str | None = None):
    """(x values, y values, Z[y, x]) of the per-run variable `z` over two swept names."""
    if z not in ds.data_vars or ds[z].dims != ("run",):
        per_run = [k for k, v in ds.data_vars.items() if v.dims == ("run",)]
        raise UsageError(f"'{z}' is not a per-run variable of this sweep (have: {', '.join(per_run)})")
    axes = [a for a in str(ds.attrs.get("grid_axes", "")).split() if a]
    swept = [a for a in str(ds.attrs.get("swept", "")).split() if a]
    x = x or (axes[0] if axes else None)
    y = y or next((a for a in axes if a != x), None)
    for name, what in ((x, "--x"), (y, "--y")):
        if name is None or name not in ds.coords:
            raise UsageError(f"{what}: name a swept coordinate (swept: {', '.join(swept) or 'none'})")
    xs, ys = np.unique(ds[x].values), np.unique(ds[y].values)
    Z = np.full((len(ys), len(xs)), np.nan)
    ix, iy = np.searchsorted(xs, ds[x].values), np.searchsorted(ys, ds[y].values)
    if len(xs) * len(ys) != ds.sizes["run"] and len(axes) == 2:
        raise UsageError("the runs do not form one grid over these two names")
    Z[iy, ix] = ds[z].values
    return x, y, xs, ys, Z


def _open(results):
    try:
        import matplotlib
        import xarray as xr
    except ImportError:
        raise UsageError("bgc sweep-map needs matplotlib and xarray: pip install 'bgc[plot,sweep]'") from None
    matplotlib.use("Agg")
    results = Path(results)
    if not results.is_file():
        raise UsageError(f"no such file: {results}")
    with xr.open_dataset(results, engine="h5netcdf") as ds:
        return ds.load()


def _numeric_swept(ds) -> list[str]:
    swept = [a for a in str(ds.attrs.get("swept", "")).split() if a]
    return [a for a in swept if a in ds.coords and ds[a].dtype.kind == "f"]


def sweep_picture(results, z: str, output, x: str | None = None, y: str | None = None) -> Path:
    """A contour map for a grid of two or more axes (or when --y is given), else the
    summary against one swept name with its histogram (Monte Carlo, lists, tables)."""
    ds = _open(results)
    axes = [a for a in str(ds.attrs.get("grid_axes", "")).split() if a]
    if y is not None or len(axes) >= 2:
        return contour_map(ds, z, output, x, y)
    return scatter_histogram(ds, z, output, x)


def scatter_histogram(ds, z: str, output, x: str | None = None) -> Path:
    """Left: the per-run summary `z` against the swept name `x` (default: the first numeric
    one); right: the histogram of `z` over the successful runs. Failed runs: red crosses."""
    import matplotlib.pyplot as plt
    if z not in ds.data_vars or ds[z].dims != ("run",):
        per_run = [k for k, v in ds.data_vars.items() if v.dims == ("run",)]
        raise UsageError(f"'{z}' is not a per-run variable of this sweep (have: {', '.join(per_run)})")
    numeric = _numeric_swept(ds)
    x = x or (numeric[0] if numeric else None)
    if x is None or x not in ds.coords:
        raise UsageError(f"--x: name a swept coordinate (swept: {', '.join(numeric) or 'none'})")
    xs, zs = ds[x].values.astype(float), ds[z].values.astype(float)
    ok = np.isfinite(zs) & (ds["success"].values == 1 if "success" in ds else True)

    def label(name):
        u = ds[name].attrs.get("units", "")
        return f"{ds[name].attrs.get('long_name', name)} [{u}]" if u and u != "1" else ds[name].attrs.get("long_name", name)

    fig, (ax, hx) = plt.subplots(1, 2, figsize=(9.6, 4.2), layout="constrained",
                                 gridspec_kw={"width_ratios": [3, 2]})
    ax.plot(xs[ok], zs[ok], "o", markersize=4, color="C0", label=f"{int(ok.sum())} runs")
    if (~ok).any():
        ax.plot(xs[~ok], np.zeros((~ok).sum()), "x", color="red", label=f"{int((~ok).sum())} failed")
    ax.set_xlabel(label(x))
    ax.set_ylabel(label(z))
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    if ok.any():
        hx.hist(zs[ok], bins=max(5, min(30, int(np.sqrt(ok.sum())) + 2)), color="C0", edgecolor="white")
    hx.set_xlabel(label(z))
    hx.set_ylabel("runs")
    fig.suptitle(f"{z}: {ds.attrs.get('sweep', '')} ({ds.attrs.get('model', '')}, {ds.attrs.get('design', '')})")
    return _save(fig, output)


def _save(fig, output) -> Path:
    import matplotlib.pyplot as plt
    out = Path(output)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def contour_map(results, z: str, output, x: str | None = None, y: str | None = None) -> Path:
    """`results`: a sweep file's path or its dataset."""
    ds = results if hasattr(results, "data_vars") else _open(results)
    import matplotlib.pyplot as plt
    x, y, xs, ys, Z = grid_of(ds, z, x, y)
    if len(xs) < 2 or len(ys) < 2:
        raise UsageError("a contour map needs at least two values on each axis")

    def label(name):
        u = ds[name].attrs.get("units", "")
        return f"{name} [{u}]" if u else name

    fig, ax = plt.subplots(figsize=(6.4, 4.8), layout="constrained")
    cs = ax.contourf(xs, ys, Z, levels=14, cmap="viridis")
    ax.contour(xs, ys, Z, levels=cs.levels, colors="k", linewidths=0.4)
    fig.colorbar(cs, ax=ax, label=(ds[z].attrs.get("long_name", z)
                                   + (f" [{ds[z].attrs['units']}]" if ds[z].attrs.get("units") else "")))
    X, Y = np.meshgrid(xs, ys)
    ax.plot(X.ravel(), Y.ravel(), ".", color="white", markersize=2)
    bad = ~np.isfinite(Z)
    if bad.any():
        ax.plot(X[bad], Y[bad], "x", color="red", label="run failed")
        ax.legend(loc="best")
    ax.set_xlabel(label(x))
    ax.set_ylabel(label(y))
    ax.set_title(f"{z}: {ds.attrs.get('sweep', '')} ({ds.attrs.get('model', '')})")
    return _save(fig, output)
