# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Halve the volume of the closed mixture (V̇ = −(V_0/2)/τ·exp(−t/τ)) from 1073 K, 1 bar.
bgc: 1
scenario: gas_compression_adiabatic
model: gas_compression.yaml
description: Closed adiabatic compression of H2/H2O from 1 l at 1073 K and 1 bar towards 0.5 l.
inputs:
  dVdt: "-(V_0/2)/tau*exp(-t/tau)"
initial:
  mix.gas.V.q: "V_0"
  mix.gas.m1.q: "p1_0*V_0*sp.M_H2/(sp.Rg*T_0)"
  mix.gas.m2.q: "p2_0*V_0*sp.M_H2O/(sp.Rg*T_0)"
  # S = Σ m_i s_i(T_0, p_i,0), s_i from the NASA-7 polynomial at T_0 = T_ref (gas_species.yaml)
  mix.gas.S.q: "mix.gas.m1.q*(sp.Rg/sp.M_H2*(sp.H2_a1*log(T_0) + sp.H2_a2*T_0 + sp.H2_a3*T_0**2/2 + sp.H2_a4*T_0**3/3 + sp.H2_a5*T_0**4/4 + sp.H2_a7) - sp.Rg/sp.M_H2*log(p1_0/sp.p_ref)) + mix.gas.m2.q*(sp.Rg/sp.M_H2O*(sp.H2O_a1*log(T_0) + sp.H2O_a2*T_0 + sp.H2O_a3*T_0**2/2 + sp.H2O_a4*T_0**3/3 + sp.H2O_a5*T_0**4/4 + sp.H2O_a7) - sp.Rg/sp.M_H2O*log(p2_0/sp.p_ref))"
time: {end: 5.0, dt: 0.05}
solver: {method: Radau, rtol: 1.0e-10, atol: 1.0e-12}
record: [states, efforts, flows, powers, energies, signals]
