"""Sliding-mode ABS with regeneration and load transfer (models/braking/smc_regen_load_transfer.yaml;
chapter §6.3-6.4, Eq. 6.89, with the SMC of §5.5, Eqs. 6.82-6.87, and the regenerative split of
§6, Eq. 6.88), against closed forms written here and the conservation of energy.

Two scenarios from 25 m/s on dry asphalt: smc_regen_load_transfer_stop.yaml (h = 0.55 m) and
smc_regen_load_transfer_no_load_transfer.yaml (h = 0, the chapter's comparison). The ECU runs
every T = 1 ms; the output grid (0.5 ms) holds every sample instant (values just after the
sample) and the middle of every period.

Closed forms used here (m_h = m_c/2 + 2 m_w + J_w/r_w², k = h/(4a), C = C_aero per quarter car):
* Boundary layer. With the law of Eq. 6.87 and sat(S/φ), inside |S| < φ the slip obeys
  Ṡ = −(η/φ)·S + Δ, where Δ = ((1 − σ)/ẋ)·[(F_x + C ẋ²)/m_e − (F_x + 2C ẋ²)/m_h] is the error of
  the controller's quarter-car model (m_e = m_c/4 + m_w) against the half-vehicle plant. Δ varies
  slowly against η/φ = 400 /s, so S follows φΔ/η.
* Load transfer, Eq. 6.89: N_fr − N_0 = −k·(m_c ẍ + 4C ẋ²), N_fr + N_rr = 2 N_0.
* Stop time at the held slip σ_des (μ* = μ(0.2) = 1.1655): Eq. 6.89 and m_h ẍ = −μ* N_fr − 2C ẋ²
  give m_h ẍ = −(A + B ẋ²) with A = μ* N_0/(1 − k μ* m_c/m_h),
  B = 2C + μ* k (2C m_c/m_h − 4C)/(1 − k μ* m_c/m_h), so the stop from v0 to v_stop takes
  t = m_h/√(AB)·[atan(v0 √(B/A)) − atan(v_stop √(B/A))].
"""
from __future__ import annotations

import math

import numpy as np
import pytest

T_ECU = 1e-3
V0 = 25.0
SCENARIOS = {"transfer": "braking/smc_regen_load_transfer_stop.yaml",
             "no_transfer": "braking/smc_regen_load_transfer_no_load_transfer.yaml"}
CHAPTER_EARLIER = 0.4882        # §6.4: the vehicle stops 0.4882 s earlier with load transfer


@pytest.fixture(scope="module")
def runs(run_scenario):
    return {k: run_scenario(v) for k, v in SCENARIOS.items()}


class Car:
    """The model's parameters, read from the results so that the test follows the file."""

    def __init__(self, r):
        self.__dict__.update({k: v for k, (v, _) in r.parameters.items()})
        self.m_h = self.m_c / 2 + 2 * self.m_w + self.J_w / self.r_w ** 2
        self.m_e = self.m_c / 4 + self.m_w
        self.N_0 = (self.m_c / 4 + self.m_w) * self.g
        self.k = self.h / (4 * self.a)

    def mu(self, s):
        return np.sign(s) * (self.C1 * (1 - np.exp(-self.C2 * np.abs(s))) - self.C3 * np.abs(s))

    def stop_time(self):
        mu, c, k = float(self.mu(self.sigma_des)), self.c_aero, self.k
        den = 1 - k * mu * self.m_c / self.m_h
        a = mu * self.N_0 / den
        b = 2 * c + mu * k * (2 * c * self.m_c / self.m_h - 4 * c) / den
        z = math.sqrt(b / a)
        return self.m_h / math.sqrt(a * b) * (math.atan(V0 * z) - math.atan(self.v_stop * z)), a / self.m_h


def sig(r, name):
    return r.signal(name).values


def stop_index(r) -> int:
    return int(np.argmax(sig(r, "stopped") > 0.5))


def at_samples(r):
    t = r.time
    return np.isclose(t / T_ECU, np.round(t / T_ECU), rtol=0, atol=1e-9)


def reach_index(r) -> int:
    """First grid point with the slip at 0.2."""
    return int(np.argmax(sig(r, "slip") >= 0.2))


@pytest.mark.parametrize("which", list(SCENARIOS))
def test_reaching_phase_then_the_boundary_layer(runs, which):
    """At σ = 0 Eq. 6.87 asks for q + k_g ẋ ≈ 2000 N·m; the command is held within [0, τ_max]
    and saturates at τ_max = 2500 N·m while the tyre force builds up. It stays at least at the
    initial command until the slip enters the boundary layer (S > −φ, σ > 0.15), then eases off;
    the slip reaches 0.2 after 22 ms (transfer) and 20 ms (no transfer) — the chapter reports
    the sliding surface reached "around 0.04 s" with its own brake. From then on |S| stays
    inside the boundary layer (< φ)."""
    r = runs[which]
    car, t = Car(r), r.time
    tau_b = sig(r, "tau_b")
    assert tau_b.max() == car.tau_max and tau_b.min() >= 0.0
    assert tau_b[0] == pytest.approx(car.eta * car.J_w / car.r_w * V0, rel=1e-3)
    i = reach_index(r)
    assert t[i] == pytest.approx({"transfer": 0.022, "no_transfer": 0.020}[which], abs=1e-3)
    S = sig(r, "S")
    outside = np.arange(len(t)) < np.argmax(S > -car.phi)
    assert outside.sum() > 10 and np.all(tau_b[outside] >= tau_b[0])    # full braking while reaching
    s = S[i:stop_index(r)]
    assert np.abs(s).max() < car.phi


@pytest.mark.parametrize("which", list(SCENARIOS))
def test_slip_is_held_at_0_2(runs, which):
    """After settling (20 ms after reaching 0.2) and down to 2 m/s the slip stays in
    [0.2, 0.2075] (band of the test: 0.2 ≤ σ ≤ 0.2 + 0.0075; measured 0.2006-0.2069 with load
    transfer, 0.2005-0.2054 without), and S follows the boundary-layer closed form φΔ/η:
    within 5e-5 above 10 m/s (measured 3e-5) and 1e-3 above 2 m/s (measured 5.1e-4; the sampling
    and the rise of Δ ∝ 1/ẋ make S lag its quasi-steady value). Below 2 m/s the offset grows as
    1/ẋ (Δ) and the 1 ms sampling acts on a faster slip mode, as abs_quarter_car's test notes."""
    r = runs[which]
    car, t, v = Car(r), r.time, sig(r, "body.f")
    s, S = sig(r, "slip"), sig(r, "S")
    f_x = sig(r, "mu") * sig(r, "N_fr")
    delta = (1 - s) / np.maximum(v, car.v_eps) * ((f_x + car.c_aero * v ** 2) / car.m_e
                                                   - (f_x + 2 * car.c_aero * v ** 2) / car.m_h)
    predicted = car.phi * delta / car.eta
    settled = (t > t[reach_index(r)] + 0.02) & (np.arange(len(t)) < stop_index(r))
    for v_min, tol in ((10.0, 5e-5), (2.0, 1e-3)):
        k = settled & (v > v_min)
        assert np.abs(S[k] - predicted[k]).max() < tol, (v_min, np.abs(S[k] - predicted[k]).max())
    k = settled & (v > 2.0)
    assert s[k].min() >= 0.2 and s[k].max() <= 0.2075
    assert (predicted[k] > 0).all()          # the model error pushes the slip above 0.2, never below


def test_load_transfer_stops_earlier(runs):
    """Measured: 3.4707 s / 43.39 m with load transfer, 4.3982 s / 54.92 m without: 0.9275 s
    earlier (the chapter: 0.4882 s earlier, with its own vehicle, its four-wheel model with
    suspension and its h and a, none of which are given; the difference is not tuned away).

    Closed form at the held slip (module docstring): 3.4654 s and 4.3940 s, 0.9286 s apart: the
    simulation is within 0.3 % (tolerance; measured 0.15 %: the 20 ms reaching phase with more
    torque and the slip held 0.05-0.7 % above 0.2, past the μ peak at 0.17). With load transfer
    the decelerating force rises by 1/(1 − k μ* m_c/m_h) = 1.27 (7.13 m/s² against 5.61 m/s²
    at low speed)."""
    t_stop = {k: sig(r, "t_stop")[-1] for k, r in runs.items()}
    x_stop = {k: sig(r, "x_stop")[-1] for k, r in runs.items()}
    assert t_stop["transfer"] < t_stop["no_transfer"]
    earlier = t_stop["no_transfer"] - t_stop["transfer"]
    # regression values: measured in bgc's own run and pinned so that a change shows; they validate nothing (the independent checks are the other assertions)
    assert t_stop["transfer"] == pytest.approx(3.4707, abs=1e-3) and t_stop["no_transfer"] == pytest.approx(4.3982, abs=1e-3)
    assert x_stop["transfer"] == pytest.approx(43.39, abs=0.02) and x_stop["no_transfer"] == pytest.approx(54.92, abs=0.02)
    assert earlier == pytest.approx(0.9275, abs=2e-3)
    assert earlier > CHAPTER_EARLIER          # same direction as the chapter, about twice as large
    closed = {k: Car(r).stop_time() for k, r in runs.items()}
    assert closed["transfer"][0] == pytest.approx(3.4654, abs=1e-4) and closed["no_transfer"][0] == pytest.approx(3.4654 + 0.9286, abs=1e-4)
    assert closed["transfer"][1] == pytest.approx(7.128, abs=1e-3) and closed["no_transfer"][1] == pytest.approx(5.607, abs=1e-3)
    for k in runs:
        assert t_stop[k] == pytest.approx(closed[k][0], rel=3e-3)
    assert earlier == pytest.approx(closed["no_transfer"][0] - closed["transfer"][0], abs=5e-3)


@pytest.mark.parametrize("which", list(SCENARIOS))
def test_normal_loads_eq_6_89(runs, which):
    """N_fr + N_rr = 2 N_0 = (m_c/2 + 2 m_w) g (half the weight; the whole car 2·(N_fr + N_rr) =
    m_v g) at every grid point (1e-9 relative); at rest after the stop both are the static
    N_0 = 3335.4 N exactly; the transfer N_fr − N_0 equals −k·(m_c ẍ + 4C ẋ²) with ẍ
    differentiated here from the recorded speed (np.gradient; tolerance 0.1 N of the 900 N
    transfer down to 1 m/s, measured 0.02 N where the held torque jumps at the samples). With h = 0 there is no
    transfer at all. With h = 0.55 m the front wheel carries 4236-4239 N while the slip is held,
    and the quasi-static deflection (4.02 cm static, Fig. 6.76d) grows by 12.3 mm (the chapter's
    full model: 4.2 mm)."""
    r = runs[which]
    car, t, v = Car(r), r.time, sig(r, "body.f")
    n_fr, n_rr = sig(r, "N_fr"), sig(r, "N_rr")
    weight = (car.m_c / 2 + 2 * car.m_w) * car.g
    np.testing.assert_allclose(n_fr + n_rr, weight, rtol=1e-9)
    assert car.N_0 == pytest.approx(3335.4, abs=1e-9)
    i = stop_index(r)
    np.testing.assert_allclose(n_fr[i:], car.N_0, rtol=1e-12)
    np.testing.assert_allclose(n_rr[i:], car.N_0, rtol=1e-12)
    acc = np.gradient(v, t)
    hand = car.N_0 - car.k * (car.m_c * acc + 4 * car.c_aero * v ** 2)
    k = (t > 0.05) & (v > 1.0)
    np.testing.assert_allclose(n_fr[k], hand[k], rtol=0, atol=0.1)
    defl = sig(r, "defl")
    assert defl[0] == pytest.approx(car.delta_static, abs=2e-4)
    if which == "no_transfer":
        assert car.h == 0.0
        np.testing.assert_allclose(n_fr, car.N_0, rtol=1e-12)
        np.testing.assert_allclose(defl, car.delta_static, rtol=1e-12)
    else:
        sliding = (t > 0.05) & (v > 1.0)
        assert 4235 < n_fr[sliding].min() and n_fr[sliding].max() < 4240
        assert (defl[sliding] - car.delta_static).max() == pytest.approx(0.0123, abs=2e-4)


@pytest.mark.parametrize("which", list(SCENARIOS))
def test_regeneration_cvt_and_split(runs, which):
    """SOC rises (0.6 → 0.6753 with load transfer, → 0.6942 without: less with load transfer, the
    chapter's Fig. 6.76c, because the generator works at constant power ω_m·T_reg for a shorter
    stop). The CVT ratio stays within 0.58-2.47; where it is not at a limit the generator turns at
    ω_m at every sample (rounding, 1e-9) and within i·G·max|ω̇|·T of it between samples. Both
    brakes work together: at every sample the friction torque plus the regenerative torque is the
    SMC's τ_b (1e-9 relative), with the friction brake above 680 N·m down to 1 m/s."""
    r = runs[which]
    car, t, v = Car(r), r.time, sig(r, "body.f")
    i = stop_index(r)
    soc = sig(r, "SOC")
    assert np.diff(soc[:i]).min() > -1e-7
    assert soc[-1] == pytest.approx({"transfer": 0.6753, "no_transfer": 0.6942}[which], abs=2e-4)
    i_cvt, w_gen, w = sig(r, "i_cvt"), sig(r, "gen.in.f"), sig(r, "wheel.f")
    assert i_cvt.min() >= car.i_min and i_cvt.max() <= car.i_max
    free = (i_cvt > car.i_min) & (i_cvt < car.i_max) & (np.arange(len(t)) < i)
    ks = free & at_samples(r)
    assert ks.sum() > 2000
    np.testing.assert_allclose(w_gen[ks], car.omega_m, rtol=1e-9)
    w_dot = np.abs(np.diff(w) / np.diff(t))[(t[:-1] > 0.05) & (np.arange(len(t) - 1) < i - 1)].max()
    bound = car.i_max * car.G * w_dot * T_ECU
    assert np.abs(w_gen[free & (t > 0.05)] - car.omega_m).max() <= bound
    tau_b, tau_f, t_w = sig(r, "tau_b"), sig(r, "tau_f"), sig(r, "T_w_reg")
    k = at_samples(r) & (np.arange(len(t)) < i) & (t > 0.05) & (v > 1.0)
    np.testing.assert_allclose(tau_f[k] + t_w[k], tau_b[k], rtol=1e-9)
    assert tau_f[k].min() > 680
    assert sig(r, "mu_sb").max() < 0.7 and (car.K_m * w_gen).max() < sig(r, "V_c").min()


def test_soc_gain_smaller_with_load_transfer(runs):
    """§6.4 / Fig. 6.76c: "The change in battery SOC is less when load transfer is considered"."""
    soc = {k: sig(r, "SOC")[-1] for k, r in runs.items()}
    assert soc["transfer"] < soc["no_transfer"]


@pytest.mark.parametrize("which", list(SCENARIOS))
def test_energy_balance_closes(runs, which):
    """E_kin = ½ m_h v² + ½ J ω² (the rear wheel's rotation is in m_h), E_batt = q²/(2 C_b):
    E_kin(0) − E_kin(t) = ΔE_batt + D(t) (D the audit's dissipation: tyre, brake, winding, ESR,
    drag; nothing is supplied) at every grid point before the stop, to < 1e-6·E0 (the audit
    residual; measured 5e-4 J of 220.8 kJ). Measured: battery +18.26 kJ with load transfer,
    +23.16 kJ without; the friction brake takes most of the rest. The stop event then removes the
    last ≤ ½ (m_h + J/r_w²) v_stop²."""
    r = runs[which]
    car = Car(r)
    i = stop_index(r)
    v, w, q = sig(r, "body.f"), sig(r, "wheel.f"), sig(r, "battery.q")
    e_kin = 0.5 * car.m_h * v ** 2 + 0.5 * car.J_w * w ** 2
    e_bat = 0.5 * q ** 2 / car.C_b
    e0 = e_kin[0]
    assert e0 == pytest.approx(0.5 * car.m_h * V0 ** 2 + 0.5 * car.J_w * (V0 / car.r_w) ** 2, rel=1e-12)
    assert e0 == pytest.approx(220833.33, abs=0.01)
    d = sig(r, "audit.dissipated")
    assert sig(r, "audit.supplied")[-1] == 0.0
    balance = (e_kin[0] - e_kin) - (e_bat - e_bat[0]) - d
    assert np.abs(balance[:i]).max() < 1e-6 * e0
    gain = e_bat[-1] - e_bat[0]
    assert gain == pytest.approx({"transfer": 18.26e3, "no_transfer": 23.16e3}[which], rel=1e-3)
    assert np.abs(sig(r, "audit.residual")).max() < 1e-6 * e0  # the stop's reset is audit.reset
    removed = -sig(r, "audit.reset")[-1]
    assert 0.5 * car.m_h * car.v_stop ** 2 - 1e-6 * e0 <= removed <= 0.5 * (car.m_h + car.J_w / car.r_w ** 2) * car.v_stop ** 2 + 1e-6 * e0
    assert np.all(v[i:] == 0) and np.all(w[i:] == 0)
