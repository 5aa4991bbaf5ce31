# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Duty-cycle ramp of the PWM valve on the clutch slip bench: D held at 0.2 for 0.1 s
# (the cavity fills), then ramped to 0.8 over 0.6 s and held. The clutch pressure and
# torque rise monotonically with the duty (mean over each PWM period).
bgc: 1
scenario: clutch_valve_rig_ramp
model: clutch_valve_rig.yaml
description: Duty-cycle ramp 0.2 -> 0.8 over 0.6 s from t = 0.1 s; line pressure 10 bar.
inputs:
  duty: {type: ramp, start: 0.1, slope: 1.0, initial: 0.2, stop: 0.7}
  valve.P_line: 1.0e6
initial:
  valve.pack.q: "-valve.F_r0/valve.k_stop"     # piston at rest on its stop under the return spring's preload
time: {end: 0.8, dt: 0.0001}
solver: {method: Radau, rtol: 1.0e-6, atol: 1.0e-16, max_step: 0.0002}
record: [states, efforts, flows, powers, energies, inputs, signals]
