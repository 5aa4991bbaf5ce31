# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# A 3 N m torque step on the steering wheel at t = 0.1 s. At rest the differential's torque
# is n_1·3 = 49.5 N m, turning the road wheels by 49.5/4000 = 0.71°; the motor holds
# 49.5/n_2 = 0.136 N m (2.7 A) and supplies a quarter of the angle (G_d = 0.5 asks for a
# third; the position loop lags by R_a τ_d/(K_t n_2 K_p) = 1.2 mrad). The slowest mode, the
# steering wheel against the column spring and the reflected aligning stiffness (damped
# by the column alone: 2.4 1/s at 16 rad/s), has decayed to 1e-8 by 8 s.
bgc: 1
scenario: differential_epas_rig_torque_step
model: differential_epas_rig.yaml
description: 3 N*m steering-wheel torque step on the differential-type EPAS.
inputs:
  T_driver: {type: step, at: 0.1, before: 0, after: 3.0}
time: {end: 8.0, dt: 0.002}
solver: {method: Radau, rtol: 1.0e-10, atol: 1.0e-12}
record: [states, efforts, flows, powers, energies, inputs, signals]
