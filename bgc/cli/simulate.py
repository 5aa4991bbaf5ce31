"""`bgc simulate`, `bgc export python|equations`."""
from __future__ import annotations

import sys
from enum import Enum
from pathlib import Path
from typing import List, Optional

import typer

from ..errors import ModelError, SimulationError


def simulate(
    scenario: Path = typer.Argument(..., metavar="SCENARIO", help="scenario file"),
    set_: Optional[List[str]] = typer.Option(None, "--set", metavar="NAME=VALUE", help="parameter override NAME=VALUE (repeatable)"),
    t_end: Optional[float] = typer.Option(None, "--t-end", metavar="SECONDS", help="end time [s]"),
    output: Optional[Path] = typer.Option(None, "-o", "--output", metavar="FILE", help="results file (.h5)"),
    timeout: Optional[float] = typer.Option(None, "--timeout", metavar="SECONDS", help="wall-clock limit [s] for the integration; "
                                            "when it runs out the partial results are written (exit 4)"),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="no progress bar, no summary"),
    backend: str = typer.Option("python", "--backend", metavar="python|c", help="python (scipy) or c (generated C + SUNDIALS CVODE)"),
) -> None:
    """Simulate a scenario and write HDF5 results (outputs/<scenario>.h5 by default).

    Exit 0 on success, 4 when the solver fails or the timeout runs out, 130 on Ctrl-C; in
    both cases the results computed so far are written, marked unsuccessful.
    """
    from .. import interrupts
    from .. import simulate as sim
    from ..errors import UsageError
    if timeout is not None and not (timeout > 0 and timeout < float("inf")):
        raise UsageError(f"--timeout must be a positive number of seconds, got {timeout}")
    if backend not in ("python", "c"):
        raise UsageError(f"--backend must be 'python' or 'c', got '{backend}'")
    if output is not None and str(output) == "-":
        raise UsageError("-o -: results are HDF5, which needs a seekable file, not a pipe; "
                         "give a file name (bgc plot, h5dump or xarray read it)")
    with interrupts.handled():
        try:
            interrupts.hook("startup")
            # a bad -o is refused before the model is compiled and simulated
            target = sim.output_path(output) if output is not None else None
            prep = sim.prepare(scenario, sim.parse_overrides(set_), t_end)
            if prep.warnings:
                from ..source import read_text_file
                from .render import print_diagnostics
                print_diagnostics(prep.warnings, read_text_file(scenario)[0], stream=sys.stderr)
            if target is None:
                target = sim.output_path(sim.default_output(prep))
        except KeyboardInterrupt:
            path = sim.interrupted_before_run(scenario, output, "during start-up (reading and compiling the model)")
            print(f"{scenario}: error[BGC602]: simulation interrupted during start-up"
                  + (f"; an empty result marked interrupted was written to {path}" if path else ""), file=sys.stderr)
            raise typer.Exit(130)
        result, outcome = _run(sim, prep, quiet, timeout, backend)
        path = sim.write_marked(result, target, outcome)
    prov = result.provenance
    if outcome.status != "success":
        print(f"{scenario}: error[BGC602]: simulation {outcome.status}: {outcome.message}", file=sys.stderr)
        print(f"{scenario}: partial results up to t = {result.time[-1] if len(result.time) else prep.t_eval[0]:.6g} s "
              f"written to {path} (marked unsuccessful)", file=sys.stderr)
        raise typer.Exit(130 if outcome.status == "interrupted" else 4)
    if not quiet:
        line = (f"{path}: {len(result.time)} points, {len(result.signals)} signals, solver {prov['solver']} "
                f"({prov['nfev']} rhs evaluations, {prov['wall_time']:.3g} s)")
        print(line)
        b = result.energy_balance
        if b:
            resets = f", event resets {b['reset']:.6g} J" if b.get("reset") else ""
            pseudo = f", to pseudo parts {b['to_pseudo']:.6g} J" if "to_pseudo" in b else ""
            modulation = f", modulation {b['modulation']:.6g} J" if "modulation" in b else ""
            print(f"energy balance: stored change {b['stored_change']:.6g} J, supplied {b['supplied']:.6g} J, "
                  f"dissipated {b['dissipated']:.6g} J{pseudo}{modulation}{resets}, residual {b['residual']:.3g} J "
                  f"(relative {b['relative_residual']:.2g})")
            if "to_pseudo" in b:
                n = len(prov.get("audit_pseudo_elements", "").split(", ")) if prov.get("audit_pseudo_elements") else 0
                print(f"  pseudo parts ({n} elements; effort·flow is not power there) are not balanced; the true "
                      f"part exchanges power with them through {', '.join(x for x in (prov.get('audit_to_pseudo'), prov.get('audit_from_pseudo')) if x)}")
            if "modulation" in b:
                print(f"  modulated storages (energy changed by their moduli, supplied by no port): "
                      f"{prov.get('audit_modulated', '')}")


def _run(sim, prep, quiet: bool, timeout, backend: str = "python"):
    """run_prepared with a progress bar on a terminal."""
    show = not quiet and sys.stderr.isatty()
    progress_cb, bar = None, None
    if show:
        from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn
        t0, t1 = float(prep.t_eval[0]), float(prep.t_eval[-1])
        bar = Progress(TextColumn("simulating"), BarColumn(), TextColumn("t = {task.fields[t]:.4g} s"),
                       TimeElapsedColumn(), transient=True, console=None)
        task = bar.add_task("sim", total=t1 - t0, t=t0)
        bar.start()

        def progress_cb(t):
            bar.update(task, completed=t - t0, t=t)
    try:
        if backend == "c":
            from ..backends.sundials import run_prepared_c
            return run_prepared_c(prep, progress_cb, timeout)
        return sim.run_prepared(prep, progress_cb, timeout)
    finally:
        if bar is not None:
            bar.stop()


class EqFormat(str, Enum):
    latex = "latex"
    markdown = "markdown"
    text = "text"


export_app = typer.Typer(help="Export generated code or equations.", no_args_is_help=True)


STDIO = "-"  # as MODEL: read the model from standard input; as -o: write to standard output


def _model_text(model: Path) -> tuple[Path, str | None, str]:
    """(path the model is known by, its text when read from stdin, SHA-256 of its bytes).
    A model on stdin is called `<stdin>`; its relative submodel paths resolve against the cwd."""
    import hashlib
    if str(model) != STDIO:
        from ..codegen.cache import sha256_file
        from ..source import file_problem
        if file_problem(model) is None:
            return model, None, sha256_file(model)
        return model, None, ""  # compile_model reports the problem with the file
    data = sys.stdin.buffer.read() if hasattr(sys.stdin, "buffer") else sys.stdin.read().encode()
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        from ..errors import UsageError
        raise UsageError(f"standard input is not UTF-8 text: {exc.reason} at byte {exc.start}") from None
    return Path("<stdin>"), text, hashlib.sha256(data).hexdigest()


def _write_text(text: str, output: Optional[Path]) -> None:
    """To `output`, or to standard output when it is None or `-` (nothing else on stdout then)."""
    if output is None or str(output) == STDIO:
        sys.stdout.write(text)
        return
    output.write_text(text, encoding="utf-8")
    print(f"wrote {output}")


@export_app.command("python")
def export_python(
    model: Path = typer.Argument(..., metavar="MODEL", help="model file, or - to read it from standard input"),
    output: Optional[Path] = typer.Option(None, "-o", "--output", metavar="FILE",
                                          help="file to write (default, or -: standard output)"),
) -> None:
    """Write the standalone Python module (numpy only) generated for MODEL."""
    from .. import api
    from ..codegen.python_module import generate_module
    path, text, sha = _model_text(model)
    se = api.compile_model(path, text=text)
    gm = generate_module(se, model_sha256=sha, source_file=path.name)
    _write_text(gm.source, output)


@export_app.command("equations")
def export_equations(
    model: Path = typer.Argument(..., metavar="MODEL", help="model file, or - to read it from standard input"),
    fmt: EqFormat = typer.Option(EqFormat.latex, "--format", help="latex, markdown or text"),
    fragment: bool = typer.Option(False, "--fragment", help="LaTeX body only, no document preamble"),
    hide_identities: bool = typer.Option(False, "--hide-identities",
                                         help="LaTeX: substitute the junction and port equalities, do not list them"),
    output: Optional[Path] = typer.Option(None, "-o", "--output", metavar="FILE",
                                          help="file to write (default, or -: standard output)"),
) -> None:
    """Print the states, laws, sorted causal equations and state equations of MODEL."""
    from .. import api
    from ..codegen.equations_doc import render_equations
    path, text, _ = _model_text(model)
    se = api.compile_model(path, text=text)
    _write_text(render_equations(se, fmt.value, fragment=fragment, hide_identities=hide_identities), output)


from . import export_c as _export_c  # noqa: E402,F401 - registers `bgc export c` and `bgc export fmu`
