# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Emergency stop from 100 km/h with the library-built ABS quarter car on a surface of
# friction factor mu_s (default 1: dry asphalt, the run of abs_quarter_car_lib_stop.yaml).
# 10 s is long enough to stop on snow (mu_s = 0.3: about 8.5 s); the output grid is
# 1 ms (the controller's period) and the stop event ends the motion at x_stop.
bgc: 1
scenario: abs_quarter_car_lib_mu_stop
model: abs_quarter_car_lib_mu.yaml
description: ABS emergency stop from 100 km/h on a surface of friction factor mu_s.
initial:
  car.body.p: 9444.444444444445
  front.wheel.p: 111.11111111111111
time: {end: 10.0, dt: 0.001}
solver: {method: Radau, rtol: 1.0e-6, atol: 1.0e-9}
record: [states, flows, discrete, signals]
