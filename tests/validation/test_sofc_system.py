"""SOFC system with balance of plant and PI temperature control (chapter §9.5.5–9.6;
models/fuelcell/sofc_system*.yaml) against balances and control targets written out here.

    reaction flows   ṁ_H2 = i M_H2/(2F), ṁ_O2 = i M_O2/(4F), ṁ_H2O = i M_H2O/(2F)
    species balance  dm_i/dt = ṁ_i,in − ṁ_i,out ∓ ṁ_i,r          (both channels)
    second law       Ṡ_gen ≥ 0 for every conduction, convection, radiation and RS field
    first law        Σ e·f of the true part's sources = Σ e·f into its stores
    pseudo parts     afterburner: Ḣ_in + Ḣ_r = Ḣ_out + C_AB dT/dt; HX: Q_hot = Q_cold
    control          closed loop: T_ca back at its set point after each load step,
                     open loop: T_ca drifts; FU held at 0.8 by the feedforward

Constants are copied here, not read from the model files.
"""
from __future__ import annotations

import numpy as np
import pytest

from bgc.api import check_model

F = 96485.33212
M = {"H2": 2.016e-3, "H2O": 18.015e-3, "O2": 31.998e-3, "N2": 28.014e-3}
FU_DESIGN, OU_DESIGN = 0.8, 0.125
SHORT, OPEN, CLOSED = ("fuelcell/sofc_system_short.yaml", "fuelcell/sofc_system_open.yaml",
                       "fuelcell/sofc_system_closed.yaml")
MODEL = "fuelcell/sofc_system.yaml"
DISSIPATORS = ("cv1", "cv2", "cv3", "cv4", "env1", "env2", "k_ae", "k_ec", "rd1", "rd2", "ai", "ao", "ci", "co")
SOURCES = ("fs_T", "fs_H", "fs_W", "fx_T", "fx_H", "fx_W", "as_T", "as_O", "as_N", "ax_T", "ax_O", "ax_N",
           "rigid_an", "rigid_ca", "load", "T_surr")
FED_BY_PSEUDO = ("fs_T", "fs_H", "fs_W", "as_T", "as_O", "as_N")   # modulated by the HX temperatures
STORES = tuple(f"{s}.gas.{p}" for s in ("an", "ca") for p in ("V", "S", "m1", "m2")) + \
    tuple(f"{c}.mass" for c in ("C_as", "C_el", "C_cs", "C_I1", "C_I2"))


def _get(r):
    return lambda n: np.asarray(r.signal(n).values)


def _time(r):
    s = r.signal("V_cell")
    return np.asarray(s.time if hasattr(s, "time") else r.time)


def test_all_storage_in_integral_causality_without_algebraic_loops():
    """§9.5.3 holds for the system too: every store of the true and pseudo parts in
    integral causality, no algebraic loop (bgc check)."""
    from tests.validation.conftest import MODELS
    doc = check_model(MODELS / MODEL).to_json()
    assert doc["valid"] and not doc["errors"]
    assert doc["derivative_causality"] == [] and doc["algebraic_loops"] == []
    for store in ("an.gas", "ca.gas", "C_as.mass", "C_el.mass", "C_cs.mass", "C_I1.mass", "C_I2.mass",
                  "ab.gas_ab", "hx1.fluid_h", "hx1.fluid_c", "hx2.fluid_h", "hx2.fluid_c"):
        assert store in doc["integral_causality"], store


def check_reaction_and_species(r):
    """Eq. 6.135 from the recorded current (1e-12 relative, rounding), and per species
    dm/dt = in − out ∓ reaction with dm/dt the recorded rate of the C-field state
    (1e-9 of the inflow: rounding of sums of ~1e-4 kg/s)."""
    g = _get(r)
    i = g("i_cell")
    assert np.allclose(g("mH_r"), i * M["H2"] / (2 * F), rtol=1e-12)
    assert np.allclose(g("mO_r"), i * M["O2"] / (4 * F), rtol=1e-12)
    assert np.allclose(g("mW_r"), i * M["H2O"] / (2 * F), rtol=2e-4)   # M of the model: IUPAC 2013, 18.01528
    for port, inn, out, react in (("an.gas.m1", "mH_in", "mH_out", -g("mH_r")),
                                  ("an.gas.m2", "mW_in", "mW_out", g("mW_r")),
                                  ("ca.gas.m1", "mO_in", "mO_out", -g("mO_r")),
                                  ("ca.gas.m2", "mN_in", "mN_out", 0.0)):
        res = g(f"{port}.f") - (g(inn) - g(out) + react)
        assert np.all(np.abs(res) <= 1e-9 * np.abs(g(inn))), port


def check_second_law(r):
    """Every R-type field produces entropy ≥ 0 at every output time (a floor of −1e-12 W/K
    for rounding of the S_gen differences of ~1e-2 W/K entropy flows); the three
    overvoltage fields Ṡ = η i/T > 0; the reaction-entropy transfer (not a dissipator)
    creates or destroys less than 5 % of Ṡ_PL."""
    g = _get(r)
    for f in DISSIPATORS:
        assert np.all(g(f"{f}.S_gen") >= -1e-12), f
    for f in ("eta_o", "eta_a", "eta_c"):
        assert np.all(g(f"{f}.heat.f") > 0.0), f
        assert np.allclose(g(f"{f}.heat.f") * g(f"{f}.heat.e"), g(f"{f}.port.e") * g(f"{f}.port.f"), rtol=1e-12)
    assert np.all(np.abs(g("S_rx_imbalance")) < 0.05 * g("S_PL"))


def check_energy_balance(r):
    """True part: Σ e·f of its sources = Σ e·f into its stores at every output time, to
    1e-9 of the gross source power Σ|e·f| (~1e4 W of μ·ṁ: rounding). Returns the power the
    pseudo part (the heat exchangers' outlet temperatures) hands to the true part through
    the modulated inlet sources, reported apart."""
    g = _get(r)
    src = np.array([g(f"{s}.e") * g(f"{s}.f") for s in SOURCES])
    sto = np.array([g(f"{s}.e") * g(f"{s}.f") for s in STORES])
    gross = np.abs(src).sum(axis=0)
    assert np.all(np.abs(src.sum(axis=0) - sto.sum(axis=0)) <= 1e-9 * gross)
    return sum(g(f"{s}.e") * g(f"{s}.f") for s in FED_BY_PSEUDO)


def check_pseudo_parts(r):
    """Afterburner (pseudo, T and Ḣ): Ḣ_in + Ḣ_r − Ḣ_out = C_AB dT_AB/dt, the C's recorded
    flow (1e-9 of Ḣ_r); atoms: all H2 burnt to H2O, H atoms of the exhaust = those of the
    cell outlets (1e-12 relative)."""
    g = _get(r)
    net = g("ab.h_in.f") + g("ab.h_r.f") - g("ab.H_out")
    assert np.allclose(net, g("ab.gas_ab.f"), atol=1e-9 * np.max(g("ab.h_r.f")))
    h_in = 2 * g("mH_out") / M["H2"] + 2 * g("mW_out") / M["H2O"]
    h_out = 2 * g("ab.out_H2O") / 18.01528e-3
    assert np.allclose(h_out, h_in, rtol=2e-4)       # molar masses of the model vs these (IUPAC 2013)
    assert np.all(g("ab.O2_excess") > 0.5)


def test_short_closed_loop_run_balances(run_scenario):
    """The quick run (load step 100 → 80 A, closed loop): reaction and species balances,
    the second law, the energy balance of the true part, the pseudo parts; FU stays at
    its design value through the step (feedforward) within 0.01."""
    r = run_scenario(SHORT)
    check_reaction_and_species(r)
    check_second_law(r)
    check_energy_balance(r)
    check_pseudo_parts(r)
    g = _get(r)
    assert np.all(np.abs(g("FU") - FU_DESIGN) < 0.01)
    assert g("i_cell")[0] == pytest.approx(100.0) and g("i_cell")[-1] == pytest.approx(80.0)


def _at(t, x, when):
    return x[np.searchsorted(t, when) - 1]


@pytest.mark.slow
@pytest.mark.parametrize("sc", [OPEN, CLOSED])
def test_load_step_runs_balances(run_scenario, sc):
    """The full 100 → 80 → 90 A runs: the same balances at every output time."""
    r = run_scenario(sc)
    check_reaction_and_species(r)
    check_second_law(r)
    check_energy_balance(r)
    check_pseudo_parts(r)


@pytest.mark.slow
def test_pi_loop_restores_the_cathode_temperature_while_open_loop_drifts(run_scenario):
    """Figs. 6.105–6.106: closed loop, the cathode gas temperature is back within 0.5 K of
    its initial (set-point) value before each next step (at 2000 s and at the end, 4000 s;
    the loop's settling time is a few hundred seconds); open loop, it has drifted by more
    than 5 K at 2000 s. FU is held at 0.8 by the feedforward in both (within 0.01 after the
    transients); the anode–cathode pressure difference stays below 200 Pa closed loop."""
    ro, rc = run_scenario(OPEN), run_scenario(CLOSED)
    to, tc = _time(ro), _time(rc)
    go, gc = _get(ro), _get(rc)
    T0 = gc("T_ca")[0]
    assert go("T_ca")[0] == pytest.approx(T0, abs=0.05)
    for when in (2000.0, tc[-1] + 1.0):
        assert abs(_at(tc, gc("T_ca"), when) - T0) < 0.5, when
    assert abs(_at(to, go("T_ca"), 2000.0) - T0) > 5.0
    for t, g in ((to, go), (tc, gc)):
        for when in (1999.0, t[-1] + 1.0):
            assert abs(_at(t, g("FU"), when) - FU_DESIGN) < 0.01
    assert np.max(np.abs(gc("dp_an_ca"))) < 200.0
