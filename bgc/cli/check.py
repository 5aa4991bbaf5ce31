"""`bgc check`: structure and causality of model files; scenario and sweep files checked
against their models without running them."""
from __future__ import annotations

import json
import sys
from enum import Enum
from pathlib import Path
from typing import List

import typer



class Preferred(str, Enum):
    integral = "integral"
    derivative = "derivative"


class Format(str, Enum):
    text = "text"
    json = "json"


def _source_text(report) -> str | None:
    """The text diagnostics point into; read again when the YAML did not even parse."""
    if report.doc is not None:
        return report.doc.text
    if report.file == "<stdin>":
        return None
    from ..source import read_text_file
    return read_text_file(report.file)[0]  # regular files only: never read /dev/zero for ever


def _in_file_order(diags):
    """Diagnostics sorted by position (stable: those without a position keep their place at the end)."""
    return sorted(diags, key=lambda d: (0, d.span.line, d.span.column) if d.span and d.span.line else (1, 0, 0))


def _print_run_file(r) -> None:
    """The one-line verdict on a scenario or sweep file (its diagnostics are on stderr)."""
    if not r.valid:
        n = len(r.errors)
        print(f"{r.file}: {n} error{'s' if n != 1 else ''}")
        return
    s = r.summary
    if r.kind == "scenario":
        print(f"{r.file}: ok: scenario '{r.name}' of {r.model}: {len(s['states'])} states, "
              f"t = {s['t_start']:g}..{s['t_end']:g} s ({s['points']} points), {s['recorded']} signals recorded")
    else:
        print(f"{r.file}: ok: sweep '{r.name}': {s['runs']} runs ({s['design']} over {', '.join(s['swept'])}), "
              f"summaries {', '.join(s['summaries']) or 'none'}")


def check(
    paths: List[Path] = typer.Argument(..., metavar="PATH",
                                       help="model, scenario or sweep files, folders (searched recursively), "
                                            "or - for a model on standard input"),
    preferred: Preferred = typer.Option(Preferred.integral, "--preferred",
                                        help="preferred causality of storage elements"),
    fmt: Format = typer.Option(Format.text, "--format", help="text or json"),
    verbose: bool = typer.Option(False, "--verbose", "-v", help="print the causality of every bond"),
    strict: bool = typer.Option(False, "--strict",
                                help="exit 1 also when bgc simulate would refuse a model (BGC501: derivative "
                                     "causality it cannot eliminate), a warning otherwise"),
) -> None:
    """Check model files (structure, laws, causality by SCAP, and what `bgc simulate` would
    refuse), scenario and sweep files (against their models, without running them).

    Diagnostics go to standard error, verdicts to standard output. Exit 1 on errors, 2 when
    there is nothing to check. `--format json` prints one JSON list, one entry per file.
    """
    from .. import api  # here, not at import: `bgc --help` does not pay for sympy
    from ..check_runs import RunFileReport
    from .render import print_diagnostics
    reports = api.check(paths, preferred.value, strict=strict)
    for r in reports:  # report in file order, whatever the pass that found a problem
        r.diagnostics = _in_file_order(r.diagnostics)
    if fmt is Format.json:
        # one shape whatever was given (one file, several, a folder): a list of file reports
        print(json.dumps([r.to_json() for r in reports], indent=2))
    else:
        for r in reports:
            print_diagnostics(r.diagnostics, _source_text(r), sys.stderr, doc=r.doc)
            sys.stderr.flush()
            if isinstance(r, RunFileReport):
                _print_run_file(r)
            elif r.valid and r.causal:
                c = r.causal
                extra = []
                if c.derivative:
                    extra.append(f"derivative causality: {', '.join(c.derivative)}")
                if r.equations and r.equations.loops:
                    extra.append(f"{len(r.equations.loops)} algebraic loop(s)")
                pseudo = r.to_json().get("pseudo_bonds") or []
                if pseudo:
                    extra.append(f"pseudo bonds (left out of the energy audit): {', '.join(pseudo)}")
                print(f"{r.file}: ok: model '{r.graph.name}', {len(r.graph.elements)} elements, "
                      f"{len(r.graph.bonds)} bonds, {len(c.states)} states ({', '.join(c.states) or 'none'})"
                      + (f"; {'; '.join(extra)}" if extra else ""))
                for inst in r.instances():
                    ports = "; ".join(
                        f"{x['port']} (bond {x['bond'] or '—'}: "
                        + (f"{'effort' if x.get('inside_sets') == 'effort' else 'flow'} from inside" if x.get('bond')
                           and 'inside_sets' in x else "open") + ")"
                        for x in inst["ports"])
                    print(f"  instance {inst['path']} ({inst['definition']}): states "
                          f"{', '.join(inst['states']) or 'none'}; ports {ports or 'none'}")
                if verbose:
                    for b, bc in zip(r.graph.bonds, c.bonds):
                        eb = b.end(bc.effort_end).element
                        print(f"  {b.name:>6}: {b.tail.element} -> {b.head.element}  stroke at {bc.stroke:4}"
                              f"  effort by {eb}  ({bc.reason})")
            elif r.valid and r.graph is not None and r.graph.interface:
                ports = ", ".join(f"{p} → {e}" + (f".{q}" if q and q != "port" else "") for p, e, q in r.graph.interface)
                print(f"{r.file}: ok: submodel '{r.graph.name}', {len(r.graph.elements)} elements, "
                      f"{len(r.graph.bonds)} bonds; ports {ports}")
            elif not r.valid:
                n = len(r.errors)
                print(f"{r.file}: {n} error{'s' if n != 1 else ''}")
    if any(not r.valid for r in reports):
        raise typer.Exit(1)
