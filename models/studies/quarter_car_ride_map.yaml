# yaml-language-server: $schema=../../schemas/bgc-sweep.schema.json
# Ride comfort against road holding of the passive quarter car (chapter §2.2.4) on the
# ISO 8608 class B multisine road at 20 m/s: body-acceleration RMS and dynamic tyre-load
# RMS over suspension stiffness x damping, in the steady state: 12-s runs, statistics over
# the last 8 s (four road periods) once the start-up transient has decayed.
#   bgc sweep models/studies/quarter_car_ride_map.yaml
#   bgc sweep-map outputs/quarter_car_ride_map.nc body_acc_rms -o outputs/ride_map_acc.png
#   bgc sweep-map outputs/quarter_car_ride_map.nc tyre_load_rms -o outputs/ride_map_tyre.png
bgc: 1
sweep: quarter_car_ride_map
scenario: ../suspension/passive_quarter_car_road.yaml
description: body-acceleration and tyre-load RMS over a ks x cs grid (7 x 7 runs)
t_end: 12.0
grid:
  ks: {from: 8000, to: 40000, num: 7}     # N/m
  cs: {from: 400, to: 4000, num: 7}       # N s/m
summary:
  body_acc_rms: {rms: body.e, divide_by: ms, after: 4.0, unit: m/s^2}   # net body force / body mass
  tyre_load_rms: {rms: tyre.e, after: 4.0, unit: N}      # no gravity: tyre.e is the dynamic load
record: [body.e, tyre.e]
