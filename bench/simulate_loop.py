"""End-to-end speed of the simulation loop on the braking scenarios, old loop against new.

For each scenario the same prepared run (bgc.simulate.prepare: same generated module,
parameters, inputs) is integrated twice per repeat, interleaved:

  before   the step loop as it was before the solver kept its state across controller
           samples (copied below as `baseline_integrate_ode`): a new scipy solver at every
           sample and breakpoint, which evaluates the Jacobian again and forgets its step
           size; three linspace probes of the event guards per step
  after    bgc.simulate.integrate_ode as `bgc simulate` runs it

Both go through bgc.simulate.run_prepared (signals and energy audit included), so the
figures are end to end except compiling the model (cached, once). Printed per scenario:
median CPU time (time.process_time: the machine is shared, wall time varies with load),
solvers built, steps, rhs and Jacobian evaluations, the ratio before / after, and the largest
difference between the two runs' states relative to the states' range (must stay at solver
tolerance). Target (bicycle_locked_turn): ratio >= 5 together with the generated-code
speed-ups. A benchmark, not a test: prints PASS or FAIL and always exits 0.

Usage: python bench/simulate_loop.py [--repeat 3] [--scenario models/braking/...yaml ...]
"""
from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from pathlib import Path

import numpy as np

import bgc.simulate as sim
from bgc.simulate import IMPLICIT, MAX_EVENTS, METHODS, Hybrid, Outcome, _describe

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ["models/braking/bicycle_locked_turn.yaml", "models/braking/bicycle_abs_turn.yaml",
             "models/braking/abs_quarter_car_stop.yaml"]
TARGET = 5.0
_BUILT = [0]


class _Counted:
    """Counts the solvers the baseline builds (the new loop counts its own)."""

    def __init__(self, cls):
        self.cls = cls

    def __call__(self, *a, **kw):
        _BUILT[0] += 1
        return self.cls(*a, **kw)


# --------------------------------------------------------------------------- the old loop, verbatim
# (only its name changed, it takes and ignores `timeout`, and METHODS[method] is wrapped to
# count solver constructions)

def baseline_integrate_ode(fun, jac, t0, y0, t_eval, breakpoints, method="Radau", rtol=1e-6, atol=1e-9,
                  max_step=None, first_step=None, progress=None, names=(), hybrid: Hybrid | None = None,
                  timeout=None) -> Outcome:
    """Integrate dy/dt = fun(t, y) over t_eval, restarting at breakpoints, controller samples and events."""
    from scipy.optimize import brentq
    cls = _Counted(METHODS[method])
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




# --------------------------------------------------------------------------- driver


def run(prep, loop: str):
    original = sim.integrate_ode
    _BUILT[0] = 0
    if loop == "before":
        sim.integrate_ode = baseline_integrate_ode
    try:
        c0 = time.process_time()
        result, outcome = sim.run_prepared(prep)
        cpu = time.process_time() - c0
    finally:
        sim.integrate_ode = original
    solvers = _BUILT[0] if loop == "before" else getattr(outcome, "solvers", 0)
    return cpu, solvers, result, outcome


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--scenario", nargs="*", default=SCENARIOS)
    args = ap.parse_args(argv)
    verdict = "PASS"
    for path in args.scenario:
        prep = sim.prepare(ROOT / path)
        rows = {"before": [], "after": []}
        runs = {}
        for _ in range(args.repeat):
            for loop in ("before", "after"):
                cpu, solvers, result, outcome = run(prep, loop)
                rows[loop].append(cpu)
                runs[loop] = (solvers, result, outcome)
        print(f"{Path(path).name}:")
        for loop in ("before", "after"):
            solvers, result, o = runs[loop]
            print(f"  {loop:6s} CPU {statistics.median(rows[loop]):8.2f} s  solvers {solvers:6d}  steps {o.steps:7d}  "
                  f"rhs {o.nfev:8d}  jac {o.njev:6d}  LU {o.nlu:6d}  {o.status}")
        ratio = statistics.median(rows["before"]) / statistics.median(rows["after"])
        yb, ya = runs["before"][2].y, runs["after"][2].y
        m = min(yb.shape[1], ya.shape[1])
        span = np.maximum(np.ptp(yb[:, :m], axis=1), 1e-12)[:, None]
        diff = float(np.nanmax(np.abs(yb[:, :m] - ya[:, :m]) / span)) if m else math.nan
        print(f"  ratio before/after {ratio:.2f}x   largest state difference {diff:.2g} of the state's range")
        if Path(path).name == "bicycle_locked_turn.yaml" and ratio < TARGET:
            verdict = "FAIL"
    print(f"target bicycle_locked_turn >= {TARGET}x: {verdict}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
