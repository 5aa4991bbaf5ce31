# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# 6-DOF rigid vehicle body (library submodel), §1.3, Fig. 6.5, Eqs. 6.5–6.11.
#
# Frames. Body-fixed axes at the centre of mass, aligned with the principal axes of
# inertia: x forward, y to the left, z up. Inertial axes X, Y, Z (Z up). Cardan
# (Tait–Bryan z-y-x) angles: yaw psi about Z, then pitch theta about the new y, then
# roll phi about x; v_inertial = R v_body with R = Rz(psi) Ry(theta) Rx(phi).
#
# Structure (multibonds, see docs/language.md "Multibonds"):
#   v (3-vector 1-junction): body-fixed linear velocity; P (I, mass m on each axis):
#     linear momentum, states P.x.p, P.y.p, P.z.p.
#   w (3-vector 1-junction): body-fixed angular velocity; H (I, principal inertias
#     Jx, Jy, Jz): angular momentum, states H.x.p, H.y.p, H.z.p.
#   Euler junction structure, the two gyrator rings of Fig. 6.5 (Eqs. 6.5–6.10):
#     ring_v_k: MGY between two components of v, modulus m*w_k (= m*H.k.p/Jk), so that
#       dP/dt = F − w × P;
#     ring_w_k: MGY between two components of w, modulus H.k.p (the angular momentum),
#       so that dH/dt = M − w × H.
#     Both rings are power-conserving: they move energy between axes, never add any.
#   arm_fl … arm_rr (3-vector TFs, Eq. 6.11): velocity of a suspension reference point,
#     v_corner = v + w × r, with r = (a, c, −h) front left, (a, −c, −h) front right,
#     (−b, c, −h) rear left, (−b, −c, −h) rear right; the TF's matrix is −[r×], its
#     transpose turns a corner force F into the moment r × F about the centre of mass.
#   cardan (3-vector MTF): body → inertial velocity through R(phi, theta, psi); gravity
#     (Se weight, −m g along Z) and aerodynamic drag (R drag on X and Y, relative to still
#     air) act in the inertial frame and reach the body as Rᵀ F (the CTF of §1.3).
#   phi, theta, psi (integrators): Cardan angles, integrated from the body rates for
#     display and for the cardan MTF; pos_x, pos_y, pos_z: inertial position.
#
# Ports (all in body axes; power flows out of the body at a corner):
#   corner_fl, corner_fr, corner_rl, corner_rr — 3-vector ports (0-junctions): flow = the
#     corner's velocity (x, y, z), effort = the force the body exerts on what is attached
#     (a suspension corner: `body.corner_fl -> susp_fl.body`). The force on the body is
#     minus the effort. A component alone: `body.corner_fl.z`.
#   cg — the 3-vector velocity junction v, for forces applied at the centre of mass
#     (`drive -> body.cg`: power into the body).
#   omega — the 3-vector angular-velocity junction w, for moments (the differential's
#     reaction, the anti-roll bar): `torque -> body.omega` or `body.omega.z` alone.
#   Every port must be connected; a free corner takes `{type: Se, dim: 3, effort: 0}`.
#
# Gimbal singularity. The angle rates contain 1/cos(theta) (theta = ±90°: pitch straight
# up or down). A vehicle never pitches that far; the rates use max(cos(theta), eps_gimbal),
# and the event gimbal_guard sets the discrete variable gimbal_lock to 1 when cos(theta)
# falls below eps_gimbal. Results with gimbal_lock = 1 have wrong display angles (and, with
# gravity on, a wrong direction of gravity) from that time on. Motion of the body itself
# (P, H) does not use the angles when g = 0 and the drag is zero.
#
# Parameters: the chapter's set (its reference [6]) is lost; the values are an
# illustrative mid-size passenger car (sprung mass 1500 kg), c = 0.7 m as in §1.15.1.
bgc: 1
model: rigid_body_6dof
description: "6-DOF rigid body with Euler junction structure, four corner ports (body axes), gravity and drag through Cardan-angle MTFs"
ports:
  corner_fl: {to: c_fl, description: "front-left suspension reference point (a, c, -h): 3-vector, body axes"}
  corner_fr: {to: c_fr, description: "front-right suspension reference point (a, -c, -h)"}
  corner_rl: {to: c_rl, description: "rear-left suspension reference point (-b, c, -h)"}
  corner_rr: {to: c_rr, description: "rear-right suspension reference point (-b, -c, -h)"}
  cg: {to: v, description: "body-fixed linear velocity of the centre of mass (forces at the CG)"}
  omega: {to: w, description: "body-fixed angular velocity (moments on the body)"}
parameters:
  m:   {value: 1500.0, unit: kg, description: "sprung mass of the body", latex: "m_{c}",
        source: "illustrative mid-size passenger car (the chapter's set, ref. [6], is lost)"}
  Jx:  {value: 450.0, unit: kg*m^2, description: "roll moment of inertia (principal)", latex: "J_{cx}",
        source: "illustrative mid-size passenger car"}
  Jy:  {value: 2000.0, unit: kg*m^2, description: "pitch moment of inertia (principal)", latex: "J_{cy}",
        source: "illustrative mid-size passenger car"}
  Jz:  {value: 2200.0, unit: kg*m^2, description: "yaw moment of inertia (principal)", latex: "J_{cz}",
        source: "illustrative mid-size passenger car"}
  a:   {value: 1.2, unit: m, description: "CG to front axle", source: "illustrative"}
  b:   {value: 1.4, unit: m, description: "CG to rear axle", source: "illustrative"}
  c:   {value: 0.7, unit: m, description: "half track width", source: "§1.15.1"}
  h:   {value: 0.45, unit: m, description: "height of the CG above the suspension reference points",
        source: "illustrative"}
  g:   {value: 9.81, unit: m/s^2, description: "gravitational acceleration (0 for a free body)",
        source: "standard gravity"}
  rho: {value: 1.2, unit: kg/m^3, description: "air density", source: "ISA sea level"}
  CdA: {value: 0.65, unit: m^2, description: "drag coefficient times frontal area (same on X and Y)",
        source: "c_d = 0.31, A = 2.1 m^2, typical passenger car"}
  eps_gimbal: {value: 0.01, description: "smallest cos(theta) used in the Cardan angle rates"}
elements:
  v:  {type: "1", dim: 3, description: "body-fixed linear velocity"}
  P:  {type: I, dim: 3, mass: m, description: "linear momentum (body axes)"}
  w:  {type: "1", dim: 3, description: "body-fixed angular velocity"}
  H:  {type: I, dim: 3, inertia: [Jx, Jy, Jz], description: "angular momentum (principal axes)"}
  # translational ring (Eqs. 6.5–6.7): dP/dt = F - w x P
  ring_v_x: {type: MGY, modulus: "m*H.x.f", description: "couples v.z and v.y"}
  ring_v_y: {type: MGY, modulus: "m*H.y.f", description: "couples v.x and v.z"}
  ring_v_z: {type: MGY, modulus: "m*H.z.f", description: "couples v.y and v.x"}
  # rotational ring (Eqs. 6.8–6.10): dH/dt = M - w x H
  ring_w_x: {type: MGY, modulus: "H.x.p", description: "couples w.y and w.z"}
  ring_w_y: {type: MGY, modulus: "H.y.p", description: "couples w.z and w.x"}
  ring_w_z: {type: MGY, modulus: "H.z.p", description: "couples w.x and w.y"}
  # corner-point velocities (Eq. 6.11): v_corner = v + w x r, TF matrix -[r x]
  arm_fl: {type: TF, dim: 3, ratio: [[0, -h, -c], [h, 0, a], [c, -a, 0]]}
  arm_fr: {type: TF, dim: 3, ratio: [[0, -h, c], [h, 0, a], [-c, -a, 0]]}
  arm_rl: {type: TF, dim: 3, ratio: [[0, -h, -c], [h, 0, -b], [c, b, 0]]}
  arm_rr: {type: TF, dim: 3, ratio: [[0, -h, c], [h, 0, -b], [-c, b, 0]]}
  c_fl: {type: "0", dim: 3, description: "front-left corner velocity"}
  c_fr: {type: "0", dim: 3, description: "front-right corner velocity"}
  c_rl: {type: "0", dim: 3, description: "rear-left corner velocity"}
  c_rr: {type: "0", dim: 3, description: "rear-right corner velocity"}
  # body -> inertial axes: R = Rz(psi) Ry(theta) Rx(phi)
  cardan:
    type: MTF
    dim: 3
    description: "coordinate transformation body -> inertial (Cardan angles)"
    ratio:
      - ["cos(psi)*cos(theta)", "cos(psi)*sin(theta)*sin(phi) - sin(psi)*cos(phi)", "cos(psi)*sin(theta)*cos(phi) + sin(psi)*sin(phi)"]
      - ["sin(psi)*cos(theta)", "sin(psi)*sin(theta)*sin(phi) + cos(psi)*cos(phi)", "sin(psi)*sin(theta)*cos(phi) - cos(psi)*sin(phi)"]
      - ["-sin(theta)", "cos(theta)*sin(phi)", "cos(theta)*cos(phi)"]
  v_i:    {type: "1", dim: 3, description: "velocity of the centre of mass in inertial axes"}
  weight: {type: Se, dim: 3, effort: [0, 0, "-m*g"], description: "gravity, inertial axes"}
  drag:   {type: R, dim: 2, effort: "0.5*rho*CdA*f*abs(f)", description: "aerodynamic drag on X and Y (still air)"}
bonds:
  - v -> P
  - w -> H
  - v.z -> ring_v_x.in
  - ring_v_x.out -> v.y
  - v.x -> ring_v_y.in
  - ring_v_y.out -> v.z
  - v.y -> ring_v_z.in
  - ring_v_z.out -> v.x
  - w.y -> ring_w_x.in
  - ring_w_x.out -> w.z
  - w.z -> ring_w_y.in
  - ring_w_y.out -> w.x
  - w.x -> ring_w_z.in
  - ring_w_z.out -> w.y
  - v -> c_fl
  - w -> arm_fl.in
  - arm_fl.out -> c_fl
  - v -> c_fr
  - w -> arm_fr.in
  - arm_fr.out -> c_fr
  - v -> c_rl
  - w -> arm_rl.in
  - arm_rl.out -> c_rl
  - v -> c_rr
  - w -> arm_rr.in
  - arm_rr.out -> c_rr
  - v -> cardan.in
  - {from: cardan.out, to: v_i, name: vel_i}
  - weight -> v_i
  - v_i.x -> drag.x
  - v_i.y -> drag.y
signals:
  cos_theta: {type: function, expr: "max(cos(theta), eps_gimbal)", description: "guarded cos(theta)"}
  phi:   {type: integrator, input: "H.x.f + (sin(phi)*H.y.f + cos(phi)*H.z.f)*sin(theta)/cos_theta",
          description: "roll angle (Cardan)"}
  theta: {type: integrator, input: "cos(phi)*H.y.f - sin(phi)*H.z.f", description: "pitch angle (Cardan)"}
  psi:   {type: integrator, input: "(sin(phi)*H.y.f + cos(phi)*H.z.f)/cos_theta", description: "yaw angle (Cardan)"}
  pos_x: {type: integrator, input: "vel_i.x.f", description: "inertial X position of the centre of mass"}
  pos_y: {type: integrator, input: "vel_i.y.f", description: "inertial Y position of the centre of mass"}
  pos_z: {type: integrator, input: "vel_i.z.f", description: "inertial Z position of the centre of mass"}
discrete:
  gimbal_lock: {initial: 0, description: "1 once cos(theta) fell below eps_gimbal (display angles invalid)"}
events:
  gimbal_guard: {when: "cos(theta) - eps_gimbal", direction: falling, set: {gimbal_lock: 1},
                 description: "the Cardan angles reach the gimbal singularity"}
