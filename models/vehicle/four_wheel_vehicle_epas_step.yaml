# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# A step in the driver's torque with models/vehicle/four_wheel_vehicle_epas.yaml: straight
# at 50 km/h (13.88 m/s, static deflections, wheels rolling), at t = 1 s the driver's torque
# is ramped to 1 N m in 0.1 s and held; the car turns until the aligning moments balance the
# assisted torque (tests/validation/test_four_wheel_vehicle_epas.py).
bgc: 1
scenario: four_wheel_vehicle_epas_step
model: four_wheel_vehicle_epas.yaml
description: "EPAS vehicle: driver's torque step to 1 N m at t = 1 s, 50 km/h"
inputs:
  T_d: {type: ramp, start: 1.0, slope: 10.0, stop: 1.1}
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
time: {end: 8.0, dt: 0.005}
solver: {method: Radau, rtol: 1.0e-6, atol: 1.0e-8}
record: [states, signals, inputs, powers, energies]
