# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Steady operation at the design point, 30 A (0.3 A/cm²), FU 0.8, OU 0.125: from a start
# near the steady state, the gases settle within a second and the temperatures within
# minutes (air at 873 K cooling the cell against the loss and reaction heat). Powers and
# energies are recorded: the solver's energy audit closes (tests/validation/test_sofc_audit.py).
bgc: 1
scenario: sofc_cell_steady
model: sofc_cell.yaml
description: Design-point operation at 30 A from a near-steady start; the cell settles.
inputs:
  i_load: 30.0
initial:
  # near the design steady state (found by running sofc_cell_steady for 30000 s): channels at
  # 1.02 bar with the design outlet compositions, anode side at 1090.7 K, cathode side at 1076.3 K
  an.gas.V.q: "V_an"
  an.gas.m1.q: "1.02e5*pH_fx/(pH_fx + pW_fx)*V_an*sp.M_H2/(sp.Rg*1090.74)"
  an.gas.m2.q: "1.02e5*pW_fx/(pH_fx + pW_fx)*V_an*sp.M_H2O/(sp.Rg*1090.74)"
  an.gas.S.q: "an.gas.m1.q*(sp.Rg/sp.M_H2*(sp.H2_a1*log(sp.T_ref) + sp.H2_a2*sp.T_ref + sp.H2_a3*sp.T_ref**2/2 + sp.H2_a4*sp.T_ref**3/3 + sp.H2_a5*sp.T_ref**4/4 + sp.H2_a7) + sp.Rg/sp.M_H2*(sp.H2_a1 + sp.H2_a2*sp.T_ref + sp.H2_a3*sp.T_ref**2 + sp.H2_a4*sp.T_ref**3 + sp.H2_a5*sp.T_ref**4)*log(1090.74/sp.T_ref) - sp.Rg/sp.M_H2*log(1.02e5*pH_fx/(pH_fx + pW_fx)/sp.p_ref)) + an.gas.m2.q*(sp.Rg/sp.M_H2O*(sp.H2O_a1*log(sp.T_ref) + sp.H2O_a2*sp.T_ref + sp.H2O_a3*sp.T_ref**2/2 + sp.H2O_a4*sp.T_ref**3/3 + sp.H2O_a5*sp.T_ref**4/4 + sp.H2O_a7) + sp.Rg/sp.M_H2O*(sp.H2O_a1 + sp.H2O_a2*sp.T_ref + sp.H2O_a3*sp.T_ref**2 + sp.H2O_a4*sp.T_ref**3 + sp.H2O_a5*sp.T_ref**4)*log(1090.74/sp.T_ref) - sp.Rg/sp.M_H2O*log(1.02e5*pW_fx/(pH_fx + pW_fx)/sp.p_ref))"
  ca.gas.V.q: "V_ca"
  ca.gas.m1.q: "1.02e5*pO_ax/(pO_ax + pN_ax)*V_ca*sp.M_O2/(sp.Rg*1076.35)"
  ca.gas.m2.q: "1.02e5*pN_ax/(pO_ax + pN_ax)*V_ca*sp.M_N2/(sp.Rg*1076.35)"
  ca.gas.S.q: "ca.gas.m1.q*(sp.Rg/sp.M_O2*(sp.O2_a1*log(sp.T_ref) + sp.O2_a2*sp.T_ref + sp.O2_a3*sp.T_ref**2/2 + sp.O2_a4*sp.T_ref**3/3 + sp.O2_a5*sp.T_ref**4/4 + sp.O2_a7) + sp.Rg/sp.M_O2*(sp.O2_a1 + sp.O2_a2*sp.T_ref + sp.O2_a3*sp.T_ref**2 + sp.O2_a4*sp.T_ref**3 + sp.O2_a5*sp.T_ref**4)*log(1076.35/sp.T_ref) - sp.Rg/sp.M_O2*log(1.02e5*pO_ax/(pO_ax + pN_ax)/sp.p_ref)) + ca.gas.m2.q*(sp.Rg/sp.M_N2*(sp.N2_a1*log(sp.T_ref) + sp.N2_a2*sp.T_ref + sp.N2_a3*sp.T_ref**2/2 + sp.N2_a4*sp.T_ref**3/3 + sp.N2_a5*sp.T_ref**4/4 + sp.N2_a7) + sp.Rg/sp.M_N2*(sp.N2_a1 + sp.N2_a2*sp.T_ref + sp.N2_a3*sp.T_ref**2 + sp.N2_a4*sp.T_ref**3 + sp.N2_a5*sp.T_ref**4)*log(1076.35/sp.T_ref) - sp.Rg/sp.M_N2*log(1.02e5*pN_ax/(pO_ax + pN_ax)/sp.p_ref))"
  C_M.mass.q: "m_M*c_M*log(1090.82/T_0)"
  C_I1.mass.q: "m_I*c_I*log(1090.68/T_0)"
  C_I2.mass.q: "m_I*c_I*log(1076.30/T_0)"
time: {end: 3000.0, dt: 5.0}
solver: {method: Radau, rtol: 1.0e-8, atol: 1.0e-12}
record: [states, efforts, flows, powers, energies, signals]
