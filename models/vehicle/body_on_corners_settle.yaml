# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# The body is released at rest with the springs at their unloaded length and
# settles under gravity (heave, pitch and roll damped by the corner dampers).
bgc: 1
scenario: body_on_corners_settle
model: body_on_corners.yaml
description: Release at rest with unloaded springs; settle to the static corner loads.
time: {end: 10.0, dt: 0.01}
solver: {method: Radau, rtol: 1.0e-9, atol: 1.0e-11}
record: [states, signals]
