# yaml-language-server: $schema=../../schemas/bgc-sweep.schema.json
# ABS stopping distance over surface friction: a Monte Carlo of emergency stops from
# 100 km/h with the library-built ABS quarter car (Eq. 6.73-6.75, Fig. 6.61) on surfaces
# drawn uniformly between packed snow (mu_s = 0.3, friction peak 0.35) and dry asphalt
# (mu_s = 1, peak 1.17). The stop event records the distance x_stop and time t_stop;
# every run lasts 10 s, enough to stop on the slipperiest surface (about 8 s), and
# `stopped` says that it did.
#   bgc sweep models/studies/abs_stopping_distance_mc.yaml
#   bgc sweep-map outputs/abs_stopping_distance_mc.nc stop_distance -o outputs/abs_stop_mc.png
bgc: 1
sweep: abs_stopping_distance_mc
scenario: ../braking/abs_quarter_car_lib_mu_stop.yaml
description: ABS stopping distance from 100 km/h over surface friction factor mu_s ~ U(0.3, 1.0), 24 seeded draws
random:
  runs: 24
  seed: 13
  draw:
    mu_s: {uniform: [0.3, 1.0]}
summary:
  stop_distance: {final: x_stop, unit: m}
  stop_time: {final: t_stop, unit: s}
  stopped: {final: stopped, unit: "1"}
record: [x_stop, t_stop, stopped, car.body.f, front.slip]
