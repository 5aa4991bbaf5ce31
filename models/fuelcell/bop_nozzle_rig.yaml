# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Test rig of the isentropic nozzle valve (models/lib/bop_nozzle_valve.yaml): two
# pressure sources, side 1 held at p_1, side 2 driven by an input. The mass passed is
# the auxiliary state valve.nozzle.q = ∫ṁ dt (signal m_passed).
#
#   Se:src_1 -> valve.up ; valve.down -> Se:src_2      (pseudo: p, ṁ)
bgc: 1
model: bop_nozzle_rig
description: Nozzle valve between a fixed upstream pressure and a driven downstream pressure.
parameters:
  p_1: {value: 2.0e5, unit: Pa, description: pressure on side 1, source: "chosen for this example"}
inputs:
  p_2: {unit: Pa, default: 1.0e5, description: pressure on side 2}
  x_v: {unit: "1", default: 1, description: valve position}
instances:
  valve: {model: ../lib/bop_nozzle_valve.yaml, inputs: {x_v: x_v, T_1: 800.0, T_2: 300.0}}
signals:
  m_passed: {type: function, expr: "valve.nozzle.q", description: "mass passed from side 1 to side 2 since t = 0 [kg]"}
elements:
  src_1: {type: Se, effort: p_1, description: side 1 pressure}
  src_2: {type: Se, effort: p_2, description: "side 2 pressure (the bond points into it)"}
bonds:
  - {from: src_1, to: valve.up, pseudo: true}
  - {from: valve.down, to: src_2, pseudo: true}
