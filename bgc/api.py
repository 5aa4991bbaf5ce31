"""One function per CLI command, usable from Python.

    report = bgc.check("models/quarter_car.yaml")
    report.valid, report.states, report.to_json()
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

from .elements import REGISTRY
from .errors import Diagnostic, ModelError, Severity, UsageError, error, has_errors
from .ir import BondGraph, CausalGraph, EquationSet, StateEquations
from .passes.build import build_graph
from .passes.causality import assign_causality
from .passes.elaborate import elaborate
from .passes.multibond import expand_multibonds
from .passes.equations import derive_equations
from .passes.reduce import reduce_equations
from .schema import validate_model
from .source import SourceDoc, file_problem, load_source, read_text_file


@dataclass
class CheckReport:
    """Everything `bgc check` knows about one model file."""

    file: str
    doc: SourceDoc | None = None
    graph: BondGraph | None = None
    causal: CausalGraph | None = None
    equations: EquationSet | None = None
    diagnostics: list[Diagnostic] = field(default_factory=list)
    structural: object = None  # StructuralReport, with --preferred derivative

    @property
    def valid(self) -> bool:
        return not has_errors(self.diagnostics)

    @property
    def errors(self) -> list[Diagnostic]:
        return [d for d in self.diagnostics if d.severity is Severity.ERROR]

    @property
    def warnings(self) -> list[Diagnostic]:
        return [d for d in self.diagnostics if d.severity is Severity.WARNING]

    @property
    def states(self) -> tuple[str, ...]:
        return self.causal.states if self.causal else ()

    def instances(self) -> list[dict]:
        """Each submodel instance: its states and the causality of the bonds at its ports."""
        h = getattr(self.doc, "hierarchy", None)
        if h is None:
            return []
        g, c = self.graph, self.causal
        by_name = {b.name: (b, bc) for b, bc in zip(g.bonds, c.bonds)} if g and c else {}
        out = []
        for inst in h.instances:
            entry = inst.to_json()
            entry["states"] = [x for x in self.states if x.startswith(inst.path + ".")]
            ports = []
            for port, target in inst.ports.items():
                bonds = inst.port_bonds.get(port) or [None]  # a junction port may take several
                # a multibond at a vector port is its component bonds (b3.x, b3.y, …)
                bonds = [n for b in bonds for n in ([b] if b is None or b in by_name else
                                                    [k for k in by_name if k.startswith(b + ".")] or [b])]
                for bond in bonds:
                    row = {"port": port, "target": target, "bond": bond}
                    pair = by_name.get(bond)
                    if pair and pair[1].effort_end in (0, 1):
                        b, bc = pair
                        effort_by = b.end(bc.effort_end).element
                        row.update(effort_by=effort_by, flow_by=b.end(1 - bc.effort_end).element,
                                   inside_sets="effort" if effort_by.startswith(inst.path + ".") else "flow")
                    ports.append(row)
            entry["ports"] = ports
            out.append(entry)
        return out

    def to_json(self) -> dict:
        g, c = self.graph, self.causal
        out = {
            "file": self.file,
            "kind": "submodel" if g is not None and g.interface else "model",
            "model": g.name if g else None,
            "valid": self.valid,
            "preference": c.preference if c else None,
            "errors": [d.to_json() for d in self.errors],
            "warnings": [d.to_json() for d in self.warnings],
            "notes": [d.to_json() for d in self.diagnostics if d.severity is Severity.NOTE],
            "states": list(self.states),
            "bonds": [],
            "derivative_causality": [],
            "algebraic_loops": [],
            "instances": self.instances() if self.valid else [],
            "interface": [{"port": p, "element": e, "element_port": q or None}
                          for p, e, q in (g.interface if g else ())],
        }
        if g and c:
            for b, bc in zip(g.bonds, c.bonds):
                entry = {"name": b.name, "from": _end(b.tail), "to": _end(b.head), "causality": None}
                if bc.effort_end in (0, 1):
                    effort_by = b.end(bc.effort_end).element
                    entry["causality"] = {"stroke": bc.stroke, "effort_by": effort_by,
                                          "flow_by": b.end(1 - bc.effort_end).element,
                                          "reason": bc.reason, "origin": bc.origin}
                out["bonds"].append(entry)
            for d in self.diagnostics:
                if d.code == "BGC402":
                    out["derivative_causality"].append({"element": d.subject, "message": d.message})
            out["integral_causality"] = list(c.integral)
            from .passes.equations import pseudo_bonds
            out["pseudo_bonds"] = [g.bonds[i].name for i in sorted(pseudo_bonds(g))]
            if c.preference == "derivative":
                out["structurally_controllable"] = not c.integral
                if self.structural is not None:
                    out.update(self.structural.to_json())
        if self.equations:
            for loop in self.equations.loops:
                out["algebraic_loops"].append({
                    "elements": list(loop.elements), "variables": list(loop.variables), "linear": loop.linear,
                    "strategy": "solved symbolically" if loop.linear else "Newton iteration at every evaluation"})
        return out


def _end(end) -> str:
    return f"{end.element}.{end.port}" if end.port and end.port != "port" else end.element


def load_model(path: str | Path, text: str | None = None) -> tuple[BondGraph | None, SourceDoc | None, list[Diagnostic]]:
    """Read, validate and build a model file; never raises on bad input."""
    doc, diags = load_source(path, text)
    if doc is None:
        return None, None, diags
    doc, d = elaborate(doc)
    diags += d
    if has_errors(d) and not doc.hierarchy:
        return None, doc, diags
    doc, d = expand_multibonds(doc)
    diags += d
    if has_errors(d):  # vector parts that could not be expanded: the rest still gets its schema check,
        diags += validate_model(doc)[1]  # but the graph would only add noise about their bonds
        return None, doc, diags
    spec, d = validate_model(doc)
    diags += d
    if spec is None:
        return None, doc, diags
    graph, d = build_graph(spec, doc)
    diags += [_in_instance(x, doc) for x in d]
    return graph, doc, diags


def check_model(path: str | Path, preferred: str = "integral", text: str | None = None,
                strict: bool = False, simulation: bool = True, tidy: bool = True) -> CheckReport:
    """Check one model. With `simulation`, a model in derivative causality is also tested
    for what `bgc simulate` would refuse (BGC501): a warning, an error when `strict`.
    `tidy`: factor the solutions of linear algebraic loops (for equations people read)."""
    report = CheckReport(str(path))
    graph, doc, diags = load_model(path, text)
    report.doc, report.diagnostics = doc, diags
    if graph is None or has_errors(diags):
        report.graph = graph
        return report
    report.graph = graph
    from .passes.units import declared_unit_problems
    d = declared_unit_problems(graph, doc)
    report.diagnostics += [_in_instance(x, doc) for x in d]
    if has_errors(d):
        return report
    if graph.interface:
        ports = ", ".join(p for p, _, _ in graph.interface)
        report.diagnostics.append(Diagnostic(
            "BGC704", Severity.NOTE, f"'{graph.name}' is a submodel with ports {ports}: its structure and "
            "laws are checked; causality is assigned where it is instantiated", None, subject=graph.name))
        return report
    causal, d = assign_causality(graph, preferred)
    report.causal = causal
    report.diagnostics += [_in_instance(x, doc) for x in d]
    if has_errors(d) or not causal.complete:
        return report
    eqs, d = derive_equations(causal, tidy=tidy)
    report.equations = eqs
    report.diagnostics += [_in_instance(x, doc) for x in d]
    if eqs is not None and not has_errors(d):
        from .passes.units import infer_units
        report.diagnostics += [_in_instance(x, doc) for x in infer_units(eqs, strict)[1]]
    if simulation and eqs is not None and preferred == "integral" and eqs.derivative:
        report.diagnostics += [_in_instance(x, doc) for x in _simulation_problems(eqs, graph, strict)]
    if preferred == "derivative":
        from .analysis.structural import structural_analysis
        report.structural = structural_analysis(graph)
        st = report.structural
        if st.observable is not None:
            verdict = ("structurally observable from its sensors (" + ", ".join(st.sensors) + ")" if st.observable
                       else "not shown to be structurally observable from its sensors ("
                       + ", ".join(st.sensors) + ")"
                       + (f": {', '.join(st.unconnected)} not causally connected to a sensor" if st.unconnected else "")
                       + (f"; {', '.join(st.not_derivative_for_observation)} stay integral with the sensors "
                          "dualised" if st.not_derivative_for_observation else ""))
            from .errors import Diagnostic as _D
            report.diagnostics.append(_D("BGC406", Severity.NOTE, f"the model is {verdict}", None))
    return report


def _simulation_problems(eqs: EquationSet, graph, strict: bool) -> list[Diagnostic]:
    from dataclasses import replace
    from .passes.reduce import derivative_causality_problems
    out = []
    for d in derivative_causality_problems(eqs):
        d = _locate(d, graph)
        if not strict:
            d = replace(d, severity=Severity.WARNING,
                        notes=tuple(d.notes) + ("bgc simulate refuses this model; `bgc check --strict` makes this "
                                                "an error",))
        out.append(d)
    return out


def _in_instance(d: Diagnostic, doc) -> Diagnostic:
    """A diagnostic about an element inside an instance names the instance and where it is made."""
    h = getattr(doc, "hierarchy", None)
    if h is None or not d.subject:
        return d
    inst = h.owner(d.subject)
    if inst is None:
        return d
    from dataclasses import replace
    return replace(d, notes=tuple(d.notes) + (f"in instance '{inst.path}' of '{inst.definition}' "
                                              f"({inst.span})",))


def model_files(paths, submodels: bool = True) -> list[Path]:
    """Expand files and folders (recursively: *.yaml, *.yml that look like models);
    with submodels=False, leave out files that declare `ports:` (library submodels)."""
    out: list[Path] = []
    for given in paths:
        if str(given) == "":
            raise UsageError("an empty string is not a file or folder name")
        p = Path(given)
        try:
            folder, exists = p.is_dir(), os.path.lexists(p)
        except (OSError, ValueError) as exc:  # a name the system cannot use (too long, NUL byte)
            raise UsageError(f"cannot use '{_shorter(str(p))}' as a file or folder name: "
                             f"{getattr(exc, 'strerror', None) or exc}") from None
        if folder:
            for f in sorted(list(p.rglob("*.yaml")) + list(p.rglob("*.yml"))):
                if _looks_like_model(f) and (submodels or not is_submodel_file(f)):
                    out.append(f)
        elif exists:
            out.append(p)  # unreadable files (devices, huge files) are reported by load_source
        else:
            raise UsageError(f"no such file or folder: {p}")
    return out


def _shorter(text: str, width: int = 60) -> str:
    return text if len(text) <= width else text[:width - 3] + "..."


def is_submodel_file(f: Path) -> bool:
    """A model file that declares ports (meant to be instantiated, not run on its own)."""
    text, _ = read_text_file(f)
    return text is not None and any(line.startswith("ports:") for line in text.splitlines())


def _looks_like_model(f: Path) -> bool:
    head, _ = read_text_file(f)  # whole file (headers may be long); only regular files of bounded size
    if head is None:
        return False
    lines = head.splitlines()
    return any(line.startswith("bgc:") for line in lines) and not any(line.startswith("scenario:") for line in lines)


STDIN = "-"  # the path that stands for a model read from standard input


def check_files(paths, runs: bool = True) -> list[tuple[Path, str]]:
    """(file, kind) for every file `bgc check` looks at: kind 'model', or (with `runs`)
    'scenario' and 'sweep'. Folders are searched recursively; a file given by name is
    taken whatever it holds (its problems are then reported); `-` is standard input."""
    from .check_runs import run_file_kind
    out: list[tuple[Path, str]] = []
    for given in paths:
        if str(given) == STDIN:
            out.append((Path(STDIN), "model"))
            continue
        p = Path(given)
        folder = False
        try:
            folder = p.is_dir()
        except (OSError, ValueError):
            pass  # model_files below says why the name cannot be used
        if not folder:
            model_files([p])  # a usage error for a missing or unusable name
            kind = run_file_kind(read_text_file(p)[0]) if runs else None
            out.append((p, kind or "model"))
            continue
        for f in sorted(list(p.rglob("*.yaml")) + list(p.rglob("*.yml"))):
            if _looks_like_model(f):
                out.append((f, "model"))
            elif runs:
                kind = run_file_kind(read_text_file(f)[0])
                if kind:
                    out.append((f, kind))
    return out


def check(paths, preferred: str = "integral", strict: bool = False, runs: bool = True,
          stdin_text: str | None = None) -> list:
    """A report per file: CheckReport for models, RunFileReport for scenario and sweep
    files (`runs`: checked as `bgc simulate`/`bgc sweep` would before integrating).
    Models come first so that a scenario of a broken model is not compiled again."""
    if isinstance(paths, (str, Path)):
        paths = [paths]
    if preferred not in {"integral", "derivative"}:
        raise UsageError("preferred must be 'integral' or 'derivative'")
    files = check_files(paths, runs)
    if not files:  # only folders without model files were given: say so rather than print nothing
        where = ", ".join(_shorter(str(p), 200) for p in paths)
        raise UsageError(f"nothing to check: no model, scenario or sweep files (*.yaml or *.yml with a "
                         f"'bgc:' line) in {where}")
    reports: dict[int, object] = {}
    valid: dict[str, bool] = {}
    for i, (f, kind) in enumerate(files):
        if kind == "model":
            if str(f) == STDIN:
                text = stdin_text if stdin_text is not None else _read_stdin()
                r = check_model("<stdin>", preferred, text=text, strict=strict, tidy=False)
            else:
                r = check_model(f, preferred, strict=strict, tidy=False)
                valid[str(f.resolve())] = r.valid
            reports[i] = r
    from .check_runs import check_run_file
    for i, (f, kind) in enumerate(files):
        if kind != "model":
            reports[i] = check_run_file(f, kind, valid)
    return [reports[i] for i in range(len(files))]


def _read_stdin() -> str:
    import sys
    data = sys.stdin.buffer.read() if hasattr(sys.stdin, "buffer") else sys.stdin.read().encode()
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise UsageError(f"standard input is not UTF-8 text: {exc.reason} at byte {exc.start}") from None


def compile_model(path: str | Path, text: str | None = None) -> StateEquations:
    """Model file → StateEquations, or ModelError with every diagnostic."""
    if text is None and file_problem(path) == "No such file or directory":
        raise UsageError(f"no such file: {path}")  # other problems are located errors of load_source
    report = check_model(path, text=text, simulation=False)  # reduce_equations below reports BGC501
    if not report.valid or report.equations is None:
        raise ModelError(report.diagnostics, report.doc)
    se, d = reduce_equations(report.equations)
    if has_errors(d):
        raise ModelError(report.diagnostics + [_locate(x, report.graph) for x in d], report.doc)
    return se


def _locate(d: Diagnostic, graph) -> Diagnostic:
    """Give a later pass's diagnostic the span of the element or signal it names."""
    from dataclasses import replace
    if d.span is not None or graph is None or not d.subject:
        return d
    spans = {e.name: e.span for e in graph.elements}
    spans.update({b.name: b.span for b in graph.signals})
    return replace(d, span=spans.get(d.subject)) if spans.get(d.subject) else d


def elements_table() -> list[dict]:
    rows = []
    for k in REGISTRY.values():
        rows.append({
            "type": k.name, "family": k.family, "description": k.description,
            "ports": ([{"name": p.name, "direction": p.direction} for p in k.ports] if k.ports else "any (≥ 2)"),
            "laws": [{"key": l.key, "meaning": l.meaning, "variables": list(l.own)} for l in k.laws],
            "law_required": k.law_required, "causality": k.causality_doc,
            "modulated": k.modulated, "state": k.state,
        })
    return rows


def _kv(items, what: str) -> dict:
    from .simulate import parse_overrides
    try:
        return parse_overrides(items)
    except UsageError as exc:
        raise UsageError(str(exc).replace("--set", what)) from None


def linearize(model, scenario=None, at=None, overrides=None, inputs=None, outputs=None):
    """Linear model of MODEL at an operating point (see bgc.analysis.linear)."""
    return _linearize(model, scenario, at, overrides, inputs, outputs)[0]


def _linearize(model, scenario=None, at=None, overrides=None, inputs=None, outputs=None):
    from .analysis.linear import linearize as _lin
    se = compile_model(model)
    point = _kv(at, "--at")
    params = _kv(overrides, "--set") if not isinstance(overrides, dict) else dict(overrides)
    t0 = 0.0
    if scenario is not None:
        from .simulate import prepare
        prep = prepare(scenario)
        mod = prep.module
        params = {**dict(zip(mod.PARAMETERS, prep.params)), **params}
        t0 = float(prep.t_eval[0])
        point = {**dict(zip(mod.STATES, prep.x0.tolist())),
                 **{s.name: s.scalar(t0) for s in prep.inputs}, **point}
    return _lin(se, at=point, parameters=params, inputs=inputs, outputs=outputs, t=t0), se


def freqresp(model, output, scenario=None, at=None, overrides=None, inputs=None, outputs=None,
             fmin=0.1, fmax=100.0, points=400, unit="Hz", derivative=0):
    """Frequency response of MODEL written to `output` (HDF5, frequency as the coordinate)."""
    import datetime as _dt
    import numpy as np
    from . import __version__
    from .codegen.cache import sha256_file
    from .results import Signal, SimulationResult, write_results
    from .passes.units import response_unit, unit_table
    lm, se = _linearize(model, scenario, at, overrides, inputs, outputs)
    units = unit_table(se.equations)
    freq = np.logspace(np.log10(fmin), np.log10(fmax), points)
    omega = 2 * np.pi * freq if unit == "Hz" else freq
    H = lm.frequency_response(omega) * (1j * omega)[:, None, None] ** derivative
    signals = []
    for o_i, o in enumerate(lm.outputs):
        for i_i, u in enumerate(lm.inputs):
            h = H[:, o_i, i_i]
            name = f"{o}:{u}" + (f".s{derivative}" if derivative else "")
            what = f"{o} / {u}" + (f" × s^{derivative}" if derivative else "")
            mag = np.abs(h)
            gain = response_unit(units, o, u, derivative)  # unit of H: output unit / input unit
            signals += [Signal(f"{name}.magnitude", mag, gain, f"|H| of {what}", "response"),
                        Signal(f"{name}.magnitude_db", 20 * np.log10(np.maximum(mag, 1e-300)), "1",
                               f"20 log10 |H| of {what}", "response"),
                        Signal(f"{name}.phase", np.degrees(np.unwrap(np.angle(h))), "degree",
                               f"phase of {what} (unwrapped)", "response"),
                        Signal(f"{name}.real", h.real, gain, f"Re H of {what}", "response"),
                        Signal(f"{name}.imag", h.imag, gain, f"Im H of {what}", "response")]
    prov = {"bgc_version": __version__, "model": str(model), "model_sha256": sha256_file(model),
            "analysis": "frequency response", "frequency_unit": unit, "derivative": derivative,
            "operating_point": str(lm.point),
            "created": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")}
    result = SimulationResult(freq, signals, {k: (v, "") for k, v in lm.parameters.items()}, {}, prov,
                              coordinate="frequency", coordinate_unit=unit)
    return write_results(result, output), result
