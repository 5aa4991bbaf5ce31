"""Bevel differential (models/lib/bevel_differential.yaml; chapter §1.10, Eq. 6.43,
Figs. 6.21-6.22) on the rigs models/driveline/differential_rig.yaml (carrier torque, two
loaded wheels) and differential_held.yaml (one side gear held), against the kinematic and
torque relations of Eq. 6.43, the power balance, and the closed-form motion of the rigs.

Equal side gears: ω_1 + ω_2 = 2 ω_c, τ_1 = τ_2 = τ_c/2 for the open differential. With the
limited-slip clutch (torque τ_cl between side gear 1 and the case, τ_cl of the sign of
ω_1 − ω_c) the junction balances give τ_1 = (τ_c − τ_cl)/2, τ_2 = (τ_c + τ_cl)/2.
"""
from __future__ import annotations

import numpy as np
import pytest

J_W, B_W = 1.2, 0.5
TAU_C = 200.0


def sig(r, name):
    return r.signal(name).values


@pytest.fixture(scope="module")
def split(run_scenario):
    return run_scenario("driveline/differential_rig_split.yaml")


@pytest.fixture(scope="module")
def lsd(run_scenario):
    return run_scenario("driveline/differential_rig_lsd.yaml")


@pytest.fixture(scope="module")
def held(run_scenario):
    return run_scenario("driveline/differential_held_drive.yaml")


def test_open_kinematics_and_equal_torques(split):
    """ω_1 + ω_2 = 2 ω_c and τ_1 = τ_2 = τ_c/2 at every output time (the port bonds b2, b6 carry
    the wheel torques, b1 the carrier's). Same states: rounding, 1e-12 of the scale."""
    w1, w2, wc = sig(split, "wheel1.f"), sig(split, "wheel2.f"), sig(split, "drive.f")
    scale = max(np.abs(w1).max(), np.abs(w2).max())
    assert np.abs(w1 + w2 - 2 * wc).max() < 1e-12 * scale
    for b in ("b2.e", "b6.e"):
        np.testing.assert_allclose(sig(split, b), TAU_C / 2, rtol=1e-13)
    np.testing.assert_allclose(sig(split, "b1.e"), TAU_C, rtol=1e-15)
    assert w2[-1] - w1[-1] > 100.0          # the wheel on ice runs away, the differential differentiates


def test_open_wheels_follow_the_closed_form(split):
    """Each wheel: J ω' = τ_c/2 − b ω − τ_k, a first-order lag with a step of τ_1 at 0.5 s:
    ω(t) = ω_∞ + (ω(t_0) − ω_∞) e^{−b (t − t_0)/J}. Radau at rtol 1e-9: 1e-7 of the peak
    speed (measured 1.5e-9 for wheel 1, 6e-11 for wheel 2)."""
    t = split.time
    a = B_W / J_W

    def lag(t, w0, t0, torque):
        w_inf = torque / B_W
        return w_inf + (w0 - w_inf) * np.exp(-a * (t - t0))

    w2 = lag(t, 0.0, 0.0, TAU_C / 2)
    w1_05 = lag(0.5, 0.0, 0.0, TAU_C / 2)
    w1 = np.where(t < 0.5, lag(t, 0.0, 0.0, TAU_C / 2), lag(t, w1_05, 0.5, TAU_C / 2 - 80.0))
    for got, want in ((sig(split, "wheel1.f"), w1), (sig(split, "wheel2.f"), w2)):
        assert np.abs(got - want).max() < 1e-7 * np.abs(want).max()


def test_held_wheel_turns_the_other_at_twice_the_carrier_speed(held):
    """With ω_2 = 0, Eq. 6.43 gives ω_1 = 2 ω_c (not ω_c, as the chapter's text claims): to
    rounding at every output time. The held gear takes the same torque as the free one. The
    motion is one degree of freedom, (J_c + 4 J_w) ω_c' = τ_c − 4 b ω_c (power balance), so
    ω_c = τ_c/(4b)·(1 − e^{−4b t/(J_c + 4J_w)}): 1e-7 of the final speed (Radau, rtol 1e-9; measured 5e-11)."""
    p = {k: v for k, (v, _) in held.parameters.items()}
    wc, w1 = sig(held, "case.f"), sig(held, "wheel1.f")
    assert wc[-1] > 10.0
    np.testing.assert_allclose(w1, 2 * wc, rtol=1e-13, atol=0)
    assert np.abs(sig(held, "hold.f")).max() == 0.0
    np.testing.assert_allclose(sig(held, "b7.e"), sig(held, "b4.e"), rtol=1e-13)
    tau, b, jeff = 50.0, p["b_w"], p["J_c"] + 4 * p["J_w"]
    exact = tau / (4 * b) * (1 - np.exp(-4 * b * held.time / jeff))
    assert np.abs(wc - exact).max() < 1e-7 * exact[-1]


def test_limited_slip_clutch_shifts_torque_to_the_gripping_wheel(lsd, split):
    """With T_lsd = 60 N·m: kinematics unchanged (rounding); the wheel torques obey
    τ_1 = (τ_c − τ_cl)/2, τ_2 = (τ_c + τ_cl)/2 (rounding); no clutch torque while the side-gear
    slip |ω_1 − ω_c| is within the 2 rad/s threshold; once wheel 2 runs away the clutch
    is engaged (|τ_cl| → 60 N·m) and wheel 1 gets more than the open differential's 100 N·m.
    The clutch's loss τ_cl (ω_1 − ω_c) ≥ 0 is the difference of carrier power in and wheel powers
    out (rounding)."""
    w1, w2, wc = sig(lsd, "wheel1.f"), sig(lsd, "wheel2.f"), sig(lsd, "drive.f")
    t1, t2, tc, tcl = sig(lsd, "b2.e"), sig(lsd, "b6.e"), sig(lsd, "b1.e"), sig(lsd, "diff.clutch.e")
    scale = max(np.abs(w1).max(), np.abs(w2).max())
    assert np.abs(w1 + w2 - 2 * wc).max() < 1e-12 * scale
    np.testing.assert_allclose(t1, (tc - tcl) / 2, rtol=0, atol=1e-12 * TAU_C)
    np.testing.assert_allclose(t2, (tc + tcl) / 2, rtol=0, atol=1e-12 * TAU_C)
    inside = np.abs(w1 - wc) <= 2.0
    assert inside.sum() > 10 and np.all(tcl[inside] == 0.0)
    assert tcl[-1] == pytest.approx(-60.0, rel=1e-6) and t1[-1] == pytest.approx(130.0, rel=1e-6)
    assert np.all(t1 >= TAU_C / 2 - 1e-9)
    loss = tc * wc - t1 * w1 - t2 * w2
    np.testing.assert_allclose(loss, tcl * (w1 - wc), rtol=0, atol=1e-12 * TAU_C * scale)
    assert np.all(tcl * (w1 - wc) >= 0)
    # and the clutch limits the runaway against the open differential
    assert w2[-1] - w1[-1] < 0.5 * (sig(split, "wheel2.f")[-1] - sig(split, "wheel1.f")[-1])
