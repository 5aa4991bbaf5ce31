# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Parking: the driver turns the steering wheel by 90° in 1 s (from t = 0.2 s) and holds it
# against the high self-aligning stiffness of tyres scrubbing at standstill, 4 kN m/rad
# per wheel (twice the driving value). At rest the pinion carries 44.2 N m, the driver
# 5.35 N m of it (the boost curve the rest: 8.25 times less than the pinion torque).
bgc: 1
scenario: epas_rig_parking
model: epas_rig.yaml
description: Parking, steering wheel turned 90 deg in 1 s against high aligning stiffness, with assist.
parameters: {k_sa: 4000.0}
inputs:
  T_driver: 0
  w_hand: {type: pulse, amplitude: 1.5707963267948966, start: 0.2, width: 1.0, base: 0}
time: {end: 8.0, dt: 0.002}
solver: {method: Radau, rtol: 1.0e-9, atol: 1.0e-12}
record: [states, efforts, flows, powers, energies, inputs, signals]
