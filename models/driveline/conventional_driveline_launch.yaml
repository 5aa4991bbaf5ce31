# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Launch from rest in first gear: engine idling at 85 rad/s (engine.p = J_e·85), throttle 0.3
# from 0.2 s, the clutch pressure ramped from 0 to 5 bar over 1.5 s from t = 0.5 s (capacity
# 300 N·m); a tip-out (throttle 0) at 3.5 s, so that the gear meshes cross their backlash to
# the coast flanks, and a tip-in to full throttle at 4 s, which sends them back across the gap
# and excites the driveline shuffle (the propeller shaft against the vehicle).
bgc: 1
scenario: conventional_driveline_launch
model: conventional_driveline.yaml
description: Launch with clutch engagement and a tip-in in first gear.
inputs:
  thr: {type: expression, expr: "if_(t < 0.2, 0.0, if_(t < 3.5, 0.3, if_(t < 4.0, 0.0, 1.0)))"}
  p_c: {type: ramp, start: 0.5, slope: 333333.3, initial: 0.0, stop: 2.0}
initial:
  engine.p: 12.75
time: {end: 5.0, dt: 0.002}
solver: {method: Radau, rtol: 1.0e-6, atol: 1.0e-8}
record: [states, efforts, flows, bonds, powers, energies, inputs, signals]
