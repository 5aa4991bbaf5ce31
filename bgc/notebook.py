"""The Python API for notebooks and scripts: `bgc.load`, `bgc.check`, `bgc.simulate`, `bgc.linearize`.

    import bgc
    qc = bgc.load("models/quarter_car.yaml")
    run = bgc.simulate(qc, {"inputs": {"v_road": 0.1}, "time": {"end": 1}}, ks=20000)
    run.to_xarray(), run.to_dataframe()
    lin = bgc.linearize(qc)
    lin.to_control(), lin.to_scipy()

A scenario may be a file or a dict with the keys of a scenario file (`bgc`,
`scenario` and `model` may be left out). Nothing is written unless asked
(`output=` or `Results.save`). pandas, xarray and python-control are imported
only by the methods that need them.
"""
from __future__ import annotations

import contextlib
import math
import re
import tempfile
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

__all__ = ["Model", "Results", "Linearization", "load", "check", "simulate", "linearize"]


# --------------------------------------------------------------------------- models


@dataclass(frozen=True)
class Model:
    """A model file that checked without errors: its structure, states, parameters and inputs."""

    path: Path
    report: object  # bgc.api.CheckReport

    @property
    def name(self) -> str:
        return self.report.graph.name

    @property
    def states(self) -> tuple[str, ...]:
        return tuple(self.report.states)

    @property
    def parameters(self) -> dict[str, float]:
        return {p.name: p.value for p in self.report.graph.parameters}

    @property
    def inputs(self) -> tuple[str, ...]:
        return tuple(u.name for u in self.report.graph.inputs)

    @property
    def warnings(self) -> list:
        return self.report.warnings

    def __repr__(self) -> str:
        return (f"<bgc.Model {self.name!r} from {self.path}: {len(self.states)} states, "
                f"{len(self.parameters)} parameters, inputs {list(self.inputs)}>")


def load(path: str | Path) -> Model:
    """Check a model file; raises ModelError (every diagnostic, file:line:col) if it has errors."""
    from .api import check_model
    from .errors import ModelError, UsageError
    path = Path(path)
    if not path.is_file():
        raise UsageError(f"no such model file: {path}")
    report = check_model(path)
    if not report.valid:
        raise ModelError(report.diagnostics, report.doc)
    return Model(path, report)


def check(paths, preferred: str = "integral"):
    """The CheckReport of one model file (`.valid`, `.states`, `.errors`, `.to_json()`);
    a list of reports for a folder or a list of files."""
    from . import api
    reports = api.check(paths, preferred)
    if isinstance(paths, (str, Path)) and not Path(paths).is_dir():
        return reports[0]
    return reports


def _model_path(model) -> Path | None:
    if model is None:
        return None
    if isinstance(model, Model):
        return model.path
    if isinstance(model, (str, Path)):
        return Path(model)
    raise TypeError(f"model must be a bgc.Model or a path, not {type(model).__name__}")


# --------------------------------------------------------------------------- scenarios


def _absolute_csv(inputs: dict) -> dict:
    """CSV tables named in a scenario dict are relative to the working directory."""
    out = {}
    for k, v in inputs.items():
        if isinstance(v, dict) and isinstance(v.get("csv"), str):
            v = {**v, "csv": str(Path(v["csv"]).resolve())}
        out[k] = v
    return out


@contextlib.contextmanager
def scenario_file(model, scenario, t_end: float | None = None):
    """A scenario file for `bgc.simulate.prepare`: the file given, or a dict written to a
    temporary folder that is removed afterwards. Yields (path, name shown in provenance)."""
    import yaml

    from .errors import ModelError, Span, UsageError
    mpath = _model_path(model)
    if isinstance(scenario, (str, Path)):
        spath = Path(scenario)
        if not spath.is_file():
            raise UsageError(f"no such scenario file: {spath}")
        if mpath is not None:
            from .scenario import load_scenario
            sc, _, _ = load_scenario(spath)
            if sc is not None and (spath.parent / sc.model).resolve() != mpath.resolve():
                raise UsageError(f"scenario {spath} is for model {sc.model}, not {mpath}")
        yield spath, str(spath)
        return
    if scenario is None:
        scenario = {}
    if not isinstance(scenario, dict):
        raise TypeError(f"scenario must be a dict or a path, not {type(scenario).__name__}")
    if mpath is None:
        raise UsageError("a scenario given as a dict needs the model")
    if not mpath.is_file():
        raise UsageError(f"no such model file: {mpath}")
    data = dict(scenario)
    data.setdefault("bgc", 1)
    data.setdefault("scenario", mpath.stem)
    data["model"] = str(mpath.resolve())
    if "time" not in data:
        if t_end is None:
            raise UsageError("give the scenario a 'time' entry ({'time': {'end': 2.0}}) or pass t_end=")
        data["time"] = {"end": float(t_end)}
    if isinstance(data.get("inputs"), dict):
        data["inputs"] = _absolute_csv(data["inputs"])
    with tempfile.TemporaryDirectory(prefix="bgc-scenario-") as tmp:
        spath = Path(tmp) / "scenario.yaml"
        spath.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
        try:
            yield spath, "(scenario given as a dict)"
        except ModelError as exc:
            # the temporary file is gone: point at the dict, not at a line of it
            raise ModelError([replace(d, span=Span("scenario dict")) if d.span and d.span.file == str(spath)
                              else d for d in exc.diagnostics]) from None


def _overrides(parameters: dict | None, kw: dict) -> dict[str, float]:
    from .errors import UsageError
    out = {**(parameters or {}), **kw}
    for k, v in out.items():
        try:
            out[k] = float(v)
        except (TypeError, ValueError):
            raise UsageError(f"parameter {k}: {v!r} is not a number") from None
        if not math.isfinite(out[k]):
            raise UsageError(f"parameter {k}: the value must be finite, got {v!r}")
    return out


# --------------------------------------------------------------------------- results


class Results:
    """What one simulation run produced: signals against time, parameters and provenance."""

    def __init__(self, result, path: Path | None = None):
        self.raw = result   # bgc.results.SimulationResult
        self.path = path    # the file written, if any

    @property
    def time(self) -> np.ndarray:
        return self.raw.time

    @property
    def names(self) -> list[str]:
        return self.raw.names()

    @property
    def parameters(self) -> dict[str, float]:
        return {k: v for k, (v, _) in self.raw.parameters.items()}

    @property
    def provenance(self) -> dict:
        return self.raw.provenance

    @property
    def success(self) -> bool:
        return self.raw.provenance.get("status", "success") == "success"

    @property
    def energy_balance(self) -> dict | None:
        return self.raw.energy_balance

    def __getitem__(self, name: str) -> np.ndarray:
        return self.raw.signal(name).values

    def __contains__(self, name: str) -> bool:
        return name in self.names

    def unit(self, name: str) -> str:
        return self.raw.signal(name).unit

    def save(self, path) -> Path:
        """Write the HDF5 (netCDF-4) results file, atomically."""
        from .results import write_results
        self.path = write_results(self.raw, path)
        return self.path

    def to_xarray(self):
        """An xarray Dataset laid out like the results file opened with xarray."""
        try:
            import xarray as xr
        except ImportError:  # pragma: no cover - optional extra
            raise ImportError("to_xarray needs xarray: pip install 'bgc[notebook]'") from None
        r = self.raw
        coord = r.coordinate
        data = {s.name: (coord, s.values, {"units": s.unit, "long_name": s.description or s.name,
                                           "description": s.description, "bgc_kind": s.kind})
                for s in r.signals}
        attrs = {k: (v if isinstance(v, (str, int, float, np.number)) and not isinstance(v, bool) else str(v))
                 for k, v in r.provenance.items()}
        if r.energy_balance:
            attrs.update({f"energy_{k}": v for k, v in r.energy_balance.items()})
        return xr.Dataset(data, coords={coord: (coord, r.time, {"units": r.coordinate_unit})}, attrs=attrs)

    def to_dataframe(self):
        """A pandas DataFrame: one column per signal, indexed by time; units in `df.attrs['units']`."""
        try:
            import pandas as pd
        except ImportError:  # pragma: no cover - optional extra
            raise ImportError("to_dataframe needs pandas: pip install 'bgc[notebook]'") from None
        r = self.raw
        df = pd.DataFrame({s.name: s.values for s in r.signals},
                          index=pd.Index(r.time, name=r.coordinate))
        df.attrs["units"] = {s.name: s.unit for s in r.signals}
        return df

    def __repr__(self) -> str:
        p = self.raw.provenance
        span = f"t = {self.time[0]:.6g} … {self.time[-1]:.6g} s" if len(self.time) else "no points"
        return (f"<bgc.Results {p.get('scenario', '')!r}: {p.get('status', '?')}, {len(self.time)} points "
                f"({span}), {len(self.names)} signals>")


def simulate(model=None, scenario=None, *, t_end: float | None = None, output=None,
             parameters: dict | None = None, **overrides) -> Results:
    """Simulate MODEL (a bgc.Model or a model path) under SCENARIO (a dict or a scenario file).

    Keyword arguments override parameters (`ks=20000`); names that are not Python
    identifiers (`front.mu`) go in `parameters={...}`. Results are written only when
    `output` is given. A failed run raises SimulationError whose `.result` is the
    Results computed up to the failure.
    """
    from .errors import SimulationError
    from .simulate import prepare, run_prepared
    if model is None and scenario is None:
        raise TypeError("simulate needs a model, a scenario or both")
    with scenario_file(model, scenario, t_end) as (spath, shown):
        prep = prepare(spath, _overrides(parameters, overrides), t_end)
        result, outcome = run_prepared(prep)
        if not isinstance(scenario, (str, Path)):
            result.provenance["scenario_file"] = shown
    out = Results(result)
    if output is not None:
        out.save(output)
    if outcome.status != "success":
        raise SimulationError(f"simulation {outcome.status}: {outcome.message}", out)
    return out


# --------------------------------------------------------------------------- linear models


def legal_names(names) -> dict[str, str]:
    """bgc names → names python-control accepts (no '.', identifiers), unique; order kept."""
    out: dict[str, str] = {}
    used: set[str] = set()
    for n in names:
        if n in out:
            continue
        base = re.sub(r"\W", "_", n) or "_"
        if base[0].isdigit():
            base = "_" + base
        legal, k = base, 2
        while legal in used:
            legal, k = f"{base}_{k}", k + 1
        used.add(legal)
        out[n] = legal
    return out


class Linearization:
    """ẋ ≈ A δx + B δu, y ≈ C δx + D δu at an operating point, named by the model's variables."""

    def __init__(self, lm, model: str = ""):
        self.linear_model = lm  # bgc.analysis.linear.LinearModel
        self.model = model
        self.names = legal_names(list(lm.states) + list(lm.inputs) + list(lm.outputs))

    A = property(lambda self: self.linear_model.A)
    B = property(lambda self: self.linear_model.B)
    C = property(lambda self: self.linear_model.C)
    D = property(lambda self: self.linear_model.D)
    states = property(lambda self: self.linear_model.states)
    inputs = property(lambda self: self.linear_model.inputs)
    outputs = property(lambda self: self.linear_model.outputs)
    point = property(lambda self: self.linear_model.point)

    def eigenvalues(self) -> np.ndarray:
        return self.linear_model.eigenvalues()

    def modes(self) -> list[dict]:
        return self.linear_model.modes()

    def transfer_function(self, output: str, input: str, derivative: int = 0):
        return self.linear_model.transfer_function(output, input, derivative)

    def to_scipy(self):
        """scipy.signal.StateSpace (continuous time)."""
        from scipy.signal import StateSpace
        return StateSpace(self.A, self.B, self.C, self.D)

    def to_control(self):
        """python-control StateSpace with named states, inputs and outputs; `self.names`
        maps each bgc name to the legal name used (dots become underscores)."""
        try:
            import control
        except ImportError:  # pragma: no cover - optional extra
            raise ImportError("to_control needs python-control: pip install 'bgc[notebook]'") from None
        n = self.names
        return control.ss(self.A, self.B, self.C, self.D,
                          states=[n[x] for x in self.states], inputs=[n[u] for u in self.inputs],
                          outputs=[n[y] for y in self.outputs], name=legal_names([self.model or "bgc"])[
                              self.model or "bgc"])

    def __repr__(self) -> str:
        return (f"<bgc.Linearization of {self.model!r}: {len(self.states)} states, inputs {list(self.inputs)}, "
                f"outputs {list(self.outputs)}>")


def linearize(model=None, scenario=None, *, at: dict | None = None, inputs=None, outputs=None,
              parameters: dict | None = None, **overrides) -> Linearization:
    """Linearise MODEL at the operating point `at` (states, inputs; default 0), or at the
    start of SCENARIO (a dict or a file) when one is given."""
    from . import api
    from .errors import UsageError
    params = _overrides(parameters, overrides)
    point = [f"{k}={float(v)!r}" for k, v in (at or {}).items()]
    if scenario is None:
        mpath = _model_path(model)
        if mpath is None:
            raise TypeError("linearize needs a model, a scenario or both")
        if not mpath.is_file():
            raise UsageError(f"no such model file: {mpath}")
        lm = api.linearize(mpath, None, point, params, inputs, outputs)
        return Linearization(lm, mpath.stem if not isinstance(model, Model) else model.name)
    with scenario_file(model, scenario, t_end=1.0) as (spath, _):
        from .scenario import load_scenario
        sc, _, _ = load_scenario(spath)
        mpath = (spath.parent / sc.model) if sc is not None else _model_path(model)
        lm = api.linearize(mpath, spath, point, params, inputs, outputs)
    return Linearization(lm, Path(mpath).stem)
