"""`bgc plot`: draw signals of a results file against time.

matplotlib is an optional extra (``pip install bgc[plot]``); it is imported only
when a figure is drawn, so the rest of the command line works without it.
"""
from __future__ import annotations

import fnmatch
import math
from pathlib import Path
from typing import List, Optional

import typer

_WILDCARDS = "*?["


def _fail(message: str, code: int) -> typer.Exit:
    typer.echo(f"bgc: error: {message}", err=True)
    return typer.Exit(code)


def _load(path: Path):
    from ..results import read_results

    try:
        return read_results(path)
    except FileNotFoundError:
        raise _fail(f"{path}: no such results file", 2) from None  # as `bgc check` treats a missing path
    except (OSError, ValueError, KeyError) as exc:
        raise _fail(f"{path}: cannot read results: {exc}", 1) from None


def _select(result, wanted: list[str]):
    """The signals named (or matched by shell wildcards) in `wanted`, in order, once each."""
    from ..results import _close_matches

    names = result.names()
    chosen: list[str] = []
    for w in wanted:
        if any(c in w for c in _WILDCARDS) and w not in names:
            hits = fnmatch.filter(names, w)
            if not hits:
                raise _fail(f"no signal matches {w!r}; run with --list to see the signals", 1)
        elif w in names:
            hits = [w]
        else:
            matches = _close_matches(w, names)
            hint = f"; close matches: {', '.join(matches)}" if matches else ""
            raise _fail(f"no signal {w!r} in the results{hint} (run with --list to see all)", 1)
        chosen.extend(h for h in hits if h not in chosen)
    return [result.signal(n) for n in chosen]


def _print_list(result) -> None:
    rows = [(s.name, s.unit or "-", s.kind or "-", s.description) for s in result.signals]
    if not rows:
        typer.echo("(no signals)")
        return
    w = [max(len(r[i]) for r in rows) for i in range(3)]
    for name, unit, kind, desc in rows:
        typer.echo(f"{name:<{w[0]}}  {unit:<{w[1]}}  {kind:<{w[2]}}  {desc}".rstrip())


def _title(prov: dict) -> str:
    model, scenario = prov.get("model") or "", prov.get("scenario") or ""
    title = " / ".join(str(p) for p in (model, scenario) if p) or "bgc results"
    status = prov.get("status") or ("success" if prov.get("success", True) else "failed")
    if status != "success":
        t_failed = prov.get("t_failed")
        at = (f" at t = {t_failed:.6g} s" if isinstance(t_failed, (int, float)) and not math.isnan(t_failed)
              else "")
        title += f"  [{status}{at}]"
    return title


def plot(
    results: Path = typer.Argument(..., metavar="RESULTS", help="results file written by bgc simulate (.h5)"),
    signals: Optional[List[str]] = typer.Argument(
        None, metavar="SIGNAL", help="signal names, or shell wildcards such as 'power.*' (quote them)"),
    output: Optional[Path] = typer.Option(None, "-o", "--output", metavar="FILE",
                                          help="figure file; the format follows the suffix (.png, .pdf, .svg)"),
    list_signals: bool = typer.Option(False, "--list", help="print the signals in the file and exit"),
    title: Optional[str] = typer.Option(None, "--title", metavar="TITLE", help="figure title (default: model / scenario)"),
    t_min: Optional[float] = typer.Option(None, "--from", metavar="SECONDS", help="start of the time window, s"),
    t_max: Optional[float] = typer.Option(None, "--to", metavar="SECONDS", help="end of the time window, s"),
    width: float = typer.Option(8.0, "--width", min=1.0, metavar="INCHES", help="figure width, inches"),
    height: Optional[float] = typer.Option(None, "--height", metavar="INCHES", min=1.0,
                                           help="figure height, inches (default: 2.5 per subplot)"),
    dpi: int = typer.Option(150, "--dpi", min=10, metavar="DPI", help="resolution of raster formats"),
    x_signal: Optional[str] = typer.Option(None, "--x", metavar="SIGNAL", help="plot against this signal instead of time "
                                           "(e.g. a trajectory: --x X_pos Y_pos)"),
    compare: Optional[List[Path]] = typer.Option(None, "--compare", metavar="RESULTS", help="overlay the same signals from "
                                                 "another results file (repeatable)"),
) -> None:
    """Plot signals of a results file against time (or --x a signal): one subplot per unit."""
    result = _load(results)
    if list_signals:
        _print_list(result)
        return
    if not signals:
        raise _fail("name at least one signal to plot (or use --list to see them)", 2)
    if output is None:
        raise _fail("give the figure file with -o FILE (for example -o fig.png)", 2)
    chosen = _select(result, signals)

    try:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
    except ImportError:
        raise _fail("bgc plot needs matplotlib, which is not installed; "
                    "install it with: pip install 'bgc[plot]'", 2) from None

    suffix = output.suffix.lower().lstrip(".")
    supported = FigureCanvasAgg.get_supported_filetypes()
    if suffix not in supported:
        raise _fail(f"cannot write a figure as {output.name!r}; use one of: "
                    + ", ".join("." + s for s in sorted(supported)), 2)

    import numpy as np

    time = result.time
    keep = np.ones(time.shape, dtype=bool)
    if t_min is not None:
        keep &= time >= t_min
    if t_max is not None:
        keep &= time <= t_max
    if time.size and not keep.any():
        raise _fail(f"no samples in the time window [{t_min}, {t_max}] s "
                    f"(the results cover {time.min():g} to {time.max():g} s)", 2)

    runs = [(results.stem, result, chosen, keep)]
    for other in compare or ():
        r2 = _load(other)
        t2 = r2.time
        k2 = np.ones(t2.shape, dtype=bool)
        if t_min is not None:
            k2 &= t2 >= t_min
        if t_max is not None:
            k2 &= t2 <= t_max
        runs.append((other.stem, r2, _select(r2, [c.name for c in chosen]), k2))
    xs = {}
    for label, r, _, k in runs:
        xs[label] = (_select(r, [x_signal])[0].values if x_signal else r.time)
    x_unit = _select(result, [x_signal])[0].unit if x_signal else "s"

    units: list[str] = []
    for s in chosen:
        if s.unit not in units:
            units.append(s.unit)

    fig = Figure(figsize=(width, height or max(3.0, 2.5 * len(units))), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(len(units), 1, sharex=True, squeeze=False)[:, 0]
    for ax, unit in zip(axes, units):
        for label, r, sigs, k in runs:
            for s in (x for x in sigs if x.unit == unit):
                name = s.name if len(runs) == 1 else f"{s.name} ({label})"
                ax.plot(xs[label][k], s.values[k], label=name)
        if x_signal and len(units) == 1 and x_unit == unit:
            ax.set_aspect("equal", adjustable="datalim")  # a trajectory keeps its shape
        ax.set_ylabel(f"[{unit}]" if unit else "(no unit)")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize="small")
        t_failed = result.provenance.get("t_failed")
        if (result.provenance.get("status", "success") != "success"
                and isinstance(t_failed, (int, float)) and not math.isnan(t_failed)):
            ax.axvline(t_failed, color="red", linestyle="--", linewidth=1)
    axes[-1].set_xlabel(f"{x_signal} [{x_unit}]" if x_signal else "time [s]")
    fig.suptitle(title if title is not None else _title(result.provenance))

    try:
        output.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(output, dpi=dpi)
    except (OSError, RuntimeError, ValueError) as exc:  # permissions, a format's missing tool
        raise _fail(f"cannot write {output}: {exc}", 1) from None
    status = result.provenance.get("status")
    if status not in (None, "", "success"):
        typer.echo(f"note: the run did not succeed (status: {status}); the plot shows what was recorded",
                   err=True)
    typer.echo(f"wrote {output}")
