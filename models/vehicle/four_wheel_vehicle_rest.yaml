# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# The vehicle at rest (set speed 0), released with unloaded springs and tyres: the body
# sinks and settles to the static loads, m_s g b/(2L) on each front corner and
# m_s g a/(2L) on each rear corner, the tyres carrying these plus the unsprung weight.
bgc: 1
scenario: four_wheel_vehicle_rest
model: four_wheel_vehicle.yaml
description: "Vehicle at rest released with unloaded springs: settles to the static axle loads"
inputs:
  v_set: {type: constant, value: 0.0}
time: {end: 10.0, dt: 0.01}
solver: {method: Radau, rtol: 1.0e-8, atol: 1.0e-10}
record: [states, signals]
