# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# The four-wheel vehicle steered by the driver's torque through electric power-assisted
# steering: models/vehicle/four_wheel_vehicle.yaml (same body, corners, 6-DOF wheels, front
# anti-roll bar, rear drive through the open differential with the PI speed controller, same
# parameters) with the library's EPAS (models/lib/epas.yaml, §4.4, Fig. 6.59: column, torsion
# bar, boost-curve controller, DC motor, reduction gear, gear mesh, rack and pinion, and the
# Ackermann linkage MTFs of Eq. 6.12-6.13) in place of ackermann_steering.yaml and the
# driver's position-holding arm.
#
#   driver (Se, torque T_d) -> epas.steering_wheel;  epas.left/right -> wheel_fl/fr.steer
#
# The road wheels are steered by the balance of the assisted driver torque against the
# tyres' self-aligning moments -t_p F_y (and the kingpin damping), reflected to the pinion
# by the linkage: at rest r_p F_rack = T_tb + N K_t i with N K_t i = T_a(T_tb), the boost
# curve T_a = G_a (|T_tb| - T_db) between its dead band and its limit (epas.yaml).
# The EPAS parameters are the library's (Chen et al. 2020; overall ratio i_sw = 16.5, a
# shorter ratio than the 25:1 of ackermann_steering.yaml); L and c are the vehicle's.
bgc: 1
model: four_wheel_vehicle_epas
description: "Four-wheel vehicle (6-DOF body, corners, 6-DOF wheels, rear drive) steered by the driver's torque through electric power-assisted steering with its Ackermann linkage"
inputs:
  T_d:   {unit: N*m, default: 0.0, description: "driver's torque on the steering wheel (positive to the left)"}
  v_set: {unit: m/s, default: 13.88, description: "set speed of the speed controller (50 km/h)"}
parameters:
  m_s:    {value: 1500.0, unit: kg, description: "sprung mass (body, with driver)", source: "compact passenger car, see header"}
  m_w:    {value: 40.0, unit: kg, description: "unsprung mass per corner", source: "Gillespie, ch. 5: 35-45 kg"}
  L:      {value: 2.637, unit: m, description: "wheelbase", source: "Volkswagen Golf VII manufacturer data"}
  a:      {value: 1.0548, unit: m, description: "CG to front axle (0.4 L: 60 % of the sprung weight on the front)", source: "compact front-engined car"}
  b:      {value: 1.5822, unit: m, description: "CG to rear axle (L - a)", source: "L - a"}
  c:      {value: 0.7, unit: m, description: "half track", source: "§1.15.1"}
  h:      {value: 0.24, unit: m, description: "CG height above the wheel centres (0.55 m above the road)", source: "compact car CG height 0.55 m"}
  r_w:    {value: 0.31, unit: m, description: "rolling radius", source: "205/55 R16"}
  k_f:    {value: 30000.0, unit: N/m, description: "front suspension stiffness", source: "ride frequency 1.3 Hz"}
  k_r:    {value: 19047.619047619047, unit: N/m, description: "rear suspension stiffness (equal static deflection)", source: "see header"}
  d_f:    {value: 3000.0, unit: N*s/m, description: "front damping", source: "damping ratio about 0.4"}
  d_r:    {value: 2000.0, unit: N*s/m, description: "rear damping", source: "damping ratio about 0.4"}
  B_f:    {value: 7.0, unit: "1", description: "front tyre magic-formula stiffness factor", source: "understeer set-up, see header"}
  B_r:    {value: 10.0, unit: "1", description: "rear tyre magic-formula stiffness factor", source: "MathWorks dry tarmac"}
  k_arb_f: {value: 15306.122448979591, unit: N/m, description: "front anti-roll bar: force per difference of the two suspension travels",
            source: "roll stiffness 4 c^2 k_arb_f = 30 kN m/rad, about the front springs' own (modelling choice)"}
  k_p:    {value: 1029.2, unit: N*m*s/m, description: "speed controller proportional gain", source: "2 m_t r_w (omega_n = 1 rad/s, zeta = 1)"}
  k_i:    {value: 514.6, unit: N*m/m, description: "speed controller integral gain", source: "m_t r_w"}
  k_b:    {value: 1.0, unit: 1/(N*s), description: "back-calculation anti-windup gain (speed error per N m of torque beyond the limit)", source: "modelling choice"}
  T_max:  {value: 3000.0, unit: N*m, description: "largest drive (and engine-braking) torque at the carrier", source: "compact car in first gear"}
instances:
  body: {model: ../lib/rigid_body_6dof.yaml,
         parameters: {m: m_s, Jx: 500.0, Jy: 2200.0, Jz: "m_s*a*b", a: a, b: b, c: c, h: h}}
  susp_fl: {model: ../lib/suspension_corner.yaml, parameters: {k_z: k_f, d_z: d_f}}
  susp_fr: {model: ../lib/suspension_corner.yaml, parameters: {k_z: k_f, d_z: d_f}}
  susp_rl: {model: ../lib/suspension_corner.yaml, parameters: {k_z: k_r, d_z: d_r}}
  susp_rr: {model: ../lib/suspension_corner.yaml, parameters: {k_z: k_r, d_z: d_r}}
  wheel_fl: {model: ../lib/wheel_6dof.yaml, parameters: {m_w: m_w, r_w: r_w, B: B_f},
             inputs: {w_x: body.H.x.f, w_y: body.H.y.f, w_z: body.H.z.f, phi: body.phi, theta: body.theta}}
  wheel_fr: {model: ../lib/wheel_6dof.yaml, parameters: {m_w: m_w, r_w: r_w, B: B_f},
             inputs: {w_x: body.H.x.f, w_y: body.H.y.f, w_z: body.H.z.f, phi: body.phi, theta: body.theta}}
  wheel_rl: {model: ../lib/wheel_6dof.yaml, parameters: {m_w: m_w, r_w: r_w, B: B_r},
             inputs: {w_x: body.H.x.f, w_y: body.H.y.f, w_z: body.H.z.f, phi: body.phi, theta: body.theta}}
  wheel_rr: {model: ../lib/wheel_6dof.yaml, parameters: {m_w: m_w, r_w: r_w, B: B_r},
             inputs: {w_x: body.H.x.f, w_y: body.H.y.f, w_z: body.H.z.f, phi: body.phi, theta: body.theta}}
  epas:  {model: ../lib/epas.yaml, parameters: {L: L, c: c}}
  diff:  {model: ../lib/bevel_differential.yaml}
elements:
  driver:    {type: Se, effort: T_d, description: "driver's torque on the steering wheel"}
  drive:     {type: MSe, effort: speed_ctrl, description: "drive torque on the differential carrier"}
  free_fl:   {type: Se, effort: 0, description: "front wheels roll freely (no brake)"}
  free_fr:   {type: Se, effort: 0}
  hold_rl:   {type: Sf, flow: 0, description: "rear wheels are not steered"}
  hold_rr:   {type: Sf, flow: 0}
  no_force:  {type: Se, dim: 3, effort: 0}
  no_moment: {type: Se, dim: 3, effort: 0}
  arb_f:     {type: "0", description: "front anti-roll bar force (common to both sides)"}
  bar_f:     {type: C, stiffness: k_arb_f, description: "front anti-roll bar (twist = difference of the suspension travels)"}
signals:
  speed_ctrl: {type: pid, input: "v_set - body.P.x.f", kp: k_p, ki: k_i, kb: k_b, min: "-T_max", max: T_max,
               description: "PI speed controller: carrier torque holding the set speed"}
  speed:      {type: function, expr: "body.P.x.f", description: "forward speed (body axes)"}
  yaw_rate:   {type: function, expr: "body.H.z.f", description: "yaw rate (body z)"}
  a_y:        {type: function, expr: "(body.P.y.e + body.H.z.f*body.P.x.p)/m_s",
               description: "lateral acceleration of the body's centre of mass (body axes): dv_y/dt + r u"}
bonds:
  - body.corner_fl -> susp_fl.body
  - body.corner_fr -> susp_fr.body
  - body.corner_rl -> susp_rl.body
  - body.corner_rr -> susp_rr.body
  - susp_fl.wheel -> wheel_fl.hub
  - susp_fr.wheel -> wheel_fr.hub
  - susp_rl.wheel -> wheel_rl.hub
  - susp_rr.wheel -> wheel_rr.hub
  - driver -> epas.steering_wheel
  - epas.left -> wheel_fl.steer
  - epas.right -> wheel_fr.steer
  - hold_rl -> wheel_rl.steer
  - hold_rr -> wheel_rr.steer
  - drive -> diff.carrier
  - diff.left -> wheel_rl.axle
  - diff.right -> wheel_rr.axle
  - free_fl -> wheel_fl.axle
  - free_fr -> wheel_fr.axle
  - no_force -> body.cg
  - no_moment -> body.omega
  - body.omega.x -> wheel_fl.omega.x
  - body.omega.y -> wheel_fl.omega.y
  - body.omega.x -> wheel_fr.omega.x
  - body.omega.y -> wheel_fr.omega.y
  - body.omega.x -> wheel_rl.omega.x
  - body.omega.y -> wheel_rl.omega.y
  - body.omega.x -> wheel_rr.omega.x
  - body.omega.y -> wheel_rr.omega.y
  - susp_fl.travel.z -> arb_f
  - arb_f -> susp_fr.travel.z
  - arb_f -> bar_f
