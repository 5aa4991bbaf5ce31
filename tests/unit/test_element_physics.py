"""Each element kind's own physics, without a simulation (milliseconds per kind).

For every kind in the registry (bgc/elements/) a small model places one element X of
that kind between sources and storages; its sorted causal equations (bgc check's
EquationSet) are evaluated at seeded random operating points (states, inputs, time) and
X's variables are checked against the law of its family:

- TF, GY, MTF, MGY and the 0/1 junctions conserve power: Σ in = Σ out;
- R, MR, RS (at its power port), RF, RMTF and RMGY dissipate: Σ in − Σ out ≥ 0, and the
  dissipation the energy audit records for X is that difference; RS passes all of it to
  its heat port as T·Ṡ;
- C, I, CF and IF store: the gradient of the stored energy the audit uses is the effort
  (C, CF) or the flow (I, IF) the element computes;
- sensors draw no power.

Laws are the element's linear form and a nonlinear dissipative/conservative one.
Tolerances: the equations are evaluated in double precision from O(1) numbers, so
the balances hold to rounding (1e-12 relative to the terms).
A kind that is added to the registry without a case here fails test_every_kind_is_covered.
"""
from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from bgc.api import check_model
from bgc.elements import REGISTRY
from bgc.naming import TIME, sym

RNG_POINTS = 25
TOL = 1e-12

# kind -> list of (name, elements+bonds YAML); X is the element under test. Inputs u1, u2
# and states are drawn at random; "pos" cases keep them positive (a direction of power flow
# the law is written for).
CASES: dict[str, list[tuple[str, str]]] = {
    "TF": [("ratio", """
  src: {type: MSe, effort: u1}
  X: {type: TF, ratio: n}
  load: {type: I, mass: m}
bonds: [src -> X.in, X.out -> load]""")],
    "MTF": [("modulated", """
  src: {type: MSe, effort: u1}
  X: {type: MTF, ratio: "n + sin(load.p)"}
  load: {type: I, mass: m}
bonds: [src -> X.in, X.out -> load]""")],
    "GY": [("modulus", """
  src: {type: MSe, effort: u1}
  X: {type: GY, modulus: n}
  load: {type: C, stiffness: k}
bonds: [src -> X.in, X.out -> load]""")],
    "MGY": [("modulated", """
  src: {type: MSe, effort: u1}
  X: {type: MGY, modulus: "n + u2**2"}
  load: {type: C, stiffness: k}
bonds: [src -> X.in, X.out -> load]""")],
    "0": [("junction", """
  src: {type: MSe, effort: u1}
  X: {type: "0"}
  c1: {type: I, mass: m}
  r1: {type: R, resistance: c}
  ext: {type: I, mass: k}
bonds: [src -> X, X -> c1, X -> r1, {from: ext, to: X}]""")],
    "1": [("junction", """
  src: {type: MSf, flow: u1}
  push: {type: MSe, effort: u2}
  X: {type: "1"}
  c1: {type: C, stiffness: k}
  r1: {type: R, resistance: c}
  back: {type: C, stiffness: m}
bonds: [src -> X, push -> X, X -> c1, X -> r1, {from: back, to: X}]""")],
    "R": [("resistance", """
  src: {type: MSf, flow: u1}
  X: {type: R, resistance: c}
bonds: [src -> X]"""), ("quadratic damper", """
  src: {type: MSf, flow: u1}
  X: {type: R, effort: "c*f + n*f*abs(f)"}
bonds: [src -> X]"""), ("cubic conductance", """
  src: {type: MSe, effort: u1}
  X: {type: R, flow: "c*e + e**3"}
bonds: [src -> X]""")],
    "MR": [("modulated", """
  src: {type: MSf, flow: u1}
  X: {type: MR, resistance: "c + u2**2"}
bonds: [src -> X]""")],
    "RS": [("friction to heat", """
  src: {type: MSf, flow: u1}
  X: {type: RS, resistance: c}
  jt: {type: "0"}
  heat: {type: C, effort: "T0*exp(q/k)"}
bonds: [src -> X.port, X.heat -> jt, jt -> heat]"""),
           ("nonlinear effort law of its flow", """
  src: {type: MSf, flow: u1}
  X: {type: RS, effort: "c*f + f**3"}
  jt: {type: "0"}
  heat: {type: C, effort: "T0*exp(q/k)"}
bonds: [src -> X.port, X.heat -> jt, jt -> heat]"""),
           ("nonlinear flow law of its effort", """
  src: {type: MSe, effort: u1}
  X: {type: RS, flow: "c*sinh(e)"}
  jt: {type: "0"}
  heat: {type: C, effort: "T0*exp(q/k)"}
bonds: [src -> X.port, X.heat -> jt, jt -> heat]""")],
    "RMTF": [("pos: lossy gear", """
  src: {type: MSf, flow: "u1**2"}
  X: {type: RMTF, speed_ratio: n, torque_ratio: "n*(1 + c)"}
  brake: {type: MSe, effort: "u2**2"}
bonds: [src -> X.in, X.out -> brake]""")],
    "RMGY": [("pos: lossy gyrator", """
  a: {type: MSf, flow: "u1**2"}
  X: {type: RMGY, modulus_in: "n*(1 + c)", modulus_out: n}
  b: {type: MSf, flow: "-u2**2"}
bonds: [a -> X.in, X.out -> b]""")],
    "RF": [("symmetric damper", """
  s1: {type: MSf, flow: u1}
  s2: {type: MSf, flow: u2}
  X: {type: RF, ports: [a, b], effort: {a: "2*c*f_a + c*f_b", b: "c*f_a + 2*c*f_b + f_b**3"}}
bonds: [s1 -> X.a, s2 -> X.b]""")],
    "C": [("stiffness", """
  src: {type: MSf, flow: u1}
  X: {type: C, stiffness: k}
bonds: [src -> X]"""), ("hardening spring", """
  src: {type: MSf, flow: u1}
  X: {type: C, effort: "k*q + n*q**3"}
bonds: [src -> X]""")],
    "I": [("mass", """
  src: {type: MSe, effort: u1}
  X: {type: I, mass: m}
bonds: [src -> X]"""), ("nonlinear momentum law", """
  src: {type: MSe, effort: u1}
  X: {type: I, flow: "p/m + n*p**3"}
bonds: [src -> X]""")],
    "CF": [("coupled springs", """
  s1: {type: MSf, flow: u1}
  s2: {type: MSf, flow: u2}
  X: {type: CF, ports: [a, b], effort: {a: "k*q_a + c*q_b + q_a**3", b: "c*q_a + m*q_b"}}
bonds: [s1 -> X.a, s2 -> X.b]""")],
    "IF": [("mass matrix", """
  s1: {type: MSe, effort: u1}
  s2: {type: MSe, effort: u2}
  X: {type: IF, ports: [a, b], mass_matrix: [[m, c], [c, k]]}
bonds: [s1 -> X.a, s2 -> X.b]""")],
    "De": [("effort sensor", """
  src: {type: MSf, flow: u1}
  j: {type: "0"}
  spring: {type: C, stiffness: k}
  X: {type: De}
bonds: [src -> j, j -> spring, j -> X]""")],
    "Df": [("flow sensor", """
  src: {type: MSe, effort: u1}
  j: {type: "1"}
  body: {type: I, mass: m}
  X: {type: Df}
bonds: [src -> j, j -> body, j -> X]""")],
}

# kinds with nothing of their own to balance: a source imposes the given law on its port
NOT_COVERED = {
    "Se": "a source imposes its law; its power is an input of the audit, not a balance",
    "Sf": "a source imposes its law; its power is an input of the audit, not a balance",
    "MSe": "a source imposes its law; its power is an input of the audit, not a balance",
    "MSf": "a source imposes its law; its power is an input of the audit, not a balance",
}

HEADER = """bgc: 1
model: {name}
parameters: {{n: 1.7, m: 2.5, k: 3.0, c: 0.4, T0: 300.0}}
inputs: {{u1: {{}}, u2: {{}}}}
elements:"""


def _model(tmp_path, kind, yaml_body):
    p = tmp_path / f"kind_{kind}.yaml"
    p.write_text(HEADER.format(name="kind_" + ("zero" if kind == "0" else "one" if kind == "1" else kind))
                 + yaml_body + "\n", encoding="utf-8")
    r = check_model(p)
    assert r.valid and r.equations is not None, [d.headline() for d in r.errors]
    assert not r.causal.derivative, "the case must give X integral causality"
    return r


def _points(r, positive: bool):
    """Values of every variable of the sorted equations at random operating points."""
    eqs = r.equations
    rng = np.random.default_rng(7)
    params = {sym(p.name): p.value for p in r.graph.parameters}
    for _ in range(RNG_POINTS):
        v = dict(params)
        lo = 0.1 if positive else -2.0
        v.update({s: rng.uniform(lo, 2.0) for s in eqs.states})
        v.update({u: rng.uniform(lo, 2.0) for u in eqs.inputs})
        v[TIME] = rng.uniform(0, 1)
        for a in eqs.assignments:
            v[a.target] = float(a.expr.xreplace(v))
        yield v


def _var(v, name):
    return v[sym(name)]


def _element(r):
    return r.graph.element("X")


def _port_powers(r, v):
    """(power in, power out) of X: by each port's nominal direction, from the bond variables
    (a port whose bond is drawn against it has the opposite sign)."""
    el, kind = _element(r), REGISTRY[_element(r).kind]
    p_in = p_out = 0.0
    for port in el.ports:
        b = r.graph.bonds[port.bond]
        power = _var(v, f"{b.name}.e") * _var(v, f"{b.name}.f") * (1 if b.head.element == "X" else -1)
        direction = next((d.direction for d in (kind.ports or ()) if d.name == port.name), "in")
        if direction == "out":
            p_out -= power
        else:
            p_in += power
    return p_in, p_out


def _junction_balance(r, v):
    el = _element(r)
    terms = [_var(v, f"{r.graph.bonds[p.bond].name}.e") * _var(v, f"{r.graph.bonds[p.bond].name}.f")
             * (1 if r.graph.bonds[p.bond].head.element == "X" else -1) for p in el.ports]
    return sum(terms), max(abs(t) for t in terms)


def _dissipated(r, v):
    (loss,) = [e for n, e in r.equations.dissipated if n == "X"]
    return float(loss.xreplace(v))


def _energy_gradient_check(r, v):
    el = _element(r)
    kind = REGISTRY[el.kind]
    (energy,) = [e for n, e in r.equations.energies if n == "X"]
    if kind.field:
        letter = kind.state or ("q" if el.kind == "CF" else "p")
        pairs = [(sym(f"X.{p.name}.{letter}"), sym(f"X.{p.name}.{'e' if letter == 'q' else 'f'}")) for p in el.ports]
    else:
        pairs = [(sym(f"X.{kind.state}"), sym("X.e" if kind.state == "q" else "X.f"))]
    for x, y in pairs:
        grad = float(sp.diff(energy, x).xreplace(v))
        assert grad == pytest.approx(v[y], rel=TOL, abs=TOL), (x, grad, v[y])


FAMILY = {"TF": "conservative", "MTF": "conservative", "GY": "conservative", "MGY": "conservative",
          "0": "junction", "1": "junction", "R": "dissipative", "MR": "dissipative", "RS": "heat",
          "RMTF": "dissipative", "RMGY": "dissipative", "RF": "dissipative", "C": "storage", "I": "storage",
          "CF": "storage", "IF": "storage", "De": "sensor", "Df": "sensor"}


def test_every_kind_is_covered():
    missing = sorted(set(REGISTRY) - set(CASES) - set(NOT_COVERED))
    assert not missing, f"element kinds without a physics case in this file: {missing}"
    assert set(CASES) <= set(FAMILY)


@pytest.mark.parametrize("kind, name, body", [(k, n, b) for k, cases in CASES.items() for n, b in cases],
                         ids=[f"{k}-{n}" for k, cases in CASES.items() for n, _ in cases])
def test_element_physics(tmp_path, kind, name, body):
    r = _model(tmp_path, kind, body)
    assert _element(r).kind == kind
    family = FAMILY[kind]
    for v in _points(r, positive=name.startswith("pos")):
        if family == "junction":
            total, scale = _junction_balance(r, v)
            assert abs(total) <= TOL * max(scale, 1.0)
            continue
        if family == "storage":
            _energy_gradient_check(r, v)
            continue
        p_in, p_out = _port_powers(r, v)
        scale = max(abs(p_in), abs(p_out), 1.0)
        if family in ("conservative", "sensor"):
            assert p_in - p_out == pytest.approx(0.0, abs=TOL * scale)
            if family == "sensor":
                assert p_in == pytest.approx(0.0, abs=TOL * scale)
        elif family == "dissipative":
            assert p_in - p_out >= -TOL * scale
            assert _dissipated(r, v) == pytest.approx(p_in - p_out, abs=TOL * scale)
        elif family == "heat":
            # the mechanical power at `port` is dissipated (≥ 0) and all of it leaves at `heat` as T·Ṡ
            el = _element(r)
            port_b = r.graph.bonds[el.port("port").bond]
            heat_b = r.graph.bonds[el.port("heat").bond]
            p_port = _var(v, f"{port_b.name}.e") * _var(v, f"{port_b.name}.f")
            p_heat = _var(v, f"{heat_b.name}.e") * _var(v, f"{heat_b.name}.f")
            assert p_port >= -TOL * scale
            assert p_heat == pytest.approx(p_port, rel=TOL, abs=TOL)
