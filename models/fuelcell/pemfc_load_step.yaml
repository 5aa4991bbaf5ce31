# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Double-layer transient of the PEM cell at constant temperature: the electronic load
# steps from 50 A (0.5 A/cm²) to 55 A at t = 20 ms. The ohmic drop follows at once
# (R_ohm Δi = 1.5 mV); the activation overvoltages settle with the double-layer time
# constants τ = C_dl R_ct, R_ct = dη/di at 55 A (about 1.7 ms at the cathode, 1.2 ms at
# the anode).
# Isothermal setting: the thermal capacities are made 10⁶ times larger (the R·C closed
# form is for a fixed temperature; with the cell's own capacities the electrodes would
# warm by a fraction of a kelvin over the run, which moves η by a fraction of a mV,
# comparable with the 3 mV transient). The double layers start in equilibrium with
# 50 A at T_op: η = (2RT/(n_e F)) asinh(i/(2 i_0 A)), q = C_dl A η.
bgc: 1
scenario: pemfc_load_step
model: pemfc.yaml
description: Load current step 50 A -> 55 A at 20 ms, isothermal at 353.15 K; double-layer transient.
parameters: {m_p: 54000.0, m_e: 1000.0, m_m: 1000.0}
inputs:
  i_load: {type: step, at: 0.02, before: 50.0, after: 55.0}
initial:
  dl_a.q: "c_dl*A_cell*2*Rg*T_op/(n_e*Fa)*asinh(50/(2*i0_a*A_cell))"
  dl_c.q: "c_dl*A_cell*2*Rg*T_op/(n_e*Fa)*asinh(50/(2*i0_c*A_cell))"
time: {end: 0.1, dt: 2.0e-5}
solver: {method: Radau, rtol: 1.0e-10, atol: 1.0e-12}
record: [states, efforts, flows, powers, energies, signals, inputs]
