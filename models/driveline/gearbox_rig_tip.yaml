# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# 50 N·m on the input from rest until the gearbox runs steadily (2 s), then a tip-out to
# −20 N·m: both meshes cross their backlash gap and the flanks change.
bgc: 1
scenario: gearbox_rig_tip
model: gearbox_rig.yaml
description: Drive at 50 N*m to steady state, then overrun at -20 N*m through the backlash.
inputs:
  tau_in: {type: step, at: 2.0, before: 50.0, after: -20.0}
time: {end: 2.5, dt: 0.0005}
solver: {method: Radau, rtol: 1.0e-8, atol: 1.0e-10}
record: [states, efforts, flows, bonds, powers, energies, inputs, signals]
