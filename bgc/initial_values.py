"""A scenario's `initial:` → the initial state vector.

Each state takes, in this order of precedence: the scenario's number, the value of
the scenario's expression, or the model's own initial value (0 unless the model
says otherwise). Expressions are read by bgc's safe parser (never evaluated as
Python) and may use parameters (after `--set`) and the initial values of other
states; they are computed in dependency order, and a cycle among them is an error.

`steady` (for the whole mapping, or as the value of single states) marks the states
solved for a steady state: with the inputs and discrete variables at their values at
the start time and the unmarked states as given, ẋ(x) = 0 is solved for the marked
states (scipy.optimize.root, or least squares when only some are marked, with the
generated Jacobian when the model has one), starting from the model's initial values.
`steady: all` as an entry of the mapping marks every state and makes the other entries
the starting guess (a gas model whose states are 0 by default has no rates there).
"""
from __future__ import annotations

import math

import numpy as np
import sympy as sp

from .errors import Diagnostic, error
from .expr import USER_INPUT_ERRORS, DictNamespace, parse_expression
from .naming import sym

STEADY = "steady"
STEADY_RESIDUAL = 1e-9   # |ẋ| accepted, relative to the largest |ẋ| at the starting guess (and at least 1e-9)
STEADY_ROOT_TOL = 1e-12  # scipy's xtol: relative change of the solution between iterations
NEWTON_POLISH_STEPS = 5  # plain Newton steps after hybr, kept only while they shrink the rates
# Pseudo-transient continuation: BDF on the frozen-input dynamics. rtol 1e-6 follows the
# transient closely enough not to jump to a spurious root; atol 1e-12 sits below every
# state of the shipped models (gas masses of ~1e-8 kg); 1e15 s of pseudo time and 20 000
# steps bound the effort. Newton takes over once |ẋ| is within 1e4 of its tolerance.
PTC_RTOL, PTC_ATOL, PTC_T_BOUND, PTC_MAX_STEPS, PTC_HANDOVER = 1e-6, 1e-12, 1e15, 20000, 1e4


STEADY_ALL = "all"  # `steady: all` in an initial mapping: every state steady, the entries a guess


def steady_states(spec, states) -> list[str]:
    """The states marked steady, in model order."""
    if spec == STEADY or guessed_steady(spec):
        return list(states)
    return [s for s in states if isinstance(spec, dict) and spec.get(s) == STEADY]


def guessed_steady(spec) -> bool:
    """Whether an initial mapping says `steady: all`: its other entries are then where the
    steady solve starts, not fixed values."""
    return isinstance(spec, dict) and spec.get(STEADY) == STEADY_ALL


def bad_steady_key(spec) -> str | None:
    """The complaint about a `steady:` entry of an initial mapping other than `steady: all`."""
    if isinstance(spec, dict) and STEADY in spec and spec[STEADY] != STEADY_ALL:
        return (f"'steady:' in an initial mapping takes the value 'all' (every state solved, the other "
                f"entries as the starting guess), got {spec[STEADY]!r}")
    return None


def initial_state(mod, spec, values: dict, at) -> tuple[np.ndarray, list[Diagnostic]]:
    """x0 from the model's defaults and the numbers and expressions of `spec`.

    `values` are the parameter values in effect; `at(path)` is the span of a scenario
    node. States marked steady keep the model's value here (solve_steady follows).
    """
    states = list(mod.STATES)
    x0 = np.array(mod.INITIAL, dtype=float) if states else np.zeros(0)
    if spec == STEADY or not spec:
        return x0, []
    diags: list[Diagnostic] = []
    # with `steady: all` every entry is a guess computed before the solve, so may use any other
    steady = set() if guessed_steady(spec) else set(steady_states(spec, states))
    known = {**{p: sym(p) for p in values}, **{s: sym(s) for s in states}}
    ns = DictNamespace(known)
    exprs: dict[str, sp.Expr] = {}
    for name, v in spec.items():
        if name not in states or (isinstance(v, str) and v.strip().lower() == STEADY):
            continue  # unknown names and a misspelt 'Steady' are reported by the caller
        if isinstance(v, str):
            expr, d = parse_expression(v, ns, at(("initial", name)), subject=name)
            diags += d
            if expr is not None:
                exprs[name] = expr
        else:
            x0[states.index(name)] = float(v)
    state_syms = {sym(s): s for s in states}
    deps = {n: {state_syms[s] for s in e.free_symbols if s in state_syms} for n, e in exprs.items()}
    for name, ds in deps.items():
        for s in sorted(ds & steady):
            diags.append(error("BGC601", f"initial value of '{name}' uses '{s}', which is solved for the "
                               "steady state afterwards; give it a number or an expression instead",
                               at(("initial", name)), subject=name))
    cycle = _cycle({n: ds & set(exprs) for n, ds in deps.items()})
    if cycle:
        diags.append(error("BGC601", "initial values refer to each other in a cycle: " + " → ".join(cycle),
                           at(("initial", cycle[0])), subject=cycle[0]))
    if diags:
        return x0, diags
    params = {sym(p): sp.Float(v) for p, v in values.items()}
    for name in _order(deps, exprs):
        subs = {**params, **{sym(s): sp.Float(x0[states.index(s)]) for s in deps[name]}}
        try:
            r = exprs[name].xreplace(subs).evalf()
            value = None if r.has(sp.zoo, sp.nan, sp.oo, -sp.oo) else complex(r)
        except USER_INPUT_ERRORS as exc:
            diags.append(error("BGC601", f"initial value of '{name}' cannot be computed: {exc}",
                               at(("initial", name)), subject=name))
            continue
        if value is None or value.imag != 0 or not math.isfinite(value.real):
            what = ("has no finite value (a division by zero?)" if value is None
                    else f"is not real ({value.real:g}{value.imag:+g}j)" if value.imag != 0
                    else f"is not finite ({value.real:g})")
            diags.append(error("BGC601", f"initial value of '{name}' {what} with these parameters",
                               at(("initial", name)), subject=name))
            continue
        x0[states.index(name)] = value.real
    return x0, diags


def _cycle(deps: dict[str, set[str]]) -> list[str] | None:
    """One cycle of the dependency graph (as a closed path of names), or None."""
    colour: dict[str, int] = {}
    for start in sorted(deps):
        if colour.get(start):
            continue
        path, stack = [], [(start, iter(sorted(deps[start])))]
        colour[start] = 1
        path.append(start)
        while stack:
            node, it = stack[-1]
            nxt = next(it, None)
            if nxt is None:
                colour[node] = 2
                stack.pop()
                path.pop()
            elif colour.get(nxt) == 1:
                return path[path.index(nxt):] + [nxt]
            elif not colour.get(nxt):
                colour[nxt] = 1
                path.append(nxt)
                stack.append((nxt, iter(sorted(deps.get(nxt, ())))))
    return None


def _order(deps: dict[str, set[str]], exprs: dict) -> list[str]:
    """Expression entries in an order where each comes after the entries it uses (no cycles)."""
    done: list[str] = []
    seen: set[str] = set()

    def visit(n):
        if n in seen:
            return
        seen.add(n)
        for d in sorted(deps[n] & set(exprs)):
            visit(d)
        done.append(n)
    for n in sorted(exprs):
        visit(n)
    return done


def solve_steady(mod, x0: np.ndarray, marked: list[str], t0: float, u0: list, params: tuple) -> tuple[
        np.ndarray, str | None]:
    """x0 with the `marked` states chosen so that every rate vanishes; (x, None) or (x0, why not).

    Every state marked: the square system ẋ(x) = 0, by Newton (scipy.optimize.root, hybr)
    from x0; when that fails, by pseudo-transient continuation (the model's own dynamics,
    inputs frozen at t0, integrated by a stiff solver whose steps grow as the rates fade)
    and a Newton polish from where it ends. Some marked: ẋ(x) = 0 for all rates with only
    the marked states free, solved in the least-squares sense (scipy.optimize.least_squares)
    and accepted only when the rates do vanish: the given states must admit a steady state.
    """
    from scipy.optimize import least_squares
    states = list(mod.STATES)
    idx = [states.index(s) for s in marked]
    if not idx:
        return x0, None
    x = np.array(x0, dtype=float)
    u, p = list(u0), tuple(params)
    square = len(idx) == len(states)
    rows = list(range(len(states)))
    has_jac = getattr(mod, "HAS_JACOBIAN", True)
    if square and has_jac:
        idx = rows = _moving(mod, x, t0, u, p)

    def full(z):
        y = x.copy()
        y[idx] = z
        return y

    def rates(z):
        return np.asarray(mod.rhs(t0, full(z).tolist(), u, p), dtype=float)[rows]

    jac = None
    if has_jac:
        def jac(z):
            return np.asarray(mod.jac(t0, full(z).tolist(), u, p), dtype=float)[np.ix_(rows, idx)]
    with np.errstate(all="ignore"):
        try:
            f0 = rates(x[idx])
        except (ValueError, ArithmeticError) as exc:
            f0 = None
            why = f"{type(exc).__name__}: {exc}"
        if f0 is None or not np.all(np.isfinite(f0)):
            zero = [states[i] for i in idx if x[i] == 0.0]
            hint = (f"; these start at 0: {_listed(zero)}. Give starting values: an initial mapping with "
                    "'steady: all' takes its other entries as the starting guess") if zero else ""
            what = why if f0 is None else "not finite: " + _listed(
                [states[i] for i in np.flatnonzero(~np.isfinite(f0))])
            return x, f"the rates cannot be evaluated at the starting guess ({what}){hint}"
        scale = max(1.0, float(np.max(np.abs(f0), initial=0.0)))
        tol = STEADY_RESIDUAL * scale
        try:
            if square:
                z, f, reason = _newton(rates, jac, x[idx], tol)
                if reason is not None:
                    z_pt, reason_pt = _pseudo_transient(rates, jac, x[idx], tol)
                    if reason_pt is None:
                        z, f, reason = _newton(rates, jac, z_pt, tol)
                    else:
                        reason += f"; pseudo-transient continuation: {reason_pt}"
            else:
                sol = least_squares(rates, x[idx], jac=jac if jac is not None else "2-point", method="lm",
                                    xtol=STEADY_ROOT_TOL, ftol=STEADY_ROOT_TOL, gtol=STEADY_ROOT_TOL)
                z = np.asarray(sol.x, dtype=float)
                f = rates(z)
                reason = None if _accepted(z, f, tol) else (
                    sol.message if not sol.success else f"the rates stay above {tol:.3g}")
        except (ValueError, ArithmeticError, np.linalg.LinAlgError) as exc:
            return x, f"evaluating the model failed ({type(exc).__name__}: {exc})"
    if reason is None:
        return full(z), None
    bad = ~np.isfinite(f)
    order = np.argsort(-np.where(bad, np.inf, np.abs(f)))[:3]
    worst = ", ".join(f"d{states[rows[k]]}/dt = {f[k]:.3g}" for k in order)
    given = "" if square else " with the other states as given"
    return x, f"no steady state found{given} ({reason}); largest residuals: {worst}"


def _moving(mod, x, t0, u, p) -> list[str]:
    """The states whose rate is not identically zero at x: a state with zero rate and a zero
    row of the Jacobian (the volume of a rigid-walled gas channel, held by a zero-flow
    source) keeps its given value; left free it would make the Newton system singular and
    drift along the family of steady states it spans, away from the given one."""
    with np.errstate(all="ignore"):
        try:
            f = np.asarray(mod.rhs(t0, x.tolist(), u, p), dtype=float)
            J = np.asarray(mod.jac(t0, x.tolist(), u, p), dtype=float)
        except (ValueError, ArithmeticError):
            return list(range(len(x)))
    held = (f == 0.0) & np.all(J == 0.0, axis=1)
    return [i for i in range(len(x)) if not held[i]]


def _listed(names: list[str], most: int = 6) -> str:
    return ", ".join(names[:most]) + (f" and {len(names) - most} more" if len(names) > most else "")


def _accepted(z, f, tol) -> bool:
    return bool(np.all(np.isfinite(z)) and np.all(np.isfinite(f)) and np.max(np.abs(f), initial=0.0) <= tol)


def _newton(rates, jac, z0, tol):
    """(z, f, None) when hybr from z0 reaches |ẋ| <= tol, else (z, f, why not). A few plain
    Newton steps follow while they still shrink the rates: hybr stops on the size of its
    step, and the extra steps bring the rates of small quantities (kg/s of a gas channel,
    far below the acceptance tolerance) down to rounding."""
    from scipy.optimize import root
    sol = root(rates, z0, jac=jac, method="hybr", options={"xtol": STEADY_ROOT_TOL})
    z = np.asarray(sol.x, dtype=float)
    f = rates(z)
    if jac is not None and np.all(np.isfinite(f)):
        for _ in range(NEWTON_POLISH_STEPS):
            try:
                z_new = z - np.linalg.solve(jac(z), f)
            except np.linalg.LinAlgError:
                break
            f_new = rates(z_new)
            if not (np.all(np.isfinite(f_new)) and np.max(np.abs(f_new)) < np.max(np.abs(f))):
                break
            z, f = z_new, f_new
    if _accepted(z, f, tol):
        return z, f, None
    return z, f, (sol.message if not sol.success else f"the rates stay above {tol:.3g}").rstrip(". \n")


def _pseudo_transient(rates, jac, z0, tol):
    """(z, None) near a steady state reached by following the model's own dynamics, or
    (z0, why not). A stiff solver (BDF, the generated Jacobian) runs with the inputs held
    at the start time; its steps grow as the transients die out, so it reaches in a few
    hundred steps the long-run state of slow thermal modes as of fast gas modes. It stops
    when the rates are within PTC_HANDOVER of the acceptance tolerance, where Newton takes over."""
    from scipy.integrate import BDF
    solver = BDF(lambda t, y: rates(y), 0.0, np.array(z0, dtype=float), PTC_T_BOUND, rtol=PTC_RTOL,
                 atol=PTC_ATOL, jac=(lambda t, y: jac(y)) if jac is not None else None)
    for _ in range(PTC_MAX_STEPS):
        msg = solver.step()
        if solver.status == "failed" or msg is not None:
            return z0, f"the integration stopped at pseudo-time {solver.t:.3g} s ({msg})"
        f = rates(solver.y)
        if not np.all(np.isfinite(f)):
            return z0, f"the rates became non-finite at pseudo-time {solver.t:.3g} s"
        if np.max(np.abs(f)) <= PTC_HANDOVER * tol:
            return np.array(solver.y), None
        if solver.status == "finished":
            break
    return z0, (f"the rates stayed above {PTC_HANDOVER * tol:.3g} after {PTC_MAX_STEPS} steps "
                f"(pseudo-time {solver.t:.3g} s)")
