"""PEM fuel cell (chapter §9.7-9.9; models/fuelcell/pemfc.yaml) against thermodynamics,
electrode kinetics and circuit relations written out here.

Data (tabulated, 298.15 K, 1 bar; written here, not read from the model):
    ΔfG°(H2O, l) = −237.141 kJ/mol, ΔfH°(H2O, l) = −285.830 kJ/mol   (NIST-JANAF, Chase 1998)
    S°: H2O(l) 69.95, H2(g) 130.68, O2(g) 205.152 J/(mol K)           (CODATA key values 1989)
    c_p: H2O(l) 75.33, H2(g) 28.84, O2(g) 29.38 J/(mol K)             (NIST WebBook / JANAF)
Nernst voltage of H2 + ½O2 -> H2O(l) with constant Δc_p (Eq. 6.157-6.160):
    ΔG(T) = ΔH(T) − T ΔS(T),  ΔH = ΔH° + Δc_p (T − T0),  ΔS = ΔS° + Δc_p ln(T/T0)
    E = −ΔG/(2F) + (RT/(2F)) ln(p_H2 p_O2^½)       (pressures in bar, p° = 1 bar)
and, as an empirical cross-check, Amphlett et al. (J. Electrochem. Soc. 142, 1995):
    E = 1.229 − 0.85e-3 (T − 298.15) + 4.3085e-5 T (ln p_H2 + ½ ln p_O2)   (p in atm).
Electrode laws (Eq. 6.140-6.141, n_e = 2):
    η_act = (2RT/(n_e F)) asinh(i/(2 i_0 A)),  η_conc = −(RT/(n_e F)) ln(1 − i/(i_L A)),
    η_ohm = i r/A;  double layer: τ = C_dl R_ct, R_ct = dη_act/di = (2RT/(n_e F))/sqrt(i² + (2 i_0 A)²).
"""
from __future__ import annotations

import numpy as np
import pytest

R, F, NE = 8.314462618, 96485.33212, 2.0
T0 = 298.15
DG0_TAB = -237141.0                     # J/mol, ΔfG°(H2O, l), NIST-JANAF
DH0 = -285830.0                         # J/mol, ΔfH°(H2O, l)
DS0 = 69.95 - 130.68 - 205.152 / 2      # J/(mol K)
DCP = 75.33 - 28.84 - 29.38 / 2         # J/(mol K)
P_H2 = P_O2 = 1.0                       # bar (the model's defaults)
A_CELL, I0_C, I0_A, I_L, R_OHM, C_DL = 100.0, 6.7e-5, 0.2, 1.6, 0.03, 0.03   # cm², A/cm², Ω cm², F/cm²
POL = "fuelcell/pemfc_polarisation.yaml"
STEP = "fuelcell/pemfc_load_step.yaml"
RS = ("act_a", "act_c", "conc", "ohm")
FIELDS = ("k_pa", "k_am", "k_mc", "k_cp", "fr_a", "fr_c", "cool_a", "cool_c", "rad_a", "rad_c")
# thermal capacities m c of the five nodes [J/K]: plates 54 g, electrodes 1 g graphite (710 J/(kg K)),
# membrane 1 g at 1100 J/(kg K)
MC = {"plate_a": 0.054 * 710, "an": 1e-3 * 710, "mem": 1e-3 * 1100, "ca": 1e-3 * 710, "plate_c": 0.054 * 710}
T_AMB, T_COOL = 298.15, 348.15


def v(r, name):
    return r.signal(name).values


def nernst(T):
    """E(T) from the tabulated Gibbs energy at T0, extended by Gibbs-Helmholtz with constant Δc_p."""
    dG = DG0_TAB + DCP * (T - T0) - T * (DS0 + DCP * np.log(T / T0)) + T0 * DS0
    return -dG / (NE * F) + R * T / (NE * F) * np.log(P_H2 * np.sqrt(P_O2))


def eta_act(i, T, i0):
    return 2 * R * T / (NE * F) * np.arcsinh(i / (2 * i0 * A_CELL))


def eta_conc(i, T):
    return -R * T / (NE * F) * np.log(1 - i / (I_L * A_CELL))


def level_ends(r):
    """Indices of the last output point of each current level of the staircase (4 s levels)."""
    t = r.time
    return [int(np.searchsorted(t, 4.0 * k - 0.01 + 1e-9)) for k in range(1, 15)]


def test_open_circuit_voltage(run_scenario):
    """At open circuit (t = 0, T = 353.15 K) V_cell is the Nernst voltage from the tabulated
    ΔfG°, to 0.1 mV (the tabulated ΔfG° and the ΔfH°, S° the model sums agree to 1 J/mol,
    5 µV; 0.1 mV leaves room for the last digits of the tabulated c_p). The chapter's 'around
    1.1 V' per cell (§9.7) is a round figure; the reversible voltage at 80 °C with pure
    gases at 1 bar is 1.183 V. Amphlett's empirical form agrees to 3 mV (its linear
    temperature term omits the Δc_p curvature, about 0.8 mV at 80 °C)."""
    r = run_scenario(POL)
    T = v(r, "ca.e")[0]
    assert T == pytest.approx(353.15, abs=1e-9)
    assert v(r, "i_load")[0] == 0.0
    ocv = v(r, "V_cell")[0]
    assert ocv == pytest.approx(nernst(T), abs=1e-4)
    assert 1.15 < ocv < 1.20
    amphlett = 1.229 - 0.85e-3 * (T - 298.15) + 4.3085e-5 * T * (np.log(P_H2 / 1.01325) + 0.5 * np.log(P_O2 / 1.01325))
    assert ocv == pytest.approx(amphlett, abs=3e-3)
    # at 298.15 K the same formula is exactly −ΔfG°/(2F) = 1.2290 V
    assert nernst(T0) == pytest.approx(-DG0_TAB / (NE * F), abs=1e-12)


def test_nernst_voltage_follows_temperature(run_scenario):
    """Along the whole run (the cell warms and cools by several kelvin) the model's reversible
    voltage is the direct computation at the recorded cathode temperature, to 0.1 mV (as above)."""
    r = run_scenario(POL)
    T = v(r, "ca.e")
    assert np.ptp(T) > 5.0                      # the check covers a real temperature range
    assert np.max(np.abs(v(r, "E_nernst") - nernst(T))) < 1e-4


def test_loss_laws_from_recorded_signals(run_scenario):
    """Each RS law holds at every output time against the formulas above, evaluated with the
    recorded currents and temperatures (relative 1e-9: float64 rounding of the same formula)."""
    r = run_scenario(POL)
    i = v(r, "i_load")
    for name, i0, T in (("act_a", I0_A, v(r, "an.e")), ("act_c", I0_C, v(r, "ca.e"))):
        i_f, eta = v(r, f"{name}.port.f"), v(r, f"{name}.port.e")
        np.testing.assert_allclose(eta_act(i_f, T, i0), eta, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(v(r, "conc.port.e"), eta_conc(i, v(r, "ca.e")), rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(v(r, "ohm.port.e"), i * R_OHM / A_CELL, rtol=1e-9, atol=1e-12)
    # the loop: V_cell = E − η_act,a − η_act,c − η_conc − η_ohm
    V = v(r, "E_nernst") - v(r, "dl_a.e") - v(r, "dl_c.e") - v(r, "conc.port.e") - v(r, "ohm.port.e")
    np.testing.assert_allclose(v(r, "V_cell"), V, rtol=0, atol=1e-9)


def test_polarisation_curve_at_stated_currents(run_scenario):
    """At the end of each 4 s level (the double layers settled: τ ≤ 0.2 s) the terminal voltage
    is the static curve E − η_act,a − η_act,c − η_conc − η_ohm evaluated here at the load
    current and the recorded temperatures, to 50 µV: the slow warming (≤ 0.2 K/s) keeps a
    capacitive current C dη/dt ≤ 3 F × 0.8 mV/K × 0.2 K/s ≈ 0.5 mA, which shifts η by
    R_ct × 0.5 mA ≤ 15 µV at 1 A and less above. The curve falls monotonically; at 1 A/cm²
    the cell gives about 0.8 V (typical of PEM cells, Larminie & Dicks §3.10)."""
    r = run_scenario(POL)
    ends = level_ends(r)
    i = v(r, "i_load")[ends]
    Ta, Tc = v(r, "an.e")[ends], v(r, "ca.e")[ends]
    static = nernst(Tc) - eta_act(i, Ta, I0_A) - eta_act(i, Tc, I0_C) - eta_conc(i, Tc) - i * R_OHM / A_CELL
    V = v(r, "V_cell")[ends]
    assert list(i) == [0, 1, 2, 5, 10, 20, 40, 60, 80, 100, 120, 140, 150, 155]
    np.testing.assert_allclose(V, static, rtol=0, atol=5e-5)
    assert np.all(np.diff(V) < 0)
    k100 = int(np.argmin(np.abs(i - 100.0)))
    assert 0.75 < V[k100] < 0.85
    # the losses one by one at 1 A/cm²: cathode activation dominates, then ohmic and anode,
    # concentration smallest below 0.6 i_L (the order the chapter reports for the SOFC, Fig. 6.100)
    losses = {n: v(r, s)[ends][k100] for n, s in (("act_c", "dl_c.e"), ("act_a", "dl_a.e"),
                                                   ("ohm", "ohm.port.e"), ("conc", "conc.port.e"))}
    assert losses["act_c"] > losses["act_a"] > losses["conc"]
    assert losses["act_c"] > losses["ohm"] > losses["conc"]


def test_double_layer_time_constant(run_scenario):
    """After the 50 -> 55 A step each double-layer voltage relaxes as exp(−t/τ) with
    τ = C_dl R_ct(55 A) at T_op. Fitted over 2τ..6τ after the step, where the remaining
    deviation is below 14 % of the 0.3-3 mV jump, so that R_ct varies by less than 0.5 % over
    the window: 2 % tolerance. The terminal voltage drops at once by R_ohm Δi + Δη_conc."""
    r = run_scenario(STEP)
    t = r.time
    T = 353.15
    assert np.max(np.abs(v(r, "ca.e") - T)) < 1e-5          # isothermal scenario
    t_s = 0.02
    for name, i0, node in (("dl_c", I0_C, "ca.e"), ("dl_a", I0_A, "an.e")):
        tau = C_DL * A_CELL * (2 * R * T / (NE * F)) / np.sqrt(55.0 ** 2 + (2 * i0 * A_CELL) ** 2)
        eta = v(r, f"{name}.e")
        # the electrodes warm by a few µK over the run: the end value at the recorded temperature
        eta_inf = eta_act(55.0, v(r, node)[-1], i0)
        assert eta[-1] == pytest.approx(eta_inf, abs=1e-9)
        assert eta[0] == pytest.approx(eta_act(50.0, T, i0), abs=1e-9)
        w = (t > t_s + 2 * tau) & (t < t_s + 6 * tau)
        slope = np.polyfit(t[w] - t_s, np.log(eta_inf - eta[w]), 1)[0]
        assert -1 / slope == pytest.approx(tau, rel=0.02), name
        assert 0.5e-3 < tau < 5e-3
    k = int(np.searchsorted(t, t_s))              # first point after the step
    dV = v(r, "V_cell")[k - 1] - v(r, "V_cell")[k]
    jump = R_OHM / A_CELL * 5.0 + eta_conc(55.0, T) - eta_conc(50.0, T)
    # within one output interval (20 µs) the two double layers charge by Δi/C each, at most 70 µV
    assert jump < dV < jump + 2 * 5.0 / (C_DL * A_CELL) * (t[k] - t[k - 1]) + 1e-9


@pytest.mark.parametrize("scenario", [POL, STEP])
def test_second_law(run_scenario, scenario):
    """Every RS element passes its power e·f to the heat port as T·Ṡ (relative 1e-9) and
    that power is ≥ 0 at every output time; every conduction, convection and radiation field
    conserves the heat it carries (e_a f_a + e_b f_b = 0 to 1e-9 W) and produces entropy
    −(f_a + f_b) ≥ 0 (to 1e-12 W/K, rounding of a difference of two flows)."""
    r = run_scenario(scenario)
    for name in RS:
        p = v(r, f"{name}.port.e") * v(r, f"{name}.port.f")
        TS = v(r, f"{name}.heat.e") * v(r, f"{name}.heat.f")
        np.testing.assert_allclose(TS, p, rtol=1e-9, atol=1e-12)
        assert np.all(p >= -1e-12), name
    for name in FIELDS:
        fa, fb = v(r, f"{name}.a.f"), v(r, f"{name}.b.f")
        ea, eb = v(r, f"{name}.a.e"), v(r, f"{name}.b.e")
        assert np.max(np.abs(ea * fa + eb * fb)) < 1e-9, name
        assert np.all(-(fa + fb) >= -1e-12), name


def _cumtrapz(y, t):
    return np.concatenate(([0.0], np.cumsum(0.5 * (y[1:] + y[:-1]) * np.diff(t))))


def test_thermal_energy_balance(run_scenario):
    """Heat generated (overvoltage losses e·f of the RS elements and the reversible heat
    −TΔS·J with ΔS and J = i/(2F) computed here) = heat stored Σ m c (T − T(0)) + heat
    out to the ambient and the coolant, at every output time. Trapezoidal integration on the
    10 ms grid of signals that are smooth except at the staircase corners: tolerance 1e-4 of
    the heat generated. Also the first law of the whole cell, −ΔH J = V i + heat generated + double-layer power,
    to 1e-9 (relative), with the power charging the double layers η (i − i_F) added."""
    r = run_scenario(POL)
    t, i, Tc = r.time, v(r, "i_load"), v(r, "ca.e")
    J = i / (NE * F)
    dS = DS0 + DCP * np.log(Tc / T0) + R * np.log(P_H2 * np.sqrt(P_O2))
    q_rev = -Tc * dS * J
    q_loss = sum(v(r, f"{n}.port.e") * v(r, f"{n}.port.f") for n in RS)
    q_gen = q_loss + q_rev
    stored = sum(m_c * (v(r, f"{n}.e") - v(r, f"{n}.e")[0]) for n, m_c in MC.items())
    q_out = -(T_AMB * (v(r, "fr_a.b.f") + v(r, "fr_c.b.f") + v(r, "rad_a.b.f") + v(r, "rad_c.b.f"))
              + T_COOL * (v(r, "cool_a.b.f") + v(r, "cool_c.b.f")))
    gen, out = _cumtrapz(q_gen, t), _cumtrapz(q_out, t)
    scale = np.max(np.abs(gen))
    assert scale > 1e3                                     # kJ of heat over the run
    assert np.max(np.abs(gen - stored - out)) < 1e-4 * scale
    dH = DH0 + DCP * (Tc - T0)
    p_dl = sum(v(r, f"dl_{k}.e") * (i - v(r, f"act_{k}.port.f")) for k in "ac")   # charging the double layers
    np.testing.assert_allclose(-dH * J, v(r, "V_cell") * i + q_gen + p_dl, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(v(r, "Q_gen"), q_gen, rtol=1e-9, atol=1e-9)


def test_energy_audit_and_pseudo_part(run_scenario, generated):
    """The true part (chemistry, electricity, heat) closes in bgc's own audit to 1e-9 of the
    energy supplied; the gas-supply bonds (p in bar, D in m³/s, Eq. 6.153) are pseudo and left
    out of it. Their volume flow is D = J·10⁻⁵ R T/p (Eq. 6.153), checked here."""
    for sc in (POL, STEP):
        eb = run_scenario(sc).energy_balance
        assert eb is not None and abs(eb["relative_residual"]) < 1e-6
    assert abs(run_scenario(POL).energy_balance["relative_residual"]) < 1e-9
    r = run_scenario(POL)
    J = v(r, "i_load") / (NE * F)
    np.testing.assert_allclose(v(r, "D_H2.f"), J * 1e-5 * R * v(r, "ca.e") / P_H2, rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(v(r, "D_O2.f"), J / 2 * 1e-5 * R * v(r, "ca.e") / P_O2, rtol=1e-9, atol=1e-15)
