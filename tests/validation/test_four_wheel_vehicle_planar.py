"""The planar limit of the 6-DOF vehicle (models/vehicle/four_wheel_vehicle.yaml) against the
library's planar bicycle model (models/braking/bicycle_abs.yaml) on one step steer.

Scenarios: four_wheel_vehicle_planar.yaml (the 6-DOF car with roll, pitch and heave
stiffened, equal axle cornering stiffness, no aligning moment, no drag) and
four_wheel_vehicle_planar_bicycle.yaml (the bicycle model given that car's mass, centre of
mass, yaw inertia, wheel radius, speed controller). The car is written here: the 6-DOF
model's sprung mass m_s at a, b from the axles and four point wheel masses m_w at (a, ±c),
(−b, ±c). As one planar rigid body it has

    m = m_s + 4 m_w,   x_g = 2 m_w (a − b)/m   (centre of mass ahead of the body's),
    a' = a − x_g,  b' = b + x_g,   J = J_z + Σ m_w (x_i² + y_i²) − m x_g²,

and its axle loads at rest are m g b'/L and m g a'/L. Its tyres' cornering stiffness per
axle is B C D F_axle (magic formula, small slip) on the 6-DOF side and 2 C_α on the
bicycle side. The linear bicycle closed form then gives the steady yaw-rate gain
r/δ = (u/L)/(1 + K u²/L), K = (m/L)(b'/C_f − a'/C_r).

What differs between the two models and bounds the tolerances:
- the tyre curves beyond their common slope: the cubic terms of the two magic formulas
  (6-DOF C = 1.9, E = 0.97; bicycle C_y = 1.3, E_y = 0 with its larger B) lower the side
  force by 1.5e-3 and 1.1e-3 at these slip angles (x = Bσ ≈ 0.034 and 0.043): the 4e-4
  difference, applied to the rear slip angle in v = b' r − u α_r, moves the steady
  lateral velocity by about 5e-4 of itself (measured 5.1e-4), the yaw rate much less
  (both axles lose alike; measured 1.3e-4). Steady tolerance 2e-3, 4x that estimate.
- during the transient the remaining roll (below 6.1e-5 rad), the 2.6 ms lateral give of
  the suspension links and the wheel-load shifts: measured 0.3 % (yaw rate) and 0.4 %
  (lateral velocity) of the steady values. Tolerance 1 %. It separates the planar limit
  from what is not: with the suspension's own penalty stiffness (1e6 N/m, a 26 ms lag)
  the yaw rate misses by 1.2 % and the lateral velocity by 2.2 %, with the car's own roll
  stiffness and CG height the lateral velocity by 64 % (the rolling body moves its centre
  of mass sideways), and with the body's yaw inertia m_s a b alone (wheel masses left
  out) the bicycle's yaw rate misses by 3.7 %.
The steering systems differ (the 6-DOF car's driver holds the steering wheel through a
stiff PD arm, about 20 ms behind the demand), so the transient is compared with the
bicycle model driven by the road-wheel angle the 6-DOF run actually steers (an inline
table written here), and the steady turn with both driven by the shipped ramps.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from bgc.simulate import simulate

ROOT = Path(__file__).resolve().parents[2]
SIX_DOF = "vehicle/four_wheel_vehicle_planar.yaml"
BICYCLE = "vehicle/four_wheel_vehicle_planar_bicycle.yaml"

# the 6-DOF car (four_wheel_vehicle.yaml; checked against the generated module below)
M_S, M_W, L, A, B, C, G = 1500.0, 40.0, 2.637, 1.0548, 1.5822, 0.7, 9.81
J_Z = M_S * A * B
MF_C, MF_D = 1.9, 1.0
U = 13.88
# as one planar rigid body
M = M_S + 4 * M_W
X_G = 2 * M_W * (A - B) / M
A_P, B_P = A - X_G, B + X_G
J = J_Z + sum(M_W * (x * x + y * y) for x in (A, -B) for y in (C, -C)) - M * X_G**2
F_AXLE_F, F_AXLE_R = M * G * B_P / L, M * G * A_P / L


def _defaults(module):
    return dict(zip(module.PARAMETERS, module.PARAMETER_DEFAULTS))


def _overrides(rel):
    return yaml.safe_load((ROOT / "models" / rel).read_text())["parameters"]


def test_both_scenarios_describe_one_car(generated):
    """The overrides of both scenarios are the composite car computed here; the 6-DOF
    model's own values are the ones this file assumes."""
    p6 = _defaults(generated("vehicle/four_wheel_vehicle.yaml"))
    assert (p6["m_s"], p6["m_w"], p6["L"], p6["a"], p6["b"], p6["c"]) == (M_S, M_W, L, A, B, C)
    assert "body.Jz" not in p6      # J_z = m_s a b, an expression of the vehicle's parameters
    assert (p6["wheel_fl.C"], p6["wheel_fl.D"], p6["r_w"]) == (MF_C, MF_D, 0.31)
    six, bic = _overrides(SIX_DOF), _overrides(BICYCLE)
    # the static axle loads of the 6-DOF car are the composite body's
    assert (M_S * B / L + 2 * M_W) * G == pytest.approx(F_AXLE_F, rel=1e-12)
    assert bic["m_v"] == pytest.approx(M, rel=1e-12)
    assert (bic["a"], bic["b"]) == (pytest.approx(A_P, rel=1e-12), pytest.approx(B_P, rel=1e-12))
    assert bic["J_v"] == pytest.approx(J, rel=1e-12)
    assert bic["r_w"] == p6["r_w"] and bic["v_set"] == U
    assert (bic["k_p"], bic["k_i"]) == (p6["k_p"], p6["k_i"])
    # equal axle cornering stiffness: B C D F_axle (6-DOF) = 2 C_alpha (bicycle's default)
    pb = _defaults(generated("braking/bicycle_abs.yaml"))
    c_axle = 2 * pb["C_alpha"]
    assert six["B_f"] * MF_C * MF_D * F_AXLE_F == pytest.approx(c_axle, rel=1e-12)
    assert six["B_r"] * MF_C * MF_D * F_AXLE_R == pytest.approx(c_axle, rel=1e-12)
    # what the bicycle model has not: drag across the body, the aligning moment
    assert six["body.rho"] == 0.0 and bic["c_aero"] == 0.0
    assert all(six[f"wheel_{w}.t_p"] == 0.0 for w in ("fl", "fr", "rl", "rr"))


def _lateral_velocity_at_cg(r):
    """Lateral velocity (body axes) of the composite centre of mass of the 6-DOF car:
    the sprung mass's plus the yaw rate times x_g."""
    return r.signal("body.P.y.p").values / M_S + X_G * r.signal("yaw_rate").values


def _steady(values, time, t0=4.0):
    return values[time >= t0].mean()


def test_steady_turn_is_the_bicycle_models(run_scenario):
    """Steady yaw rate and lateral velocity (means over 4-6 s) within 2e-3 relative; the
    bicycle model's yaw-rate gain equals the linear closed form within 3e-3 (its tyres'
    cubic term, 1.1e-3); the 6-DOF car is planar (roll below 1e-4 rad) and both energy
    audits close within 1e-6 of the supplied energy (rtol 1e-6 and 1e-8)."""
    r6, rb = run_scenario(SIX_DOF), run_scenario(BICYCLE)
    t = r6.time
    np.testing.assert_array_equal(t, rb.time)
    yaw6, yawb = _steady(r6.signal("yaw_rate").values, t), _steady(rb.signal("body_yaw.f").values, t)
    vy6, vyb = _steady(_lateral_velocity_at_cg(r6), t), _steady(rb.signal("body_y.f").values, t)
    assert yaw6 == pytest.approx(yawb, rel=2e-3)
    assert vy6 == pytest.approx(vyb, rel=2e-3)
    # the closed form of the linear bicycle with the composite car's data
    c_axle = 2 * 80000.0
    k_us = (M / L) * (B_P / c_axle - A_P / c_axle)
    delta = 0.5 * (r6.signal("steer.theta_l").values + r6.signal("steer.theta_r").values)
    gain = (U / L) / (1 + k_us * U**2 / L)
    assert yawb / 0.01 == pytest.approx(gain, rel=3e-3)
    assert yaw6 / _steady(delta, t) == pytest.approx(gain, rel=3e-3)
    assert np.abs(r6.signal("body.phi").values).max() < 1e-4
    assert abs(r6.energy_balance["relative_residual"]) < 1e-6
    assert abs(rb.energy_balance["relative_residual"]) < 1e-6


def test_transient_is_the_bicycle_models(run_scenario, tmp_path):
    """The bicycle model driven by the mean road-wheel angle of the 6-DOF run: yaw rate and
    lateral velocity of the centre of mass differ by less than 1 % of their steady values
    over the whole run (the step and its overshoot included)."""
    r6 = run_scenario(SIX_DOF)
    t = r6.time
    delta = 0.5 * (r6.signal("steer.theta_l").values + r6.signal("steer.theta_r").values)
    scenario = yaml.safe_load((ROOT / "models" / BICYCLE).read_text())
    scenario["model"] = str((ROOT / "models" / "braking" / "bicycle_abs.yaml").resolve())
    scenario["inputs"]["delta"] = {"type": "table", "time": t.tolist(), "value": delta.tolist()}
    path = tmp_path / "bicycle_driven.yaml"
    path.write_text(yaml.safe_dump(scenario))
    rb, _ = simulate(path, write=False)
    yaw6, yawb = r6.signal("yaw_rate").values, rb.signal("body_yaw.f").values
    vy6, vyb = _lateral_velocity_at_cg(r6), rb.signal("body_y.f").values
    assert np.abs(yaw6 - yawb).max() < 0.01 * abs(yawb[-1])
    assert np.abs(vy6 - vyb).max() < 0.01 * abs(vyb[-1])
    # the manoeuvre is a step: the yaw rate rises from 0 to its steady value within 1 s
    assert abs(yaw6[t < 1.0]).max() < 1e-6 and abs(yaw6[np.searchsorted(t, 2.2)] - yaw6[-1]) < 0.01 * yaw6[-1]
