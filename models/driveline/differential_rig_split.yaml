# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Open differential, 200 N·m on the carrier; wheel 1 loaded with 80 N·m, wheel 2 on ice
# (no load torque) from rest: the torques stay equal (100 N·m each), wheel 2 runs away,
# wheel 1 hardly moves (its load takes 80 of its 100 N·m).
bgc: 1
scenario: differential_rig_split
model: differential_rig.yaml
description: Open differential, one wheel loaded, the other on ice.
inputs:
  tau_c: 200.0
  tau_1: {type: step, at: 0.5, before: 0.0, after: 80.0}
  tau_2: 0.0
time: {end: 3.0, dt: 0.005}
solver: {method: Radau, rtol: 1.0e-9, atol: 1.0e-12}
record: [states, efforts, flows, bonds, powers, energies, inputs]
