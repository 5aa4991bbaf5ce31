"""R: the dissipating one-port, in either causality."""
from __future__ import annotations

from .registry import ElementKind, Free, LawDecl, PortDecl


def _r_relations(ctx):
    e, f = ctx.e("port"), ctx.f("port")
    key, law = ctx.law_key, ctx.law
    if ctx.sets_effort("port"):  # resistance causality: flow in, effort out
        expr = {"resistance": lambda: law * f, "conductance": lambda: f / law,
                "effort": lambda: law, "flow": lambda: ctx.invert(law, e, f)}[key]()
        ctx.assign(e, expr)
    else:  # conductance causality: effort in, flow out
        expr = {"resistance": lambda: e / law, "conductance": lambda: law * e,
                "flow": lambda: law, "effort": lambda: ctx.invert(law, f, e)}[key]()
        ctx.assign(f, expr)


def _port_power(ctx):
    return ctx.e("port") * ctx.f("port")


def _rs_relations(ctx):
    """RS: a resistor whose dissipated power leaves as entropy flow Ṡ = P/T at its heat port."""
    if ctx.law is not None and ctx.law_key in ("effort", "flow"):
        # a nonlinear law names the power port's variables as the own `f`/`e` (X.f, X.e); RS
        # is a two-port, so they are X.port.f and X.port.e
        ctx.law = ctx.law.xreplace({ctx.own("f"): ctx.f("port"), ctx.own("e"): ctx.e("port")})
    _r_relations(ctx)
    ctx.assign(ctx.f("heat"), ctx.e("port") * ctx.f("port") / ctx.e("heat"))


def _r_kind(name, modulated, description):
    what = "any model variable" if modulated else "parameters, inputs and t"
    return ElementKind(
        name=name, family="resistors", description=description,
        ports=(PortDecl("port", "in"),),
        laws=(LawDecl("resistance", f"linear: e = r·f, r an expression of {what}"),
              LawDecl("conductance", f"linear: f = g·e, g an expression of {what}"),
              LawDecl("effort", f"nonlinear: e as an expression of the flow f (and {what})", own=("f",)),
              LawDecl("flow", f"nonlinear: f as an expression of the effort e (and {what})", own=("e",))),
        law_required=True, rule=Free(preferred_sets_effort=True),
        causality_doc="either; a nonlinear law given in one form is inverted symbolically when needed",
        relations=_r_relations, role="dissipator", modulated=modulated, power_loss=_port_power,
    )


class _RSRule:
    """Power port free; heat port receives temperature and imposes the entropy flow."""

    kind = "rs"
    preferred_sets_effort = True

    def fixed(self, n):
        return [None, False]

    def propagate(self, flags):
        power, heat = flags
        if heat is True:
            return "the heat port must receive the temperature (effort) and impose the entropy flow"
        return [power, False]


KINDS = (
    _r_kind("R", False, "dissipation (damper, friction, resistor, orifice): e = φ(f) or f = φ⁻¹(e)"),
    _r_kind("MR", True, "modulated dissipation (clutch, valve, brake): the law may use any model variable"),
    ElementKind(
        name="RS", family="resistors",
        description="resistive source: dissipates like R on `port`; the power leaves as entropy flow "
                    "Ṡ = e·f / T through the thermal port `heat` (§1.8.2)",
        ports=(PortDecl("port", "in"), PortDecl("heat", "out")),
        laws=(LawDecl("resistance", "linear: e = r·f on the power port"),
              LawDecl("conductance", "linear: f = g·e on the power port"),
              LawDecl("effort", "nonlinear: e as an expression of f", own=("f",)),
              LawDecl("flow", "nonlinear: f as an expression of e", own=("e",))),
        law_required=True, rule=_RSRule(),
        causality_doc="power port either; heat port receives temperature, imposes entropy flow",
        relations=_rs_relations, modulated=True,
    ),
)
