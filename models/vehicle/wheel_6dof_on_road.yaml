# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# The library 6-DOF wheel alone on the road: a vertical load on the hub (the share of the
# body it carries), no longitudinal or lateral force at the hub, a drive torque on the
# axle and the steer angle held at its initial value. Started rolling with a side
# velocity (scenario wheel_6dof_on_road_release.yaml), the tyre forces slow the wheel
# centre down across the wheel and bring the spin to the rolling speed
# (tests/validation/test_wheel_6dof.py checks the forces against the tyre law's closed form).
bgc: 1
model: wheel_6dof_on_road
description: "6-DOF wheel alone under a vertical hub load, with a drive torque and a fixed steer angle"
inputs:
  T_drive: {unit: N*m, default: 0.0, description: "drive torque on the axle"}
parameters:
  F_load: {value: 3500.0, unit: N, description: "vertical load on the hub (body share)", source: "illustrative"}
instances:
  wheel: {model: ../lib/wheel_6dof.yaml}
elements:
  load:  {type: Se, dim: 3, effort: [0, 0, "-F_load"], description: "hub load (body axes)"}
  drive: {type: MSe, effort: T_drive, description: "drive torque"}
  hold:  {type: Sf, flow: 0, description: "steer angle held"}
  carrier: {type: Sf, dim: 2, flow: 0, description: "the wheel carrier does not roll or pitch"}
bonds:
  - load -> wheel.hub
  - drive -> wheel.axle
  - hold -> wheel.steer
  - carrier -> wheel.omega
