# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Vessel a (1 l, 1123 K, 1.2 bar, H2-rich) discharges into vessel b (2 l, 1023 K, 1 bar,
# H2O-rich) until the pressures are equal. Initial masses m = p_i V/(R_i T), entropies
# S = Σ m_i s_i(T, p_i) with s_i = s_i(T_ref, p°) + c_pi ln(T/T_ref) − R_i ln(p_i/p°), the
# constant-c_p law of the gas C-field, from the NASA-7 data of gas_species.yaml.
bgc: 1
scenario: gas_mixing_rig_equalise
model: gas_mixing_rig.yaml
description: Two H2/H2O vessels equalise their pressures through a valve.
initial:
  va.gas.V.q: "V_a"
  va.gas.m1.q: "pH_a0*V_a*sp.M_H2/(sp.Rg*T_a0)"
  va.gas.m2.q: "pW_a0*V_a*sp.M_H2O/(sp.Rg*T_a0)"
  va.gas.S.q: "va.gas.m1.q*(sp.Rg/sp.M_H2*(sp.H2_a1*log(sp.T_ref) + sp.H2_a2*sp.T_ref + sp.H2_a3*sp.T_ref**2/2 + sp.H2_a4*sp.T_ref**3/3 + sp.H2_a5*sp.T_ref**4/4 + sp.H2_a7) + sp.Rg/sp.M_H2*(sp.H2_a1 + sp.H2_a2*sp.T_ref + sp.H2_a3*sp.T_ref**2 + sp.H2_a4*sp.T_ref**3 + sp.H2_a5*sp.T_ref**4)*log(T_a0/sp.T_ref) - sp.Rg/sp.M_H2*log(pH_a0/sp.p_ref)) + va.gas.m2.q*(sp.Rg/sp.M_H2O*(sp.H2O_a1*log(sp.T_ref) + sp.H2O_a2*sp.T_ref + sp.H2O_a3*sp.T_ref**2/2 + sp.H2O_a4*sp.T_ref**3/3 + sp.H2O_a5*sp.T_ref**4/4 + sp.H2O_a7) + sp.Rg/sp.M_H2O*(sp.H2O_a1 + sp.H2O_a2*sp.T_ref + sp.H2O_a3*sp.T_ref**2 + sp.H2O_a4*sp.T_ref**3 + sp.H2O_a5*sp.T_ref**4)*log(T_a0/sp.T_ref) - sp.Rg/sp.M_H2O*log(pW_a0/sp.p_ref))"
  vb.gas.V.q: "V_b"
  vb.gas.m1.q: "pH_b0*V_b*sp.M_H2/(sp.Rg*T_b0)"
  vb.gas.m2.q: "pW_b0*V_b*sp.M_H2O/(sp.Rg*T_b0)"
  vb.gas.S.q: "vb.gas.m1.q*(sp.Rg/sp.M_H2*(sp.H2_a1*log(sp.T_ref) + sp.H2_a2*sp.T_ref + sp.H2_a3*sp.T_ref**2/2 + sp.H2_a4*sp.T_ref**3/3 + sp.H2_a5*sp.T_ref**4/4 + sp.H2_a7) + sp.Rg/sp.M_H2*(sp.H2_a1 + sp.H2_a2*sp.T_ref + sp.H2_a3*sp.T_ref**2 + sp.H2_a4*sp.T_ref**3 + sp.H2_a5*sp.T_ref**4)*log(T_b0/sp.T_ref) - sp.Rg/sp.M_H2*log(pH_b0/sp.p_ref)) + vb.gas.m2.q*(sp.Rg/sp.M_H2O*(sp.H2O_a1*log(sp.T_ref) + sp.H2O_a2*sp.T_ref + sp.H2O_a3*sp.T_ref**2/2 + sp.H2O_a4*sp.T_ref**3/3 + sp.H2O_a5*sp.T_ref**4/4 + sp.H2O_a7) + sp.Rg/sp.M_H2O*(sp.H2O_a1 + sp.H2O_a2*sp.T_ref + sp.H2O_a3*sp.T_ref**2 + sp.H2O_a4*sp.T_ref**3 + sp.H2O_a5*sp.T_ref**4)*log(T_b0/sp.T_ref) - sp.Rg/sp.M_H2O*log(pW_b0/sp.p_ref))"
time: {end: 5.0, dt: 0.02}
solver: {method: Radau, rtol: 1.0e-10, atol: 1.0e-14}
record: [states, efforts, flows, powers, energies, signals]
