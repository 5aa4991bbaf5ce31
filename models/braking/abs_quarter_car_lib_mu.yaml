# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# The library-built ABS quarter car (abs_quarter_car_lib.yaml) on a surface of adjustable
# friction: the wheel's Burckhardt curve (Eq. 6.4, dry asphalt) is scaled by mu_s,
#   mu(sigma) = mu_s * [C1 (1 - exp(-C2 sigma)) - C3 sigma],
# by passing mu_s*C1 and mu_s*C3 to the wheel instance (C2 unchanged). Scaling the whole
# curve keeps the slip of its peak (about 0.17) where it is, so the ABS thresholds of
# Eq. 6.75 (0.2 and 0.25) sit in the same place on every surface and only the friction
# level changes: mu_s = 1 is dry asphalt (peak 1.17), about 0.7 wet asphalt, 0.3 packed
# snow (peak 0.35). Used by the stopping-distance Monte Carlo in models/studies/.
bgc: 1
model: abs_quarter_car_lib_mu
description: Library-built ABS quarter car whose tyre friction curve is scaled by a surface factor mu_s.
instances:
  car:   {model: ../lib/quarter_vehicle.yaml}
  front: {model: ../lib/wheel.yaml, inputs: {F_z: car.F_z},
          parameters: {C1: "mu_s*C1_dry", C3: "mu_s*C3_dry"}}
  brake: {model: ../lib/brake.yaml, inputs: {tau_b: ecu.tau_b}}
  ecu:   {model: ../lib/abs_controller.yaml, inputs: {slip: front.slip}}
parameters:
  mu_s:   {value: 1.0, unit: "1", description: "surface friction factor: scales the whole tyre friction curve",
           source: "modelling choice (1: dry asphalt)", latex: "\\mu_{s}"}
  C1_dry: {value: 1.2801, unit: "1", description: "Burckhardt C1 (Eq. 6.4), dry asphalt",
           source: "Burckhardt 1993; Kiencke & Nielsen, Automotive Control Systems (dry asphalt)",
           latex: "C_{1,dry}"}
  C3_dry: {value: 0.52, unit: "1", description: "Burckhardt C3 (Eq. 6.4), dry asphalt",
           source: "Burckhardt 1993; Kiencke & Nielsen, Automotive Control Systems (dry asphalt)",
           latex: "C_{3,dry}"}
  v_stop: {value: 0.1, unit: m/s, description: the stop event fires when the vehicle speed falls through this,
           source: "modelling choice"}
discrete:
  stopped: {initial: 0.0, unit: "1", description: 1 once the vehicle has stopped}
  t_stop:  {initial: 0.0, unit: s, description: time of the stop}
  x_stop:  {initial: 0.0, unit: m, description: stopping distance}
events:
  stop:
    when: "car.body.f - v_stop"
    direction: falling
    set: {car.body.p: 0, front.wheel.p: 0, stopped: 1, t_stop: t, x_stop: car.body.q}
    description: the vehicle has stopped; at v = w = 0 all forces vanish and it stays at rest
elements: {}
bonds:
  - car.hub -> front.hub
  - front.axle -> brake.axle
