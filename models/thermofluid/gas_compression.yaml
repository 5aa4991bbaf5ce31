# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Closed, adiabatic compression of an H2/H2O mixture in the 4-port gas C-field of
# models/lib/gas_mixture.yaml (§9.5.1): a piston imposes the volume rate V̇ on the
# mechanical port; no entropy and no mass cross the other ports (zero-flow sources).
# The entropy S and the masses are constant, so Eq. 6.118 gives
# T ∝ V^−(m1 R1 + m2 R2)/(m1 c_v1 + m2 c_v2), the mixture's isentrope, and the work the
# piston does is the rise of the internal energy (true bond graph: the energy audit
# closes with no dissipation).
bgc: 1
model: gas_compression
description: Adiabatic compression of a closed H2/H2O mixture (4-port gas C-field, Eq. 6.118-6.119).
parameters:
  V_0:  {value: 1.0e-3, unit: m^3, description: initial volume, source: "chosen for this example"}
  T_0:  {value: 1073.15, unit: K, description: "initial temperature, also the reference temperature of the species data", source: "chosen: SOFC operating temperature (§9.5.4)"}
  p1_0: {value: 0.6e5, unit: Pa, description: initial partial pressure of H2, source: "chosen for this example"}
  p2_0: {value: 0.4e5, unit: Pa, description: initial partial pressure of H2O, source: "chosen for this example"}
  tau:  {value: 1.0, unit: s, description: "time constant of the compression: V̇ = −(V_0/2)/tau exp(−t/tau)",
         source: "chosen for this example (halves the volume over a few tau)"}
inputs:
  dVdt: {unit: m^3/s, description: "volume rate imposed by the piston (negative: compression)"}
instances:
  sp:  {model: ../lib/gas_species.yaml, parameters: {T_ref: T_0}}
  mix: {model: ../lib/gas_mixture.yaml,
        inputs: {T_r: T_0, p_r: sp.p_ref, R1: sp.R_H2, cv1: sp.cv_H2, h1: sp.h_H2, s1: sp.s_H2,
                 R2: sp.R_H2O, cv2: sp.cv_H2O, h2: sp.h_H2O, s2: sp.s_H2O}}
elements:
  piston: {type: Sf, flow: dVdt, description: "volume rate V̇ imposed on the gas"}
  wall:   {type: Sf, flow: 0, description: "adiabatic wall: no entropy flow"}
  shut1:  {type: Sf, flow: 0, description: "no H2 crosses the boundary"}
  shut2:  {type: Sf, flow: 0, description: "no H2O crosses the boundary"}
bonds:
  - piston -> mix.V
  - wall -> mix.S
  - shut1 -> mix.m1
  - shut2 -> mix.m2
