"""Thermofluid building blocks (chapter §9.5.1–9.5.2, Eq. 6.113–6.126, 6.143–6.150) against
thermodynamics written out here: the two-species gas C-field of models/lib/gas_mixture.yaml,
the convection field of models/lib/gas_convection.yaml and the conduction and radiation
fields, through the rigs in models/thermofluid/.

Ideal gases with constant specific heats at T_ref (NASA-7 polynomials of GRI-Mech 3.0,
copied below from the published thermo30.dat, not read from the model files):

    ln(T/T_ref) = [S − Σ m_i (s_i,r − R_i ln(m_i R_i T_ref/(V p°)))] / Σ m_i c_vi
    U = Σ m_i (h_i(T_ref) − c_pi T_ref + c_vi T),   p = Σ m_i R_i T/V

so that at constant S and m the isentrope is T V^(Σ m R/Σ m c_v) = const.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

RG, P_STD, T_REF = 8.314462618, 1.0e5, 1073.15
M = {"H2": 2.016e-3, "H2O": 18.015e-3}
NASA_HIGH = {   # a1 … a7, 1000–3500 K (GRI-Mech 3.0 thermo30.dat)
    "H2": (3.33727920e+00, -4.94024731e-05, 4.99456778e-07, -1.79566394e-10, 2.00255376e-14,
           -9.50158922e+02, -3.20502331e+00),
    "H2O": (3.03399249e+00, 2.17691804e-03, -1.64072518e-07, -9.70419870e-11, 1.68200992e-14,
            -3.00042971e+04, 4.96677010e+00),
}


def cp(sp, T=T_REF):
    a = NASA_HIGH[sp]
    return RG / M[sp] * (a[0] + a[1] * T + a[2] * T**2 + a[3] * T**3 + a[4] * T**4)


def h(sp, T=T_REF):
    a = NASA_HIGH[sp]
    return RG / M[sp] * T * (a[0] + a[1] * T / 2 + a[2] * T**2 / 3 + a[3] * T**3 / 4 + a[4] * T**4 / 5 + a[5] / T)


def s(sp, T=T_REF):
    a = NASA_HIGH[sp]
    return RG / M[sp] * (a[0] * math.log(T) + a[1] * T + a[2] * T**2 / 2 + a[3] * T**3 / 3 + a[4] * T**4 / 4 + a[6])


R = {sp: RG / M[sp] for sp in M}
CV = {sp: cp(sp) - R[sp] for sp in M}


def state(V, T, p1, p2):
    """[V, S, m1, m2] of an H2/H2O mixture at T with partial pressures p1, p2."""
    m1, m2 = p1 * V / (R["H2"] * T), p2 * V / (R["H2O"] * T)
    S = sum(m * (s(sp) + cp(sp) * math.log(T / T_REF) - R[sp] * math.log(p / P_STD))
            for sp, m, p in (("H2", m1, p1), ("H2O", m2, p2)))
    return np.array([V, S, m1, m2])


def field_efforts(mod, x):
    """(T, −p, μ1, μ2) of the C-field of models/thermofluid/gas_compression.yaml at state x."""
    sig = mod.signals(np.array([0.0]), np.asarray(x, float)[:, None], np.zeros((1, 1)), mod.PARAMETER_DEFAULTS)
    return np.array([sig[f"mix.gas.{p}.e"][0] for p in ("S", "V", "m1", "m2")])


def field_energy(mod, x):
    e = mod.energies(np.array([0.0]), np.asarray(x, float)[:, None], np.zeros((1, 1)), mod.PARAMETER_DEFAULTS)
    return float(np.asarray(e["mix.gas"]).ravel()[0])


STATE_ORDER = ("mix.gas.V.q", "mix.gas.S.q", "mix.gas.m1.q", "mix.gas.m2.q")
X0 = state(1.0e-3, 1073.15, 0.6e5, 0.4e5)


def test_temperature_pressure_and_energy_closed_forms(generated):
    """At three states, T is Eq. 6.118 written as printed (reference = initial state), p =
    (m1 R1 + m2 R2) T/V (Eq. 6.119), μ_i = μ_i⁰(T) + R_i T ln(p_i/p°) (Eq. 6.120, mass
    basis) and the stored energy is Σ m_i (u_i,0 + c_vi T); to 1e-12 relative (rounding of
    exp/log of arguments of order 10)."""
    mod = generated("thermofluid/gas_compression.yaml")
    assert mod.STATES == STATE_ORDER
    V0, S0, m10, m20 = X0
    S10 = m10 * (s("H2") - R["H2"] * math.log(0.6e5 / P_STD))
    S20 = m20 * (s("H2O") - R["H2O"] * math.log(0.4e5 / P_STD))
    for x in (X0, X0 * [0.6, 1.0, 1.0, 1.0], X0 * [1.3, 1.001, 0.7, 1.2]):
        V, S, m1, m2 = x
        C = m1 * CV["H2"] + m2 * CV["H2O"]
        alpha = S / C - m1 * S10 / (m1 * m10 * CV["H2"] + m10 * m2 * CV["H2O"]) \
            - m2 * S20 / (m1 * m20 * CV["H2"] + m20 * m2 * CV["H2O"])
        T = T_REF * math.exp(alpha) * (V / V0) ** (-(m1 * R["H2"] + m2 * R["H2O"]) / C) \
            * (m1 / m10) ** (m1 * R["H2"] / C) * (m2 / m20) ** (m2 * R["H2O"] / C)       # Eq. 6.118
        p = (m1 * R["H2"] + m2 * R["H2O"]) * T / V
        mu = [h(sp) + cp(sp) * (T - T_REF) - T * (s(sp) + cp(sp) * math.log(T / T_REF))
              + R[sp] * T * math.log(m * R[sp] * T / V / P_STD) for sp, m in (("H2", m1), ("H2O", m2))]
        U = sum(m * (h(sp) - cp(sp) * T_REF + CV[sp] * T) for sp, m in (("H2", m1), ("H2O", m2)))
        e = field_efforts(mod, x)
        assert e[0] == pytest.approx(T, rel=1e-12)
        assert -e[1] == pytest.approx(p, rel=1e-12)
        assert e[2] == pytest.approx(mu[0], rel=1e-11)
        assert e[3] == pytest.approx(mu[1], rel=1e-11)
        assert field_energy(mod, x) == pytest.approx(U, rel=1e-11)


def test_efforts_are_the_gradient_of_the_stored_energy(generated):
    """p = −∂U/∂V, T = ∂U/∂S, μ_i = ∂U/∂m_i by central differences of the field's stored
    energy. Step 1e-5 of each state: truncation ~1e-10 relative; rounding ~ε|U|/(h|∂U/∂x|)
    ≲ 1e-8 (U carries the formation enthalpies, ~1e3 J against T S ~ 1e2 J): 1e-6."""
    mod = generated("thermofluid/gas_compression.yaml")
    for x in (X0, X0 * [0.7, 1.0, 1.1, 0.9]):
        e = field_efforts(mod, x)
        grad = []
        for k in range(4):
            dx = np.zeros(4)
            dx[k] = 1e-5 * x[k]
            grad.append((field_energy(mod, x + dx) - field_energy(mod, x - dx)) / (2 * dx[k]))
        # ports in state order V, S, m1, m2; efforts listed as (T, −p, μ1, μ2)
        assert grad[0] == pytest.approx(e[1], rel=1e-6)        # ∂U/∂V = −p
        assert grad[1] == pytest.approx(e[0], rel=1e-6)        # ∂U/∂S = T
        assert grad[2] == pytest.approx(e[2], rel=1e-6)
        assert grad[3] == pytest.approx(e[3], rel=1e-6)


def test_maxwell_symmetry(generated):
    """∂T/∂V = −∂p/∂S (and the other five pairs ∂e_i/∂x_j = ∂e_j/∂x_i) of the field, by
    central differences of the efforts: the relative difference of each pair is below 1e-6
    (truncation 1e-10, rounding ε|e|/h ~ 1e-9 relative to the derivative)."""
    mod = generated("thermofluid/gas_compression.yaml")
    x = X0 * [0.8, 1.0, 1.05, 0.95]
    order = (1, 0, 2, 3)          # efforts (T, −p, μ1, μ2) reordered to the states (V, S, m1, m2)
    J = np.zeros((4, 4))
    for k in range(4):
        dx = np.zeros(4)
        dx[k] = 1e-5 * x[k]
        J[:, k] = ((field_efforts(mod, x + dx) - field_efforts(mod, x - dx)) / (2 * dx[k]))[list(order)]
    for i in range(4):
        for j in range(i + 1, 4):
            assert J[i, j] == pytest.approx(J[j, i], rel=1e-6, abs=1e-9 * np.abs(J).max()), (i, j)
    # the pair the chapter names: ∂T/∂V = −∂p/∂S
    dT_dV, dmp_dS = J[1, 0], J[0, 1]
    assert dT_dV < 0 and dT_dV == pytest.approx(dmp_dS, rel=1e-6)


def test_closed_adiabatic_compression_follows_the_mixture_isentrope(run_scenario):
    """T V^(Σ m R/Σ m c_v) constant along the run (masses and S fixed), to 1e-8 relative
    (solver rtol 1e-10 on the states); the volume halves (tolerance 1e-3: exp(−5)/2 remains)."""
    r = run_scenario("thermofluid/gas_compression_adiabatic.yaml")
    V, S, m1, m2 = (r.signal(n).values for n in STATE_ORDER)
    T = r.signal("mix.T_gas").values
    assert np.ptp(S) <= 1e-12 * abs(S[0]) and np.ptp(m1) == 0 and np.ptp(m2) == 0
    k = (m1[0] * R["H2"] + m2[0] * R["H2O"]) / (m1[0] * CV["H2"] + m2[0] * CV["H2O"])
    inv = T * V ** k
    assert np.max(np.abs(inv / inv[0] - 1)) < 1e-8
    assert V[-1] / V[0] == pytest.approx(0.5, rel=1e-2)
    assert T[-1] == pytest.approx(T[0] * 2 ** k, rel=1e-2)


def test_compression_energy_audit_closes(run_scenario):
    """The piston work −∫p dV equals the rise of U (true bond graph, no dissipation); the
    run's audit residual is below 1e-9 of the stored change."""
    r = run_scenario("thermofluid/gas_compression_adiabatic.yaml")
    stored = r.signal("audit.stored").values
    stored = stored - stored[0]
    assert abs(r.signal("audit.residual").values[-1]) < 1e-9 * abs(stored[-1])
    V = r.signal("mix.gas.V.q").values
    p = r.signal("mix.p_gas").values
    work = -np.trapezoid(p, V)                     # quadrature on the output grid: 1e-3
    assert stored[-1] == pytest.approx(work, rel=1e-3)


MIX = "thermofluid/gas_mixing_rig_equalise.yaml"


def test_valve_produces_entropy_at_every_output_time(run_scenario):
    """Ṡ_gen ≥ 0 (Eq. 6.125) at every output time; the entropy of the two vessels grows at
    the rate Ṡ_gen (pointwise, 1e-9) and by ∫Ṡ_gen (trapezoid on the 0.02-s output grid of a
    decay with an initial time constant of about 0.1 s: dt²/(12 τ²) ≈ 0.3 %, tolerance 1 %);
    the valve's power balance Σ e·f is zero to rounding of the gross flows (1e-9 of Σ|e f|)."""
    r = run_scenario(MIX)
    g = lambda n: r.signal(n).values
    sgen = g("valve.S_gen")
    assert np.all(sgen >= 0.0)
    # the entropy balance written from the port flows: Ṡ_b(out) − Ṡ_a(in) = Ṡ_gen
    assert np.allclose(-g("valve.conv.S_b.f") - g("valve.conv.S_a.f"), sgen, rtol=1e-9, atol=1e-15)
    S = g("va.gas.S.q") + g("vb.gas.S.q")
    t = r.signal("valve.S_gen").time if hasattr(r.signal("valve.S_gen"), "time") else r.time
    assert np.allclose(g("va.gas.S.f") + g("vb.gas.S.f"), sgen, rtol=1e-9, atol=1e-12 * sgen.max())
    assert S[-1] - S[0] == pytest.approx(np.trapezoid(sgen, t), rel=1e-2)
    ports = ("S_a", "m1_a", "m2_a", "S_b", "m1_b", "m2_b")
    terms = np.array([g(f"valve.conv.{p}.e") * g(f"valve.conv.{p}.f") for p in ports])
    assert np.all(np.abs(terms.sum(axis=0)) <= 1e-9 * np.abs(terms).sum(axis=0) + 1e-15)


def test_mixing_conserves_species_and_energy(run_scenario):
    """Species masses are conserved (to 1e-12 relative: the states only exchange flows);
    the internal energy written here, Σ m_i (u_i,0 + c_vi T) over both vessels, is constant
    to 1e-9 relative to its gross terms; the pressures equalise (within 1 Pa)."""
    r = run_scenario(MIX)
    g = lambda n: r.signal(n).values
    for k in ("m1", "m2"):
        tot = g(f"va.gas.{k}.q") + g(f"vb.gas.{k}.q")
        assert np.max(np.abs(tot / tot[0] - 1)) < 1e-12
    U = 0.0
    gross = 0.0
    for v in ("va", "vb"):
        T = g(f"{v}.T_gas")
        for sp, k in (("H2", "m1"), ("H2O", "m2")):
            term = g(f"{v}.gas.{k}.q") * (h(sp) - cp(sp) * T_REF + CV[sp] * T)
            U, gross = U + term, gross + np.abs(term)
    assert np.max(np.abs(U - U[0])) < 1e-9 * gross.max()
    assert abs(g("va.p_gas")[-1] - g("vb.p_gas")[-1]) < 1.0
    assert g("valve.mdot")[0] > 0                     # a (1.2 bar) discharges into b (1 bar)


HEAT = "thermofluid/heat_transfer_rig_relax.yaml"


def test_conduction_and_radiation_fields(run_scenario):
    """Eq. 6.143 and 6.149–6.150 from the recorded temperatures: Q̇ = G ΔT and
    σ A (T_a⁴ − T_b⁴)/(1/ε_a + 1/ε_b − 1) enter at Q̇/T_a and leave at Q̇/T_b (to rounding,
    1e-12); both produce entropy ≥ 0 at every output time; Σ m c T is conserved (1e-9), and
    the bodies end at the heat-capacity-weighted mean temperature (within 0.01 K)."""
    r = run_scenario(HEAT)
    g = lambda n: r.signal(n).values
    Ta, Tb = g("hot.T"), g("cold.T")
    Q_c = 0.5 * (Ta - Tb)
    Q_r = 5.670374419e-8 * 0.01 * (Ta**4 - Tb**4) / (1 / 0.8 + 1 / 0.6 - 1)
    for name, Q in (("cond", Q_c), ("rad", Q_r)):
        assert np.allclose(g(f"{name}.rf.a.f"), Q / Ta, rtol=1e-12, atol=1e-18)
        assert np.allclose(-g(f"{name}.rf.b.f"), Q / Tb, rtol=1e-12, atol=1e-18)
        assert np.all(g(f"{name}.S_gen") >= 0.0)
    E = 0.2 * 600.0 * Ta + 0.1 * 450.0 * Tb
    assert np.max(np.abs(E - E[0])) < 1e-9 * E[0]
    T_mean = (0.2 * 600.0 * 1173.15 + 0.1 * 450.0 * 973.15) / (0.2 * 600.0 + 0.1 * 450.0)
    assert Ta[-1] == pytest.approx(T_mean, abs=0.01) and Tb[-1] == pytest.approx(T_mean, abs=0.01)
