# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Motored engine: ports working, no fuel, the crank turned at about 1500 rpm
# (157.08 rad/s on a 100 kg m² flywheel: nearly constant speed) for six revolutions
# from TDC. After the first gas exchange the loop repeats; its net work is negative
# (pumping through the ports and heat to the block).
bgc: 1
scenario: single_cylinder_motored
model: single_cylinder.yaml
description: Motored cylinder (no fuel) at about 1500 rpm for six revolutions.
parameters: {J_fly: 100.0}
inputs: {alpha: 0, tau_load: 0}
initial: {flywheel.p: 15708.0}
time: {end: 0.24, dt: 2.0e-5}
solver: {method: Radau, rtol: 1.0e-8, atol: 1.0e-10}
record: [states, efforts, flows, powers, energies, signals, inputs]
