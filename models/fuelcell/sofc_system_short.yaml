# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Quick run of the SOFC system for the default tests: steady operation at 100 A, a load
# step to 80 A at 10 s (10 ms ramp), closed loop, 200 s (the gas and BOP transients and
# the start of the thermal response).
bgc: 1
scenario: sofc_system_short
model: sofc_system.yaml
description: Load current 100 A -> 80 A at 10 s, closed loop, 200 s (the quick run of the system).
parameters:
  closed_loop: 1.0
inputs:
  i_load: {type: table, time: [0.0, 10.0, 10.01], value: [100.0, 100.0, 80.0]}
initial:
  # the final state of sofc_system_settle (40000 s at 100 A; the last 5000 s moved T_ca by
  # 1.3e-4 K): steady operation at t = 0 (`initial: steady` is not used: from a zero state
  # its solver meets log(0) in the gas potentials)
  an.gas.V.q: 1.6667e-05
  an.gas.S.q: 0.042492104978279856
  an.gas.m1.q: 7.311293783611232e-08
  an.gas.m2.q: 2.714227187326479e-06
  ca.gas.V.q: 1.6667e-05
  ca.gas.S.q: 0.04490389719459861
  ca.gas.m1.q: 1.1416930785132576e-06
  ca.gas.m2.q: 4.297372188415652e-06
  C_as.mass.q: 0.3943089274672397
  C_el.mass.q: 0.339162657386967
  C_cs.mass.q: 0.3961395496946866
  C_I1.mass.q: 5.8547597085264345
  C_I2.mass.q: 2.921988408133071
  ab.gas_ab.q: 12.71210632418367
  hx1.fluid_h.q: -5.783988032893917
  hx1.fluid_c.q: -5.632475778693556
  hx2.fluid_h.q: -141.8825541853817
  hx2.fluid_c.q: -68.46809825509345
  pi_ca.i: 0.0
  pi_ca.d: 0.0
  T_ca_m.y: 1081.3728442035272
  m_ex_s.y: 0.0002864366028621448
  m_fuel_s.y: 1.6668303657751379e-06
  m_air_s.y: 0.0002847697724959858
time: {end: 200.0, dt: 0.5}
solver: {method: Radau, rtol: 1.0e-8, atol: 1.0e-12}
record: [states, efforts, flows, signals]
