# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Scenario B of §1.15.2, slalom at 50 km/h. The chapter's measured steering input (from its
# reference) is lost; this is the continuous sinusoidal steering input of ISO 7401
# (Road vehicles - Lateral transient response test methods), steering-wheel amplitude
# 100 degrees (1.7453 rad; 0.0698 rad at the road wheels with the 25:1 ratio), 0.5 Hz,
# from t = 2 s on, the speed controller holding 13.88 m/s. Starts as scenario A.
# Response: yaw rate ±0.292 rad/s, lateral acceleration up to 4.18 m/s^2, steering-wheel
# angle within ±99.3° (the driver's arm), speed above 13.834 m/s.
# Yaw-rate plot: bgc plot OUT.h5 yaw_rate delta_sw.
bgc: 1
scenario: four_wheel_vehicle_slalom
model: four_wheel_vehicle.yaml
description: "Scenario B (§1.15.2): 50 km/h slalom, steering wheel ±100° at 0.5 Hz from t = 2 s"
inputs:
  delta_sw: {type: sine, amplitude: 1.7453292519943295, frequency: 0.5, start: 2.0}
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
time: {end: 12.0, dt: 0.01}
solver: {method: Radau, rtol: 1.0e-6, atol: 1.0e-8}
record: [states, signals, inputs, powers, energies]
