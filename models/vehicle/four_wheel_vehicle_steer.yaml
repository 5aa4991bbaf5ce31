# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Scenario A of §1.15.1, steering response: straight run at the set speed 50 km/h
# (13.88 m/s), at t = 12 s the road-wheel angle is raised to 0.1 rad (steering wheel
# 2.5 rad with the 25:1 ratio, ramped over 0.2 s) and held. The run starts at the set
# speed with the wheels rolling and the springs and tyres at their static deflections
# (axle loads m_s g b/L, m_s g a/L plus the unsprung masses), so the straight run is
# steady well before 12 s.
#
# Steady turn (means over 24-30 s; tests/validation/test_four_wheel_vehicle.py), beside the
# chapter's figures (its vehicle data are lost, so only the kinematic identity is expected
# to agree):
#                                         this model         chapter §1.15.1
#   steady speed                          13.881 m/s         13.67 m/s
#   turn radius (|v|/r; circle fit 32.76)  32.90 m            42.9 m
#   yaw rate r                            0.4219 rad/s       0.3187 rad/s (= 0.446/1.4)
#   front wheel-centre speed difference   0.5900 m/s         0.446 m/s
#     = 2 c r (0.5906 m/s) within 0.1 %   (chapter: 1.4 x 0.3187 = 0.446)
#   lateral acceleration                  5.86 m/s^2
#   road-wheel angles left/right/central  0.1021/0.0969/0.0995 rad (Ackermann; the driver's
#                                         arm yields 0.6 % to the aligning moments)
#   roll / pitch                          0.0953 rad (outwards) / 0.0004 rad
#   tyre loads fl/fr/rl/rr                1567/8068/2100/4550 N (static 4807/3335)
# Understeer: r = 0.4219 rad/s is below the kinematic u δ/L = 0.524 rad/s and below the
# linear bicycle model's 0.448 rad/s (K_us = 2.30e-3 rad/(m/s^2)): at 6 m/s^2 the load
# transfer and the front tyres' saturation add understeer. The chapter's car understeers
# more (R = 42.9 m, against L/δ = 26 m kinematically).
# Plots: bgc plot OUT.h5 body.pos_y --x body.pos_x (trajectory); bgc plot OUT.h5 yaw_rate;
# a_y; body.phi body.theta (roll, pitch); 'wheel_*.omega' (wheel speeds).
bgc: 1
scenario: four_wheel_vehicle_steer
model: four_wheel_vehicle.yaml
description: "Scenario A (§1.15.1): 50 km/h straight, 0.1 rad road-wheel angle from t = 12 s"
inputs:
  delta_sw: {type: ramp, start: 12.0, slope: 12.5, stop: 12.2}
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
time: {end: 30.0, dt: 0.01}
solver: {method: Radau, rtol: 1.0e-6, atol: 1.0e-8}
record: [states, signals, inputs, powers, energies]
