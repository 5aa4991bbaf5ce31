# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# The exchanger starts with the hot fluid at 1200 K and the cold at 300 K (the inlet
# temperatures) and settles; at t = 20 s the cold mass flow steps from 0.012 to
# 0.008 kg/s (C_r from 0.908 to 0.735, and the cold side becomes the C_min side),
# and at t = 40 s the hot inlet temperature steps from 1200 K to 1000 K.
bgc: 1
scenario: bop_heat_exchanger_steps
model: bop_heat_exchanger_rig.yaml
description: Counterflow exchanger settling, then a cold-flow step and a hot-inlet step.
inputs:
  mdot_h: {type: constant, value: 0.01}
  mdot_c: {type: step, at: 20.0, before: 0.012, after: 0.008}
  T_hi: {type: step, at: 40.0, before: 1200.0, after: 1000.0}
  T_ci: {type: constant, value: 300.0}
time: {end: 60.0, dt: 0.01}
solver: {method: Radau, rtol: 1.0e-10, atol: 1.0e-10}
record: [states, efforts, flows, signals, inputs]
