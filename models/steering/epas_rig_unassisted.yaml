# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# The unassisted reference of epas_rig_torque_step.yaml: assist off (motor voltage 0, the
# motor short-circuited), and the 23 N m the assisted pinion sees applied at the rim. At
# rest both runs balance the same pinion torque, so they reach the same rack travel and
# wheel angles: the assist cuts the driver's torque by 23/3 = 7.7.
bgc: 1
scenario: epas_rig_unassisted
model: epas_rig.yaml
description: 23 N*m steering-wheel torque step without assist (motor voltage 0).
parameters: {k_arm: 0.0, c_arm: 0.0, epas.assist: 0.0}
inputs:
  T_driver: {type: step, at: 0.1, before: 0, after: 23.0}
  w_hand: 0
time: {end: 8.0, dt: 0.002}
solver: {method: Radau, rtol: 1.0e-9, atol: 1.0e-12}
record: [states, efforts, flows, powers, energies, inputs, signals]
