# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Two rigid vessels of H2/H2O (4-port gas C-fields, models/lib/gas_mixture.yaml) joined by
# a valve (6-port convection field, models/lib/gas_convection.yaml, Eq. 6.121–6.126).
# Isolated and adiabatic: the masses of each species and the total internal energy are
# conserved, the pressures equalise, and the valve produces entropy (Eq. 6.125) while
# gas flows. The vessels' volume ports are held by zero volume-rate sources (rigid walls).
#   va{V} <- Sf:rigid_a      va{S, m1, m2} -> conv{S_a, m1_a, m2_a}
#   vb{V} <- Sf:rigid_b      conv{S_b, m1_b, m2_b} -> vb{S, m1, m2}
bgc: 1
model: gas_mixing_rig
description: Two H2/H2O vessels joined by a linear-nozzle valve (4-port C-fields and the 6-port convection field).
parameters:
  V_a:  {value: 1.0e-3, unit: m^3, description: volume of vessel a, source: "chosen for this example"}
  V_b:  {value: 2.0e-3, unit: m^3, description: volume of vessel b, source: "chosen for this example"}
  T_a0: {value: 1123.15, unit: K, description: initial temperature in a, source: "chosen for this example"}
  T_b0: {value: 1023.15, unit: K, description: initial temperature in b, source: "chosen for this example"}
  pH_a0: {value: 1.08e5, unit: Pa, description: initial H2 partial pressure in a, source: "chosen for this example"}
  pW_a0: {value: 0.12e5, unit: Pa, description: initial H2O partial pressure in a, source: "chosen for this example"}
  pH_b0: {value: 0.30e5, unit: Pa, description: initial H2 partial pressure in b, source: "chosen for this example"}
  pW_b0: {value: 0.70e5, unit: Pa, description: initial H2O partial pressure in b, source: "chosen for this example"}
  K_v:  {value: 2.0e-9, unit: kg/(s*Pa), description: "valve coefficient K of Eq. 6.122",
         source: "chosen for this example: equalises the pressures in about a second"}
instances:
  sp: {model: ../lib/gas_species.yaml}
  va: {model: ../lib/gas_mixture.yaml,
       inputs: {T_r: sp.T_ref, p_r: sp.p_ref, R1: sp.R_H2, cv1: sp.cv_H2, h1: sp.h_H2, s1: sp.s_H2,
                R2: sp.R_H2O, cv2: sp.cv_H2O, h2: sp.h_H2O, s2: sp.s_H2O}}
  vb: {model: ../lib/gas_mixture.yaml,
       inputs: {T_r: sp.T_ref, p_r: sp.p_ref, R1: sp.R_H2, cv1: sp.cv_H2, h1: sp.h_H2, s1: sp.s_H2,
                R2: sp.R_H2O, cv2: sp.cv_H2O, h2: sp.h_H2O, s2: sp.s_H2O}}
  valve: {model: ../lib/gas_convection.yaml, parameters: {K: K_v},
          inputs: {T_r: sp.T_ref, p_r: sp.p_ref, R1: sp.R_H2, cv1: sp.cv_H2, h1: sp.h_H2, s1: sp.s_H2,
                   R2: sp.R_H2O, cv2: sp.cv_H2O, h2: sp.h_H2O, s2: sp.s_H2O}}
elements:
  rigid_a: {type: Sf, flow: 0, description: "rigid wall of vessel a (V̇ = 0)"}
  rigid_b: {type: Sf, flow: 0, description: "rigid wall of vessel b (V̇ = 0)"}
bonds:
  - rigid_a -> va.V
  - rigid_b -> vb.V
  - va.S -> valve.S_a
  - va.m1 -> valve.m1_a
  - va.m2 -> valve.m2_a
  - valve.S_b -> vb.S
  - valve.m1_b -> vb.m1
  - valve.m2_b -> vb.m2
