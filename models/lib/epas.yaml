# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Electric power-assisted steering, EPAS (library submodel, chapter §4.4, Fig. 6.59):
#
#   port steering_wheel 1_sw{I: column, R: column_damping} -> 0_tb{C: torsion_bar} -> 1_p
#   MSe:supply (controller voltage) -> motor (lib/dc_machine.yaml: R, L, GY, rotor, bearing)
#        motor.shaft -> TF:gear (reduction N) -> 1_g -> 0_mesh{-> 1_mesh{C: mesh, MR: mesh_damping}} -> 1_p
#   1_p{R: pinion_damping} -> TF:rack_pinion (r_p) -> 1_rack{I: rack, R: rack_damping}
#        1_rack -> MTF:link_l -> 1_l  port left      1_rack -> MTF:link_r -> 1_r  port right
#
#   port steering_wheel (1-junction j_sw: steering-wheel speed, driver torque): power IN
#   ports left, right   (1-junctions j_l, j_r: road-wheel steer rates about the kingpins,
#                        the tyre self-aligning moments): power OUT (`- epas.left -> tyre`)
#
# Principal line: steering wheel and column (inertia, damping), the torsion bar (C; its
# twist is the torque sensor), the pinions. Secondary line: the DC motor of
# models/lib/dc_machine.yaml (coil R and L, GY, rotor inertia and damping) fed by the
# controller's voltage, the reduction gear N and the gear mesh coupling to the pinion
# (§4.4: "a gear mesh coupling ... may be used to simulate backlash"). Both pinions have
# the same size (§4.4), so one pinion junction and one rack-and-pinion TF (radius r_p)
# stand for both. The pinion inertia is lumped into the rack's equivalent mass (a pinion I
# would be rigidly coupled to the rack I through the TF and take derivative causality).
#
# Linkage MTFs (§4.4: "two MTF-elements modulated by the pinion rotation angle (see
# steering model)"): the rack travel x turns the central steering angle θ_st = x/d_arm
# (a steering arm d_arm, linearised: the overall ratio is d_arm/r_p), and the wheel angles
# follow the Ackermann moduli of Eq. 6.12-6.13 with the integrated angles, exactly as in
# models/lib/ackermann_steering.yaml (see there for the equations and the typo of
# Eq. 6.12):  θ̇_l = μ_l(θ_l, θ_st) ẋ/d_arm,  θ̇_r = μ_r(θ_r, θ_st) ẋ/d_arm.
# Camber and kingpin inclination (which [18] of the chapter adds) are left out.
#
# Gear mesh: stiffness and damping between the gear output and the pinion. With
# `backlash` > 0 (half the angular play at the pinion, rad) the mesh transmits no torque
# inside the play: torque k_mesh·(q ∓ backlash) beyond ±backlash and 0 within, damping
# only in contact. The default 0 is a backlash-free mesh. (The law is written with
# conditionals, not as k·(q − max(−b, min(b, q))): sympy integrates that form to a wrong
# stored energy for q < 0, which the energy audit showed.)
#
# Controller (sensor: the torsion-bar torque T_tb = k_tb·twist): a boost curve sets the
# assist torque wanted at the pinion,
#   T_a = assist · sign(T_tb) · min(G_a · max(|T_tb| − T_db, 0), T_a_max),
# the common dead band / linear rise / saturation shape of EPS boost curves (the boost-curve
# feed-forward of Chabaan & Wang, JSAE Review 22 (2001) 435-444; gain, band and limit are
# chosen here). The motor voltage turns it into current: u = R_a·T_a/(K_t N) + K_t ω_m
# (resistive drop plus back-emf compensation), clipped to ±U_max: the current follows the
# wanted one with the coil's time constant L_a/R_a, whatever the motor speed; with the assist
# off (`assist: 0`) the current stays zero and the motor turns freely, as with an open
# circuit (a short circuit would brake the rack hard: K_t²N²/(R_a r_p²) = 240 kN s/m).
# At rest the motor then
# holds K_t i = T_a/N exactly, so the static balance at the pinion is
#   r_p F_rack = T_tb + N K_t i = T_tb + T_a(T_tb),
# and the driver's torque (= T_tb at rest) is cut by the factor (T_tb + T_a)/T_tb.
# The supply is a source: its power u·i is energy supplied (the audit's input), which
# can turn negative when the wheels back-drive the motor.
bgc: 1
model: epas
description: >
  Electric power-assisted steering (Fig. 6.59): column, torsion bar, boost-curve controller,
  DC motor, reduction gear, gear mesh with optional backlash, rack and pinion, rack, Ackermann
  linkage MTFs; ports steering_wheel, left and right (road-wheel steer axes).
ports:
  steering_wheel: {to: j_sw, description: "steering wheel (effort: driver torque, flow: angular speed); power in"}
  left:  {to: j_l, description: "left road wheel about its kingpin (effort: aligning torque, flow: steer rate); power out"}
  right: {to: j_r, description: "right road wheel about its kingpin (effort: aligning torque, flow: steer rate); power out"}
instances:
  motor:
    model: dc_machine.yaml
    parameters: {Ra: R_a, La: L_a, K: K_t, J_rotor: J_m, b_rotor: B_m}
parameters:
  J_c:   {value: 0.046, unit: kg*m^2, description: steering wheel and column inertia,
          source: "Table 4 of Chen et al., Chinese Journal of Mechanical Engineering 33 (2020), doi:10.1186/s10033-020-00477-9 (J_c)",
          latex: "J_{c}"}
  B_c:   {value: 0.361, unit: N*m*s/rad, description: column damping,
          source: "Table 4 of Chen et al. 2020, doi:10.1186/s10033-020-00477-9 (B_c)", latex: "B_{c}"}
  k_tb:  {value: 115.0, unit: N*m/rad, description: torsion-bar stiffness (the torque sensor),
          source: "Table 4 of Chen et al. 2020, doi:10.1186/s10033-020-00477-9 (K_c)", latex: "k_{tb}"}
  B_p:   {value: 0.1, unit: N*m*s/rad, description: damping of the pinions,
          source: "estimate, small against the rack damping reflected to the pinion (B_r r_p^2 = 0.18)", latex: "B_{p}"}
  r_p:   {value: 0.0071, unit: m, description: "pinion pitch radius (both pinions)",
          source: "estimate: 44.6 mm of rack travel per pinion turn, usual for passenger-car racks", latex: "r_{p}"}
  m_r:   {value: 32.0, unit: kg, description: "equivalent rack mass (rack, tie rods, pinion inertia / r_p^2)",
          source: "Table 4 of Chen et al. 2020, doi:10.1186/s10033-020-00477-9 (m_r)", latex: "m_{r}"}
  B_r:   {value: 3620.0, unit: N*s/m, description: rack damping,
          source: "Table 4 of Chen et al. 2020, doi:10.1186/s10033-020-00477-9 (B_r)", latex: "B_{r}"}
  i_sw:  {value: 16.5, unit: "1", description: "overall steering ratio d_arm/r_p (steering-wheel angle / central road-wheel angle)",
          source: "Table 4 of Chen et al. 2020, doi:10.1186/s10033-020-00477-9 (i_sw)", latex: "i_{sw}"}
  L:     {value: 2.637, unit: m, description: "wheelbase a + b (Ackermann linkage)",
          source: "Volkswagen Golf VII (2012) manufacturer data, 2637 mm"}
  c:     {value: 0.7, unit: m, description: half track width, source: "§1.15.1 of the chapter (c = 0.7 m)"}
  N:     {value: 22.0, unit: "1", description: "reduction gear ratio, motor speed / pinion speed",
          source: "Table 4 of Chen et al. 2020, doi:10.1186/s10033-020-00477-9 (n)"}
  J_m:   {value: 0.00045, unit: kg*m^2, description: motor rotor inertia,
          source: "Table 4 of Chen et al. 2020, doi:10.1186/s10033-020-00477-9 (J_m)", latex: "J_{m}"}
  B_m:   {value: 0.0033, unit: N*m*s/rad, description: motor damping,
          source: "Table 4 of Chen et al. 2020, doi:10.1186/s10033-020-00477-9 (B_m)", latex: "B_{m}"}
  R_a:   {value: 0.1, unit: ohm, description: motor armature resistance,
          source: "estimate: 12 V brushed permanent-magnet EPS motor of about 80 A peak", latex: "R_{a}"}
  L_a:   {value: 0.0002, unit: H, description: motor armature inductance,
          source: "estimate: electrical time constant L_a/R_a = 2 ms", latex: "L_{a}"}
  K_t:   {value: 0.05, unit: N*m/A, description: "motor torque constant (= back-emf constant)",
          source: "estimate: 4 N m at 80 A", latex: "K_{t}"}
  k_mesh: {value: 10000.0, unit: N*m/rad, description: gear-mesh stiffness at the pinion side,
           source: "modelling choice: mesh mode at 34 Hz with the reflected rotor inertia N^2 J_m", latex: "k_{mesh}"}
  c_mesh: {value: 10.0, unit: N*m*s/rad, description: gear-mesh damping (in contact),
           source: "modelling choice: damping ratio about 0.1 of the mesh mode", latex: "c_{mesh}"}
  backlash: {value: 0.0, unit: rad, description: "half the angular play of the mesh at the pinion (0: no backlash)",
             source: "option; e.g. 0.002 rad for a worn gear"}
  G_a:   {value: 8.0, unit: "1", description: "assist gain of the boost curve (slope above the dead band)",
          source: "chosen: 3 N m at the rim give 20 N m of assist, 7.7 times the unassisted effort", latex: "G_{a}"}
  T_db:  {value: 0.5, unit: N*m, description: dead band of the boost curve (no assist below it),
          source: "chosen (on-centre feel)", latex: "T_{db}"}
  T_a_max: {value: 80.0, unit: N*m, description: "assist torque limit at the pinion (motor 3.6 N m, 73 A)",
            source: "chosen, from the motor estimate above"}
  D_a:   {value: 2.0, unit: N*m*s/rad, description: "damping control: assist torque taken off per unit pinion speed",
          source: "modelling choice: without it the 13 Hz mode of steering wheel against torsion bar is damped by only 0.2 % at G_a = 8 (the coil's 2 ms lag feeds it); 2 N m s/rad gives 3.6 % (and ample stability margin)",
          latex: "D_{a}"}
  U_max: {value: 12.0, unit: V, description: supply voltage limit, source: "12 V vehicle network"}
  assist: {value: 1.0, unit: "1", description: "1: assist on, 0: off (the motor then draws no current: it turns freely)",
           source: "option"}
elements:
  j_sw:           {type: "1", description: steering-wheel speed}
  column:         {type: I, inertia: J_c, description: "steering wheel and column inertia (state: angular momentum)"}
  column_damping: {type: R, resistance: B_c, description: column damping}
  tb_link:        {type: "0", description: "torsion-bar torque (common effort)"}
  torsion_bar:    {type: C, stiffness: k_tb, description: "torsion bar (state: twist, the sensor signal)"}
  supply:         {type: MSe, effort: u_motor, description: "motor voltage set by the controller"}
  gear:           {type: TF, ratio: 1 / N, description: "reduction gear: output speed = motor speed / N, torque x N"}
  j_g:            {type: "1", description: gear output speed}
  mesh_link:      {type: "0", description: "mesh torque (common effort)"}
  j_mesh:         {type: "1", description: "mesh deflection rate (gear output minus pinion)"}
  mesh:           {type: C, effort: "k_mesh*(q - backlash) if q > backlash else (k_mesh*(q + backlash) if q < -backlash else 0)",
                   description: "gear-mesh stiffness with optional backlash (state: deflection)"}
  mesh_damping:   {type: MR, effort: "c_mesh*f if abs(mesh.q) >= backlash else 0",
                   description: "gear-mesh damping, only while the teeth are in contact"}
  j_p:            {type: "1", description: pinion speed}
  pinion_damping: {type: R, resistance: B_p, description: pinion damping}
  rack_pinion:    {type: TF, ratio: r_p, description: "rack and pinion: rack speed = r_p x pinion speed, pinion torque = r_p x rack force"}
  j_rack:         {type: "1", description: rack speed}
  rack:           {type: I, mass: m_r, description: "equivalent rack mass (state: momentum; rack.q: rack travel)"}
  rack_damping:   {type: R, resistance: B_r, description: rack damping}
  link_l:         {type: MTF,
                   ratio: "(L*cos(theta_l)**2 + c*sin(theta_l)*cos(theta_l)) / ((L*cos(theta_st)**2 - c*sin(theta_st)*cos(theta_st)) * i_sw * r_p)",
                   description: "linkage to the left wheel: Eq. 6.12 with theta_st = rack travel / d_arm"}
  link_r:         {type: MTF,
                   ratio: "(L*cos(theta_r)**2 - c*sin(theta_r)*cos(theta_r)) / ((L*cos(theta_st)**2 + c*sin(theta_st)*cos(theta_st)) * i_sw * r_p)",
                   description: "linkage to the right wheel: Eq. 6.13 with theta_st = rack travel / d_arm"}
  j_l:            {type: "1", description: left wheel steer rate}
  j_r:            {type: "1", description: right wheel steer rate}
signals:
  theta_st: {type: function, expr: "rack.q / (i_sw * r_p)", description: "central steering angle θ_st = x/d_arm [rad]"}
  theta_l:  {type: integrator, input: "link_l.out.f", description: "left road-wheel angle [rad]"}
  theta_r:  {type: integrator, input: "link_r.out.f", description: "right road-wheel angle [rad]"}
  T_tb:     {type: function, expr: "k_tb * torsion_bar.q", description: "torsion-bar torque, the sensor signal [N m]"}
  T_assist: {type: function, expr: "assist * (sign(T_tb) * min(G_a * max(abs(T_tb) - T_db, 0), T_a_max) - D_a * motor.rotor.f / N)",
             description: "boost curve: assist torque wanted at the pinion [N m]"}
  u_motor:  {type: function, expr: "max(-U_max, min(U_max, R_a * T_assist / (K_t * N) + K_t * motor.rotor.f))",
             description: "motor voltage: resistive drop for the wanted current plus back-emf compensation [V]"}
bonds:
  - j_sw -> column
  - j_sw -> column_damping
  - j_sw -> tb_link
  - tb_link -> torsion_bar
  - tb_link -> j_p
  - supply -> motor.elec
  - motor.shaft -> gear.in
  - gear.out -> j_g
  - j_g -> mesh_link
  - mesh_link -> j_mesh
  - j_mesh -> mesh
  - j_mesh -> mesh_damping
  - mesh_link -> j_p
  - j_p -> pinion_damping
  - j_p -> rack_pinion.in
  - rack_pinion.out -> j_rack
  - j_rack -> rack
  - j_rack -> rack_damping
  - j_rack -> link_l.in
  - j_rack -> link_r.in
  - link_l.out -> j_l
  - link_r.out -> j_r
