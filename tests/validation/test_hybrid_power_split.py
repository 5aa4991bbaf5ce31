"""Power-split hybrid (models/hybrid/power_split_hybrid.yaml; chapter §7, Figs. 6.81b-6.82) on
the first 200 s of the WLTC class 3 cycle (power_split_hybrid_wltc.yaml, marked slow) and on
its first 40 s (power_split_hybrid_wltc_40s.yaml, unmarked), against:

* the energy audit: engine shaft work ∫τ_e ω_e dt = Δ(kinetic energy) + Δ(battery energy) +
  Δ(other stored: damper spring, winding inductances) + losses (windings, battery resistance,
  friction brakes, rolling and aero resistance, damper and carrier drag), the stored energies
  and the loss powers written in the test from the element laws (check_energy_audit);
* Willis' relation (Eq. 6.92) with the tooth counts and the speeds recorded on the three shafts
  (ring speed from the vehicle speed through the final drive: rigid rolling);
* the state-of-charge window of the energy management and the speed-trace tolerance of the
  WLTP (UN GTR No. 15: ±2 km/h, the trace band drivers must keep);
* the energy management's rules: regeneration while braking, engine torque on the operating
  line when it runs, MG1 holding the engine speed, feasible inverter modulation (|d| < 1).
"""
from __future__ import annotations

import numpy as np
import pytest

NS, NR = 30.0, 78.0
T_C = 0.05
FULL = "hybrid/power_split_hybrid_wltc.yaml"
SHORT = "hybrid/power_split_hybrid_wltc_40s.yaml"


def sig(r, name):
    return r.signal(name).values


def par(r):
    return {k: v for k, (v, _) in r.parameters.items()}


@pytest.fixture(scope="module")
def short(run_scenario):
    return run_scenario(SHORT)


@pytest.fixture(scope="module")
def full(run_scenario):
    return run_scenario(FULL)


def held_quadrature(r, power):
    """∫ power dt by the trapezoidal rule on the output grid, which contains every controller
    sample. A held command jumps at a sample and the value recorded there is the one just
    after it; on an interval ending at a sample the value just before is extrapolated
    linearly from the two previous points instead."""
    t, p = r.time, power
    right = p[1:].copy()
    at_sample = np.isclose(t / T_C, np.round(t / T_C), rtol=0, atol=1e-9)
    j = np.flatnonzero(at_sample[1:])
    j = j[j >= 1]
    right[j] = 2 * p[j] - p[j - 1]
    return float(np.sum(np.diff(t) * (p[:-1] + right) / 2))


def energy_terms(r):
    """Every term of the audit from the recorded signals and the model's parameters: stored
    energies from the states (exact), powers from the element laws written here."""
    p = par(r)
    m_eff = p["m_v"] + 2 * p["J_w"] / p["r_w"] ** 2 + p["J_m"] * (p["k_red"] * p["i_fd"] / p["r_w"]) ** 2
    v, w_e, w_g = sig(r, "car.f"), sig(r, "engine.f"), sig(r, "mg1.f")
    i1, i2, q = sig(r, "l_1.f"), sig(r, "l_2.f"), sig(r, "pack.cell.q")
    kin = 0.5 * m_eff * v ** 2 + 0.5 * p["J_e"] * w_e ** 2 + 0.5 * p["J_g"] * w_g ** 2
    V0, Cb = p["pack.V_0"], p["pack.C_b"]
    batt = V0 * q + q ** 2 / (2 * Cb)
    other = 0.5 * p["K_d"] * sig(r, "damper.q") ** 2 + 0.5 * p["L_1"] * i1 ** 2 + 0.5 * p["L_2"] * i2 ** 2
    w_w = v / p["r_w"]
    half_brake = 0.5 * sig(r, "tau_brk") * w_w ** 2 / np.sqrt(w_w ** 2 + p["w_eps"] ** 2)
    losses = {
        "r_1": p["R_1"] * i1 ** 2,                                   # MG1 winding
        "r_2": p["R_2"] * i2 ** 2,                                   # MG2 winding
        "pack.r_i": p["pack.R_i"] * sig(r, "pack.r_i.f") ** 2,      # battery resistance
        "brake_1": half_brake, "brake_2": half_brake,                # friction brakes
        "roll": p["f_r"] * p["m_v"] * p["g"] * np.tanh(v / p["v_eps"]) * v,
        "aero": p["c_a"] * np.abs(v) ** 3,
        "damper_r": p["R_d"] * sig(r, "damper.f") ** 2,
        "eng_drag": p["b_e"] * w_e ** 2,
    }
    return {"shaft power": sig(r, "eng_lag") * w_e, "kinetic": kin, "battery": batt,
            "other stored": other, "losses": losses}


def check_energy_audit(r):
    """(1) Each power of the audit, written here from the element laws, equals bgc's recorded
    power at every output time (rounding, 1e-9 relative). (2) bgc's integrals of the supplied
    (engine shaft) and dissipated energy, computed alongside the states, close with the stored
    energies computed here from the states: shaft work = Δkinetic + Δbattery + Δother stored +
    losses to 1e-6 of the shaft work (the solver's rtol). (3) The trapezoidal quadrature of the
    recorded shaft power on the 25 ms grid agrees with bgc's integral to 1e-4, and the quadrature
    of the losses to 2e-2: after each command the currents settle within 0.25 ms
    (L/(R + k_c)), which the output grid does not resolve."""
    e = energy_terms(r)
    for name, power in e["losses"].items():
        got = sig(r, f"power.{name}")
        assert np.abs(got - power).max() <= 1e-9 * max(np.abs(power).max(), 1.0), name
    np.testing.assert_allclose(sig(r, "power.eng_src"), e["shaft power"], rtol=1e-12, atol=1e-9)
    audit = {k: float(sig(r, f"audit.{k}")[-1]) for k in ("supplied", "dissipated")}
    stored = {k: float(e[k][-1] - e[k][0]) for k in ("kinetic", "battery", "other stored")}
    shaft = audit["supplied"]
    assert shaft > 1e5
    assert abs(shaft - sum(stored.values()) - audit["dissipated"]) < 1e-6 * shaft
    quad_shaft = held_quadrature(r, e["shaft power"])
    quad_losses = {k: held_quadrature(r, x) for k, x in e["losses"].items()}
    assert quad_shaft == pytest.approx(shaft, rel=1e-4)
    assert sum(quad_losses.values()) == pytest.approx(audit["dissipated"], rel=2e-2)
    report = {"engine shaft work": shaft, **{f"change of {k}": v for k, v in stored.items()},
              "losses (audit)": audit["dissipated"], **{f"  {k}": v for k, v in quad_losses.items()},
              "fuel energy": float(sig(r, "fuel_energy")[-1])}
    print("\n".join(f"{k:28s} {v:12.1f} J" for k, v in report.items()))
    return report


def check_willis(r):
    p = par(r)
    w_s = sig(r, "mg1.f")
    w_c = sig(r, "engine.f") - sig(r, "damper.f")          # carrier = engine − damper twist rate
    w_r = p["i_fd"] * sig(r, "car.f") / p["r_w"]             # ring from the vehicle (rigid rolling)
    scale = NR * max(np.abs(w_s).max(), np.abs(w_c).max(), np.abs(w_r).max())
    assert np.abs(NS * w_s + NR * w_r - (NS + NR) * w_c).max() < 1e-11 * scale
    assert np.abs(w_s - w_c).max() > 50.0                   # the members really turn differently


def check_tracking(r, tol):
    err = np.abs(sig(r, "car.f") - sig(r, "v_ref"))
    assert err.max() < tol, err.max()
    return err.max()


def mid_sample(r):
    """Output times halfway between controller samples (the grid has 25 ms, the ECU 50 ms):
    there the currents have long settled to the commands of the last sample."""
    t = r.time
    return ~np.isclose(t / T_C, np.round(t / T_C), rtol=0, atol=1e-9)


def check_rules(r):
    p = par(r)
    t = r.time
    mid = mid_sample(r)
    on, v = sig(r, "eng_on"), sig(r, "car.f")
    tm, brk = sig(r, "tau_m"), sig(r, "tau_brk")
    # regeneration: on the decelerations (cycle speed falling by more than 0.5 m/s², engine
    # off) MG2 brakes (negative torque) and the battery charges
    a_ref = np.gradient(sig(r, "v_ref"), t)
    braking = (a_ref < -0.5) & (v > 2 * p["v_fade"]) & (on < 0.5) & mid
    assert braking.sum() > 20
    assert np.all(tm[braking] < 0)
    assert np.all(sig(r, "pack.r_i.f")[braking] > 0)          # charging current
    # the friction brakes work only where regeneration fades (low speed) or to hold the car
    assert np.all(brk[v > 2 * p["v_fade"]] < 1e-9)
    # engine on its operating line: where it has run for 2 s and its speed reference has not
    # changed for 0.5 s, MG1 holds the engine speed within 5 % of the reference (the PI loop
    # settles in about 0.4 s, 2/ω_n with ω_n = 5 rad/s)
    w_ref = sig(r, "w_e_ref")
    held = np.array([k >= 20 and np.ptp(w_ref[k - 20:k + 1]) == 0 for k in range(len(t))])
    steady_on = (on > 0.5) & (np.convolve(on, np.ones(80), mode="full")[: len(on)] >= 80) & held
    assert steady_on.sum() > 10
    np.testing.assert_allclose(sig(r, "engine.f")[steady_on], sig(r, "w_e_ref")[steady_on], rtol=0.05)
    assert np.all(sig(r, "engine.f")[on < 0.5] < p["w_idle"] + 50)      # off: brought down
    # the machines deliver their held commands (the inverters' current loop), at mid-sample
    # within 8 N·m (MG1) and 4 N·m (MG2). The error comes from the bus voltage drifting from
    # the held V_hold during a sample, which the loop gain k_c only partly rejects; it is
    # largest while MG1 spins the engine up.
    for real, cmd, tol in (("tau_g", "tau_g_cmd", 8.0), ("tau_m", "tau_m_cmd", 4.0)):
        err = np.abs(sig(r, real) - sig(r, cmd))[mid]
        print(f"{real}: largest deviation from the command {err.max():.2f} N*m")
        assert err.max() < tol, (real, err.max())
    # feasible inverter modulation
    assert np.abs(sig(r, "d_1")).max() < 1.0 and np.abs(sig(r, "d_2")).max() < 1.0


def test_short_energy_audit_closes(short):
    """The audit of check_energy_audit over the first 40 s."""
    check_energy_audit(short)


def test_short_willis_tracking_soc_and_rules(short):
    """Willis to rounding; speed within the WLTP trace tolerance ±2 km/h (0.556 m/s; the PI
    speed follower keeps it within 0.11 m/s, measured); SOC inside [SOC_low, SOC_hi]."""
    p = par(short)
    check_willis(short)
    check_tracking(short, 2 / 3.6)
    soc = sig(short, "pack.soc")
    assert p["SOC_low"] <= soc.min() and soc.max() <= p["SOC_hi"]
    check_rules(short)


@pytest.mark.slow
def test_full_cycle(full):
    """The 200 s segment: the same checks over the whole run, and the balance of the cycle."""
    p = par(full)
    e = check_energy_audit(full)
    check_willis(full)
    check_tracking(full, 2 / 3.6)
    soc = sig(full, "pack.soc")
    assert p["SOC_low"] <= soc.min() and soc.max() <= p["SOC_hi"]
    check_rules(full)
    assert e["fuel energy"] > e["engine shaft work"] > 0
