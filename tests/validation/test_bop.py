"""Balance-of-plant pseudo-bond-graph parts of the SOFC system (chapter §9.5.5-9.5.6;
models/lib/bop_*.yaml on the rigs models/fuelcell/bop_*_rig.yaml) against closed forms
written out here.

Nozzle valve (Eq. 6.151): ṁ = A x p_u/sqrt(T_u) sqrt(2γ/(R(γ−1))) sqrt(P_r^(2/γ) − P_r^((γ+1)/γ)),
P_r = max(p_d/p_u, P_cr); choked, the textbook sonic-throat flow
ṁ* = A x p_u sqrt(γ/(R T_u)) (2/(γ+1))^((γ+1)/(2(γ−1))) (e.g. Anderson, Modern Compressible Flow).

Heat exchanger: the counterflow effectiveness is computed here from the exchanger's
differential equations (Ċ_h dT_h/dx = −UA (T_h − T_c), Ċ_c dT_c/dx = −UA (T_h − T_c),
T_h(0) = T_hi, T_c(1) = T_ci) with a matrix exponential, not from the ε-NTU formula;
between input steps the fluid capacities follow exact exponentials with τ = C/(ṁ c_p).

Afterburner: all H2 burnt, LHV = −ΔfH°(H2O, g)/M_H2 (NIST-JANAF: 241.826 kJ/mol),
c_p per species from JANAF molar values at 1000 K; steady T = T_ref + (Σṁ c_p (T_in − T_ref)
+ ṁ_H2 LHV)/Σṁ_out c_p, relaxation τ = C_AB/Σṁ_out c_p; atoms H, O, N conserved.
"""
from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import expm

NOZZLE = "fuelcell/bop_nozzle_sweep.yaml"
HX = "fuelcell/bop_heat_exchanger_steps.yaml"
AB = "fuelcell/bop_afterburner_steps.yaml"


def v(r, name):
    return r.signal(name).values


# ---------------------------------------------------------------- nozzle valve
A_V, R_AIR, GAM, X_V, P1, T1, T2 = 1.0e-5, 287.0, 1.4, 0.5, 2.0e5, 800.0, 300.0
P_CR = (2 / (GAM + 1)) ** (GAM / (GAM - 1))


def nozzle_hand(p1, p2):
    fwd = p1 >= p2
    pu, pd = np.where(fwd, p1, p2), np.where(fwd, p2, p1)
    Tu = np.where(fwd, T1, T2)
    pr = np.maximum(pd / pu, P_CR)
    psi = pr ** (2 / GAM) - pr ** ((GAM + 1) / GAM)
    m = A_V * X_V * pu / np.sqrt(Tu) * np.sqrt(2 * GAM / (R_AIR * (GAM - 1)) * psi)
    return np.where(fwd, m, -m), psi


def test_nozzle_mass_flow_against_eq_6_151(run_scenario):
    """Recorded ṁ against Eq. 6.151 with choking, over choked, subsonic and reversed flow:
    relative 2e-6 where the bracket ψ > 5e-4 (the sqrt regularisation departs by at most
    1e-6 there); nearer the reversal the regularised flow keeps the sign of Δp and stays
    below the unregularised value."""
    r = run_scenario(NOZZLE)
    p2 = v(r, "p_2")
    m = v(r, "valve.mdot")
    hand, psi = nozzle_hand(P1, p2)
    far = psi > 5e-4
    assert far.sum() > 900
    np.testing.assert_allclose(m[far], hand[far], rtol=2e-6)
    # inside the regularisation band (|Δp| below about 200 Pa) the flow has the sign of the
    # pressure drop and at most the unregularised magnitude
    near = ~far
    assert near.any()
    assert np.all(np.sign(m[near]) == np.sign(hand[near]))
    assert np.all(np.abs(m[near]) <= np.abs(hand[near]) * (1 + 1e-9))
    # the run covers all four regimes
    ch = v(r, "valve.choked")
    assert (ch[p2 < P_CR * P1] == 1).all() and (ch[P1 < P_CR * p2] == 1).all()
    assert (ch[(p2 > P_CR * P1 * 1.01) & (P1 > P_CR * p2 * 1.01)] == 0).all()
    assert m[0] > 0 and m[-1] < 0


def test_nozzle_choked_flow_is_the_sonic_throat_flow(run_scenario):
    """Choked, Eq. 6.151 at P_cr equals the sonic-throat formula (relative 1e-9: float64
    rounding of two different expressions); the flow stays at that value below P_cr."""
    r = run_scenario(NOZZLE)
    p2, m = v(r, "p_2"), v(r, "valve.mdot")
    star = lambda pu, Tu: A_V * X_V * pu * np.sqrt(GAM / (R_AIR * Tu)) * (2 / (GAM + 1)) ** ((GAM + 1) / (2 * (GAM - 1)))
    fwd_choked = p2 < P_CR * P1
    np.testing.assert_allclose(m[fwd_choked], star(P1, T1), rtol=1e-9)
    rev_choked = P1 < P_CR * p2
    np.testing.assert_allclose(m[rev_choked], -star(p2[rev_choked], T2), rtol=1e-9)


def test_nozzle_mass_passed(run_scenario):
    """The auxiliary state ∫ṁ dt against the trapezoidal integral of the recorded flow on the
    10 ms grid: 1e-4 of ∫|ṁ| dt (the flow has a square-root cusp at the reversal, where the
    trapezoid rule's error falls only as dt^1.5; elsewhere it is smooth)."""
    r = run_scenario(NOZZLE)
    t, m = r.time, v(r, "valve.mdot")
    integral = np.concatenate(([0.0], np.cumsum(0.5 * (m[1:] + m[:-1]) * np.diff(t))))
    scale = np.trapezoid(np.abs(m), t)
    assert np.max(np.abs(v(r, "m_passed") - integral)) < 1e-4 * scale


# ---------------------------------------------------------------- heat exchanger
UA, CP_H, CP_C, C_H, C_C = 20.0, 1100.0, 1010.0, 10.0, 15.0
SEGMENTS = [(0.0, 0.010, 0.012, 1200.0, 300.0), (20.0, 0.010, 0.008, 1200.0, 300.0),
            (40.0, 0.010, 0.008, 1000.0, 300.0)]          # start, ṁ_h, ṁ_c, T_hi, T_ci


def counterflow_heat(Ch, Cc, Thi, Tci):
    """Q of a counterflow exchanger from its ODEs along the length (x = 0: hot inlet)."""
    M = np.array([[-UA / Ch, UA / Ch], [-UA / Cc, UA / Cc]])
    E = expm(M)
    Tco = (Tci - E[1, 0] * Thi) / E[1, 1]                 # cold outlet, at x = 0
    return Cc * (Tco - Tci)


def ntu_eps(Ch, Cc):
    cmin, cmax = min(Ch, Cc), max(Ch, Cc)
    cr, ntu = cmin / cmax, UA / cmin
    if abs(1 - cr) < 1e-12:
        return ntu / (1 + ntu)
    return (1 - np.exp(-ntu * (1 - cr))) / (1 - cr * np.exp(-ntu * (1 - cr)))


def hx_closed_form(t):
    Th, Tc = np.empty_like(t), np.empty_like(t)
    th0, tc0 = 1200.0, 300.0
    bounds = [s[0] for s in SEGMENTS] + [np.inf]
    for k, (t0, mh, mc, Thi, Tci) in enumerate(SEGMENTS):
        Ch, Cc = mh * CP_H, mc * CP_C
        Q = counterflow_heat(Ch, Cc, Thi, Tci)
        th_inf, tc_inf = Thi - Q / Ch, Tci + Q / Cc
        w = (t >= t0) & (t < bounds[k + 1])
        Th[w] = th_inf + (th0 - th_inf) * np.exp(-(t[w] - t0) * Ch / C_H)
        Tc[w] = tc_inf + (tc0 - tc_inf) * np.exp(-(t[w] - t0) * Cc / C_C)
        dt = bounds[k + 1] - t0
        if np.isfinite(dt):
            th0 = th_inf + (th0 - th_inf) * np.exp(-dt * Ch / C_H)
            tc0 = tc_inf + (tc0 - tc_inf) * np.exp(-dt * Cc / C_C)
    return Th, Tc


def test_hx_effectiveness_is_the_counterflow_solution(run_scenario):
    """In each segment the recorded heat flow is ε C_min (T_hi − T_ci) with ε from the
    exchanger's ODEs (relative 1e-9: the ε-NTU formula is their exact solution); the
    ε-NTU formula and the ODE solution agree at C_r = 1 as well."""
    r = run_scenario(HX)
    t, Q = r.time, v(r, "hx.Q")
    for t0, mh, mc, Thi, Tci in SEGMENTS:
        k = int(np.searchsorted(t, t0 + 1.0))
        Ch, Cc = mh * CP_H, mc * CP_C
        hand = counterflow_heat(Ch, Cc, Thi, Tci)
        assert Q[k] == pytest.approx(hand, rel=1e-9)
        assert Q[k] == pytest.approx(ntu_eps(Ch, Cc) * min(Ch, Cc) * (Thi - Tci), rel=1e-9)
        assert v(r, "hx.eps")[k] == pytest.approx(hand / (min(Ch, Cc) * (Thi - Tci)), rel=1e-9)
    # C_r = 1 (ṁ_h c_ph = ṁ_c c_pc = 11 W/K): ε = NTU/(1 + NTU)
    assert counterflow_heat(11.0, 11.0 * (1 + 1e-9), 1200.0, 300.0) == pytest.approx(
        ntu_eps(11.0, 11.0) * 11.0 * 900.0, rel=1e-6)


def test_hx_cr_one_branch(generated):
    """The model's ε at C_r = 1 is NTU/(1 + NTU), and it joins the general branch
    continuously (1e-6 relative at |1 − C_r| = 1e-5)."""
    mod = generated("fuelcell/bop_heat_exchanger_rig.yaml")
    p = mod.PARAMETER_DEFAULTS
    x = np.array([[0.0], [0.0]])

    def eps(mh, mc):
        u = np.array([[mh], [mc], [1200.0], [300.0]])
        with np.errstate(all="ignore"):   # the vectorised if_ evaluates the unused branch (0/0 at C_r = 1)
            return float(np.ravel(mod.signals(np.array([0.0]), x, u, p)["hx.eps"])[0])
    assert list(mod.INPUTS) == ["mdot_h", "mdot_c", "T_hi", "T_ci"]
    mh = 0.01
    mc = mh * CP_H / CP_C
    ntu = UA / (mh * CP_H)
    assert eps(mh, mc) == pytest.approx(ntu / (1 + ntu), rel=1e-12)
    assert eps(mh, mc * (1 + 1e-5)) == pytest.approx(ntu / (1 + ntu), rel=1e-5)
    assert eps(mh, mc * (1 - 1e-5)) == pytest.approx(ntu / (1 + ntu), rel=1e-5)


def test_hx_outlet_temperatures_follow_the_closed_form(run_scenario):
    """Outlet (fluid) temperatures against the piecewise exponentials, to 1e-5 K (solver
    tolerance 1e-10 relative on states of order 1e4 J; the input steps fall on grid points)."""
    r = run_scenario(HX)
    Th, Tc = hx_closed_form(r.time)
    assert np.max(np.abs(v(r, "hx.T_ho") - Th)) < 1e-5
    assert np.max(np.abs(v(r, "hx.T_co") - Tc)) < 1e-5


def test_hx_energy_and_entropy(run_scenario):
    """Heat lost by the hot stream = heat gained by the cold stream in steady state (the end of
    each segment, settled to e^-10: 1e-3 relative), and the steady entropy production
    Ċ_h ln(T_ho/T_hi) + Ċ_c ln(T_co/T_ci) is positive."""
    r = run_scenario(HX)
    t = r.time
    for k, (t0, mh, mc, Thi, Tci) in enumerate(SEGMENTS):
        end = (SEGMENTS[k + 1][0] if k + 1 < len(SEGMENTS) else t[-1] + 0.01) - 0.01
        i = int(np.searchsorted(t, end - 1e-9))
        Tho, Tco = v(r, "hx.T_ho")[i], v(r, "hx.T_co")[i]
        Ch, Cc = mh * CP_H, mc * CP_C
        assert Ch * (Thi - Tho) == pytest.approx(Cc * (Tco - Tci), rel=1e-3)
        assert Ch * np.log(Tho / Thi) + Cc * np.log(Tco / Tci) > 0


# ---------------------------------------------------------------- afterburner
M_H2, M_H2O, M_O2, M_N2 = 2.01588e-3, 18.01528e-3, 31.9988e-3, 28.0134e-3
CP = {"H2": 30.205 / M_H2, "H2O": 41.268 / M_H2O, "O2": 34.870 / M_O2, "N2": 32.697 / M_N2}
LHV = 241826.0 / M_H2
T_REF, C_AB = 298.15, 0.5
FLOWS = {"H2O": 3.73e-5, "O2": 1.16e-4, "N2": 4.36e-4}
AB_SEG = [(0.0, 1.04e-6, 1073.0), (5.0, 2.08e-6, 1073.0), (10.0, 2.08e-6, 1000.0)]   # start, ṁ_H2, T_in


def ab_steady(mH2, T_in):
    cp_in = mH2 * CP["H2"] + sum(FLOWS[s] * CP[s] for s in FLOWS)
    out = {"H2O": FLOWS["H2O"] + mH2 * M_H2O / M_H2, "O2": FLOWS["O2"] - mH2 * M_O2 / (2 * M_H2), "N2": FLOWS["N2"]}
    cp_out = sum(out[s] * CP[s] for s in out)
    return T_REF + (cp_in * (T_in - T_REF) + mH2 * LHV) / cp_out, C_AB / cp_out


def test_afterburner_temperature_closed_form(run_scenario):
    """T_AB against the piecewise exponentials toward the energy-balance steady state with all
    H2 burnt, to 1e-3 K: the model's parameters are the JANAF values of this test rounded to
    7 digits (relative 5e-7 on a rise of about 300 K, 1.5e-4 K), plus the solver tolerance."""
    r = run_scenario(AB)
    t, T = r.time, v(r, "ab.T_AB")
    T0 = 1073.0
    bounds = [s[0] for s in AB_SEG] + [np.inf]
    hand = np.empty_like(t)
    for k, (t0, mH2, T_in) in enumerate(AB_SEG):
        Tss, tau = ab_steady(mH2, T_in)
        w = (t >= t0) & (t < bounds[k + 1])
        hand[w] = Tss + (T0 - Tss) * np.exp(-(t[w] - t0) / tau)
        if np.isfinite(bounds[k + 1]):
            T0 = Tss + (T0 - Tss) * np.exp(-(bounds[k + 1] - t0) / tau)
    assert np.max(np.abs(T - hand)) < 1e-3
    # 5 s (7.5 τ) after the last step the gas is within 0.1 K of the steady state: burning
    # the exhaust hydrogen (2.08e-6 kg/s, 250 W) lifts it about 330 K above the inlet
    Tss = ab_steady(2.08e-6, 1000.0)[0]
    assert abs(T[-1] - Tss) < 0.1 and 1300 < Tss < 1400


def test_afterburner_balances(run_scenario):
    """Atoms H, O, N in = out (1e-12 relative); the recorded enthalpy flows close the energy
    balance C_AB dT/dt = Ḣ_abi + Ḣ_r − Ḣ_out within each input segment (trapezoid on the
    5 ms grid, τ ≈ 0.66 s: error about (dt/τ)²/12 ≈ 5e-6 of the change; 1e-4 of the heat
    released); the oxygen is never exhausted."""
    r = run_scenario(AB)
    mH2, mH2O, mO2, mN2 = (v(r, n) for n in ("mdot_H2", "mdot_H2O", "mdot_O2", "mdot_N2"))
    oH2O, oO2, oN2 = (v(r, n) for n in ("ab.out_H2O", "ab.out_O2", "ab.out_N2"))
    np.testing.assert_allclose(2 * mH2 / M_H2 + 2 * mH2O / M_H2O, 2 * oH2O / M_H2O, rtol=1e-12)
    np.testing.assert_allclose(mH2O / M_H2O + 2 * mO2 / M_O2, oH2O / M_H2O + 2 * oO2 / M_O2, rtol=1e-12)
    np.testing.assert_allclose(mN2, oN2, rtol=1e-12)
    np.testing.assert_allclose(mH2 + mH2O + mO2 + mN2, oH2O + oO2 + oN2, rtol=1e-12)
    assert np.all(oO2 > 0.8 * mO2)
    t = r.time
    net = v(r, "ab.h_in.f") + v(r, "ab.h_r.f") - v(r, "ab.H_out")
    T = v(r, "ab.T_AB")
    released = np.trapezoid(v(r, "ab.h_r.f"), t)
    # segment by segment (the input steps fall on grid points; the trapezoid must not
    # straddle them)
    starts = [int(np.searchsorted(t, s[0] - 1e-9)) for s in AB_SEG] + [len(t)]
    for a, b in zip(starts[:-1], starts[1:]):
        seg = slice(a, b)
        integral = np.concatenate(([0.0], np.cumsum(0.5 * (net[seg][1:] + net[seg][:-1]) * np.diff(t[seg]))))
        assert np.max(np.abs(C_AB * (T[seg] - T[a]) - integral)) < 1e-4 * released
    np.testing.assert_allclose(v(r, "ab.h_r.f"), mH2 * LHV, rtol=1e-7)


@pytest.mark.parametrize("scenario", [NOZZLE, HX, AB])
def test_pseudo_parts_are_outside_the_energy_audit(run_scenario, scenario):
    """Every bond of these rigs is pseudo (T·Ḣ and p·ṁ are not power), so bgc's energy audit
    has no true part to balance: the results carry no energy balance (None) or a zero one."""
    eb = run_scenario(scenario).energy_balance
    assert eb is None or (abs(eb["supplied"]) == 0 and abs(eb["stored_change"]) == 0)
