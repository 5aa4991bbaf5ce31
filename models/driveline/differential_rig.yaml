# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Test rig of the library bevel differential (models/lib/bevel_differential.yaml, §1.10,
# Eq. 6.43): a torque on the carrier, and on each side a wheel inertia with viscous road
# load and a load torque (a wheel on ice: load 0). The carrier is massless, so its speed
# follows from the wheels: two states. Illustrative values (a driven wheel with axle).
#
#   Se:tau_c -> diff.carrier;  diff.left -> 1_1{I:J_w, R:b_w, Se:tau_1};  diff.right -> 1_2{…}
bgc: 1
model: differential_rig
description: Bevel differential with a carrier torque and two loaded wheel inertias.
parameters:
  J_w: {value: 1.2, unit: kg*m^2, description: wheel and half-shaft inertia, source: "illustrative passenger-car wheel, as models/lib/wheel.yaml"}
  b_w: {value: 0.5, unit: N*m*s/rad, description: viscous road/bearing load on each wheel, source: "illustrative"}
  T_lsd: {value: 0.0, unit: N*m, description: limited-slip clutch capacity (0 open), source: "scenario choice"}
inputs:
  tau_c: {unit: N*m, default: 0, description: torque on the differential carrier}
  tau_1: {unit: N*m, default: 0, description: load torque on wheel 1 (resists ω_1)}
  tau_2: {unit: N*m, default: 0, description: load torque on wheel 2 (resists ω_2)}
instances:
  diff: {model: ../lib/bevel_differential.yaml, parameters: {T_lsd: T_lsd}}
elements:
  drive:  {type: Se, effort: tau_c, description: torque on the carrier}
  j_1:    {type: "1", description: wheel 1 speed}
  wheel1: {type: I, inertia: J_w, description: wheel 1 inertia}
  road1:  {type: R, resistance: b_w, description: wheel 1 viscous load}
  load1:  {type: Se, effort: tau_1, description: "load torque on wheel 1 (bond into it: absorbs tau_1*ω_1)"}
  j_2:    {type: "1", description: wheel 2 speed}
  wheel2: {type: I, inertia: J_w, description: wheel 2 inertia}
  road2:  {type: R, resistance: b_w, description: wheel 2 viscous load}
  load2:  {type: Se, effort: tau_2, description: load torque on wheel 2}
bonds:
  - drive -> diff.carrier
  - diff.left -> j_1
  - j_1 -> wheel1
  - j_1 -> road1
  - j_1 -> load1
  - diff.right -> j_2
  - j_2 -> wheel2
  - j_2 -> road2
  - j_2 -> load2
