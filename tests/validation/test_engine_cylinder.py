"""Single-cylinder two-stroke engine (chapter §1.7-1.8, Eq. 6.14-6.39;
models/lib/engine_cylinder.yaml in models/engine/single_cylinder.yaml) against
thermodynamics and kinematics written out here.

Independent relations used (nothing below reads the model's integrated energy):

- slider-crank: V = V_c + A_P x(θ), x = r(1 − cos θ) + l − sqrt(l² − r² sin²θ);
- sealed and adiabatic: P V^γ = const (γ = 1 + R/C_v);
- ideal gas: the internal energy is E = P V C_v/R, computed from the recorded P and V;
- first law of the open cylinder over any interval [t1, t2]:
    E(t2) − E(t1) = Q_c − ∫P dV − ∫λ_gb (T − T_b) dt + ∫C_p (ṁ_i T_s − ṁ_o T) dt,
  with Q_c = η q_hc m_f for each combustion window inside the interval (the fuel
  mass at ignition, Eq. 6.38), all integrals by the trapezoidal rule over the
  recorded samples;
- piston force balance (Eq. 6.25) and a lossless MTF: ∫P dV = W_crank + ∫R_p ẋ² dt
  + P_0 ΔV, with W_crank = −∫τ ω dt the work the crank receives at the cylinder's
  crank port.
"""
from __future__ import annotations

import numpy as np
import pytest

R, CV, P0, T0 = 287.0, 718.0, 101325.0, 288.15
CP, GAMMA = CV + R, 1 + R / CV
R_CRANK, L_ROD, A_P, V_C = 0.043, 0.143, 5.808805e-3, 5.55064e-5
P_S, T_S, LAM_GB, R_P = 1.5e5, 288.15, 12.0, 27.0
ETA, Q_HC, DT_BURN = 0.95, 44.40e6, 0.001


def trap(y, x):
    return float(np.sum((y[1:] + y[:-1]) * np.diff(x)) / 2)


def sig(r, name):
    return r.signal(name).values


def revolution(r, k):
    """Samples of the k-th crank revolution (θ from 2πk to 2π(k+1))."""
    th = sig(r, "flywheel.q")
    return (th >= 2 * np.pi * k) & (th <= 2 * np.pi * (k + 1))


def first_law_residual(r, sel, lam_gb=LAM_GB):
    """(ΔE − the right-hand side, Q_c) over the samples `sel` (a contiguous range)."""
    t = r.time[sel]
    P, V, T = sig(r, "cyl.P_gas")[sel], sig(r, "cyl.V_gas")[sel], sig(r, "cyl.T_gas")[sel]
    Tb, mi, mo = sig(r, "cyl.T_b")[sel], sig(r, "cyl.port_i.f")[sel], sig(r, "cyl.port_o.f")[sel]
    E = P * V * CV / R
    # the fuel mass at each ignition: m_f while the combustion window is open
    qc = sig(r, "cyl.Q_c")[sel]
    mf = sig(r, "cyl.m_f.x")[sel]
    burning = qc > 0
    starts = np.flatnonzero(burning[1:] & ~burning[:-1]) + 1
    Qc = sum(ETA * Q_HC * mf[i] for i in starts)
    # windows cut by the interval's ends would be counted wrongly: the caller avoids them
    assert not burning[0] and not burning[-1]
    rhs = Qc - trap(P, V) - trap(lam_gb * (T - Tb), t) + trap(CP * (mi * T_S - mo * T), t)
    return (E[-1] - E[0]) - rhs, Qc


def test_sealed_cylinder_follows_the_isentrope_and_the_crank_kinematics(run_scenario):
    """Ports sealed, no fuel, no heat transfer, two revolutions at ~1500 rpm:
    P V^γ is constant to 1e-8 (measured 5e-11 at Radau rtol 1e-10; γ = 1.4 instead of
    1.3997 would show as 7e-4 over the tenfold volume change), the volume is the
    slider-crank closed form of the recorded crank angle to 1e-8 V_c (measured 3e-10),
    and the pressure at BDC is P_0 (V_c/(V_c + V_s))^γ."""
    r = run_scenario("engine/single_cylinder_sealed.yaml")
    P, V, th = sig(r, "cyl.P_gas"), sig(r, "cyl.V_gas"), sig(r, "flywheel.q")
    x = R_CRANK * (1 - np.cos(th)) + L_ROD - np.sqrt(L_ROD**2 - R_CRANK**2 * np.sin(th) ** 2)
    assert np.max(np.abs(V - (V_C + A_P * x))) < 1e-8 * V_C
    assert th[-1] > 3.99 * np.pi  # two revolutions
    pvg = P * V**GAMMA
    assert np.max(np.abs(pvg / pvg[0] - 1)) < 1e-8
    assert P.min() == pytest.approx(P0 * (V_C / (V_C + 2 * R_CRANK * A_P)) ** GAMMA, rel=1e-6)
    assert np.all(sig(r, "cyl.chamber.m.q") == 0)


@pytest.mark.parametrize("scenario", ["engine/single_cylinder_motored.yaml", "engine/single_cylinder_firing.yaml"])
def test_first_law_over_a_revolution(run_scenario, scenario):
    """Heat released − indicated work − heat to the block + net enthalpy in = ΔE of
    the gas, over each full revolution after the first, to 2e-4 of the energy that
    crosses the boundary (the larger of Q_c and the enthalpy carried in; measured
    below 3e-5; every second sample only: 5e-5, every fourth: 2e-4): the trapezoidal
    rule over samples 2e-5 s (0.2° of crank) apart is
    the error, at the kinks of the port areas and of the combustion window, not
    the solver (rtol 1e-8)."""
    r = run_scenario(scenario)
    nrev = int(sig(r, "flywheel.q")[-1] // (2 * np.pi))
    assert nrev >= 5
    for k in range(1, nrev):
        sel = revolution(r, k)
        res, qc = first_law_residual(r, sel)
        h_in = trap(CP * sig(r, "cyl.port_i.f")[sel] * T_S, r.time[sel])
        scale = max(qc, h_in)
        assert h_in > 50  # gas is exchanged every revolution
        assert abs(res) < 2e-4 * scale, (k, res, scale)
        if "firing" in scenario:
            assert qc > 300  # combustion every revolution
        else:
            assert abs(qc) < 1e-9  # no fuel: m_f is solver round-off (1e-24 kg)


@pytest.mark.parametrize("scenario", ["engine/single_cylinder_motored.yaml", "engine/single_cylinder_firing.yaml"])
def test_indicated_work_is_crank_work_plus_friction(run_scenario, scenario):
    """∮P dV over a revolution equals the work received by the crank through the MTF
    plus the ring friction R_p ẋ² (and P_0 ΔV, zero but for the sampling of the
    revolution's ends), to 1e-4 of |∮P dV| + friction (trapezoidal rule; measured
    below 1e-5)."""
    r = run_scenario(scenario)
    for k in (2, 3, 4):
        sel = revolution(r, k)
        t = r.time[sel]
        P, V = sig(r, "cyl.P_gas")[sel], sig(r, "cyl.V_gas")[sel]
        xdot = sig(r, "cyl.ring_friction.port.f")[sel]
        W_ind = trap(P, V)
        W_crank = -trap(sig(r, "cyl.crank.in.e")[sel] * sig(r, "cyl.crank.in.f")[sel], t)
        W_fric = trap(R_P * xdot**2, t)
        assert W_fric > 0
        assert W_ind == pytest.approx(W_crank + W_fric + P0 * (V[-1] - V[0]), abs=1e-4 * (abs(W_ind) + W_fric))


def test_motored_loop_has_negative_work(run_scenario):
    """No fuel: from the second revolution on, the P-V loop's net work is negative
    (the gas takes work from the crank to pump the charge through the ports and
    loses heat to the block; measured −25 J, then settling at −18.1 J per revolution),
    the peak pressure is the compression pressure (about 20.9 bar) and no heat is
    released."""
    r = run_scenario("engine/single_cylinder_motored.yaml")
    assert np.max(np.abs(sig(r, "cyl.Q_c"))) < 1e-6  # W: m_f is round-off without fuel
    works = [trap(sig(r, "cyl.P_gas")[revolution(r, k)], sig(r, "cyl.V_gas")[revolution(r, k)]) for k in range(1, 5)]
    assert all(w < -5 for w in works), works
    assert 10e5 < sig(r, "cyl.P_gas").max() < 25e5


def test_ports_pass_flow_only_in_their_own_direction(run_scenario):
    """The inlet only fills, the exhaust only empties (flows ≥ 0 up to 1e-12 of the
    peak), and neither passes anything while its port is covered."""
    r = run_scenario("engine/single_cylinder_firing.yaml")
    mi, mo = sig(r, "cyl.port_i.f"), sig(r, "cyl.port_o.f")
    assert mi.min() >= -1e-12 * mi.max() and mo.min() >= -1e-12 * mo.max()
    assert np.all(mi[sig(r, "cyl.u_i") == 0] == 0) and np.all(mo[sig(r, "cyl.u_o") == 0] == 0)


def test_peak_pressure_at_30_percent_throttle(run_scenario):
    """30 % throttle (α = 0.024), no load, from 1500 rpm: after the first firing the
    peak pressure per revolution is 49-56 bar (measured 55.7 bar in the first firing
    revolution, then 51.5 bar falling to 49.6 bar as the speed rises from 164 to
    184 rad/s and the fixed 1 ms burn moves later in the expansion). The chapter's
    V8 reaches about 40 bar at steady no-load speed; its parameters (Table 6.1) are
    lost, so the check is the order of magnitude: 30 to 70 bar. The loop delivers
    positive work and the crank accelerates (no load)."""
    r = run_scenario("engine/single_cylinder_firing.yaml")
    P, V = sig(r, "cyl.P_gas"), sig(r, "cyl.V_gas")
    for k in range(1, 6):
        sel = revolution(r, k)
        assert 30e5 < P[sel].max() < 70e5
        assert trap(P[sel], V[sel]) > 150
    w = sig(r, "flywheel.f")
    assert w[-1] > w[0]
