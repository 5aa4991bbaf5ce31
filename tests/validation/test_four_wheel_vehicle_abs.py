"""ABS in the four-wheel vehicle (models/vehicle/four_wheel_vehicle_abs.yaml): the 6-DOF car
with four brakes and four hysteresis ABS controllers (Eq. 6.75, 1 ms), against bounds
written here.

Scenarios: four_wheel_vehicle_abs_stop.yaml (straight stop from 100 km/h, brakes at 0.2 s),
its first second four_wheel_vehicle_abs_stop_short.yaml (the quick check), and
four_wheel_vehicle_abs_turn.yaml (braking at 4 s in a steady 0.05 rad turn at 50 km/h).

Slip band. Between two samples the brake torque is constant, so after the braking slip
σ = (v − r ω)/v crosses a threshold it goes on for at most one period T before the
controller reacts (as tests/validation/test_abs_hysteresis.py derives for the quarter car):

    σ ≤ σ_high + T r (τ_max − μ_lo N_min r)/(J v),   σ ≥ σ_low − T (r² D N_max/J + A)/v,

μ_lo the smallest magic-formula value over slips 0.1-0.4, D its peak, N_min, N_max the
wheel's smallest and largest normal load while braking, A the largest deceleration of the
wheel centre (both from the run). The margins grow as 1/v, so the band is checked from the
end of the first cycle (the first re-apply) down to 5 m/s, with 1e-3 for what the bound
leaves out (the combined slip's lateral part, the hub's give on its penalty springs).

Stopping distance. Each tyre's horizontal force is at most D F_z (the combined-slip force
is D sin(...) F_z ≤ D F_z), so the car decelerates at most by (D ΣF_z + c v²)/m with drag
c v² (c = ρ C_d A/2 = 0.39 N s²/m²): integrating with the recorded ΣF_z from the speed at
the braking instant gives a distance the car cannot beat (the Newton bound of
abs_four_wheel and the quarter car, with ΣF_z = m g it is m/(2c) ln((D m g + c v0²)/
(D m g + c v_stop²))). The ABS keeps each slip near the flat peak of the curve (μ ≥ 0.96 D
over slips 0.15-0.3 at B = 7 and 10), so bound/distance lies between 0.96 and 1.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

MODEL = "vehicle/four_wheel_vehicle_abs.yaml"
STOP, SHORT, TURN = ("vehicle/four_wheel_vehicle_abs_stop.yaml", "vehicle/four_wheel_vehicle_abs_stop_short.yaml",
                     "vehicle/four_wheel_vehicle_abs_turn.yaml")
WHEELS = ("fl", "fr", "rl", "rr")
M = 1500.0 + 4 * 40.0            # sprung mass and four wheels
G, R_W, J_W, C_DRAG = 9.81, 0.31, 1.2, 0.5 * 1.2 * 0.65
B_OF = {"fl": 7.0, "fr": 7.0, "rl": 10.0, "rr": 10.0}
TAU_MAX = {"fl": 2500.0, "fr": 2500.0, "rl": 1500.0, "rr": 1500.0}
MF_C, MF_D, MF_E = 1.9, 1.0, 0.97
SIGMA_LOW, SIGMA_HIGH, T_SAMPLE, T_BRAKE = 0.2, 0.25, 1e-3, 0.2


def magic_formula(x, B, C, D, E):
    """Eq. 6.3: D sin(C atan(Bx - E (Bx - atan Bx)))."""
    bx = B * x
    return D * np.sin(C * np.arctan(bx - E * (bx - np.arctan(bx))))


def test_magic_formula_near_its_peak():
    """The friction coefficient the ABS band sees: at least 0.96 D over slips 0.15-0.3 for
    both tyres (the lower limit of bound/distance), at most D everywhere (the bound)."""
    s = np.linspace(0.15, 0.3, 1501)
    for b in (7.0, 10.0):
        assert magic_formula(s, b, MF_C, MF_D, MF_E).min() > 0.96 * MF_D
        assert magic_formula(np.linspace(0, 1, 10001), b, MF_C, MF_D, MF_E).max() <= MF_D


def test_parameters_are_the_ones_used_here(generated):
    mod = generated(MODEL)
    p = dict(zip(mod.PARAMETERS, mod.PARAMETER_DEFAULTS))
    assert p["m_s"] + 4 * p["m_w"] == M and p["r_w"] == R_W and p["t_brake"] == T_BRAKE
    assert 0.5 * p["body.rho"] * p["body.CdA"] == pytest.approx(C_DRAG, rel=1e-12)
    assert (p["B_f"], p["B_r"], p["tau_max_f"], p["tau_max_r"]) == (7.0, 10.0, 2500.0, 1500.0)
    for w in WHEELS:
        assert (p[f"wheel_{w}.J_w"], p[f"wheel_{w}.C"], p[f"wheel_{w}.D"], p[f"wheel_{w}.E"]) == (J_W, MF_C, MF_D, MF_E)
        assert (p[f"abs_{w}.sigma_low"], p[f"abs_{w}.sigma_high"]) == (SIGMA_LOW, SIGMA_HIGH)


def _check_band(r, v_min):
    """Slips within the band and its one-sample margins from the first re-apply on, while
    the wheel centre is faster than v_min; returns the largest share of a margin used."""
    t, used = r.time, 0.0
    braking = t >= T_BRAKE
    for w in WHEELS:
        s = r.signal(f"slip_{w}").values
        v = r.signal(f"wheel_{w}.v_ref").values
        tau = r.signal(f"abs_{w}.tau_b").values
        fz = r.signal(f"wheel_{w}.F_z").values[braking]
        changes = np.flatnonzero(np.diff(tau) != 0) + 1
        later = changes[t[changes] > T_BRAKE]
        assert len(later) > 50, w                       # the ABS cycles
        start = later[1]                                # the first re-apply ends the first cycle
        keep = (np.arange(len(t)) >= start) & (v > v_min)
        a_max = np.abs(np.gradient(v, t)[braking]).max()
        mu_lo = magic_formula(np.linspace(0.1, 0.4, 3001), B_OF[w], MF_C, MF_D, MF_E).min()
        m_hi = T_SAMPLE * R_W * (TAU_MAX[w] - mu_lo * fz.min() * R_W) / (J_W * v[keep])
        m_lo = T_SAMPLE * (R_W**2 * MF_D * fz.max() / J_W + a_max) / v[keep]
        over = s[keep] - SIGMA_HIGH
        under = SIGMA_LOW - s[keep]
        assert np.all(over <= m_hi + 1e-3), (w, (over - m_hi).max())
        assert np.all(under <= m_lo + 1e-3), (w, (under - m_lo).max())
        used = max(used, (over / m_hi).max(), (under / m_lo).max())
        # the band is used: the slip leaves it above and below many times
        assert np.count_nonzero(np.diff((s[keep] > SIGMA_HIGH).astype(int)) == 1) > 10, w
        assert np.count_nonzero(np.diff((s[keep] < SIGMA_LOW).astype(int)) == 1) > 10, w
    return used


def _check_no_lock(r, v_min):
    """No wheel locks: every braking slip stays below 0.5 while the car is faster than v_min
    (a locked wheel has slip 1; near standstill a 1 ms controller overshoots the band by
    more, but a slip of 0.5 means it failed to release)."""
    u = r.signal("speed").values
    for w in WHEELS:
        s = r.signal(f"slip_{w}").values
        assert s[u > v_min].max() < 0.5, w


def _check_commands(r):
    """Commands change only at sample instants (multiples of 1 ms) and only to 0 or τ_max."""
    t = r.time
    for w in WHEELS:
        tau = r.signal(f"abs_{w}.tau_b").values
        j = np.flatnonzero(np.diff(tau)) + 1
        np.testing.assert_allclose(t[j] / T_SAMPLE, np.round(t[j] / T_SAMPLE), rtol=0, atol=1e-6)
        assert set(np.unique(tau)) <= {0.0, TAU_MAX[w]}


def test_short_stop_holds_the_band_and_no_wheel_locks(run_scenario):
    """First second of the stop from 100 km/h (27.8 -> 18 m/s): band with its margins, no
    lock, commands at sample instants, the drive declutched, energy audit within 1e-6 of
    the energy dissipated (solver rtol 1e-6)."""
    r = run_scenario(SHORT)
    t = r.time
    _check_band(r, v_min=5.0)
    _check_no_lock(r, v_min=1.0)
    _check_commands(r)
    np.testing.assert_array_equal(r.signal("braking").values, (t >= T_BRAKE).astype(float))
    u = r.signal("speed").values
    assert u[-1] < 19.0                                 # it brakes: about 9.7 m/s^2
    assert abs(r.energy_balance["relative_residual"]) < 1e-6


def _distance_bound(r, t0, v_stop=0.1):
    """Shortest distance from t0 to v_stop with the tyres at the friction peak on the
    recorded normal loads, plus the drag."""
    t = r.time
    fz = sum(r.signal(f"wheel_{w}.F_z").values for w in WHEELS)
    v0 = np.interp(t0, t, r.signal("speed").values)

    def rhs(tt, y):
        return [-(MF_D * np.interp(tt, t, fz) + C_DRAG * y[0] ** 2) / M, y[0]]

    def slow(tt, y):
        return y[0] - v_stop
    slow.terminal = True
    sol = solve_ivp(rhs, (t0, t[-1]), [v0, 0.0], events=slow, rtol=1e-10, atol=1e-10, max_step=1e-3)
    assert sol.status == 1                               # it reached v_stop within the run
    return sol.y[1][-1], v0


@pytest.mark.slow
def test_straight_stop_against_the_newton_bound(run_scenario):
    """Stop from 100 km/h: stopping distance from the braking instant at least the Newton
    bound, and at least 96 % efficient (bound/distance > 0.96); the band and its margins
    down to 5 m/s; no lock down to 1 m/s; the car stays on its straight path (|Y| < 1 mm);
    energy audit within 1e-6."""
    r = run_scenario(STOP)
    t = r.time
    assert r.signal("stopped").values[-1] == 1.0
    x = r.signal("body.pos_x").values
    distance = r.signal("x_stop").values[-1] - np.interp(T_BRAKE, t, x)
    bound, v0 = _distance_bound(r, T_BRAKE)
    assert v0 == pytest.approx(27.75, abs=0.05)
    closed = M / (2 * C_DRAG) * math.log((MF_D * M * G + C_DRAG * v0**2) / (MF_D * M * G + C_DRAG * 0.1**2))
    assert bound == pytest.approx(closed, rel=2e-3)     # the loads average m g
    assert 0.96 < bound / distance < 1.0, (bound, distance)
    _check_band(r, v_min=5.0)
    _check_no_lock(r, v_min=1.0)
    _check_commands(r)
    assert abs(r.signal("y_stop").values[-1]) < 1e-3
    assert abs(r.energy_balance["relative_residual"]) < 1e-6


@pytest.mark.slow
def test_braking_in_a_turn_keeps_steering(run_scenario):
    """Braking at 4 s in the steady turn: no wheel locks, the band with its margins down to
    5 m/s, and the car keeps turning until 1 m/s (a locked front axle would leave it
    sliding straight on): its path curvature r/u dips to 0.75 of the steady turn's while
    the load moves forward in the first 0.1 s (asserted > 0.6), and from 0.25 s after
    the braking instant it is at least the steady turn's (the slower car turns tighter on
    the same wheel angle: less understeer); energy audit within 1e-6."""
    r = run_scenario(TURN)
    t = r.time
    u, yaw = r.signal("speed").values, r.signal("yaw_rate").values
    steady = (t > 3.5) & (t < 4.0)
    kappa0 = (yaw[steady] / u[steady]).mean()
    assert kappa0 > 0.01
    braking = (t > 4.0) & (u > 1.0)
    assert np.all(yaw[braking] / u[braking] > 0.6 * kappa0)
    later = braking & (t > 4.25)
    assert np.all(yaw[later] / u[later] > kappa0)
    _check_band(r, v_min=5.0)
    _check_no_lock(r, v_min=1.0)
    assert r.signal("stopped").values[-1] == 1.0
    assert abs(r.energy_balance["relative_residual"]) < 1e-6
