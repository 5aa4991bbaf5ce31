# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# The four-wheel vehicle of §1.1-1.6 and §1.15 (word bond graph of Fig. 6.2), composed from
# the library: the 6-DOF body (rigid_body_6dof.yaml), four suspension corners
# (suspension_corner.yaml), four 6-DOF wheels with tyres (wheel_6dof.yaml), Ackermann
# steering (ackermann_steering.yaml) on the front wheels and rear-axle drive through the
# open differential (bevel_differential.yaml) as in §1.14.
#
#   body.corner_ij -> susp_ij.body;  susp_ij.wheel -> wheel_ij.hub   (3-vectors, body axes)
#   driver (MSe) -> steer.steering_wheel;  steer.left/right -> wheel_fl/fr.steer
#   drive (MSe) -> diff.carrier;  diff.left/right -> wheel_rl/rr.axle
#   body.omega.x/.y -> wheel_ij.omega.x/.y  (the road forces act at the contact points:
#   the roll centre is on the ground, the whole CG height h + r_w rolls the body)
#   front axles free (Se 0), rear steer held (Sf 0), no extra force at the CG or moment.
#   Front anti-roll bar (§3.1, Fig. 6.53): a spring bar_f on the difference of the two front
#   suspension travels, susp_fl.travel.z -> 0:arb_f -> susp_fr.travel.z, arb_f -> bar_f,
#   so it pushes the two corners apart by ±k_arb_f (δ_l − δ_r); roll stiffness 4 c² k_arb_f
#   = 30 kN m/rad, beside the springs' 2 c² k_f = 29.4 (front) and 2 c² k_r = 18.7 kN m/rad
#   (rear). The corners' F_z signals are their spring and damper forces without the bar.
# Each wheel reads the body's angular velocity (its unsprung mass is carried by the
# rotating body) and its roll and pitch (the road is level: tyre loads along Z).
#
# Driver (steering): the steering-wheel angle n_st*theta_st follows the input delta_sw
# through a stiff PD "arm" on the handwheel, torque k_drv (delta_sw - n_st theta_st) -
# d_drv omega_sw (k_drv = 500 N m/rad with J_st = 0.046 kg m^2: 104 rad/s, damping ratio
# 1.0). The aligning moments (t_p F_y, reflected by 1/n_st) leave an angle error of about
# 0.5 % of the demand in scenario A; the wheel angles are recorded (steer.theta_l, _r).
# A prescribed angle through a flow source would put the handwheel inertia into derivative
# causality.
#
# Drive: PI speed controller on the body's forward speed (pid block), carrier torque
# T = k_p e + k_i ∫e within ±T_max (back-calculation anti-windup). With the driven mass
# m_t = m + 4 m_w and m_t r_w du/dt ≈ T the loop is s² + k_p/(m_t r_w) s + k_i/(m_t r_w):
# k_p = 2 ζ ω_n m_t r_w, k_i = ω_n² m_t r_w with ω_n = 1 rad/s, ζ = 1.
# Anti-windup: the integrator state i = ∫e [m] runs at di/dt = e + k_b (T − T_raw), the
# clipped minus the unclipped torque, so k_b turns a torque into a speed error: 1/(N s)
# (m/s per N m). It is Åström's tracking gain 1/(k_i T_t): k_b = 1/(N s) gives the
# tracking time T_t = 1/(k_i k_b) ≈ 1.9 ms, far below the loop's 1 s, so the integrator
# follows the limit at once.
#
# Parameters: the chapter's set (its reference [6]) is lost. A compact passenger car:
# wheelbase L = 2.637 m (Volkswagen Golf VII, manufacturer data), 60/40 static front/rear
# split (a = 0.4 L), track 2c = 1.4 m (§1.15.1), sprung mass 1500 kg with four 40 kg
# unsprung corners, CG 0.55 m above the road (h = 0.24 m above the wheel centres, r_w =
# 0.31 m), yaw inertia m a b (dynamic index 1: Milliken & Milliken, Race Car Vehicle
# Dynamics, SAE 1995, ch. 5), roll 500 and pitch 2200 kg m^2 (of the order Allen et al.,
# SAE 930897, measured for cars of this mass). Springs: 30 kN/m at the front (ride
# frequency 1.3 Hz with 450 kg); the rear stiffness is chosen for the same total static
# deflection (spring + tyre) front and rear, so that the body stands level at rest (also
# 1.3 Hz): 300 g/(δ_f − 340 g/k_t) = 400000/21 N/m. Tyres: magic formula dry tarmac
# (B, C, D, E) = (10, 1.9, 1, 0.97) at the rear (cornering stiffness 19 F_z per radian);
# front B = 7 (13.3 F_z per radian): the front axle is less stiff per unit load, which
# makes the car understeer, as production cars are set up (Gillespie, Fundamentals of
# Vehicle Dynamics, SAE 1992, ch. 6). Linear understeer gradient
#   K_us = (m_t/L)(b/C_af − a/C_ar)    (C_a per axle, loads incl. the wheels) = (1/13.3 − 1/19)/g = 2.30e-3 rad/(m/s²).
bgc: 1
model: four_wheel_vehicle
description: "Four-wheel vehicle: 6-DOF body, four suspension corners, four 6-DOF wheels with magic-formula tyres, Ackermann steering, rear drive through an open differential with a PI speed controller"
inputs:
  delta_sw: {unit: rad, default: 0.0, description: "steering-wheel angle demanded by the driver (positive to the left)"}
  v_set:    {unit: m/s, default: 13.88, description: "set speed of the speed controller (50 km/h)"}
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
  k_drv:  {value: 500.0, unit: N*m/rad, description: "driver's arm stiffness on the steering wheel", source: "modelling choice (stiff: the angle is prescribed)"}
  d_drv:  {value: 10.0, unit: N*m*s/rad, description: "driver's arm damping", source: "damping ratio 1 with J_st"}
  k_p:    {value: 1029.2, unit: N*m*s/m, description: "speed controller proportional gain", source: "2 m_t r_w (omega_n = 1 rad/s, zeta = 1)"}
  k_i:    {value: 514.6, unit: N*m/m, description: "speed controller integral gain", source: "m_t r_w"}
  k_b:    {value: 1.0, unit: 1/(N*s), description: "back-calculation anti-windup gain: speed error (m/s) per N m of clipped torque", source: "modelling choice: tracking time 1/(k_i k_b) ≈ 1.9 ms"}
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
  steer: {model: ../lib/ackermann_steering.yaml, parameters: {L: L, c: c}}
  diff:  {model: ../lib/bevel_differential.yaml}
elements:
  driver:    {type: MSe, effort: "k_drv*(delta_sw - steer.n_st*steer.theta_st) - d_drv*steer.handwheel.f",
              description: "driver's arm: holds the steering-wheel angle at delta_sw"}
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
  - driver -> steer.steering_wheel
  - steer.left -> wheel_fl.steer
  - steer.right -> wheel_fr.steer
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
