# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# A load step 30 A → 33 A at t = 5 s from the design point with the valves fixed: the
# cell voltage drops at once (overvoltage, 27 mV), the channel compositions follow within
# a fraction of a second (FU rises from 0.80 to 0.93: the water-richer anode gas builds up
# about 150 Pa, which cuts the fuel inflow), and the temperatures rise over the 3000 s.
# A step to 40 A would need more fuel than the fixed valve passes (FU > 1): the anode would
# run out of hydrogen and the run stops there. Feedforward valve control is not part of
# this model.
bgc: 1
scenario: sofc_cell_current_step
model: sofc_cell.yaml
description: Load current step 30 A -> 33 A at 5 s, valves fixed.
inputs:
  i_load: {type: step, at: 5.0, before: 30.0, after: 33.0}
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
time: {end: 3000.0, dt: 0.5}
solver: {method: Radau, rtol: 1.0e-8, atol: 1.0e-12}
record: [states, efforts, flows, powers, energies, signals]
