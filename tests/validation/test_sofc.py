"""SOFC cell as a true bond graph (chapter §9.5.3–9.5.4; models/fuelcell/sofc_cell.yaml)
against electrochemistry and thermodynamics written out here.

    V_r = −ΔG/(n_e F),  −ΔG = μ_H2 + ½ μ_O2 − μ_H2O   (molar; Eq. 6.130–6.132)
    Nernst: V_r = −ΔfG°_H2O(T)/(2F) + (R T/(2F)) ln(p_H2 p_O2^½/(p_H2O p°^½))
    η = (R T_M/(2F)) (2 asinh(j/(2 i0_an)) + 2 asinh(j/(2 i0_ca)) − ln(1 − j/i_L)) + j R_ohm
    T_M Ṡ_PL = η i,   ṁ_H2 = i M_H2/(2F), ṁ_O2 = i M_O2/(4F), ṁ_H2O = i M_H2O/(2F)

ΔfG°_H2O from the NIST-JANAF tables (Chase 1998, table H-064): −192.590 kJ/mol at 1000 K,
−187.033 kJ/mol at 1100 K. Species data (NASA-7, GRI-Mech 3.0) are copied here, not read
from the model files.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from bgc.api import check_model

RG, F, P_STD, T_REF = 8.314462618, 96485.33212, 1.0e5, 1073.15
I0_AN, I0_CA, I_L, R_OHM, AREA = 0.65, 0.25, 10.0, 0.68, 100.0      # A/cm², Ω cm², cm²
M = {"H2": 2.016e-3, "H2O": 18.015e-3, "O2": 31.998e-3, "N2": 28.014e-3}
NASA_HIGH = {
    "H2": (3.33727920e+00, -4.94024731e-05, 4.99456778e-07, -1.79566394e-10, 2.00255376e-14,
           -9.50158922e+02, -3.20502331e+00),
    "H2O": (3.03399249e+00, 2.17691804e-03, -1.64072518e-07, -9.70419870e-11, 1.68200992e-14,
            -3.00042971e+04, 4.96677010e+00),
    "O2": (3.28253784e+00, 1.48308754e-03, -7.57966669e-07, 2.09470555e-10, -2.16717794e-14,
           -1.08845772e+03, 5.45323129e+00),
    "N2": (2.92664000e+00, 1.48797680e-03, -5.68476000e-07, 1.00970380e-10, -6.75335100e-15,
           -9.22797700e+02, 5.98052800e+00),
}
JANAF_DFG_H2O = {1000.0: -192590.0, 1100.0: -187033.0}      # J/mol
MODEL = "fuelcell/sofc_cell.yaml"
STEADY, STEP = "fuelcell/sofc_cell_steady.yaml", "fuelcell/sofc_cell_current_step.yaml"


def cp(sp, T=T_REF):
    a = NASA_HIGH[sp]
    return RG / M[sp] * (a[0] + a[1] * T + a[2] * T**2 + a[3] * T**3 + a[4] * T**4)


def h(sp, T=T_REF):
    a = NASA_HIGH[sp]
    return RG / M[sp] * T * (a[0] + a[1] * T / 2 + a[2] * T**2 / 3 + a[3] * T**3 / 4 + a[4] * T**4 / 5 + a[5] / T)


def s(sp, T=T_REF):
    a = NASA_HIGH[sp]
    return RG / M[sp] * (a[0] * math.log(T) + a[1] * T + a[2] * T**2 / 2 + a[3] * T**3 / 3 + a[4] * T**4 / 4 + a[6])


def R(sp):
    return RG / M[sp]


def mu_const_cp(sp, T, p):
    """μ [J/kg] of the constant-c_p ideal gas at T and partial pressure p (reference T_REF)."""
    return h(sp) + cp(sp) * (T - T_REF) - T * (s(sp) + cp(sp) * np.log(T / T_REF) - R(sp) * np.log(p / P_STD))


def gas_state(V, T, parts):
    m, S = [], 0.0
    for sp, p in parts:
        mi = p * V / (R(sp) * T)
        S += mi * (s(sp) + cp(sp) * math.log(T / T_REF) - R(sp) * math.log(p / P_STD))
        m.append(mi)
    return [V, S, m[0], m[1]]


def model_state(mod, T, p_an, x_H, p_ca, x_O):
    x = np.zeros(len(mod.STATES))
    V = 5.0e-6
    for side, vals in (("an", gas_state(V, T, (("H2", p_an * x_H), ("H2O", p_an * (1 - x_H))))),
                       ("ca", gas_state(V, T, (("O2", p_ca * x_O), ("N2", p_ca * (1 - x_O)))))):
        for port, v in zip(("V", "S", "m1", "m2"), vals):
            x[mod.STATES.index(f"{side}.gas.{port}.q")] = v
    for solid, mc in (("C_M", 0.0295 * 600.0), ("C_I1", 0.154 * 600.0), ("C_I2", 0.154 * 600.0)):
        x[mod.STATES.index(f"{solid}.mass.q")] = mc * math.log(T / T_REF)
    return x


def signals_at(mod, x, i_load=30.0):
    u = np.array([i_load, 1.0, 1.0, 1.0, 1.0])[:, None]
    sig = mod.signals(np.array([0.0]), x[:, None], u, mod.PARAMETER_DEFAULTS)
    return {k: float(np.asarray(v).ravel()[0]) for k, v in sig.items()}


def test_all_storage_in_integral_causality_without_algebraic_loops():
    """§9.5.3: "All the storage elements … are in integral causality … no algebraic or
    causal loops" — confirmed by bgc check on the model."""
    from tests.validation.conftest import MODELS
    doc = check_model(MODELS / MODEL).to_json()
    assert doc["valid"] and not doc["errors"]
    assert doc["derivative_causality"] == [] and doc["algebraic_loops"] == []
    assert sorted(doc["integral_causality"]) == sorted(["an.gas", "ca.gas", "C_M.mass", "C_I1.mass", "C_I2.mass"])
    assert len(doc["states"]) == 11


@pytest.mark.parametrize("T", [1073.15, 1100.0])
@pytest.mark.parametrize("p, x_H, x_O", [(1.0e5, 0.5, 0.21), (1.0e5, 0.9409, 0.21), (3.0e5, 0.194, 0.1887)])
def test_nernst_voltage_against_tabulated_gibbs_energy(generated, T, p, x_H, x_O):
    """The model's V_r at a prescribed uniform state against the Nernst equation with
    ΔfG° interpolated linearly in the JANAF table. Tolerance 0.3 mV (58 J/mol): NASA-7 vs
    JANAF ≤ 25 J/mol, linear interpolation ≤ ΔC_p·(50 K)²/(2T) ≈ 8 J/mol, the model's
    constant c_p 27 K from T_ref ≤ 3 J/mol."""
    mod = generated(MODEL)
    sig = signals_at(mod, model_state(mod, T, p, x_H, p, x_O), i_load=0.0)
    dfg = np.interp(T, list(JANAF_DFG_H2O), list(JANAF_DFG_H2O.values()))
    pH, pW, pO = p * x_H, p * (1 - x_H), p * x_O
    E = -dfg / (2 * F) + RG * T / (2 * F) * math.log(pH * math.sqrt(pO) / (pW * math.sqrt(P_STD)))
    assert sig["V_r"] == pytest.approx(E, abs=3e-4)
    assert sig["V_cell"] == pytest.approx(sig["V_r"], abs=1e-12)     # no current, no loss


def test_nernst_voltage_from_the_recorded_potentials(run_scenario):
    """Eq. 6.130–6.132 along the runs: V_r = (M_H μ_H + ½ M_O μ_O − M_W μ_W)/(2F) with μ
    written here from the recorded channel temperatures and partial pressures (anode
    species at T_an, O2 at T_ca); to 1e-9 relative (rounding of μ ~ 1e7 J/kg)."""
    for sc in (STEADY, STEP):
        r = run_scenario(sc)
        g = lambda n: r.signal(n).values
        Ta, Tc = g("an.T_gas"), g("ca.T_gas")
        mdG = (M["H2"] * mu_const_cp("H2", Ta, g("an.p1")) + 0.5 * M["O2"] * mu_const_cp("O2", Tc, g("ca.p1"))
               - M["H2O"] * mu_const_cp("H2O", Ta, g("an.p2")))
        assert np.allclose(g("V_r"), mdG / (2 * F), rtol=1e-9)


def test_overvoltage_laws_and_their_entropy(run_scenario):
    """From the recorded current and MEA temperature: η of Eq. 6.141 (the asinh activation
    laws, ohmic, η_conc = −(R T/(n_e F)) ln(1 − i/i_L)) to 1e-12 relative, each loss signal
    equal to its closed form, and T_M·Ṡ_PL = η·i (Eq. 6.142) to 1e-12 relative."""
    for sc in (STEADY, STEP):
        r = run_scenario(sc)
        g = lambda n: r.signal(n).values
        i, TM = g("eta.port.f"), g("eta.heat.e")
        j = i / AREA
        b = RG * TM / (2 * F)
        act_an, act_ca = b * 2 * np.arcsinh(0.5 * j / I0_AN), b * 2 * np.arcsinh(0.5 * j / I0_CA)
        conc, ohm = -b * np.log(1 - j / I_L), j * R_OHM
        assert np.allclose(g("eta_act_an"), act_an, rtol=1e-12)
        assert np.allclose(g("eta_act_ca"), act_ca, rtol=1e-12)
        assert np.allclose(g("eta_conc"), conc, rtol=1e-12)
        assert np.allclose(g("eta_ohm"), ohm, rtol=1e-12)
        eta = g("eta.port.e")
        assert np.allclose(eta, act_an + act_ca + conc + ohm, rtol=1e-12)
        assert np.allclose(TM * g("eta.heat.f"), eta * i, rtol=1e-12)
        assert np.allclose(g("V_cell"), g("V_r") - eta, rtol=1e-12)
    r = run_scenario(STEP)
    i = r.signal("eta.port.f").values
    assert i[0] == pytest.approx(30.0) and i[-1] == pytest.approx(33.0)


def test_hand_evaluation_of_the_losses_at_stated_currents(generated):
    """η at 0.3 and 1.0 A/cm², 1073.15 K, evaluated by hand: RT/F = 0.092476 V;
    0.3 A/cm²: act_an 0.092476·asinh(0.2308) = 0.021152 V, act_ca 0.092476·asinh(0.6)
    = 0.052599 V, ohmic 0.204 V, conc 0.046238·0.030459 = 0.001408 V (1e-5 V: rounding of
    the hand values)."""
    mod = generated(MODEL)
    sig = signals_at(mod, model_state(mod, T_REF, 1.0e5, 0.9409, 1.0e5, 0.21), i_load=30.0)
    assert sig["eta_act_an"] == pytest.approx(0.021152, abs=1e-5)
    assert sig["eta_act_ca"] == pytest.approx(0.052599, abs=1e-5)
    assert sig["eta_ohm"] == pytest.approx(0.204, abs=1e-12)
    assert sig["eta_conc"] == pytest.approx(0.001408, abs=1e-5)


def test_every_resistive_field_produces_entropy(run_scenario):
    """Second law at every output time: conduction/convection fields (Eq. 6.143), the four
    convection fields of the valves (Eq. 6.125) and the overvoltage RS (Ṡ_PL) produce
    entropy ≥ 0. The reaction-entropy transfer is not a dissipator; its imbalance
    (T_ch/T_M − 1)·Ṡ is reported and stays below 5 % of Ṡ_PL."""
    for sc in (STEADY, STEP):
        r = run_scenario(sc)
        g = lambda n: r.signal(n).values
        for f in ("cv1", "cv2", "cv3", "cv4", "env1", "env2", "ai", "ao", "ci", "co"):
            assert np.all(g(f"{f}.S_gen") >= 0.0), f
        assert np.all(g("S_PL") > 0.0)
        assert np.all(np.abs(g("S_rx_imbalance")) < 0.05 * g("S_PL"))


def test_reaction_mass_flows_and_species_balances(run_scenario):
    """Eq. 6.135: ṁ_H2 = i M_H2/(2F), ṁ_O2 = i M_O2/(4F), ṁ_H2O = i M_H2O/(2F) (1e-12), mass
    conserved by the reaction (M_H2 + M_O2/2 = M_H2O, 1e-12). At the end of the steady run,
    every species is balanced (inflow − outflow ± reaction = 0 to 1e-6 of the inflow) and the
    elements H, O, N entering equal those leaving (1e-6)."""
    r = run_scenario(STEADY)
    g = lambda n: r.signal(n).values
    i = g("i_cell")
    mH, mO, mW = g("mH_r"), g("mO_r"), g("mW_r")
    assert np.allclose(mH, i * M["H2"] / (2 * F), rtol=1e-12)
    assert np.allclose(mO, i * M["O2"] / (4 * F), rtol=1e-12)
    assert np.allclose(mW, i * M["H2O"] / (2 * F), rtol=1e-12)
    assert np.allclose(mH + mO, mW, rtol=1e-12)
    inflow = {k: g(f"{v}.conv.{p}_b.f") * -1 for k, (v, p) in
              {"H2": ("ai", "m1"), "H2O": ("ai", "m2"), "O2": ("ci", "m1"), "N2": ("ci", "m2")}.items()}
    outflow = {k: g(f"{v}.conv.{p}_a.f") for k, (v, p) in
               {"H2": ("ao", "m1"), "H2O": ("ao", "m2"), "O2": ("co", "m1"), "N2": ("co", "m2")}.items()}
    react = {"H2": -mH, "H2O": mW, "O2": -mO, "N2": 0.0 * mH}
    for k in M:
        res = inflow[k][-1] - outflow[k][-1] + react[k][-1]
        assert abs(res) < 1e-6 * inflow[k][-1], k
    atoms = {"H": {"H2": 2, "H2O": 2}, "O": {"H2O": 1, "O2": 2}, "N": {"N2": 2}}
    for el, comp in atoms.items():
        n_in = sum(k_ * inflow[sp][-1] / M[sp] for sp, k_ in comp.items())
        n_out = sum(k_ * outflow[sp][-1] / M[sp] for sp, k_ in comp.items())
        assert n_out == pytest.approx(n_in, rel=1e-6), el
    assert g("FU")[-1] == pytest.approx(0.80, abs=0.005) and g("OU")[-1] == pytest.approx(0.125, abs=0.002)


SOURCES = ("fs_T", "fs_H", "fs_W", "fx_T", "fx_H", "fx_W", "as_T", "as_O", "as_N", "ax_T", "ax_O", "ax_N",
           "rigid_an", "rigid_ca", "load", "T_surr")
STORES = tuple(f"{s}.gas.{p}" for s in ("an", "ca") for p in ("V", "S", "m1", "m2")) + \
    ("C_M.mass", "C_I1.mass", "C_I2.mass")


def energy(g):
    """Total energy written here: Σ m_i (h_i(T_ref) − c_pi T_ref + c_vi T) of both gases and
    m c (T − T_0) of the MEA and interconnects [J]."""
    E = 0.0
    for side, sps in (("an", ("H2", "H2O")), ("ca", ("O2", "N2"))):
        T = g(f"{side}.T_gas")
        for sp, k in zip(sps, ("m1", "m2")):
            E = E + g(f"{side}.gas.{k}.q") * (h(sp) - cp(sp) * T_REF + (cp(sp) - R(sp)) * T)
    for solid, mc in (("C_M", 0.0295 * 600.0), ("C_I1", 0.154 * 600.0), ("C_I2", 0.154 * 600.0)):
        E = E + mc * (g(f"{solid}.T") - T_REF)
    return E


def test_energy_audit_closes(run_scenario):
    """True bond graph: the power entering the stores equals the power of the sources at
    every output time (to 1e-9 of the gross power Σ|e f|, ~1e3 W: rounding), and the
    energy written here changes by ∫ source power. Integrated check on the output grid
    from t = 10 s (after the step's gas transients, τ < 1 s): trapezoid error on the slow
    thermal drift is below 1e-6 of the gross energy through the cell, tolerance 1e-5."""
    for sc in (STEADY, STEP):
        r = run_scenario(sc)
        g = lambda n: r.signal(n).values
        src = np.array([g(f"{s}.e") * g(f"{s}.f") for s in SOURCES])
        sto = np.array([g(f"{s}.e") * g(f"{s}.f") for s in STORES])
        gross = np.abs(src).sum(axis=0)
        assert np.all(np.abs(src.sum(axis=0) - sto.sum(axis=0)) <= 1e-9 * gross)
        t = r.signal("V_r").time if hasattr(r.signal("V_r"), "time") else r.time
        k = np.searchsorted(t, 10.0)
        E = energy(g)
        supplied = np.trapezoid(src.sum(axis=0)[k:], t[k:])
        assert E[-1] - E[k] == pytest.approx(supplied, abs=1e-5 * np.trapezoid(gross[k:], t[k:]))


def test_current_step_response(run_scenario):
    """After the step 30 → 33 A the cell voltage falls at once by Δη (ohmic 0.0204 V plus
    the activation and concentration increments) and further as the anode depletes (FU
    rises); the anode–cathode pressure difference stays below 1 kPa."""
    r = run_scenario(STEP)
    g = lambda n: r.signal(n).values
    t = r.signal("V_r").time if hasattr(r.signal("V_r"), "time") else r.time
    before, after = np.searchsorted(t, 4.9) - 1, np.searchsorted(t, 5.6)   # t = 4.5 s and 6.0 s
    assert g("V_cell")[after] < g("V_cell")[before] - 0.02
    assert g("FU")[-1] > g("FU")[before] + 0.05
    assert np.max(np.abs(g("dp_an_ca"))) < 1000.0


def test_static_characteristics_have_the_shapes_the_chapter_describes(tmp_path):
    """§9.5.4 (Figs. 6.99–6.100, lost): V_r falls with FU and rises with pressure; at 1073 K,
    1 bar, undepleted air and FU 0.03 the ohmic and activation losses are the major ones,
    the concentration loss the smallest, and the voltage reaches zero well before
    i_L = 10 A/cm². Open-circuit voltage by hand: −ΔfG°/(2F) at 1073.15 K from the JANAF
    interpolation, 188.525 kJ/mol → 0.9770 V, plus (RT/2F) ln(x_H2 x_O2^½/x_H2O) with
    x_H2 = 0.97·0.97 = 0.9409: 0.046238·ln(7.296) = 0.0919 V → 1.0689 V (tolerance 1 mV:
    NASA-7 against JANAF and the interpolation, 0.3 mV, and the rounding of the hand values)."""
    import csv
    import importlib.util
    from tests.validation.conftest import MODELS
    spec = importlib.util.spec_from_file_location("sofc_static_curves", MODELS / "fuelcell" / "sofc_static_curves.py")
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    assert script.main(["-o", str(tmp_path)]) == 0
    rows = [tuple(map(float, r)) for r in list(csv.reader(open(tmp_path / "sofc_nernst_fu.csv")))[1:]]
    by_p = {}
    for p, fu, v in rows:
        by_p.setdefault(p, []).append((fu, v))
    for p, curve in by_p.items():
        v = np.array([c[1] for c in curve])
        assert np.all(np.diff(v) < 0), p
    ps = sorted(by_p)
    for lo, hi in zip(ps, ps[1:]):
        assert all(b[1] > a[1] for a, b in zip(by_p[lo], by_p[hi]))
    pol = np.array([list(map(float, r)) for r in list(csv.reader(open(tmp_path / "sofc_polarisation.csv")))[1:]])
    j, V, act_an, act_ca, ohm, conc = pol[:, 0], pol[:, 2], pol[:, 3], pol[:, 4], pol[:, 5], pol[:, 6]
    x_H = 0.97 * 0.97
    ocv = 0.9769 + RG * T_REF / (2 * F) * math.log(x_H * math.sqrt(0.21) / (1 - x_H))
    assert V[0] == pytest.approx(ocv, abs=1e-3)
    k = j > 0.2
    assert np.all(conc[k] < act_an[k]) and np.all(conc[k] < ohm[k]) and np.all(conc[k] < act_ca[k])
    j_zero = j[np.argmax(V <= 0)]
    assert 0.8 < j_zero < 0.2 * I_L
