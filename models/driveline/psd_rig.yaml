# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Test rig of the library power-split device (models/lib/power_split_device.yaml, §7.2,
# Eq. 6.94, Fig. 6.80): the three members each carry an inertia, viscous bearing friction
# and an external torque, as in the Toyota hybrid (engine on the carrier, MG1 on the sun,
# MG2 and the vehicle on the ring):
#
#   Se:tau_g -> 1_s{I:J_s, R:b_s} -> psd.sun
#   Se:tau_e -> 1_a{I:J_a, R:b_a} -> psd.carrier
#   Se:tau_m -> 1_r{I:J_r, R:b_r} -> psd.ring
#
# Three inertias on a one-constraint gear: one of them is in derivative causality (bgc
# reflects it onto the other two), so the run has two states and the Willis relation holds
# by construction, to rounding. Inertias: order of the Prius engine with flywheel, MG1 and
# MG2 rotors (illustrative values; the kinematics and the tests do not depend on them).
bgc: 1
model: psd_rig
description: Power-split device with inertia, bearing friction and a torque on each of sun, ring and carrier.
parameters:
  J_s: {value: 0.0226, unit: kg*m^2, description: "sun-side inertia (MG1 rotor)", source: "illustrative, order of the Prius MG1 rotor"}
  J_a: {value: 0.18, unit: kg*m^2, description: "carrier-side inertia (engine and flywheel)", source: "illustrative, 1.5 l engine with flywheel"}
  J_r: {value: 0.5, unit: kg*m^2, description: "ring-side inertia (MG2 rotor and a reflected load)", source: "illustrative"}
  b_s: {value: 0.001, unit: N*m*s/rad, description: sun bearing friction, source: "illustrative"}
  b_a: {value: 0.01, unit: N*m*s/rad, description: carrier bearing friction, source: "illustrative"}
  b_r: {value: 0.005, unit: N*m*s/rad, description: ring bearing friction, source: "illustrative"}
inputs:
  tau_g: {unit: N*m, default: 0, description: "torque on the sun shaft (MG1), positive in the sense of ω_s"}
  tau_e: {unit: N*m, default: 0, description: "torque on the carrier (engine), positive in the sense of ω_a"}
  tau_m: {unit: N*m, default: 0, description: "torque on the ring shaft (MG2 minus load), positive in the sense of ω_r"}
instances:
  psd: {model: ../lib/power_split_device.yaml}
elements:
  src_s: {type: Se, effort: tau_g, description: MG1 torque on the sun}
  j_s:   {type: "1", description: sun speed ω_s}
  sun:   {type: I, inertia: J_s, description: sun-side inertia}
  bear_s: {type: R, resistance: b_s, description: sun bearing friction}
  src_a: {type: Se, effort: tau_e, description: engine torque on the carrier}
  j_a:   {type: "1", description: carrier speed ω_a}
  carrier: {type: I, inertia: J_a, description: carrier-side inertia}
  bear_a: {type: R, resistance: b_a, description: carrier bearing friction}
  src_r: {type: Se, effort: tau_m, description: net torque on the ring}
  j_r:   {type: "1", description: ring speed ω_r}
  ring:  {type: I, inertia: J_r, description: ring-side inertia}
  bear_r: {type: R, resistance: b_r, description: ring bearing friction}
bonds:
  - src_s -> j_s
  - j_s -> sun
  - j_s -> bear_s
  - j_s -> psd.sun
  - src_a -> j_a
  - j_a -> carrier
  - j_a -> bear_a
  - j_a -> psd.carrier
  - src_r -> j_r
  - j_r -> ring
  - j_r -> bear_r
  - j_r -> psd.ring
