# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# A slalom-like steering input: steering-wheel angle 100° sin(2π·0.5 t), the ±100° range
# of §1.15.2 with its 25:1 ratio (road wheels within about ±4°). The hand rate is the
# derivative, 100° · π rad/s · cos(π t).
bgc: 1
scenario: ackermann_rig_hand_sine
model: ackermann_rig.yaml
description: Steering-wheel angle 100 deg sine at 0.5 Hz through the driver's arms.
inputs:
  T_driver: 0
  w_hand: {type: sine, amplitude: 5.483113556160755, frequency: 0.5, phase: 1.5707963267948966}
time: {end: 6.0, dt: 0.002}
solver: {method: Radau, rtol: 1.0e-8, atol: 1.0e-10}
record: [states, efforts, flows, powers, energies, inputs, signals]
