# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# The split of differential_rig_split.yaml with the limited-slip clutch (capacity 60 N·m,
# engaging above 2 rad/s of side-gear slip): once wheel 2 runs away the clutch passes
# torque to the loaded wheel 1.
bgc: 1
scenario: differential_rig_lsd
model: differential_rig.yaml
description: Limited-slip differential, one wheel loaded, the other on ice.
parameters: {T_lsd: 60.0}
inputs:
  tau_c: 200.0
  tau_1: {type: step, at: 0.5, before: 0.0, after: 80.0}
  tau_2: 0.0
time: {end: 3.0, dt: 0.005}
solver: {method: Radau, rtol: 1.0e-9, atol: 1.0e-12}
record: [states, efforts, flows, bonds, powers, energies, inputs]
