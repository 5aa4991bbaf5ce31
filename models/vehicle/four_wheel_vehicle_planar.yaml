# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Planar limit of the 6-DOF vehicle: a step steer at low lateral acceleration with roll,
# pitch and heave stiffened, to set beside the library's planar bicycle model on the same
# car (four_wheel_vehicle_planar_bicycle.yaml; tests/validation/test_four_wheel_vehicle_planar.py).
# Starts as four_wheel_vehicle_steer_small.yaml (13.88 m/s, static deflections); the
# road-wheel angle is ramped to 0.01 rad between 1 s and 1.2 s (steering wheel 0.25 rad);
# lateral acceleration 0.64 m/s^2.
#
# Overrides, so that the two models describe one car:
#   tyres: B_f, B_r give both axles the cornering stiffness 2 x 80 000 N/rad of the bicycle
#     model's tyres (B C D F_z per wheel with the axle loads incl. the wheels, 9613.8 and
#     6670.8 N: B = 160000/(1.9 F_axle)); no self-aligning moment (t_p = 0: the bicycle
#     model has none, §5.2.2, and it would make the driver's arm yield);
#   roll, pitch, heave: springs, anti-roll bar and tyres (vertical) 100 x stiffer, dampers
#     10 x, CG 0.05 m above the wheel centres (0.36 m above the road): roll stays below
#     6.1e-5 rad, the tyre loads move by 4 % side to side;
#   the suspension's penalty springs in x and y 10 x stiffer (1e7 N/m): with 1e6 N/m and
#     d_pen = 2e4 N s/m the wheel's lateral give in series with the tyre lags the side
#     force by (d_pen + C_alpha/u)/k_pen = 26 ms, a relaxation the bicycle model has not
#     (2.6 ms here);
#   no aerodynamic drag (body.rho = 0): the body's drag acts component-wise on the inertial
#     X and Y velocities, so in a turn it has a side component in body axes (13 N at
#     0.23 rad of heading) that the bicycle model's drag along x has not.
# Measured against the bicycle model (test_four_wheel_vehicle_planar.py): steady yaw rate
# 0.046281 rad/s (bicycle 0.046287), steady lateral velocity of the centre of mass
# 0.034098 m/s (0.034115); driven by this run's road-wheel angle the bicycle model's yaw
# rate and lateral velocity differ by at most 0.3 % and 0.4 % of their steady values.
bgc: 1
scenario: four_wheel_vehicle_planar
model: four_wheel_vehicle.yaml
description: "Planar limit: step steer 0.01 rad at 13.88 m/s with stiffened roll, pitch and heave, equal axle cornering stiffness"
parameters:
  B_f: 8.759338275789954
  B_r: 12.623752220991406
  wheel_fl.t_p: 0.0
  wheel_fr.t_p: 0.0
  wheel_rl.t_p: 0.0
  wheel_rr.t_p: 0.0
  wheel_fl.k_t: 2.0e+7
  wheel_fr.k_t: 2.0e+7
  wheel_rl.k_t: 2.0e+7
  wheel_rr.k_t: 2.0e+7
  k_f: 3.0e+6
  k_r: 1904761.9047619047
  d_f: 30000.0
  d_r: 20000.0
  k_arb_f: 1530612.2448979591
  susp_fl.k_pen: 1.0e+7
  susp_fr.k_pen: 1.0e+7
  susp_rl.k_pen: 1.0e+7
  susp_rr.k_pen: 1.0e+7
  h: 0.05
  body.rho: 0.0
inputs:
  delta_sw: {type: ramp, start: 1.0, slope: 1.25, stop: 1.2}
initial:
  body.P.x.p: "m_s*13.88"
  wheel_fl.M.x.p: "m_w*13.88"
  wheel_fr.M.x.p: "m_w*13.88"
  wheel_rl.M.x.p: "m_w*13.88"
  wheel_rr.M.x.p: "m_w*13.88"
  wheel_fl.spin.p: "wheel_fl.J_w*13.88/r_w"
  wheel_fr.spin.p: "wheel_fr.J_w*13.88/r_w"
  wheel_rl.spin.p: "wheel_rl.J_w*13.88/r_w"
  wheel_rr.spin.p: "wheel_rr.J_w*13.88/r_w"
  susp_fl.K.z.q: "-m_s*9.81*b/(2*L)/k_f"
  susp_fr.K.z.q: "-m_s*9.81*b/(2*L)/k_f"
  susp_rl.K.z.q: "-m_s*9.81*a/(2*L)/k_r"
  susp_rr.K.z.q: "-m_s*9.81*a/(2*L)/k_r"
  wheel_fl.tyre_k.q: "-(m_s*b/(2*L) + m_w)*9.81/wheel_fl.k_t"
  wheel_fr.tyre_k.q: "-(m_s*b/(2*L) + m_w)*9.81/wheel_fr.k_t"
  wheel_rl.tyre_k.q: "-(m_s*a/(2*L) + m_w)*9.81/wheel_rl.k_t"
  wheel_rr.tyre_k.q: "-(m_s*a/(2*L) + m_w)*9.81/wheel_rr.k_t"
time: {end: 6.0, dt: 0.002}
solver: {method: Radau, rtol: 1.0e-6, atol: 1.0e-8}
record: [states, signals, inputs, powers, energies]
