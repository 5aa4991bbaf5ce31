"""The library 6-DOF body (models/lib/rigid_body_6dof.yaml, §1.3) against the
Newton–Euler equations and conservation laws written here, not read from the model.

Body axes x forward, y left, z up at the centre of mass, principal axes; linear
momentum p = m v and angular momentum h = J ω in body axes. Torque-free:

    dp/dt = −ω × p,   dh/dt = −ω × h          (Eqs. 6.5–6.10 with no force)

so that the kinetic energy Σ p²/2m + Σ h_i²/2J_i, |p| and |h| are constant, and a
spin about the axis of intermediate inertia is unstable (perturbations grow like
exp(λt), λ = ω √((Jy − Jx)(Jz − Jy)/(Jx Jz))) while spins about the other two axes
are stable. Cardan angles z-y-x: v_inertial = Rz(ψ) Ry(θ) Rx(φ) v_body.
"""
from __future__ import annotations

import numpy as np
import pytest

M, JX, JY, JZ = 1500.0, 450.0, 2000.0, 2200.0   # the free body's values, checked below
A_, B_, C_, H_, G = 1.2, 1.4, 0.7, 0.45, 9.81
J = np.array([JX, JY, JZ])


def cross(a, b):
    return np.cross(a, b)


def rotation(phi, theta, psi):
    cf, sf, ct, st, cp, sp = np.cos(phi), np.sin(phi), np.cos(theta), np.sin(theta), np.cos(psi), np.sin(psi)
    rz = np.array([[cp, -sp, 0], [sp, cp, 0], [0, 0, 1]])
    ry = np.array([[ct, 0, st], [0, 1, 0], [-st, 0, ct]])
    rx = np.array([[1, 0, 0], [0, cf, -sf], [0, sf, cf]])
    return rz @ ry @ rx


def hand_rhs(x: dict, g: float = 0.0, cda: float = 0.0, rho: float = 1.2) -> dict:
    """Newton–Euler and Cardan kinematics of the body, by name: gravity −m g along Z and
    drag −½ ρ CdA v|v| on each of X and Y act in inertial axes and reach the body as Rᵀ F."""
    p = np.array([x[f"body.P.{c}.p"] for c in "xyz"])
    h = np.array([x[f"body.H.{c}.p"] for c in "xyz"])
    w = h / J
    phi, theta, psi = x["body.phi.x"], x["body.theta.x"], x["body.psi.x"]
    R = rotation(phi, theta, psi)
    v_in = R @ (p / M)
    f_in = np.array([0.0, 0.0, -M * g]) - 0.5 * rho * cda * v_in * np.abs(v_in) * np.array([1, 1, 0])
    dp, dh = -cross(w, p) + R.T @ f_in, -cross(w, h)
    dphi = w[0] + (np.sin(phi) * w[1] + np.cos(phi) * w[2]) * np.tan(theta)
    dtheta = np.cos(phi) * w[1] - np.sin(phi) * w[2]
    dpsi = (np.sin(phi) * w[1] + np.cos(phi) * w[2]) / np.cos(theta)
    vel = rotation(phi, theta, psi) @ (p / M)
    out = {f"body.P.{c}.p": dp[k] for k, c in enumerate("xyz")}
    out |= {f"body.H.{c}.p": dh[k] for k, c in enumerate("xyz")}
    out |= {"body.phi.x": dphi, "body.theta.x": dtheta, "body.psi.x": dpsi}
    out |= {f"body.pos_{c}.x": vel[k] for k, c in enumerate("xyz")}
    return out


@pytest.mark.parametrize("loads", [False, True], ids=["torque-free", "gravity-and-drag"])
def test_generated_rhs_is_newton_euler(generated, loads):
    """rhs of the generated body = the hand Newton–Euler equations at random states, torque-free
    and with the library's gravity and drag switched back on (parameters g and CdA).

    Tolerance 1e-12 relative to the largest rate: both sides are the same products
    and sums of a dozen floating-point numbers, so they differ by rounding only. A
    wrong sign in either gyrator ring, a wrong corner of the Cardan matrix or a
    transposed rotation is an O(1) difference.
    """
    mod = generated("vehicle/free_rigid_body.yaml")
    params = dict(zip(mod.PARAMETERS, mod.PARAMETER_DEFAULTS))
    assert (params["body.m"], params["body.Jx"], params["body.Jy"], params["body.Jz"]) == (M, JX, JY, JZ)
    g, cda = (9.81, 0.65) if loads else (0.0, 0.0)  # the library's gravity and drag, switched back on
    params |= {"body.g": g, "body.CdA": cda}
    pvec = [params[k] for k in mod.PARAMETERS]
    rng = np.random.default_rng(7)
    for _ in range(10):
        x = dict(zip(mod.STATES, rng.normal(size=len(mod.STATES))))
        x["body.theta.x"] = rng.uniform(-1.2, 1.2)   # clear of the gimbal guard (cos θ > 0.36)
        for c, Jc in zip("xyz", J):
            x[f"body.H.{c}.p"] *= Jc
            x[f"body.P.{c}.p"] *= M * 10
        got = dict(zip(mod.STATES, mod.rhs(0.0, [x[s] for s in mod.STATES], list(mod.DISCRETE_INITIAL), pvec)))
        want = hand_rhs(x, g, cda, params["body.rho"])
        assert set(got) == set(want)
        scale = max(abs(v) for v in want.values())
        for k in want:
            assert got[k] == pytest.approx(want[k], rel=1e-12, abs=1e-12 * scale), k


CORNERS = {"fl": (A_, C_, -H_), "fr": (A_, -C_, -H_), "rl": (-B_, C_, -H_), "rr": (-B_, -C_, -H_)}


def test_corner_velocities_and_forces_are_eq_6_11(generated):
    """The body on four corners with fixed wheel centres, by hand: each corner moves at
    v_i = v + ω × r_i (Eq. 6.11), its spring extends at dq_i/dt = v_i, it pushes on the body
    with −(K q_i + D v_i) (diagonal K, D), and that force acts at r_i:

        dp/dt = −ω × p + Rᵀ F_gravity − Σ F_i,   dh/dt = −ω × h − Σ r_i × F_i.

    Random states (springs stretched in all three axes, the body moving and turning)
    exercise every entry of the corner matrices, the h terms included. Tolerance as for the
    free body (1e-12 of the largest rate: rounding only)."""
    mod = generated("vehicle/body_on_corners.yaml")
    params = dict(zip(mod.PARAMETERS, mod.PARAMETER_DEFAULTS))
    k_pen, d_pen, d_z = params["susp_fl.k_pen"], params["susp_fl.d_pen"], params["susp_fl.d_z"]
    k_z = {"fl": params["k_front"], "fr": params["k_front"], "rl": params["k_rear"], "rr": params["k_rear"]}
    rng = np.random.default_rng(11)
    for _ in range(5):
        x = dict(zip(mod.STATES, rng.normal(size=len(mod.STATES)) * 0.01))
        x |= {f"body.P.{c}.p": M * rng.normal() for c in "xyz"} | {f"body.H.{c}.p": Jc * rng.normal()
                                                                    for c, Jc in zip("xyz", J)}
        x["body.theta.x"] = rng.uniform(-0.5, 0.5)
        want = hand_rhs(x, G, params["body.CdA"], params["body.rho"])
        p = np.array([x[f"body.P.{c}.p"] for c in "xyz"])
        w = np.array([x[f"body.H.{c}.p"] for c in "xyz"]) / J
        dp = np.array([want[f"body.P.{c}.p"] for c in "xyz"])
        dh = np.array([want[f"body.H.{c}.p"] for c in "xyz"])
        for corner, r in CORNERS.items():
            r = np.array(r)
            v_i = p / M + cross(w, r)
            q = np.array([x[f"susp_{corner}.K.{c}.q"] for c in "xyz"])
            F = np.array([k_pen, k_pen, k_z[corner]]) * q + np.array([d_pen, d_pen, d_z]) * v_i
            dp, dh = dp - F, dh - cross(r, F)
            want |= {f"susp_{corner}.K.{c}.q": v_i[k] for k, c in enumerate("xyz")}
        want |= {f"body.P.{c}.p": dp[k] for k, c in enumerate("xyz")}
        want |= {f"body.H.{c}.p": dh[k] for k, c in enumerate("xyz")}
        got = dict(zip(mod.STATES, mod.rhs(0.0, [x[s] for s in mod.STATES], list(mod.DISCRETE_INITIAL),
                                           mod.PARAMETER_DEFAULTS)))
        assert set(got) == set(want)
        scale = max(abs(v) for v in want.values())
        for k in want:
            assert got[k] == pytest.approx(want[k], rel=1e-12, abs=1e-12 * scale), k


def _run(run_scenario, axis):
    r = run_scenario(f"vehicle/free_rigid_body_spin_{axis}.yaml")
    p = np.array([r.signal(f"body.P.{c}.p").values for c in "xyz"])
    h = np.array([r.signal(f"body.H.{c}.p").values for c in "xyz"])
    return r, p, h


@pytest.mark.parametrize("axis", ["x", "y", "z"])
def test_energy_and_momentum_are_conserved(run_scenario, axis):
    """Kinetic energy, |h| and |p| (body axes) stay at their initial values to 1e-7 relative.

    The scenarios run DOP853 at rtol = atol = 1e-10 over 20 s (about 3 turns, and the
    full flip for the y spin): the local errors, of order 1e-10 per step over ~1000
    steps, accumulate to at most ~1e-8 of a drift; 1e-7 leaves a margin of ten while
    any energy a wrong ring put in or took out (a term of order ω·p per second) would
    show at order 1.
    """
    r, p, h = _run(run_scenario, axis)
    energy = (p ** 2).sum(0) / (2 * M) + (h ** 2 / (2 * J[:, None])).sum(0)
    for name, q in (("energy", energy), ("|h|", np.sqrt((h ** 2).sum(0))), ("|p|", np.sqrt((p ** 2).sum(0)))):
        assert np.ptp(q) / abs(q[0]) < 1e-7, (axis, name, np.ptp(q) / abs(q[0]))


@pytest.mark.parametrize("axis", ["x", "y", "z"])
def test_inertial_velocity_is_constant(run_scenario, axis):
    """R(φ, θ, ψ)·v_body from the recorded angles stays at its initial value (no force acts).

    Tolerance 1e-6 m/s on a 2.1 m/s speed: the angles are integrated to rtol 1e-10,
    so the rotated velocity inherits errors of order 1e-9; a wrong Cardan rate (an
    angle that does not track the body) rotates it by O(1) over a turn.
    """
    r, p, _ = _run(run_scenario, axis)
    phi, theta, psi = (r.signal(f"body.{a}.x").values for a in ("phi", "theta", "psi"))
    v = np.array([rotation(phi[k], theta[k], psi[k]) @ (p[:, k] / M) for k in range(len(phi))])
    assert np.abs(v - v[0]).max() < 1e-6


def test_spin_about_the_intermediate_axis_is_unstable(run_scenario):
    """Spin about y (Jx < Jy < Jz): the 1 mrad/s perturbation grows and the body flips.

    Linearised, ω_x and ω_z grow like exp(λt), λ = 0.56 rad/s; within 20 s the
    perturbation must exceed 100 times its start (it reaches the order of the spin
    itself) and ω_y must change sign (the flip).
    """
    lam = np.sqrt((JY - JX) * (JZ - JY) / (JX * JZ))
    assert lam == pytest.approx(0.5596, abs=1e-3)
    _, _, h = _run(run_scenario, "y")
    w = h / J[:, None]
    assert np.abs(w[0]).max() > 100 * 1e-3
    assert w[1].min() < 0 < w[1][0]


@pytest.mark.parametrize("axis", ["x", "z"])
def test_spin_about_the_extreme_axes_is_stable(run_scenario, axis):
    """Spins about x (least inertia) and z (largest): the perturbation stays bounded.

    Linearised, the transverse rates oscillate with amplitudes of the order of their
    initial 1e-3 rad/s (the ratio between the two is √(J-ratio terms) < 3 here); bounded by
    1e-2 rad/s, ten times the start, while the unstable axis reaches ~0.7 rad/s.
    """
    _, _, h = _run(run_scenario, axis)
    w = h / J[:, None]
    k = "xyz".index(axis)
    others = [i for i in range(3) if i != k]
    assert np.abs(w[others]).max() < 1e-2
    assert w[k].min() > 0.99


def test_body_on_four_corners_settles_to_the_static_corner_loads(run_scenario):
    """Released with unloaded springs, the body settles to m g b/(2L) front, m g a/(2L) rear.

    The rear springs are softer in the ratio a/b (the model says so), so that the body
    sinks without pitching and the corner forces are vertical: the lever rule holds
    exactly. Tolerance 1e-6 relative after 10 s: the slowest mode (damping ratio ~0.4
    at ~1.3 Hz) has decayed by e^-30 by then, and the solver's rtol is 1e-9.
    """
    r = run_scenario("vehicle/body_on_corners_settle.yaml")
    L = A_ + B_
    expected = {"fl": M * G * B_ / (2 * L), "fr": M * G * B_ / (2 * L),
                "rl": M * G * A_ / (2 * L), "rr": M * G * A_ / (2 * L)}
    total = 0.0
    for corner, want in expected.items():
        fz = r.signal(f"susp_{corner}.F_z").values
        assert fz[-1] == pytest.approx(want, rel=1e-6), corner
        total += fz[-1]
        for c in "xy":  # no horizontal constraint force at rest on level ground
            assert abs(r.signal(f"susp_{corner}.F_{c}").values[-1]) < 1e-6 * M * G
    assert total == pytest.approx(M * G, rel=1e-9)
    assert abs(r.signal("body.theta").values[-1]) < 1e-9
    assert abs(r.signal("body.phi").values[-1]) < 1e-9


def test_gimbal_guard_fires_where_cos_theta_reaches_its_floor(tmp_path):
    """Spin about y from level: the pitch angle grows at 1 rad/s, and the event
    body.gimbal_guard fires at θ = acos(eps_gimbal) = 1.5608 rad, t = 1.5608 s; the run
    goes on (guarded rates) instead of failing on 1/cos θ.

    Tolerance 1e-3 s: the 1 mrad/s transverse rates change θ̇ = cos φ·ω_y − sin φ·ω_z by
    at most ~1e-3 relative over the 1.6 s, and the event is located to the solver's
    tolerance (rtol 1e-10).
    """
    from pathlib import Path

    from bgc.results import read_results
    from bgc.simulate import simulate
    model = Path(__file__).resolve().parents[2] / "models" / "vehicle" / "free_rigid_body.yaml"
    scenario = tmp_path / "gimbal.yaml"
    scenario.write_text(f"""\
bgc: 1
scenario: gimbal
model: {model}
initial: {{body.H.x.p: "body.Jx*0.001", body.H.y.p: "body.Jy*1.0", body.H.z.p: "body.Jz*0.001"}}
time: {{end: 3.0, dt: 0.01}}
solver: {{method: DOP853, rtol: 1.0e-10, atol: 1.0e-10}}
record: [states]
""", encoding="utf-8")
    _, path = simulate(scenario, output=tmp_path / "gimbal.h5")
    r = read_results(path)
    assert list(r.events["name"]) == ["body.gimbal_guard"]
    assert r.events["time"][0] == pytest.approx(np.arccos(0.01), abs=1e-3)
    assert r.time[-1] == pytest.approx(3.0)
