"""Multiport fields: C-, I- and R-fields with ports declared per element.

    chamber: {type: CF, ports: [m, V], effort: {m: "…", V: "…"}}

A field's laws are a mapping port → expression. Own variables, per port P:
CF: q_P (displacement) and f_P (its rate); IF: p_P (momentum) and e_P; RF: f_P
in an `effort` law, e_P in a `flow` law. Outside the field its variables are
X.P.e, X.P.f and the states X.P.q (CF) or X.P.p (IF).
"""
from __future__ import annotations

import sympy as sp

from .registry import ElementKind, LawDecl, Storage
from .storage import stored_energy

FieldStorage = Storage  # per-port preference, as for one-port storage


class FieldFree:
    """Every port free; the preferred form follows the given law (effort law: effort out)."""

    kind = "field_free"
    preferred_sets_effort = True

    def propagate(self, flags):
        return flags

    def fixed(self, n):
        return [None] * n


def _own_map(ctx, letter: str, var: str) -> dict:
    """{X.letter_P: X.P.var} for every port P (e.g. X.q_V -> X.V.q)."""
    return {ctx.own(f"{letter}_{p}"): ctx.port_var(p, var) for p in ctx.port_names()}


def _law_for(ctx, key: str, port: str):
    expr = ctx.laws.get(f"{key}.{port}")
    if expr is None:
        raise ctx.LawError(f"no '{key}' law for port '{port}' (give one expression per port)")
    return expr


def _cf_relations(ctx):
    sub = {**_own_map(ctx, "q", "q"), **_own_map(ctx, "f", "f")}
    bad = [p for p in ctx.port_names() if not ctx.sets_effort(p)]
    if bad:
        raise ctx.LawError(f"a C-field needs integral causality on every port; port(s) {', '.join(bad)} got "
                           "derivative causality")
    for p in ctx.port_names():
        ctx.state_port(p, "q", ctx.f(p))
        ctx.assign(ctx.e(p), _law_for(ctx, "effort", p).xreplace(sub))


def _if_relations(ctx):
    bad = [p for p in ctx.port_names() if ctx.sets_effort(p)]
    if bad:
        raise ctx.LawError(f"an I-field needs integral causality on every port; port(s) {', '.join(bad)} got "
                           "derivative causality")
    ports = ctx.port_names()
    p_syms = [ctx.port_var(p, "p") for p in ports]
    if "mass_matrix" in ctx.laws:
        M = ctx.laws["mass_matrix"]
        if M.shape != (len(ports), len(ports)):
            raise ctx.LawError(f"mass_matrix must be {len(ports)}×{len(ports)} (one row and column per port)")
        flows = M.inv() * sp.Matrix(p_syms) if len(ports) <= 4 else M.LUsolve(sp.Matrix(p_syms))
        flows = list(flows)
    else:
        sub = {**_own_map(ctx, "p", "p"), **_own_map(ctx, "e", "e")}
        flows = [_law_for(ctx, "flow", p).xreplace(sub) for p in ports]
    for p, fl in zip(ports, flows):
        ctx.state_port(p, "p", ctx.e(p))
        ctx.assign(ctx.f(p), fl)


def _rf_relations(ctx):
    ports = ctx.port_names()
    form = "effort" if any(k.startswith("effort.") for k in ctx.laws) else "flow"
    if form == "effort":
        sub = _own_map(ctx, "f", "f")
        laws = {p: (ctx.e(p), _law_for(ctx, "effort", p).xreplace(sub)) for p in ports}
    else:
        sub = _own_map(ctx, "e", "e")
        laws = {p: (ctx.f(p), _law_for(ctx, "flow", p).xreplace(sub)) for p in ports}
    wanted = [ctx.e(p) if ctx.sets_effort(p) else ctx.f(p) for p in ports]
    if all(laws[p][0] == w for p, w in zip(ports, wanted)):
        for p in ports:
            ctx.assign(*laws[p])
        return
    # mixed causality: solve the vector law for the variables this causality asks of the field
    eqs = [sp.Eq(lhs, rhs) for lhs, rhs in laws.values()]
    try:
        sols = sp.solve(eqs, wanted, dict=True)
    except (NotImplementedError, ValueError, TypeError):
        sols = []
    sols = [s for s in sols if all(w in s for w in wanted) and not any(v.has(sp.I) for v in s.values())]
    if len(sols) != 1:
        raise ctx.LawError(f"the R-field law cannot be solved for {', '.join(map(str, wanted))} in the causality "
                           f"it received ({'no' if not sols else len(sols)} closed-form solution(s)); give the law "
                           "in the other form")
    for w in wanted:
        ctx.assign(w, sols[0][w])


def _field_energy(letter: str, key: str):
    def energy(ctx):
        ports = ctx.port_names()
        xs = [ctx.port_var(p, letter) for p in ports]
        if "mass_matrix" in ctx.laws:
            P = sp.Matrix(xs)
            return (P.T * ctx.laws["mass_matrix"].inv() * P)[0] / 2 if len(ports) <= 4 else None
        sub = _own_map(ctx, letter, letter)
        rate = {"q": "f", "p": "e"}[letter]
        if any(ctx.own(f"{rate}_{p}") in _law_for(ctx, key, p).free_symbols for p in ports):
            return None  # a rate-dependent law is not a pure storage law: no stored energy
        s = sp.Dummy("s", real=True, positive=True)
        integrand = sp.Add(*[_law_for(ctx, key, p).xreplace(sub).xreplace({x: s * x for x in xs}) * x
                             for p, x in zip(ports, xs)])
        return stored_energy(integrand, (s, 0, 1))
    return energy


KINDS = (
    ElementKind(
        name="CF", family="fields",
        description="n-port C-field: e_P = φ_P(q_1 … q_n) per port (e.g. a gas chamber, Eq. 6.19–6.24)",
        ports=(), laws=(LawDecl("effort", "mapping port → e of that port as an expression of q_<port> "
                                "(and f_<port>) of all ports and any model variable"),),
        law_required=True, rule=FieldStorage(integral_sets_effort=True),
        causality_doc="integral on every port (imposes every effort from the displacements)",
        relations=_cf_relations, modulated=True, state="q", role="storage", energy=_field_energy("q", "effort"),
        field=True,
    ),
    ElementKind(
        name="IF", family="fields",
        description="n-port I-field: flows from momenta, f = M⁻¹ p or f_P = φ_P(p_1 … p_n)",
        ports=(), laws=(LawDecl("mass_matrix", "n×n matrix of expressions (may depend on model variables)"),
                        LawDecl("flow", "mapping port → f of that port as an expression of p_<port> of all "
                                "ports and any model variable")),
        law_required=True, rule=FieldStorage(integral_sets_effort=False),
        causality_doc="integral on every port (imposes every flow from the momenta)",
        relations=_if_relations, modulated=True, state="p", role="storage",
        energy=_field_energy("p", "flow"), field=True,
    ),
    ElementKind(
        name="RF", family="fields",
        description="n-port R-field with a vector law (e.g. a mass-action reaction, Eq. 6.109–6.112)",
        ports=(), laws=(LawDecl("effort", "mapping port → e as an expression of f_<port> of all ports"),
                        LawDecl("flow", "mapping port → f as an expression of e_<port> of all ports")),
        law_required=True, rule=FieldFree(),
        causality_doc="any; a law given in one form is solved symbolically for the causality received",
        relations=_rf_relations, modulated=True, role="dissipator", field=True,
        power_loss=lambda ctx: sp.Add(*[ctx.e(p) * ctx.f(p) for p in ctx.port_names()]),
    ),
)
