"""Electric power-assisted steering (models/lib/epas.yaml, §4.4, Fig. 6.59) on the rig
models/steering/epas_rig.yaml, against statics and energy written here from the
parameters.

At rest (all speeds zero, so no damping torques) the pinion balances the torsion bar and
the gear, and the rack balances the linkage:

    r_p F_rack = k_tb·twist + N·K_t·i                  (column + assist through the gear)
    d_arm F_rack = μ_l k_sa θ_l + μ_r k_sa θ_r,  μ = sin²θ/sin²θ_st,  d_arm = i_sw r_p
    driver torque = k_tb·twist  (column at rest),   K_t·i = T_a(k_tb·twist)/N (the controller)

with the boost curve T_a(T) = sign(T)·min(G_a·max(|T| − T_db, 0), T_a_max). The assist
therefore cuts the driver's torque, for the same rack force, by (T + T_a(T))/T.
"""
from __future__ import annotations

import numpy as np
import pytest

K_TB, R_P, N, K_T, I_SW, L, C = 115.0, 0.0071, 22.0, 0.05, 16.5, 2.637, 0.7
G_A, T_DB, T_A_MAX = 8.0, 0.5, 80.0
J_C, J_M, M_R, L_A, K_MESH = 0.046, 0.00045, 32.0, 0.0002, 10000.0
K_ARM = 200.0

STEADY = {  # scenario: (aligning stiffness per wheel, driver torque signal)
    "steering/epas_rig_torque_step.yaml": (2000.0, "T_driver"),
    "steering/epas_rig_unassisted.yaml": (2000.0, "T_driver"),
    "steering/epas_rig_parking.yaml": (4000.0, "arm.e"),
    "steering/epas_rig_parking_unassisted.yaml": (4000.0, "arm.e"),
}
ALL = list(STEADY) + ["steering/epas_rig_torque_sine.yaml", "steering/epas_rig_backlash.yaml"]


def boost(T):
    return np.sign(T) * np.minimum(G_A * np.maximum(np.abs(T) - T_DB, 0.0), T_A_MAX)


def final(r, name):
    return r.signal(name).values[-1]


def test_parameters(generated):
    """The defaults these checks are written for."""
    mod = generated("steering/epas_rig.yaml")
    p = dict(zip(mod.PARAMETERS, mod.PARAMETER_DEFAULTS))
    got = [p[f"epas.{n}"] for n in ("k_tb", "r_p", "N", "K_t", "i_sw", "L", "c", "G_a", "T_db", "T_a_max",
                                   "J_c", "J_m", "m_r", "L_a", "k_mesh", "backlash")]
    assert got == [K_TB, R_P, N, K_T, I_SW, L, C, G_A, T_DB, T_A_MAX, J_C, J_M, M_R, L_A, K_MESH, 0.0]


@pytest.mark.parametrize("scenario", list(STEADY))
def test_static_balance_closed_form(run_scenario, scenario):
    """Steady rack force = (driver torque through the column + assist through the gear)/r_p
    and = the aligning moments through the Ackermann linkage / d_arm, each within 1e-6
    relative; the motor current is the one the boost curve asks for, within 1e-6.
    Tolerance: the runs end 7 s after the input settles, the slowest mode decays at
    2.7 1/s (1e-8 left) and the solver's rtol is 1e-9; a missing gear ratio, the wrong
    rack-and-pinion orientation or the wrong linkage modulus break these by factors."""
    r = run_scenario(scenario)
    k_sa, driver = STEADY[scenario]
    assert np.abs(r.signal("epas.column.f").values[-50:]).max() < 1e-6   # at rest
    twist, i = final(r, "epas.torsion_bar.q"), final(r, "epas.motor.l_a.f")
    T_driver = final(r, driver)
    assert K_TB * twist == pytest.approx(T_driver, rel=1e-6)
    F_rack = final(r, "epas.rack_pinion.out.e")
    assert F_rack == pytest.approx((K_TB * twist + N * K_T * i) / R_P, rel=1e-6)
    # the linkage: virtual work with the closed-form Ackermann rate ratios
    st = final(r, "epas.rack.q") / (I_SW * R_P)
    tl, tr = final(r, "align_l.q"), final(r, "align_r.q")
    mu_l, mu_r = np.sin(tl) ** 2 / np.sin(st) ** 2, np.sin(tr) ** 2 / np.sin(st) ** 2
    assert F_rack * I_SW * R_P == pytest.approx(mu_l * k_sa * tl + mu_r * k_sa * tr, rel=1e-6)
    t = np.tan(st)
    assert (tl, tr) == (pytest.approx(np.arctan(L * t / (L - C * t)), abs=1e-8),
                        pytest.approx(np.arctan(L * t / (L + C * t)), abs=1e-8))
    # the controller: K_t i = T_a/N at rest (zero with the assist off)
    assisted = "unassisted" not in scenario
    expected_i = boost(K_TB * twist) / (K_T * N) if assisted else 0.0
    assert i == pytest.approx(expected_i, rel=1e-6, abs=1e-9)


def test_assist_cuts_the_driver_torque_by_the_boost_factor(run_scenario):
    """3 N m with assist and 23 N m without (= 3 + T_a(3)) reach the same rack travel and
    wheel angles, within 1e-7 relative (both settled to ~1e-8): the driver's torque is cut by
    23/3 = 7.67. Parking (same hand angle, with and without assist): per unit rack force the
    driver's torque is cut by (T + T_a(T))/T at the assisted operating point, 8.25, within 1e-6."""
    a = run_scenario("steering/epas_rig_torque_step.yaml")
    u = run_scenario("steering/epas_rig_unassisted.yaml")
    assert 3.0 + boost(3.0) == 23.0
    for name in ("epas.rack.q", "align_l.q", "align_r.q", "epas.rack_pinion.out.e"):
        assert final(a, name) == pytest.approx(final(u, name), rel=1e-7), name
    assert final(u, "T_driver") / final(a, "T_driver") == pytest.approx(23.0 / 3.0, rel=1e-12)
    pa = run_scenario("steering/epas_rig_parking.yaml")
    pu = run_scenario("steering/epas_rig_parking_unassisted.yaml")
    per_force = [final(r, "arm.e") / final(r, "epas.rack_pinion.out.e") for r in (pa, pu)]
    T = final(pa, "arm.e")
    factor = (T + boost(T)) / T
    assert per_force[1] / per_force[0] == pytest.approx(factor, rel=1e-6)
    assert per_force[1] == pytest.approx(R_P, rel=1e-6)        # unassisted: only the pinion
    assert 8.0 < factor < 8.5 and 5.0 < T < 6.0                 # a realistic parking effort


@pytest.mark.parametrize("scenario", ALL)
def test_energy_audit_closes(run_scenario, scenario):
    """bgc's audit closes to 1e-8 of the energy supplied (measured ≤ 2e-11); the supplied
    power is the driver's and the hand's plus the controller's u·i at the motor terminals,
    which the test recomputes from the recorded voltage and current (1e-9 relative); the
    stored energy is the hand formula ½(p²/m) for the inertias + ½k q² for the springs
    (the mesh law's energy outside the play) to 1e-9 relative."""
    r = run_scenario(scenario)
    bal = r.energy_balance
    assert abs(bal["residual"]) < 1e-8 * bal["supplied"], bal
    u, i = r.signal("epas.u_motor").values, r.signal("epas.motor.l_a.f").values
    np.testing.assert_allclose(r.signal("power.epas.supply").values, u * i, rtol=1e-9, atol=1e-12)
    k_sa = STEADY.get(scenario, (2000.0, None))[0]
    bl = 0.002 if "backlash" in scenario else 0.0
    k_arm = K_ARM if "parking" in scenario else 0.0
    q_mesh = r.signal("epas.mesh.q").values
    dm = np.maximum(np.abs(q_mesh) - bl, 0.0)
    stored = (0.5 * r.signal("epas.column.p").values ** 2 / J_C
              + 0.5 * r.signal("epas.motor.rotor.p").values ** 2 / J_M
              + 0.5 * r.signal("epas.rack.p").values ** 2 / M_R
              + 0.5 * r.signal("epas.motor.l_a.p").values ** 2 / L_A
              + 0.5 * K_TB * r.signal("epas.torsion_bar.q").values ** 2
              + 0.5 * K_MESH * dm ** 2
              + 0.5 * k_sa * (r.signal("align_l.q").values ** 2 + r.signal("align_r.q").values ** 2)
              + 0.5 * k_arm * r.signal("arm.q").values ** 2)
    np.testing.assert_allclose(r.signal("audit.stored").values, stored, rtol=1e-9, atol=1e-12)


def test_backlash_opens_the_mesh(run_scenario):
    """With ±2 mrad of play the mesh carries no torque inside it (exactly 0) and the teeth do
    separate during the sine (the play is crossed); without it the mesh torque is k_mesh·q."""
    r = run_scenario("steering/epas_rig_backlash.yaml")
    q, e = r.signal("epas.mesh.q").values, r.signal("epas.mesh.e").values
    inside = np.abs(q) < 0.002
    assert inside.sum() > 10 and (q > 0.002).any() and (q < -0.002).any()
    assert np.all(e[inside] == 0.0)
    np.testing.assert_allclose(e[~inside], K_MESH * (q[~inside] - 0.002 * np.sign(q[~inside])),
                               rtol=1e-9, atol=1e-9)
    s = run_scenario("steering/epas_rig_torque_sine.yaml")
    np.testing.assert_allclose(s.signal("epas.mesh.e").values, K_MESH * s.signal("epas.mesh.q").values,
                               rtol=1e-9, atol=1e-9)
    # the play changes the motion (the assist reaches the pinion late after each reversal)
    assert np.abs(r.signal("epas.rack.q").values - s.signal("epas.rack.q").values).max() > 1e-5
