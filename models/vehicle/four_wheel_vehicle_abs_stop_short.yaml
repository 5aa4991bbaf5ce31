# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# The first second of the straight ABS stop from 100 km/h (27.78 m/s) with models/vehicle/four_wheel_vehicle_abs.yaml:
# the quick variant of four_wheel_vehicle_abs_stop.yaml (to about 18 m/s); as there, the run starts
# at speed with the wheels rolling and the springs and tyres at their static deflections,
# and the driver brakes at t = 0.2 s.
bgc: 1
scenario: four_wheel_vehicle_abs_stop_short
model: four_wheel_vehicle_abs.yaml
description: "First second of the straight ABS stop from 100 km/h: brakes at t = 0.2 s, four ABS controllers (1 ms)"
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
time: {end: 1.2, dt: 0.001}
solver: {method: Radau, rtol: 1.0e-6, atol: 1.0e-8}
record: [states, signals, inputs, discrete, powers, energies]
