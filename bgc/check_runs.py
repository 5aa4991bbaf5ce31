"""`bgc check` of scenario and sweep files: everything `bgc simulate` / `bgc sweep` checks
before the first solver step (scenario schema, the model, parameter overrides, inputs,
initial states, the record list, the time grid and run limits; a sweep's names and
summaries), by the same code (`simulate.prepare`, `sweep.plan_from_file`), without
integrating. The model is compiled once (the generated-module cache keeps it)."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from .errors import BgcError, Diagnostic, ModelError, Severity, error, has_errors


@dataclass
class RunFileReport:
    """What `bgc check` found in one scenario or sweep file."""

    file: str
    kind: str                       # scenario | sweep
    name: str | None = None         # the scenario's or sweep's name
    model: str | None = None        # the model file it runs
    diagnostics: list[Diagnostic] = field(default_factory=list)
    summary: dict = field(default_factory=dict)  # states, t_start, t_end, points, recorded, runs
    doc: object = None              # SourceDoc of the file, for code frames

    @property
    def valid(self) -> bool:
        return not has_errors(self.diagnostics)

    @property
    def errors(self) -> list[Diagnostic]:
        return [d for d in self.diagnostics if d.severity is Severity.ERROR]

    @property
    def warnings(self) -> list[Diagnostic]:
        return [d for d in self.diagnostics if d.severity is Severity.WARNING]

    def to_json(self) -> dict:
        return {"file": self.file, "kind": self.kind, "name": self.name, "model": self.model,
                "valid": self.valid,
                "errors": [d.to_json() for d in self.errors],
                "warnings": [d.to_json() for d in self.warnings],
                "notes": [d.to_json() for d in self.diagnostics if d.severity is Severity.NOTE],
                **self.summary}


def run_file_kind(text: str | None) -> str | None:
    """'scenario' or 'sweep' for a bgc file that is one (by its top-level keys), else None."""
    if text is None:
        return None
    keys = {line.split(":", 1)[0] for line in text.splitlines() if line[:1].isalpha() and ":" in line}
    if "bgc" not in keys:
        return None
    if "sweep" in keys:
        return "sweep"
    if "scenario" in keys:
        return "scenario"
    return None


def check_run_file(path: Path, kind: str, model_valid: dict | None = None) -> RunFileReport:
    """Check a scenario or sweep file. `model_valid`: resolved model path -> valid, for
    models this `bgc check` already reported (a broken model is then not compiled again)."""
    from .source import load_source
    report = RunFileReport(str(path), kind)
    doc, diags = load_source(path)
    report.doc = doc
    if doc is None or diags:
        report.diagnostics = diags
        return report
    data = doc.data if isinstance(doc.data, dict) else {}
    report.name = str(data.get(kind)) if data.get(kind) is not None else None
    scenario_rel = data.get("scenario") if kind == "sweep" else None
    scenario_path = path.parent / scenario_rel if isinstance(scenario_rel, str) else path
    model_rel = data.get("model") if kind == "scenario" else _model_of(scenario_path)
    if isinstance(model_rel, str):
        model_path = (scenario_path.parent / model_rel)
        report.model = str(model_path)
        if model_valid is not None and model_valid.get(_key(model_path)) is False:
            report.diagnostics.append(error(
                "BGC601", f"its model {model_rel} has errors (reported above); nothing of the "
                f"{kind} could be checked against it", doc.span(("model",) if kind == "scenario" else ("scenario",))))
            return report
    try:
        if kind == "scenario":
            _check_scenario(path, report)
        else:
            _check_sweep(path, report)
    except ModelError as exc:
        report.diagnostics += _located(exc, path, doc, kind)
    except BgcError as exc:  # a usage-type problem of the file (a sweep's unknown name, ...)
        where = doc.span(()) if doc is not None else None
        report.diagnostics.append(error("BGC601" if kind == "scenario" else "BGC801", str(exc), where))
    return report


def _key(p: Path) -> str:
    try:
        return str(Path(p).resolve())
    except OSError:
        return str(p)


def _model_of(scenario_path: Path):
    from .source import load_source
    doc, _ = load_source(scenario_path)
    data = doc.data if doc is not None and isinstance(doc.data, dict) else {}
    return data.get("model")


def _located(exc: ModelError, path: Path, doc, kind: str) -> list[Diagnostic]:
    """Errors of the model itself point at the `model:` line of the scenario (the model's own
    report shows them); the scenario's own errors keep their places."""
    own = _key(path)
    inside = [d for d in exc.diagnostics if d.span is None or not d.span.file or _key(Path(d.span.file)) == own]
    other = [d for d in exc.diagnostics if d not in inside]
    out = list(inside)
    errors = [d for d in other if d.severity is Severity.ERROR]
    if errors:
        first = errors[0]
        key = ("model",) if kind == "scenario" else ("scenario",)
        out.append(error("BGC601", f"its model does not compile: {first.code}: {first.message}"
                         + (f" ({first.span})" if first.span else "")
                         + (f", and {len(errors) - 1} more" if len(errors) > 1 else ""),
                         doc.span(key) if doc is not None else None))
    return out


def _check_scenario(path: Path, report: RunFileReport) -> None:
    from .simulate import prepare
    prep = prepare(path)
    report.diagnostics += list(prep.warnings)
    mod = prep.module
    report.summary = {"states": list(mod.STATES), "t_start": float(prep.t_eval[0]),
                      "t_end": float(prep.t_eval[-1]), "points": int(len(prep.t_eval)),
                      "recorded": len(prep.record)}


def _check_sweep(path: Path, report: RunFileReport) -> None:
    from .sweep import plan_from_file
    plan = plan_from_file(path)
    report.summary = {"design": plan.kind, "runs": plan.runs, "swept": list(plan.design),
                      "summaries": list(plan.summary), "t_end": float(plan.t_eval[-1])}
