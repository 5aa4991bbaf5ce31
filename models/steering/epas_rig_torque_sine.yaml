# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Steering-wheel torque 3 N m · sin(2π·1 Hz t), hands otherwise off, with assist: the
# assist follows the boost curve (dead band ±0.5 N m at every zero crossing).
bgc: 1
scenario: epas_rig_torque_sine
model: epas_rig.yaml
description: 3 N*m, 1 Hz sine of steering-wheel torque with assist.
parameters: {k_arm: 0.0, c_arm: 0.0}
inputs:
  T_driver: {type: sine, amplitude: 3.0, frequency: 1.0}
  w_hand: 0
time: {end: 4.0, dt: 0.001}
solver: {method: Radau, rtol: 1.0e-8, atol: 1.0e-10}
record: [states, efforts, flows, powers, energies, inputs, signals]
