"""`bgc simulate`, `bgc export python|equations`."""
from __future__ import annotations

import sys
from enum import Enum
from pathlib import Path
from typing import List, Optional

import typer

from ..errors import ModelError, SimulationError


def simulate(
    scenario: Path = typer.Argument(..., help="scenario file"),
    set_: Optional[List[str]] = typer.Option(None, "--set", help="parameter override NAME=VALUE (repeatable)"),
    t_end: Optional[float] = typer.Option(None, "--t-end", help="end time [s]"),
    output: Optional[Path] = typer.Option(None, "-o", "--output", help="results file (.h5)"),
    timeout: Optional[float] = typer.Option(None, "--timeout", help="wall-clock limit [s] for the integration; "
                                            "when it runs out the partial results are written (exit 4)"),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="no progress bar, no summary"),
    backend: str = typer.Option("python", "--backend", help="python (scipy) or c (generated C + SUNDIALS CVODE)"),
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


@export_app.command("python")
def export_python(
    model: Path = typer.Argument(..., help="model file"),
    output: Optional[Path] = typer.Option(None, "-o", "--output", help="file to write (default: stdout)"),
) -> None:
    """Write the standalone Python module (numpy only) generated for MODEL."""
    from .. import api
    from ..codegen.cache import sha256_file
    from ..codegen.python_module import generate_module
    se = api.compile_model(model)
    gm = generate_module(se, model_sha256=sha256_file(model), source_file=model.name)
    if output:
        output.write_text(gm.source, encoding="utf-8")
        print(f"wrote {output}")
    else:
        sys.stdout.write(gm.source)


@export_app.command("equations")
def export_equations(
    model: Path = typer.Argument(..., help="model file"),
    fmt: EqFormat = typer.Option(EqFormat.latex, "--format", help="latex, markdown or text"),
    fragment: bool = typer.Option(False, "--fragment", help="LaTeX body only, no document preamble"),
    output: Optional[Path] = typer.Option(None, "-o", "--output", help="file to write (default: stdout)"),
) -> None:
    """Print the states, laws, sorted causal equations and state equations of MODEL."""
    from .. import api
    from ..codegen.equations_doc import render_equations
    se = api.compile_model(model)
    text = render_equations(se, fmt.value, fragment=fragment)
    if output:
        output.write_text(text, encoding="utf-8")
        print(f"wrote {output}")
    else:
        sys.stdout.write(text)


from . import export_c as _export_c  # noqa: E402,F401 - registers `bgc export c` and `bgc export fmu`
