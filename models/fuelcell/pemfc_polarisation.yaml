# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Polarisation curve of the PEM cell: from open circuit, the electronic load draws a
# current staircase 0, 1, 2, 5, 10, 20, 40, ..., 155 A (0 to 1.55 A/cm², i_L = 1.6 A/cm²),
# each level held 4 s (the double layer settles within about 1 s at the lowest level,
# τ = C_dl R_ct ≈ 0.2 s at 1 A), the 0.05 s transitions ramped. Every node starts at
# T_op = 353.15 K; the cell warms a few kelvin over the run. V_cell against i_load at
# the end of each level is the static curve; eta_* are the losses one by one.
bgc: 1
scenario: pemfc_polarisation
model: pemfc.yaml
description: Current staircase 0-155 A from open circuit, 4 s per level; polarisation curve and losses.
inputs:
  i_load:
    type: table
    time: [0.0, 4.0, 4.05, 8.0, 8.05, 12.0, 12.05, 16.0, 16.05, 20.0, 20.05, 24.0, 24.05, 28.0, 28.05, 32.0, 32.05, 36.0, 36.05, 40.0, 40.05, 44.0, 44.05, 48.0, 48.05, 52.0, 52.05]
    value: [0.0, 0, 1, 1, 2, 2, 5, 5, 10, 10, 20, 20, 40, 40, 60, 60, 80, 80, 100, 100, 120, 120, 140, 140, 150, 150, 155]
time: {end: 56.0, dt: 0.01}
solver: {method: Radau, rtol: 1.0e-9, atol: 1.0e-10}
record: [states, efforts, flows, powers, energies, signals, inputs]
