"""Parameter sweeps and Monte Carlo: many runs of one scenario, one netCDF file.

    bgc: 1
    sweep: ride_map
    scenario: passive_quarter_car_road.yaml   # relative to this file
    grid:                                     # every combination; or list:, table:, random:
      ks: {from: 10000, to: 40000, num: 7}
      cs: [500, 1000, 2000, 4000]
    summary:
      body_acc_rms: {rms: body.e, divide_by: ms}
    record: [body.e, tyre.e]

A swept name is a parameter (`ks`), a state (`body.p`: its initial value), an input
(`v_road`: a constant, or a signal mapping) or a field of an input's signal mapping
(`v_road.amplitude`); `parameter:`, `initial:` and `input:` prefixes settle a name
that is several of these. Every run goes through `bgc.simulate.prepare` and
`run_prepared` with the model compiled once (the generated-module cache). Runs execute
serially, on a local process pool, or on a Dask cluster; each task carries the model,
scenario and table files it needs, so workers need bgc but no shared file system.
"""
from __future__ import annotations

import atexit
import csv
import datetime as _dt
import difflib
import hashlib
import math
import os
import shutil
import tempfile
import threading
from dataclasses import dataclass, field
from pathlib import Path
from typing import List, Literal, Union

import numpy as np
from pydantic import Field, ValidationError, model_validator

from .errors import BgcError, ModelError, UsageError, error
from .schema import Strict, _map_errors

SWEEP_SCHEMA_FILE = "bgc-sweep.schema.json"
STATS = ("rms", "mean", "max", "min", "absmax", "final")


# --------------------------------------------------------------------------- the sweep file


class Range(Strict):
    """`num` values from `from` to `to` (inclusive), evenly or (log: true) geometrically spaced."""

    from_: float = Field(alias="from")
    to: float
    num: int = Field(ge=1, le=100_000)
    log: bool = False

    @model_validator(mode="after")
    def _positive(self):
        if self.log and (self.from_ <= 0 or self.to <= 0):
            raise ValueError("a log range needs positive 'from' and 'to'")
        return self

    def values(self) -> list[float]:
        if self.log:
            return np.geomspace(self.from_, self.to, self.num).tolist()
        return np.linspace(self.from_, self.to, self.num).tolist()


Values = Union[Range, list[Union[float, str, dict]]]  # str, dict: whole input signals


class Draw(Strict):
    """One random distribution: exactly one of uniform [low, high], normal [mean, sd],
    lognormal [mu, sigma] (of the logarithm) or choice [v1, v2, ...]."""

    uniform: tuple[float, float] | None = None
    normal: tuple[float, float] | None = None
    lognormal: tuple[float, float] | None = None
    choice: list[float] | None = None

    @model_validator(mode="after")
    def _one(self):
        given = [k for k in ("uniform", "normal", "lognormal", "choice") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError("give exactly one of uniform, normal, lognormal, choice")
        if self.uniform is not None and not self.uniform[0] < self.uniform[1]:
            raise ValueError("uniform [low, high] needs low < high")
        for k in ("normal", "lognormal"):
            v = getattr(self, k)
            if v is not None and v[1] < 0:
                raise ValueError(f"{k} [.., sd] needs sd >= 0")
        if self.choice is not None and not self.choice:
            raise ValueError("choice needs at least one value")
        return self

    def sample(self, rng: np.random.Generator, n: int) -> list[float]:
        if self.uniform is not None:
            return rng.uniform(*self.uniform, size=n).tolist()
        if self.normal is not None:
            return rng.normal(*self.normal, size=n).tolist()
        if self.lognormal is not None:
            return rng.lognormal(*self.lognormal, size=n).tolist()
        return rng.choice(np.asarray(self.choice, dtype=float), size=n).tolist()


class Random(Strict):
    runs: int = Field(ge=1, le=1_000_000, description="number of runs")
    seed: int = Field(description="seed of numpy's default generator: the same seed gives the same draws")
    draw: dict[str, Draw] = Field(description="name -> distribution")


class Summary(Strict):
    """A number per run from one recorded signal: one statistic over the time of the run
    (rms and mean are time-weighted, trapezoidal), scaled by `scale` and divided by `divide_by`."""

    rms: str | None = None
    mean: str | None = None
    max: str | None = None
    min: str | None = None
    absmax: str | None = None
    final: str | None = None
    scale: float = 1.0
    divide_by: str | None = Field(None, description="a parameter (swept or not) to divide by")
    after: float | None = Field(None, ge=0, description="take the statistic over t >= after only "
                                "(leave out a start-up transient) [s]")
    unit: str | None = Field(None, description="unit of the result (default: the signal's, when not divided)")

    @model_validator(mode="after")
    def _one(self):
        given = [k for k in STATS if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError(f"give exactly one of {', '.join(STATS)}")
        return self

    @property
    def stat(self) -> tuple[str, str]:
        k = next(k for k in STATS if getattr(self, k) is not None)
        return k, getattr(self, k)


class SweepFile(Strict):
    """A bgc sweep file (format version 1)."""

    bgc: Literal[1]
    sweep: str = Field(description="sweep name; results go to outputs/<sweep>.nc by default")
    scenario: str = Field(description="scenario file, relative to this file")
    description: str | None = None
    grid: dict[str, Values] | None = Field(None, description="every combination; the first name varies slowest")
    list: dict[str, List[Union[float, str, dict]]] | None = Field(
        None, description="run i takes the i-th value of every name (lists of one length)")
    table: str | None = Field(None, description="CSV file (relative to this file): one run per row, "
                                                "a header row of names")
    random: Random | None = None
    summary: dict[str, Summary] = Field(default_factory=dict, description="per-run numbers stored as (run) variables")
    record: List[str] | None = Field(None, description="signals stored for every run (default: all recorded)")
    t_end: float | None = Field(None, gt=0, description="end time of every run [s]")
    output: str | None = Field(None, description="netCDF file (relative to the working directory)")

    @model_validator(mode="after")
    def _one_design(self):
        given = [k for k in ("grid", "list", "table", "random") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError("give exactly one of grid, list, table, random")
        if self.list is not None:
            lengths = {len(v) for v in self.list.values()}
            if len(lengths) > 1:
                raise ValueError(f"the lists of 'list' must have one length, got {sorted(lengths)}")
        return self


def sweep_json_schema() -> dict:
    schema = SweepFile.model_json_schema(by_alias=True)
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["$id"] = f"https://bgc.invalid/schemas/{SWEEP_SCHEMA_FILE}"
    schema["title"] = "bgc sweep file"
    return schema


def load_sweep(path: Path) -> SweepFile:
    from .source import load_source
    doc, diags = load_source(path)
    if doc is None or diags:
        raise ModelError(diags, doc)
    if not isinstance(doc.data, dict) or "sweep" not in doc.data:
        raise ModelError([error("BGC801", "not a sweep file (no 'sweep' key)", doc.span(()))], doc)
    try:
        return SweepFile.model_validate(doc.data)
    except ValidationError as exc:
        raise ModelError(_map_errors(doc, exc, (), SweepFile), doc) from None


# --------------------------------------------------------------------------- the runs


def design_from_grid(grid: dict) -> dict[str, list]:
    """Full factorial: the first name varies slowest (like nested loops in file order)."""
    names = list(grid)
    axes = [v.values() if isinstance(v, Range) else list(v) for v in grid.values()]
    if any(len(a) == 0 for a in axes):
        raise UsageError("a grid axis has no values")
    n = math.prod(len(a) for a in axes)
    out = {}
    for k, (name, a) in enumerate(zip(names, axes)):
        inner = math.prod(len(x) for x in axes[k + 1:])
        out[name] = [a[(i // inner) % len(a)] for i in range(n)]
    return out


def design_from_table(path: Path) -> dict[str, list]:
    try:
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
    except OSError as exc:
        raise UsageError(f"cannot read the table {path}: {exc.strerror}") from None
    if len(rows) < 2:
        raise UsageError(f"{path}: a table needs a header row and at least one run")
    header = [h.strip() for h in rows[0]]
    out: dict[str, list] = {h: [] for h in header}
    for i, row in enumerate(rows[1:], start=2):
        if not any(c.strip() for c in row):
            continue
        if len(row) != len(header):
            raise UsageError(f"{path}:{i}: {len(row)} values for {len(header)} columns")
        for h, c in zip(header, row):
            try:
                v = float(c)
            except ValueError:
                raise UsageError(f"{path}:{i}: column '{h}': '{c}' is not a number") from None
            if not math.isfinite(v):
                raise UsageError(f"{path}:{i}: column '{h}': the value must be finite")
            out[h].append(v)
    return out


def design_from_random(r: Random) -> dict[str, list]:
    rng = np.random.default_rng(r.seed)
    return {name: d.sample(rng, r.runs) for name, d in r.draw.items()}  # file order: reproducible


@dataclass(frozen=True)
class Target:
    """What a swept name sets: a parameter, an initial state, an input, or a field of an input."""

    name: str
    kind: str          # parameter | initial | input | input_field
    key: str           # parameter/state/input name
    field: str = ""    # for input_field
    unit: str = ""


def resolve(name: str, mod, scenario_inputs: dict) -> Target:
    """Which model variable a swept name sets (see the module docstring)."""
    prefix, _, rest = name.partition(":")
    params, states, inputs = list(mod.PARAMETERS), list(mod.STATES), list(mod.INPUTS)
    punits = dict(zip(mod.PARAMETERS, getattr(mod, "PARAMETER_UNITS", [""] * len(params))))
    if rest:
        if prefix == "parameter" and rest in params:
            return Target(name, "parameter", rest, unit=punits.get(rest) or "")
        if prefix == "initial" and rest in states:
            return Target(name, "initial", rest)
        if prefix == "input":
            if rest in inputs:
                return Target(name, "input", rest)
            base, _, fld = rest.rpartition(".")
            if base in inputs:
                return _input_field(name, base, fld, scenario_inputs)
        if prefix in ("parameter", "initial", "input"):
            known = {"parameter": params, "initial": states, "input": inputs}[prefix]
            raise UsageError(f"sweep: '{name}': {mod.MODEL} has no {prefix} '{rest}'" + _close(rest, known))
        raise UsageError(f"sweep: '{name}': unknown prefix '{prefix}:' (use parameter:, initial: or input:)")
    kinds = [k for k, names in (("parameter", params), ("initial", states), ("input", inputs)) if name in names]
    if len(kinds) > 1:
        raise UsageError(f"sweep: '{name}' is both {' and '.join(kinds)}: write "
                         + " or ".join(f"'{k}:{name}'" for k in kinds))
    if kinds:
        return Target(name, kinds[0], name, unit=punits.get(name) or "" if kinds[0] == "parameter" else "")
    base, _, fld = name.rpartition(".")
    if base in inputs:
        return _input_field(name, base, fld, scenario_inputs)
    raise UsageError(f"sweep: '{name}' is not a parameter, state or input of {mod.MODEL}"
                     + _close(name, params + states + inputs))


def _input_field(name, base, fld, scenario_inputs) -> Target:
    spec = scenario_inputs.get(base)
    if not isinstance(spec, dict) or "type" not in spec:
        raise UsageError(f"sweep: '{name}': the scenario does not give input '{base}' as a signal mapping "
                         "whose field could be varied")
    return Target(name, "input_field", base, fld)


def _close(name, known) -> str:
    c = difflib.get_close_matches(name, list(known), n=1)
    return f"; did you mean '{c[0]}'?" if c else ""


# --------------------------------------------------------------------------- one task


@dataclass(frozen=True)
class Bundle:
    """The files a run needs (scenario, model, submodels, tables), relative to one root."""

    key: str
    files: tuple[tuple[str, bytes], ...]
    scenario: str   # relative path of the scenario file


_DIRS: dict[str, Path] = {}
_DIRS_LOCK = threading.Lock()


def _cleanup_dirs() -> None:
    for d in list(_DIRS.values()):
        shutil.rmtree(d, ignore_errors=True)
    _DIRS.clear()


atexit.register(_cleanup_dirs)
_FINALIZER: list = []  # pool workers end without atexit: multiprocessing's finaliser removes their copies


def _materialise(bundle: Bundle) -> Path:
    """The bundle's files in a folder of this process (made once per process)."""
    with _DIRS_LOCK:
        root = _DIRS.get(bundle.key)
        if root is None:
            root = Path(tempfile.mkdtemp(prefix="bgc-sweep-"))
            for rel, data in bundle.files:
                p = root / rel
                p.parent.mkdir(parents=True, exist_ok=True)
                p.write_bytes(data)
            _DIRS[bundle.key] = root
            if not _FINALIZER:
                import multiprocessing.util
                _FINALIZER.append(multiprocessing.util.Finalize(None, _cleanup_dirs, exitpriority=10))
        return root


@dataclass
class RunOutput:
    index: int
    status: str                     # success | failed | interrupted | not run
    message: str
    t_failed: float = math.nan
    time: np.ndarray | None = None
    signals: dict = field(default_factory=dict)   # name -> values
    meta: dict = field(default_factory=dict)      # name -> (unit, description, kind), first run only
    nfev: int = 0


def run_task(bundle: Bundle, index: int, scenario_yaml: str | None, overrides: dict, t_end,
             record: tuple[str, ...] | None, want_meta: bool) -> RunOutput:
    """One run of the sweep; never raises for a failure of the run itself."""
    from .simulate import prepare, run_prepared
    root = _materialise(bundle)
    spath = root / bundle.scenario
    variant = None
    try:
        if scenario_yaml is not None:
            # next to the base scenario, so its relative model and table paths still hold
            variant = spath.with_name(f".{spath.stem}.run{index}.{os.getpid()}.{threading.get_ident()}.yaml")
            variant.write_text(scenario_yaml, encoding="utf-8")
        prep = prepare(variant or spath, overrides, t_end)
        result, outcome = run_prepared(prep)
    except BgcError as exc:
        return RunOutput(index, "failed", f"{type(exc).__name__}: {exc}")
    except Exception as exc:  # noqa: BLE001 - one bad run must not end the sweep
        return RunOutput(index, "failed", f"internal error: {type(exc).__name__}: {exc}")
    finally:
        if variant is not None:
            variant.unlink(missing_ok=True)
    keep = [s for s in result.signals if record is None or s.name in record]
    out = RunOutput(index, outcome.status, outcome.message, float(outcome.t_failed), np.asarray(result.time),
                    {s.name: np.asarray(s.values) for s in keep}, nfev=int(outcome.nfev))
    if want_meta:
        out.meta = {s.name: (s.unit, s.description, s.kind) for s in keep}
    return out


# --------------------------------------------------------------------------- the sweep


@dataclass
class SweepPlan:
    name: str
    scenario_path: Path
    bundle: Bundle
    design: dict[str, list]         # swept name -> one value per run
    targets: dict[str, Target]
    base_data: dict
    t_end: float | None
    t_eval: np.ndarray
    record: tuple[str, ...] | None
    summary: dict[str, Summary]
    module: object
    parameters: dict[str, tuple[float, str]]
    model_sha256: str
    kind: str                       # grid | list | table | random
    grid_axes: tuple[str, ...] = ()
    source: str = ""                # the sweep file, if any

    @property
    def runs(self) -> int:
        return len(next(iter(self.design.values()))) if self.design else 0

    def task(self, i: int) -> tuple:
        import yaml
        overrides, data, changed = {}, None, False
        for name, values in self.design.items():
            t, v = self.targets[name], values[i]
            if t.kind == "parameter":
                overrides[t.key] = float(v)
                continue
            if data is None:
                import copy
                data = copy.deepcopy(self.base_data)
            changed = True
            if t.kind == "initial":
                data.setdefault("initial", {})[t.key] = float(v)
            elif t.kind == "input":
                data.setdefault("inputs", {})[t.key] = v if isinstance(v, (dict, str)) else float(v)
            else:
                data["inputs"][t.key] = {**data["inputs"][t.key], t.field: float(v)}
        text = yaml.safe_dump(data, sort_keys=False) if changed else None
        return (self.bundle, i, text, overrides, self.t_end, self.record, i == 0)


def _bundle(scenario_path: Path, data: dict, extra: list[Path]) -> Bundle:
    from .passes.elaborate import definition_files
    model = (scenario_path.parent / str(data.get("model", ""))).resolve()
    files = [scenario_path.resolve(), model]
    if model.exists() and b"instances:" in model.read_bytes():
        files += [Path(p).resolve() for p in definition_files(model)]
    for spec in (data.get("inputs") or {}).values():
        if isinstance(spec, dict) and isinstance(spec.get("csv"), str):
            files.append((scenario_path.parent / spec["csv"]).resolve())
    files += [p.resolve() for p in extra]
    files = [f for f in dict.fromkeys(files) if f.is_file()]
    root = Path(os.path.commonpath([str(f.parent) for f in files]))
    pairs = tuple((str(f.relative_to(root)), f.read_bytes()) for f in files)
    key = hashlib.sha256(b"".join(r.encode() + b"\0" + d + b"\0" for r, d in pairs)).hexdigest()[:20]
    return Bundle(key, pairs, str(scenario_path.resolve().relative_to(root)))


def plan_sweep(scenario_path, design: dict[str, list], kind: str, *, name: str | None = None,
               summary: dict | None = None, record=None, t_end: float | None = None,
               grid_axes=(), source: str = "") -> SweepPlan:
    """Check a sweep against its scenario and model (compiling the model once) before any run."""
    import yaml

    from .simulate import prepare
    scenario_path = Path(scenario_path)
    if not scenario_path.is_file():
        raise UsageError(f"no such scenario file: {scenario_path}")
    if not design:
        raise UsageError("the sweep varies nothing: give a grid, list, table or random draws")
    lengths = {k: len(v) for k, v in design.items()}
    if len(set(lengths.values())) != 1:
        raise UsageError(f"every swept name needs one value per run, got {lengths}")
    if next(iter(lengths.values())) == 0:
        raise UsageError("the sweep has no runs")
    prep = prepare(scenario_path, None, t_end)     # validates the scenario; compiles the model once
    mod = prep.module
    base = yaml.safe_load(scenario_path.read_text(encoding="utf-8"))
    targets = {n: resolve(n, mod, base.get("inputs") or {}) for n in design}
    for n, t in targets.items():
        bad = [v for v in design[n] if isinstance(v, bool) or not isinstance(v, (int, float))]
        if t.kind != "input" and bad:
            raise UsageError(f"sweep: '{n}' ({t.kind}) takes numbers, got {bad[0]!r}")
        if any(isinstance(v, float) and not math.isfinite(v) for v in design[n]):
            raise UsageError(f"sweep: '{n}': values must be finite")
    recorded = list(getattr(prep, "record", None) or [])

    def check_recorded(sig: str, what: str) -> None:
        # audit.* signals come with the energy audit, not from the record list
        if recorded and sig not in recorded and not sig.startswith("audit."):
            raise UsageError(f"{what}: the scenario does not record '{sig}'" + _close(sig, recorded))

    if record is not None:
        record = tuple(record)
        for r in record:
            check_recorded(r, "record")
    summary = dict(summary or {})
    for sname, s in summary.items():
        _, sig = s.stat
        check_recorded(sig, f"summary '{sname}'")
        if s.divide_by is not None and s.divide_by not in mod.PARAMETERS:
            raise UsageError(f"summary '{sname}': divide_by '{s.divide_by}' is not a parameter"
                             + _close(s.divide_by, mod.PARAMETERS))
        if record is not None and sig not in record:
            record = record + (sig,)
    units = dict(zip(mod.PARAMETERS, getattr(mod, "PARAMETER_UNITS", [""] * len(mod.PARAMETERS))))
    plan = SweepPlan(name or base.get("scenario", scenario_path.stem), scenario_path,
                     _bundle(scenario_path, base, []), design, targets, base, t_end, prep.t_eval, record,
                     summary, mod, {k: (v, units.get(k) or "") for k, v in zip(mod.PARAMETERS, prep.params)},
                     str(getattr(prep, "model_sha256", "")), kind, tuple(grid_axes), source)
    return plan


def plan_from_file(path) -> SweepPlan:
    path = Path(path)
    sf = load_sweep(path)
    if sf.grid is not None:
        design, kind, axes = design_from_grid(sf.grid), "grid", tuple(sf.grid)
    elif sf.list is not None:
        design, kind, axes = dict(sf.list), "list", ()
    elif sf.table is not None:
        design, kind, axes = design_from_table(path.parent / sf.table), "table", ()
    else:
        design, kind, axes = design_from_random(sf.random), "random", ()
    return plan_sweep(path.parent / sf.scenario, design, kind, name=sf.sweep, summary=sf.summary,
                      record=sf.record, t_end=sf.t_end, grid_axes=axes, source=str(path))


def execute(plan: SweepPlan, jobs: int | None = None, scheduler: str | None = None,
            progress=None) -> tuple[list[RunOutput], str]:
    """Run every task: serially (jobs=1), on a process pool (default: all cores) or on the
    Dask cluster at `scheduler`. Ctrl-C keeps the finished runs (the others: 'not run')."""
    tasks = [plan.task(i) for i in range(plan.runs)]
    done: dict[int, RunOutput] = {}
    interrupted = False

    def collect(out: RunOutput):
        done[out.index] = out
        if progress is not None:
            progress(len(done), len(tasks))

    if scheduler:
        try:
            from distributed import Client, as_completed
        except ImportError:
            raise UsageError("--scheduler needs dask.distributed: pip install 'bgc[sweep]'") from None
        how = f"dask cluster at {scheduler}"
        try:
            client = Client(scheduler, timeout="20s")
        except (OSError, TimeoutError) as exc:
            raise UsageError(f"cannot reach the Dask scheduler at {scheduler}: {exc}") from None
        futures = [client.submit(run_task, *t, pure=False) for t in tasks]
        try:
            for fut in as_completed(futures):
                collect(fut.result())
        except KeyboardInterrupt:
            interrupted = True
            client.cancel(futures)
        finally:
            client.close()
    else:
        jobs = jobs or os.cpu_count() or 1
        if jobs <= 1 or len(tasks) == 1:
            how = "serial"
            try:
                for t in tasks:
                    collect(run_task(*t))
                    if done[t[1]].status == "interrupted":  # Ctrl-C inside the solver ends that run only
                        raise KeyboardInterrupt
            except KeyboardInterrupt:
                interrupted = True
        else:
            from concurrent.futures import ProcessPoolExecutor, as_completed as done_first
            jobs = min(jobs, len(tasks))
            how = f"process pool of {jobs}"
            pool = ProcessPoolExecutor(max_workers=jobs)
            futures = [pool.submit(run_task, *t) for t in tasks]
            try:
                for fut in done_first(futures):
                    collect(fut.result())
            except KeyboardInterrupt:
                interrupted = True
                for f in futures:
                    f.cancel()
            finally:
                pool.shutdown(wait=not interrupted, cancel_futures=True)
    _cleanup_dirs()  # this process's copies (serial runs, in-process Dask workers)
    outs = [done.get(i) or RunOutput(i, "not run", "interrupted before this run" if interrupted else "no result")
            for i in range(len(tasks))]
    return outs, how


# --------------------------------------------------------------------------- the file


def summarise(s: Summary, t: np.ndarray, y: np.ndarray | None, divisor: float) -> float:
    if y is None or len(y) == 0 or not np.all(np.isfinite(y)):
        return math.nan
    if s.after is not None:
        keep = t >= s.after
        t, y = t[keep], y[keep]
        if len(y) == 0:
            return math.nan
    stat, _ = s.stat
    if stat in ("rms", "mean"):
        span = t[-1] - t[0]
        if len(t) < 2 or span <= 0:
            v = float(np.sqrt(np.mean(y ** 2))) if stat == "rms" else float(np.mean(y))
        elif stat == "rms":
            v = math.sqrt(float(np.trapezoid(y * y, t)) / span)
        else:
            v = float(np.trapezoid(y, t)) / span
    elif stat == "max":
        v = float(np.max(y))
    elif stat == "min":
        v = float(np.min(y))
    elif stat == "absmax":
        v = float(np.max(np.abs(y)))
    else:
        v = float(y[-1])
    return v * s.scale / divisor


def to_dataset(plan: SweepPlan, outs: list[RunOutput], how: str):
    """The sweep as an xarray Dataset: signals (run, time), swept values and summaries (run)."""
    import xarray as xr

    from . import __version__
    n, T = plan.runs, plan.t_eval
    meta = next((o.meta for o in outs if o.meta), None)
    if meta is None:  # the first run failed before recording: take names from any run
        meta = {k: ("", "", "") for o in outs for k in o.signals}
    data = {}
    for name, (unit, desc, kind) in meta.items():
        arr = np.full((n, len(T)), np.nan)
        for o in outs:
            if name in o.signals and o.time is not None:
                k = len(o.time)
                arr[o.index, :k] = o.signals[name][:k]
        data[name] = (("run", "time"), arr, {"units": unit, "long_name": desc or name, "description": desc,
                                              "bgc_kind": kind})
    status = [o.status for o in outs]
    coords = {"run": ("run", np.arange(n)), "time": ("time", T, {"units": "s"})}
    for name, values in plan.design.items():
        t = plan.targets[name]
        if all(isinstance(v, (int, float)) for v in values):
            coords[name] = ("run", np.asarray(values, dtype=float),
                            {"units": t.unit, "bgc_sweep": t.kind, "long_name": f"{t.kind} {t.key}"
                             + (f".{t.field}" if t.field else "")})
        else:  # whole input signals: their description, one per run
            import json
            coords[name] = ("run", np.asarray([json.dumps(v, sort_keys=True) for v in values], dtype=object),
                            {"bgc_sweep": t.kind})
    data["success"] = ("run", np.asarray([s == "success" for s in status], dtype=np.int8),
                       {"long_name": "1 when the run reached its end time", "units": "1"})
    data["status"] = ("run", np.asarray(status, dtype=object), {"long_name": "success, failed, interrupted or not run"})
    data["message"] = ("run", np.asarray([o.message for o in outs], dtype=object), {"long_name": "solver message"})
    data["t_failed"] = ("run", np.asarray([o.t_failed for o in outs]), {"units": "s"})
    data["nfev"] = ("run", np.asarray([o.nfev for o in outs], dtype=np.int64), {"long_name": "rhs evaluations"})
    for sname, s in plan.summary.items():
        _, sig = s.stat
        vals = []
        for o in outs:
            div = 1.0
            if s.divide_by:
                div = (float(plan.design[s.divide_by][o.index]) if s.divide_by in plan.design
                       else plan.parameters[s.divide_by][0])
            y = o.signals.get(sig) if o.status == "success" else None
            vals.append(summarise(s, o.time if o.time is not None else T, y, div))
        unit = s.unit
        if unit is None:
            u_sig = meta.get(sig, ("",))[0]
            u_par = plan.parameters.get(s.divide_by, (0, ""))[1] if s.divide_by else ""
            unit = f"({u_sig})/({u_par})" if u_sig and u_par else u_sig if not s.divide_by else ""
        data[sname] = ("run", np.asarray(vals), {"units": unit, "long_name": f"{s.stat[0]} of {sig}"
                                                 + (f" / {s.divide_by}" if s.divide_by else "")
                                                 + (f" (t >= {s.after:g} s)" if s.after is not None else "")})
    mod = plan.module
    attrs = {"Conventions": "bgc-sweep-1", "title": f"bgc sweep {plan.name}", "bgc_version": __version__,
             "sweep": plan.name, "sweep_file": plan.source, "design": plan.kind,
             "swept": " ".join(plan.design), "grid_axes": " ".join(plan.grid_axes),
             "model": str(getattr(mod, "MODEL", "")), "model_sha256": plan.model_sha256, "scenario_file": str(plan.scenario_path),
             "executor": how, "runs": n, "runs_failed": sum(s != "success" for s in status),
             "success": int(all(s == "success" for s in status)),
             "created": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")}
    for k, (v, u) in plan.parameters.items():
        if k not in plan.design:
            attrs[f"parameter_{k}"] = float(v)
    return xr.Dataset(data, coords=coords, attrs=attrs)


def write_sweep(ds, path) -> Path:
    """Write atomically (temporary file in the same folder, then rename)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        ds.to_netcdf(tmp, engine="h5netcdf", invalid_netcdf=False)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def default_output(plan: SweepPlan) -> Path:
    return Path("outputs") / f"{plan.name}.nc"


def sweep(plan: SweepPlan, output=None, jobs: int | None = None, scheduler: str | None = None, progress=None):
    """Run the plan and write one netCDF file; returns (path, dataset)."""
    try:
        import xarray  # noqa: F401
        import h5netcdf  # noqa: F401
    except ImportError:
        raise UsageError("bgc sweep writes netCDF with xarray and h5netcdf: pip install 'bgc[sweep]'") from None
    outs, how = execute(plan, jobs, scheduler, progress)
    ds = to_dataset(plan, outs, how)
    return write_sweep(ds, output or default_output(plan)), ds


if __name__ == "__main__":  # python -m bgc.sweep: print the sweep-file JSON Schema
    from .schema import schema_text
    print(schema_text(sweep_json_schema()), end="")
