# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# The first 200 s of the WLTC class 3 cycle (low phase: a first trip to 44.5 km/h, a stop
# from 99 s to 138 s, a second trip to 38 km/h), the speed table of UN GTR No. 15 (WLTP),
# Annex 1, as distributed with the European Commission JRC's `wltp` package
# (wltp/cycles/V_class3b.txt; the low phase is the same for classes 3a and 3b), written at
# 1 s into wltc_class3_first_200s.csv (km/h and m/s; linear interpolation in between).
# The car starts at rest with the engine off and the battery at SOC 0.6.
# Output every 25 ms: every controller sample is an output time, and so is the middle of
# every sample period (the instantaneous checks use those: right after a sample the
# inverters' current loops move the currents to the new commands within about 1 ms).
bgc: 1
scenario: power_split_hybrid_wltc
model: power_split_hybrid.yaml
description: Power-split hybrid on the first 200 s of the WLTC class 3 cycle.
inputs:
  v_ref: {type: table, csv: wltc_class3_first_200s.csv, time_column: time, value_column: speed}
time: {end: 200.0, dt: 0.025}
solver: {method: Radau, rtol: 1.0e-6, atol: 1.0e-6}
record: [states, efforts, flows, powers, energies, discrete, signals, inputs]
