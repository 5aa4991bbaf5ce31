"""EPAS in the four-wheel vehicle (models/vehicle/four_wheel_vehicle_epas.yaml): the driver's
torque steps to 1 N m at 1 s (four_wheel_vehicle_epas_step.yaml) and the car settles into a
turn where the assisted torque balances the tyres' self-aligning moments.

At rest (steady turn: every rate of the steering system zero) the column carries the
driver's torque into the torsion bar, T_tb = T_d; the controller's boost curve asks for
T_a = G_a (|T_tb| − T_db) (linear part, no saturation), which the motor delivers at the
pinion, N K_t i = T_a (its voltage compensates the resistive drop; the back-emf is zero at
rest). So the assist ratio (T_tb + N K_t i)/T_tb = 1 + G_a (1 − T_db/T_tb) = 5 at 1 N m.
By virtual work the pinion torque balances the aligning moments M_k = t_p F_y,k of the two
front wheels, reflected through the Ackermann linkage (dθ_k/dθ_st from
tan θ = L tan θ_st/(L ∓ c tan θ_st)) and the overall ratio i_sw:

    T_tb + N K_t i = Σ_k (dθ_k/dθ_st) t_p F_y,k / i_sw.

All three are checked at the end of the run (7 s after the step) within 1e-3 relative: the
slowest steering mode (rack damping against the aligning stiffness) has decayed to 1.5e-5
of the step by then (the torsion-bar torque's distance from T_d).
"""
from __future__ import annotations

import numpy as np
import pytest

MODEL = "vehicle/four_wheel_vehicle_epas.yaml"
STEP = "vehicle/four_wheel_vehicle_epas_step.yaml"
L, C, T_P = 2.637, 0.7, 0.03
G_A, T_DB, N, K_T, L_A, I_SW = 8.0, 0.5, 22.0, 0.05, 0.0002, 16.5
T_D = 1.0


def test_parameters_are_the_ones_used_here(generated):
    p = dict(zip(generated(MODEL).PARAMETERS, generated(MODEL).PARAMETER_DEFAULTS))
    assert (p["L"], p["c"]) == (L, C)
    assert (p["epas.G_a"], p["epas.T_db"], p["epas.N"], p["epas.K_t"], p["epas.L_a"], p["epas.i_sw"]) == \
        (G_A, T_DB, N, K_T, L_A, I_SW)
    assert p["epas.assist"] == 1.0 and p["epas.T_a_max"] > G_A * (T_D - T_DB)
    assert p["wheel_fl.t_p"] == p["wheel_fr.t_p"] == T_P


def _ackermann_slope(theta_st, sign):
    """dθ/dθ_st of tan θ = L tan θ_st/(L ∓ c tan θ_st) (sign −1: left/inner, +1: right)."""
    def theta(x):
        return np.arctan(L * np.tan(x) / (L + sign * C * np.tan(x)))
    h = 1e-6
    return (theta(theta_st + h) - theta(theta_st - h)) / (2 * h)


def test_steady_assist_ratio_is_the_boost_curve(run_scenario):
    r = run_scenario(STEP)
    s = lambda name: r.signal(name).values[-1]      # noqa: E731
    t_tb = s("epas.T_tb")
    assert t_tb == pytest.approx(T_D, rel=1e-3)
    assert s("epas.T_assist") == pytest.approx(G_A * (t_tb - T_DB), rel=1e-3)
    motor = N * K_T * s("epas.motor.l_a.p") / L_A
    assert (t_tb + motor) / t_tb == pytest.approx(1 + G_A * (1 - T_DB / t_tb), rel=1e-3)
    assert (t_tb + motor) / t_tb == pytest.approx(5.0, rel=2e-3)
    # virtual work: the pinion torque against the reflected aligning moments
    theta_st = s("epas.theta_st")
    aligning = (_ackermann_slope(theta_st, -1) * T_P * s("wheel_fl.F_y")
                + _ackermann_slope(theta_st, +1) * T_P * s("wheel_fr.F_y")) / I_SW
    assert t_tb + motor == pytest.approx(aligning, rel=1e-3)
    # the wheels follow the linkage's Ackermann geometry, and the car turns left
    assert np.tan(s("epas.theta_l")) == pytest.approx(L * np.tan(theta_st) / (L - C * np.tan(theta_st)), rel=1e-6)
    assert s("yaw_rate") > 0.1
    assert abs(r.energy_balance["relative_residual"]) < 1e-6
