# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# 50 N·m on the carrier of the differential with the right side gear held, from rest.
bgc: 1
scenario: differential_held_drive
model: differential_held.yaml
description: One side gear held, 50 N*m on the carrier.
inputs:
  tau_c: 50.0
time: {end: 3.0, dt: 0.01}
solver: {method: Radau, rtol: 1.0e-9, atol: 1.0e-12}
record: [states, efforts, flows, bonds, powers, energies, inputs]
