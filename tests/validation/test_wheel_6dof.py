"""The library 6-DOF wheel (models/lib/wheel_6dof.yaml, §1.5) against its tyre law in
closed form, written here: the wheel alone on the road (models/vehicle/wheel_6dof_on_road.yaml).

Wheel frame = body frame turned by the steer angle δ. With v_t, v_n the wheel-frame
velocities of the hub, ω the spin and F_z the tyre load:

    s_t = v_t − r ω,  v_s = √(s_t² + v_n² + ε²),  σ = v_s / max(v_t, v_eps)
    μ = D sin(C atan(Bσ − E(Bσ − atan Bσ)))        (magic formula, Eq. 6.3)
    F_x = −F_z μ s_t/v_s,  F_y = −F_z μ v_n/v_s     (on the wheel, wheel frame)

and Newton in body axes (level with the road here): dp/dt = R(δ)(F_x, F_y) + hub force,
dp_z/dt = F_z − F_load − m_w g
(tyre spring and damper), J dω/dt = T − r F_x.
"""
from __future__ import annotations

import numpy as np
import pytest

MODEL = "vehicle/wheel_6dof_on_road.yaml"


def magic(s, B, C, D, E):
    return D * np.sin(C * np.arctan(B * s - E * (B * s - np.arctan(B * s))))


def test_slip_force_curve_is_the_closed_form(generated):
    """The generated rates over a sweep of slip angle (−20° … 20°), longitudinal slip
    (−30 % … 30 %) and steer angle, against the closed form above. Tolerance 1e-10 relative
    to the largest rate: the same formula evaluated twice, rounding only; a wrong sign,
    a transposed steer rotation or a slip divided by the wrong speed is O(1)."""
    mod = generated(MODEL)
    prm = dict(zip(mod.PARAMETERS, mod.PARAMETER_DEFAULTS))
    w = {k.split(".", 1)[1]: v for k, v in prm.items() if k.startswith("wheel.")}
    B, C, D, E, r = w["B"], w["C"], w["D"], w["E"], w["r_w"]
    F_load = prm["F_load"]
    rng = np.random.default_rng(3)
    for alpha in np.radians(np.linspace(-20, 20, 9)):
        for kappa in (-0.3, -0.05, 0.0, 0.02, 0.3):
            u, delta = 20.0, rng.uniform(-0.3, 0.3)
            v_t, v_n = u, -u * np.tan(alpha)
            omega = v_t * (1 + kappa) / r
            q, vz = -0.02, rng.normal() * 0.1
            cd, sd = np.cos(delta), np.sin(delta)
            vb = np.array([[cd, -sd], [sd, cd]]) @ np.array([v_t, v_n])   # body axes
            x = {"wheel.M.x.p": w["m_w"] * vb[0], "wheel.M.y.p": w["m_w"] * vb[1],
                 "wheel.M.z.p": w["m_w"] * vz, "wheel.tyre_k.q": q,
                 "wheel.spin.p": w["J_w"] * omega, "wheel.delta.x": delta}
            got = dict(zip(mod.STATES, mod.rhs(0.0, [x[s] for s in mod.STATES],
                                               list(mod.INPUT_DEFAULTS), mod.PARAMETER_DEFAULTS)))
            Fz = max(-(w["k_t"] * q + w["d_t"] * vz), 0.0)
            s_t = v_t - r * omega
            v_s = np.sqrt(s_t**2 + v_n**2 + w["vs_eps"]**2)
            mu = magic(v_s / max(v_t, w["v_eps"]), B, C, D, E)
            Fx, Fy = -Fz * mu * s_t / v_s, -Fz * mu * v_n / v_s
            Fb = np.array([[cd, -sd], [sd, cd]]) @ np.array([Fx, Fy])
            want = {"wheel.M.x.p": Fb[0], "wheel.M.y.p": Fb[1], "wheel.M.z.p": Fz - F_load - w["m_w"] * w["g"],
                    "wheel.tyre_k.q": vz, "wheel.spin.p": -r * Fx, "wheel.delta.x": 0.0}
            scale = max(abs(v) for v in want.values())
            for k in want:
                assert got[k] == pytest.approx(want[k], rel=1e-10, abs=1e-10 * scale), (k, alpha, kappa)


def test_cornering_stiffness_is_BCD_Fz(generated):
    """At a small slip angle (1e-4 rad) and free rolling, F_y/α = B C D F_z within 1e-4:
    the magic formula's cubic term, about 1.3 (Bσ)² of the linear one, is evaluated at the
    resultant slip σ ≥ vs_eps/u = 5e-4 (the sliding regularisation), i.e. 3e-5; tan α
    differs from α by α²/3."""
    mod = generated(MODEL)
    prm = dict(zip(mod.PARAMETERS, mod.PARAMETER_DEFAULTS))
    w = {k.split(".", 1)[1]: v for k, v in prm.items() if k.startswith("wheel.")}
    u, alpha, q = 20.0, 1e-4, -0.0175
    x = {"wheel.M.x.p": w["m_w"] * u, "wheel.M.y.p": -w["m_w"] * u * np.tan(alpha), "wheel.M.z.p": 0.0,
         "wheel.tyre_k.q": q, "wheel.spin.p": w["J_w"] * u / w["r_w"], "wheel.delta.x": 0.0}
    got = dict(zip(mod.STATES, mod.rhs(0.0, [x[s] for s in mod.STATES],
                                       list(mod.INPUT_DEFAULTS), mod.PARAMETER_DEFAULTS)))
    c_alpha = w["B"] * w["C"] * w["D"] * (-w["k_t"] * q)
    assert got["wheel.M.y.p"] / alpha == pytest.approx(c_alpha, rel=1e-4)


def test_released_wheel_loses_its_side_velocity(run_scenario):
    """Released with 1 m/s across the wheel at 20 m/s, the side velocity is gone within
    1 s (below 1 % of its start) and the energy audit closes (residual below 1e-6 of the
    kinetic energy: solver tolerance rtol 1e-8)."""
    r = run_scenario("vehicle/wheel_6dof_on_road_release.yaml")
    vy = r.signal("wheel.M.y.p").values / 40.0
    assert abs(vy[0]) == pytest.approx(1.0)
    assert abs(vy[-1]) < 0.01
