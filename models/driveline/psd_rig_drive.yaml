# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Engine torque 100 N·m on the carrier from rest, MG1 reacting with −27.8 N·m on the sun
# (the lossless share n/(2(1 + n)) = 0.2778 of the carrier torque), the ring loaded with
# −50 N·m from t = 1 s; then MG1 reverses (+10 N·m) at t = 2 s. Exercises all sign
# combinations of the three powers.
bgc: 1
scenario: psd_rig_drive
model: psd_rig.yaml
description: Engine, MG1 and ring torques from rest on the power-split rig.
inputs:
  tau_e: 100.0
  tau_g: {type: step, at: 2.0, before: -27.78, after: 10.0}
  tau_m: {type: step, at: 1.0, before: 0.0, after: -50.0}
time: {end: 3.0, dt: 0.005}
solver: {method: Radau, rtol: 1.0e-9, atol: 1.0e-12}
record: [states, efforts, flows, bonds, powers, energies, inputs, signals]
