"""Hysteresis ABS through the DC-motor brake actuator of Fig. 6.63a
(models/braking/abs_actuator_quarter_car.yaml, §5.1 and Eq. 6.75 of the chapter), against the
actuator's linear equations written here by hand, slip bounds derived from them, a locked-wheel
stop and energy balances.

Actuator equations (Kirchhoff and Newton, state z = (i, ω_m, δ, x): current, motor speed, cable
stretch, cam travel; n = r_l/N_g, K_x = K_re + K_pad/i_cam²):

    L_a di/dt   = u − R_s i − K_m ω_m
    J_m dω_m/dt = K_m i − n K_c δ
    dδ/dt       = n ω_m − ẋ
    R_lm ẋ      = K_c δ − K_x x                 (cable force in, return spring and pads out)

outputs F_c = K_c δ, clamp force F_p = K_pad x/i_cam, brake torque τ = n_faces μ_pad r_disc F_p.
For u = V from rest: z(t) = A⁻¹(e^{At} − I) B V (the model has five storage states: the return
spring and the pad both integrate the cam speed, ret.q = i_cam·pad.q).

Slip bounds. The impulse response g(t) = C e^{At} B from u to τ is positive (checked), so for any
command u(t) ∈ [0, V_max]: τ never exceeds τ_ss; T_s after a switch to 0 V it is at most
τ_ss − τ_step(s); after a switch to V_max it is at least τ_step(s) (τ_step: response to a V_max
step from rest). The ECU reacts within one period T = 1 ms. With σ = 1 − r ω/v,

    dσ/dt = r (τ − r F_x)/(J v) − (1 − σ)(F_x + c v²)/(m v).

* Above σ_high: dσ/dt ≤ r(τ − r μ_lo N)/(J v), μ_lo = μ(σ_high + m_hi) (μ falls beyond its peak),
  so m_hi = r/(J v)·∫ (τ_up(s) − r μ_lo N)⁺ ds with τ_up = τ_ss for s < T, τ_ss − τ_step(s − T)
  after: a fixed point, solved by iteration (m_hi ≤ 1 − σ_high: a braked wheel never reverses).
* Below σ_low: −dσ/dt ≤ r(r μ_max N − τ)/(J v) + (μ_max g + c v²/m)/v with τ ≥ τ_lo = 0 for
  s < T, τ_step(s − T) after; m_lo is the integral of that rate until it turns negative.

Both grow as 1/v: m_hi = 0.0186, m_lo = 0.143 at 100 km/h; 0.055, 0.40 at 10 m/s (m_hi reaches
its cap 0.75 below ~2.5 m/s).
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import trapezoid
from scipy.linalg import expm

from bgc.results import read_results
from bgc.simulate import simulate

MODELS = Path(__file__).resolve().parents[2] / "models"
STOP = "braking/abs_actuator_quarter_car_stop.yaml"
STEP = "braking/abs_actuator_quarter_car_step.yaml"
T_SAMPLE = 1e-3
V0 = 100 / 3.6


@pytest.fixture(scope="module")
def abs_stop(run_scenario):
    return run_scenario(STOP)


@pytest.fixture(scope="module")
def step(run_scenario):
    return run_scenario(STEP)


@pytest.fixture(scope="module")
def locked_stop(tmp_path_factory, bgc_cache):
    out = tmp_path_factory.mktemp("locked_actuator") / "locked.h5"
    _, path = simulate(MODELS / STOP, overrides={"sigma_low": 2.0, "sigma_high": 2.0}, t_end=4.0, output=out)
    return read_results(path)


class Brake:
    """Parameters from the results file, and the actuator's linear model written by hand."""

    def __init__(self, r):
        p = {k: v for k, (v, _) in r.parameters.items()}
        self.__dict__.update(p)
        self.m = p["m_w"] + p["m_c"] / 4
        self.N = self.m * p["g"]
        n = p["r_l"] / p["N_g"]
        kx = p["K_re"] + p["K_pad"] / p["i_cam"] ** 2
        self.n = n
        self.A = np.array([[-p["R_s"] / p["L_a"], -p["K_m"] / p["L_a"], 0, 0],
                           [p["K_m"] / p["J_m"], 0, -n * p["K_c"] / p["J_m"], 0],
                           [0, n, -p["K_c"] / p["R_lm"], kx / p["R_lm"]],
                           [0, 0, p["K_c"] / p["R_lm"], -kx / p["R_lm"]]])
        self.B = np.array([1 / p["L_a"], 0, 0, 0])
        self.k_tau = p["n_faces"] * p["mu_pad"] * p["r_disc"]
        self.C = {"i": np.array([1.0, 0, 0, 0]), "w": np.array([0, 1.0, 0, 0]),
                  "F_c": np.array([0, 0, p["K_c"], 0]), "F_p": np.array([0, 0, 0, p["K_pad"] / p["i_cam"]])}
        self.C["tau"] = self.k_tau * self.C["F_p"]

    def mu(self, s):
        return self.C1 * (1 - np.exp(-self.C2 * s)) - self.C3 * s

    def step_states(self, t):
        """z(t) for u = V_max from rest: A⁻¹(e^{At} − I) B V_max."""
        Ai = np.linalg.inv(self.A)
        return np.array([Ai @ (expm(self.A * tk) - np.eye(4)) @ self.B * self.V_max for tk in t])

    def modal(self, s, what):
        """Impulse and step responses of output `what` on a fine grid (eigen-decomposition)."""
        lam, V = np.linalg.eig(self.A)
        cv, vb = self.C[what] @ V, np.linalg.solve(V, self.B)
        e = np.exp(np.outer(s, lam))
        g = np.real((cv * vb)[None, :] * e).sum(axis=1)
        h = np.real(((cv * vb / lam)[None, :] * (e - 1)).sum(axis=1)) * self.V_max
        return g, h

    def steady(self, what):
        return float(-self.C[what] @ np.linalg.solve(self.A, self.B) * self.V_max)


def test_actuator_step_matches_closed_form(step):
    """12 V step from rest, wheel held: current, motor speed, cable force, clamp force and brake
    torque equal the closed form at every output time. Tolerance 1e-6 of each variable's peak:
    Radau at rtol 1e-9 on a linear system (measured 2e-10); a sign error at the gyrator, a wrong
    lever or cam ratio, or a missing return spring changes the response by > 0.5 %."""
    r, b = step, Brake(step)
    t = r.time
    assert np.all(r.signal("body.f").values == 0) and np.all(r.signal("wheel.f").values == 0)
    assert np.all(r.signal("u_v").values == b.V_max)                  # first sample at t = 0
    z = b.step_states(t)
    got = {"i": r.signal("l_a.f").values, "w": r.signal("rotor.f").values, "F_c": r.signal("cable.e").values,
           "F_p": r.signal("pad.e").values, "tau": r.signal("tau_b").values}
    for what, y in got.items():
        exact = z @ b.C[what]
        np.testing.assert_allclose(y, exact, rtol=0, atol=1e-6 * np.abs(exact).max(), err_msg=what)
    # the return spring and the pads follow the same cam travel
    np.testing.assert_allclose(r.signal("ret.q").values, b.i_cam * r.signal("pad.q").values, rtol=1e-9, atol=1e-15)
    # figures quoted in the model file: stall 40 A, 1540 N cable, 15.30 kN clamp, 1489 N·m
    assert b.steady("i") == pytest.approx(40.0, rel=1e-9)
    assert b.steady("F_c") == pytest.approx(1540.0, rel=1e-9)
    assert b.steady("F_p") == pytest.approx(15304.3, abs=0.1)
    assert b.steady("tau") == pytest.approx(1489.11, abs=0.01)
    lam = np.sort_complex(np.linalg.eigvals(b.A))
    np.testing.assert_allclose(lam, [-2505.8, -560.88 - 103.73j, -560.88 + 103.73j, -74.944], rtol=1e-4)
    tau = got["tau"]
    ts = b.steady("tau")
    rise = [t[np.argmax(tau >= f * ts)] for f in (0.1, 0.632, 0.9)]
    np.testing.assert_allclose(rise, [0.0047, 0.0174, 0.0348], atol=2e-4)     # the grid is 0.2 ms
    assert tau.max() <= ts * (1 + 1e-9)                                # no overshoot
    # energy: supplied = R_s and R_lm losses + stored (½Li² + ½Jω² + ½Kδ² + ...), bgc's audit
    bal = r.energy_balance
    assert bal["relative_residual"] < 1e-9, bal


def test_impulse_response_is_positive_so_forces_stay_physical(abs_stop):
    """g(t) = C e^{At} B ≥ 0 for the brake torque and the cable force (grid of 10 µs over 0.5 s; the
    slowest mode has decayed by e^{-37} at the end): any command between 0 and V_max keeps the
    cable taut (F_c ≥ 0) and the pads in contact (0 ≤ F_p ≤ F_p,ss), so the model's max(F_p, 0)
    never acts. Checked on the ABS stop: the extremes are 0 and the steady values, to 1e-6. (The
    current's impulse response is not positive, the back-emf makes it dip after a step; on the stop
    the current still never reverses: measured minimum 0, the springs back-drive the motor.)"""
    r, b = abs_stop, Brake(abs_stop)
    s = np.arange(0, 0.5, 1e-5)
    for what in ("tau", "F_c"):
        g, h = b.modal(s, what)
        assert g.min() >= -1e-9 * g.max(), what
        assert h[-1] == pytest.approx(b.steady(what), rel=1e-12)
    for name, what in (("pad.e", "F_p"), ("cable.e", "F_c")):
        y = r.signal(name).values
        assert y.min() >= -1e-6 * b.steady(what) and y.max() <= b.steady(what) * (1 + 1e-6), name
    assert r.signal("l_a.f").values.min() >= -1e-6 * b.steady("i")


def slip_margins(b, v_grid):
    """m_hi(v), m_lo(v) of the module docstring, on a grid of speeds."""
    ds = 1e-5
    s = np.arange(0, 0.5, ds)
    _, h = b.modal(s, "tau")
    ts = b.steady("tau")
    up = np.where(s < T_SAMPLE, ts, ts - np.interp(s - T_SAMPLE, s, h))
    lo = np.where(s < T_SAMPLE, 0.0, np.interp(s - T_SAMPLE, s, h))
    mu_max = float(b.mu(math.log(b.C1 * b.C2 / b.C3) / b.C2))
    m_hi, m_lo = [], []
    for v in v_grid:
        m = 0.0
        for _ in range(500):
            mu_lo = float(b.mu(min(b.sigma_high + m, 1.0)))
            new = min(b.r_w * np.sum(np.clip(up - b.r_w * mu_lo * b.N, 0, None)) * ds / (b.J_w * v),
                      1.0 - b.sigma_high)
            if abs(new - m) < 1e-12:
                break
            m = new
        m_hi.append(m)
        rate = (b.r_w / b.J_w) * (b.r_w * mu_max * b.N - lo) + mu_max * b.g + b.c_aero * v ** 2 / b.m
        end = int(np.argmax((s > T_SAMPLE) & (rate < 0)))
        m_lo.append(np.sum(rate[:end]) * ds / v)
    return np.array(m_hi), np.array(m_lo)


def test_slip_stays_in_the_band_with_the_derived_margins(abs_stop):
    """From the first entry into [σ_low, σ_high] down to v = 1 m/s the slip stays inside
    [σ_low − m_lo(v), σ_high + m_hi(v)], with 1e-4 added for the solver's error on σ. Measured: the
    largest excursions use 84 % (above, at 26.7 m/s: 0.0162 of 0.0193) and 62 % (below, at 23.8 m/s:
    0.104 of 0.167) of the margins. The actuator's 13 ms time constant makes them much larger than
    with an ideal brake (0.004 / 0.011 at 100 km/h, test_abs_hysteresis.py): above 20 m/s the slip
    stays in [0.085, 0.27] (ideal brake: [0.187, 0.254])."""
    r, b = abs_stop, Brake(abs_stop)
    t, v, s = r.time, r.signal("body.f").values, r.signal("slip").values
    first = int(np.argmax(s >= b.sigma_low))
    assert 0.08 < t[first] < 0.09                                     # measured 85.8 ms (ideal brake: 55 ms)
    keep = (np.arange(len(t)) >= first) & (v >= 1.0) & (r.signal("stopped").values < 0.5)
    v_grid = np.linspace(0.95, V0, 120)
    m_hi, m_lo = slip_margins(b, v_grid)
    assert m_hi[-1] == pytest.approx(0.0186, abs=2e-4) and m_lo[-1] == pytest.approx(0.1433, abs=2e-3)
    # margins decrease with speed; interpolating on the grid is conservative to < 1 % of them
    assert np.all(np.diff(m_hi) <= 0) and np.all(np.diff(m_lo) <= 0)
    mh = np.interp(v[keep], v_grid, m_hi)
    ml = np.interp(v[keep], v_grid, m_lo)
    above, below = s[keep] - b.sigma_high, b.sigma_low - s[keep]
    assert np.all(above <= mh + 1e-4), (above - mh).max()
    assert np.all(below <= ml + 1e-4), (below - ml).max()
    assert 0.75 < (above / mh).max() < 0.95 and 0.5 < (below / ml).max() < 0.75
    fast = keep & (v > 20.0)
    assert 0.08 < s[fast].min() < 0.09 and 0.26 < s[fast].max() < 0.275
    # the band is really used: ABS cycles (34 applications, 9 Hz at 100 km/h rising to 25 Hz)
    u = r.signal("u_v").values
    applies = np.flatnonzero(np.diff(u) > 0) + 1
    assert len(applies) == 34
    period = np.diff(t[applies])
    assert period[0] == pytest.approx(0.109, abs=0.002) and period[-1] == pytest.approx(0.040, abs=0.002)


def test_command_is_eq_6_75_on_the_voltage(abs_stop):
    """The ECU output is 0 or V_max, changes only at multiples of T (every sample instant is a grid
    point), starts at V_max, and the brake applies the torque of the clamp force."""
    r, b = abs_stop, Brake(abs_stop)
    t, u = r.time, r.signal("u_v").values
    assert set(np.unique(u)) == {0.0, b.V_max} and u[0] == b.V_max
    j = np.flatnonzero(np.diff(u)) + 1
    np.testing.assert_allclose(t[j] / T_SAMPLE, np.round(t[j] / T_SAMPLE), rtol=0, atol=1e-6)
    w = r.signal("wheel.f").values
    tau = b.k_tau * np.clip(r.signal("pad.e").values, 0, None)
    np.testing.assert_allclose(r.signal("tau_b").values, tau, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(r.signal("brake.e").values, tau * w / np.sqrt(w ** 2 + b.w_eps ** 2),
                               rtol=1e-12, atol=1e-9)


def test_abs_stops_shorter_than_a_locked_wheel(abs_stop, locked_stop):
    """Measured: ABS 34.99 m in 2.569 s, locked wheel 49.09 m in 3.592 s (−29 %). With the ideal
    brake of abs_quarter_car.yaml the ABS stop is 33.75 m (test_abs_hysteresis.py): the actuator's
    lag costs 1.24 m. Bounds by hand (constant friction with the same drag, from 100 km/h to v_stop,
    m/(2c)·ln((μN + cV0²)/(μN + c v_stop²))): 33.28 m at the peak μ = 1.170 (no stop on this surface
    can be shorter), 50.97 m sliding at μ(1) = 0.760."""
    b = Brake(abs_stop)

    def ideal(mu):
        c = b.c_aero
        return b.m / (2 * c) * math.log((mu * b.N + c * V0 ** 2) / (mu * b.N + c * b.v_stop ** 2))

    x_abs, t_abs = abs_stop.signal("x_stop").values[-1], abs_stop.signal("t_stop").values[-1]
    x_lock, t_lock = locked_stop.signal("x_stop").values[-1], locked_stop.signal("t_stop").values[-1]
    # regression values: measured in bgc's own run and pinned so that a change shows; they validate nothing (the independent checks are the other assertions)
    assert x_abs == pytest.approx(34.99, abs=0.05) and t_abs == pytest.approx(2.569, abs=0.005)
    assert x_lock == pytest.approx(49.09, abs=0.05) and t_lock == pytest.approx(3.592, abs=0.005)
    x_peak, x_slide = ideal(1.1700199), ideal(float(b.mu(1.0)))
    assert x_peak == pytest.approx(33.28, abs=0.01) and x_slide == pytest.approx(50.97, abs=0.01)
    assert x_peak < x_abs < 1.06 * x_peak
    assert x_abs < 0.75 * x_lock and x_lock < x_slide
    # the reference really locks: full voltage throughout, slip → 1 once the actuator has applied
    t, s, v = locked_stop.time, locked_stop.signal("slip").values, locked_stop.signal("body.f").values
    assert np.all(locked_stop.signal("u_v").values == b.V_max)
    assert np.all(s[(t > 0.4) & (v > b.v_eps)] > 0.99)


@pytest.mark.parametrize("which", ["abs", "locked"])
def test_energy_balance_closes(abs_stop, locked_stop, which):
    """E0 = ½ m V0² + ½ J ω0² = 136.3 kJ (the actuator starts at rest).

    1. bgc's audit: residual < 1e-6·E0 up to the stop (measured 9e-10 and 7e-11 relative); the
       stop event then removes ½ m v_stop² + ½ J ω² ≤ 1.70 J.
    2. The actuator alone, by quadrature of the recorded powers (trapezoidal rule on the 0.1 ms
       grid): electrical energy in = losses in R_s and R_lm + energy stored in L_a, J_m, the cable,
       the return spring and the pads (from the states by hand), to 1.5e-3 of the energy supplied.
       Measured 6.1e-4 (ABS) with the trapezoidal rule and 3.5e-4 with Simpson's: quadrature error
       of the current's 0.33 ms transients after each switch, which the 0.1 ms grid barely
       resolves; leaving out R_lm (1 % of the energy with ABS) would break it.
       Up to the stop the motor draws 785 J with ABS (1717 J locked), 99 % of it heating R_s at
       stall; the brake takes 113 kJ and the tyre 21.8 kJ (locked: 19.2 kJ and 115 kJ).
    """
    r = abs_stop if which == "abs" else locked_stop
    b = Brake(r)
    t = r.time
    i = int(np.argmax(r.signal("stopped").values > 0.5))
    e0 = 0.5 * b.m * V0 ** 2 + 0.5 * b.J_w * (V0 / b.r_w) ** 2
    assert e0 == pytest.approx(136316.87, abs=0.01)
    residual = r.signal("audit.residual").values
    assert r.signal("audit.stored").values[0] == pytest.approx(e0, rel=1e-12)
    assert np.abs(residual[:i]).max() < 1e-6 * e0
    lo = 0.5 * b.m * b.v_stop ** 2
    hi = lo + 0.5 * b.J_w * (b.v_stop / b.r_w) ** 2
    # the stop event's reset is its own audit term (audit.reset): the residual closes over the
    # whole run, and the energy the reset threw away lies between the two kinetic bounds
    assert np.abs(residual).max() < 1e-6 * e0
    removed = -r.signal("audit.reset").values[-1]
    assert lo - 1e-6 * e0 <= removed <= hi + 1e-6 * e0
    assert r.events["name"] == ["stop"] and r.events["energy_jump"][0] == pytest.approx(-removed, rel=1e-12)
    # the actuator by hand
    P = {n: r.signal(f"power.{n}").values for n in ("driver", "r_s", "r_lm", "brake", "tyre_body", "tyre_wheel")}
    np.testing.assert_allclose(P["driver"], r.signal("u_v").values * r.signal("l_a.f").values, rtol=1e-12, atol=1e-9)
    stored = (0.5 * r.signal("l_a.p").values ** 2 / b.L_a + 0.5 * r.signal("rotor.p").values ** 2 / b.J_m
              + 0.5 * b.K_c * r.signal("cable.q").values ** 2 + 0.5 * b.K_re * r.signal("ret.q").values ** 2
              + 0.5 * b.K_pad * r.signal("pad.q").values ** 2)

    def work(p):
        return np.concatenate([[0.0], np.cumsum(np.diff(t) * (p[:-1] + p[1:]) / 2)])

    supplied = work(P["driver"])
    balance = supplied - work(P["r_s"]) - work(P["r_lm"]) - stored
    assert np.abs(balance).max() < 1.5e-3 * supplied[-1], np.abs(balance).max() / supplied[-1]
    if which == "abs":                                                 # the check sees R_lm
        assert work(P["r_lm"])[-1] > 5e-3 * supplied[-1]
    w_brake = trapezoid(P["brake"][:i], t[:i])
    w_tyre = -trapezoid(P["tyre_body"][:i] + P["tyre_wheel"][:i], t[:i])
    # regression values: measured in bgc's own run and pinned so that a change shows; they validate nothing (the independent checks are the other assertions)
    if which == "abs":
        assert supplied[i] == pytest.approx(785, rel=0.01)
        assert w_brake == pytest.approx(113.2e3, rel=0.01) and w_tyre == pytest.approx(21.76e3, rel=0.01)
    else:
        assert supplied[i] == pytest.approx(1717, rel=0.01)
        assert w_brake == pytest.approx(19.16e3, rel=0.01) and w_tyre == pytest.approx(115.3e3, rel=0.01)
    assert w_brake + w_tyre < e0
