"""A contour map of one per-run summary of a grid sweep (matplotlib, headless)."""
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


def contour_map(results, z: str, output, x: str | None = None, y: str | None = None) -> Path:
    try:
        import matplotlib
        import xarray as xr
    except ImportError:
        raise UsageError("bgc sweep-map needs matplotlib and xarray: pip install 'bgc[plot,sweep]'") from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    results = Path(results)
    if not results.is_file():
        raise UsageError(f"no such file: {results}")
    with xr.open_dataset(results, engine="h5netcdf") as ds:
        ds = ds.load()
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
    out = Path(output)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out
