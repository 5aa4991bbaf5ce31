# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# A step in the driver's torque with models/vehicle/four_wheel_vehicle_epas.yaml: straight
# at 50 km/h (13.88 m/s, static deflections, wheels rolling), at t = 1 s the driver's torque
# is ramped to 1 N m in 0.1 s and held; the car turns until the aligning moments balance the
# assisted torque (tests/validation/test_four_wheel_vehicle_epas.py).
#
# At 8 s: torsion-bar torque 1.000016 N m, boost-curve assist 4.00017 N m (G_a (T_tb - T_db)
# = 4.00012), motor torque at the pinion N K_t i = 4.00017 N m: assist ratio
# (T_tb + N K_t i)/T_tb = 5.0001 against the law's 1 + G_a (1 - T_db/T_tb) = 5.0001; the
# pinion torque 5.00018 N m equals the reflected aligning moments (5.00026 N m) within
# 1.5e-5. Steering-wheel angle 0.748 rad, road wheels 0.0459/0.0448 rad (Ackermann), yaw
# rate 0.202 rad/s, lateral acceleration 2.80 m/s^2. Energy audit 1.7e-11.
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
