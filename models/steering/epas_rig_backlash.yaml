# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# The torque sine of epas_rig_torque_sine.yaml with a gear mesh that has ±2 mrad of play
# at the pinion: the assist loses contact at each reversal of the mesh torque.
bgc: 1
scenario: epas_rig_backlash
model: epas_rig.yaml
description: 3 N*m, 1 Hz torque sine with 2 mrad of gear-mesh backlash.
parameters: {k_arm: 0.0, c_arm: 0.0, epas.backlash: 0.002}
inputs:
  T_driver: {type: sine, amplitude: 3.0, frequency: 1.0}
  w_hand: 0
time: {end: 4.0, dt: 0.001}
solver: {method: Radau, rtol: 1.0e-8, atol: 1.0e-10}
record: [states, efforts, flows, powers, energies, inputs, signals]
