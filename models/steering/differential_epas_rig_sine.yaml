# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# A 3 N m, 0.5 Hz sine of steering-wheel torque on the differential-type EPAS.
bgc: 1
scenario: differential_epas_rig_sine
model: differential_epas_rig.yaml
description: 3 N*m, 0.5 Hz sine of steering-wheel torque on the differential-type EPAS.
inputs:
  T_driver: {type: sine, amplitude: 3.0, frequency: 0.5}
time: {end: 6.0, dt: 0.002}
solver: {method: Radau, rtol: 1.0e-8, atol: 1.0e-10}
record: [states, efforts, flows, powers, energies, inputs, signals]
