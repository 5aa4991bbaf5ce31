# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Fig. 6.8a: a 4 N m torque step on the steering wheel at t = 0.1 s, hands otherwise off
# (arm stiffness and damping zero). The steering mode (J_st n_st² = 28.8 kg m² against
# 2 k_sa = 4 kN m/rad, damping ratio 0.44) has decayed to below 1e-9 of the step by 3 s;
# the steady wheel angles are about 1.4°, the steering wheel about 36°.
bgc: 1
scenario: ackermann_rig_torque_step
model: ackermann_rig.yaml
description: 4 N*m steering-wheel torque step, road wheels against aligning stiffness.
parameters: {k_arm: 0.0, c_arm: 0.0}
inputs:
  T_driver: {type: step, at: 0.1, before: 0, after: 4.0}
  w_hand: 0
time: {end: 3.0, dt: 0.001}
solver: {method: Radau, rtol: 1.0e-10, atol: 1.0e-12}
record: [states, efforts, flows, powers, energies, inputs, signals]
