"""Generated module + scenario → SimulationResult (scipy.integrate).

The integrator is driven step by step (scipy's OdeSolver classes) rather than
through solve_ivp, so that a failure or Ctrl-C keeps every point computed so
far, and so that it restarts at every known discontinuity of the inputs.
With the energy audit on, two quadrature states integrate the power supplied
by sources and dissipated by R elements alongside the model's states.
"""
from __future__ import annotations

import datetime as _dt
import hashlib
import json
import math
import sys
import time as _time
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy import integrate

from . import __version__
from .errors import ModelError, SimulationError, UsageError, error
from .inputs import InputSignal, make_signal
from .scenario import ScenarioFile, load_scenario

METHODS = {"RK45": integrate.RK45, "DOP853": integrate.DOP853, "Radau": integrate.Radau,
           "BDF": integrate.BDF, "LSODA": integrate.LSODA}
IMPLICIT = {"Radau", "BDF", "LSODA"}
DEFAULT_POINTS = 1001


@dataclass
class Outcome:
    t: np.ndarray
    y: np.ndarray            # (n_y, m)
    status: str              # success | failed | interrupted
    message: str
    t_failed: float = math.nan
    nfev: int = 0
    njev: int = 0
    nlu: int = 0
    steps: int = 0


def output_grid(t0: float, t1: float, dt: float | None, points: int | None) -> np.ndarray:
    if dt is not None:
        n = int(math.floor((t1 - t0) / dt + 1e-9))
        grid = t0 + dt * np.arange(n + 1)
        if t1 - grid[-1] > 1e-9 * max(1.0, abs(t1)):
            grid = np.append(grid, t1)
        return grid
    return np.linspace(t0, t1, points or DEFAULT_POINTS)


class Hybrid:
    """Discrete variables of a generated module, with its sampled controllers and events.

    The solver sees u = (inputs at t) + discrete values; controllers run at their sample
    times (all updates of one sample computed from the values before it), events when
    their guard crosses zero. `history` records every change for the results.
    """

    def __init__(self, mod, params, scalars, t0: float, t_end: float):
        self.mod, self.p, self.scalars = mod, tuple(params), scalars
        self.d = list(getattr(mod, "DISCRETE_INITIAL", ()))
        self.n = len(mod.STATES)
        self.history = [(t0, tuple(self.d))]
        self.names = tuple(getattr(mod, "DISCRETE", ()))
        self.updates = [getattr(mod, f"update_{k}") for k in range(len(getattr(mod, "CONTROLLERS", ())))]
        self.events = tuple(getattr(mod, "EVENTS", ()))
        self.samples: dict[float, list[int]] = {}
        for k, (_, period, offset, _) in enumerate(getattr(mod, "CONTROLLERS", ())):
            j = 0
            while True:
                ts = t0 + offset + j * period
                if ts > t_end + 1e-12 * max(1.0, abs(t_end)):
                    break
                self.samples.setdefault(round(ts, 12), []).append(k)
                j += 1
                if j > 10_000_000:
                    break
        self.n_events_fired = 0

    @property
    def active(self) -> bool:
        return bool(self.d) or bool(self.events)

    def u(self, t):
        return [s(t) for s in self.scalars] + self.d

    def sample(self, t: float, y) -> None:
        due = self.samples.get(round(t, 12))
        if not due:
            return
        x, u = y[:self.n].tolist(), self.u(t)
        changes = {}
        for k in due:
            targets = self.mod.CONTROLLERS[k][3]
            changes.update(zip(targets, self.updates[k](t, x, u, self.p)))
        self._apply(t, changes)

    def _apply(self, t, changes: dict, y=None):
        for name, value in changes.items():
            if name in self.names:
                self.d[self.names.index(name)] = float(value)
            elif y is not None and name in self.mod.STATES:
                y[self.mod.STATES.index(name)] = float(value)
        self.history.append((t, tuple(self.d)))

    def guards(self, t, y):
        return np.asarray(self.mod.event_guards(t, y[:self.n].tolist(), self.u(t), self.p), dtype=float)

    def fire(self, i: int, t: float, y) -> np.ndarray:
        y = np.array(y, dtype=float)
        targets = self.events[i][2]
        values = getattr(self.mod, f"event_{i}")(t, y[:self.n].tolist(), self.u(t), self.p)
        self._apply(t, dict(zip(targets, values)), y)
        self.n_events_fired += 1
        return y

    def crossed(self, g_old, g_new) -> list[int]:
        out = []
        for i, (a, b) in enumerate(zip(g_old, g_new)):
            direction = self.events[i][1]
            rising, falling = a < 0 <= b, a > 0 >= b
            if (direction > 0 and rising) or (direction < 0 and falling) or (direction == 0 and (rising or falling)):
                out.append(i)
        return out

    def discrete_on(self, T: np.ndarray) -> np.ndarray:
        """Discrete values in effect at each time of T: array (n_discrete, len(T))."""
        if not self.names:
            return np.zeros((0, len(T)))
        times = np.array([h[0] for h in self.history])
        vals = np.array([h[1] for h in self.history]).reshape(len(times), -1)
        idx = np.clip(np.searchsorted(times, T, side="right") - 1, 0, len(times) - 1)
        return vals[idx].T.copy()


MAX_EVENTS = 1_000_000


def integrate_ode(fun, jac, t0, y0, t_eval, breakpoints, method="Radau", rtol=1e-6, atol=1e-9,
                  max_step=None, first_step=None, progress=None, names=(), hybrid: Hybrid | None = None) -> Outcome:
    """Integrate dy/dt = fun(t, y) over t_eval, restarting at breakpoints, controller samples and events."""
    from scipy.optimize import brentq
    cls = METHODS[method]
    t_end = float(t_eval[-1])
    samples = sorted(hybrid.samples) if hybrid else []
    cuts = sorted({float(b) for b in list(breakpoints) + samples if t0 < b < t_end}) + [t_end]
    Y = np.full((len(y0), len(t_eval)), np.nan)
    if len(y0) == 0:  # a model of signals only: nothing to integrate
        return Outcome(t_eval, Y, "success", "no states: the outputs are algebraic")
    k = 0
    t, y = float(t0), np.asarray(y0, dtype=float)
    if hybrid:
        hybrid.sample(t, y)
    if t_eval[0] <= t0:
        Y[:, 0] = y0
        k = 1
    out = Outcome(t_eval, Y, "success", "the solver reached the end time")
    opts = {"rtol": rtol, "atol": atol}
    if max_step:
        opts["max_step"] = max_step
    if method in IMPLICIT and jac is not None:
        opts["jac"] = jac
    use_events = bool(hybrid and hybrid.events)
    solver = None
    rearm: list[int] = []

    def count():
        if solver is not None:
            out.nfev += solver.nfev
            out.njev += getattr(solver, "njev", 0)
            out.nlu += getattr(solver, "nlu", 0)

    def finish(status, message, t_fail=math.nan):
        count()
        out.status, out.message, out.t_failed = status, message, t_fail
        out.t, out.y = t_eval[:k], Y[:, :k]
        return out

    def fill(upto: float, sol, t_step: float, y_step):
        nonlocal k
        j = int(np.searchsorted(t_eval, upto, side="right"))
        if j > k:
            if t_step == t_eval[j - 1] and j - k == 1:
                Y[:, k] = y_step
            else:
                Y[:, k:j] = sol(t_eval[k:j])
                if t_eval[j - 1] == t_step:
                    Y[:, j - 1] = y_step
            k = j

    ci = 0
    while ci < len(cuts):
        seg_end = cuts[ci]
        if seg_end <= t:
            ci += 1
            continue
        kw = dict(opts)
        if first_step:
            kw["first_step"] = min(first_step, seg_end - t)
        try:
            solver = cls(fun, t, y, seg_end, **kw)
            g_old = hybrid.guards(t, y) if use_events else None
            if use_events and rearm:
                # an event just fired: its guard sits on zero within root-finding precision;
                # it must leave zero before it can fire again (no re-triggering at one instant)
                for i in rearm:
                    d = hybrid.events[i][1]
                    g_old[i] = abs(g_old[i]) if d > 0 else (-abs(g_old[i]) if d < 0 else 0.0)
                rearm = []
        except (ValueError, ZeroDivisionError, OverflowError, ArithmeticError, np.linalg.LinAlgError) as exc:
            solver = None
            return finish("failed", f"cannot start the solver at t = {t:.9g}: {type(exc).__name__}: {exc}", t)
        restarted = False
        while solver.status == "running":
            try:
                msg = solver.step()
            except KeyboardInterrupt:
                return finish("interrupted", f"interrupted by the user at t = {solver.t:.9g}", solver.t)
            except (ValueError, ZeroDivisionError, OverflowError, ArithmeticError, np.linalg.LinAlgError) as exc:
                state = _describe(solver.y, names)
                return finish("failed", f"evaluating the model failed near t = {solver.t:.9g}: "
                              f"{type(exc).__name__}: {exc}; state: {state}", solver.t)
            out.steps += 1
            if not np.all(np.isfinite(solver.y)):
                bad = [names[i] if i < len(names) else f"y[{i}]" for i in np.flatnonzero(~np.isfinite(solver.y))]
                return finish("failed", f"the solution became NaN/inf at t = {solver.t:.9g} in "
                              f"{', '.join(bad)}", solver.t)
            if solver.status == "failed":
                return finish("failed", f"the solver failed at t = {solver.t:.9g}: {msg}; "
                              f"state: {_describe(solver.y, names)}", solver.t)
            if use_events:
                try:
                    g_new = hybrid.guards(solver.t, solver.y)
                    # a step can span two crossings of a guard: look inside it too
                    sol = solver.dense_output()
                    lo, hi, g_lo, hit = solver.t_old, solver.t, g_old, []
                    for ts in list(np.linspace(solver.t_old, solver.t, 5)[1:-1]) + [solver.t]:
                        g_mid = g_new if ts == solver.t else hybrid.guards(ts, sol(ts))
                        hit = hybrid.crossed(g_lo, g_mid)
                        if hit:
                            hi = ts
                            break
                        lo, g_lo = ts, g_mid
                    if hit:
                        roots = []
                        for i in hit:
                            gi = lambda s, i=i: hybrid.guards(s, sol(s))[i]  # noqa: E731
                            a, b = gi(lo), gi(hi)
                            te = brentq(gi, lo, hi, xtol=1e-14, rtol=4 * np.finfo(float).eps) \
                                if a * b < 0 else hi
                            roots.append((te, i))
                        te = min(r[0] for r in roots)
                        ye = sol(te)
                        fill(te, sol, te, ye)
                        fired = []
                        for tr, i in sorted(roots):
                            if tr <= te + 1e-12 * max(1.0, abs(te)):
                                ye = hybrid.fire(i, te, ye)
                                fired.append(i)
                        if hybrid.n_events_fired > MAX_EVENTS:
                            return finish("failed", f"more than {MAX_EVENTS} events (chattering?) by t = {te:.9g}", te)
                        count()
                        solver = None
                        t, y = te, ye
                        rearm = fired
                        restarted = True
                        break
                    g_old = g_new
                except (ValueError, ZeroDivisionError, OverflowError, ArithmeticError) as exc:
                    return finish("failed", f"evaluating an event near t = {solver.t:.9g} failed: "
                                  f"{type(exc).__name__}: {exc}", solver.t)
            fill(solver.t, solver.dense_output() if k < len(t_eval) and t_eval[min(k, len(t_eval) - 1)] <= solver.t
                 else None, solver.t, solver.y)
            if progress is not None:
                progress(solver.t)
        if restarted:
            continue
        count()
        t, y = solver.t, solver.y
        solver = None
        if hybrid:
            try:
                hybrid.sample(t, y)
            except (ValueError, ZeroDivisionError, OverflowError, ArithmeticError) as exc:
                return finish("failed", f"a controller update at t = {t:.9g} failed: {type(exc).__name__}: {exc}", t)
        ci += 1
    return finish("success", "the solver reached the end time")


def _describe(y, names, limit=8) -> str:
    parts = [f"{(names[i] if i < len(names) else f'y[{i}]')} = {v:.6g}" for i, v in enumerate(y[:limit])]
    if len(y) > limit:
        parts.append("…")
    return ", ".join(parts)


@dataclass
class Prepared:
    scenario: ScenarioFile
    scenario_path: Path
    model_path: Path
    module: object
    model_sha256: str
    scenario_sha256: str
    params: tuple
    inputs: list[InputSignal]
    x0: np.ndarray
    t_eval: np.ndarray
    record: list[str] = field(default_factory=list)


def parse_overrides(items) -> dict[str, float]:
    out = {}
    for item in items or ():
        if "=" not in item:
            raise UsageError(f"--set expects NAME=VALUE, got '{item}'")
        k, v = item.split("=", 1)
        try:
            out[k.strip()] = float(v)
        except ValueError:
            raise UsageError(f"--set {k}: '{v}' is not a number") from None
        if not math.isfinite(out[k.strip()]):
            raise UsageError(f"--set {k}: the value must be finite, got '{v}'")
    return out


def prepare(scenario_path: str | Path, overrides: dict | None = None, t_end: float | None = None,
            use_cache: bool = True) -> Prepared:
    from .codegen.cache import load_generated
    scenario_path = Path(scenario_path)
    sc, doc, diags = load_scenario(scenario_path)
    if sc is None:
        raise ModelError(diags)
    model_path = (scenario_path.parent / sc.model)
    if not model_path.exists():
        raise ModelError([error("BGC601", f"model file '{sc.model}' not found (looked for {model_path})",
                                doc.span(("model",)))])
    mod, model_sha, _ = load_generated(model_path, use_cache=use_cache)
    diags = []
    values = dict(zip(mod.PARAMETERS, mod.PARAMETER_DEFAULTS))
    import difflib

    def unknown(what, name, known, path):
        close = difflib.get_close_matches(name, list(known), n=1)
        diags.append(error("BGC601", f"unknown {what} '{name}' (model {mod.MODEL} has: {', '.join(known) or 'none'})",
                           doc.span(path, key=True) if doc else None,
                           suggestion=f"did you mean '{close[0]}'?" if close else None))

    for k, v in sc.parameters.items():
        if k not in values:
            unknown("parameter", k, mod.PARAMETERS, ("parameters", k))
        else:
            values[k] = float(v)
    for k, v in (overrides or {}).items():
        if k not in values:
            close = difflib.get_close_matches(k, list(values), n=1)
            raise UsageError(f"--set: unknown parameter '{k}'" + (f"; did you mean '{close[0]}'?" if close else ""))
        values[k] = float(v)
    tspec = sc.time
    end = float(t_end) if t_end is not None else tspec.end
    if not math.isfinite(end):
        raise UsageError(f"--t-end must be a finite number of seconds, got {end}")
    if end <= tspec.start:
        raise UsageError(f"--t-end {end} must be after the start time {tspec.start}")
    sigs = []
    for k in sc.inputs:
        if k not in mod.INPUTS:
            unknown("input", k, mod.INPUTS, ("inputs", k))
    for name, default in zip(mod.INPUTS, mod.INPUT_DEFAULTS):
        spec = sc.inputs.get(name, default)
        sig, d = make_signal(name, spec, end, scenario_path.parent, values,
                             doc.span(("inputs", name)) if doc else None)
        diags += d
        if sig is not None:
            sigs.append(sig)
    x0 = np.array(mod.INITIAL, dtype=float) if len(mod.STATES) else np.zeros(0)
    for k, v in sc.initial.items():
        if k not in mod.STATES:
            unknown("state", k, mod.STATES, ("initial", k))
        else:
            x0[mod.STATES.index(k)] = float(v)
    from .results_select import expand_record
    record, d = expand_record(sc.record, mod, doc)
    diags += d
    if diags:
        raise ModelError(diags)
    return Prepared(sc, scenario_path, model_path, mod, model_sha,
                    hashlib.sha256(scenario_path.read_bytes()).hexdigest(),
                    tuple(values[p] for p in mod.PARAMETERS), sigs, x0,
                    output_grid(tspec.start, end, tspec.dt, tspec.points), record)


# From this many states on, Radau and BDF get the Jacobian as a scipy.sparse CSC matrix
# (sparse LU); below, dense. Measured with `bench/stiff_chain.py --threshold --repeat 3`
# (CPU time, dense / sparse): Radau 1.15-1.23 at 10-40 states, 3.6 at 100, 12 at 400;
# BDF 0.89-0.96 at 10-100 states (it factorises rarely, so the sparse bookkeeping shows),
# 11 at 200, 50 at 400.
SPARSE_MIN_STATES = {"Radau": 40, "BDF": 150}   # LSODA takes dense Jacobians only


def make_functions(mod, params, inputs, audit: bool, hybrid: Hybrid | None = None, method: str = "Radau",
                   sparse: bool | None = None):
    """(fun(t, y), jac(t, y) or None) for a generated module.

    jac is a scipy.sparse CSC matrix (the pattern the module exports, values from its
    jac_values) for Radau and BDF from SPARSE_MIN_STATES[method] states on, dense otherwise; `sparse`
    True/False forces either (benchmarks compare the two). With the energy audit the
    system has n + 2 states: the audit rows (∂ power/∂x) join the Jacobian, the audit
    columns are zero.
    """
    rhs, n = mod.rhs, len(mod.STATES)
    p = tuple(params)
    scalars = [s.scalar for s in inputs]
    if hybrid is not None and hybrid.d:
        d = hybrid.d  # mutated in place by controllers and events
        scalars = scalars + [(lambda t, i=i: d[i]) for i in range(len(d))]
    has_jac = getattr(mod, "HAS_JACOBIAN", True)
    values = getattr(mod, "jac_values", None)
    audit_jac = getattr(mod, "audit_jac", None)
    audit_values = getattr(mod, "audit_jac_values", None)
    size = n + 2 if audit else n
    if sparse is None:
        sparse = size >= SPARSE_MIN_STATES.get(method, math.inf)
    sparse = bool(sparse) and method in SPARSE_MIN_STATES and values is not None and (
        not audit or audit_jac is None or audit_values is not None)

    def u_of(t):
        return [s(t) for s in scalars]

    if not audit:
        if getattr(mod, "LINEAR", False):  # the matrix form takes the array as it is
            def fun(t, y):
                return rhs(t, y, u_of(t), p)
        elif not scalars:
            def fun(t, y):
                return rhs(t, y.tolist(), (), p)
        elif len(scalars) == 1:
            u0 = scalars[0]

            def fun(t, y):
                return rhs(t, y.tolist(), (u0(t),), p)
        else:
            def fun(t, y):
                return rhs(t, y.tolist(), u_of(t), p)
        if not has_jac:
            return fun, None
        if sparse:
            from scipy.sparse import csc_matrix
            indptr = np.asarray(mod.JAC_INDPTR, dtype=np.int32)
            indices = np.asarray(mod.JAC_INDICES, dtype=np.int32)

            def jac(t, y):
                return csc_matrix((values(t, y.tolist(), u_of(t), p), indices, indptr), shape=(n, n))
            return fun, jac
        jac_fn = mod.jac

        def jac(t, y):
            return jac_fn(t, y.tolist(), u_of(t), p)
        return fun, jac
    powers = mod.audit_powers

    def fun(t, y):
        x = y[:n].tolist()
        u = u_of(t)
        return np.concatenate((rhs(t, x, u, p), powers(t, x, u, p)))

    if not has_jac:
        return fun, None
    if sparse:
        from scipy.sparse import csc_matrix
        # one CSC pattern for the (n + 2)² system: the state entries, then the audit rows,
        # merged column by column once; each call permutes the two value vectors into it
        cols = [np.repeat(np.arange(n), np.diff(mod.JAC_INDPTR))]
        rows = [np.asarray(mod.JAC_INDICES, dtype=np.int64)]
        if audit_values is not None:
            cols.append(np.repeat(np.arange(n), np.diff(mod.AUDIT_JAC_INDPTR)))
            rows.append(n + np.asarray(mod.AUDIT_JAC_INDICES, dtype=np.int64))
        cols, rows = np.concatenate(cols), np.concatenate(rows)
        perm = np.lexsort((rows, cols))
        indices = rows[perm].astype(np.int32)
        indptr = np.concatenate(([0], np.cumsum(np.bincount(cols, minlength=size)))).astype(np.int32)

        def jac(t, y):
            x, u = y[:n].tolist(), u_of(t)
            v = values(t, x, u, p)
            if audit_values is not None:
                v = np.concatenate((v, audit_values(t, x, u, p)))
            return csc_matrix((v[perm], indices, indptr), shape=(size, size))
        return fun, jac
    jac_fn = mod.jac

    def jac(t, y):
        J = np.zeros((n + 2, n + 2))
        x, u = y[:n].tolist(), u_of(t)
        J[:n, :n] = jac_fn(t, x, u, p)
        if audit_jac is not None:
            J[n:, :n] = audit_jac(t, x, u, p)
        return J
    return fun, jac


def run_prepared(prep: Prepared, progress=None):
    """Integrate a prepared scenario; returns (SimulationResult, Outcome)."""
    from .results import SimulationResult
    from .results_select import build_signals
    mod, sc = prep.module, prep.scenario
    audit = any(r.startswith(("energy.", "power.", "audit.")) for r in prep.record) and (
        len(mod.ENERGIES) + len(mod.SOURCES) + len(mod.DISSIPATORS) > 0)
    hybrid = Hybrid(mod, prep.params, [s.scalar for s in prep.inputs], float(prep.t_eval[0]), float(prep.t_eval[-1]))
    hybrid = hybrid if hybrid.active else None
    fun, jac = make_functions(mod, prep.params, prep.inputs, audit, hybrid, method=sc.solver.method)
    y0 = np.concatenate([prep.x0, [0.0, 0.0]]) if audit else prep.x0
    bps = sorted({b for s in prep.inputs for b in s.breakpoints})
    names = tuple(mod.STATES) + (("audit.supplied", "audit.dissipated") if audit else ())
    s = sc.solver
    wall = _time.perf_counter()
    # overflow and invalid operations are reported through the solver's failure (NaN/inf
    # check), not as numpy warnings that show lines of generated code
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        # the audit integrals are outputs, not dynamics: without their Jacobian rows (models with
        # implicit blocks) keep them out of step-size control, or stiff runs crawl
        blind = audit and not hasattr(mod, "audit_jac")
        atol = np.concatenate([np.full(len(prep.x0), s.atol), [np.inf, np.inf]]) if blind else s.atol
        outcome = integrate_ode(fun, jac, prep.t_eval[0], y0, prep.t_eval, bps, s.method, s.rtol, atol,
                                s.max_step, s.first_step, progress, names, hybrid)
        wall = _time.perf_counter() - wall
        signals, balance = build_signals(prep, outcome, audit, hybrid)
    prov = {
        "bgc_version": __version__, "model": mod.MODEL, "model_file": str(prep.model_path),
        "model_sha256": prep.model_sha256, "scenario": sc.scenario, "scenario_file": str(prep.scenario_path),
        "scenario_sha256": prep.scenario_sha256, "solver": s.method, "rtol": s.rtol, "atol": s.atol,
        "max_step": s.max_step if s.max_step else math.inf,
        "nfev": outcome.nfev, "njev": outcome.njev, "nlu": outcome.nlu, "steps": outcome.steps,
        "success": outcome.status == "success", "status": outcome.status, "message": outcome.message,
        "t_failed": outcome.t_failed, "wall_time": wall,
        "created": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
    }
    units = dict(zip(mod.PARAMETERS, mod.PARAMETER_UNITS))
    result = SimulationResult(
        time=outcome.t.copy(), signals=signals,
        parameters={k: (v, units.get(k, "")) for k, v in zip(mod.PARAMETERS, prep.params)},
        inputs={s.name: s.description for s in prep.inputs}, provenance=prov, energy_balance=balance)
    return result, outcome


def default_output(prep: Prepared) -> Path:
    if prep.scenario.output:
        return Path(prep.scenario.output)
    return Path("outputs") / f"{prep.scenario.scenario}.h5"


def simulate(scenario_path, overrides=None, t_end=None, output=None, progress=None, write=True):
    """Run a scenario and write its results; returns (SimulationResult, path or None).

    Raises SimulationError (with `.result`, already written) when the solver fails.
    """
    from .results import write_results
    prep = prepare(scenario_path, overrides, t_end)
    result, outcome = run_prepared(prep, progress)
    path = None
    if write:
        path = write_results(result, Path(output) if output else default_output(prep))
    if outcome.status != "success":
        raise SimulationError(outcome.message + (f"; partial results written to {path}" if path else ""), result)
    return result, path
