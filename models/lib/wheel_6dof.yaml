# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# 6-DOF wheel with tyre (library submodel), §1.5, Fig. 6.7.
#
# Frames. Body axes (x forward, y left, z up) at the hub. The level frame is the body
# frame turned back by the body's roll phi and pitch theta (inputs; Cardan z-y-x as in
# rigid_body_6dof.yaml): x, y horizontal along the body's heading, z = inertial Z, the
# road normal. The wheel frame is the level frame turned by the steer angle delta about
# the vertical (positive to the left; the kingpin is taken vertical).
#
# Structure:
#   vh (3-vector 1-junction): wheel-centre velocity in body axes; M (I, unsprung mass
#     m_w): its momentum. ring_x/y/z: the translational Euler ring of the wheel mass
#     carried by the rotating body (MGY, moduli m_w*w_k with the body rates as inputs
#     w_x, w_y, w_z), so dp/dt = F - w x p as for the body (power-conserving).
#   vc (3-vector 0-junction): velocity of the contact point, r_c = (0, 0, -r_w) below the
#     hub (body axes): v_c = v_hub + w x r_c, the second term through the 2x2 TF
#     contact_arm from the body's roll and pitch rates (port omega):
#     (v_c - v_hub)_x = -r_w w_y, (v_c - v_hub)_y = r_w w_x. Its transpose applies the
#     moment r_c x F of the road forces to the body, so the tyre forces act at the ground
#     (load transfer with the full CG height). The spin omega is relative to the wheel
#     carrier, which turns with the body.
#   level (3-vector MTF, body -> level frame), modulus Ry(theta) Rx(phi): velocities vl;
#     its transpose brings the road forces back into body axes.
#   weight (Se on vl.z): gravity on the unsprung mass, -m_w g along Z.
#   tyre_k, tyre_d (C, R on vl.z): tyre vertical stiffness and damping to the flat road
#     (at rest, Z = 0). tyre_k.q is the tyre extension, < 0 when loaded.
#     Normal load F_z = max(-(tyre_k.e + tyre_d.e), 0) (the tyre cannot pull the road).
#   steer_rot (2-vector MTF, level x-y -> wheel x-y), modulus R(-delta) =
#     [[cos d, sin d], [-sin d, cos d]]: wheel-frame velocities vt.x (along the wheel),
#     vt.y (across it); its transpose rotates the tyre forces back.
#   j_w, spin (1-junction, I J_w): wheel spin omega (positive when rolling forward);
#     the port `axle` takes drive and brake torques.
#   j_st (1-junction, port `steer`): steer rate about the kingpin; the steer angle delta
#     is its integral (signal). Loads there accept a flow (Ackermann ports impose it):
#     kingpin damping R king and the tyre's self-aligning moment MSe align,
#     M_z = -t_p F_y (pneumatic trail t_p). A non-steered wheel: `Sf: 0 -> wheel.steer`.
#
# Tyre (RF with ports t, n, w; flows vt.x, vt.y, omega). Composite (similarity) slip, as in
# models/braking/bicycle_abs.yaml, one magic-formula curve for both directions (isotropic):
#   v_ref = max(v_t, v_eps),   slip velocities  s_t = v_t - r_w omega,  s_n = v_n
#   v_s   = sqrt(s_t^2 + s_n^2 + vs_eps^2),   sigma = v_s/v_ref
#   mu    = magic_formula(sigma, B, C, D, E)                             (Eq. 6.3)
#   F_x   = -F_z mu s_t/v_s,   F_y = -F_z mu s_n/v_s   (opposite the sliding velocity)
# Small slip: F_y = -C_alpha v_n/v_ref with the cornering stiffness C_alpha = B C D F_z
# (per wheel, N/rad; the same value is the longitudinal slip stiffness). Port efforts
# e_t = -F_x, e_n = -F_y, e_w = r_w F_x; the power -F_x s_t - F_y s_n = F_z mu (s_t^2 +
# s_n^2)/v_s >= 0 (for sigma below the curve's first zero) is dissipated. vs_eps only keeps
# the direction smooth at zero sliding, where mu is linear in sigma. No rolling resistance.
#
# Ports:
#   hub   — 3-vector, body axes: the wheel centre (`susp_fl.wheel -> wheel_fl.hub`); power in.
#   axle  — spin axis: drive/brake torques (`diff.left -> wheel_rl.axle`); power in.
#   steer — steer axis about the kingpin (`steer.left -> wheel_fl.steer`); power in.
#   omega — 2-vector (x, y): the body's roll and pitch rates (`body.omega.x -> wheel_fl.omega.x`,
#           same for y; a wheel on a non-rotating carrier: `Sf: 0`); power in.
# Left out: the gyroscopic moment of the spin on the body and the reaction of drive and
# brake torques on the body (they act between the spin and ground here).
# Inputs w_x, w_y, w_z: the body's angular velocity (`body.H.z.f`); phi, theta: its roll
# and pitch (`body.phi`); all 0 by default (a wheel on a body that does not turn).
# Signals: F_x, F_y (wheel frame, on the wheel), F_z, delta, omega, slip_x
# ((r_w omega - v_t)/v_ref, traction positive), alpha (atan of -v_n/v_ref: slip angle,
# positive when the tyre pulls to the left).
#
# Parameters: 205/55 R16 passenger-car tyre, dry tarmac.
bgc: 1
model: wheel_6dof
description: "6-DOF wheel: unsprung mass (body axes), spin inertia, tyre vertical spring/damper, composite-slip magic-formula tyre, steer MTF; ports hub (3-vector), axle, steer"
ports:
  hub:   {to: vh, description: "wheel centre, 3-vector, body axes (power in)"}
  axle:  {to: j_w, description: "spin axis: drive and brake torques (power in)"}
  steer: {to: j_st, description: "steer axis about the kingpin: steer rate and torque (power in)"}
  omega: {to: wb, description: "body roll and pitch rates (2-vector x, y): moments of the contact forces (power in)"}
inputs:
  w_x: {unit: rad/s, default: 0.0, description: "roll rate of the body carrying the wheel"}
  w_y: {unit: rad/s, default: 0.0, description: "pitch rate of the body carrying the wheel"}
  w_z: {unit: rad/s, default: 0.0, description: "yaw rate of the body carrying the wheel"}
  phi:   {unit: rad, default: 0.0, description: "roll angle of the body carrying the wheel"}
  theta: {unit: rad, default: 0.0, description: "pitch angle of the body carrying the wheel"}
parameters:
  m_w:    {value: 40.0, unit: kg, description: "unsprung mass (wheel, hub, brake, half the links)", latex: "m_{w}",
           source: "typical passenger-car corner, 35-45 kg (Gillespie, Fundamentals of Vehicle Dynamics, SAE 1992, ch. 5)"}
  J_w:    {value: 1.2, unit: kg*m^2, description: "spin inertia of wheel, tyre and brake rotor", latex: "J_{w}",
           source: "as models/lib/wheel.yaml (illustrative 16-inch wheel)"}
  r_w:    {value: 0.31, unit: m, description: "rolling radius", latex: "r_{w}",
           source: "205/55 R16: unloaded radius 0.316 m, rolling radius about 0.31 m"}
  k_t:    {value: 200000.0, unit: N/m, description: "tyre vertical stiffness", latex: "k_{t}",
           source: "Pacejka, Tyre and Vehicle Dynamics, 3rd ed. 2012: passenger-car tyres about 200 kN/m"}
  d_t:    {value: 200.0, unit: N*s/m, description: "tyre vertical damping", latex: "d_{t}",
           source: "modelling choice (a tyre is lightly damped)"}
  B:      {value: 10.0, unit: "1", description: "magic formula stiffness factor", source: "MathWorks magic-formula dry tarmac set (bgc/tyre.py)"}
  C:      {value: 1.9, unit: "1", description: "magic formula shape factor", source: "MathWorks magic-formula dry tarmac set (bgc/tyre.py)"}
  D:      {value: 1.0, unit: "1", description: "magic formula peak friction coefficient", source: "MathWorks magic-formula dry tarmac set (bgc/tyre.py)"}
  E:      {value: 0.97, unit: "1", description: "magic formula curvature factor", source: "MathWorks magic-formula dry tarmac set (bgc/tyre.py)"}
  v_eps:  {value: 0.5, unit: m/s, description: "slip regularisation: slips divide by max(v_t, v_eps)",
           source: "modelling choice (finite slip and Jacobian at standstill), as models/lib/wheel.yaml"}
  vs_eps: {value: 0.01, unit: m/s, description: "sliding-speed regularisation (direction smooth at zero sliding)",
           source: "modelling choice, as models/braking/bicycle_abs.yaml"}
  t_p:    {value: 0.03, unit: m, description: "pneumatic trail (self-aligning moment -t_p F_y)",
           source: "Gillespie, Fundamentals of Vehicle Dynamics: a few centimetres at small slip angles"}
  g:      {value: 9.81, unit: m/s^2, description: "gravitational acceleration", source: "standard gravity"}
  d_king: {value: 5.0, unit: N*m*s/rad, description: "kingpin (steer axis) damping", source: "modelling choice"}
signals:
  F_z:   {type: function, expr: "max(-(tyre_k.e + tyre_d.e), 0)", description: "tyre normal load (N)"}
  v_ref: {type: function, expr: "max(tyre.t.f, v_eps)", description: "reference speed of the slips"}
  v_s:   {type: function, expr: "sqrt((tyre.t.f - r_w*spin.f)**2 + tyre.n.f**2 + vs_eps**2)",
          description: "sliding speed of the contact patch (regularised)"}
  mu:    {type: function, expr: "magic_formula(v_s/v_ref, B, C, D, E)", description: "friction coefficient at the resultant slip"}
  slip_x: {type: function, expr: "(r_w*spin.f - tyre.t.f)/v_ref", description: "longitudinal slip, traction positive"}
  alpha: {type: function, expr: "atan(-tyre.n.f/v_ref)", description: "slip angle (rad), positive when the tyre pulls left"}
  F_x:   {type: function, expr: "-tyre.t.e", description: "longitudinal tyre force on the wheel (wheel frame)"}
  F_y:   {type: function, expr: "-tyre.n.e", description: "lateral tyre force on the wheel (wheel frame)"}
  omega: {type: function, expr: "spin.f", description: "spin speed (rad/s)"}
  delta: {type: integrator, input: "king.f", description: "steer angle (rad, positive to the left)"}
elements:
  vh:  {type: "1", dim: 3, description: "wheel-centre velocity (body axes)"}
  M:   {type: I, dim: 3, mass: m_w, description: "unsprung mass"}
  ring_x: {type: MGY, modulus: "m_w*w_x", description: "wheel mass carried by the rotating body: couples vh.z and vh.y"}
  ring_y: {type: MGY, modulus: "m_w*w_y", description: "couples vh.x and vh.z"}
  ring_z: {type: MGY, modulus: "m_w*w_z", description: "couples vh.y and vh.x"}
  wb:  {type: "1", dim: 2, description: "roll and pitch rates of the body carrying the wheel"}
  contact_arm: {type: TF, dim: 2, ratio: [[0, "-r_w"], [r_w, 0]],
                description: "contact point r_w below the hub: (w x r_c) in x, y from the body rates"}
  vc:  {type: "0", dim: 3, description: "contact-point velocity (body axes)"}
  level: {type: MTF, dim: 3, description: "body -> level frame: Ry(theta) Rx(phi)",
          ratio: [["cos(theta)", "sin(theta)*sin(phi)", "sin(theta)*cos(phi)"],
                  [0, "cos(phi)", "-sin(phi)"],
                  ["-sin(theta)", "cos(theta)*sin(phi)", "cos(theta)*cos(phi)"]]}
  vl:  {type: "1", dim: 3, description: "wheel-centre velocity, level frame (z = inertial Z)"}
  weight: {type: Se, effort: "-m_w*g", description: "gravity on the unsprung mass"}
  tyre_k: {type: C, stiffness: k_t, description: "tyre vertical stiffness"}
  tyre_d: {type: R, resistance: d_t, description: "tyre vertical damping"}
  steer_rot: {type: MTF, dim: 2, ratio: [["cos(delta)", "sin(delta)"], ["-sin(delta)", "cos(delta)"]],
              description: "body x-y -> wheel frame (steer angle delta)"}
  vt:  {type: "1", dim: 2, description: "wheel-frame velocity: along (x) and across (y) the wheel"}
  j_w: {type: "1", description: "wheel spin speed"}
  spin: {type: I, inertia: J_w, description: "spin inertia (state: angular momentum)"}
  tyre:
    type: RF
    ports: [t, n, w]
    description: "composite-slip magic-formula tyre: -F_x, -F_y on the wheel centre, r_w F_x on the spin"
    effort: {t: "F_z*mu*(f_t - r_w*f_w)/v_s", n: "F_z*mu*f_n/v_s", w: "-r_w*F_z*mu*(f_t - r_w*f_w)/v_s"}
  j_st:  {type: "1", description: "steer rate about the kingpin"}
  king:  {type: R, resistance: d_king, description: "kingpin damping"}
  align: {type: MSe, effort: "-t_p*F_y", description: "self-aligning moment of the tyre on the steer axis"}
bonds:
  - vh -> M
  - vh.z -> ring_x.in
  - ring_x.out -> vh.y
  - vh.x -> ring_y.in
  - ring_y.out -> vh.z
  - vh.y -> ring_z.in
  - ring_z.out -> vh.x
  - vh -> vc
  - wb -> contact_arm.in
  - contact_arm.out.x -> vc.x
  - contact_arm.out.y -> vc.y
  - vc -> level.in
  - level.out -> vl
  - weight -> vl.z
  - vl.z -> tyre_k
  - vl.z -> tyre_d
  - vl.x -> steer_rot.in.x
  - vl.y -> steer_rot.in.y
  - steer_rot.out -> vt
  - vt.x -> tyre.t
  - vt.y -> tyre.n
  - j_w -> tyre.w
  - j_w -> spin
  - j_st -> king
  - align -> j_st
