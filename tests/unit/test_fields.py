"""Multiport fields (CF, IF, RF), the RS element and pseudo bonds, against hand-derived results."""
import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

import bgc
from bgc.api import check_model
from bgc.naming import sym

COUPLED = """bgc: 1
model: coupled
parameters: {k1: 100, k2: 50, k12: 20, m1: 1, m2: 2, c: 0.5}
elements:
  field: {type: CF, ports: [a, b], effort: {a: "k1*q_a + k12*q_b", b: "k12*q_a + k2*q_b"}}
  ja: {type: "1"}
  jb: {type: "1"}
  m_a: {type: I, mass: m1}
  m_b: {type: I, mass: m2}
  d: {type: RF, ports: [x, y], effort: {x: "c*f_x", y: "c*f_y"}}
bonds: [ja -> field.a, jb -> field.b, ja -> m_a, jb -> m_b, ja -> d.x, jb -> d.y]
"""


def _run(tmp_path, model_text, scenario_text, name="m"):
    (tmp_path / f"{name}.yaml").write_text(model_text)
    (tmp_path / "run.yaml").write_text(scenario_text.replace("MODEL", f"{name}.yaml"))
    from bgc.simulate import simulate
    result, _ = simulate(tmp_path / "run.yaml", output=tmp_path / "out.h5")
    return result


@pytest.fixture(autouse=True)
def _cache(tmp_path, monkeypatch):
    monkeypatch.setenv("BGC_CACHE_DIR", str(tmp_path / "cache"))


def test_c_field_states_and_equations(tmp_path):
    p = tmp_path / "c.yaml"
    p.write_text(COUPLED)
    r = check_model(p)
    assert r.valid, [d.headline() for d in r.diagnostics]
    assert r.states == ("field.a.q", "field.b.q", "m_a.p", "m_b.p")
    se = bgc.compile_model(p)
    qa, qb, pa, pb = (sym(n) for n in r.states)
    k1, k2, k12, m1, m2, c = (sym(n) for n in ("k1", "k2", "k12", "m1", "m2", "c"))
    expected = [pa / m1, pb / m2, -k1 * qa - k12 * qb - c * pa / m1, -k12 * qa - k2 * qb - c * pb / m2]
    for got, want in zip(se.f, expected):
        assert sp.simplify(got - want) == 0


def test_c_field_motion_and_energy_match_hand_model(tmp_path):
    res = _run(tmp_path, COUPLED, """bgc: 1
scenario: s
model: MODEL
initial: {field.a.q: 0.1, field.b.q: -0.05}
time: {end: 2, dt: 0.01}
solver: {method: Radau, rtol: 1.0e-10, atol: 1.0e-12}
record: [states, energies]
""")
    K = np.array([[100.0, 20.0], [20.0, 50.0]])
    M = np.diag([1.0, 2.0])

    def f(t, y):
        q, pm = y[:2], y[2:]
        v = pm / np.diag(M)
        return np.concatenate([v, -K @ q - 0.5 * v])
    hand = solve_ivp(f, (0, 2), [0.1, -0.05, 0, 0], t_eval=res.time, rtol=1e-11, atol=1e-13)
    got = np.array([res.signal(n).values for n in ("field.a.q", "field.b.q", "m_a.p", "m_b.p")])
    # both integrate the same linear ODE to ~1e-10: 1e-7 leaves room for the two solvers' errors
    assert np.max(np.abs(got - hand.y)) < 1e-7
    q = got[:2]
    energy = 0.5 * np.einsum("it,ij,jt->t", q, K, q)  # ½ qᵀKq, independent of bgc's integration
    assert np.max(np.abs(res.signal("energy.field").values - energy)) < 1e-12
    assert res.energy_balance["relative_residual"] < 1e-6


def test_i_field_mass_matrix(tmp_path):
    model = """bgc: 1
model: imat
parameters: {m11: 2, m12: 0.5, m22: 1, k: 10}
elements:
  body: {type: IF, ports: [x, y], mass_matrix: [[m11, m12], [m12, m22]]}
  jx: {type: "1"}
  jy: {type: "1"}
  sx: {type: C, stiffness: k}
  sy: {type: C, stiffness: k}
bonds: [jx -> body.x, jy -> body.y, jx -> sx, jy -> sy]
"""
    p = tmp_path / "imat.yaml"
    p.write_text(model)
    se = bgc.compile_model(p)
    eqs = se.equations
    names = [str(s) for s in eqs.states]
    assert names == ["body.x.p", "body.y.p", "sx.q", "sy.q"]
    px, py = sym("body.x.p"), sym("body.y.p")
    Minv = sp.Matrix([[2, 0.5], [0.5, 1]]).inv()
    vx, vy = Minv * sp.Matrix([px, py])
    vals = {sym("m11"): 2, sym("m12"): 0.5, sym("m22"): 1, sym("k"): 10}
    assert sp.simplify(se.f[2].xreplace(vals) - vx) == 0
    assert sp.simplify(se.f[3].xreplace(vals) - vy) == 0
    # stored kinetic energy is ½ pᵀ M⁻¹ p
    (energy,) = [e for n, e in se.energies if n == "body"]
    assert sp.simplify(energy.xreplace(vals) - (sp.Matrix([px, py]).T * Minv * sp.Matrix([px, py]))[0] / 2) == 0


def test_r_field_in_mixed_causality_is_solved(tmp_path):
    # port x gets flow from a mass, port y effort from a spring: the field's effort law must be
    # solved for (e_x, f_y)
    model = """bgc: 1
model: rmix
parameters: {a: 2, b: 1, m: 1, k: 4}
elements:
  r: {type: RF, ports: [x, y], effort: {x: "a*f_x + b*f_y", y: "b*f_x + a*f_y"}}
  jx: {type: "1"}
  jy: {type: "0"}
  mass: {type: I, mass: m}
  spring: {type: C, stiffness: k}
bonds: [jx -> r.x, jy -> r.y, jx -> mass, jy -> spring]
"""
    p = tmp_path / "rmix.yaml"
    p.write_text(model)
    r = check_model(p)
    assert r.valid, [d.headline() for d in r.diagnostics]
    se = bgc.compile_model(p)
    # hand: f_x = v = p/m, e_y = k q; e_y = b f_x + a f_y -> f_y = (k q - b v)/a; e_x = a v + b f_y
    pm, q = sym("mass.p"), sym("spring.q")
    v = pm / 1
    fy = (4 * q - 1 * v) / 2
    ex = 2 * v + 1 * fy
    vals = {sym("a"): 2, sym("b"): 1, sym("m"): 1, sym("k"): 4}
    rates = dict(zip([str(s) for s in se.equations.states], se.f))
    assert sp.simplify(rates["mass.p"].xreplace(vals) + ex) == 0
    assert sp.simplify(rates["spring.q"].xreplace(vals) + fy) == 0


def test_c_field_in_derivative_causality_is_refused(tmp_path):
    model = """bgc: 1
model: cfd
parameters: {k: 1, E: 1}
elements:
  src: {type: Se, effort: E}
  j: {type: "0"}
  field: {type: CF, ports: [a], effort: {a: "k*q_a"}}
  r: {type: R, resistance: 1}
bonds: [src -> j, j -> field.a, j -> r]
"""
    p = tmp_path / "cfd.yaml"
    p.write_text(model)
    r = check_model(p)
    assert not r.valid
    (d,) = [d for d in r.errors if d.code == "BGC404"]
    assert "integral causality on every port" in d.message and d.span.line == 7


def test_field_law_naming_a_missing_port(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text(COUPLED.replace('b: "k12*q_a + k2*q_b"}', 'c: "k12*q_a + k2*q_b"}'))
    r = check_model(p)
    codes = sorted(d.code for d in r.errors)
    assert codes == ["BGC204", "BGC211"], [d.headline() for d in r.errors]


def test_rs_heat_goes_into_a_thermal_capacity(tmp_path):
    # a sliding mass braked by an RS: the kinetic energy ends up in the thermal capacity,
    # whose T = T0·exp(S/C) makes T·Ṡ true power (stored ∫T dS = T0·C·(exp(S/C) − 1))
    model = """bgc: 1
model: rs
parameters: {m: 1, c: 2, Cth: 100, T0: 300}
elements:
  mass: {type: I, mass: m}
  j: {type: "1"}
  fric: {type: RS, resistance: c}
  jt: {type: "0"}
  heat_cap: {type: C, effort: "T0*exp(q/Cth)"}
bonds: [j -> mass, j -> fric.port, fric.heat -> jt, jt -> heat_cap]
"""
    res = _run(tmp_path, model, """bgc: 1
scenario: s
model: MODEL
initial: {mass.p: 10}
time: {end: 5, dt: 0.01}
solver: {method: Radau, rtol: 1.0e-10, atol: 1.0e-12}
record: [states, energies]
""")
    kinetic = res.signal("energy.mass").values
    thermal = res.signal("energy.heat_cap").values
    assert kinetic[0] == pytest.approx(50.0)
    assert kinetic[-1] < 1e-6 * 50
    assert thermal[-1] - thermal[0] == pytest.approx(50.0, rel=1e-7)


@pytest.mark.parametrize("law", ['effort: "c*f + d*f**3"', 'flow: "e/c"'])
def test_rs_nonlinear_law_names_the_power_port(tmp_path, law):
    # an RS law in `effort:`/`flow:` form uses the own f/e, which for this two-port are the
    # variables of its power port: the brake of the test above with a cubic (or linear,
    # inverted) law still turns all the kinetic energy into heat
    model = f"""bgc: 1
model: rsn
parameters: {{m: 1, c: 2, d: 0.5, Cth: 100, T0: 300}}
elements:
  mass: {{type: I, mass: m}}
  j: {{type: "1"}}
  fric: {{type: RS, {law}}}
  jt: {{type: "0"}}
  heat_cap: {{type: C, effort: "T0*exp(q/Cth)"}}
bonds: [j -> mass, j -> fric.port, fric.heat -> jt, jt -> heat_cap]
"""
    res = _run(tmp_path, model, """bgc: 1
scenario: s
model: MODEL
initial: {mass.p: 10}
time: {end: 5, dt: 0.01}
solver: {method: Radau, rtol: 1.0e-10, atol: 1.0e-12}
record: [states, efforts, flows, energies]
""", name="rsn")
    v, F = res.signal("fric.port.f").values, res.signal("fric.port.e").values
    want = 2 * v + 0.5 * v**3 if law.startswith("effort") else 2 * v
    assert np.allclose(F, want, rtol=1e-12, atol=1e-12)
    thermal = res.signal("energy.heat_cap").values
    assert thermal[-1] - thermal[0] == pytest.approx(50.0, rel=1e-6)


def test_pseudo_part_is_left_out_of_the_audit(tmp_path):
    # the same brake with a pseudo thermal side (temperature and heat flow): the heat leaving
    # the mechanical part through the RS is counted as dissipated, the pseudo part not at all
    model = """bgc: 1
model: rsp
parameters: {m: 1, c: 2, Cth: 100}
elements:
  mass: {type: I, mass: m}
  j: {type: "1"}
  fric: {type: RS, resistance: c}
  jt: {type: "0"}
  heat_cap: {type: C, capacitance: Cth}
bonds: [j -> mass, j -> fric.port, {from: fric.heat, to: jt, pseudo: true}, jt -> heat_cap]
"""
    p = tmp_path / "rsp.yaml"
    p.write_text(model)
    assert check_model(p).to_json()["pseudo_bonds"] == ["b3", "b4"]
    res = _run(tmp_path, model, """bgc: 1
scenario: s
model: MODEL
initial: {mass.p: 10, heat_cap.q: 30000}
time: {end: 5, dt: 0.01}
solver: {method: Radau, rtol: 1.0e-10, atol: 1.0e-12}
record: [states, energies]
""", name="rsp")
    b = res.energy_balance
    assert b["dissipated"] == pytest.approx(50.0, rel=1e-6)
    assert b["relative_residual"] < 1e-6
    assert "energy.heat_cap" not in res.names()
