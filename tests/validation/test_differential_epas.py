"""Differential-type EPAS (models/lib/differential_epas.yaml, §4.3, Fig. 6.57) on the rig
models/steering/differential_epas_rig.yaml, against its kinematics and statics written here.

The differential adds the two shares of the road-wheel angle and carries one torque τ_d:

    δ = (θ_sw − twist)/n_1 + θ_m/n_2              (kinematics, at every instant)
    n_1·T_driver = n_2·K_t·i = τ_d = 2 k_sa δ      (static torque split)

and at rest the controller's u = K_p((1 + G_d)δ_1 − δ) equals the stall voltage R_a·i, which
fixes δ_1 = (θ_sw − twist)/n_1 and so the steering-wheel angle for a given torque T:

    δ = n_1 T/(2 k_sa),  i = n_1 T/(n_2 K_t),  δ_1 = (R_a i/K_p + δ)/(1 + G_d),
    θ_sw = n_1 δ_1 + T/k_col.
"""
from __future__ import annotations

import numpy as np
import pytest

N1, N2, K_T, R_A, K_P, G_D, K_COL, K_SA = 16.5, 363.0, 0.05, 0.1, 220.0, 0.5, 115.0, 2000.0
J_C, J_W, J_M, L_A = 0.046, 2.4, 0.00045, 0.0002
T = 3.0
SCENARIOS = ["steering/differential_epas_rig_torque_step.yaml", "steering/differential_epas_rig_sine.yaml"]


def test_parameters(generated):
    mod = generated("steering/differential_epas_rig.yaml")
    p = dict(zip(mod.PARAMETERS, mod.PARAMETER_DEFAULTS))
    got = [p[f"d.{n}"] for n in ("n_1", "n_2", "K_t", "R_a", "K_p", "G_d", "k_col", "J_c", "J_w", "J_m", "L_a")]
    assert got + [p["k_sa"]] == [N1, N2, K_T, R_A, K_P, G_D, K_COL, J_C, J_W, J_M, L_A, K_SA]


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_kinematic_relation_of_the_differential(run_scenario, scenario):
    """δ (the load spring's state) = (θ_sw − column twist)/n_1 + θ_m/n_2 with θ_sw, θ_m
    integrated separately by the rig: within 1e-9 rad (Radau rtol 1e-10 / 1e-8 on angles
    below 0.03 rad; measured ~1e-12). Swapping the ratios or adding the shares with a wrong
    sign breaks it by the size of the angles themselves."""
    r = run_scenario(scenario)
    delta = r.signal("aligning.q").values
    share_1 = (r.signal("theta_sw").values - r.signal("d.column_spring.q").values) / N1
    share_2 = r.signal("theta_m").values / N2
    np.testing.assert_allclose(delta, share_1 + share_2, rtol=0, atol=1e-9)
    np.testing.assert_allclose(r.signal("d.delta_1").values, share_1, rtol=0, atol=1e-9)
    # both shares take part (the motor's is not negligible)
    assert np.abs(share_2).max() > 0.2 * np.abs(delta).max()


def test_static_torque_split_and_steady_state(run_scenario):
    """At rest: n_1 T_driver = n_2 K_t i = 2 k_sa δ (within 1e-6 relative), and δ, i, δ_1 and the
    steering-wheel angle equal the closed form above (1e-6 relative). The slowest mode decays
    at 2.4 1/s, so 7.9 s after the step it has fallen to 6e-9; the solver's rtol is 1e-10."""
    r = run_scenario("steering/differential_epas_rig_torque_step.yaml")
    assert np.abs(r.signal("d.column.f").values[-1]) < 1e-7
    last = {n: r.signal(n).values[-1] for n in ("T_driver", "d.motor.l_a.f", "aligning.q", "d.delta_1",
                                                "theta_sw", "d.column_spring.q", "d.u_motor", "aligning.e",
                                                "d.motor_gear.out.e", "d.reduction.out.e")}
    tau_d = N1 * last["T_driver"]
    assert N2 * K_T * last["d.motor.l_a.f"] == pytest.approx(tau_d, rel=1e-6)
    assert 2 * K_SA * last["aligning.q"] == pytest.approx(tau_d, rel=1e-6)
    # the differential's three bonds carry one torque
    assert last["d.motor_gear.out.e"] == pytest.approx(tau_d, rel=1e-6)
    assert last["d.reduction.out.e"] == pytest.approx(tau_d, rel=1e-6)
    assert last["aligning.e"] == pytest.approx(tau_d, rel=1e-6)
    delta, i = N1 * T / (2 * K_SA), N1 * T / (N2 * K_T)
    delta_1 = (R_A * i / K_P + delta) / (1 + G_D)
    assert last["aligning.q"] == pytest.approx(delta, rel=1e-6)
    assert last["d.motor.l_a.f"] == pytest.approx(i, rel=1e-6)
    assert last["d.u_motor"] == pytest.approx(R_A * i, rel=1e-6)
    assert last["d.delta_1"] == pytest.approx(delta_1, rel=1e-6)
    assert last["theta_sw"] == pytest.approx(N1 * delta_1 + T / K_COL, rel=1e-6)
    # the motor turns the wheels further than the driver's share alone
    assert delta / delta_1 == pytest.approx(1.3634, abs=1e-4)    # G_d = 0.5 asks for 1.5


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_energy_audit_closes(run_scenario, scenario):
    """bgc's audit closes to 1e-8 of the energy supplied (measured ≤ 1.4e-11); the controller's
    supply power is u·i (1e-9 relative); stored energy = ½p²/J for the three inertias and the
    coil + ½k q² for the column spring and the aligning stiffness (1e-9 relative)."""
    r = run_scenario(scenario)
    bal = r.energy_balance
    assert abs(bal["residual"]) < 1e-8 * bal["supplied"], bal
    np.testing.assert_allclose(r.signal("power.d.supply").values,
                               r.signal("d.u_motor").values * r.signal("d.motor.l_a.f").values,
                               rtol=1e-9, atol=1e-12)
    stored = (0.5 * r.signal("d.column.p").values ** 2 / J_C + 0.5 * r.signal("d.wheels.p").values ** 2 / J_W
              + 0.5 * r.signal("d.motor.rotor.p").values ** 2 / J_M
              + 0.5 * r.signal("d.motor.l_a.p").values ** 2 / L_A
              + 0.5 * K_COL * r.signal("d.column_spring.q").values ** 2
              + 0.5 * 2 * K_SA * r.signal("aligning.q").values ** 2)
    np.testing.assert_allclose(r.signal("audit.stored").values, stored, rtol=1e-9, atol=1e-12)
