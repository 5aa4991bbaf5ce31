# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# The parking manoeuvre of epas_rig_parking.yaml with the assist off (the motor turns
# freely): the driver carries the whole pinion torque, 33 N m, six times the assisted
# effort although the wheels turn less (torsion bar and arms twist more: 4.0° instead of
# 5.3° at the left wheel); per unit rack force the assist cuts the effort by 8.25.
bgc: 1
scenario: epas_rig_parking_unassisted
model: epas_rig.yaml
description: Parking as epas_rig_parking.yaml without assist.
parameters: {k_sa: 4000.0, epas.assist: 0.0}
inputs:
  T_driver: 0
  w_hand: {type: pulse, amplitude: 1.5707963267948966, start: 0.2, width: 1.0, base: 0}
time: {end: 8.0, dt: 0.002}
solver: {method: Radau, rtol: 1.0e-9, atol: 1.0e-12}
record: [states, efforts, flows, powers, energies, inputs, signals]
