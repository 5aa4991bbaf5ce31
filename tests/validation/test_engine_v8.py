"""V8 two-stroke start-up (chapter §1.11-1.12; models/engine/v8_engine.yaml, eight
instances of models/lib/engine_cylinder.yaml) against relations written out here:

- each cylinder's initial state from its piston position and Eq. 6.24:
  V_0 = V_c + A_P x(φ_k), φ_k = −(k − 1)·45°, m_0 = P_0 V_0/(R T_0), T = T_0, P = P_0;
- slider-crank kinematics of every cylinder from the recorded crank angle;
- the crankshaft's angular momentum balance J_fw dω/dt = τ_starter + τ_engine − b ω
  (the clutch is disengaged: the driveline carries nothing);
- the first law of each cylinder over a revolution, from the recorded P, V, T, T_b
  and port flows (as tests/validation/test_engine_cylinder.py);
- the chapter's observations: the starter runs for three engine cycles, the gap
  between the first pressure peaks of successive cylinders shrinks as the engine
  speeds up, the speed then settles, and in steady state all cylinders run the same
  P-V loop.

The unmarked tests share one run of the first 0.4 s (start-up, first firings, starter
cut-off at 0.29 s; about 6 s of CPU after the model's compilation, about 11 s); the
slow test runs the whole 2 s scenario (about 70 s of CPU).
"""
from __future__ import annotations

import numpy as np
import pytest

R, CV, P0, T0 = 287.0, 718.0, 101325.0, 288.15
CP, GAMMA = CV + R, 1 + R / CV
R_CRANK, L_ROD, A_P, V_C = 0.043, 0.143, 5.808805e-3, 5.55064e-5
P_S, T_S, LAM_GB = 1.5e5, 288.15, 12.0
ETA, Q_HC = 0.95, 44.40e6
J_FW, B_CRANK = 0.4, 0.1
SHORT = 0.4
CYLS = range(1, 9)


def trap(y, x):
    return float(np.sum((y[1:] + y[:-1]) * np.diff(x)) / 2)


def sig(r, name):
    return r.signal(name).values


def x_piston(th):
    return R_CRANK * (1 - np.cos(th)) + L_ROD - np.sqrt(L_ROD**2 - R_CRANK**2 * np.sin(th) ** 2)


def phase(k):
    return -(k - 1) * np.pi / 4


@pytest.fixture(scope="module")
def start(run_scenario):
    return run_scenario("engine/v8_start.yaml", t_end=SHORT)


def test_cylinders_start_from_their_piston_positions(start):
    """At t = 0 every cylinder is at P_0, T_0 with the volume of its piston position
    45° behind the previous one and the mass of Eq. 6.24 (rounding only: 1e-12)."""
    r = start
    for k in CYLS:
        v0 = V_C + A_P * x_piston(phase(k))
        m0 = P0 * v0 / (R * T0)
        c = f"cyl{k}."
        assert sig(r, c + "V_gas")[0] == pytest.approx(v0, rel=1e-12)
        assert sig(r, c + "m_gas")[0] == pytest.approx(m0, rel=1e-12)
        assert sig(r, c + "P_gas")[0] == pytest.approx(P0, rel=1e-12)
        assert sig(r, c + "T_gas")[0] == pytest.approx(T0, rel=1e-12)
    # cylinder 5 starts at BDC, cylinders 1 at TDC
    assert sig(r, "cyl1.V_gas")[0] == pytest.approx(V_C, rel=1e-12)
    assert sig(r, "cyl5.V_gas")[0] == pytest.approx(V_C + 2 * R_CRANK * A_P, rel=1e-12)


def test_every_cylinder_follows_the_crank(start):
    """V_k(t) = V_c + A_P x(θ + φ_k) for the recorded crank angle θ, to 1e-6 V_c (the
    integrated volume against the integrated angle at rtol 1e-6; measured 3.5e-7)."""
    r = start
    th = sig(r, "flywheel.q")
    for k in CYLS:
        V = sig(r, f"cyl{k}.V_gas")
        assert np.max(np.abs(V - (V_C + A_P * x_piston(th + phase(k))))) < 1e-6 * V_C


def test_starter_runs_three_cycles_and_the_driveline_stays_at_rest(start):
    """The starter pushes (torque ≥ 0) until the crank has turned three revolutions
    (three two-stroke cycles), then gives nothing; the fuel-air ratio drops from the
    start-up 0.048 to 0.3·0.08 at that moment. The clutch is disengaged: gearbox,
    propeller shaft and vehicle stay exactly at rest."""
    r = start
    th, tq = sig(r, "flywheel.q"), sig(r, "starter_torque")
    assert tq.min() >= 0
    assert np.all(tq[th > 6 * np.pi + 1e-9] == 0)
    alpha = sig(r, "alpha_cmd")
    assert np.all(alpha[th < 6 * np.pi - 1e-9] == pytest.approx(0.048))
    assert np.all(alpha[th > 6 * np.pi + 1e-9] == pytest.approx(0.024))
    assert th[-1] > 6 * np.pi
    for s in ("gear_in.p", "prop_spring.q", "vehicle.p", "clutch_spring.e", "clutch_damper.e"):
        assert np.all(sig(r, s) == 0), s
    # the clutch slips freely: its twist is the crank angle
    assert sig(r, "clutch_spring.q")[-1] == pytest.approx(th[-1], rel=1e-9)


def test_crankshaft_momentum_balance(start):
    """J_fw (ω(t2) − ω(t1)) = ∫(τ_starter + τ_engine − b ω) dt over 0.05 s windows, to
    1e-3 of ∫|τ| dt (trapezoidal rule over 1e-4 s samples of torques that swing by
    hundreds of N m within a few degrees of crank; measured 2.1e-4 in the first window,
    where the starter's torque falls from 4 kN m within milliseconds, 3e-5 after it)."""
    r = start
    t, w = r.time, sig(r, "flywheel.f")
    tau = sig(r, "starter_torque") + sig(r, "engine_torque") - B_CRANK * w
    for a, b in ((0.0, 0.05), (0.05, 0.1), (0.1, 0.2), (0.2, 0.3)):
        s = (t >= a - 1e-12) & (t <= b + 1e-12)
        lhs = J_FW * (w[s][-1] - w[s][0])
        assert lhs == pytest.approx(trap(tau[s], t[s]), abs=1e-3 * trap(np.abs(tau[s]), t[s]))


def cylinder_first_law(r, k, sel):
    c = f"cyl{k}."
    t = r.time[sel]
    P, V, T = sig(r, c + "P_gas")[sel], sig(r, c + "V_gas")[sel], sig(r, c + "T_gas")[sel]
    Tb, mi, mo = sig(r, c + "T_b")[sel], sig(r, c + "port_i.f")[sel], sig(r, c + "port_o.f")[sel]
    qc, mf = sig(r, c + "Q_c")[sel], sig(r, c + "m_f.x")[sel]
    burning = qc > 0
    assert not burning[0] and not burning[-1]
    starts = np.flatnonzero(burning[1:] & ~burning[:-1]) + 1
    Qc = sum(ETA * Q_HC * mf[i] for i in starts)
    E = P * V * CV / R
    rhs = Qc - trap(P, V) - trap(LAM_GB * (T - Tb), t) + trap(CP * (mi * T_S - mo * T), t)
    return (E[-1] - E[0]) - rhs, max(Qc, trap(CP * mi * T_S, t))


def test_first_law_of_each_cylinder(start):
    """For every cylinder, over its last full revolution of the run (from its own
    BDC to BDC, so that no burn is cut), ΔE = Q_c − ∮P dV − Q_gb + net enthalpy in, to
    2e-3 of the energy crossing the boundary (trapezoidal rule over 1e-4 s samples,
    up to 1.7° of crank at the end of the run; measured below 2.5e-4)."""
    r = start
    th = sig(r, "flywheel.q")
    for k in CYLS:
        own = th + phase(k) - np.pi  # this cylinder's angle from its BDC
        n = int(own[-1] // (2 * np.pi))
        sel = (own >= 2 * np.pi * (n - 1)) & (own <= 2 * np.pi * n)
        res, scale = cylinder_first_law(r, k, sel)
        assert scale > 100
        assert abs(res) < 2e-3 * scale, (k, res, scale)


def peak_times(r, k):
    """Times of the pressure peak of cylinder k in each of its combustion cycles (TDC ± 90°)."""
    th = sig(r, "flywheel.q") + phase(k)
    P = sig(r, f"cyl{k}.P_gas")
    out = []
    for n in range(int(th.max() // (2 * np.pi)) + 1):
        s = (th > 2 * np.pi * n - np.pi / 2) & (th < 2 * np.pi * n + np.pi / 2)
        if s.sum() > 2 and P[s].max() > 25e5:   # a firing cycle (motored: about 21 bar)
            out.append(r.time[s][np.argmax(P[s])])
    return np.array(out)


def test_gap_between_pressure_peaks_shrinks_as_the_engine_speeds_up(start):
    """The chapter's d_1 (Fig. 6.24a): the time from a pressure peak of cylinder 1 to
    the next of cylinder 2 (45° of crank later) is large in the first firing cycles
    and shrinks as the speed rises: the last gap of the run is below half the first
    (measured 8.6 ms in the first firing cycle, 2.8 ms at 0.4 s)."""
    r = start
    p1, p2 = peak_times(r, 1), peak_times(r, 2)
    gaps = [p2[p2 > a][0] - a for a in p1 if np.any(p2 > a)]
    assert len(gaps) >= 3
    assert gaps[-1] < 0.5 * gaps[0], gaps


@pytest.mark.slow
def test_start_up_settles_to_a_steady_no_load_speed(run_scenario):
    """The whole 2 s scenario: after the start the crank speed settles (the mean
    speed of the last 0.1 s within 1 % of that of the 0.1 s before; the figure is
    printed in the report); in the steady state every cylinder runs the same P-V
    loop (peak pressures within 1 % of each other) with a peak pressure of 20-60 bar
    (the chapter: about 40 bar at no load; its engine data are lost); the energy
    audit of the true-power part closes to 1e-6 of its largest energy flow (supplied,
    dissipated or handed to the pseudo parts: the true part's own supply is the small
    starter work, the gas hands it ~10³ times more)."""
    r = run_scenario("engine/v8_start.yaml")
    t, w = r.time, sig(r, "flywheel.f")
    last = w[t > t[-1] - 0.1].mean()
    before = w[(t > t[-1] - 0.2) & (t <= t[-1] - 0.1)].mean()
    assert abs(last / before - 1) < 0.01
    th = sig(r, "flywheel.q")
    peaks = []
    for k in CYLS:
        s = th > th[-1] - 2 * np.pi
        peaks.append(sig(r, f"cyl{k}.P_gas")[s].max())
    peaks = np.array(peaks)
    assert np.max(np.abs(peaks / peaks.mean() - 1)) < 0.01
    assert 20e5 < peaks.mean() < 60e5
    bal = r.energy_balance
    scale = max(abs(bal[k]) for k in ("supplied", "dissipated", "to_pseudo") if k in bal)
    assert abs(bal["residual"]) < 1e-6 * scale


def test_peak_pressure_falls_with_the_charge_as_the_unloaded_engine_speeds_up(start):
    """Why the steady no-load peaks (~27 bar at ~525 rad/s) are below the chapter's ~40 bar
    (models/engine/v8_engine.yaml, "Peak pressure at no load"): on the run-up after the
    starter is off (revolutions 5 and 6, 266 and 278 rad/s, the last two whole revolutions
    of the 0.4-s run, regulated fuel), cylinder 1's peak is near 40 bar (35-45 bar
    accepted: the chapter's "about 40 bars" is prose, its data are lost; measured 41.2 and
    39.5 bar) and falls from one revolution to the next while
    the charge taken in per revolution falls as 1/ω (choked ports open over a fixed crank
    angle: m_in·ω constant within 2 %, measured 0.1 %; over the whole 2-s run it stays
    within 10 %, 0.82 g at 266 rad/s to 0.38 g at 525 rad/s)."""
    r = start
    t, th, w = r.time, sig(r, "flywheel.q"), sig(r, "flywheel.f")
    P, mi = sig(r, "cyl1.P_gas"), sig(r, "cyl1.port_i.f")
    speed, peak, charge = [], [], []
    for k in (5, 6):
        s = (th >= 2 * np.pi * k) & (th < 2 * np.pi * (k + 1))
        assert s.any() and t[s][-1] < SHORT
        speed.append(w[s].mean())
        peak.append(P[s].max())
        charge.append(trap(mi[s], t[s]))
    assert 35e5 < peak[0] < 45e5
    assert speed[0] < speed[1]
    assert peak[0] > peak[1] and charge[0] > charge[1]
    mw = np.array(charge) * np.array(speed)
    assert np.max(np.abs(mw / mw.mean() - 1)) < 0.02
