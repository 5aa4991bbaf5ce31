# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Rig for the differential-type EPAS (models/lib/differential_epas.yaml, §4.3, Fig. 6.57):
# a torque on the steering wheel; the road wheels turn against the resisting moments of
# Fig. 6.56b, the tyres' self-aligning moments M_z and the cornering forces F_c acting at
# the mechanical trail ε, both proportional to the steer angle at small slip (the rig holds
# the vehicle straight, so the slip angle is δ):
#
#   Se:driver (T_driver) -> d.steering_wheel
#   d.road_wheels -> C: aligning (2 k_sa, both wheels)
#
# The chapter uses Pacejka's magic formula for this moment; its slope at zero slip, the
# linear stiffness used here, keeps the stored energy in closed form for the energy audit.
bgc: 1
model: differential_epas_rig
description: Differential-type EPAS driven by a steering-wheel torque, road wheels against the aligning moment.
instances:
  d: {model: ../lib/differential_epas.yaml}
parameters:
  k_sa: {value: 2000.0, unit: N*m/rad, description: "self-aligning stiffness of one road wheel about its kingpin (M_z and F_c ε of Fig. 6.56b)",
         source: "estimate: cornering stiffness ~60 kN/rad per passenger-car tyre x (pneumatic + mechanical trail) ~0.03 m (Gillespie, Fundamentals of Vehicle Dynamics, SAE 1992, ch. 10), as models/steering/ackermann_rig.yaml",
         latex: "k_{sa}"}
inputs:
  T_driver: {unit: N*m, default: 0, description: "torque on the steering wheel, positive to the left"}
elements:
  driver:   {type: Se, effort: T_driver, description: driver torque on the rim}
  aligning: {type: C, stiffness: 2 * k_sa, description: "aligning moment of both road wheels (state: δ)"}
signals:
  theta_sw: {type: integrator, input: "d.column.f", description: "steering-wheel angle [rad] (for display and checks)"}
  theta_m:  {type: integrator, input: "d.motor.rotor.f", description: "motor angle [rad] (for display and checks)"}
bonds:
  - driver -> d.steering_wheel
  - d.road_wheels -> aligning
