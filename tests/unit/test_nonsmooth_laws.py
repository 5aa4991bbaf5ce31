"""Non-smooth laws: the generated Jacobian stays real and finite at a law's kink, and
such a law simulates (bgc/passes/reduce.py, fast_diff and _root_slope).

The orifice law of Eq. 6.67 as the chapter prints it, ṁ = C_d √|ΔP| sign(ΔP), has an
infinite slope at ΔP = 0: evaluated there, C_d/(2√|ΔP|) divides by zero. The liquid
spring of models/suspension/liquid_spring.yaml avoids it with a laminar term; the
variant here uses the printed law unchanged, on an R element (its own variable e = ΔP),
and drops the mass-rate terms of Eq. 6.66 from the chambers (with the printed law they
would close a nonlinear algebraic loop through the orifice, which is not the point here).
"""
from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

import bgc
from bgc.codegen.cache import import_source
from bgc.codegen.python_module import generate_module
from bgc.naming import sym
from bgc.passes.reduce import fast_diff

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
LIQUID_SPRING = ROOT / "models" / "suspension" / "liquid_spring.yaml"
ORIFICE = 'orifice:   {type: MR, flow: mdot_o,'
PRINTED_LAW = 'orifice:   {type: R, flow: "C_d*sqrt(abs(e))*sign(e)",'


def _variant(tmp_path: Path) -> Path:
    text = LIQUID_SPRING.read_text(encoding="utf-8")
    for old, new in ((ORIFICE, PRINTED_LAW), (" - mdot_o/(m_10 + q_m)", ""), (" + mdot_o/(m_20 + q_m)", "")):
        assert old in text, f"the liquid-spring model changed: {old!r} not found"
        text = text.replace(old, new)
    path = tmp_path / "liquid_spring_sqrt.yaml"
    path.write_text(text, encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def sqrt_spring(tmp_path_factory):
    folder = tmp_path_factory.mktemp("sqrt_spring")
    path = _variant(folder)
    se = bgc.compile_model(path)
    gen = generate_module(se)
    (folder / "gen.py").write_text(gen.source, encoding="utf-8")
    return path, se, import_source(folder / "gen.py", "liquid_spring_sqrt_gen")


def test_jacobian_is_real_and_finite_at_the_kink(sqrt_spring):
    # all states zero, rod at rest: both chambers at P_0, ΔP = 0 exactly
    _, _, mod = sqrt_spring
    x = [0.0] * len(mod.STATES)
    J = mod.jac(0.0, x, [0.0], list(mod.PARAMETER_DEFAULTS))
    assert J.dtype == float and np.all(np.isfinite(J))
    assert np.all(np.isfinite(mod.rhs(0.0, x, [0.0], list(mod.PARAMETER_DEFAULTS))))


def test_jacobian_equals_finite_differences_away_from_the_kink(sqrt_spring):
    """At random states (rod displaced, fluid moved) ΔP is far from zero (kPa to MPa).

    Central differences with h_j = 1e-7·(|x_j| + 1e-6): the states are masses of ~1 kg
    moved by up to 1e-3 kg and volumes of ~1e-3 m³ swept by up to 1e-5 m³; the
    pressures are β-scaled (1e9 Pa), so the rates are smooth on that scale and the
    truncation error (h/x)² ≈ 1e-14 is negligible; round-off is eps·|f|/h. The
    tolerance 1e-5 relative to the largest entry of the row (plus that round-off)
    catches a wrong entry (an O(1) relative error) and a missing factor 1/2.
    """
    _, _, mod = sqrt_spring
    rng = np.random.default_rng(67)
    p = list(mod.PARAMETER_DEFAULTS)
    scales = {"m": 1e-3, "V": 1e-5}
    n = len(mod.STATES)
    for _ in range(10):
        x = np.array([rng.uniform(-1, 1) * scales[s.split(".")[1]] for s in mod.STATES])
        u = [rng.uniform(-1, 1)]
        dp = mod.signals(0.0, x, u, p)["orifice.e"]
        assert abs(float(np.ravel(dp)[0])) > 1.0  # away from the kink
        J = mod.jac(0.0, x.tolist(), u, p)
        fd = np.zeros((n, n))
        round_off = np.zeros(n)
        for j in range(n):
            h = 1e-7 * (abs(x[j]) + 1e-6)
            xp, xm = x.copy(), x.copy()
            xp[j] += h
            xm[j] -= h
            fp, fm = mod.rhs(0.0, xp.tolist(), u, p), mod.rhs(0.0, xm.tolist(), u, p)
            fd[:, j] = (fp - fm) / (2 * h)
            round_off[j] = 1e-15 * max(np.max(np.abs(fp)), np.max(np.abs(fm))) / h
        for i in range(n):
            tol = 1e-5 * np.max(np.abs(fd[i])) + np.max(round_off)
            assert np.all(np.abs(J[i] - fd[i]) <= tol), (mod.STATES[i], J[i], fd[i])


def test_printed_orifice_law_simulates_from_equal_pressures(sqrt_spring, tmp_path):
    # x = A(1 − cos ωt): the rod starts at rest, the chamber pressures are equal at t = 0
    # (where the generated Jacobian used to divide by zero) and again at t = 2π/ω
    from bgc.simulate import simulate
    path, _, _ = sqrt_spring
    (tmp_path / path.name).write_text(path.read_text(encoding="utf-8"), encoding="utf-8")
    (tmp_path / "s.yaml").write_text(f"""\
bgc: 1
scenario: sqrt_orifice
model: {path.name}
inputs:
  v_rod: {{type: expression, expr: "0.1*10*sin(10*t)"}}
time: {{end: 0.5, points: 501}}
solver: {{method: Radau, rtol: 1.0e-6, atol: 1.0e-12}}
record: [states, efforts, flows]
""", encoding="utf-8")
    result, _ = simulate(tmp_path / "s.yaml", output=tmp_path / "o.h5")
    assert result.provenance["success"]
    dp = result.signal("orifice.e").values
    mdot = result.signal("orifice.f").values
    assert np.max(np.abs(dp)) > 1e5  # the orifice did work (MPa drops at 1 m/s)
    # the recorded flow obeys Eq. 6.67 as printed, to rounding
    np.testing.assert_allclose(mdot, 0.01 * np.sqrt(np.abs(dp)) * np.sign(dp), rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("law", ["sqrt(abs(x))*sign(x)", "abs(x)**0.5", "abs(x)**(1/3)*sign(x)",
                                 "sqrt(abs(x - 1))"])
def test_root_slopes_print_finite_at_the_kink(law):
    from bgc.codegen.printer import scalar_code
    x = sym("x")
    expr = sp.sympify(law, locals={"x": x})  # a literal of this test, not user text
    d = fast_diff(expr, x)
    code = scalar_code(d)
    slope = eval(f"lambda x: {code}", {"math": math, "_sign": lambda v: float(v > 0) - float(v < 0)})
    kink = 1.0 if "x - 1" in law else 0.0
    assert slope(kink) == 0.0
    f = sp.lambdify(x, expr, modules="math")
    for xv in (-0.7, 0.3, 1.9):
        if xv == kink:
            continue
        h = 1e-6
        assert slope(xv) == pytest.approx((f(xv + h) - f(xv - h)) / (2 * h), rel=1e-6)


def test_slope_that_sympy_derives_is_finite_at_the_kink():
    # a 1.5-power damper: sympy's own slope sqrt|x| + x·sign(x)/(2 sqrt|x|) is 0/0 at x = 0
    from bgc.codegen.printer import scalar_code
    x = sym("x")
    d = fast_diff(2 * x * sp.sqrt(sp.Abs(x)), x)
    slope = eval(f"lambda x: {scalar_code(d)}", {"math": math, "_sign": lambda v: float(v > 0) - float(v < 0)})
    assert slope(0.0) == 0.0
    for xv in (-0.7, 0.3, 1.9):
        assert slope(xv) == pytest.approx(3 * math.sqrt(abs(xv)), rel=1e-12)
