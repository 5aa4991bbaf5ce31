# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Duty-cycle steps of the PWM valve on the clutch slip bench: D = 0.3 from the start
# (the cavity fills from empty), 0.5 at 0.25 s and 0.7 at 0.5 s. Each level settles to the
# orifice bridges' steady pressure (tests/validation/test_clutch_pressure_valve.py).
# Plot: bgc plot outputs/clutch_valve_rig_step.h5 duty valve.cavity.e valve.cav_s.e clutch.e -o valve_step.png
bgc: 1
scenario: clutch_valve_rig_step
model: clutch_valve_rig.yaml
description: Duty-cycle steps 0.3 -> 0.5 -> 0.7 at 0.25 s and 0.5 s; line pressure 10 bar.
inputs:
  duty: {type: expression, expr: "if_(t < 0.25, 0.3, if_(t < 0.5, 0.5, 0.7))"}
  valve.P_line: 1.0e6
initial:
  valve.pack.q: "-valve.F_r0/valve.k_stop"     # piston at rest on its stop under the return spring's preload
time: {end: 0.75, dt: 0.0001}
solver: {method: Radau, rtol: 1.0e-6, atol: 1.0e-16, max_step: 0.0002}
record: [states, efforts, flows, powers, energies, inputs, signals]
