"""Amplifier valve for clutch pressure control (models/lib/clutch_pressure_valve.yaml, §1.13.1)
on the wet-clutch slip bench models/driveline/clutch_valve_rig.yaml, PWM-driven.

Checked against formulas written here, not read from the model files:
- mean coil current D·V_s/R_c (linear coil, zero mean back-EMF in periodic steady state);
- steady pilot and clutch pressures against the orifice bridges' flow balance
  (Merritt's turbulent orifice Q = C_d·A·sqrt(2Δp/ρ)) for the commanded mean duty cycle;
- the oil volume balance of both stages from the recorded flows (trapezoidal quadrature);
- the energy audit;
- the clutch torque following the pressure, monotone in a duty ramp;
- the line resonance against 1/sqrt(I_l·(C_cl + A_p²/k_c)) from the linearised model.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

from bgc.analysis.linear import linearize
from bgc.api import compile_model

MODELS = Path(__file__).resolve().parents[2] / "models"
STEP = "driveline/clutch_valve_rig_step.yaml"
RAMP = "driveline/clutch_valve_rig_ramp.yaml"
P_LINE = 1.0e6
# duty level and the last 50 ms (20 PWM periods) of its hold, where it has settled
LEVELS = [(0.3, 0.20, 0.25), (0.5, 0.45, 0.50), (0.7, 0.70, 0.75)]


@pytest.fixture(scope="module")
def step(run_scenario):
    return run_scenario(STEP)


@pytest.fixture(scope="module")
def ramp(run_scenario):
    return run_scenario(RAMP)


def sig(r, name):
    return r.signal(name).values


def params(r):
    p = {k: v for k, (v, _) in r.parameters.items()}
    return lambda n: p[f"valve.{n}"] if f"valve.{n}" in p else p[n]


def bridge(p, duty, P_l=P_LINE):
    """Steady (mean) pilot pressure p_s and clutch pressure p_cl for a mean duty cycle.

    x_p = K_f·D·V_s/(R_c·k_p); pilot: Q_sup = Q_dr gives p_s = P_l·A_sup²/(A_sup² + A_dr²);
    spool: x_s = A_s·p_s/k_s; main stage: K_sup·sqrt(P_l − p_c) = K_vent·sqrt(p_c) + Q_leak,
    Q_leak = p_c/(R_l + R_leak), p_cl = p_c − R_l·Q_leak, with K = C_d·A·sqrt(2/ρ).
    """
    xp = np.clip(p("K_f") * duty * p("V_s") / (p("R_c") * p("k_p")), 0, p("X_p"))
    a_sup = p("a_u") + p("w_p") * xp
    a_dr = p("a_u") + p("w_p") * (p("X_p") - xp)
    ps = P_l * a_sup ** 2 / (a_sup ** 2 + a_dr ** 2)
    xs = np.clip(p("A_s") * ps / p("k_s"), 0, p("X_s"))
    k = p("C_d") * np.sqrt(2 / p("rho"))
    k_sup = k * (p("a_u") + p("w_s") * xs)
    k_vent = k * (p("a_u") + p("w_s") * (p("X_s") - xs))
    r_tot = p("R_l") + p("R_leak")
    pc = brentq(lambda x: k_sup * np.sqrt(P_l - x) - k_vent * np.sqrt(x) - x / r_tot, 0.0, P_l, xtol=1e-6)
    return ps, pc * p("R_leak") / r_tot


def window(r, a, b):
    return (r.time > a) & (r.time <= b)


def test_mean_coil_current_follows_duty(step):
    """Mean current over 20 PWM periods = D·V_s/R_c to 1e-4 relative (the residual is the
    window's discretisation of the PWM edges on the 0.1 ms output grid; measured 5e-6)."""
    p = params(step)
    for duty, a, b in LEVELS:
        i = sig(step, "valve.coil_l.f")[window(step, a, b)].mean()
        assert i == pytest.approx(duty * p("V_s") / p("R_c"), rel=1e-4)


def test_steady_pressures_match_orifice_bridges(step):
    """Mean pilot and clutch pressures over the settled window against the flow balance of the
    two bridges, to 1e-3 of the line pressure (1 kPa): the orifice law is nonlinear, so the
    PWM ripple of the plunger (≈ 1 % of its stroke) biases the mean slightly, and the main
    stage still settles on the lightly damped line mode; the model's orifices turn laminar
    below p_t = 1 kPa, which moves these levels by a few Pa (measured: pilot ≤ 3 Pa, clutch
    ≤ 133 Pa). The three levels are far apart (0.04, 0.50, 0.96 of P_line), so a wrong area
    law or a swapped land would miss by far more."""
    p = params(step)
    got = []
    for duty, a, b in LEVELS:
        k = window(step, a, b)
        ps, pcl = bridge(p, duty)
        assert sig(step, "valve.cav_s.e")[k].mean() == pytest.approx(ps, abs=1e-3 * P_LINE)
        assert sig(step, "valve.p_clutch")[k].mean() == pytest.approx(pcl, abs=1e-3 * P_LINE)
        got.append(pcl)
    assert got[0] < 0.1 * P_LINE < 0.4 * P_LINE < got[1] < 0.6 * P_LINE < 0.9 * P_LINE < got[2]


def test_clamp_force_and_torque_follow_pressure(step):
    """Settled: the piston at rest, A_p·p_cl = return spring F_r0 + k_r·x_c + clamp force N,
    and N = 0 below the kiss point (D = 0.3: 0.38 bar < F_r0/A_p = 0.49 bar), to 1e-3 of
    A_p·P_line (ripple of the mean); clutch torque = n_f·μ_c·r_m·N at every output time (slip
    100 rad/s ≫ w_c, tanh = 1 to 1e-80)."""
    p = params(step)
    for duty, a, b in LEVELS:
        k = window(step, a, b)
        x = sig(step, "valve.pack.q")[k].mean()
        force = p("A_p") * sig(step, "valve.p_clutch")[k].mean() - p("F_r0") - p("k_r") * x
        n = sig(step, "valve.N_clamp")[k].mean()
        assert n == pytest.approx(max(force, 0.0), abs=1e-3 * p("A_p") * P_LINE)
        assert (n > 0) == (duty > 0.4)
    T = sig(step, "clutch.e")
    cap = p("n_f") * p("mu_c") * p("r_m") * sig(step, "valve.N_clamp")
    np.testing.assert_allclose(T, cap, rtol=1e-12, atol=1e-9)
    assert T.max() > 500.0      # 6 faces · 0.12 · 65 mm · (A_p·9.6 bar − 0.8 kN) ≈ 510 N·m


def test_volume_balance(step):
    """Oil volume of each stage: ∫(Q_in − Q_out) dt = change of the compressed volumes + the
    swept volume of the spool or piston. Trapezoidal quadrature of the recorded flows on the
    0.1 ms grid (25 points per PWM period; the flows have kinks at the switching edges), to
    1e-3 of the volume supplied through the inlet orifice (measured: pilot stage 4e-6,
    main stage 1.4e-7)."""
    p = params(step)
    t = step.time

    def integral(name):
        return np.trapezoid(sig(step, name), t)

    def change(name):
        v = sig(step, name)
        return v[-1] - v[0]

    supplied = integral("valve.o_sup.f")
    pilot = supplied - integral("valve.o_dr.f")
    stored = change("valve.cav_s.q") + p("A_s") * change("valve.spool_spring.q")
    assert pilot == pytest.approx(stored, abs=1e-3 * supplied)
    supplied = integral("valve.land_sup.f")
    main = supplied - integral("valve.land_vent.f") - integral("valve.leak.f")
    stored = change("valve.chamber.q") + change("valve.cavity.q") + p("A_p") * change("valve.pack.q")
    assert stored > 1e-5              # the piston swept about 13 cm³ (clearance and pack)
    assert main == pytest.approx(stored, abs=1e-3 * supplied)


def test_energy_audit_closes(step):
    """Coil, line and bench motor work = stored change + dissipation, to 1e-9 of the work
    (bgc's audit at rtol 1e-6; measured 7e-13)."""
    assert step.energy_balance["relative_residual"] < 1e-9


def test_pressure_and_torque_rise_with_duty_ramp(ramp):
    """Duty 0.2 → 0.8 over 0.6 s: the clutch pressure averaged over each PWM period (2.5 ms)
    never falls by more than 0.5 kPa from one period to the next (ripple residue) and climbs
    from below 0.02 to above 0.95 of P_line; the torque follows it."""
    t = ramp.time
    pcl, T = sig(ramp, "valve.p_clutch"), sig(ramp, "clutch.e")
    k = (t >= 0.1) & (t < 0.7)          # the ramp itself
    n = 25                            # samples per PWM period on the 0.1 ms grid
    m = k.sum() // n * n
    mean_p = pcl[k][:m].reshape(-1, n).mean(axis=1)
    mean_T = T[k][:m].reshape(-1, n).mean(axis=1)
    assert np.diff(mean_p).min() > -500.0
    assert mean_p[0] < 0.02 * P_LINE and mean_p[-1] > 0.95 * P_LINE
    assert np.diff(mean_T).min() > -0.5
    assert mean_T[-1] > 500.0


def test_line_resonance(step):
    """At the settled D = 0.7 point (pack engaged) the linearised valve has a lightly damped
    mode at the line frequency ω = 1/sqrt(I_l·(C_cl + A_p²/(k_c + k_r))) (the oil column on
    the cavity stiffened by the piston on the pack, whose mass m_c/A_p² is 2e-4 of I_l), to
    1 %: the spool chamber and the orifice bridges at the upstream end shift it (measured
    2.7e-4)."""
    p = params(step)
    se = compile_model(MODELS / "driveline/clutch_valve_rig.yaml")
    states = [str(x) for x in se.equations.states]
    at = {s: float(sig(step, s)[-1]) for s in states}
    lm = linearize(se, at=at)
    w = 1 / np.sqrt(p("I_l") * (p("V_cl") / p("beta") + p("A_p") ** 2 / (p("k_c") + p("k_r"))))
    modes = [m for m in lm.modes() if m["eigenvalue"].imag > 0]
    nearest = min(modes, key=lambda m: abs(m["wn_rad_s"] - w))
    assert nearest["wn_rad_s"] == pytest.approx(w, rel=1e-2)
    assert nearest["zeta"] < 0.5       # a resonance, not an overdamped pair
