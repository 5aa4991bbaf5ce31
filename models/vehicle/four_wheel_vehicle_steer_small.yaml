# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Steady turn at low lateral acceleration, the linear range of the tyres: at 13.88 m/s the
# road-wheel angle is raised to 0.01 rad (steering wheel 0.25 rad) at t = 1 s and held;
# lateral acceleration about 0.6 m/s^2, steady from about 4 s (yaw-rate gain against the
# linear bicycle model in tests/validation/test_four_wheel_vehicle.py). Also the short
# variant of scenario A (four_wheel_vehicle_steer.yaml). Starts as scenario A.
bgc: 1
scenario: four_wheel_vehicle_steer_small
model: four_wheel_vehicle.yaml
description: "Steady turn at low lateral acceleration: 0.01 rad road-wheel angle from t = 1 s (short run)"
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
time: {end: 8.0, dt: 0.01}
solver: {method: Radau, rtol: 1.0e-6, atol: 1.0e-8}
record: [states, signals, inputs, powers, energies]
