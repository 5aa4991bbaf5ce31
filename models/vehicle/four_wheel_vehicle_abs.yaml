# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# The four-wheel vehicle with ABS on all four wheels: models/vehicle/four_wheel_vehicle.yaml
# (same body, corners, 6-DOF wheels, Ackermann steering, front anti-roll bar, rear drive
# through the open differential and PI speed controller, same parameters) plus, as in
# models/braking/abs_four_wheel.yaml, four friction brakes (lib/brake.yaml) on the wheels'
# axle ports and four hysteresis ABS controllers (lib/abs_controller.yaml, Eq. 6.75, each
# sampled every 1 ms on its own wheel's braking slip).
#
#   front: wheel_fl.axle -> brake_fl.axle  (the front wheels are not driven)
#   rear:  diff.left -> j_rl -> wheel_rl.axle, j_rl -> brake_rl.axle  (1-junction: the brake
#          and the differential's side gear turn with the wheel)
#   abs_ij.slip = -wheel_ij.slip_x  (braking slip (v_t - r_w omega)/max(v_t, v_eps) > 0)
#   brake_ij.tau_b = braking * abs_ij.tau_b
#
# The driver brakes at t = t_brake (event brake_on sets `braking`): from then on the drive
# torque is 0 (the engine is declutched) and each brake applies its ABS command. Before,
# the controllers already run: the slips are far below sigma_low, so their commands rest at
# tau_max and the brakes apply full torque at t_brake, as a panic stop does. Brake torques:
# tau_max_f = 2500 N m on each front wheel, above what a front tyre can transmit at the
# friction peak even with the braking load transfer (D F_z r_w = 1.0 x 6400 N x 0.31 m =
# 1980 N m), the library controller's 1500 N m at the rear (about 520 N m transmissible):
# without the ABS every wheel locks. Thresholds sigma_low = 0.2, sigma_high = 0.25 (§5.4);
# the magic formula's peak lies at slip 1.8/B (0.26 front, 0.18 rear), flat within 1 %
# over the band.
# The event `stop` ends the stop physically: when the forward speed falls through v_stop,
# the horizontal momenta, the yaw momentum and the wheel spins are set to zero (the brakes
# then hold the wheels); heave, pitch and roll settle on their springs.
# Signals slip_fl ... slip_rr: the braking slips the controllers see.
bgc: 1
model: four_wheel_vehicle_abs
description: "Four-wheel vehicle (6-DOF body, corners, 6-DOF wheels, Ackermann steering, rear drive) with four brakes and four sampled hysteresis ABS controllers"
inputs:
  delta_sw: {unit: rad, default: 0.0, description: "steering-wheel angle demanded by the driver (positive to the left)"}
  v_set:    {unit: m/s, default: 13.88, description: "set speed of the speed controller until the driver brakes"}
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
  k_b:    {value: 1.0, unit: 1/(N*s), description: "back-calculation anti-windup gain (speed error per N m of torque beyond the limit)", source: "modelling choice"}
  T_max:  {value: 3000.0, unit: N*m, description: "largest drive (and engine-braking) torque at the carrier", source: "compact car in first gear"}
  t_brake: {value: 0.2, unit: s, description: "time the driver brakes (engine declutched, brakes follow the ABS)", source: "scenario choice"}
  tau_max_f: {value: 2500.0, unit: N*m, description: "full brake torque of a front wheel", source: "above the 1980 N m a front tyre transmits at the friction peak (see header)"}
  tau_max_r: {value: 1500.0, unit: N*m, description: "full brake torque of a rear wheel", source: "lib/abs_controller.yaml (illustrative)"}
  v_stop: {value: 0.1, unit: m/s, description: "the stop event fires when the forward speed falls through this", source: "modelling choice, as models/braking/abs_four_wheel.yaml"}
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
  brake_fl: {model: ../lib/brake.yaml, inputs: {tau_b: "braking*abs_fl.tau_b"}}
  brake_fr: {model: ../lib/brake.yaml, inputs: {tau_b: "braking*abs_fr.tau_b"}}
  brake_rl: {model: ../lib/brake.yaml, inputs: {tau_b: "braking*abs_rl.tau_b"}}
  brake_rr: {model: ../lib/brake.yaml, inputs: {tau_b: "braking*abs_rr.tau_b"}}
  abs_fl: {model: ../lib/abs_controller.yaml, parameters: {tau_max: tau_max_f}, inputs: {slip: "-wheel_fl.slip_x"}}
  abs_fr: {model: ../lib/abs_controller.yaml, parameters: {tau_max: tau_max_f}, inputs: {slip: "-wheel_fr.slip_x"}}
  abs_rl: {model: ../lib/abs_controller.yaml, parameters: {tau_max: tau_max_r}, inputs: {slip: "-wheel_rl.slip_x"}}
  abs_rr: {model: ../lib/abs_controller.yaml, parameters: {tau_max: tau_max_r}, inputs: {slip: "-wheel_rr.slip_x"}}
discrete:
  braking: {initial: 0.0, unit: "1", description: "1 from t_brake on: brakes follow the ABS, engine declutched"}
  stopped: {initial: 0.0, unit: "1", description: "1 once the vehicle has stopped"}
  t_stop:  {initial: 0.0, unit: s, description: "time of the stop"}
  x_stop:  {initial: 0.0, unit: m, description: "inertial X of the centre of mass at the stop"}
  y_stop:  {initial: 0.0, unit: m, description: "inertial Y of the centre of mass at the stop"}
events:
  brake_on:
    when: "t - t_brake"
    direction: rising
    set: {braking: 1}
    description: "the driver brakes"
  stop:
    when: "body.P.x.f - v_stop"
    direction: falling
    set: {body.P.x.p: 0, body.P.y.p: 0, body.H.z.p: 0,
          wheel_fl.M.x.p: 0, wheel_fr.M.x.p: 0, wheel_rl.M.x.p: 0, wheel_rr.M.x.p: 0,
          wheel_fl.M.y.p: 0, wheel_fr.M.y.p: 0, wheel_rl.M.y.p: 0, wheel_rr.M.y.p: 0,
          wheel_fl.spin.p: 0, wheel_fr.spin.p: 0, wheel_rl.spin.p: 0, wheel_rr.spin.p: 0,
          stopped: 1, t_stop: t, x_stop: body.pos_x, y_stop: body.pos_y}
    description: "the vehicle has stopped: horizontal motion and wheel spins set to rest"
elements:
  driver:    {type: MSe, effort: "k_drv*(delta_sw - steer.n_st*steer.theta_st) - d_drv*steer.handwheel.f",
              description: "driver's arm: holds the steering-wheel angle at delta_sw"}
  drive:     {type: MSe, effort: "0 if braking > 0.5 else speed_ctrl", description: "drive torque on the differential carrier (0 while braking)"}
  j_rl:      {type: "1", description: "rear-left axle: side gear, wheel and brake"}
  j_rr:      {type: "1", description: "rear-right axle: side gear, wheel and brake"}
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
  a_x:        {type: function, expr: "(body.P.x.e - body.H.z.f*body.P.y.p)/m_s",
               description: "longitudinal acceleration of the body's centre of mass (body axes): du/dt - r v"}
  a_y:        {type: function, expr: "(body.P.y.e + body.H.z.f*body.P.x.p)/m_s",
               description: "lateral acceleration of the body's centre of mass (body axes): dv_y/dt + r u"}
  slip_fl:    {type: function, expr: "-wheel_fl.slip_x", description: "braking slip of the front-left wheel (the ABS input)"}
  slip_fr:    {type: function, expr: "-wheel_fr.slip_x", description: "braking slip of the front-right wheel"}
  slip_rl:    {type: function, expr: "-wheel_rl.slip_x", description: "braking slip of the rear-left wheel"}
  slip_rr:    {type: function, expr: "-wheel_rr.slip_x", description: "braking slip of the rear-right wheel"}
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
  - diff.left -> j_rl
  - j_rl -> wheel_rl.axle
  - j_rl -> brake_rl.axle
  - diff.right -> j_rr
  - j_rr -> wheel_rr.axle
  - j_rr -> brake_rr.axle
  - wheel_fl.axle -> brake_fl.axle
  - wheel_fr.axle -> brake_fr.axle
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
