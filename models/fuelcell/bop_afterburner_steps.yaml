# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Afterburner fed with the exhaust of a hydrogen SOFC at FU = 0.8 and OU = 0.125 (the
# chapter's values, §9.5.4) at about 100 A per cell: anode exhaust 1.04e-6 kg/s H2 and
# 3.73e-5 kg/s H2O (of 5.2e-6 kg/s H2 supplied), cathode exhaust 1.16e-4 kg/s O2 and
# 4.36e-4 kg/s N2 (air), all at 1073 K. At t = 5 s the hydrogen in the exhaust doubles
# (fuel utilisation falling to 0.6), at t = 10 s the exhaust temperature drops to 1000 K.
bgc: 1
scenario: bop_afterburner_steps
model: bop_afterburner_rig.yaml
description: Afterburner from 1073 K, exhaust hydrogen doubled at 5 s, exhaust 73 K colder at 10 s.
inputs:
  mdot_H2: {type: step, at: 5.0, before: 1.04e-6, after: 2.08e-6}
  mdot_H2O: {type: constant, value: 3.73e-5}
  mdot_O2: {type: constant, value: 1.16e-4}
  mdot_N2: {type: constant, value: 4.36e-4}
  T_in: {type: step, at: 10.0, before: 1073.0, after: 1000.0}
time: {end: 15.0, dt: 0.005}
solver: {method: Radau, rtol: 1.0e-10, atol: 1.0e-10}
record: [states, efforts, flows, signals, inputs]
