# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Steering rig for the EPAS submodel (models/lib/epas.yaml, §4.4, Fig. 6.59): the road
# wheels turn against the tyre self-aligning moment, a stiffness and damping about each
# kingpin; the driver acts on the steering wheel by a torque (Fig. 6.8a) and/or through
# the compliance of the arms from a prescribed hand rotation (Fig. 6.8b), as in
# models/steering/ackermann_rig.yaml:
#
#   Se:driver (T_driver)                         -> epas.steering_wheel
#   Sf:hand (w_hand) -> 1_hand -> 0_arm          -> epas.steering_wheel
#                               0_arm -> 1_twist{C: arm, R: arm_damping}
#   epas.left  -> C: align_l, R: damp_l          epas.right -> C: align_r, R: damp_r
#
# Aligning stiffness while driving: 2 kN m/rad per wheel as in ackermann_rig.yaml; through
# the steering arm d_arm = i_sw r_p = 0.117 m it is an equivalent rack stiffness
# 2 k_sa/d_arm² = 292 kN/m. Parking (tyre scrub at standstill) is stiffer still:
# epas_rig_parking.yaml.
bgc: 1
model: epas_rig
description: EPAS with steering-wheel torque or hand-angle input, road wheels against the self-aligning moment.
instances:
  epas: {model: ../lib/epas.yaml}
parameters:
  k_sa:  {value: 2000.0, unit: N*m/rad, description: "self-aligning stiffness of one road wheel about its kingpin",
          source: "estimate: cornering stiffness ~60 kN/rad per passenger-car tyre x (pneumatic + mechanical trail) ~0.03 m (Gillespie, Fundamentals of Vehicle Dynamics, SAE 1992, ch. 10: aligning moment)",
          latex: "k_{sa}"}
  c_sa:  {value: 10.0, unit: N*m*s/rad, description: "damping of one road wheel about its kingpin",
          source: "modelling choice, small against the rack damping reflected to the wheels (B_r d_arm^2 = 50)", latex: "c_{sa}"}
  k_arm: {value: 200.0, unit: N*m/rad, description: "torsional stiffness of the driver's arms on the rim",
          source: "modelling choice: a stiff hand (1.4 deg of twist at 5 N m)", latex: "k_{arm}"}
  c_arm: {value: 4.0, unit: N*m*s/rad, description: "torsional damping of the driver's arms on the rim",
          source: "modelling choice", latex: "c_{arm}"}
inputs:
  T_driver: {unit: N*m, default: 0, description: "torque on the steering wheel, positive to the left"}
  w_hand:   {unit: rad/s, default: 0, description: "steering-wheel rotation rate prescribed by the driver's hands"}
elements:
  driver:      {type: Se, effort: T_driver, description: driver torque on the rim}
  hand:        {type: Sf, flow: w_hand, description: steering-wheel rate prescribed by the hands}
  j_hand:      {type: "1", description: hand angular speed}
  arm_link:    {type: "0", description: "torque in the driver's arms (common effort)"}
  j_twist:     {type: "1", description: twist rate of the arms (hand minus rim)}
  arm:         {type: C, stiffness: k_arm, description: "arm compliance (state: twist angle)"}
  arm_damping: {type: R, resistance: c_arm, description: arm damping}
  align_l:     {type: C, stiffness: k_sa, description: "left self-aligning moment (state: left wheel angle)"}
  damp_l:      {type: R, resistance: c_sa, description: left kingpin damping}
  align_r:     {type: C, stiffness: k_sa, description: "right self-aligning moment (state: right wheel angle)"}
  damp_r:      {type: R, resistance: c_sa, description: right kingpin damping}
bonds:
  - driver -> epas.steering_wheel
  - hand -> j_hand
  - j_hand -> arm_link
  - arm_link -> epas.steering_wheel
  - arm_link -> j_twist
  - j_twist -> arm
  - j_twist -> arm_damping
  - epas.left -> align_l
  - epas.left -> damp_l
  - epas.right -> align_r
  - epas.right -> damp_r
