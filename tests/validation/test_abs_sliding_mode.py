"""Sliding-mode ABS on the braking quarter car (models/braking/smc_abs_quarter_car.yaml, §5.5 of
the chapter, Eqs. 6.82-6.87), against the chapter's equations derived again here (sympy), an
independent numpy/scipy solution of the same closed loop, the closed-form speed of a stop at
constant friction, and the hysteresis ABS of abs_quarter_car.yaml on the same stop.

Scenario smc_abs_quarter_car_stop.yaml: 20 m/s on dry asphalt (the chapter's comparison case),
full torque until the slip reaches 0.15, then Eq. 6.87 with sgn(S) replaced by sat(S/φ),
φ = 0.01, η = 3 1/s. The reference for the wheel-speed pulsation is abs_quarter_car_stop_20.yaml
(Eq. 6.75 sampled at 1 ms, σ in [0.2, 0.25], same car, same start).

Closed loop. With the controller's friction law exact, wherever v ≥ v_eps,
    dS/dt = −η·sat(S/φ)                                               (Eqs. 6.84, 6.86, 6.87)
so S moves at the rate η towards the boundary layer and decays in it with the time constant
φ/η = 3.3 ms; on the surface (S = 0) μ = μ(σ_des) is constant and the vehicle speed is the
closed form of m dv/dt = −(μN + c v²):
    v(t) = a·tan(atan(v_on/a) − (t − t_on)·√(μN c)/m),   a = √(μN/c).
With a friction estimate μ̂ = k·μ the loop gains d = (μ̂ − μ)·N·[(1 − σ)/m + r²/J]/v and S settles
at φ·d/η while d < η (the sliding condition), and leaves the layer where d > η.

Measured (python -m pytest tests/validation/test_abs_sliding_mode.py, figures in the asserts):
SMC stop 1.7362 s, 17.449 m (takeover at 26.4 ms); hysteresis ABS on the same stop 1.7624 s,
17.580 m. Wheel pulsation: RMS of the wheel's angular acceleration about its mean over the
controlled phase 0.087 rad/s² (SMC) against 502 rad/s² (bang-bang, cycling at 101 Hz on
average); RMS of ω above 5 Hz after removing a quadratic trend 0.00095 rad/s against 0.74 rad/s.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp, trapezoid

from bgc.results import read_results
from bgc.simulate import simulate

MODELS = Path(__file__).resolve().parents[2] / "models"
SMC = "braking/smc_abs_quarter_car_stop.yaml"
BANG = "braking/abs_quarter_car_stop_20.yaml"
V0 = 20.0
TAU_CAPACITY = 1500.0      # the full brake torque of abs_quarter_car.yaml (tau_max)


@pytest.fixture(scope="module")
def smc_stop(run_scenario):
    return run_scenario(SMC)


@pytest.fixture(scope="module")
def bang_stop(run_scenario):
    return run_scenario(BANG)


def _run(tmp_path_factory, name, overrides, t_end=None):
    out = tmp_path_factory.mktemp(name) / f"{name}.h5"
    _, path = simulate(MODELS / SMC, overrides=overrides, t_end=t_end, output=out)
    return read_results(path)


@pytest.fixture(scope="module")
def reach_below(tmp_path_factory, bgc_cache):
    """The controller takes over at σ = 0.05: it reaches σ_des = 0.15 from below."""
    return _run(tmp_path_factory, "reach_below", {"sigma_on": 0.05}, t_end=0.12)


@pytest.fixture(scope="module")
def reach_above(tmp_path_factory, bgc_cache):
    """The controller takes over at σ = 0.3 (beyond the friction peak): it comes back down."""
    return _run(tmp_path_factory, "reach_above", {"sigma_on": 0.3}, t_end=0.16)


@pytest.fixture(scope="module")
def mismatch(tmp_path_factory, bgc_cache):
    """The controller overestimates the friction by 10 % (μ̂ = 1.1 μ)."""
    return _run(tmp_path_factory, "mismatch", {"mu_hat_scale": 1.1})


class Car:
    """The model's parameters (read from the results, so that the test follows the file)."""

    def __init__(self, r):
        p = {k: v for k, (v, _) in r.parameters.items()}
        self.__dict__.update(p)
        self.m = p["m_w"] + p["m_c"] / 4
        self.N = self.m * p["g"]

    def mu(self, s):
        s = np.asarray(s, dtype=float)
        a = np.abs(s)
        return np.sign(s) * (self.C1 * (1 - np.exp(-self.C2 * a)) - self.C3 * a)

    def slip(self, v, w):
        return (v - self.r_w * w) / np.maximum(v, self.v_eps)

    def eq_6_87(self, v, w, mu_scale=1.0):
        """Eq. 6.87 as printed, with sgn(S) → sat(S/φ)."""
        s = self.slip(v, w)
        mu = mu_scale * self.mu(s)
        q = (self.J_w / self.r_w) * ((mu * self.N + self.c_aero * v ** 2) * (1 - s) / self.m
                                     + mu * self.N * self.r_w ** 2 / self.J_w)
        k_g = self.eta * self.J_w / self.r_w
        return q - k_g * v * np.clip((s - self.sigma_des) / self.phi, -1.0, 1.0)

    def speed_on_surface(self, t, t_on, v_on):
        """Closed form of m dv/dt = −(μN + c v²) at μ = μ(σ_des)."""
        mu_n = float(self.mu(self.sigma_des)) * self.N
        a = math.sqrt(mu_n / self.c_aero)
        return a * np.tan(math.atan(v_on / a) - (t - t_on) * math.sqrt(mu_n * self.c_aero) / self.m)


def controlled(r, v_min=1.0):
    """Grid points after the takeover, before the stop, with v ≥ v_min."""
    t, v = r.time, r.signal("body.f").values
    return (t > r.signal("t_on").values[-1]) & (r.signal("stopped").values < 0.5) & (v >= v_min)


def test_chapter_equations_6_83_to_6_87_are_consistent():
    """Differentiate Eq. 6.72 along Eqs. 6.73-6.74 with sympy: Eq. 6.83 and 6.84 follow, and the
    torque of Eq. 6.87 with k_g = η J/r gives dS/dt = −η sgn(S) (Eq. 6.86) exactly. Found
    consistent: no sign error in the chapter's Eqs. 6.83-6.87 (its slips of the text are noted in
    the model file)."""
    t = sp.symbols("t")
    m, J, r, c, F, tau, eta, sgn = sp.symbols("m_e J_wy r_w C_aero F_x tau_b eta sgn", positive=True)
    x = sp.Function("x")(t)            # ẋ = v
    th = sp.Function("theta")(t)       # θ̇ = ω
    v, w = x.diff(t), th.diff(t)
    sigma = (v - r * w) / v                                           # Eq. 6.72, braking
    dsigma = sigma.diff(t)
    eq_6_83 = r * (w * v.diff(t) - th.diff(t, 2) * v) / v ** 2
    assert sp.simplify(dsigma - eq_6_83) == 0
    motion = {x.diff(t, 2): (-F - c * v ** 2) / m, th.diff(t, 2): (F * r - tau) / J}   # Eqs. 6.73-6.74
    ds = dsigma.subs(motion)
    s_ = sp.symbols("sigma")
    eq_6_84 = (-(1 / v) * ((F + c * v ** 2) * (1 - s_) / m + F * r ** 2 / J) + r * tau / (v * J)).subs(s_, sigma)
    assert sp.simplify(ds - eq_6_84) == 0
    k_g = eta * J / r
    eq_6_87 = (J / r) * ((F + c * v ** 2) * (1 - sigma) / m + F * r ** 2 / J) - k_g * v * sgn
    assert sp.simplify(ds.subs(tau, eq_6_87) + eta * sgn) == 0          # Eq. 6.86


def test_the_model_applies_eq_6_87(smc_stop):
    """Before the takeover the brake applies tau_init; afterwards the recorded command equals Eq.
    6.87 evaluated here from the recorded v and ω (1e-9 relative: the same formula, rounding only),
    and stays a torque the brake can apply (0 < τ ≤ 1500 N·m: the law is not clamped)."""
    r, car = smc_stop, Car(smc_stop)
    t, v, w = r.time, r.signal("body.f").values, r.signal("wheel.f").values
    tau = r.signal("tau_b").values
    t_on = r.signal("t_on").values[-1]
    assert 0.02 < t_on < 0.03                                          # measured 26.4 ms
    before, after = t < t_on, controlled(r, v_min=0.0)
    assert np.all(tau[before] == car.tau_init)
    np.testing.assert_allclose(tau[after], car.eq_6_87(v[after], w[after]), rtol=1e-9)
    assert tau[after].min() > 1140 and tau[after].max() < 1210         # measured 1154.8, 1208.1
    assert tau.max() <= TAU_CAPACITY
    # the brake applies it (regularised Coulomb friction)
    np.testing.assert_allclose(r.signal("brake.e").values, tau * w / np.sqrt(w ** 2 + car.w_eps ** 2),
                               rtol=1e-12, atol=1e-9)


def test_slip_is_held_at_0_15(smc_stop):
    """After the takeover |σ − 0.15| ≤ 0.01 (the requirement) down to v_eps, where Eq. 6.72 stops
    being the slip the law was derived for; measured 3.9e-5 (and 5.6e-6 above 1 m/s: solver error
    only, the exact loop keeps S = 0). Taking over at S = 0, there is nothing to settle."""
    r = smc_stop
    s = r.signal("slip").values
    keep = controlled(r, v_min=r.parameters["v_eps"][0])
    assert keep.sum() > 1600
    assert np.abs(s[keep] - 0.15).max() < 0.01
    assert np.abs(s[keep] - 0.15).max() < 1e-4
    assert np.abs(s[controlled(r, v_min=1.0)] - 0.15).max() < 2e-5


def test_against_an_independent_solution(smc_stop):
    """The same quarter car and controller written here with numpy and solved with scipy's
    solve_ivp (Radau, rtol 1e-10): phase 1 at tau_init until the slip reaches sigma_on (terminal
    event), phase 2 with Eq. 6.87 until v = v_stop. Measured differences: v 8e-9 m/s, ω 1.4e-7 rad/s,
    x 7e-9 m, takeover and stop times 5e-11 s. Tolerances 1e-6 of the initial values (v, ω) and
    1e-6 m: both solutions are accurate to ~1e-8 relative on a loop that is contractive on the
    surface; a factor or sign wrong in Eq. 6.87 moves the slip off 0.15 and v by > 1e-3 in 0.1 s."""
    r, car = smc_stop, Car(smc_stop)

    def rhs(t, y, on):
        v, w, _ = y
        F = float(car.mu(car.slip(v, w))) * car.N
        tau = float(car.eq_6_87(v, w)) if on else car.tau_init
        return [(-F - car.c_aero * v * abs(v)) / car.m,
                (car.r_w * F - tau * w / math.sqrt(w * w + car.w_eps ** 2)) / car.J_w, v]

    def takeover(t, y, on):
        return float(car.slip(y[0], y[1])) - car.sigma_on
    takeover.terminal, takeover.direction = True, 1

    def stop(t, y, on):
        return y[0] - car.v_stop
    stop.terminal, stop.direction = True, -1

    y0 = [V0, V0 / car.r_w, 0.0]
    kw = dict(method="Radau", rtol=1e-10, atol=1e-12, dense_output=True)
    a = solve_ivp(rhs, (0, 1), y0, args=(False,), events=takeover, **kw)
    t_on = a.t_events[0][0]
    b = solve_ivp(rhs, (t_on, 3), a.y_events[0][0], args=(True,), events=stop, **kw)
    t_stop, x_stop = b.t_events[0][0], b.y_events[0][0][2]
    assert r.signal("t_on").values[-1] == pytest.approx(t_on, abs=1e-8)
    assert r.signal("t_stop").values[-1] == pytest.approx(t_stop, abs=1e-8)
    assert r.signal("x_stop").values[-1] == pytest.approx(x_stop, abs=1e-6)
    t = r.time
    p1, p2 = t < t_on, (t >= t_on) & (t < t_stop)
    ref = np.zeros((3, len(t)))
    ref[:, p1], ref[:, p2] = a.sol(t[p1]), b.sol(t[p2])
    k = t < t_stop
    for i, (name, scale) in enumerate([("body.f", V0), ("wheel.f", V0 / car.r_w), ("body.q", 1.0)]):
        np.testing.assert_allclose(r.signal(name).values[k], ref[i, k], rtol=0, atol=1e-6 * scale)


def test_vehicle_speed_falls_almost_linearly(smc_stop):
    """On the surface the speed is the closed form v(t) = a·tan(atan(v_on/a) − (t − t_on)√(μNc)/m):
    matched to 1e-5 m/s down to 1 m/s (measured 1.3e-6: the slip's solver error of ~5e-6 moves μ by
    ~2e-6, integrated over 1.7 s). It is nearly a straight line (the drag adds
    1 % to the deceleration at 20 m/s): over [0.1 s, v = 2 m/s] the least-squares line has
    R² = 0.9999986 and a largest deviation of 0.0147 m/s, the same as the closed form's own
    (to 1e-4 m/s). Stopping time and distance from the closed form (constant μ down to v_stop)
    agree to 1 ms and 1 mm: measured 1.7362 s, 17.449 m against 1.7357 s, 17.4493 m; the last
    0.5 m/s, where the slip is regularised and the law no longer holds it at 0.15, is the
    difference (0.5 ms, 0.1 mm)."""
    r, car = smc_stop, Car(smc_stop)
    t, v = r.time, r.signal("body.f").values
    t_on = r.signal("t_on").values[-1]
    i_on = int(np.searchsorted(t, t_on))
    v_on = float(np.interp(t_on, t[i_on - 1:i_on + 1], v[i_on - 1:i_on + 1]))
    keep = controlled(r, v_min=1.0)
    exact = car.speed_on_surface(t[keep], t_on, v_on)
    np.testing.assert_allclose(v[keep], exact, rtol=0, atol=1e-5)
    win = (t >= 0.1) & (v >= 2.0) & controlled(r)
    line = np.polyfit(t[win], v[win], 1)
    dev = v[win] - np.polyval(line, t[win])
    r2 = 1 - np.sum(dev ** 2) / np.sum((v[win] - v[win].mean()) ** 2)
    assert r2 > 0.99999 and np.abs(dev).max() < 0.02
    ex = car.speed_on_surface(t[win], t_on, v_on)
    dev_ex = ex - np.polyval(np.polyfit(t[win], ex, 1), t[win])
    assert np.abs(dev).max() == pytest.approx(np.abs(dev_ex).max(), abs=1e-4)
    assert line[0] == pytest.approx(-11.49, abs=0.01)                 # m/s²: μ(0.15) g = 11.45 plus drag
    # stopping time and distance at constant μ(σ_des), from (t_on, v_on, x_on) to v_stop
    mu_n = float(car.mu(car.sigma_des)) * car.N
    a = math.sqrt(mu_n / car.c_aero)
    t_cf = t_on + car.m / math.sqrt(mu_n * car.c_aero) * (math.atan(v_on / a) - math.atan(car.v_stop / a))
    x_on = float(np.interp(t_on, t, r.signal("body.q").values))
    x_cf = x_on + car.m / (2 * car.c_aero) * math.log((mu_n + car.c_aero * v_on ** 2)
                                                     / (mu_n + car.c_aero * car.v_stop ** 2))
    t_stop, x_stop = r.signal("t_stop").values[-1], r.signal("x_stop").values[-1]
    # regression values: measured in bgc's own run and pinned so that a change shows; they validate nothing (the independent checks are the other assertions)
    assert t_stop == pytest.approx(1.7362, abs=5e-4) and x_stop == pytest.approx(17.449, abs=5e-3)
    assert t_stop == pytest.approx(t_cf, abs=1e-3) and x_stop == pytest.approx(x_cf, abs=1e-3)


def pulsation(r):
    """Two measures of the wheel-speed pulsation over the controlled phase [0.1 s, v = 2 m/s]:

    * rms_acc: RMS of the wheel's angular acceleration about its mean, dω/dt = wheel.e/J_w (the
      net torque on the wheel, recorded exactly: no numerical differentiation);
    * rms_hf: RMS of ω above 5 Hz after removing a least-squares quadratic trend (Parseval on the
      FFT of the residual). The trend of a braking wheel is slow (the whole window is ~1.5 s);
      ABS pulsation is a cycle of the slip between its thresholds, here ~100 Hz;
    * the mean rate of brake applications (rising steps of the command) in the window, 1/s.
    """
    t, v = r.time, r.signal("body.f").values
    J = r.parameters["J_w"][0]
    win = (t >= 0.1) & (v >= 2.0) & (r.signal("stopped").values < 0.5)
    acc = r.signal("wheel.e").values[win] / J
    rms_acc = float(np.sqrt(np.mean((acc - acc.mean()) ** 2)))
    tw, w = t[win], r.signal("wheel.f").values[win]
    res = w - np.polyval(np.polyfit(tw - tw[0], w, 2), tw - tw[0])
    n, dt = len(res), tw[1] - tw[0]
    power = np.abs(np.fft.rfft(res)) ** 2
    f = np.fft.rfftfreq(n, dt)
    weight = np.where((f == 0) | ((n % 2 == 0) & (np.arange(len(f)) == len(f) - 1)), 1.0, 2.0)
    assert np.sum(weight * power) / n ** 2 == pytest.approx(np.mean(res ** 2), rel=1e-9)   # Parseval
    hf = f > 5.0
    rms_hf = float(np.sqrt(np.sum(weight[hf] * power[hf]) / n ** 2))
    applies = np.flatnonzero(np.diff(r.signal("tau_b").values[win]) > 1.0)
    rate = (len(applies) - 1) / (tw[applies[-1]] - tw[applies[0]]) if len(applies) > 1 else 0.0
    return rms_acc, rms_hf, rate


def test_no_wheel_speed_pulsation_unlike_the_hysteresis_abs(smc_stop, bang_stop):
    """Measured: RMS of dω/dt 0.087 rad/s² (SMC: only the slow drift of the deceleration) against
    502 rad/s² (bang-bang: the wheel swings between r·F_x − τ_max and r·F_x, applying the brake
    on average every 9.9 ms over the window: 101 Hz, the 1 ms ECU cycling between the thresholds); RMS of ω above 5 Hz
    0.00095 rad/s (leakage of the trend residual) against 0.74 rad/s. Bounds with a margin of
    5-10 on each measured value; the ratio is 5800 and 780."""
    acc_smc, hf_smc, rate_smc = pulsation(smc_stop)
    acc_bang, hf_bang, rate_bang = pulsation(bang_stop)
    assert acc_smc < 0.5 and acc_bang > 300
    assert hf_smc < 0.005 and hf_bang > 0.5
    assert acc_bang / acc_smc > 1000 and hf_bang / hf_smc > 100
    assert rate_smc == 0.0 and 90 < rate_bang < 110
    # the bang-bang run is the hysteresis ABS on the same stop: slip in its band, stop comparable
    t_b, x_b = bang_stop.signal("t_stop").values[-1], bang_stop.signal("x_stop").values[-1]
    t_s, x_s = smc_stop.signal("t_stop").values[-1], smc_stop.signal("x_stop").values[-1]
    # regression values: measured in bgc's own run and pinned so that a change shows; they validate nothing (the independent checks are the other assertions)
    assert t_b == pytest.approx(1.7624, abs=5e-4) and x_b == pytest.approx(17.580, abs=5e-3)
    assert x_s < x_b < 1.01 * x_s          # holding 0.15 (μ 1.167) beats cycling in [0.2, 0.25]


@pytest.mark.parametrize("which", ["below", "above"])
def test_reaching_phase_closed_form(reach_below, reach_above, which):
    """Taking over away from the surface (σ_on = 0.05 or 0.3), the slip follows dS/dt = −η·sat(S/φ)
    exactly: S = S0 ∓ η(t − t_on) until |S| = φ at t_r = t_on + (|S0| − φ)/η, then S = ±φ·e^{−η(t−t_r)/φ}.
    Measured deviation 1.2e-8; tolerance 1e-6 (the solver's rtol is 1e-8 on states ~10⁴, and the slip
    amplifies state errors by ~1/v). The torque stays a brake torque (0 < τ ≤ 1500 N·m)."""
    r = reach_below if which == "below" else reach_above
    car = Car(r)
    t, S = r.time, r.signal("S").values
    t_on = r.signal("t_on").values[-1]
    s0 = car.sigma_on - car.sigma_des
    sign = math.copysign(1.0, s0)
    t_r = t_on + (abs(s0) - car.phi) / car.eta
    assert t[-1] > t_r + 10 * car.phi / car.eta                        # the run covers both parts
    after = t > t_on
    exact = np.where(t < t_r, s0 - sign * car.eta * (t - t_on),
                     sign * car.phi * np.exp(-car.eta * (t - t_r) / car.phi))
    np.testing.assert_allclose(S[after], exact[after], rtol=0, atol=1e-6)
    tau = r.signal("tau_b").values[after]
    assert tau.min() > 0 and tau.max() <= TAU_CAPACITY
    np.testing.assert_allclose(tau, car.eq_6_87(r.signal("body.f").values[after],
                                                r.signal("wheel.f").values[after]), rtol=1e-9)


def test_sliding_condition_with_a_wrong_friction_estimate(mismatch):
    """μ̂ = 1.1 μ: the equivalent control overshoots, dS/dt = d − η·sat(S/φ) with
    d = 0.1·μ·N·[(1 − σ)/m + r²/J]/v = 30.2/v 1/s. While d < η (v above ~10 m/s) S settles at φ·d/η
    inside the layer: measured within 0.34 % of that (quasi-static: d changes slowly compared with
    the 3.3 ms of the layer), tolerance 3 % + 1e-5. Where d exceeds η the sliding condition of
    Eq. 6.85 fails: the slip leaves the ±0.01 band, first at v = 10.03 m/s, just below the
    predicted 10.06 m/s (and then runs away towards locking: a fixed mismatch in μ costs
    d ∝ 1/v while the switching term of Eq. 6.87 gives a constant η)."""
    r, car = mismatch, Car(mismatch)
    t, v = r.time, r.signal("body.f").values
    s, S = r.signal("slip").values, r.signal("S").values
    d = 0.1 * car.mu(s) * car.N * ((1 - s) / car.m + car.r_w ** 2 / car.J_w) / v.clip(min=1e-9)
    on = controlled(r)
    settled = on & (t > r.signal("t_on").values[-1] + 20 * car.phi / car.eta) & (d < 0.9 * car.eta)
    assert settled.sum() > 500
    np.testing.assert_allclose(S[settled], car.phi * d[settled] / car.eta, rtol=0.03, atol=1e-5)
    v_crit = v[on][np.argmax(d[on] > car.eta)]
    assert v_crit == pytest.approx(10.1, abs=0.2)
    out = on & (np.abs(S) > car.phi)
    v_out = v[np.argmax(out)]
    assert 0.9 * v_crit < v_out < v_crit


@pytest.mark.parametrize("which", ["smc", "bang"])
def test_energy_balance_closes(smc_stop, bang_stop, which):
    """E0 = ½ m V0² + ½ J ω0² = 70666.7 J goes into the brake, the tyre slip and the drag. bgc's
    audit: residual < 1e-6·E0 up to the stop (measured 1.6e-9 SMC, 3.0e-9 bang-bang, relative),
    then the stop event removes the last ½ m v_stop² + ½ J ω² ≤ 1.70 J. By quadrature of the
    recorded powers the brake takes 85 % (bang-bang 79 %) and the tyre slip 14 % (21 %)."""
    r = smc_stop if which == "smc" else bang_stop
    car = Car(r)
    e0 = 0.5 * car.m * V0 ** 2 + 0.5 * car.J_w * (V0 / car.r_w) ** 2
    assert e0 == pytest.approx(70666.67, abs=0.01)
    stored, residual = r.signal("audit.stored").values, r.signal("audit.residual").values
    assert stored[0] == pytest.approx(e0, rel=1e-12)
    i = int(np.argmax(r.signal("stopped").values > 0.5))
    assert np.abs(residual[:i]).max() < 1e-6 * e0
    lo = 0.5 * car.m * car.v_stop ** 2
    assert np.abs(residual).max() < 1e-6 * e0  # the stop's reset is its own term, audit.reset
    removed = -r.signal("audit.reset").values[-1]
    assert lo - 1e-6 * e0 <= removed <= lo + 0.5 * car.J_w * (car.v_stop / car.r_w) ** 2 + 1e-6 * e0
    t = r.time
    w_brake = trapezoid(r.signal("power.brake").values[:i], t[:i])
    w_tyre = -trapezoid(r.signal("power.tyre_body").values[:i] + r.signal("power.tyre_wheel").values[:i], t[:i])
    assert w_brake + w_tyre < e0
    if which == "smc":
        assert w_brake == pytest.approx(0.853 * e0, rel=0.01) and w_tyre == pytest.approx(0.142 * e0, rel=0.01)
    else:
        assert w_brake == pytest.approx(0.789 * e0, rel=0.01) and w_tyre == pytest.approx(0.206 * e0, rel=0.01)
