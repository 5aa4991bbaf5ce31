# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# A 3 N m torque step on the steering wheel at t = 0.1 s, hands otherwise off, driving
# (aligning stiffness 316 N m/rad per wheel). The boost curve adds 8·(3 − 0.5) = 20 N m at
# the pinion: 23 N m in all, 7.7 times the driver's torque (compare
# epas_rig_unassisted.yaml, which needs 23 N m at the rim for the same rack travel).
bgc: 1
scenario: epas_rig_torque_step
model: epas_rig.yaml
description: 3 N*m steering-wheel torque step with assist.
parameters: {k_arm: 0.0, c_arm: 0.0}
inputs:
  T_driver: {type: step, at: 0.1, before: 0, after: 3.0}
  w_hand: 0
time: {end: 8.0, dt: 0.002}
solver: {method: Radau, rtol: 1.0e-9, atol: 1.0e-12}
record: [states, efforts, flows, powers, energies, inputs, signals]
