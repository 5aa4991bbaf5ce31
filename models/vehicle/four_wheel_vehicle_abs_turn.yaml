# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# ABS braking in a turn with models/vehicle/four_wheel_vehicle_abs.yaml: at 50 km/h
# (13.88 m/s) the road-wheel angle is ramped to 0.05 rad between 1 s and 1.2 s (steering
# wheel 1.25 rad) and held; the driver brakes at t = 4 s in the steady turn.
#
# Results (tests/validation/test_four_wheel_vehicle_abs.py): steady turn before braking
# 13.87 m/s, yaw rate 0.221 rad/s, lateral acceleration 3.06 m/s^2 (path curvature r/u =
# 0.0159 1/m). Braked, the car keeps turning: the curvature dips to 0.75 of that while the
# load moves forward (first 0.1 s), then grows as the car slows (less understeer); it stops
# at t = 5.462 s. No wheel locks (largest slip above 1 m/s: 0.34 front, 0.44 rear), every
# slip within the band's one-sample margins down to 5 m/s. Energy audit 3.3e-10.
bgc: 1
scenario: four_wheel_vehicle_abs_turn
model: four_wheel_vehicle_abs.yaml
description: "ABS braking in a turn: 0.05 rad road-wheel angle at 13.88 m/s from 1 s, brakes at t = 4 s"
parameters:
  t_brake: 4.0
inputs:
  delta_sw: {type: ramp, start: 1.0, slope: 6.25, stop: 1.2}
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
time: {end: 6.0, dt: 0.001}
solver: {method: Radau, rtol: 1.0e-6, atol: 1.0e-8}
record: [states, signals, inputs, discrete, powers, energies]
