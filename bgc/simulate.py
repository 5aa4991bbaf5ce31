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
import os
import sys
import time as _time
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy import integrate

from . import __version__
from .audit_terms import audit_provenance
from .errors import Diagnostic, ModelError, Severity, SimulationError, UsageError, error
from .inputs import InputSignal, make_signal
from .scenario import ScenarioFile, grid_points, grid_problem, load_scenario
from .source import file_problem, printable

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
    solvers: int = 0         # scipy solvers built (restarts + 1)
    slide_steps: int = 0     # fixed steps taken while chattering on a discontinuity
    slide_time: float = 0.0  # time integrated so


def output_grid(t0: float, t1: float, dt: float | None, points: int | None) -> np.ndarray:
    if dt is not None:
        n = int(math.floor((t1 - t0) / dt + 1e-9))
        grid = t0 + dt * np.arange(n + 1)
        if t1 - grid[-1] > 1e-9 * max(1.0, abs(t1)):
            grid = np.append(grid, t1)
        return grid
    return np.linspace(t0, t1, points or DEFAULT_POINTS)


@dataclass
class FiredEvent:
    """One event as it fired: the states and discrete values just before and after its reset."""
    t: float
    index: int
    name: str
    x_before: np.ndarray
    d_before: tuple
    x_after: np.ndarray
    d_after: tuple


_MAX_SAMPLES = 10_000_001   # per controller; scenario limits refuse far longer runs first


def _round12(ts: np.ndarray) -> np.ndarray:
    """round(t, 12) of every entry, equal to Python's (correctly rounded) round.

    numpy's rint(t·1e12)/1e12 gives the double nearest to k·1e-12, as Python does, whenever
    k is the right integer; it can only be wrong when t·1e12 lies within its rounding error of
    a half-integer, or is too large for the product to carry the fraction. Those (rare)
    entries are rounded by Python."""
    scaled = ts * 1e12
    k = np.rint(scaled)
    out = k / 1e12
    unsure = (np.abs(np.abs(scaled - k) - 0.5) <= 4.0 * np.spacing(np.abs(scaled))) | (np.abs(scaled) >= 2.0 ** 52)
    for i in np.flatnonzero(unsure).tolist():
        out[i] = round(float(ts[i]), 12)
    return out


def sample_schedule(controllers, t0: float, t_end: float) -> dict[float, tuple[int, ...]]:
    """Sample times (rounded to 1e-12 s, the key `Hybrid.sample` looks up) -> the controllers due.

    Controller k samples at t0 + offset + j·period for j = 0, 1, ... up to t_end (within 1e-12
    relative); times are computed as that sum so that they equal the scalar formula bit for bit.
    Built with numpy: a Python loop cost ~7 ms per 10 000 samples."""
    limit = t_end + 1e-12 * max(1.0, abs(t_end))
    times, owners = [], []
    for k, (_, period, offset, _) in enumerate(controllers):
        start = t0 + offset
        if start > limit:
            continue
        n = min(int((limit - start) / period) + 2, _MAX_SAMPLES) if period > 0 else 1
        ts = start + np.arange(n, dtype=np.float64) * period
        ts = ts[:int(np.searchsorted(ts, limit, side="right"))]
        times.append(ts)
        owners.append(k)
    if not times:
        return {}
    if len(times) == 1:
        return dict.fromkeys(_round12(times[0]).tolist(), (owners[0],))
    if len(controllers) > 62:   # beyond a bit mask: group in Python
        samples: dict[float, list[int]] = {}
        for k, ts in zip(owners, times):
            for key in _round12(ts).tolist():
                samples.setdefault(key, []).append(k)
        return {key: tuple(ks) for key, ks in sorted(samples.items())}
    keys = np.concatenate([_round12(ts) for ts in times])
    masks = np.concatenate([np.full(len(ts), 1 << k, dtype=np.int64) for k, ts in zip(owners, times)])
    unique, inverse = np.unique(keys, return_inverse=True)
    due = np.zeros(len(unique), dtype=np.int64)
    np.bitwise_or.at(due, inverse, masks)
    groups = {m: tuple(k for k in owners if m >> k & 1) for m in set(due.tolist())}
    return dict(zip(unique.tolist(), map(groups.__getitem__, due.tolist())))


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
        self.samples = sample_schedule(getattr(mod, "CONTROLLERS", ()), t0, t_end)
        self.n_events_fired = 0
        self.fired: list[FiredEvent] = []

    @property
    def active(self) -> bool:
        return bool(self.d) or bool(self.events)

    def u(self, t):
        return [s(t) for s in self.scalars] + self.d

    def sample(self, t: float, y) -> bool:
        """Run the controllers due at t; True if a discrete value changed (a discontinuity)."""
        due = self.samples.get(round(t, 12))
        if not due:
            return False
        x, u = y[:self.n].tolist(), self.u(t)
        changes = {}
        for k in due:
            targets = self.mod.CONTROLLERS[k][3]
            changes.update(zip(targets, self.updates[k](t, x, u, self.p)))
        return self._apply(t, changes)

    def _apply(self, t, changes: dict, y=None) -> bool:
        before = tuple(self.d)
        for name, value in changes.items():
            if name in self.names:
                self.d[self.names.index(name)] = float(value)
            elif y is not None and name in self.mod.STATES:
                y[self.mod.STATES.index(name)] = float(value)
        after = tuple(self.d)
        if after != before or y is not None:
            self.history.append((t, after))
        return after != before

    def guards(self, t, y):
        return np.asarray(self.mod.event_guards(t, y[:self.n].tolist(), self.u(t), self.p), dtype=float)

    def fire(self, i: int, t: float, y) -> np.ndarray:
        y = np.array(y, dtype=float)
        before, d_before = y[:self.n].copy(), tuple(self.d)
        targets = self.events[i][2]
        values = getattr(self.mod, f"event_{i}")(t, y[:self.n].tolist(), self.u(t), self.p)
        self._apply(t, dict(zip(targets, values)), y)
        self.n_events_fired += 1
        self.fired.append(FiredEvent(t, i, self.events[i][0], before, d_before, y[:self.n].copy(), tuple(self.d)))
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
# one-step methods: after a change of the right-hand side (a controller sample that changed a
# discrete value, an input breakpoint) the same solver continues from the sample once its
# stored derivative is refreshed; its step size, Jacobian and LU factors stay valid. The
# multistep methods (BDF, LSODA) keep a history that the change invalidates: they restart,
# with the last step size and (BDF) the last Jacobian.
ONE_STEP = {"Radau", "RK45", "DOP853"}
_NUMERIC = (ValueError, ZeroDivisionError, OverflowError, ArithmeticError, np.linalg.LinAlgError)


def _cached_first(jac, J):
    """A Jacobian callable that returns J at its first call (the solver's construction) and
    evaluates afterwards: a restarted solver starts from the last Jacobian."""
    first = [J]

    def jac_once(t, y):
        if first:
            return first.pop()
        return jac(t, y)
    return jac_once


def integrate_ode(fun, jac, t0, y0, t_eval, breakpoints, method="Radau", rtol=1e-6, atol=1e-9,
                  max_step=None, first_step=None, progress=None, names=(), hybrid: Hybrid | None = None,
                  timeout: float | None = None) -> Outcome:
    """Integrate dy/dt = fun(t, y) over t_eval, stopping at breakpoints, controller samples and events.

    Controller samples: while the samples change nothing, the solver steps over them and the
    controllers read the state at each sample instant from the step's dense output; a sample
    that changes a discrete value is a discontinuity of the right-hand side, so the solver
    goes back to that instant (the rest of the step is discarded) and, until a sample changes
    nothing again, every step ends on the next sample. Input breakpoints always end a step.
    A timeout (wall-clock seconds) ends the run with status 'timeout'; Ctrl-C with status
    'interrupted'; both keep every point computed so far.
    """
    from scipy.optimize import brentq
    from . import interrupts
    cls = METHODS[method]
    t_end = float(t_eval[-1])
    samples = [float(s) for s in sorted(hybrid.samples)] if hybrid else []
    bps = sorted({float(b) for b in breakpoints if t0 < b < t_end}) + [t_end]
    Y = np.full((len(y0), len(t_eval)), np.nan)
    out = Outcome(t_eval, Y, "success", "the solver reached the end time")
    if len(y0) == 0:  # a model of signals only: nothing to integrate
        out.message = "no states: the outputs are algebraic"
        return out
    deadline = _time.monotonic() + timeout if timeout else None
    opts = {"rtol": rtol, "atol": atol}
    if max_step:
        opts["max_step"] = max_step
    if method in IMPLICIT and jac is not None:
        opts["jac"] = jac
    use_events = bool(hybrid and hybrid.events)
    st = {"k": 0, "t": float(t0), "solver": None, "phase": "starting the solver",
          "si": 0, "bi": 0, "tracking": False}
    hooked = bool(os.environ.get("BGC_TEST_HOOK"))
    y = np.asarray(y0, dtype=float)

    def count(solver):
        if solver is not None:
            out.nfev += solver.nfev
            out.njev += getattr(solver, "njev", 0)
            out.nlu += getattr(solver, "nlu", 0)

    def finish(status, message, t_fail=math.nan):
        count(st["solver"])
        st["solver"] = None
        k = st["k"]
        out.status, out.message, out.t_failed = status, message, t_fail
        out.t, out.y = t_eval[:k], Y[:, :k]
        return out

    def fill(upto: float, sol, t_step: float, y_step):
        """Output points up to `upto`: the step's end where it is one, else the dense output."""
        k = st["k"]
        if k >= len(t_eval) or t_eval[k] > upto:
            return
        j = int(np.searchsorted(t_eval, upto, side="right"))
        if j - k == 1 and t_eval[k] == t_step:
            Y[:, k] = y_step
        else:
            Y[:, k:j] = sol()(t_eval[k:j])
            if t_eval[j - 1] == t_step:
                Y[:, j - 1] = y_step
        st["k"] = j

    def bound_after(t: float) -> float:
        """Where the next step must end at the latest: the next breakpoint, and the next
        sample too while samples change the discrete values."""
        while st["bi"] < len(bps) - 1 and bps[st["bi"]] <= t:
            st["bi"] += 1
        b = bps[st["bi"]]
        si = st["si"]
        if st["tracking"] and si < len(samples) and samples[si] < b:
            b = samples[si]
        return b

    def build(t, y, bound, h=None, J=None):
        kw = dict(opts)
        if h:
            kw["first_step"] = min(h, bound - t)
        elif first_step:
            kw["first_step"] = min(first_step, bound - t)
        if J is not None and "jac" in kw:
            kw["jac"] = _cached_first(jac, J)
        interrupts.hook("restart" if out.solvers else "start")
        solver = cls(fun, t, y, bound, **kw)
        out.solvers += 1
        if J is not None and hasattr(solver, "current_jac"):
            solver.current_jac = False  # an old Jacobian: re-evaluate it if Newton struggles
        return solver

    def set_bound(solver, bound):
        solver.t_bound, solver.status = bound, "running"
        if method == "LSODA":  # ODEPACK reads its critical time from rwork[0] at every call
            solver._lsoda_solver._integrator.rwork[0] = bound

    def resume(solver, t, y, bound, discontinuity: bool):
        """Go on from (t, y) — the end of the last step or a point inside it — to `bound`.

        The one-step methods continue in place (their step size, Jacobian and LU factors stay
        valid; the stored derivative is evaluated again at a discontinuity); BDF and LSODA keep
        a history that a discontinuity or going back invalidates: they restart there, with the
        last step size (BDF also with the last Jacobian)."""
        inside = t != solver.t
        if (discontinuity or inside) and method not in ONE_STEP:
            count(solver)
            h = float(getattr(solver, "h_abs", 0.0) or abs(solver.t - (solver.t_old or solver.t)))
            return build(t, y, bound, h=h, J=getattr(solver, "J", None))
        if inside:
            solver.t, solver.y = t, y
            if hasattr(solver, "sol"):
                solver.sol = None  # Radau: Newton starts from zero, not from the discarded step
        set_bound(solver, bound)
        if discontinuity or inside:
            solver.f = fun(t, y)
            out.nfev += 1
        return solver

    def chattering(t, y) -> bool:
        """Do the fields on the two sides of the point where the solver stalled point against
        each other? (A tiny Euler step along f crosses the switching surface.)"""
        fa = np.asarray(fun(t, y), float)
        if not np.all(np.isfinite(fa)):
            return False
        w = 1.0 / (np.abs(y) * rtol + np.asarray(atol, float) * np.ones_like(y))
        eps = 1e-9 * max(t_end - float(t0), 1e-300)
        fb = np.asarray(fun(t, y + eps * fa), float)
        out.nfev += 2
        return float(np.dot(fa * w, fb * w)) < 0.0

    def slide(solver):
        """Chattering at a discontinuity of the right-hand side (a relay on a state): the
        adaptive solver cannot step across a switching surface that both sides push the state
        onto. Integrate a window with fixed explicit Euler steps of h_c instead: the state
        chatters within about h_c·|f⁺ − f⁻| of the surface and its mean follows the Filippov
        sliding motion (Euler time-stepping converges to it, first order in h_c). Returns the
        (t, y) where the adaptive solver takes over again, or None if this is no chattering."""
        t, y = float(solver.t), np.array(solver.y, dtype=float)
        if not chattering(t, y):
            return None
        grid_dt = float(t_eval[1] - t_eval[0]) if len(t_eval) > 1 else t_end - float(t0)
        h = min(grid_dt / 10.0, (t_end - float(t0)) * 1e-5, max_step or math.inf)
        # the window grows while the adaptive solver keeps stalling soon after one (it costs
        # thousands of evaluations to stall), and starts small again after a free stretch
        free = t - st.get("slide_end", -math.inf)
        st["window"] = 200 if free > st.get("window", 200) * h else min(4 * st["window"], 10 ** 7)
        window_end = min(t + st["window"] * h, solver.t_bound,
                         samples[st["si"]] if st["si"] < len(samples) else math.inf)
        ts, ys = [t], [y]
        g = hybrid.guards(t, y) if use_events else None
        w = 1.0 / (np.abs(y) * rtol + np.asarray(atol, float) * np.ones_like(y))
        first = None
        while t < window_end:
            hn = min(h, window_end - t)
            dy = hn * np.asarray(fun(t, y), float)
            size = float(np.max(np.abs(dy * w)))
            first = size if first is None else first
            if size > 1e6 * max(first, 1.0):  # explicit Euler unstable here (a stiff mode): no sliding
                return None
            y = y + dy
            t = t + hn if window_end - t > hn else window_end
            out.nfev += 1
            out.slide_steps += 1
            if not np.all(np.isfinite(y)):
                return None
            ts.append(t)
            ys.append(y)
            if use_events:
                g_new = hybrid.guards(t, y)
                if hybrid.crossed(g, g_new):
                    break
                g = g_new
        out.slide_time += t - ts[0]
        st["slide_end"] = t
        T, Yw = np.array(ts), np.array(ys).T
        k = st["k"]
        if k < len(t_eval) and t_eval[k] <= t:
            j = int(np.searchsorted(t_eval, t, side="right"))
            Y[:, k:j] = np.array([np.interp(t_eval[k:j], T, row) for row in Yw])
            st["k"] = j
        if use_events and g is not None and hybrid.crossed(g, hybrid.guards(t, y)):
            for i in hybrid.crossed(g, hybrid.guards(t, y)):
                y = hybrid.fire(i, t, y)  # located to within one Euler step h_c
        if st["si"] < len(samples) and samples[st["si"]] == t:
            st["tracking"] = hybrid.sample(t, y) or st["tracking"]
            st["si"] += 1
        return t, y

    try:
        st["phase"] = "a controller update"
        t = st["t"]
        while st["si"] < len(samples) and samples[st["si"]] <= t:
            if hybrid.sample(samples[st["si"]], y):
                st["tracking"] = True
            st["si"] += 1
        if t_eval[0] <= t0:
            Y[:, 0] = y0
            st["k"] = 1
        st["phase"] = "starting the solver"
        solver = st["solver"] = build(t, y, bound_after(t))
        g_old = hybrid.guards(t, y) if use_events else None
        while True:
            if solver.status == "finished":
                t = st["t"] = solver.t
                if t >= t_end:
                    break
                st["phase"] = "restarting the solver"
                at_breakpoint = t in bps
                solver = st["solver"] = resume(solver, t, solver.y, bound_after(t), at_breakpoint)
                if use_events and at_breakpoint:
                    g_old = hybrid.guards(t, solver.y)
                continue
            st["phase"] = "a solver step"
            if hooked:
                interrupts.hook("step")
            msg = solver.step()
            out.steps += 1
            if interrupts.requested():
                raise KeyboardInterrupt  # a KeyboardInterrupt lost inside a callback
            if deadline is not None and _time.monotonic() > deadline:
                return finish("timeout", f"the wall-clock timeout of {timeout:g} s ran out at t = {solver.t:.9g}",
                              solver.t)
            if not math.isfinite(float(np.sum(solver.y))) and not np.all(np.isfinite(solver.y)):
                bad = [names[i] if i < len(names) else f"y[{i}]" for i in np.flatnonzero(~np.isfinite(solver.y))]
                return finish("failed", f"the solution became NaN/inf at t = {solver.t:.9g} in "
                              f"{', '.join(bad)}", solver.t)
            if solver.status == "failed":
                st["phase"] = "sliding on a discontinuity"
                try:
                    slid = slide(solver) if msg and "step size" in msg else None
                except _NUMERIC:  # the model fails near the stall point: no chattering, a failure
                    slid = None
                if slid is None:
                    return finish("failed", f"the solver failed at t = {solver.t:.9g}: {msg}; "
                                  f"state: {_describe(solver.y, names)}", solver.t)
                count(solver)
                t, y = st["t"], st["y"] = slid
                st["solver"] = None
                st["phase"] = "restarting the solver after sliding"
                solver = st["solver"] = build(t, y, bound_after(t))
                if use_events:
                    g_old = hybrid.guards(t, y)
                continue
            t_hi, y_hi = solver.t, solver.y
            dense = []

            def sol(solver=solver, dense=dense):
                if not dense:
                    dense.append(solver.dense_output())
                return dense[0]

            # events: a guard that changed sign over the step is located on the dense output
            roots = []
            if use_events:
                st["phase"] = "an event"
                g_new = hybrid.guards(t_hi, y_hi)
                for i in hybrid.crossed(g_old, g_new):
                    gi = lambda s, i=i: hybrid.guards(s, sol()(s))[i]  # noqa: E731
                    te = brentq(gi, solver.t_old, t_hi, xtol=1e-14, rtol=4 * np.finfo(float).eps) \
                        if g_old[i] * g_new[i] < 0 else t_hi
                    roots.append((te, i))
            t_stop = min(r[0] for r in roots) if roots else t_hi
            # controller samples in the step, up to the first event
            st["phase"] = "a controller update"
            changed_at = None
            # (a sample at an event's instant is taken after the event, by the next step)
            while st["si"] < len(samples) and (samples[st["si"]] < t_stop or (
                    not roots and samples[st["si"]] == t_stop)):
                ts = samples[st["si"]]
                ys = y_hi if ts == t_hi else sol()(ts)
                st["si"] += 1
                if hybrid.sample(ts, ys):
                    changed_at = (ts, ys)
                    break
                st["tracking"] = False
            if changed_at is not None:
                # the right-hand side changes at ts: what the step computed after ts is void
                ts, ys = changed_at
                fill(ts, sol, ts, ys)
                st["t"], st["tracking"] = ts, True
                st["phase"] = "restarting the solver"
                solver = st["solver"] = resume(solver, ts, ys, bound_after(ts), True)
                if use_events:
                    g_old = hybrid.guards(ts, ys)
                if progress is not None:
                    progress(ts)
                continue
            if roots:
                te = t_stop
                ye = sol()(te)
                fill(te, sol, te, ye)
                fired = []
                for tr, i in sorted(roots):
                    if tr <= te + 1e-12 * max(1.0, abs(te)):
                        ye = hybrid.fire(i, te, ye)
                        fired.append(i)
                if hybrid.n_events_fired > MAX_EVENTS:
                    return finish("failed", f"more than {MAX_EVENTS} events (chattering?) by t = {te:.9g}", te)
                count(solver)
                st["solver"], st["t"] = None, te
                st["phase"] = "restarting the solver after an event"
                solver = st["solver"] = build(te, ye, bound_after(te))
                g_old = hybrid.guards(te, ye)
                # an event just fired: its guard sits on zero within root-finding precision;
                # it must leave zero before it can fire again (no re-triggering at one instant)
                for i in fired:
                    d = hybrid.events[i][1]
                    g_old[i] = abs(g_old[i]) if d > 0 else (-abs(g_old[i]) if d < 0 else 0.0)
                continue
            if use_events:
                g_old = g_new
            fill(t_hi, sol, t_hi, y_hi)
            st["t"] = t_hi
            if st["tracking"] is False and solver.t_bound < bps[st["bi"]] and solver.status == "running":
                set_bound(solver, bound_after(t_hi))  # samples change nothing any more: step freely
            if progress is not None:
                progress(t_hi)
    except KeyboardInterrupt:
        t = st["solver"].t if st["solver"] is not None else st["t"]
        return finish("interrupted", f"interrupted by the user at t = {t:.9g} ({st['phase']})", t)
    except _NUMERIC as exc:
        solver = st["solver"]
        t = solver.t if solver is not None else st["t"]
        what = {"a solver step": "evaluating the model failed near",
                "an event": "evaluating an event failed near",
                "a controller update": "a controller update failed at"}.get(st["phase"], f"{st['phase']} failed at")
        state = f"; state: {_describe(solver.y, names)}" if solver is not None and st["phase"] == "a solver step" else ""
        return finish("failed", f"{what} t = {t:.9g}: {type(exc).__name__}: {exc}{state}", t)
    if out.slide_steps:
        return finish("success", f"the solver reached the end time; chattering on a discontinuity of the "
                      f"right-hand side, {out.slide_time:.6g} s were integrated by {out.slide_steps} fixed "
                      f"steps (sliding, see docs/results.md)")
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
    warnings: list = field(default_factory=list)  # Diagnostics (e.g. an output grid that aliases an input)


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
    problem = file_problem(model_path) if sc.model.strip() else "the name is empty"
    if problem is not None:
        shown = printable(sc.model if len(sc.model) <= 60 else sc.model[:57] + "...")
        where = "" if len(str(model_path)) > 200 else f" (looked for {printable(str(model_path))})"
        what = "not found" if problem == "No such file or directory" else f"cannot be read: {problem}"
        raise ModelError([error("BGC601", f"model file '{shown}' {what}{where}", doc.span(("model",)))])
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
    problem = grid_problem(end - tspec.start, tspec.dt, tspec.points, DEFAULT_POINTS)
    if problem:  # the scenario's own grid was checked when it was read: only --t-end gets here
        raise UsageError(f"--t-end {end:g}: {problem}")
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
    from .initial_values import STEADY, bad_steady_key, initial_state, solve_steady, steady_states
    if isinstance(sc.initial, dict):
        if bad_steady_key(sc.initial):
            diags.append(error("BGC601", bad_steady_key(sc.initial), doc.span(("initial", STEADY)) if doc else None))
        for k, v in sc.initial.items():
            if k == STEADY:
                continue
            if k not in mod.STATES:
                unknown("state", k, mod.STATES, ("initial", k))
            elif isinstance(v, str) and v.strip().lower() == STEADY and v != STEADY:
                diags.append(error("BGC601", f"initial value of '{k}': write 'steady' in lower case",
                                   doc.span(("initial", k)) if doc else None))
    at = (lambda path: doc.span(path)) if doc is not None else (lambda path: None)
    x0, d = initial_state(mod, sc.initial, values, at)
    diags += d
    marked = steady_states(sc.initial, mod.STATES)
    if marked and not diags:
        t0 = float(tspec.start)
        u0 = [s.scalar(t0) for s in sigs] + list(getattr(mod, "DISCRETE_INITIAL", ()))
        x0, why = solve_steady(mod, x0, marked, t0, u0, tuple(values[p] for p in mod.PARAMETERS))
        if why:
            diags.append(error("BGC601", f"steady initial state of {', '.join(marked)}: {why}", at(("initial",))))
    from .results_select import expand_record
    record, d = expand_record(sc.record, mod, doc)
    diags += d
    limits, warns = run_limits(sc, end, len(record) + len(mod.STATES), doc)
    diags += limits
    if diags:
        raise ModelError(diags)
    return Prepared(sc, scenario_path, model_path, mod, model_sha,
                    hashlib.sha256(scenario_path.read_bytes()).hexdigest(),
                    tuple(values[p] for p in mod.PARAMETERS), sigs, x0,
                    output_grid(tspec.start, end, tspec.dt, tspec.points), record, warns)


def run_limits(sc: ScenarioFile, end: float, n_signals: int, doc=None):
    """(errors, warnings) for settings no run can honour within the limits of bgc.scenario.

    Errors: more output values than MAX_OUTPUT_VALUES, a max_step or a periodic input
    that forces more than MAX_SOLVER_STEPS steps. Warnings: an output grid too coarse
    to show a periodic input (fewer than two samples per period: it aliases).
    """
    from .scenario import MAX_OUTPUT_VALUES, MAX_SOLVER_STEPS, STEPS_PER_CYCLE, Pulse, Sine
    span = end - sc.time.start
    at = (lambda path: doc.span(path)) if doc is not None else (lambda path: None)
    errors, warns = [], []
    points = grid_points(span, sc.time.dt, sc.time.points, DEFAULT_POINTS)
    if points * max(1, n_signals) > MAX_OUTPUT_VALUES:
        errors.append(error("BGC601", f"the results would hold {points:.3g} points x {n_signals} signals, more than "
                            f"{MAX_OUTPUT_VALUES:,} values ({MAX_OUTPUT_VALUES * 8 / 1e9:g} GB); use fewer points "
                            "or record fewer signals", at(("time",))))
    ms = sc.solver.max_step
    if ms is not None and math.isfinite(ms) and span / ms > MAX_SOLVER_STEPS:
        errors.append(error("BGC601", f"solver.max_step = {ms:g} s forces at least {span / ms:.3g} steps over "
                            f"{span:g} s, more than {MAX_SOLVER_STEPS:,}; use a larger max_step",
                            at(("solver", "max_step"))))
    dt_out = sc.time.dt if sc.time.dt is not None else span / (points - 1)
    for name, spec in sc.inputs.items():
        if isinstance(spec, Sine):
            period, what = (1.0 / abs(spec.frequency) if spec.frequency else math.inf), \
                f"sine of {abs(spec.frequency):g} Hz"
        elif isinstance(spec, Pulse) and spec.period:
            period, what = spec.period, f"pulse train of period {spec.period:g} s"
        else:
            continue
        if not math.isfinite(period):
            continue
        if span / period * STEPS_PER_CYCLE > MAX_SOLVER_STEPS:
            errors.append(error("BGC601", f"input '{name}': a {what} has {span / period:.3g} periods over {span:g} s; "
                                f"following it takes at least {STEPS_PER_CYCLE} solver steps per period, more than "
                                f"{MAX_SOLVER_STEPS:,} in all; shorten the run or lower the frequency",
                                at(("inputs", name))))
        elif dt_out > period / 2:
            warns.append(Diagnostic("BGC601", Severity.WARNING,
                                    f"input '{name}': the output grid (every {dt_out:.3g} s) is too coarse to show a "
                                    f"{what}: it needs a sample at least every {period / 2:.3g} s (two per period), "
                                    "so the recorded signals alias; the solver still follows the input",
                                    at(("inputs", name))))
    return errors, warns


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


def solver_atol(atol: float, rtol: float, n: int, audit: bool, gross: float = 0.0, span: float = 0.0):
    """The absolute tolerance per solver state: the scenario's for the model's states, and
    for the two audit integrals (supplied, dissipated) rtol × span × the gross power at the
    start (Σ|P| over the sources and dissipators), when that is larger than the scenario's.

    The scenario's atol is made for the states' units. As the audit's, it held the energy
    integrals to it absolutely, or to rtol of their NET value, and on an open thermofluid
    model the steps shrank to that: the gross μ·ṁ flows through the reservoirs are ~1e3 W
    against a net of a few W, and the dissipated power of its true-bond R-fields (power in
    = power out) is rounding noise of ~1e-13 of their port powers, which the solver tried
    to integrate to 1e-12 J (the SOFC cell: 160× the CPU time for 600 s). Both integrals
    take the same tolerance because the balance compares them. Relative to the gross
    energy throughput the audit is still held to rtol and keeps its error control (left
    out of it, stick-slip friction went unresolved in the audit); a model starting at
    rest (gross 0) keeps the scenario's atol. The compiled backends take this vector."""
    if not audit:
        return atol
    audit_atol = max(float(atol), float(rtol) * float(gross) * float(span)) if math.isfinite(gross) else float(atol)
    return np.concatenate([np.full(n, float(atol)), [audit_atol, audit_atol]])


def _gross_power(mod, prep: Prepared) -> float:
    """Σ|P| of the sources and dissipators at the start: the scale of the audit's
    integrands before the cancellations between them."""
    t0 = float(prep.t_eval[0])
    u = [s.scalar(t0) for s in prep.inputs] + list(getattr(mod, "DISCRETE_INITIAL", ()))
    try:
        with np.errstate(all="ignore"):
            pw = mod.powers(t0, np.asarray(prep.x0, float).reshape(-1, 1), np.asarray(u, float).reshape(-1, 1),
                            tuple(prep.params))
            return float(sum(abs(float(np.ravel(v)[0])) for v in pw.values()))
    except (ValueError, ArithmeticError, TypeError, IndexError):
        return 0.0


def _audit_finite_at_start(mod, prep: Prepared, hybrid) -> bool:
    """Whether the audit powers are finite at the initial state. A reaction's dissipation
    A·ξ̇ is infinite while a product's amount is zero (its potential R T log(k q) is −∞):
    integrable, but not by a quadrature state of the solver; such a run goes without the
    audit (no energy balance) rather than failing at t = 0."""
    t0 = float(prep.t_eval[0])
    u = [s.scalar(t0) for s in prep.inputs] + (list(hybrid.d) if hybrid is not None else
                                               list(getattr(mod, "DISCRETE_INITIAL", ())))
    try:
        return all(math.isfinite(v) for v in mod.audit_powers(t0, prep.x0.tolist(), u, tuple(prep.params)))
    except (ValueError, ZeroDivisionError, OverflowError):
        return False


def run_prepared(prep: Prepared, progress=None, timeout: float | None = None, integrator=None):
    """Integrate a prepared scenario; returns (SimulationResult, Outcome).

    `timeout`: wall-clock seconds for the integration; when they run out the result holds
    what was computed, with status 'timeout'. Ctrl-C gives status 'interrupted', wherever it
    lands (see bgc.interrupts): the signals are then still built from what was computed.
    `integrator`: a replacement for integrate_ode with its signature (the compiled backend's).
    """
    from . import interrupts
    from .results import SimulationResult
    from .results_select import build_signals
    mod, sc = prep.module, prep.scenario
    audit = any(r.startswith(("energy.", "power.", "audit.")) for r in prep.record) and (
        len(mod.ENERGIES) + len(mod.SOURCES) + len(mod.DISSIPATORS) > 0)
    s = sc.solver
    audit_wanted = audit
    audit = audit and _audit_finite_at_start(mod, prep, None)
    y0 = np.concatenate([prep.x0, [0.0, 0.0]]) if audit else prep.x0
    wall = _time.perf_counter()
    hybrid = None
    try:
        interrupts.hook("schedule")
        hybrid = Hybrid(mod, prep.params, [s.scalar for s in prep.inputs], float(prep.t_eval[0]),
                        float(prep.t_eval[-1]))
        hybrid = hybrid if hybrid.active else None
        fun, jac = make_functions(mod, prep.params, prep.inputs, audit, hybrid, method=s.method)
    except KeyboardInterrupt:  # while scheduling the controller samples: nothing integrated yet
        outcome = Outcome(prep.t_eval[:0], np.zeros((len(y0), 0)), "interrupted",
                          "interrupted by the user at the start, while scheduling the controller samples",
                          float(prep.t_eval[0]))
        fun = None
    bps = sorted({b for s in prep.inputs for b in s.breakpoints})
    names = tuple(mod.STATES) + (("audit.supplied", "audit.dissipated") if audit else ())
    # overflow and invalid operations are reported through the solver's failure (NaN/inf
    # check), not as numpy warnings that show lines of generated code
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        atol = solver_atol(s.atol, s.rtol, len(prep.x0), audit, _gross_power(mod, prep) if audit else 0.0,
                           float(prep.t_eval[-1] - prep.t_eval[0]))
        if audit and not hasattr(mod, "audit_jac"):
            # without their Jacobian rows (models with implicit blocks) the audit integrals stay
            # out of step-size control altogether, or stiff runs crawl
            atol[-2:] = np.inf
        if fun is not None:
            outcome = (integrator or integrate_ode)(fun, jac, prep.t_eval[0], y0, prep.t_eval, bps, s.method,
                                                    s.rtol, atol, s.max_step, s.first_step, progress, names,
                                                    hybrid, timeout)
        wall = _time.perf_counter() - wall
        # what was computed is turned into signals whatever happens now: Ctrl-C only marks it
        with interrupts.deferred():
            interrupts.hook("signals")
            signals, balance, events = build_signals(prep, outcome, audit, hybrid)
    if interrupts.requested() and outcome.status == "success":
        mark_interrupted(outcome, "while building the signals")
    prov = {
        "bgc_version": __version__, "model": mod.MODEL, "model_file": str(prep.model_path),
        "model_sha256": prep.model_sha256, "scenario": sc.scenario, "scenario_file": str(prep.scenario_path),
        "scenario_sha256": prep.scenario_sha256, "solver": s.method, "rtol": s.rtol, "atol": s.atol,
        "max_step": s.max_step if s.max_step else math.inf,
        "nfev": outcome.nfev, "njev": outcome.njev, "nlu": outcome.nlu, "steps": outcome.steps,
        "solvers": outcome.solvers, "sliding_time": outcome.slide_time,
        "success": outcome.status == "success", "status": outcome.status, "message": outcome.message,
        "t_failed": outcome.t_failed, "wall_time": wall,
        "created": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
    }
    if events is not None:
        prov["events_fired"] = len(events["time"])
    if audit_wanted and not audit:
        prov["audit"] = "skipped: the audit powers are not finite at the initial state (e.g. a reaction " \
                        "whose product starts at zero); no energy balance"
    if audit:
        prov.update(audit_provenance(mod))
    units = dict(zip(mod.PARAMETERS, mod.PARAMETER_UNITS))
    result = SimulationResult(
        time=outcome.t.copy(), signals=signals,
        parameters={k: (v, units.get(k, "")) for k, v in zip(mod.PARAMETERS, prep.params)},
        inputs={s.name: s.description for s in prep.inputs}, provenance=prov, energy_balance=balance,
        events=events, descriptions=_parameter_and_input_descriptions(prep))
    return result, outcome


def _parameter_and_input_descriptions(prep) -> dict[str, str]:
    from .descriptions import model_descriptions
    d = model_descriptions(prep.model_path)
    return {**d.parameters, **{k: v for k, v in d.inputs.items() if k in prep.module.INPUTS}}


def mark_interrupted(outcome: Outcome, when: str) -> None:
    """A run that had finished but was interrupted afterwards: complete, yet marked."""
    outcome.status = "interrupted"
    outcome.message = f"interrupted by the user {when}, after the solver had reached the end time"


def mark_result_interrupted(result, when: str) -> None:
    prov = result.provenance
    prov.update(success=False, status="interrupted",
                message=f"interrupted by the user {when}" + (
                    ", after the solver had reached the end time" if prov.get("status") == "success" else
                    f"; before that: {prov.get('message', '')}"))


def write_marked(result, path: Path, outcome: Outcome | None = None) -> Path:
    """Write `result`; a Ctrl-C during the write is held until the file is whole, then the
    file is written again marked interrupted (and so is `outcome`)."""
    from . import interrupts
    from .results import write_results
    with interrupts.deferred():
        before = interrupts.requested()
        interrupts.hook("write")
        path = write_results(result, path)
        if interrupts.requested() and not before and result.provenance.get("status") == "success":
            mark_result_interrupted(result, "while writing the results")
            if outcome is not None:
                outcome.status, outcome.message = "interrupted", result.provenance["message"]
            path = write_results(result, path)
    return path


def interrupted_before_run(scenario_path, output, when: str) -> Path | None:
    """Ctrl-C before the integration started (start-up, compiling the model): an empty
    results file marked interrupted, where the run would have written its results."""
    from . import interrupts
    from .results import SimulationResult, write_results
    with interrupts.deferred():
        target = Path(output) if output is not None else None
        sc = None
        if target is None:
            try:
                sc, _, _ = load_scenario(Path(scenario_path))
            except (OSError, ValueError):
                sc = None
            if sc is None:
                return None
            target = Path(sc.output) if sc.output else Path("outputs") / f"{sc.scenario}.h5"
        prov = {"bgc_version": __version__, "scenario_file": str(scenario_path),
                "scenario": getattr(sc, "scenario", "") or "", "success": False, "status": "interrupted",
                "message": f"interrupted by the user {when}; nothing was integrated",
                "created": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")}
        result = SimulationResult(time=np.zeros(0), signals=[], parameters={}, inputs={}, provenance=prov)
        try:
            return write_results(result, target)
        except (OSError, ValueError):
            return None


def default_output(prep: Prepared) -> Path:
    if prep.scenario.output:
        return Path(prep.scenario.output)
    return Path("outputs") / f"{prep.scenario.scenario}.h5"


def output_path(path) -> Path:
    """`path` checked for writing before a run (UsageError saying why, exit 2)."""
    from .results import check_output_path
    try:
        return check_output_path(path)
    except ValueError as exc:
        raise UsageError(f"-o/--output: {exc}") from None


def simulate(scenario_path, overrides=None, t_end=None, output=None, progress=None, write=True,
             timeout: float | None = None):
    """Run a scenario and write its results; returns (SimulationResult, path or None).

    `timeout`: wall-clock seconds for the integration (status 'timeout' when they run out).
    Raises SimulationError (with `.result`, already written) when the solver fails, times
    out or is interrupted (Ctrl-C).
    """
    from . import interrupts
    if timeout is not None and not (timeout > 0 and math.isfinite(timeout)):
        raise UsageError(f"timeout must be a positive number of seconds, got {timeout}")
    target = output_path(output) if write and output is not None else None
    with interrupts.handled():
        prep = prepare(scenario_path, overrides, t_end)
        if write and target is None:
            target = output_path(default_output(prep))
        result, outcome = run_prepared(prep, progress, timeout)
        path = write_marked(result, target, outcome) if write else None
    if outcome.status != "success":
        raise SimulationError(outcome.message + (f"; partial results written to {path}" if path else ""), result)
    return result, path
