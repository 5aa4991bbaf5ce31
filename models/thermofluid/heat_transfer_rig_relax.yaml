# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Hot body at 1173 K, cold body at 973 K, relaxing towards their common temperature.
bgc: 1
scenario: heat_transfer_rig_relax
model: heat_transfer_rig.yaml
description: Two thermal masses relax to a common temperature by conduction and radiation.
time: {end: 600.0, dt: 2.0}
solver: {method: Radau, rtol: 1.0e-10, atol: 1.0e-12}
record: [states, efforts, flows, powers, energies, signals]
