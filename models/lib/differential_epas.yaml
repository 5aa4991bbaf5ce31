# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Differential-type electric power steering (library submodel, chapter §4.3, Fig. 6.56a,
# Fig. 6.57): the motor adds its rotation to the driver's through a differential, so it
# adds power "without forcing the wheel from the driver's hands".
#
#   port steering_wheel 1_sw{I: column, R: column_damping} -> 0_col{C: column_spring}
#        -> TF:reduction (n_1) -> 0_diff
#   MSe:supply (controller) -> motor (lib/dc_machine.yaml) -> TF:motor_gear (n_2) -> 0_diff
#   0_diff -> 1_delta{I: wheels, R: kingpin_damping}   port road_wheels
#
#   port steering_wheel (1-junction j_sw: steering-wheel speed, driver torque): power IN
#   port road_wheels    (1-junction j_delta: steer rate δ̇ of the road wheels about the
#                        kingpins, the resisting moment): power OUT (`- d.road_wheels -> tyre`)
#
# The differential is the 0-junction (§4.3): one torque τ_d on all three of its bonds and
# the speeds add,
#   δ̇ = θ̇_1/n_1 + ω_m/n_2   (θ̇_1: column speed after the spring, ω_m: motor speed),
# so at rest the torques split by the ratios alone:
#   n_1·T_driver = n_2·K_t·i = τ_d = resisting moment at the road wheels.
# The driver always carries τ_d/n_1; the motor changes how far the driver must turn: the
# chapter's "assistance" is added rotation (power), not torque.
#
# One δ for both road wheels, as in the chapter ("this simple model does not consider
# separate values of δ"); the wheels' inertia about the kingpins is the I on 1_delta. The
# column spring (torsional compliance of the column and the intermediate shaft) keeps
# the three inertias independent: with all three rigidly tied by the 0-junction one of
# them would take derivative causality.
#
# Controller (§4.3: "input voltage is modulated depending upon the rotation of the wheel
# about the vertical axis (δ)"): a proportional position loop makes the wheels turn
# (1 + G_d) times the driver's share δ_1 = ∫θ̇_1 dt/n_1,
#   u = clip(K_p·((1 + G_d)·δ_1 − δ), ±U_max).
# At rest the motor holds its torque share with the current i = u/R_a, so δ lags the target
# by R_a τ_d/(K_t n_2 K_p). The back-emf K_t²n_2²/R_a damps the loop (no speed feedback).
bgc: 1
model: differential_epas
description: >
  Differential-type EPAS (Fig. 6.57): steering wheel and column, reduction wheel, DC motor
  with reduction, the differential as a 0-junction, road-wheel steer inertia; the motor
  voltage set from the road-wheel angle δ. Ports steering_wheel and road_wheels.
ports:
  steering_wheel: {to: j_sw, description: "steering wheel (effort: driver torque, flow: angular speed); power in"}
  road_wheels:    {to: j_delta, description: "road wheels about their kingpins (effort: resisting moment, flow: steer rate); power out"}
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
  k_col: {value: 115.0, unit: N*m/rad, description: torsional stiffness of column and intermediate shaft,
          source: "the steering-column stiffness K_c of Table 4 of Chen et al. 2020, doi:10.1186/s10033-020-00477-9",
          latex: "k_{col}"}
  n_1:   {value: 16.5, unit: "1", description: "reduction wheel: steering-wheel angle / driver's share of the road-wheel angle",
          source: "the steering ratio i_sw of Table 4 of Chen et al. 2020, doi:10.1186/s10033-020-00477-9", latex: "n_{1}"}
  n_2:   {value: 363.0, unit: "1", description: "motor reduction: motor angle / motor's share of the road-wheel angle",
          source: "estimate: a 22:1 worm gear (Table 4 of Chen et al. 2020) times the 16.5:1 steering gear", latex: "n_{2}"}
  J_w:   {value: 2.4, unit: kg*m^2, description: "steer inertia of both road wheels about their kingpins, with the linkage",
          source: "estimate: about 1 kg m^2 per wheel and tyre about the kingpin, plus the rack (32 kg at a 0.117 m arm)",
          latex: "J_{w}"}
  B_w:   {value: 20.0, unit: N*m*s/rad, description: kingpin and linkage damping (both wheels),
          source: "estimate: the rack damping of Table 4 of Chen et al. 2020 (3620 N s/m) at a 0.117 m steering arm is 50 N m s/rad; part of it is taken as kingpin damping",
          latex: "B_{w}"}
  J_m:   {value: 0.00045, unit: kg*m^2, description: motor rotor inertia,
          source: "Table 4 of Chen et al. 2020, doi:10.1186/s10033-020-00477-9 (J_m)", latex: "J_{m}"}
  B_m:   {value: 0.0033, unit: N*m*s/rad, description: motor damping,
          source: "Table 4 of Chen et al. 2020, doi:10.1186/s10033-020-00477-9 (B_m)", latex: "B_{m}"}
  R_a:   {value: 0.1, unit: ohm, description: motor armature resistance,
          source: "estimate: 12 V brushed permanent-magnet EPS motor of about 80 A peak (as models/lib/epas.yaml)", latex: "R_{a}"}
  L_a:   {value: 0.0002, unit: H, description: motor armature inductance,
          source: "estimate: electrical time constant 2 ms (as models/lib/epas.yaml)", latex: "L_{a}"}
  K_t:   {value: 0.05, unit: N*m/A, description: "motor torque constant (= back-emf constant)",
          source: "estimate: 4 N m at 80 A (as models/lib/epas.yaml)", latex: "K_{t}"}
  G_d:   {value: 0.5, unit: "1", description: "motor share of the road-wheel angle per unit of the driver's share",
          source: "chosen: the overall ratio becomes n_1/(1 + G_d) = 11, a quick steering at parking speed", latex: "G_{d}"}
  K_p:   {value: 220.0, unit: V/rad, description: "gain of the position loop on δ",
          source: "chosen: a lag of 0.01 rad at 400 N m of resisting moment; the loop's damping ratio is about 1 with the back-emf", latex: "K_{p}"}
  U_max: {value: 12.0, unit: V, description: supply voltage limit, source: "12 V vehicle network"}
elements:
  j_sw:            {type: "1", description: steering-wheel speed}
  column:          {type: I, inertia: J_c, description: "steering wheel and column inertia (state: angular momentum)"}
  column_damping:  {type: R, resistance: B_c, description: column damping}
  col_link:        {type: "0", description: "column torque (common effort)"}
  column_spring:   {type: C, stiffness: k_col, description: "column torsional compliance (state: twist)"}
  reduction:       {type: TF, ratio: 1 / n_1, description: "reduction wheel: driver's share of the steer rate = column speed / n_1"}
  supply:          {type: MSe, effort: u_motor, description: motor voltage set by the controller}
  motor_gear:      {type: TF, ratio: 1 / n_2, description: "motor reduction: motor's share of the steer rate = motor speed / n_2"}
  diff:            {type: "0", description: "the differential (§4.3): common torque, the two shares of the steer rate add"}
  j_delta:         {type: "1", description: "road-wheel steer rate δ̇"}
  wheels:          {type: I, inertia: J_w, description: "road wheels about the kingpins (state: angular momentum; wheels.q = δ)"}
  kingpin_damping: {type: R, resistance: B_w, description: kingpin and linkage damping}
signals:
  delta_1: {type: integrator, input: "reduction.out.f", description: "driver's share of the road-wheel angle [rad]"}
  u_motor: {type: function, expr: "max(-U_max, min(U_max, K_p * ((1 + G_d) * delta_1 - wheels.q)))",
            description: "motor voltage from the road-wheel angle δ and the driver's share [V]"}
bonds:
  - j_sw -> column
  - j_sw -> column_damping
  - j_sw -> col_link
  - col_link -> column_spring
  - col_link -> reduction.in
  - reduction.out -> diff
  - supply -> motor.elec
  - motor.shaft -> motor_gear.in
  - motor_gear.out -> diff
  - diff -> j_delta
  - j_delta -> wheels
  - j_delta -> kingpin_damping
