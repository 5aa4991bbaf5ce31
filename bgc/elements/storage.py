"""C and I: the energy-storing one-ports."""
from __future__ import annotations

import math
from functools import lru_cache

import sympy as sp

from .registry import ElementKind, LawDecl, PortDecl, Storage

Ddt = sp.Function("Ddt")  # marks a time derivative imposed by derivative causality


def c_effort(ctx) -> sp.Expr:
    q = ctx.own("q")
    return {"stiffness": lambda k: k * q, "compliance": lambda c: q / c,
            "capacitance": lambda c: q / c, "effort": lambda law: law}[ctx.law_key](ctx.law)


def i_flow(ctx) -> sp.Expr:
    p = ctx.own("p")
    return {"mass": lambda m: p / m, "inertia": lambda m: p / m, "inductance": lambda m: p / m,
            "flow": lambda law: law}[ctx.law_key](ctx.law)


def _c_relations(ctx):
    if ctx.sets_effort("port"):  # integral: q = ∫ f, e = φ(q)
        ctx.state("q", ctx.f("port"))
        ctx.assign(ctx.e("port"), c_effort(ctx))
    else:  # derivative: f = d/dt q with q = φ⁻¹(e)
        ctx.assign(ctx.f("port"), Ddt(ctx.invert(c_effort(ctx), ctx.own("q"), ctx.e("port"))))


def _i_relations(ctx):
    if not ctx.sets_effort("port"):  # integral: p = ∫ e, f = φ(p)
        ctx.state("p", ctx.e("port"))
        ctx.assign(ctx.f("port"), i_flow(ctx))
    else:  # derivative: e = d/dt p with p = φ⁻¹(f)
        ctx.assign(ctx.e("port"), Ddt(ctx.invert(i_flow(ctx), ctx.own("p"), ctx.f("port"))))


def _rate_loss(law_fn, rate):
    def loss(ctx):
        if ctx.law_key in {"stiffness", "mass", "inertia", "inductance", "compliance", "capacitance"}:
            return None
        phi = law_fn(ctx)
        r = ctx.own(rate)
        if r not in phi.free_symbols:
            return None
        return sp.expand((phi - phi.xreplace({r: 0})) * r)
    return loss


# what sympy raises when it cannot integrate a law a user may write (a law it has no rule
# for, or one whose pieces it cannot compare); anything else is a bug and surfaces as one
INTEGRATION_FAILURES = (NotImplementedError, ValueError, sp.PolynomialError, sp.polys.polyerrors.CoercionFailed)

# functions a stored energy may contain: what generated code prints (the expression
# whitelist and the piecewise forms); sympy's antiderivatives may bring others (erfi, Si)
_PRINTABLE = (sp.sin, sp.cos, sp.tan, sp.asin, sp.acos, sp.atan, sp.atan2, sp.sinh, sp.cosh, sp.tanh,
              sp.asinh, sp.acosh, sp.atanh, sp.exp, sp.log, sp.Abs, sp.sign, sp.Max, sp.Min, sp.Piecewise)


def stored_energy(integrand: sp.Expr, limits: tuple) -> sp.Expr | None:
    """∫ integrand over limits in closed form, or None when there is none that generated
    code can evaluate: sympy has no rule (unevaluated integral), the antiderivative is a
    special function outside the printable set, it is not real (a law with a pole
    in the range: 1/(1 − q²) gives a constant iπ/2), or it fails the numerical check
    against quadrature. The caller warns, naming the element."""
    s, lo, hi = limits
    # the same law in other instances (four wheels, a library part in many models) differs
    # only in its symbols' names: integrate and check it once, in canonical symbols
    free = sorted((sp.sympify(integrand).free_symbols | sp.sympify(lo).free_symbols
                   | sp.sympify(hi).free_symbols) - {s}, key=str)
    canon = {x: sp.Symbol(f"_bgc_e{i}", **x.assumptions0) for i, x in enumerate(free)}
    canon[s] = sp.Symbol("_bgc_s", **s.assumptions0)
    key = tuple(sp.sympify(e).xreplace(canon) for e in (integrand, lo, hi))
    result = _stored_energy_canonical(canon[s], *key)
    return None if result is None else result.xreplace({v: k for k, v in canon.items()})


@lru_cache(maxsize=2048)
def _stored_energy_canonical(s, integrand, lo, hi):
    for attempt in (_definite, _by_antiderivative):
        try:
            result = attempt(integrand, s, lo, hi)
        except INTEGRATION_FAILURES:
            continue
        if result is None or result.has(sp.Integral, sp.I, sp.zoo, sp.oo, sp.nan):
            continue
        if any(not isinstance(f, _PRINTABLE) for f in result.atoms(sp.Function)):
            continue
        if _agrees_with_quadrature(integrand, result, s, lo, hi):
            return result
    return None


def _definite(integrand, s, lo, hi):
    return sp.integrate(integrand, (s, lo, hi))


def _by_antiderivative(integrand, s, lo, hi):
    # sympy's definite integral of nested Min/Max laws with symbolic bounds can be wrong
    # (∫₀^q k·(s − max(−b, min(b, s))) ds is 0 for q < 0); F(hi) − F(lo) of the
    # indefinite integral is not
    antiderivative = sp.integrate(integrand, s)
    if antiderivative.has(sp.Integral):
        return None
    return antiderivative.xreplace({s: hi}) - antiderivative.xreplace({s: lo})


def _agrees_with_quadrature(integrand, result, s, lo, hi, samples: int = 12) -> bool:
    """The closed form against adaptive quadrature at seeded random values of the free symbols.
    Samples where either side is not a finite real (a law outside its domain) are skipped;
    with none left the closed form is kept, as it was before this check."""
    import random
    free = sorted((integrand.free_symbols | result.free_symbols) - {s}, key=str)
    rng = random.Random(0)
    limit_symbols = sp.sympify(hi).free_symbols
    f = sp.lambdify([s, *free], integrand, modules=["math"])
    lo_f, hi_f, res_f = (sp.lambdify(free, e, modules=["math"]) for e in (lo, hi, result))
    checked = 0
    for _ in range(4 * samples):
        if checked == samples:
            break
        # the state (the upper limit) over both signs and past typical kinks; parameters
        # mostly positive, as laws are written for, sometimes not
        values = [rng.uniform(-3.0, 3.0) if x in limit_symbols
                  else rng.uniform(0.2, 1.5) if rng.random() < 0.75 else rng.uniform(-1.5, 1.5) for x in free]
        try:
            a, b, closed = float(lo_f(*values)), float(hi_f(*values)), float(res_f(*values))
            numeric = _adaptive_simpson(lambda t: float(f(t, *values)), a, b)
        except (ValueError, TypeError, ZeroDivisionError, OverflowError):
            continue
        if not (math.isfinite(closed) and math.isfinite(numeric)):
            continue
        checked += 1
        if abs(closed - numeric) > 1e-7 * max(1.0, abs(numeric)):
            return False
    return True


def _adaptive_simpson(f, a: float, b: float, tol: float = 1e-11, max_intervals: int = 20_000) -> float:
    """∫ f from a to b by adaptive Simpson with Richardson's correction, nan when it does not
    converge within max_intervals (a pole). It refines around kinks of min/max laws. Ours, not
    scipy's quad: importing scipy.integrate alone cost `bgc check` 0.6 s."""
    if a == b:
        return 0.0
    fa, fm, fb = f(a), f((a + b) / 2), f(b)
    whole = (b - a) / 6 * (fa + 4 * fm + fb)
    stack = [(a, b, fa, fm, fb, whole, tol * max(1.0, abs(whole)))]
    total, intervals = 0.0, 0
    while stack:
        a, b, fa, fm, fb, whole, eps = stack.pop()
        m = (a + b) / 2
        flm, frm = f((a + m) / 2), f((m + b) / 2)
        left, right = (m - a) / 6 * (fa + 4 * flm + fm), (b - m) / 6 * (fm + 4 * frm + fb)
        delta = left + right - whole
        intervals += 1
        if abs(delta) <= 15 * eps or abs(b - a) <= 1e-13 * max(1.0, abs(a)):
            total += left + right + delta / 15
        elif intervals > max_intervals:
            return math.nan
        else:
            stack.append((a, m, fa, flm, fm, left, eps / 2))
            stack.append((m, b, fm, frm, fb, right, eps / 2))
    return total


def _energy(law_fn, var):
    rate = "f" if var == "q" else "e"

    def energy(ctx):
        x = ctx.own(var)
        if ctx.law_key in {"stiffness", "mass", "inertia", "inductance"}:
            return x ** 2 * ctx.law / 2 if ctx.law_key == "stiffness" else x ** 2 / (2 * ctx.law)
        if ctx.law_key in {"compliance", "capacitance"}:
            return x ** 2 / (2 * ctx.law)
        s = sp.Dummy("s", real=True)
        # stored energy: the law at zero rate (for e = k q + c f, ½ k q²); the rate part is
        # dissipation (see _rate_loss)
        phi = law_fn(ctx).xreplace({ctx.own(rate): 0}).xreplace({x: s})
        return stored_energy(phi, (s, 0, x))
    return energy


PORT = (PortDecl("port", "in"),)

KINDS = (
    ElementKind(
        name="C", family="storage",
        description="capacitive storage (spring, capacitor, tank): e = φ(q), q = ∫ f dt",
        ports=PORT,
        laws=(LawDecl("stiffness", "linear: e = k·q"),
              LawDecl("compliance", "linear: e = q / c"),
              LawDecl("capacitance", "linear: e = q / C (electrical alias of compliance)"),
              LawDecl("effort", "nonlinear: e as an expression of the displacement q (and of its rate f, "
                      "for strain-rate effects such as Eq. 6.66)", own=("q", "f"))),
        law_required=True, rule=Storage(integral_sets_effort=True),
        causality_doc="integral preferred (imposes effort from its state q); derivative allowed",
        relations=_c_relations, state="q", role="storage", energy=_energy(c_effort, "q"),
        rate_loss=_rate_loss(c_effort, "f"),
    ),
    ElementKind(
        name="I", family="storage",
        description="inertive storage (mass, inertia, inductor): f = φ(p), p = ∫ e dt",
        ports=PORT,
        laws=(LawDecl("mass", "linear: f = p / m"),
              LawDecl("inertia", "linear: f = p / J (rotational alias of mass)"),
              LawDecl("inductance", "linear: f = p / L (electrical alias of mass)"),
              LawDecl("flow", "nonlinear: f as an expression of the momentum p (and of its rate e)",
                      own=("p", "e"))),
        law_required=True, rule=Storage(integral_sets_effort=False),
        causality_doc="integral preferred (imposes flow from its state p); derivative allowed",
        relations=_i_relations, state="p", role="storage", energy=_energy(i_flow, "p"),
        rate_loss=_rate_loss(i_flow, "e"),
    ),
)
