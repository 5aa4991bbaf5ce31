# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Settling run of the SOFC system at the design current, 100 A, open loop: from a start
# near the sofc_cell design state the temperatures settle over hours (the interconnects'
# 308 J/K each against the air's 0.3 W/K). Its final state is the initial state of the
# load-step scenarios (sofc_system_open, sofc_system_closed); rerun it after changing
# the model's parameters.
bgc: 1
scenario: sofc_system_settle
model: sofc_system.yaml
description: Settling run at 100 A, open loop, from a near-design start (gives the steady state of the load-step runs).
parameters:
  closed_loop: 0.0
inputs:
  i_load: 100.0
initial:
  an.gas.V.q: "V_an"
  an.gas.m1.q: "1.02e5*pH_fx/(pH_fx + pW_fx)*V_an*sp.M_H2/(sp.Rg*1090.74)"
  an.gas.m2.q: "1.02e5*pW_fx/(pH_fx + pW_fx)*V_an*sp.M_H2O/(sp.Rg*1090.74)"
  an.gas.S.q: "an.gas.m1.q*(sp.Rg/sp.M_H2*(sp.H2_a1*log(sp.T_ref) + sp.H2_a2*sp.T_ref + sp.H2_a3*sp.T_ref**2/2 + sp.H2_a4*sp.T_ref**3/3 + sp.H2_a5*sp.T_ref**4/4 + sp.H2_a7) + sp.Rg/sp.M_H2*(sp.H2_a1 + sp.H2_a2*sp.T_ref + sp.H2_a3*sp.T_ref**2 + sp.H2_a4*sp.T_ref**3 + sp.H2_a5*sp.T_ref**4)*log(1090.74/sp.T_ref) - sp.Rg/sp.M_H2*log(1.02e5*pH_fx/(pH_fx + pW_fx)/sp.p_ref)) + an.gas.m2.q*(sp.Rg/sp.M_H2O*(sp.H2O_a1*log(sp.T_ref) + sp.H2O_a2*sp.T_ref + sp.H2O_a3*sp.T_ref**2/2 + sp.H2O_a4*sp.T_ref**3/3 + sp.H2O_a5*sp.T_ref**4/4 + sp.H2O_a7) + sp.Rg/sp.M_H2O*(sp.H2O_a1 + sp.H2O_a2*sp.T_ref + sp.H2O_a3*sp.T_ref**2 + sp.H2O_a4*sp.T_ref**3 + sp.H2O_a5*sp.T_ref**4)*log(1090.74/sp.T_ref) - sp.Rg/sp.M_H2O*log(1.02e5*pW_fx/(pH_fx + pW_fx)/sp.p_ref))"
  ca.gas.V.q: "V_ca"
  ca.gas.m1.q: "1.02e5*pO_ax/(pO_ax + pN_ax)*V_ca*sp.M_O2/(sp.Rg*1076.35)"
  ca.gas.m2.q: "1.02e5*pN_ax/(pO_ax + pN_ax)*V_ca*sp.M_N2/(sp.Rg*1076.35)"
  ca.gas.S.q: "ca.gas.m1.q*(sp.Rg/sp.M_O2*(sp.O2_a1*log(sp.T_ref) + sp.O2_a2*sp.T_ref + sp.O2_a3*sp.T_ref**2/2 + sp.O2_a4*sp.T_ref**3/3 + sp.O2_a5*sp.T_ref**4/4 + sp.O2_a7) + sp.Rg/sp.M_O2*(sp.O2_a1 + sp.O2_a2*sp.T_ref + sp.O2_a3*sp.T_ref**2 + sp.O2_a4*sp.T_ref**3 + sp.O2_a5*sp.T_ref**4)*log(1076.35/sp.T_ref) - sp.Rg/sp.M_O2*log(1.02e5*pO_ax/(pO_ax + pN_ax)/sp.p_ref)) + ca.gas.m2.q*(sp.Rg/sp.M_N2*(sp.N2_a1*log(sp.T_ref) + sp.N2_a2*sp.T_ref + sp.N2_a3*sp.T_ref**2/2 + sp.N2_a4*sp.T_ref**3/3 + sp.N2_a5*sp.T_ref**4/4 + sp.N2_a7) + sp.Rg/sp.M_N2*(sp.N2_a1 + sp.N2_a2*sp.T_ref + sp.N2_a3*sp.T_ref**2 + sp.N2_a4*sp.T_ref**3 + sp.N2_a5*sp.T_ref**4)*log(1076.35/sp.T_ref) - sp.Rg/sp.M_N2*log(1.02e5*pN_ax/(pO_ax + pN_ax)/sp.p_ref))"
  C_as.mass.q: "m_as*c_M*log(1090.8/T_0)"
  C_el.mass.q: "m_el*c_M*log(1090.8/T_0)"
  C_cs.mass.q: "m_cs*c_M*log(1090.8/T_0)"
  C_I1.mass.q: "m_I*c_I*log(1090.68/T_0)"
  C_I2.mass.q: "m_I*c_I*log(1076.30/T_0)"
  ab.gas_ab.q: "C_AB*(1200 - T_h0)"
  hx1.fluid_h.q: "C_fl*(1180 - T_h0)"
  hx1.fluid_c.q: "C_fl*(1073 - T_h0)"
  hx2.fluid_h.q: "C_fl*(500 - T_h0)"
  hx2.fluid_c.q: "C_fl*(873 - T_h0)"
  T_ca_m.y: 1076.35
  m_ex_s.y: 2.9e-4
  m_fuel_s.y: 2.13e-6
  m_air_s.y: 2.85e-4
time: {end: 40000.0, dt: 100.0}
solver: {method: Radau, rtol: 1.0e-8, atol: 1.0e-12}
record: [states, signals]
