"""Conventional driveline assembled from library parts (models/driveline/conventional_driveline.yaml:
engine stand-in, dry clutch, lay-shaft gearbox in first gear, propeller shaft, final drive,
bevel differential, two Burckhardt wheels, vehicle), scenario conventional_driveline_launch.yaml:
launch with clutch engagement, tip-out at 3.5 s, tip-in at 4 s.

Checked: the energy audit; the differential's kinematics; the speed chain once the clutch has
engaged (engine speed / mean wheel speed = gear ratios, from the tooth counts); the clutch
passing its capacity 2·μ·r_m·A_p·p_c while it slips; the backlash crossed on tip-out and
tip-in with no mesh torque inside the gap.
"""
from __future__ import annotations

import numpy as np
import pytest

SCENARIO = "driveline/conventional_driveline_launch.yaml"
RATIO = (35 / 23) * (44 / 17) * 3.7          # engine speed / differential carrier speed
BETA = 0.002


@pytest.fixture(scope="module")
def run(run_scenario):
    return run_scenario(SCENARIO)


def sig(r, name):
    return r.signal(name).values


def test_energy_audit_closes(run):
    """Engine work = stored change + dissipated (clutch, tyres, meshes, drag, ...) to 1e-8 of the
    engine work: bgc's audit at rtol 1e-6 (measured 9e-10)."""
    assert run.energy_balance["supplied"] > 5e4
    assert run.energy_balance["relative_residual"] < 1e-8


def test_differential_kinematics(run):
    """ω_left + ω_right = 2·ω_carrier at every output time (rounding), the carrier speed being
    the final drive's output; the wheels turn alike on the same road (to 1e-9)."""
    wl, wr, wc = sig(run, "rear_l.wheel.f"), sig(run, "rear_r.wheel.f"), sig(run, "fd.out.f")
    assert np.abs(wl + wr - 2 * wc).max() < 1e-12 * np.abs(wl).max()
    assert np.abs(wl - wr).max() < 1e-9 * np.abs(wl).max()


def test_speed_chain_after_engagement(run):
    """Between 2.0 s and 3.4 s (clutch engaged, steady traction) ω_e/ω_carrier,diff = (35/23)(44/17)
    ·3.7 = 14.57 to 5e-3: the regularised clutch keeps a micro-slip (tanh law, about 0.07 rad/s
    of 150 rad/s) and the propeller shaft's twist rate still carries the lightly damped shuffle
    left by the engagement (measured 2.7e-3). The gearbox alone, output/input = (23/35)(17/44),
    to 1e-3 (mesh deflection rates only; measured 4e-4)."""
    t = run.time
    k = (t > 2.0) & (t < 3.4)
    ratio = sig(run, "engine.f")[k] / sig(run, "fd.out.f")[k]
    np.testing.assert_allclose(ratio, RATIO, rtol=5e-3)
    np.testing.assert_allclose(sig(run, "gb.out_shaft.f")[k] / sig(run, "gb.in_shaft.f")[k],
                               (23 / 35) * (17 / 44), rtol=1e-3)


def test_clutch_passes_its_capacity_while_slipping(run):
    """While the slip exceeds 10·w_c (tanh > 1 − 4e-9) the clutch torque is the capacity
    2·μ_c·r_m·A_p·p_c of the pressure (to 1e-8 relative), rising with the pressure ramp."""
    p = {k: v for k, (v, _) in run.parameters.items()}
    slip, tcl, pc = sig(run, "clutch.f"), sig(run, "clutch.e"), sig(run, "p_c")
    k = (slip > 10 * p["w_c"]) & (pc > 0)
    assert k.sum() > 50
    cap = 2 * p["mu_c"] * p["r_m"] * p["A_p"] * pc[k]
    np.testing.assert_allclose(tcl[k], cap, rtol=1e-8)
    assert cap.max() > 100.0           # the capacity reached before the clutch sticks (measured 142.8 N·m)
    # and it engages: the slip falls below 1 rad/s before 1.5 s and stays there until the tip-in
    t = run.time
    assert np.all(np.abs(slip[(t > 1.5) & (t < 4.0)]) < 1.0)


def test_backlash_crossed_on_tip_out_and_tip_in(run):
    """On the tip-out (3.5 s) both meshes go to the coast flanks and on the tip-in (4 s) back: the
    deflections change sign, the gap is visited, and inside it the meshes pass exactly 0 N·m."""
    t = run.time
    for m in ("12", "34"):
        q = sig(run, f"gb.mesh_{m}.q")
        drive = q[np.searchsorted(t, 3.4)]
        coast = q[np.searchsorted(t, 3.95)]
        after = q[np.searchsorted(t, 4.5)]
        assert drive * coast < 0 and coast * after < 0, m
        gap = np.abs(q) < BETA / 2
        assert gap[(t > 3.5) & (t < 4.2)].sum() >= 2, m
        assert np.all(sig(run, f"gb.mesh_{m}.e")[gap] == 0.0)
        assert np.all(sig(run, f"gb.damp_{m}.e")[gap] == 0.0)
