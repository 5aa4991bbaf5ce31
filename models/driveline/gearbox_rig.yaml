# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Test rig of the library lay-shaft gearbox (models/lib/layshaft_gearbox.yaml, §1.9,
# Figs. 6.16-6.17): a torque on the input shaft (its reaction elsewhere, e.g. a clutch
# driven from a bench motor), the output driving a load inertia with viscous load (a
# vehicle reflected to the gearbox output, much reduced), the housing mounted on a fixed
# body (a zero-speed source at the mount's far end). The engine port is not used.
#
#   Se:tau_in -> gb.input;  gb.output -> 1_L{I:J_L, R:b_L};  gb.body -> Sf:0
bgc: 1
model: gearbox_rig
description: Lay-shaft gearbox on a fixed body, torque on the input, inertia and viscous load on the output.
parameters:
  J_L: {value: 0.2, unit: kg*m^2, description: load inertia at the output, source: "illustrative"}
  b_L: {value: 2.0, unit: N*m*s/rad, description: viscous load at the output, source: "illustrative"}
inputs:
  tau_in: {unit: N*m, default: 0, description: torque on the input shaft}
instances:
  gb: {model: ../lib/layshaft_gearbox.yaml}
elements:
  drive: {type: Se, effort: tau_in, description: torque on the input shaft}
  j_L:   {type: "1", description: load speed (= output shaft speed)}
  load:  {type: I, inertia: J_L, description: load inertia}
  drag:  {type: R, resistance: b_L, description: viscous load}
  ground: {type: Sf, flow: 0, description: "fixed body: the housing mount's far end does not roll"}
bonds:
  - drive -> gb.input
  - gb.output -> j_L
  - j_L -> load
  - j_L -> drag
  - gb.body -> ground
