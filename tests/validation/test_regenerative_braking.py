"""Regenerative braking on the quarter car (models/braking/regen_quarter_car.yaml; chapter §6,
Eq. 6.88, Figs. 6.71-6.73, on the braking quarter car of Eqs. 6.72-6.74), against closed forms,
the conservation of energy and charge, and the whole model re-implemented here with scipy.

Scenario regen_quarter_car_stop.yaml: from 25 m/s the pedal asks for F_bf = 1200 N (a ramp over
0.2 s); the battery (a 165 F capacitor, SOC = q/(C_b·V_rated)) starts at SOC 0.6. The ECU runs
every T = 10 ms and holds the CVT ratio, the duty ratio of the battery switch and the friction
brake torque; the output grid (1 ms) contains every sample instant, and a grid value at a sample
instant is the one just after the sample.

What the chapter's algorithm implies, and what is checked:
* CVT (§6.1): i = ω_m·r_w/(v·G) within 0.58-2.47, so the generator turns at ω_m·r_w·ω/v =
  ω_m·(1 − σ) between the limits; the limits are reached at v = ω_m·r_w/(0.58·G) = 20.69 m/s and
  ω_m·r_w/(2.47·G) = 4.858 m/s.
* Split (Fig. 6.72, Eq. 6.88): F_reg = i·G·T_reg·W/r_w. While F_reg < F_bf the generator gives
  T_reg·W and the friction brake F_bf·r_w − i·G·T_reg·W; once F_reg ≥ F_bf (i ≥ F_bf·r_w/(G·T_reg)
  = 1.8, i.e. v ≤ 6.667 m/s) regeneration alone; in both cases friction + regeneration = F_bf·r_w.
* Battery: i_a = (K_m·ω_gen − μ_sb·V_c)/(R_a + μ_sb²·R_esr), battery current μ_sb·i_a, SOC rises.
* Energy: the kinetic energy lost = the energy stored in the battery + what the tyre slip, the
  friction brake, the winding, the battery's ESR and the drag dissipate.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from bgc.results import read_results
from bgc.simulate import simulate

MODELS = Path(__file__).resolve().parents[2] / "models"
SCENARIO = "braking/regen_quarter_car_stop.yaml"
T_ECU = 0.01
V0 = 25.0
F_BF = 1200.0        # pedal demand after the ramp (0.2 s at 6000 N/s)


@pytest.fixture(scope="module")
def regen(run_scenario):
    return run_scenario(SCENARIO)


@pytest.fixture(scope="module")
def weighted(tmp_path_factory, bgc_cache):
    """The same stop with the knee of the SOC weight factor at 0.5: W < 1 from the start."""
    out = tmp_path_factory.mktemp("regen_w") / "weighted.h5"
    _, path = simulate(MODELS / SCENARIO, overrides={"SOC_knee": 0.5}, output=out)
    return read_results(path)


class Car:
    """The model's parameters, read from the results so that the test follows the file."""

    def __init__(self, r):
        self.__dict__.update({k: v for k, (v, _) in r.parameters.items()})
        self.m = self.m_w + self.m_c / 4
        self.N = self.m * self.g

    def mu(self, s):
        return np.sign(s) * (self.C1 * (1 - np.exp(-self.C2 * np.abs(s))) - self.C3 * np.abs(s))

    def W(self, soc):
        return np.clip((self.SOC_full - soc) / (self.SOC_full - self.SOC_knee), 0.0, 1.0)


def sig(r, name):
    return r.signal(name).values


def stop_index(r) -> int:
    """First grid point after the stop event."""
    return int(np.argmax(sig(r, "stopped") > 0.5))


def at_samples(r):
    t = r.time
    return np.isclose(t / T_ECU, np.round(t / T_ECU), rtol=0, atol=1e-9)


def held_quadrature(r, power, end):
    """∫ power dt on the grid up to index `end` by the trapezoidal rule, except that on an interval
    that ends at an ECU sample (where the held commands jump) the value just before the jump is
    extrapolated from the two previous points instead of taking the recorded one (just after)."""
    t, p = r.time[:end], power[:end]
    right = p[1:].copy()
    j = np.flatnonzero(at_samples(r)[1:end])
    j = j[j >= 1]
    right[j] = 2 * p[j] - p[j - 1]
    return float(np.sum(np.diff(t) * (p[:-1] + right) / 2))


def test_parameters_and_initial_state(regen):
    """Closed-form numbers of the scenario the other tests rely on."""
    car = Car(regen)
    e0 = 0.5 * car.m * V0 ** 2 + 0.5 * car.J_w * (V0 / car.r_w) ** 2
    assert e0 == pytest.approx(110416.667, abs=1e-3)
    assert sig(regen, "audit.stored")[0] == pytest.approx(e0 + 0.5 * 4752.0 ** 2 / car.C_b, rel=1e-12)
    assert sig(regen, "SOC")[0] == pytest.approx(0.6, abs=1e-12)
    assert sig(regen, "V_c")[0] == pytest.approx(28.8, abs=1e-9)
    assert car.omega_m * car.r_w / (car.i_min * car.G) == pytest.approx(20.690, abs=1e-3)
    assert car.omega_m * car.r_w / (car.i_max * car.G) == pytest.approx(4.858, abs=1e-3)
    i_star = F_BF * car.r_w / (car.G * car.T_reg)
    assert i_star == pytest.approx(1.8) and car.omega_m * car.r_w / (i_star * car.G) == pytest.approx(6.667, abs=1e-3)


def test_soc_rises_and_the_circuit_law_holds(regen):
    """SOC rises from 0.6 to 0.7526 during the stop (measured); it never falls by more than the
    solver's error on the charge (rtol 1e-6 of 4752 C, i.e. 1e-7 in SOC; measured 8e-9).
    The armature current is the closed form of the loop winding-switch-ESR-capacitor at every
    grid point (tolerance 1e-9 relative: the same formula, rounding only), the battery current is
    μ_sb·i_a, and the charge gained is ∫ μ_sb·i_a dt (quadrature, 2e-5 relative; measured 6e-6:
    after each change of the held commands the wheel-slip mode, of time constant
    J v/(∂F_x/∂σ·r_w²) ≈ 0.7 ms at 5 m/s, relaxes within the first 1 ms output interval, which
    the trapezoidal rule does not resolve)."""
    car, r = Car(regen), regen
    i = stop_index(r)
    soc = sig(r, "SOC")
    assert np.diff(soc[:i]).min() > -1e-7
    assert soc[-1] == pytest.approx(0.7526, abs=2e-4)
    mu_sb, i_cvt, w = sig(r, "mu_sb"), sig(r, "i_cvt"), sig(r, "wheel.f")
    v_c = sig(r, "battery.q") / car.C_b
    i_a = (car.K_m * i_cvt * car.G * w - mu_sb * v_c) / (car.R_a + mu_sb ** 2 * car.R_esr)
    scale = np.abs(i_a).max()
    np.testing.assert_allclose(sig(r, "winding.f"), i_a, rtol=0, atol=1e-9 * scale)
    np.testing.assert_allclose(sig(r, "battery.f"), mu_sb * i_a, rtol=0, atol=1e-9 * scale)
    np.testing.assert_allclose(sig(r, "gen.in.e"), car.K_m * i_a, rtol=0, atol=1e-9 * car.K_m * scale)
    dq = sig(r, "battery.q")[i - 1] - sig(r, "battery.q")[0]
    assert held_quadrature(r, mu_sb * i_a, i) == pytest.approx(dq, rel=2e-5)


def test_cvt_ratio_limits_and_constant_generator_speed(regen):
    """i stays in 0.58-2.47; at every sample it is the law of §6.1; between the limits the
    generator speed is ω_m·(1 − σ) at the samples (to rounding, 1e-9·ω_m) and between samples
    ω_m·r_w·ω(t)/v(t_k): held ratio, falling speed. Hence |ω_gen/ω_m − 1| ≤ σ_max + a_max·T/v_lo,
    the slip (≤ 1.35 %) plus one period of deceleration at the lowest tracked speed
    (0.74 %); measured 1.90 %: the generator speed is constant to 2 %."""
    car, r = Car(regen), regen
    t, v, w, s = r.time, sig(r, "body.f"), sig(r, "wheel.f"), sig(r, "slip")
    i_cvt, w_gen = sig(r, "i_cvt"), sig(r, "gen.in.f")
    stop = stop_index(r)
    assert i_cvt.min() >= car.i_min and i_cvt.max() <= car.i_max
    k = at_samples(r) & (np.arange(len(t)) < stop) & (t > 0)       # braking samples before the stop
    law = np.clip(car.omega_m * car.r_w / (car.G * np.maximum(v, car.v_eps)), car.i_min, car.i_max)
    np.testing.assert_allclose(i_cvt[k], law[k], rtol=1e-12)
    assert i_cvt[0] == car.i_drive                                   # pedal not yet pressed at t = 0
    v_hi, v_lo = car.omega_m * car.r_w / (car.i_min * car.G), car.omega_m * car.r_w / (car.i_max * car.G)
    assert np.all(i_cvt[k & (v > v_hi)] == car.i_min) and np.all(i_cvt[k & (v < v_lo)] == car.i_max)
    free = (i_cvt > car.i_min) & (i_cvt < car.i_max)
    assert 1.2 < t[free].min() < 1.4 and 5.9 < t[free].max() < 6.0   # measured 1.33 s to 5.94 s
    ks = k & free
    np.testing.assert_allclose(w_gen[ks], car.omega_m * (1 - s[ks]), rtol=0, atol=1e-9 * car.omega_m)
    np.testing.assert_allclose(w_gen, i_cvt * car.G * w, rtol=1e-12)
    a_max = np.abs(np.diff(v) / np.diff(t))[: stop - 1].max()
    bound = s[free].max() + a_max * T_ECU / v_lo
    dev = np.abs(w_gen[free] / car.omega_m - 1)
    assert dev.max() <= bound and dev.max() < 0.02, (dev.max(), bound)


def test_brake_force_split_of_fig_6_72(regen):
    """At every sample (the commands are computed there from the state just before):
    F_reg = i·G·T_reg·W/r_w (Eq. 6.88); the regenerative torque at the wheel is what Fig. 6.72
    asks, min(i·G·T_reg·W, F_bf·r_w), because the duty ratio solves the circuit for that current
    (1e-9 relative); the friction brake gives the rest, so the total is F_bf·r_w (1e-9). While
    F_reg < F_bf both brakes work (0.07 s to 5.39 s; before, on the first 60 ms of the pedal
    ramp, the demand is below F_reg and regeneration brakes alone); from the first sample with F_reg ≥ F_bf
    (5.40 s, at v = 6.651 m/s ≤ 6.667 m/s) regeneration works alone (friction exactly 0) until the
    emf no longer covers the winding drop (μ_sb = 0, below 0.7 m/s): then the generator gives its
    short-circuit torque i·G·K_m²·ω_gen/R_a and the friction brake takes over."""
    car, r = Car(regen), regen
    t, v, soc = r.time, sig(r, "body.f"), sig(r, "SOC")
    i_cvt, mu_sb, tau_f = sig(r, "i_cvt"), sig(r, "mu_sb"), sig(r, "tau_f")
    f_bf, f_reg, t_w = sig(r, "F_bf"), sig(r, "F_reg"), sig(r, "T_w_reg")
    k = at_samples(r) & (np.arange(len(t)) < stop_index(r)) & (t > 0)
    np.testing.assert_allclose(f_reg[k], i_cvt[k] * car.G * car.T_reg * car.W(soc[k]) / car.r_w, rtol=1e-12)
    demand = f_bf * car.r_w
    on = k & (mu_sb > 0)
    want = np.minimum(i_cvt * car.G * car.T_reg * car.W(soc), demand)
    np.testing.assert_allclose(t_w[on], want[on], rtol=0, atol=1e-9 * car.r_w * F_BF)
    np.testing.assert_allclose(tau_f[on] + t_w[on], demand[on], rtol=0, atol=1e-9 * car.r_w * F_BF)
    blended, alone = on & (f_reg < f_bf), on & (f_reg >= f_bf)
    assert np.all(tau_f[alone] == 0.0)
    # the start of the pedal ramp (F_bf ≤ 360 N < F_reg = 386.7 N) is regeneration alone too
    assert np.all(alone[k & (t <= 0.06)]) and not alone[k & (t > 0.06) & (t < 5.3)].any()
    assert t[blended].min() == pytest.approx(0.07) and t[blended].max() == pytest.approx(5.39)
    late = alone & (f_bf == F_BF)
    assert t[late].min() == pytest.approx(5.40)
    v_star = car.omega_m * car.r_w * car.T_reg / (F_BF * car.r_w)
    assert v[blended & (f_bf == F_BF)].min() > v_star >= v[late].max()
    assert np.all(tau_f[blended & (f_bf == F_BF)] > 0)
    short = k & (mu_sb == 0) & (f_bf > 0)
    assert short.sum() > 0 and v[short].max() < 0.8
    w_gen = i_cvt * car.G * sig(r, "wheel.f")
    np.testing.assert_allclose(tau_f[short], demand[short] - i_cvt[short] * car.G * car.K_m ** 2 * w_gen[short] / car.R_a,
                               rtol=0, atol=1e-9 * car.r_w * F_BF)
    # the switch can set any current from zero: the emf stays below the capacitor voltage, μ_sb < 1
    assert mu_sb.max() < 0.85 and (car.K_m * sig(r, "gen.in.f")).max() < sig(r, "V_c").min()


def test_soc_weight_factor_reduces_regeneration(regen, weighted):
    """With the default knee (0.8) W = 1 throughout (SOC ≤ 0.7526). With the knee at 0.5,
    W = (1 − SOC)/0.5 falls from 0.8 to 0.56 as the battery charges, the generator torque in the
    blended phase is T_reg·W, and the battery takes less (the figures bgc measured are pinned in
    test_regression_energy_figures). The friction brake makes up the difference, so the stop is the
    same to a few ms (measured 7.3668 s against 7.3682 s; tolerance 10 ms, one ECU period)."""
    car = Car(regen)
    assert np.all(sig(regen, "W") == 1.0)
    wc = Car(weighted)
    assert wc.SOC_knee == 0.5
    soc, w = sig(weighted, "SOC"), sig(weighted, "W")
    np.testing.assert_allclose(w, np.clip((1 - soc) / 0.5, 0, 1), rtol=1e-12)
    assert w[0] == pytest.approx(0.8) and 0.55 < w.min() < 0.57
    k = at_samples(weighted) & (sig(weighted, "F_reg") < sig(weighted, "F_bf")) & (sig(weighted, "mu_sb") > 0)
    np.testing.assert_allclose(sig(weighted, "T_cmd")[k], car.T_reg * w[k], rtol=1e-12)
    gain = {n: sig(x, "energy.battery")[-1] - sig(x, "energy.battery")[0] for n, x in (("full", regen), ("w", weighted))}
    assert 0 < gain["w"] < gain["full"]
    assert sig(weighted, "t_stop")[-1] == pytest.approx(sig(regen, "t_stop")[-1], abs=T_ECU)


def test_energy_recovered_and_dissipated_add_up_to_the_kinetic_energy_lost(regen):
    """E_kin = ½ m v² + ½ J ω² from the recorded speeds; E_batt = q²/(2 C_b) from the recorded
    charge; the dissipated energy is the audit's integral (tyre slip, friction brake, winding,
    ESR, drag; no source supplies anything: the main battery is disconnected).

    1. E_kin(0) − E_kin(t) = (E_batt(t) − E_batt(0)) + D(t) at every grid point before the stop,
       to the audit residual: < 1e-6·E0 (measured 5e-5 J, 5e-10·E0).
    2. The parts, integrated here from the recorded powers (trapezoid, the held jumps at the
       samples extrapolated), add up to the audit's D to 1e-5 (measured 2e-7).
    (The split bgc measured is pinned in test_regression_energy_figures.)
    3. The stop event removes the last ½ m v_stop² + ½ J ω² (≤ 1.77 J) and the car stays at rest.
    """
    car, r = Car(regen), regen
    i = stop_index(r)
    v, w, q = sig(r, "body.f"), sig(r, "wheel.f"), sig(r, "battery.q")
    e_kin = 0.5 * car.m * v ** 2 + 0.5 * car.J_w * w ** 2
    e_bat = 0.5 * q ** 2 / car.C_b
    e0 = e_kin[0]
    np.testing.assert_allclose(sig(r, "energy.battery"), e_bat, rtol=1e-12)
    d = sig(r, "audit.dissipated")
    assert sig(r, "audit.supplied")[-1] == 0.0
    balance = (e_kin[0] - e_kin) - (e_bat - e_bat[0]) - d
    assert np.abs(balance[:i]).max() < 1e-6 * e0
    assert np.abs(sig(r, "audit.residual")[:i]).max() < 1e-6 * e0
    parts = {n: held_quadrature(r, sig(r, f"power.{n}"), i) for n in ("tyre", "brake", "winding", "esr", "drag")}
    assert min(parts.values()) > 0
    assert sum(parts.values()) == pytest.approx(d[i - 1], rel=1e-5)
    recovered = e_bat[-1] - e_bat[0]
    assert 0 < recovered < e0
    assert np.abs(sig(r, "audit.residual")).max() < 1e-6 * e0  # the stop's reset is audit.reset
    removed = -sig(r, "audit.reset")[-1]
    assert 0.5 * car.m * car.v_stop ** 2 - 1e-6 * e0 <= removed <= 0.5 * (car.m + car.J_w / car.r_w ** 2) * car.v_stop ** 2 + 1e-6 * e0
    assert np.all(v[i:] == 0) and np.all(w[i:] == 0)


def test_stop_time_against_the_constant_demand_closed_form(regen):
    """With the demand met, (m + J/r²)·dv/dt = −(F_bf + C_aero v²) (the wheel's rotary inertia
    decelerates with v at constant slip), so from v0 the stop takes
    (m + J/r²)/√(F_bf C_aero)·[atan(v0 √(C_aero/F_bf)) − atan(v_stop √(C_aero/F_bf))] = 7.208 s, plus
    about half the 0.2 s pedal ramp: 7.308 s. Measured 7.368 s (0.8 % longer: the held duty ratio
    lets the regenerative torque sag by up to 3 % between samples in the regeneration-only phase).
    Tolerance 1.5 %."""
    car, r = Car(regen), regen
    m_eq, c = car.m + car.J_w / car.r_w ** 2, car.c_aero
    k = math.sqrt(c / F_BF)
    t_cf = m_eq / math.sqrt(F_BF * c) * (math.atan(V0 * k) - math.atan(car.v_stop * k)) + 0.1
    assert t_cf == pytest.approx(7.308, abs=1e-3)
    assert sig(r, "t_stop")[-1] == pytest.approx(t_cf, rel=0.015)


def test_whole_model_reimplemented_with_scipy(regen):
    """The plant (Eqs. 6.72-6.74 with the Burckhardt tyre, the drivetrain and the circuit) and the
    ECU (CVT law, W, Eq. 6.88, Fig. 6.72, the duty ratio found here by root finding on the circuit
    equation, not by the model's closed form) written again with numpy/scipy, integrated with
    LSODA (rtol 1e-10) from sample to sample. The states agree at every sample up to 7.0 s (before
    the stop) to 1e-6 of their largest value: bgc's run has rtol = atol = 1e-6 (measured 1e-7)."""
    car, r = Car(regen), regen
    m, J, rw, G, K = car.m, car.J_w, car.r_w, car.G, car.K_m

    def ecu(t, x):
        v, w, q = x[0] / m, x[1] / J, x[2]
        v_c, soc = q / car.C_b, q / (car.C_b * car.V_rated)
        f_bf = min(6000.0 * t, F_BF)
        if f_bf > 0:
            i = min(max(car.omega_m * rw / (G * max(v, car.v_eps)), car.i_min), car.i_max)
        else:
            i = car.i_drive
        w_f = float(car.W(soc))
        torque = min(car.T_reg * w_f, f_bf * rw / (i * G))     # Fig. 6.72: regeneration alone if F_reg ≥ F_bf
        current, w_gen = torque / K, i * G * w
        if K * w_gen - car.R_a * current <= 0:                # the emf cannot drive that current
            d, current = 0.0, K * w_gen / car.R_a
        else:
            d = brentq(lambda d: K * w_gen - car.R_a * current - d * (v_c + car.R_esr * d * current), 0.0, 1.0,
                       xtol=1e-15)
        return i, d, max(f_bf * rw - i * G * K * current, 0.0)

    def rhs(t, x, i, d, tau_f):
        v, w, q = x[0] / m, x[1] / J, x[2]
        s = (v - rw * w) / max(v, car.v_eps)
        f_x = float(car.mu(s)) * car.N
        i_a = (K * i * G * w - d * q / car.C_b) / (car.R_a + car.R_esr * d * d)
        return [-f_x - car.c_aero * v * abs(v),
                rw * f_x - tau_f * w / math.sqrt(w * w + car.w_eps ** 2) - i * G * K * i_a,
                d * i_a]

    x = np.array([m * V0, J * V0 / rw, 0.6 * car.C_b * car.V_rated])
    n = int(round(7.0 / T_ECU))
    mine = [x]
    for k in range(n):
        sol = solve_ivp(rhs, (k * T_ECU, (k + 1) * T_ECU), x, method="LSODA", rtol=1e-10, atol=1e-8,
                        args=ecu(k * T_ECU, x))
        x = sol.y[:, -1]
        mine.append(x)
    mine = np.array(mine)
    idx = np.searchsorted(r.time, T_ECU * np.arange(n + 1) - 1e-9)
    for j, name in enumerate(("body.p", "wheel.p", "battery.q")):
        theirs = sig(r, name)[idx]
        np.testing.assert_allclose(theirs, mine[:, j], rtol=0, atol=1e-6 * np.abs(mine[:, j]).max(), err_msg=name)


# ---------------------------------------------------------------- regression values
# The figures below come from bgc's own runs of these scenarios, not from anything
# independent of bgc: they pin today's results so that a change shows, and they validate
# nothing. The independent checks of the same runs are the tests above.

def test_regression_energy_figures(regen, weighted):
    """Measured: 110.42 kJ lost, 39.22 kJ recovered (35.5 %); brake 55.32 kJ, winding 10.17 kJ,
    drag 2.94 kJ, ESR 1.42 kJ, tyre slip 1.37 kJ; with the SOC knee at 0.5 the battery takes
    29.60 kJ. Tolerances 0.1 % (totals) and 0.5 % (parts): several solver tolerances, well below
    a change of the control law."""
    r = regen
    i = stop_index(r)
    e_bat = sig(r, "energy.battery")
    car = Car(r)
    e0 = 0.5 * car.m * sig(r, "body.f")[0] ** 2 + 0.5 * car.J_w * sig(r, "wheel.f")[0] ** 2
    recovered = e_bat[-1] - e_bat[0]
    assert recovered == pytest.approx(39.22e3, rel=1e-3) and recovered / e0 == pytest.approx(0.355, abs=1e-3)
    parts = {n: held_quadrature(r, sig(r, f"power.{n}"), i) for n in ("tyre", "brake", "winding", "esr", "drag")}
    for n, want in (("brake", 55.32e3), ("winding", 10.17e3), ("drag", 2.94e3), ("esr", 1.42e3), ("tyre", 1.37e3)):
        assert parts[n] == pytest.approx(want, rel=5e-3), n
    gain_w = sig(weighted, "energy.battery")[-1] - sig(weighted, "energy.battery")[0]
    assert gain_w == pytest.approx(29.60e3, rel=1e-3)


def test_regression_stop(regen):
    """Measured stop: 7.368 s after 92.58 m (the closed form of the constant demand, 7.308 s, is
    the independent check in test_stop_time_against_the_constant_demand_closed_form)."""
    assert sig(regen, "t_stop")[-1] == pytest.approx(7.368, abs=2e-3)
    assert sig(regen, "x_stop")[-1] == pytest.approx(92.58, abs=0.02)
