# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# The clutch pedal within one run (§1.11-1.12): while the starter cranks the V8
# (first gear, vehicle at rest), the pedal is up (unclutched) for 50 ms, then
# partly engaged (0.3) for 60 ms, then fully clutched. Watch the transmitted torque
# and the slip:
#   python -m bgc plot outputs/v8_clutch.h5 clutch clutch_torque
#   python -m bgc plot outputs/v8_clutch.h5 flywheel.f gear_in.f
# The audit reports the energy the moving pedal puts into the clutch spring
# (audit.modulation, ½ K_c (d clutch/dt) q²: a modulated C does not conserve energy).
bgc: 1
scenario: v8_clutch
model: v8_engine.yaml
description: Clutch pedal unclutched, partial, clutched while the starter cranks the V8.
inputs:
  clutch: {type: table, time: [0, 0.05, 0.06, 0.11, 0.12, 0.2], value: [0, 0, 0.3, 0.3, 1, 1]}
time: {end: 0.2, dt: 1.0e-4}
solver: {method: Radau, rtol: 1.0e-6, atol: 1.0e-8}
record: [states, signals, energies, powers, inputs, clutch_spring.e, clutch_damper.e, gear_in.f, flywheel.f]
