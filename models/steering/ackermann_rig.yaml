# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Steering rig for the Ackermann submodel (models/lib/ackermann_steering.yaml, §1.6,
# Fig. 6.8): the road wheels turn against a self-aligning stiffness and damping about
# their kingpins; the driver acts on the steering wheel in two ways at once, which a
# scenario chooses between:
#
#   Se:driver (torque input T_driver)            -> steer.steering_wheel      Fig. 6.8a
#   Sf:hand (angular-speed input w_hand) -> 1_hand -> 0_arm -> steer.steering_wheel
#                                                      0_arm -> 1_twist{C: arm, R: arm_damping}
#   steer.left  -> C: align_l, R: damp_l          steer.right -> C: align_r, R: damp_r
#
# The hand is a velocity source (the steering-wheel rotation prescribed by the driver,
# Fig. 6.8b) acting through the compliance and damping of the driver's arm: a velocity
# source right on the steering-wheel inertia would put it in derivative causality and
# need the derivative of the input. With a stiff arm the steering wheel follows
# ∫ w_hand dt up to the static twist of the arm (torque / k_arm). For pure torque input
# (Fig. 6.8a) a scenario sets w_hand = 0 and k_arm = c_arm = 0 (hands off the rim but
# for the torque).
#
# Aligning stiffness: a cornering stiffness of about 60 kN/rad per tyre times a
# pneumatic plus mechanical trail of about 3 cm gives some 1.8 kN m/rad about the
# kingpin at speed; 2 kN m/rad is used (parking: see ackermann_rig_parking.yaml).
bgc: 1
model: ackermann_rig
description: Ackermann steering with steering-wheel torque or hand-angle input, road wheels against aligning stiffness and damping.
instances:
  steer: {model: ../lib/ackermann_steering.yaml}
parameters:
  k_sa:  {value: 2000.0, unit: N*m/rad, description: "self-aligning stiffness of one road wheel about its kingpin",
          source: "estimate: cornering stiffness ~60 kN/rad per passenger-car tyre x (pneumatic + mechanical trail) ~0.03 m (Gillespie, Fundamentals of Vehicle Dynamics, SAE 1992, ch. 10: aligning moment)",
          latex: "k_{sa}"}
  c_sa:  {value: 150.0, unit: N*m*s/rad, description: "damping of one road wheel about its kingpin",
          source: "modelling choice: damping ratio about 0.5 of the steering mode (k_sa, J_st n_st^2)", latex: "c_{sa}"}
  k_arm: {value: 200.0, unit: N*m/rad, description: "torsional stiffness of the driver's arms on the rim",
          source: "modelling choice: a stiff hand (static twist below 1 deg at 3 N m)", latex: "k_{arm}"}
  c_arm: {value: 4.0, unit: N*m*s/rad, description: "torsional damping of the driver's arms on the rim",
          source: "modelling choice (damping ratio about 0.7 with the steering-wheel inertia)", latex: "c_{arm}"}
inputs:
  T_driver: {unit: N*m, default: 0, description: "torque on the steering wheel (Fig. 6.8a), positive to the left"}
  w_hand:   {unit: rad/s, default: 0, description: "steering-wheel rotation rate prescribed by the driver (Fig. 6.8b)"}
elements:
  driver:      {type: Se, effort: T_driver, description: driver torque on the rim}
  hand:        {type: Sf, flow: w_hand, description: steering-wheel rate prescribed by the driver's hands}
  j_hand:      {type: "1", description: hand angular speed}
  arm_link:    {type: "0", description: "torque in the driver's arms (common effort)"}
  j_twist:     {type: "1", description: twist rate of the arms (hand minus rim)}
  arm:         {type: C, stiffness: k_arm, description: "arm compliance (state: twist angle)"}
  arm_damping: {type: R, resistance: c_arm, description: arm damping}
  align_l:     {type: C, stiffness: k_sa, description: "left self-aligning stiffness (state: left wheel angle)"}
  damp_l:      {type: R, resistance: c_sa, description: left kingpin damping}
  align_r:     {type: C, stiffness: k_sa, description: "right self-aligning stiffness (state: right wheel angle)"}
  damp_r:      {type: R, resistance: c_sa, description: right kingpin damping}
bonds:
  - driver -> steer.steering_wheel
  - hand -> j_hand
  - j_hand -> arm_link
  - arm_link -> steer.steering_wheel
  - arm_link -> j_twist
  - j_twist -> arm
  - j_twist -> arm_damping
  - steer.left -> align_l
  - steer.left -> damp_l
  - steer.right -> align_r
  - steer.right -> damp_r
