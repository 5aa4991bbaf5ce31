# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Start-up of the V8 (§1.12): 30 % throttle, clutch disengaged, the crank at rest
# with cylinder 1 at TDC; the starter turns it at up to 200 rpm with enriched fuel
# for three revolutions, then is switched off and the fuel follows the throttle.
bgc: 1
scenario: v8_start
model: v8_engine.yaml
description: V8 start-up at 30 % throttle, driveline disengaged.
inputs: {clutch: 0}
time: {end: 2.0, dt: 1.0e-4}
solver: {method: Radau, rtol: 1.0e-6, atol: 1.0e-8}
record: [states, efforts, flows, powers, energies, signals, inputs]
