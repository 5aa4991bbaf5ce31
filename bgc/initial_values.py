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


def steady_states(spec, states) -> list[str]:
    """The states marked steady, in model order."""
    if spec == STEADY:
        return list(states)
    return [s for s in states if isinstance(spec, dict) and spec.get(s) == STEADY]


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
    steady = set(steady_states(spec, states))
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

    Every state marked: the square system ẋ(x) = 0 (scipy.optimize.root, hybr). Some
    marked: ẋ(x) = 0 for all rates with only the marked states free, solved in the
    least-squares sense (scipy.optimize.least_squares) and accepted only when the rates
    do vanish: the given states must admit a steady state.
    """
    from scipy.optimize import least_squares, root
    states = list(mod.STATES)
    idx = [states.index(s) for s in marked]
    if not idx:
        return x0, None
    x = np.array(x0, dtype=float)
    u, p = list(u0), tuple(params)
    square = len(idx) == len(states)

    def full(z):
        y = x.copy()
        y[idx] = z
        return y

    def rates(z):
        return np.asarray(mod.rhs(t0, full(z).tolist(), u, p), dtype=float)

    jac = None
    if getattr(mod, "HAS_JACOBIAN", True):
        def jac(z):
            return np.asarray(mod.jac(t0, full(z).tolist(), u, p), dtype=float)[:, idx]
    with np.errstate(all="ignore"):
        try:
            f0 = rates(x[idx])
            scale = max(1.0, float(np.max(np.abs(f0), initial=0.0))) if np.all(np.isfinite(f0)) else 1.0
            if square:
                sol = root(rates, x[idx], jac=jac, method="hybr", options={"xtol": STEADY_ROOT_TOL})
            else:
                sol = least_squares(rates, x[idx], jac=jac if jac is not None else "2-point", method="lm",
                                    xtol=STEADY_ROOT_TOL, ftol=STEADY_ROOT_TOL, gtol=STEADY_ROOT_TOL)
            z = np.asarray(sol.x, dtype=float)
            f = rates(z)
        except (ValueError, ArithmeticError, np.linalg.LinAlgError) as exc:
            return x, f"evaluating the model failed ({type(exc).__name__}: {exc})"
    bad = ~np.isfinite(f)
    tol = STEADY_RESIDUAL * scale
    if not bad.any() and np.max(np.abs(f), initial=0.0) <= tol and np.all(np.isfinite(z)):
        return full(z), None
    order = np.argsort(-np.where(bad, np.inf, np.abs(f)))[:3]
    worst = ", ".join(f"d{states[i]}/dt = {f[i]:.3g}" for i in order)
    reason = sol.message if not sol.success else f"the rates stay above {tol:.3g}"
    given = "" if square else " with the other states as given"
    return x, f"no steady state found{given} ({reason}); largest residuals: {worst}"
