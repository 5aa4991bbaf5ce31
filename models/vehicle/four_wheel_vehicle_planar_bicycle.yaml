# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# The library's planar bicycle model (models/braking/bicycle_abs.yaml) as the 6-DOF car
# of four_wheel_vehicle_planar.yaml: the same step steer, 0.01 rad ramped in 1-1.2 s at
# 13.88 m/s (tests/validation/test_four_wheel_vehicle_planar.py compares the two runs).
#
# Overrides (the 6-DOF car, four_wheel_vehicle.yaml):
#   m_v = m_s + 4 m_w = 1660 kg; the wheel masses move the centre of mass
#     x_g = 2 m_w (a - b)/m_v = -0.025417 m behind the body's, so a' = a - x_g = 1.080217 m,
#     b' = b + x_g = 1.556783 m (L = 2.637 m); the axle loads m_v g b'/L = 9613.8 N,
#     m_v g a'/L = 6670.8 N are those of the 6-DOF car at rest;
#   J_v = J_z + sum m_w (x_i^2 + y_i^2) - m_v x_g^2 = 2869.96 kg m^2 (body m_s a b, wheel
#     masses as points at (a, ±c), (-b, ±c));
#   r_w = 0.31 m, set speed 13.88 m/s and the 6-DOF car's PI gains k_p = 1029.2,
#     k_i = 514.6; no drag (c_aero = 0, as the 6-DOF run: see its header);
#   vs_eps = 0.01 m/s as the 6-DOF wheels' (it only smooths the force direction);
#   the tyres keep C_alpha = 80 000 N/rad (the 6-DOF scenario matches its B to it).
# Starts at 13.88 m/s with the wheels rolling; ends before the ABS starts (17 s).
bgc: 1
scenario: four_wheel_vehicle_planar_bicycle
model: ../braking/bicycle_abs.yaml
description: "Bicycle model as the 6-DOF car: step steer 0.01 rad at 13.88 m/s (planar limit reference)"
parameters:
  m_v: 1660.0
  J_v: 2869.9612419277114
  a: 1.0802168674698795
  b: 1.5567831325301205
  r_w: 0.31
  c_aero: 0.0
  v_set: 13.88
  k_p: 1029.2
  k_i: 514.6
  vs_eps: 0.01
inputs:
  delta: {type: ramp, start: 1.0, slope: 0.05, stop: 1.2}
initial:
  body_x.p: "m_v*13.88"
  wheel_f.p: "2*J_w*13.88/r_w"
  wheel_r.p: "2*J_w*13.88/r_w"
time: {end: 6.0, dt: 0.002}
solver: {method: Radau, rtol: 1.0e-8, atol: 1.0e-8}
record: [states, flows, signals, inputs, powers, energies]
