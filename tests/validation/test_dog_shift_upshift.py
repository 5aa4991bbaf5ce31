"""2nd -> 3rd upshift with the dog actuator (models/driveline/dog_shift_driveline.yaml with
models/lib/dog_clutch_shift.yaml and models/lib/clutch_pressure_valve.yaml), scenario
dog_shift_driveline_upshift.yaml: clutch release at 0.5 s, dog through neutral, dog into 3rd,
clutch re-engagement.

Checked from the recorded signals with formulas written here: the speed ratios before and
after the shift against the gear ratios, the clutch's dissipated energy ∫T_c·(ω_e − ω_u) dt
against the audit's dissipation, the energy audit, the shift sequence (no torque through a
disengaged gear, the dog moved only when unloaded), and the output torque dipping during the
shift and recovering after it.
"""
from __future__ import annotations

import numpy as np
import pytest

SCENARIO = "driveline/dog_shift_driveline_upshift.yaml"
N_2, N_3 = 1 / 1.55, 1 / 1.35        # the gear ratios ω_d/ω_u (four-speed spread, 2nd and 3rd)
BEFORE = (0.3, 0.5)                  # driving in 2nd, clutch locked
AFTER = (0.9, 1.5)                   # driving in 3rd, clutch locked again


@pytest.fixture(scope="module")
def run(run_scenario):
    return run_scenario(SCENARIO)


def sig(r, name):
    return r.signal(name).values


def window(r, span):
    return (r.time >= span[0]) & (r.time <= span[1])


def params(r):
    return {k: v for k, (v, _) in r.parameters.items()}


def test_energy_audit_closes(run):
    """Engine, coil and line work = stored change + dissipation, to 1e-9 of the work (bgc's
    audit at rtol 1e-6; measured 1.9e-11). The dog switches the TF moduli, which conserve
    power at every instant, so nothing is lost at the switches."""
    assert run.energy_balance["supplied"] > 1e4
    assert run.energy_balance["relative_residual"] < 1e-9


def test_speed_ratios_are_the_gear_ratios(run):
    """ω_d/ω_u = 1/1.55 in 2nd and 1/1.35 in 3rd to 1e-3 (the mesh deflection rate is all that
    separates them: the vehicle accelerates, so the mesh torque changes slowly; measured
    below 1e-4), and the engine turns with the transmission input (clutch slip under 0.2 %
    of the engine speed: the tanh law's micro-slip T_c/T_cap·w_cl)."""
    for span, n in ((BEFORE, N_2), (AFTER, N_3)):
        k = window(run, span)
        wu, wd, we = sig(run, "tr.shafts.u.f")[k], sig(run, "tr.shafts.d.f")[k], sig(run, "engine.f")[k]
        np.testing.assert_allclose(wd / wu, n, rtol=1e-3)
        np.testing.assert_allclose(we, wu, rtol=2e-3)
    # and the engine speed dropped by the ratio step at the same road speed
    assert sig(run, "engine.f")[window(run, AFTER)][0] < 0.9 * sig(run, "engine.f")[window(run, BEFORE)][-1]


def test_clutch_energy_is_torque_times_slip(run):
    """E_c = ∫ T_c·(ω_e − ω_u) dt from the recorded clutch torque and the two shaft speeds
    (trapezoidal rule) equals the integral of the clutch element's own power e·f to 1e-9
    (the MR's flow is the slip between the engine and the transmission input). E_c plus the
    trapezoidal integrals of every other dissipating element's power equals the audit's
    dissipated energy, which the solver integrates, to 2e-3 (the 0.5 ms grid misses part of
    the dog clash and of the valve's fast modes; measured 7e-4)."""
    t = run.time
    tc, slip = sig(run, "clutch.e"), sig(run, "engine.f") - sig(run, "tr.shafts.u.f")
    e_clutch = np.trapezoid(tc * slip, t)
    assert e_clutch == pytest.approx(np.trapezoid(sig(run, "power.clutch"), t), rel=1e-9)
    others = [n for n in run.names() if n.startswith("power.") and n not in
              ("power.eng", "power.valve.coil_v", "power.valve.line", "power.clutch")]
    e_others = sum(np.trapezoid(sig(run, n), t) for n in others)
    audit = sig(run, "audit.dissipated")[-1] - sig(run, "audit.dissipated")[0]
    assert e_clutch + e_others == pytest.approx(audit, rel=2e-3)
    # The loss of engaging the engine inertia at slip Δω onto the (much larger) vehicle side
    # with the drive torque cut is at most ½·J_e·Δω² (less: engine friction also slows it;
    # measured 46 J against 64 J).
    p = params(run)
    i0 = np.argmax((sig(run, "tr.s_3") > 0.5) & (tc > 1.0))
    bound = 0.5 * p["J_e"] * slip[i0] ** 2
    assert 0.5 * bound < e_clutch < 1.05 * bound


def test_shift_sequence(run):
    """2nd is disengaged (s_2 = 0) only after the clutch has released (N_clamp below N_rel) and
    while its mesh carries under tau_dog; from then on its deflection is frozen (the moduli
    are zero: no flow reaches it); 3rd engages T_dog later; no gear carries torque while not
    engaged."""
    p = params(run)
    t = run.time
    s2, s3 = sig(run, "tr.s_2"), sig(run, "tr.s_3")
    i_out = np.argmax(s2 < 0.5)
    i_in = np.argmax(s3 > 0.5)
    assert t[i_out] > p["t_shift"] and t[i_in] > t[i_out]
    assert sig(run, "valve.N_clamp")[i_out] < p["N_rel"]
    assert abs(sig(run, "tr.mesh_2.e")[i_out]) <= p["tau_dog"] * (1 + 1e-6)
    assert t[i_in] - t[i_out] == pytest.approx(p["T_dog"], abs=2 * (t[1] - t[0]))
    q2 = sig(run, "tr.mesh_2.q")[i_out:]
    assert np.ptp(q2) == 0.0
    assert np.all(sig(run, "tr.mesh_3.e")[:i_in - 1] == 0.0)


def test_mesh_kinematics_in_third(run):
    """Engaged in 3rd, the mesh deflection rate is n_3·ω_u − ω_d (Fig. 6.31's TFs μ_u3, μ_d3)
    at every output time, to rounding (1e-9 of ω_d)."""
    k = sig(run, "tr.s_3") > 0.5
    rate = sig(run, "tr.mesh_3.f")[k]
    wu, wd = sig(run, "tr.shafts.u.f")[k], sig(run, "tr.shafts.d.f")[k]
    np.testing.assert_allclose(rate, params(run)["tr.n_3"] * wu - wd, atol=1e-9 * np.abs(wd).max())


def test_output_torque_dips_and_recovers(run):
    """The propeller shaft torque falls from its value in 2nd to near zero while the clutch is
    open (|T| under 10 % of it for at least 50 ms: the torque hole of Fig. 6.30b) and returns
    after the re-engagement to the 3rd-gear level, which is the 2nd-gear level scaled by about
    n_2/n_3 (same engine torque, lower ratio; the vehicle's acceleration shares differ a
    little: within 10 %)."""
    t = run.time
    T = sig(run, "T_shaft")
    before = T[window(run, BEFORE)].mean()
    after = T[window(run, AFTER)].mean()
    assert before > 100.0
    small = np.abs(T) < 0.1 * before
    dt = t[1] - t[0]
    assert small[(t > 0.5) & (t < 0.8)].sum() * dt > 0.05
    assert after == pytest.approx(before * N_2 / N_3, rel=0.1)
