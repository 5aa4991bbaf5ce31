"""ABS braking in a turn on the bicycle vehicle model (models/braking/bicycle_abs.yaml,
§5.2-§5.4 of the chapter, Eqs. 6.76-6.81 and 6.75, Fig. 6.68), against formulas, closed
forms and balances written here.

Scenarios: bicycle_abs_turn.yaml (hysteresis ABS on the front wheel from t = 17 s) and
bicycle_locked_turn.yaml (the same with σ_low = σ_high = 2: full torque, the wheel locks).
Both accelerate from rest to 50 km/h, steer 0.1 rad at 12 s (0.5 s ramp) and stop;
output every 1 ms, so every ECU sample instant is a grid point.

The intended path is the circle of the steady turn before braking: centre and radius
fitted (least squares) to the trajectory between 15 s and 17 s (fit residual < 1e-4 m).
The lateral deviation of a run is its largest |distance to the centre − R| after 17 s.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import fsolve

MODELS = Path(__file__).resolve().parents[2] / "models"
ABS = "braking/bicycle_abs_turn.yaml"
LOCKED = "braking/bicycle_locked_turn.yaml"
MODEL = "braking/bicycle_abs.yaml"
T_BRAKE, T_SAMPLE, DELTA = 17.0, 1e-3, 0.1
V_SCALE = 14.0          # m/s: the largest speed of the runs (tolerances on velocities)


@pytest.fixture(scope="module")
def abs_run(run_scenario):
    return run_scenario(ABS)


@pytest.fixture(scope="module")
def locked_run(run_scenario):
    return run_scenario(LOCKED)


class Car:
    """Parameters read from the results (so the test follows the model file) and the tyre
    law of the model written again here with numpy."""

    def __init__(self, r):
        p = {k: v for k, (v, _) in r.parameters.items()}
        self.__dict__.update(p)
        self.L = self.a + self.b
        self.Fzf = self.m_v * self.g * self.b / self.L
        self.Fzr = self.m_v * self.g * self.a / self.L
        self.Byf = 2 * self.C_alpha / (self.C_y * self.mu_peak * self.Fzf)
        self.Byr = 2 * self.C_alpha / (self.C_y * self.mu_peak * self.Fzr)
        self.Jf = self.Jr = 2 * self.J_w

    def burckhardt(self, s, v=0.0):
        return (self.C1 * (1 - np.exp(-self.C2 * s)) - self.C3 * s) * np.exp(-self.C4 * s * v)

    def magic(self, x, B):
        bx = B * x
        return self.mu_peak * np.sin(self.C_y * np.arctan(bx - self.E_y * (bx - np.arctan(bx))))

    def tyre(self, vt, vn, w, Fz, B):
        """(F_x, F_y) of one axle: resultant slip, Burckhardt along, magic formula across,
        force opposite the sliding velocity."""
        dv = vt - self.r_w * w
        vs = np.sqrt(dv ** 2 + vn ** 2 + self.vs_eps ** 2)
        s = vs / np.maximum(vt, self.v_eps)
        return -Fz * self.burckhardt(s, vt) * dv / vs, -Fz * self.magic(s, B) * vn / vs


def sig(r, name):
    return r.signal(name).values


def circle_fit(r):
    t, X, Y = r.time, sig(r, "X"), sig(r, "Y")
    m = (t >= 15.0) & (t <= T_BRAKE)
    A = np.column_stack([2 * X[m], 2 * Y[m], np.ones(m.sum())])
    c = np.linalg.lstsq(A, X[m] ** 2 + Y[m] ** 2, rcond=None)[0]
    xc, yc = c[0], c[1]
    R = math.sqrt(c[2] + xc ** 2 + yc ** 2)
    return xc, yc, R, np.abs(np.hypot(X[m] - xc, Y[m] - yc) - R).max()


def stop_index(r) -> int:
    return int(np.argmax(sig(r, "stopped") > 0.5))


def test_parameters_and_derived_values(abs_run):
    """The model's numbers against hand calculation: the Burckhardt peak that serves as the
    magic-formula D, the axle loads and the magic-formula stiffness factors."""
    car = Car(abs_run)
    s_star = math.log(car.C1 * car.C2 / car.C3) / car.C2
    assert s_star == pytest.approx(0.1700, abs=1e-4)
    assert car.mu_peak == pytest.approx(float(car.burckhardt(s_star)), abs=1e-4)
    assert car.Fzf == pytest.approx(9097.46, abs=0.01) and car.Fzr == pytest.approx(6333.67, abs=0.01)
    assert car.Byf == pytest.approx(11.563, abs=1e-3) and car.Byr == pytest.approx(16.609, abs=1e-3)
    # B C D F_z is the axle's cornering stiffness; the full brake torque locks the front wheel
    assert car.Byf * car.C_y * car.mu_peak * car.Fzf == pytest.approx(2 * car.C_alpha, rel=1e-12)
    assert car.tau_max > car.mu_peak * car.Fzf * car.r_w == pytest.approx(3193.2, abs=0.1)


@pytest.mark.parametrize("which", ["abs", "locked"])
def test_equations_of_motion_along_the_run(abs_run, locked_run, which):
    """The recorded tyre velocities are Eqs. 6.76-6.78 of the recorded body velocities and
    steering angle; the recorded tyre forces are the tyre law written above; the momentum
    rates of the three body inertias are Eqs. 6.79-6.80 and the yaw balance, and those of
    the wheels the torque balances. All identities of the same numbers: tolerance 1e-9 of
    the scale (rounding only)."""
    r = abs_run if which == "abs" else locked_run
    car = Car(r)
    u, v, w = sig(r, "body_x.f"), sig(r, "body_y.f"), sig(r, "body_yaw.f")
    d = sig(r, "delta")
    wf, wr = sig(r, "wheel_f.f"), sig(r, "wheel_r.f")
    vtf = (v + car.a * w) * np.sin(d) + u * np.cos(d)                   # Eq. 6.77
    vnf = (v + car.a * w) * np.cos(d) - u * np.sin(d)                   # Eq. 6.76
    np.testing.assert_allclose(sig(r, "tyre_f.t.f"), vtf, rtol=0, atol=1e-9 * V_SCALE)
    np.testing.assert_allclose(sig(r, "tyre_f.n.f"), vnf, rtol=0, atol=1e-9 * V_SCALE)
    np.testing.assert_allclose(sig(r, "tyre_r.t.f"), u, rtol=0, atol=1e-9 * V_SCALE)   # Eq. 6.78
    np.testing.assert_allclose(sig(r, "tyre_r.n.f"), v - car.b * w, rtol=0, atol=1e-9 * V_SCALE)
    Fxf, Fyf = car.tyre(vtf, vnf, wf, car.Fzf, car.Byf)
    Fxr, Fyr = car.tyre(u, v - car.b * w, wr, car.Fzr, car.Byr)
    scale = car.mu_peak * car.Fzf
    for name, val in (("Fx_f", Fxf), ("Fy_f", Fyf), ("Fx_r", Fxr), ("Fy_r", Fyr)):
        np.testing.assert_allclose(sig(r, name), val, rtol=0, atol=1e-9 * scale, err_msg=name)
    drag = car.c_aero * u * np.abs(u)
    m = car.m_v
    x_rate = m * w * v + Fxf * np.cos(d) - Fyf * np.sin(d) + Fxr - drag     # Eq. 6.79
    y_rate = -m * w * u + Fxf * np.sin(d) + Fyf * np.cos(d) + Fyr          # Eq. 6.80
    yaw_rate = car.a * (Fxf * np.sin(d) + Fyf * np.cos(d)) - car.b * Fyr
    np.testing.assert_allclose(sig(r, "body_x.e"), x_rate, rtol=0, atol=1e-9 * scale)
    np.testing.assert_allclose(sig(r, "body_y.e"), y_rate, rtol=0, atol=1e-9 * scale)
    np.testing.assert_allclose(sig(r, "body_yaw.e"), yaw_rate, rtol=0, atol=1e-9 * scale * car.L)
    tau = sig(r, "tau_b")
    np.testing.assert_allclose(sig(r, "wheel_f.e"), -car.r_w * Fxf - tau * wf / np.sqrt(wf ** 2 + car.w_eps ** 2),
                               rtol=0, atol=1e-9 * scale)
    np.testing.assert_allclose(sig(r, "wheel_r.e"), sig(r, "engine.e") - car.r_w * Fxr, rtol=0, atol=1e-9 * scale)
    # the engine is disengaged from the first ECU sample (t = 17 s) on
    t = r.time
    assert np.all(sig(r, "engine.e")[t >= T_BRAKE] == 0.0) and sig(r, "engine.e")[t < T_BRAKE].min() >= 0.0


@pytest.mark.parametrize("which", ["abs", "locked"])
def test_inertial_position_is_eq_6_81_integrated(abs_run, locked_run, which):
    """ψ = ∫θ̇, Ẋ = ẋ cos ψ − ẏ sin ψ, Ẏ = ẋ sin ψ + ẏ cos ψ integrated here by the
    cumulative trapezoidal rule on the 1 ms grid from the recorded body velocities, against
    the model's X, Y, ψ (the integrals of its flow detectors).

    Tolerance 1e-3 m (1e-4 rad for ψ): the trapezoid's own error is T·h²/12·max|d²Ẋ/dt²| ≈
    20 s · 1e-6 s² / 12 · 3 m/s³ = 5e-6 m, and the solvers' relative tolerances (1e-7 for
    the ABS run, 1e-6 for the locked run) on positions up to 170 m allow 2e-4 m. Measured:
    1.9e-5 m (ABS) and 6.1e-5 m (locked), 2.5e-6 rad."""
    r = abs_run if which == "abs" else locked_run
    t = r.time
    u, v, w = sig(r, "body_x.f"), sig(r, "body_y.f"), sig(r, "body_yaw.f")

    def cumtrapz(y):
        return np.concatenate([[0.0], np.cumsum(0.5 * (y[1:] + y[:-1]) * np.diff(t))])

    psi = cumtrapz(w)
    X = cumtrapz(u * np.cos(psi) - v * np.sin(psi))
    Y = cumtrapz(u * np.sin(psi) + v * np.cos(psi))
    assert np.abs(psi - sig(r, "psi")).max() < 1e-4
    assert np.abs(X - sig(r, "X")).max() < 1e-3
    assert np.abs(Y - sig(r, "Y")).max() < 1e-3
    # the detectors read exactly the rotated body velocity (same numbers: rounding only)
    psi_m = sig(r, "psi")
    c, s = np.cos(psi_m), np.sin(psi_m)
    np.testing.assert_allclose(sig(r, "vel_X.f"), u * c - v * s, rtol=0, atol=1e-12 * V_SCALE)
    np.testing.assert_allclose(sig(r, "vel_Y.f"), u * s + v * c, rtol=0, atol=1e-12 * V_SCALE)
    # the trajectory is continuous across the stop event and the vehicle stays where it stopped
    i = stop_index(r)
    assert np.all(sig(r, "X")[i:] == sig(r, "X_stop")[-1]) and np.all(sig(r, "Y")[i:] == sig(r, "Y_stop")[-1])


def test_steady_turn_before_braking(abs_run):
    """At t = 17 s (4.5 s after the steering ramp) the vehicle is in a steady turn at 50 km/h.

    1. The steady state solved here (scipy fsolve) from the force and moment balances of
       Eqs. 6.79-6.80, the yaw balance and the wheel balances with the tyre law above, at
       ẋ = v_set (the PI controller's integral action), δ = 0.1: lateral velocity, yaw rate,
       and wheel speeds agree with the run to 1e-4 relative (measured 2.4e-5: the speed loop
       is still 1.3e-4 m/s from its set point), the drive torque once the loop's residual
       acceleration r_w m_v ẍ (0.095 N·m) is added, to 0.01 N·m.
    2. The linear single-track closed form r = u δ/(L + K u²), K = (m/L)(b/C_f − a/C_r) with
       the axle cornering stiffnesses C_f = C_r = 2 C_α (Rajamani ch. 3 values): 0.4599 rad/s
       against 0.4525 measured (−1.6 %). Tolerance 3 %: at a_y = 6.3 m/s² both axles use 55 %
       of their peak side force, where the magic formula needs 13 % more slip angle than the
       linear tyre for the same force (both axles alike, so the understeer term K u² grows by
       that factor); the rear traction slip adds a little.
    3. The fitted circle is the path of the centre of mass: R = V/θ̇ with V = √(ẋ² + ẏ²)."""
    r, car = abs_run, Car(abs_run)
    t = r.time
    i = int(np.searchsorted(t, T_BRAKE - 1e-3))                  # last grid point before braking
    u, d = car.v_set, DELTA
    assert sig(r, "delta")[i] == DELTA

    def balances(z):
        v, w, wf, wr = z
        vtf = u * np.cos(d) + (v + car.a * w) * np.sin(d)
        vnf = -u * np.sin(d) + (v + car.a * w) * np.cos(d)
        Fxf, Fyf = car.tyre(vtf, vnf, wf, car.Fzf, car.Byf)
        Fxr, Fyr = car.tyre(u, v - car.b * w, wr, car.Fzr, car.Byr)
        mg = car.m_v * car.g
        return [Fxf / car.Fzf,                                           # free-rolling front wheel
                (car.m_v * w * v + Fxf * np.cos(d) - Fyf * np.sin(d) + Fxr - car.c_aero * u * u) / mg,
                (-car.m_v * w * u + Fxf * np.sin(d) + Fyf * np.cos(d) + Fyr) / mg,
                (car.a * (Fxf * np.sin(d) + Fyf * np.cos(d)) - car.b * Fyr) / (mg * car.L)]

    z = fsolve(balances, [0.3, 0.45, u / car.r_w, 1.003 * u / car.r_w], xtol=1e-13)
    assert np.abs(balances(z)).max() < 1e-12
    v, w, wf, wr = z
    torque = car.r_w * car.tyre(u, v - car.b * w, wr, car.Fzr, car.Byr)[0]   # rear wheel balance
    measured = [sig(r, n)[i] for n in ("body_y.f", "body_yaw.f", "wheel_f.f", "wheel_r.f")]
    np.testing.assert_allclose(measured, [v, w, wf, wr], rtol=1e-4)
    # the drive torque still carries the speed loop's residual acceleration: T − T_ss ≈ r_w m_v ẍ
    # (0.093 N·m of 131.4, against r_w·body_x.e = 0.095 N·m)
    assert abs(sig(r, "engine.e")[i] - torque - car.r_w * sig(r, "body_x.e")[i]) < 0.01
    assert w == pytest.approx(0.45253, abs=1e-5) and torque == pytest.approx(131.4, abs=0.1)
    assert abs(sig(r, "body_x.f")[i] - car.v_set) < 1e-3
    # 2. linear closed form
    K = car.m_v / car.L * (car.b / (2 * car.C_alpha) - car.a / (2 * car.C_alpha))
    r_lin = u * d / (car.L + K * u ** 2)
    assert K == pytest.approx(1.7608e-3, rel=1e-4) and r_lin == pytest.approx(0.45995, abs=1e-5)
    assert abs(sig(r, "body_yaw.f")[i] / r_lin - 1) < 0.03
    # 3. the circle
    xc, yc, R, resid = circle_fit(r)
    assert resid < 1e-4
    V = math.hypot(sig(r, "body_x.f")[i], sig(r, "body_y.f")[i])
    assert R == pytest.approx(V / sig(r, "body_yaw.f")[i], rel=1e-4)
    assert R == pytest.approx(30.70, abs=0.01)


def test_linearised_lateral_dynamics_is_the_textbook_bicycle_model(abs_run):
    """`bgc linearize` (bgc.api.linearize) at straight running at 50 km/h (the state of the
    run at t = 11.9 s, δ = 0): the block of the lateral and yaw momenta, converted to
    (ẏ, θ̇), and the steering column of B, against the linear single-track model written
    from Eqs. 6.79-6.80 with linear tyres F_y = −C α (C = 2 C_α per axle):

        A = [[−(C_f + C_r)/(m u),   −u − (a C_f − b C_r)/(m u)],
             [−(a C_f − b C_r)/(J u), −(a² C_f + b² C_r)/(J u)]],   B = [C_f/m, a C_f/J].

    At straight running the block decouples exactly from the longitudinal states. Tolerance
    1e-3 relative: the rear tyre runs at a traction slip of 4e-4, where the magic formula's
    side-force slope differs from B C D by (B σ)² ≈ 5e-5. Measured 9e-5 (A), 4e-7 (B)."""
    from bgc.api import linearize
    r, car = abs_run, Car(abs_run)
    t = r.time
    j = int(np.searchsorted(t, 11.9))
    states = ("body_x.p", "body_y.p", "body_yaw.p", "wheel_f.p", "wheel_r.p", "speed_ctrl.i")
    at = [f"{n}={float(sig(r, n)[j])!r}" for n in states] + ["delta=0.0"]
    lm = linearize(MODELS / MODEL, at=at, inputs=["delta"])
    iy, ir = lm.states.index("body_y.p"), lm.states.index("body_yaw.p")
    mech = [lm.states.index(n) for n in ("body_x.p", "wheel_f.p", "wheel_r.p")]
    assert np.all(lm.A[np.ix_([iy, ir], mech)] == 0.0) and np.all(lm.A[np.ix_(mech, [iy, ir])] == 0.0)
    S = np.diag([car.m_v, car.J_v])
    A = np.linalg.inv(S) @ lm.A[np.ix_([iy, ir], [iy, ir])] @ S
    B = np.linalg.inv(S) @ lm.B[[iy, ir], 0]
    u = sig(r, "body_x.p")[j] / car.m_v
    Cf = Cr = 2 * car.C_alpha
    m, J, a, b = car.m_v, car.J_v, car.a, car.b
    A_book = np.array([[-(Cf + Cr) / (m * u), -u - (a * Cf - b * Cr) / (m * u)],
                       [-(a * Cf - b * Cr) / (J * u), -(a * a * Cf + b * b * Cr) / (J * u)]])
    np.testing.assert_allclose(A, A_book, rtol=1e-3)
    np.testing.assert_allclose(B, [Cf / m, a * Cf / J], rtol=1e-3)
    ev, ev_book = np.sort_complex(np.linalg.eigvals(A)), np.sort_complex(np.linalg.eigvals(A_book))
    np.testing.assert_allclose(ev, ev_book, rtol=1e-3)
    assert ev_book[0] == pytest.approx(-14.754 - 4.467j, abs=2e-3)     # well damped (ζ = 0.96)


def test_abs_keeps_the_turn_the_locked_wheel_runs_off(abs_run, locked_run):
    """§5.4, Fig. 6.68a. Intended path: the circle of the steady turn (centre and radius from
    15-17 s, R = 30.70 m). Measured largest deviation after 17 s: ABS 1.271 m (outwards, at
    the stopping point), locked front wheel 5.773 m. The ABS vehicle does not stay in a 2.5 m
    lane centred on the arc (±1.25 m): it leaves it by 2 cm (the chapter's Fig. 6.68a shows it
    in its lane; see the scenario header). What is asserted independently of bgc's own figures
    is the comparison: the locked wheel strays more than four times as far.

    With the locked wheel the front tyre keeps only ≈ μ_y(1) F_z tan α of side force: the
    yaw rate falls from 0.45 to below 0.04 rad/s within 0.4 s and the vehicle slides on,
    turning by 0.139 rad more; with ABS it turns by 0.329 rad more and stops 0.98 s earlier,
    after 14.92 m instead of 21.82 m of path."""
    xc, yc, R, _ = circle_fit(abs_run)
    out = {}
    for name, r in (("abs", abs_run), ("locked", locked_run)):
        t = r.time
        after = t >= T_BRAKE
        dev = np.hypot(sig(r, "X") - xc, sig(r, "Y") - yc) - R
        out[name] = np.abs(dev[after]).max()
        # both runs are the same up to the braking instant (to the solvers' tolerance: the two
        # scenarios use different integrators, see their headers)
        assert circle_fit(r)[2] == pytest.approx(R, abs=1e-3)
    assert out["locked"] > 4 * out["abs"]
    # regression values: measured in bgc's own run and pinned so that a change shows; they
    # validate nothing. 1.271 m is outside the ±1.25 m of a 2.5 m lane centred on the arc.
    assert out["abs"] == pytest.approx(1.271, abs=0.005) and out["locked"] == pytest.approx(5.773, abs=0.005)
    assert out["abs"] > 1.25
    # steering is lost with the locked wheel, kept with ABS
    dpsi = {n: sig(r, "psi")[-1] - sig(r, "psi")[int(np.searchsorted(r.time, T_BRAKE))]
            for n, r in (("abs", abs_run), ("locked", locked_run))}
    assert dpsi["abs"] == pytest.approx(0.3286, abs=0.002) and dpsi["locked"] == pytest.approx(0.1392, abs=0.002)
    tl = locked_run.time
    assert np.abs(sig(locked_run, "body_yaw.f")[(tl > 17.4)]).max() < 0.04
    # stops: time and path length from the braking instant
    stops = {}
    for n, r in (("abs", abs_run), ("locked", locked_run)):
        i0, i1 = int(np.searchsorted(r.time, T_BRAKE)), stop_index(r)
        path = np.sum(np.hypot(np.diff(sig(r, "X")[i0:i1 + 1]), np.diff(sig(r, "Y")[i0:i1 + 1])))
        stops[n] = (sig(r, "t_stop")[-1] - T_BRAKE, path)
    # regression values: measured in bgc's own run and pinned so that a change shows; they validate nothing (the independent checks are the other assertions)
    assert stops["abs"][0] == pytest.approx(2.152, abs=0.005) and stops["abs"][1] == pytest.approx(14.92, abs=0.05)
    assert stops["locked"][0] == pytest.approx(3.131, abs=0.005)
    assert stops["locked"][1] == pytest.approx(21.82, abs=0.05)


def test_abs_slip_stays_near_the_band(abs_run, locked_run):
    """Front-wheel slip under ABS from its first entry into [σ_low, σ_high] until v_t = 1 m/s.

    Between samples the command is constant, so after the slip crosses a threshold it runs
    on for at most one period T = 1 ms. With σ = 1 − r ω/v_t,
    dσ/dt = (−r ω̇ + (1 − σ) v̇_t)/v_t, and v̇_t < 0 throughout (checked):
    * above σ_high (torque τ_max): dσ/dt ≤ r τ_max/(J_f v_t) (the tyre torque only helps),
      so σ ≤ σ_high + T r τ_max/(J_f v_t);
    * below σ_low (torque 0): |F_x| ≤ μ_peak F_zf, so
      σ ≥ σ_low − T (r² μ_peak F_zf/J_f + max|v̇_t|)/v_t.
    Margins at 13.8 m/s: 0.036 above, 0.029 below; they grow as 1/v_t. Measured: the
    excursions use 24 % (above) and 97 % (below) of them; above 10 m/s the slip stays in
    [0.1746, 0.2601] and 71 % of the samples are inside the band. The 1e-4 allows for the
    solver's error on σ. The locked reference really locks: slip > 0.99 after 17.1 s."""
    r, car = abs_run, Car(abs_run)
    t, s, vt = r.time, sig(r, "slip_f"), sig(r, "tyre_f.t.f")
    i17, ist = int(np.searchsorted(t, T_BRAKE)), stop_index(r)
    first = i17 + int(np.argmax(s[i17:] >= car.sigma_low))
    assert 0.01 < t[first] - T_BRAKE < 0.03                          # full torque first: measured 19 ms
    idx = np.arange(len(t))
    keep = (idx >= first) & (idx < ist) & (vt >= 1.0)
    vdot = np.gradient(vt, t)
    assert vdot[keep].max() < 0.0
    a_max = np.abs(vdot[keep]).max()
    m_hi = T_SAMPLE * car.r_w * car.tau_max / (car.Jf * vt[keep])
    m_lo = T_SAMPLE * (car.r_w ** 2 * car.mu_peak * car.Fzf / car.Jf + a_max) / vt[keep]
    assert m_hi[0] == pytest.approx(0.0363, abs=5e-4) and m_lo[0] == pytest.approx(0.0295, abs=5e-4)
    sk = s[keep]
    assert np.all(sk <= car.sigma_high + m_hi + 1e-4), (sk - car.sigma_high - m_hi).max()
    assert np.all(sk >= car.sigma_low - m_lo - 1e-4), (car.sigma_low - m_lo - sk).max()
    above = np.diff((sk > car.sigma_high).astype(int)) == 1
    below = np.diff((sk < car.sigma_low).astype(int)) == 1
    assert above.sum() > 100 and below.sum() > 100                     # measured 307 cycles
    fast = keep & (vt > 10.0)
    assert 0.17 < s[fast].min() and s[fast].max() < 0.265
    inside = (s[fast] >= car.sigma_low) & (s[fast] <= car.sigma_high)
    assert 0.6 < inside.mean() < 0.8                                   # measured 0.71
    # the command changes only at sample instants and is 0 or τ_max (Eq. 6.75)
    tau = sig(r, "tau_b")
    j = np.flatnonzero(np.diff(tau)) + 1
    np.testing.assert_allclose(t[j] / T_SAMPLE, np.round(t[j] / T_SAMPLE), rtol=0, atol=1e-6)
    assert set(np.unique(tau)) == {0.0, car.tau_max} and np.all(tau[t < T_BRAKE] == 0.0)
    # locked reference
    tl, sl = locked_run.time, sig(locked_run, "slip_f")
    vl = sig(locked_run, "tyre_f.t.f")
    sel = (tl > 17.1) & (np.arange(len(tl)) < stop_index(locked_run)) & (vl > car.v_eps)
    assert sl[sel].min() > 0.99
    assert np.all(sig(locked_run, "tau_b")[tl >= T_BRAKE] == car.tau_max)


@pytest.mark.parametrize("which", ["abs", "locked"])
def test_energy_during_braking(abs_run, locked_run, which):
    """From the braking instant to the stop the engine supplies nothing, so the kinetic
    energy lost, ½ m (ẋ² + ẏ²) + ½ J θ̇² + ½ J_f ω_f² + ½ J_r ω_r² (computed here from the
    recorded velocities), equals the energy dissipated by the two tyre R-fields, the brake
    and the drag.

    1. bgc's audit (integrated with the states): audit.stored equals the kinetic energy
       above (1e-12 relative) and audit.dissipated grows by the kinetic energy lost, to
       1e-5 of it (measured 1.3e-6 with LSODA at rtol 1e-7, 1.5e-10 with Radau: the audit
       states carry the solver's error like any state); supplied does not change.
    2. Independently, the trapezoidal integral of the recorded powers on the 1 ms grid
       closes the same balance to 2e-4 (measured 9.7e-5 with ABS, 3.7e-6 locked). With ABS
       the front-wheel slip settles after each switch with the time constant
       J_f v/(r² C_x F_zf) (C_x = C1 C2 − C3), 1 ms at 10 m/s and 0.1 ms at 1 m/s, as short as
       the grid step: on a 0.2 ms grid the same sum closes to 5e-6. With ABS the brake takes
       121.7 kJ and the front tyre 34.7 kJ; with the locked wheel the front tyre takes
       147.6 kJ and the brake 8.6 kJ (of 157.25 kJ)."""
    r = abs_run if which == "abs" else locked_run
    car = Car(r)
    t = r.time
    i0, i1 = int(np.searchsorted(t, T_BRAKE)), stop_index(r) - 1      # last point before the stop event
    u, v, w = sig(r, "body_x.f"), sig(r, "body_y.f"), sig(r, "body_yaw.f")
    wf, wr = sig(r, "wheel_f.f"), sig(r, "wheel_r.f")
    ke = (0.5 * car.m_v * (u ** 2 + v ** 2) + 0.5 * car.J_v * w ** 2
          + 0.5 * car.Jf * wf ** 2 + 0.5 * car.Jr * wr ** 2)
    np.testing.assert_allclose(sig(r, "audit.stored"), ke, rtol=1e-12, atol=1e-9)
    lost = ke[i0] - ke[i0:i1 + 1]
    assert ke[i0] == pytest.approx(157.25e3, rel=1e-3)
    dis = sig(r, "audit.dissipated")
    np.testing.assert_allclose(dis[i0:i1 + 1] - dis[i0], lost, rtol=0, atol=1e-5 * ke[i0])
    sup = sig(r, "audit.supplied")
    # the engine supplies nothing after braking: the supplied integral stays put, to the solver's
    # tolerance (1e-9 of the kinetic energy, 0.16 mJ: the implicit solver's Newton iterations,
    # with a Jacobian kept from before braking, move it by ~1e-6 J)
    np.testing.assert_allclose(sup[i0:], sup[i0], rtol=0, atol=1e-9 * ke[i0])
    parts = {n: sig(r, "power." + n) for n in ("tyre_f", "tyre_r", "brake", "drag")}
    assert all(p.min() > -1e-6 for p in parts.values())               # tyres, brake and drag only dissipate
    tau = sig(r, "tau_b")
    h = wf ** 2 / np.sqrt(wf ** 2 + car.w_eps ** 2)
    np.testing.assert_allclose(parts["brake"], tau * h, rtol=1e-12, atol=1e-6)
    dt = np.diff(t[i0:i1 + 1])
    work = {n: np.concatenate([[0.0], np.cumsum(0.5 * (p[i0:i1] + p[i0 + 1:i1 + 1]) * dt)])
            for n, p in parts.items()}
    # the brake command switches at sample instants, which are grid points holding the value
    # after the switch: on each grid interval the command is the one at its left end
    work["brake"] = np.concatenate([[0.0], np.cumsum(tau[i0:i1] * 0.5 * (h[i0:i1] + h[i0 + 1:i1 + 1]) * dt)])
    total = sum(work.values())
    assert np.abs(total - lost).max() < 2e-4 * ke[i0]
    W = {n: w_[-1] for n, w_ in work.items()}
    if which == "abs":
        assert W["brake"] == pytest.approx(121.7e3, rel=0.01) and W["tyre_f"] == pytest.approx(34.7e3, rel=0.01)
    else:
        assert W["brake"] == pytest.approx(8.6e3, rel=0.01) and W["tyre_f"] == pytest.approx(147.6e3, rel=0.01)
