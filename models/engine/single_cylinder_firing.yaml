# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Firing at 30 % throttle without load: α = 0.3·0.08 = 0.024 (0.08 ≈ 1/12.5, a
# rich full-load mixture, Heywood 1988, §7.1), from 1500 rpm (157.08 rad/s on the
# 0.3 kg m² flywheel) at TDC, for 0.3 s (about eight revolutions).
bgc: 1
scenario: single_cylinder_firing
model: single_cylinder.yaml
description: Single cylinder firing at 30 % throttle, no load, from 1500 rpm.
inputs: {alpha: 0.024, tau_load: 0}
initial: {flywheel.p: 47.124}
time: {end: 0.3, dt: 2.0e-5}
solver: {method: Radau, rtol: 1.0e-8, atol: 1.0e-10}
record: [states, efforts, flows, powers, energies, signals, inputs]
