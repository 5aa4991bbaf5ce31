"""Ackermann steering (models/lib/ackermann_steering.yaml, §1.6, Eq. 6.12-6.13) on the rig
models/steering/ackermann_rig.yaml, against the Ackermann geometry written here.

With the turning centre on the rear-axle line, a central (bicycle) angle θ_st, wheelbase L
and half track c, the inner (left, for a left turn) and outer wheel angles are

    tan θ_l = L tan θ_st / (L − c tan θ_st),   tan θ_r = L tan θ_st / (L + c tan θ_st),

and their rates θ̇ = (sin²θ / sin²θ_st) θ̇_st (the derivative of cot θ = cot θ_st ∓ c/L).
The model integrates Eq. 6.12-6.13 (the same rates written with cos² and tan) from
straight ahead, so the geometry must hold to solver tolerance at every instant; the
steady state of the rig also balances torques by virtual work:

    T_rim = (μ_l M_l + μ_r M_r) / n_st,   μ = sin²θ / sin²θ_st,  M = k_sa θ (+ damping, 0 at rest).
"""
from __future__ import annotations

import numpy as np
import pytest

L, C, N_ST, J_ST = 2.637, 0.7, 25.0, 0.046
K_ARM = 200.0


def ackermann(theta_st):
    t = np.tan(theta_st)
    return np.arctan(L * t / (L - C * t)), np.arctan(L * t / (L + C * t))


def test_submodel_parameters(generated):
    """The defaults these checks are written for (the chapter's c = 0.7 m and 25:1)."""
    mod = generated("steering/ackermann_rig.yaml")
    p = dict(zip(mod.PARAMETERS, mod.PARAMETER_DEFAULTS))
    assert (p["steer.L"], p["steer.c"], p["steer.n_st"], p["steer.J_st"]) == (L, C, N_ST, J_ST)


@pytest.mark.parametrize("scenario", ["steering/ackermann_rig_torque_step.yaml",
                                      "steering/ackermann_rig_hand_ramp.yaml",
                                      "steering/ackermann_rig_hand_sine.yaml"])
def test_wheel_angles_follow_ackermann_geometry(run_scenario, scenario):
    """θ_l, θ_r equal the closed form of the integrated θ_st at every output time, within
    1e-8 rad: the runs use Radau at rtol 1e-10 (1e-8 for the sine) and the angles are below
    0.42 rad, so the integration error is of order 1e-10 rad (measured below 1e-12); the
    Ackermann correction itself is 0.1° to 4° here (parallel steering fails by 1e3 to 1e5
    times the tolerance), and the final angles are checked against the steering-wheel rotation
    the rig imposes."""
    r = run_scenario(scenario)
    st, tl, tr = (r.signal(f"steer.theta_{w}").values for w in ("st", "l", "r"))
    el, er = ackermann(st)
    np.testing.assert_allclose(tl, el, rtol=0, atol=1e-8)
    np.testing.assert_allclose(tr, er, rtol=0, atol=1e-8)
    # the load springs integrate the same wheel rates: an independent angle record
    np.testing.assert_allclose(r.signal("align_l.q").values, tl, rtol=0, atol=1e-10)
    np.testing.assert_allclose(r.signal("align_r.q").values, tr, rtol=0, atol=1e-10)
    # the correction is real: the inner wheel (left in a left turn, θ > 0) turns more than
    # the centre, the outer one less
    for i in (np.argmax(st), np.argmin(st)):
        inner, outer = (tl[i], tr[i]) if st[i] > 0 else (tr[i], tl[i])
        if abs(st[i]) > 1e-3:
            assert abs(inner) > abs(st[i]) > abs(outer)
            assert abs(inner - outer) > 1e-2 * abs(st[i])


def test_steady_wheel_angles_of_the_hand_ramp(run_scenario):
    """540° at the hand: θ_st = (3π − arm twist)/n_st (the TF ratio; tolerance 1e-8 rad as
    above), and the steady angles are the chapter's geometry tan θ = L tan θst/(L ∓ c tan θst),
    within 1e-8 rad: 23.65° and 19.56° from 21.42°."""
    r = run_scenario("steering/ackermann_rig_hand_ramp.yaml")
    st = r.signal("steer.theta_st").values[-1]
    assert st == pytest.approx((3 * np.pi - r.signal("arm.q").values[-1]) / N_ST, abs=1e-8)
    tl, tr = r.signal("steer.theta_l").values[-1], r.signal("steer.theta_r").values[-1]
    el, er = ackermann(st)
    assert (tl, tr) == (pytest.approx(el, abs=1e-8), pytest.approx(er, abs=1e-8))
    np.testing.assert_allclose(np.degrees([st, tl, tr]), [21.420, 23.649, 19.560], atol=2e-3)


@pytest.mark.parametrize("scenario, k_sa, rim", [
    ("steering/ackermann_rig_torque_step.yaml", 2000.0, "T_driver"),
    ("steering/ackermann_rig_hand_ramp.yaml", 500.0, "arm.e"),
])
def test_steady_torque_balance_by_virtual_work(run_scenario, scenario, k_sa, rim):
    """Rim torque = (μ_l k_sa θ_l + μ_r k_sa θ_r)/n_st with μ = sin²θ/sin²θ_st, within 1e-5
    relative: at the end of the runs the slowest mode (decay rate ≈ 5 1/s for the torque step)
    has decayed to ~3e-7 of the step; a wrong MTF orientation or transposed effort law
    (μ instead of 1/μ) changes the balance by 10 % and more."""
    r = run_scenario(scenario)
    st, tl, tr = (r.signal(f"steer.theta_{w}").values[-1] for w in ("st", "l", "r"))
    mu_l, mu_r = np.sin(tl) ** 2 / np.sin(st) ** 2, np.sin(tr) ** 2 / np.sin(st) ** 2
    expected = (mu_l * k_sa * tl + mu_r * k_sa * tr) / N_ST
    assert r.signal(rim).values[-1] == pytest.approx(expected, rel=1e-5)
    # the MTF moduli of the model are the closed-form rate ratios
    f = r.signal("steer.ratio.out.f").values
    moving = np.abs(f) > 1e-3 * np.abs(f).max()
    ratio_l = r.signal("steer.mtf_l.out.f").values[moving] / f[moving]
    th_st = r.signal("steer.theta_st").values[moving]
    th_l = r.signal("steer.theta_l").values[moving]
    np.testing.assert_allclose(ratio_l[np.abs(th_st) > 1e-3],
                               (np.sin(th_l) ** 2 / np.sin(th_st) ** 2)[np.abs(th_st) > 1e-3], rtol=1e-6)


@pytest.mark.parametrize("scenario", ["steering/ackermann_rig_torque_step.yaml",
                                      "steering/ackermann_rig_hand_ramp.yaml",
                                      "steering/ackermann_rig_hand_sine.yaml"])
def test_energy_audit_closes(run_scenario, scenario):
    """bgc's audit closes to 1e-8 of the energy supplied (solver rtol 1e-10/1e-8; measured
    below 1e-10), and the stored energy is the hand formula ½J ω² + ½k_sa(θ_l² + θ_r²) + ½k_arm q²
    to 1e-9 relative. For the constant torque of the step the driver's work is exactly
    T·n_st·θ_st (no quadrature): checked to 1e-8 relative."""
    r = run_scenario(scenario)
    bal = r.energy_balance
    assert abs(bal["residual"]) < 1e-8 * bal["supplied"], bal
    k_sa = 500.0 if "ramp" in scenario else 2000.0
    k_arm = 0.0 if "torque" in scenario else K_ARM
    stored = (0.5 * r.signal("steer.handwheel.p").values ** 2 / J_ST
              + 0.5 * k_sa * (r.signal("align_l.q").values ** 2 + r.signal("align_r.q").values ** 2)
              + 0.5 * k_arm * r.signal("arm.q").values ** 2)
    np.testing.assert_allclose(r.signal("audit.stored").values, stored, rtol=1e-9, atol=1e-12)
    if "torque" in scenario:
        work = 4.0 * N_ST * r.signal("steer.theta_st").values[-1]
        assert r.signal("audit.supplied").values[-1] == pytest.approx(work, rel=1e-8)
