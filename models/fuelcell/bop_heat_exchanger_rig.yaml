# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Test rig of the counterflow heat exchanger (models/lib/bop_heat_exchanger.yaml): the
# mass flows and inlet temperatures are inputs; the ports stay open (no wall losses).
bgc: 1
model: bop_heat_exchanger_rig
description: Counterflow heat exchanger driven by its inlet mass flows and temperatures.
inputs:
  mdot_h: {unit: kg/s, default: 0.01, description: hot-side mass flow}
  mdot_c: {unit: kg/s, default: 0.012, description: cold-side mass flow}
  T_hi:   {unit: K, default: 1200.0, description: hot inlet temperature}
  T_ci:   {unit: K, default: 300.0, description: cold inlet temperature}
instances:
  hx: {model: ../lib/bop_heat_exchanger.yaml, inputs: {mdot_h: mdot_h, mdot_c: mdot_c, T_hi: T_hi, T_ci: T_ci}}
