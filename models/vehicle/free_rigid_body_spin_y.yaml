# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Torque-free spin at 1 rad/s about body y, the axis of intermediate inertia (pitch, Jy): unstable (the tennis-racket flip),
# with 1 mrad/s about the other two axes as the perturbation, and a translation
# (2, 0.5, -0.3) m/s that must not change. Tight tolerances: the validation test checks
# that kinetic energy and |angular momentum| are conserved.
bgc: 1
scenario: free_rigid_body_spin_y
model: free_rigid_body.yaml
description: Torque-free spin about body y with a small perturbation.
initial:
  body.P.x.p: "body.m*2.0"
  body.P.y.p: "body.m*0.5"
  body.P.z.p: "body.m*(-0.3)"
  body.H.x.p: "body.Jx*0.001"
  body.H.y.p: "body.Jy*1.0"
  body.H.z.p: "body.Jz*0.001"
  body.phi.x: "pi/2"            # body y along inertial Z: the Cardan angles stay clear of theta = ±90°
time: {end: 20.0, dt: 0.01}
solver: {method: DOP853, rtol: 1.0e-10, atol: 1.0e-10}
record: [states, flows]
