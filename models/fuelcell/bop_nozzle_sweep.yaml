# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Pressure-ratio sweep of the nozzle valve: side 1 at 2 bar and 800 K, side 2 (300 K)
# ramped from 0.4 bar to 5 bar over 10 s: choked forward flow (p_2/p_1 < 0.528), subsonic
# forward flow, no flow at p_2 = p_1 (t ≈ 3.48 s), reversed subsonic flow, and reversed
# choked flow (p_1/p_2 < 0.528 above 3.79 bar). The valve is half open.
bgc: 1
scenario: bop_nozzle_sweep
model: bop_nozzle_rig.yaml
description: Downstream pressure ramp 0.4 -> 5 bar against 2 bar upstream; choked, subsonic and reversed flow.
inputs:
  p_2: {type: ramp, initial: 4.0e4, slope: 4.6e4, start: 0.0, stop: 10.0}
  x_v: {type: constant, value: 0.5}
time: {end: 10.0, dt: 0.01}
solver: {method: Radau, rtol: 1.0e-10, atol: 1.0e-14}
record: [states, efforts, flows, signals, inputs]
