# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Straight ABS stop from 100 km/h (27.78 m/s) with models/vehicle/four_wheel_vehicle_abs.yaml
# on dry tarmac: the run starts at speed with the wheels rolling and the springs and tyres
# at their static deflections, the set speed held, and the driver brakes at t = 0.2 s.
#
# Results (tests/validation/test_four_wheel_vehicle_abs.py): the car stops at t = 3.059 s,
# 39.19 m after the braking instant (27.75 m/s there), mean deceleration 9.67 m/s^2. The
# Newton bound with the tyres at their friction peak D = 1 on the recorded loads, plus the
# drag, is 38.89 m (bound/distance 0.992; with the loads at m g, the closed form
# m/(2c) ln((D m g + c v0^2)/(D m g + c v_stop^2)), also 38.89 m). The commands change 700
# (front) and 794 (rear) times; from the end of the first cycle down to 5 m/s every slip
# stays within the band and its one-sample margins (at most 94 % of a margin used); the
# largest slip above 1 m/s is 0.34 front, 0.41 rear (no wheel locks). The body pitches
# 0.081 rad nose down and a rear tyre's load falls to 773 N. Energy audit 3.8e-9.
# Radau: 12.7 s CPU here (LSODA at rtol 1e-7 takes half, with an audit residual of 4e-6).
bgc: 1
scenario: four_wheel_vehicle_abs_stop
model: four_wheel_vehicle_abs.yaml
description: "Straight ABS stop from 100 km/h: brakes at t = 0.2 s, four ABS controllers (1 ms)"
inputs:
  v_set: 27.78
initial:
  body.P.x.p: "m_s*27.78"
  wheel_fl.M.x.p: "m_w*27.78"
  wheel_fr.M.x.p: "m_w*27.78"
  wheel_rl.M.x.p: "m_w*27.78"
  wheel_rr.M.x.p: "m_w*27.78"
  wheel_fl.spin.p: "wheel_fl.J_w*27.78/r_w"
  wheel_fr.spin.p: "wheel_fr.J_w*27.78/r_w"
  wheel_rl.spin.p: "wheel_rl.J_w*27.78/r_w"
  wheel_rr.spin.p: "wheel_rr.J_w*27.78/r_w"
  susp_fl.K.z.q: "-m_s*9.81*b/(2*L)/k_f"
  susp_fr.K.z.q: "-m_s*9.81*b/(2*L)/k_f"
  susp_rl.K.z.q: "-m_s*9.81*a/(2*L)/k_r"
  susp_rr.K.z.q: "-m_s*9.81*a/(2*L)/k_r"
  wheel_fl.tyre_k.q: "-(m_s*b/(2*L) + m_w)*9.81/wheel_fl.k_t"
  wheel_fr.tyre_k.q: "-(m_s*b/(2*L) + m_w)*9.81/wheel_fr.k_t"
  wheel_rl.tyre_k.q: "-(m_s*a/(2*L) + m_w)*9.81/wheel_rl.k_t"
  wheel_rr.tyre_k.q: "-(m_s*a/(2*L) + m_w)*9.81/wheel_rr.k_t"
time: {end: 3.6, dt: 0.001}
solver: {method: Radau, rtol: 1.0e-6, atol: 1.0e-8}
record: [states, signals, inputs, discrete, powers, energies]
