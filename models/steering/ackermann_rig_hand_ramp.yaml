# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Fig. 6.8b: the driver turns the steering wheel by 540° (1.5 turns) at a constant
# 135°/s from t = 0.5 s to 4.5 s and holds it, a low-speed manoeuvre (aligning
# stiffness lowered to 500 N m/rad per wheel). The driver's arms twist by 4.5° under the
# 16 N m rim torque, so the central road-wheel angle is 21.4° (not 540°/25 = 21.6°), and
# the wheel angles reach the Ackermann geometry tan θ = L tan θ_st / (L ∓ c tan θ_st):
# 23.6° inner (left) and 19.6° outer (right).
bgc: 1
scenario: ackermann_rig_hand_ramp
model: ackermann_rig.yaml
description: Steering wheel turned 540 deg at 135 deg/s and held, low-speed aligning stiffness.
parameters: {k_sa: 500.0}
inputs:
  T_driver: 0
  w_hand: {type: pulse, amplitude: 2.356194490192345, start: 0.5, width: 4.0, base: 0}
time: {end: 8.0, dt: 0.002}
solver: {method: Radau, rtol: 1.0e-10, atol: 1.0e-12}
record: [states, efforts, flows, powers, energies, inputs, signals]
