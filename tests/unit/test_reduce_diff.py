"""fast_diff (bgc/passes/reduce.py) on the expressions sympy's diff handles badly, and
regressions of the reduction found while building models."""
from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from bgc.passes.reduce import fast_diff

x, a, b, t = sp.symbols("x a b t", real=True)


@pytest.mark.parametrize("expr", [
    sp.Min(1, 2 / sp.Piecewise((sp.Min(3, sp.Max(0.5, x)), t > 0), (0.5, True))),
    sp.Max(x, 0.2) * sp.Min(x ** 2, 3) + sp.Abs(x) * sp.sign(x - 0.1),
    sp.exp(-2 * sp.Abs(x)) * sp.sign(x) * (1 - sp.exp(-20 * sp.Abs(x))),   # burckhardt's shape
])
def test_fast_diff_matches_finite_differences_and_prints(expr):
    from bgc.codegen.printer import scalar_code
    d = fast_diff(expr, x)
    assert not d.has(sp.Heaviside, sp.Derivative, sp.re, sp.im)
    code = scalar_code(d)  # printable (this used to raise on min/max inside a Piecewise)
    f = sp.lambdify((x, t), expr, modules="math")
    g = sp.lambdify((x, t), d, modules="math")
    for xv in (-1.3, 0.37, 0.8, 2.2, 4.0):
        h = 1e-6
        num = (f(xv + h, 1.0) - f(xv - h, 1.0)) / (2 * h)
        assert g(xv, 1.0) == pytest.approx(num, rel=1e-5, abs=1e-6), (xv, code)


def test_min_max_law_with_piecewise_simulates(tmp_path):
    from bgc.simulate import simulate
    (tmp_path / "m.yaml").write_text("""\
bgc: 1
model: minmax
parameters: {k: 1.0, lo: 0.1, hi: 2.0}
elements:
  src: {type: MSe, effort: "min(1, k/if_(t > 0, min(hi, max(lo, m.p)), lo))"}
  j: {type: "1"}
  m: {type: I, mass: 1}
  r: {type: R, resistance: 0.5}
bonds: [src -> j, j -> m, j -> r]
""", encoding="utf-8")
    (tmp_path / "s.yaml").write_text("bgc: 1\nscenario: s\nmodel: m.yaml\ntime: {end: 2, dt: 0.1}\n",
                                     encoding="utf-8")
    result, _ = simulate(tmp_path / "s.yaml", output=tmp_path / "o.h5")
    assert result.provenance["success"]


def test_strain_rate_law_in_a_nonlinear_loop_simulates(tmp_path):
    # a C law using its own rate on a 1-junction with a nonlinear R and a source: the
    # folded aliases of the loop must be resolved before use (once a NameError at run time)
    from bgc.simulate import simulate
    (tmp_path / "m.yaml").write_text("""\
bgc: 1
model: loop
parameters: {k: 100.0, c: 2.0, g: 0.5}
elements:
  push: {type: Se, effort: 1.0}
  j: {type: "1"}
  spring: {type: C, effort: "k*q + c*f"}
  valve: {type: R, flow: "g*e + e**3"}
bonds: [push -> j, j -> spring, j -> valve]
""", encoding="utf-8")
    (tmp_path / "s.yaml").write_text("bgc: 1\nscenario: s\nmodel: m.yaml\ntime: {end: 1, dt: 0.05}\n",
                                     encoding="utf-8")
    result, _ = simulate(tmp_path / "s.yaml", output=tmp_path / "o.h5")
    assert result.provenance["success"]
    q = result.signal("spring.q").values
    # the spring charges towards the static deflection push/k = 0.01 and never beyond
    # (to the solver's tolerance: rtol 1e-6 default, so 1e-8 of 0.01)
    assert q[-1] == pytest.approx(0.01, abs=1e-8) and np.all(np.diff(q) >= -1e-8)
    # the rate term c·f is dissipation, not storage: the audit closes
    eb = result.energy_balance
    assert eb is not None and abs(eb["residual"]) < 1e-6 * eb["supplied"]
    assert eb["stored_change"] == pytest.approx(0.5 * 100.0 * q[-1] ** 2, rel=1e-6)  # ½ k q², no c·q·f term


def test_a_chain_of_clamps_read_by_a_controller_stays_sorted(tmp_path):
    """Six nested clamps read only by a controller: once fully substituted (exponential in
    the depth: minutes at depth 5), now kept as sorted assignments. Checked against the
    chain evaluated here."""
    from bgc.codegen.cache import load_generated
    n = 6
    sig = ['  x0: {type: function, expr: "m.p/(1 + m.q**2)"}']
    for k in range(1, n + 1):
        sig.append(f'  x{k}: {{type: function, expr: "if_(x{k - 1} < {0.1 * k}, {0.1 * k}, '
                   f'if_(x{k - 1} > {k}, {k}, x{k - 1})) + x{k - 1}/2"}}')
    (tmp_path / "chain.yaml").write_text(f"""\
bgc: 1
model: chain
discrete:
  hold: {{initial: 0}}
controllers:
  ecu: {{period: 0.01, update: {{hold: "x{n}"}}}}
signals:
""" + "\n".join(sig) + """
elements:
  m: {type: I, mass: 1}
  j: {type: "1"}
  src: {type: MSe, effort: "-0.1*hold"}
  k: {type: C, stiffness: 10}
  r: {type: R, resistance: 0.1}
bonds: [src -> j, j -> m, j -> k, j -> r]
""", encoding="utf-8")
    mod, _, _ = load_generated(tmp_path / "chain.yaml")
    p = np.array(mod.PARAMETER_DEFAULTS, float)
    for mp, mq in ((0.05, 0.0), (2.0, 0.5), (9.0, -1.0)):
        x = np.array([{"m.p": mp, "m.q": mq, "k.q": 0.0}[s] for s in mod.STATES])
        xv = mp / (1 + mq ** 2)
        for k in range(1, n + 1):
            xv = min(max(xv, 0.1 * k), k) + xv / 2
        (got,) = mod.update_0(0.0, x, np.zeros(len(mod.INPUTS) + len(mod.DISCRETE)), p)
        assert got == pytest.approx(xv, rel=1e-14)


def test_exp_of_logs_becomes_powers_with_safe_signs():
    from bgc.ir import Assignment
    from bgc.naming import sym
    from bgc.passes.reduce import simplify_exp_log
    q, r, k, RT, mu, e1, e2, rate = (sym(n) for n in ("A.q", "B.q", "k", "RT", "mu", "A.e", "B.e", "x.f"))
    kept = [Assignment(e1, RT * sp.log(k * q), "A"), Assignment(e2, RT * sp.log(r), "B"),
            Assignment(rate, sp.exp((e1 + 2 * e2 - mu) / RT) - sp.exp(e1 / (2 * RT)) + sp.exp(sp.sin(q)), "x")]
    out = simplify_exp_log(kept, set())
    assert [a.expr for a in out[:2]] == [a.expr for a in kept[:2]]   # the potentials stay
    f = out[2].expr
    assert not f.has(sp.log)
    # integer exponents as they are; a half power of a base that may be negative is clipped
    assert sp.simplify(f - (k * q * r ** 2 * sp.exp(-mu / RT) - sp.sqrt(sp.Max(k * q, 0)) + sp.exp(sp.sin(q)))) == 0
    # a species at zero: finite (it was log(0) before)
    assert f.xreplace({q: 0, r: 0, k: 2, RT: 1, mu: 0}) == 1
    # a log inside a nonlinear function is left alone, and so are loop variables
    other = [Assignment(e1, sp.log(q), "A"), Assignment(rate, sp.exp(e1 ** 2), "x")]
    assert simplify_exp_log(other, set())[1].expr == sp.exp(e1 ** 2)
    looped = [Assignment(e1, sp.log(q), "A"), Assignment(rate, sp.exp(e1), "x")]
    assert simplify_exp_log(looped, {e1})[1].expr == sp.exp(e1)
    assert simplify_exp_log(looped, set())[1].expr == q
