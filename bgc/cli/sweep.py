"""`bgc sweep` (many runs of one scenario → one netCDF file) and `bgc sweep-map` (a contour plot)."""
from __future__ import annotations

import sys
from pathlib import Path
from typing import List, Optional

import typer

from ..errors import UsageError


def _number(text: str, what: str) -> float:
    import math
    try:
        v = float(text)
    except ValueError:
        raise UsageError(f"{what}: '{text}' is not a number") from None
    if not math.isfinite(v):
        raise UsageError(f"{what}: the value must be finite, got '{text}'")
    return v


def _split(item: str, flag: str) -> tuple[str, str]:
    if "=" not in item:
        raise UsageError(f"{flag} expects NAME=VALUES, got '{item}'")
    k, v = item.split("=", 1)
    if not k.strip() or not v.strip():
        raise UsageError(f"{flag} expects NAME=VALUES, got '{item}'")
    return k.strip(), v.strip()


def parse_values(spec: str, flag: str) -> list[float]:
    """`a,b,c` (a list) or `from:to:num[:log]` (a range)."""
    from ..sweep import Range
    if ":" in spec:
        parts = spec.split(":")
        if len(parts) not in (3, 4) or (len(parts) == 4 and parts[3] != "log"):
            raise UsageError(f"{flag}: a range is FROM:TO:NUM or FROM:TO:NUM:log, got '{spec}'")
        num = _number(parts[2], flag)
        if num != int(num) or num < 1:
            raise UsageError(f"{flag}: NUM must be a whole number >= 1, got '{parts[2]}'")
        try:
            r = Range.model_validate({"from": _number(parts[0], flag), "to": _number(parts[1], flag),
                                      "num": int(num), "log": len(parts) == 4})
        except ValueError as exc:
            raise UsageError(f"{flag}: {exc.errors()[0]['msg'] if hasattr(exc, 'errors') else exc}") from None
        return r.values()
    return [_number(x.strip(), flag) for x in spec.split(",") if x.strip()]


def parse_draw(spec: str, flag: str):
    from ..sweep import Draw
    dist, _, rest = spec.partition(":")
    if dist not in ("uniform", "normal", "lognormal", "choice") or not rest:
        raise UsageError(f"{flag}: write uniform:LOW:HIGH, normal:MEAN:SD, lognormal:MU:SIGMA or choice:V1,V2,..; "
                         f"got '{spec}'")
    sep = "," if dist == "choice" else ":"
    values = [_number(x, flag) for x in rest.split(sep)]
    if dist != "choice" and len(values) != 2:
        raise UsageError(f"{flag}: {dist} takes two numbers, got '{rest}'")
    try:
        return Draw.model_validate({dist: values})
    except ValueError as exc:
        msg = exc.errors()[0]["msg"] if hasattr(exc, "errors") else str(exc)
        raise UsageError(f"{flag}: {msg.removeprefix('Value error, ')}") from None


def parse_summary(item: str):
    """NAME=STAT:SIGNAL[/PARAMETER]"""
    from ..sweep import STATS, Summary
    name, spec = _split(item, "--summary")
    stat, _, rest = spec.partition(":")
    if stat not in STATS or not rest:
        raise UsageError(f"--summary {name}: write STAT:SIGNAL or STAT:SIGNAL/PARAMETER with STAT one of "
                         f"{', '.join(STATS)}; got '{spec}'")
    signal, _, per = rest.partition("/")
    return name, Summary.model_validate({stat: signal, **({"divide_by": per} if per else {})})


def _is_sweep_file(path: Path) -> bool:
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError:
        raise UsageError(f"cannot read {path}") from None
    return any(line.startswith("sweep:") for line in text.splitlines())


def sweep(
    file: Path = typer.Argument(..., metavar="SWEEPFILE|SCENARIO",
                                help="a sweep file, or a scenario file with --grid/--list/--table/--random"),
    grid: Optional[List[str]] = typer.Option(None, "--grid", metavar="NAME=A,B,..|FROM:TO:NUM[:log]",
                                             help="grid axis (repeatable; every combination is run)"),
    list_: Optional[List[str]] = typer.Option(None, "--list", metavar="NAME=A,B,..",
                                              help="run i takes the i-th value (repeatable, equal lengths)"),
    table: Optional[Path] = typer.Option(None, "--table", metavar="CSV", help="one run per row, header of names"),
    random: Optional[List[str]] = typer.Option(None, "--random", metavar="NAME=DIST:ARGS",
                                               help="random draws: uniform:LOW:HIGH, normal:MEAN:SD, "
                                                    "lognormal:MU:SIGMA, choice:A,B,.. (repeatable)"),
    runs: Optional[int] = typer.Option(None, "--runs", metavar="N", help="number of random runs"),
    seed: Optional[int] = typer.Option(None, "--seed", metavar="S", help="seed of the random draws"),
    summary: Optional[List[str]] = typer.Option(None, "--summary", metavar="NAME=STAT:SIGNAL[/PARAM]",
                                                help="per-run number (rms, mean, max, min, absmax, final)"),
    record: Optional[List[str]] = typer.Option(None, "--record", metavar="SIGNAL",
                                               help="signals to store (repeatable; default: all recorded)"),
    t_end: Optional[float] = typer.Option(None, "--t-end", metavar="SECONDS", help="end time of every run"),
    output: Optional[Path] = typer.Option(None, "-o", "--output", metavar="FILE.nc",
                                          help="netCDF file (default outputs/<sweep>.nc)"),
    jobs: Optional[int] = typer.Option(None, "--jobs", "-j", metavar="N",
                                       help="local processes (default: all cores; 1: serial)"),
    scheduler: Optional[str] = typer.Option(None, "--scheduler", metavar="tcp://HOST:PORT",
                                            help="run on this Dask cluster instead"),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="no progress, no summary"),
) -> None:
    """Run a scenario over a grid, a list, a CSV table or seeded random draws of parameters,
    inputs and initial states; write every run to one netCDF file with a `run` dimension."""
    from .. import sweep as sw
    flags = bool(grid or list_ or table or random)
    if jobs is not None and jobs < 1:
        raise UsageError("--jobs must be at least 1")
    if scheduler and jobs is not None:
        raise UsageError("give --jobs or --scheduler, not both")
    if not file.is_file():
        raise UsageError(f"no such file: {file}")
    if _is_sweep_file(file):
        if flags or runs is not None or seed is not None or summary or record:
            raise UsageError(f"{file} is a sweep file: its design, summaries and record are in the file, "
                             "not in --grid/--list/--table/--random/--summary/--record")
        plan = sw.plan_from_file(file)
        if t_end is not None:
            plan = sw.plan_sweep(plan.scenario_path, plan.design, plan.kind, name=plan.name, summary=plan.summary,
                                 record=plan.record, t_end=t_end, grid_axes=plan.grid_axes, source=plan.source)
    else:
        given = [f for f, v in (("--grid", grid), ("--list", list_), ("--table", table), ("--random", random)) if v]
        if len(given) != 1:
            raise UsageError("give one of --grid, --list, --table or --random (a sweep file can say more)")
        if (runs is not None or seed is not None) and not random:
            raise UsageError("--runs and --seed go with --random")
        axes: tuple = ()
        if grid:
            from ..sweep import design_from_grid
            g = dict(_split(i, "--grid") for i in grid)
            design = design_from_grid({k: parse_values(v, f"--grid {k}") for k, v in g.items()})
            kind, axes = "grid", tuple(g)
        elif list_:
            design, kind = {k: parse_values(v, f"--list {k}") for k, v in (_split(i, "--list") for i in list_)}, "list"
        elif table:
            design, kind = sw.design_from_table(table), "table"
        else:
            if runs is None or seed is None:
                raise UsageError("--random needs --runs N and --seed S (the same seed gives the same draws)")
            draws = {k: parse_draw(v, f"--random {k}") for k, v in (_split(i, "--random") for i in random)}
            design, kind = sw.design_from_random(sw.Random(runs=runs, seed=seed, draw=draws)), "random"
        summaries = dict(parse_summary(s) for s in summary or ())
        plan = sw.plan_sweep(file, design, kind, summary=summaries, record=record or None, t_end=t_end,
                             grid_axes=axes)
    show = not quiet and sys.stderr.isatty()

    def progress(done, total):
        if show:
            print(f"\rbgc sweep: {done}/{total} runs", end="", file=sys.stderr, flush=True)

    path, ds = sw.sweep(plan, output, jobs, scheduler, progress)
    if show:
        print(file=sys.stderr)
    failed = int(ds.attrs["runs_failed"])
    if failed:
        bad = [int(i) for i in ds["run"].values[ds["success"].values == 0]]
        print(f"{path}: {failed} of {plan.runs} runs did not succeed (runs {', '.join(map(str, bad[:20]))}"
              f"{', …' if len(bad) > 20 else ''}); their status and message are in the file", file=sys.stderr)
    if not quiet:
        print(f"{path}: {plan.runs} runs ({plan.kind} over {', '.join(plan.design)}), {ds.attrs['executor']}")
    if any(st in ("interrupted", "not run") for st in ds["status"].values):
        raise typer.Exit(130)
    if failed:
        raise typer.Exit(4)


def sweep_map(
    results: Path = typer.Argument(..., metavar="RESULTS.nc", help="a `bgc sweep` results file"),
    z: str = typer.Argument(..., metavar="SUMMARY", help="a per-run variable (a --summary)"),
    output: Path = typer.Option(..., "-o", "--output", metavar="FILE", help="picture (.png, .svg, .pdf)"),
    x: Optional[str] = typer.Option(None, "--x", metavar="NAME", help="swept name on the x axis (default: first)"),
    y: Optional[str] = typer.Option(None, "--y", metavar="NAME", help="swept name on the y axis (default: second)"),
) -> None:
    """Picture of a per-run summary: a contour map over two axes of a grid sweep; for one
    swept name (random draws, lists, tables) the summary against it and its histogram."""
    from ..sweep_plot import sweep_picture
    path = sweep_picture(results, z, output, x, y)
    print(f"wrote {path}")
