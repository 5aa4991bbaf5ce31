# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# The first 40 s of power_split_hybrid_wltc.yaml (launch in EV mode, engine starts and
# stops, regeneration on the first deceleration): the short variant the unmarked tests run.
bgc: 1
scenario: power_split_hybrid_wltc_40s
model: power_split_hybrid.yaml
description: Power-split hybrid on the first 40 s of the WLTC class 3 cycle.
inputs:
  v_ref: {type: table, csv: wltc_class3_first_200s.csv, time_column: time, value_column: speed}
time: {end: 40.0, dt: 0.025}
solver: {method: Radau, rtol: 1.0e-6, atol: 1.0e-6}
record: [states, efforts, flows, powers, energies, discrete, signals, inputs]
