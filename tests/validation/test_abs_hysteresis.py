"""Hysteresis ABS on the braking quarter car (models/braking/abs_quarter_car.yaml, §5 of the
chapter, Eqs. 6.72-6.75), against bounds and balances written here.

The scenario abs_quarter_car_stop.yaml brakes from 100 km/h on dry asphalt (Burckhardt
C1 = 1.2801, C2 = 23.99, C3 = 0.52). The ECU samples every T = 1 ms and applies Eq. 6.75.
The locked-wheel reference is the same model and surface with σ_low = σ_high = 2: the slip
never exceeds 1, so the command is always the full torque.

Slip margin. Between two samples the brake torque is constant, so after the slip crosses
a threshold it keeps going for at most one period T before the ECU reacts, and then turns at
once (no actuator dynamics in this model). With σ = 1 − r·ω/v,

    dσ/dt = (−r·dω/dt + (1 − σ)·dv/dt)/v.

* Above σ_high the torque is τ_max: dσ/dt ≤ r·(τ_max − μ_lo·N·r)/(J·v), with μ_lo the
  smallest friction coefficient for slips in [0.1, 0.4] (the drag and dv/dt < 0 only help),
  so σ ≤ σ_high + T·r·(τ_max − μ_lo·N·r)/(J·v).
* Below σ_low the torque is 0: dσ/dt ≥ −(r²·μ_max·N/J + (μ_max·N + c·v²)/m)/v, so
  σ ≥ σ_low − T·(r²·μ_max·N/J + μ_max·g + c·v²/m)/v.

The margins grow as 1/v: 0.0039 above / 0.011 below at 100 km/h, 0.011 / 0.030 at 10 m/s,
0.11 / 0.30 at 1 m/s (a 1 ms ECU cannot hold the band near standstill, as the chapter notes).
The test checks them from the first entry into the band down to v = 1 m/s, with 1e-4 added
for the solver's error on σ. Measured: the largest excursions use 74 % (above) and 98.5 %
(below: μ is near its peak just under σ_low) of the margin.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from bgc.results import read_results
from bgc.simulate import simulate

MODELS = Path(__file__).resolve().parents[2] / "models"
SCENARIO = "braking/abs_quarter_car_stop.yaml"
T_SAMPLE = 1e-3
V0 = 100 / 3.6


@pytest.fixture(scope="module")
def abs_stop(run_scenario):
    return run_scenario(SCENARIO)


@pytest.fixture(scope="module")
def locked_stop(tmp_path_factory, bgc_cache):
    out = tmp_path_factory.mktemp("locked") / "locked.h5"
    _, path = simulate(MODELS / SCENARIO, overrides={"sigma_low": 2.0, "sigma_high": 2.0}, t_end=4.0,
                       output=out)
    return read_results(path)


class Car:
    """The model's parameters (read from the results, so that the test follows the file)."""

    def __init__(self, r):
        p = {k: v for k, (v, _) in r.parameters.items()}
        self.__dict__.update(p)
        self.m = p["m_w"] + p["m_c"] / 4
        self.N = self.m * p["g"]
        assert p["C4"] == 0.0          # the bounds below use the static curve μ(σ)

    def mu(self, s):
        return self.C1 * (1 - np.exp(-self.C2 * s)) - self.C3 * s

    def ideal_distance(self, mu):
        """Stop from V0 to v_stop at constant friction μ with the quadratic drag, solved by hand:
        m v dv/dx = −(μ N + c v²)  ⇒  x = m/(2c)·ln((μN + c V0²)/(μN + c v_stop²))."""
        c = self.c_aero
        return self.m / (2 * c) * math.log((mu * self.N + c * V0 ** 2) / (mu * self.N + c * self.v_stop ** 2))


def stop_index(r) -> int:
    """First grid point after the stop event."""
    return int(np.argmax(r.signal("stopped").values > 0.5))


def test_dry_asphalt_curve():
    """μ(σ) peaks at σ* = ln(C1 C2/C3)/C2 = 0.170 with μ = 1.170; a locked wheel has μ(1) = 0.760."""
    c1, c2, c3 = 1.2801, 23.99, 0.52
    s_star = math.log(c1 * c2 / c3) / c2
    assert s_star == pytest.approx(0.1700, abs=1e-4)
    assert c1 * (1 - math.exp(-c2 * s_star)) - c3 * s_star == pytest.approx(1.1700, abs=1e-4)
    assert c1 * (1 - math.exp(-c2)) - c3 == pytest.approx(0.7601, abs=1e-4)


def test_slip_stays_in_the_band_after_first_entry(abs_stop):
    r, car = abs_stop, Car(abs_stop)
    t, v, s = r.time, r.signal("body.f").values, r.signal("slip").values
    grid = np.linspace(0, 1, 100001)
    mu_max = car.mu(grid).max()
    mu_lo = car.mu(np.linspace(0.1, 0.4, 30001)).min()
    first = int(np.argmax(s >= car.sigma_low))
    assert 0.02 < t[first] < 0.1                       # full torque first: measured 55 ms
    keep = (np.arange(len(t)) >= first) & (v >= 1.0)
    m_hi = T_SAMPLE * car.r_w * (car.tau_max - mu_lo * car.N * car.r_w) / (car.J_w * v[keep])
    m_lo = T_SAMPLE * (car.r_w ** 2 * mu_max * car.N / car.J_w + mu_max * car.g
                       + car.c_aero * v[keep] ** 2 / car.m) / v[keep]
    assert m_hi[0] == pytest.approx(0.0039, abs=2e-4) and m_lo[0] == pytest.approx(0.0110, abs=2e-4)
    sk = s[keep]
    assert np.all(sk <= car.sigma_high + m_hi + 1e-4), (sk - car.sigma_high - m_hi).max()
    assert np.all(sk >= car.sigma_low - m_lo - 1e-4), (car.sigma_low - m_lo - sk).max()
    # the band is really used: the slip goes above and below it many times (ABS cycles)
    above = np.diff((sk > car.sigma_high).astype(int)) == 1
    below = np.diff((sk < car.sigma_low).astype(int)) == 1
    assert above.sum() > 50 and below.sum() > 50
    # at speed the excursions are small: above 20 m/s the slip stays in [0.185, 0.255]
    fast = keep & (v > 20.0)
    assert s[fast].min() > 0.185 and s[fast].max() < 0.255


def test_brake_torque_changes_only_at_sample_instants(abs_stop):
    """The grid (0.1 ms) contains every sample instant k·T; a grid value at a sample instant is
    the one after the sample. So every change of the command is at a multiple of T."""
    r, car = abs_stop, Car(abs_stop)
    t, tau = r.time, r.signal("tau_b").values
    j = np.flatnonzero(np.diff(tau)) + 1
    phase = t[j] / T_SAMPLE
    assert len(j) > 100
    np.testing.assert_allclose(phase, np.round(phase), rtol=0, atol=1e-6)
    # Eq. 6.75 only ever sets 0 or τ_max (holding keeps one of them); full torque from the start
    assert set(np.unique(tau)) == {0.0, car.tau_max}
    assert tau[0] == car.tau_max
    # the brake applies the command (regularised Coulomb friction)
    w = r.signal("wheel.f").values
    np.testing.assert_allclose(r.signal("brake.e").values, tau * w / np.sqrt(w ** 2 + car.w_eps ** 2),
                               rtol=1e-12, atol=1e-9)


def test_the_vehicle_stops_and_stays_at_rest(abs_stop):
    r, car = abs_stop, Car(abs_stop)
    t, v, w, x = r.time, r.signal("body.f").values, r.signal("wheel.f").values, r.signal("body.q").values
    i = stop_index(r)
    assert 0 < i < len(t) - 100
    t_stop = r.signal("t_stop").values[-1]
    assert t[i - 1] < t_stop <= t[i]
    assert 2.3 < t_stop < 2.5                                          # measured 2.438 s
    assert np.all(v[:i] >= car.v_stop - 1e-9) and np.all(np.diff(v[:i]) <= 1e-9)   # decelerates throughout
    # after the event every force is zero: the car stays exactly at rest, where it stopped
    assert np.all(v[i:] == 0.0) and np.all(w[i:] == 0.0)
    assert np.all(x[i:] == x[-1])
    assert r.signal("x_stop").values[-1] == pytest.approx(x[-1], abs=1e-9)


def test_abs_stops_shorter_than_a_locked_wheel(abs_stop, locked_stop):
    """Measured: ABS 33.75 m in 2.438 s, locked wheel 48.94 m in 3.588 s (−31 %).

    Bounds by hand (constant friction with the same drag, from 100 km/h to v_stop):
    peak friction μ = 1.170 gives 33.28 m, a lower bound for any stop on this surface (μ ≤ 1.170
    at every slip); sliding at μ(1) = 0.760 gives 50.97 m. The ABS stop is within 2 % of the
    bound. The locked stop is shorter than pure sliding because the tyre passes through its
    peak on the way to locking (the slip exceeds 0.95 after 0.22 s)."""
    car = Car(abs_stop)
    x_abs, x_lock = abs_stop.signal("x_stop").values[-1], locked_stop.signal("x_stop").values[-1]
    t_abs, t_lock = abs_stop.signal("t_stop").values[-1], locked_stop.signal("t_stop").values[-1]
    x_peak, x_slide = car.ideal_distance(1.1700199), car.ideal_distance(float(car.mu(1.0)))
    assert x_peak == pytest.approx(33.28, abs=0.01) and x_slide == pytest.approx(50.97, abs=0.01)
    # regression values: measured in bgc's own run and pinned so that a change shows; they validate nothing (the independent checks are the other assertions)
    assert x_abs == pytest.approx(33.75, abs=0.05) and x_lock == pytest.approx(48.94, abs=0.05)
    assert t_abs == pytest.approx(2.438, abs=0.005) and t_lock == pytest.approx(3.588, abs=0.005)
    assert x_peak <= x_abs < 1.02 * x_peak
    assert x_abs < x_lock < x_slide
    # the reference really is a locked wheel: full torque throughout, slip → 1 (down to v_eps,
    # below which the regularised slip divides by v_eps instead of v)
    tau = locked_stop.signal("tau_b").values
    t, s, v = locked_stop.time, locked_stop.signal("slip").values, locked_stop.signal("body.f").values
    assert np.all(tau == car.tau_max)
    assert np.all(s[(t > 0.3) & (v > car.v_eps)] > 0.99)


@pytest.mark.parametrize("which", ["abs", "locked"])
def test_energy_balance_closes(abs_stop, locked_stop, which):
    """E0 = ½ m V0² + ½ J ω0² = 136.3 kJ goes into the brake, the tyre slip and the drag.

    1. bgc's audit (sources, dissipators and stored energy integrated with the states):
       residual < 1e-6·E0 up to the stop (measured 2e-9 and 4e-12 relative); the stop event
       then removes the last kinetic energy, ½ m v_stop² + ½ J ω², ω ∈ [0, v_stop/r] (1.70 J).
    2. Independently, from the recorded velocities and powers with the trapezoidal rule (the
       brake command constant on each grid interval): ½ m v² + ½ J ω² + W_brake + W_slip +
       W_drag = E0 to 1e-5·E0 at every grid point before the stop (measured 2e-7 and 1e-8).
       With ABS the brake takes 107 kJ and the tyre 28 kJ; with a locked wheel the tyre
       takes 117 kJ and the brake 17.5 kJ.
    """
    r = abs_stop if which == "abs" else locked_stop
    car = Car(r)
    t, v, w = r.time, r.signal("body.f").values, r.signal("wheel.f").values
    i = stop_index(r)
    e0 = 0.5 * car.m * V0 ** 2 + 0.5 * car.J_w * (V0 / car.r_w) ** 2
    assert e0 == pytest.approx(136316.87, abs=0.01)
    stored = r.signal("audit.stored").values
    assert stored[0] == pytest.approx(e0, rel=1e-12)
    residual = r.signal("audit.residual").values
    assert np.abs(residual[:i]).max() < 1e-6 * e0
    # the stop event's reset is its own audit term (audit.reset): the residual closes over the run
    assert np.abs(residual).max() < 1e-6 * e0
    removed = -r.signal("audit.reset").values[-1]
    assert r.events["name"] == ["stop"] and r.events["time"][0] == pytest.approx(t[i], abs=2 * (t[1] - t[0]))
    lo = 0.5 * car.m * car.v_stop ** 2
    hi = lo + 0.5 * car.J_w * (car.v_stop / car.r_w) ** 2
    assert lo - 1e-6 * e0 <= removed <= hi + 1e-6 * e0
    assert stored[-1] == 0.0
    # independent quadrature
    kinetic = 0.5 * car.m * v ** 2 + 0.5 * car.J_w * w ** 2
    tau = r.signal("tau_b").values
    h = w ** 2 / np.sqrt(w ** 2 + car.w_eps ** 2)
    np.testing.assert_allclose(r.signal("power.brake").values, tau * h, rtol=1e-12, atol=1e-6)
    brake = tau[:-1] * (h[:-1] + h[1:]) / 2
    slip_p = -(r.signal("power.tyre_body").values + r.signal("power.tyre_wheel").values)
    assert slip_p.min() > -1e-6                        # the tyre only dissipates while braking
    drag = r.signal("power.drag").values
    dt = np.diff(t)
    parts = [dt * brake, dt * (slip_p[:-1] + slip_p[1:]) / 2, dt * (drag[:-1] + drag[1:]) / 2]
    work = np.concatenate([[0.0], np.cumsum(sum(parts))])
    balance = kinetic + work - e0
    assert np.abs(balance[:i]).max() < 1e-5 * e0
    w_brake, w_slip = (np.sum(p[:i - 1]) for p in parts[:2])
    # regression values: measured in bgc's own run and pinned so that a change shows; they validate nothing (the independent checks are the other assertions)
    if which == "abs":
        assert w_brake == pytest.approx(107e3, rel=0.01) and w_slip == pytest.approx(28.1e3, rel=0.01)
    else:
        assert w_brake == pytest.approx(17.5e3, rel=0.01) and w_slip == pytest.approx(117e3, rel=0.01)
