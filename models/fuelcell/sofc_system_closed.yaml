# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Closed-loop response of the SOFC system (§9.6, Fig. 6.106): the load steps of
# sofc_system_open with the PI loop on the cathode gas temperature acting on both cathode
# valves: the air flow is cut at the lower current and the temperature comes back to its
# set point. Measured: T_ca within −0.37/+1.88 K of the set point after the first step
# and −0.90/+0.17 K after the second, back within 0.04 K before 2000 s and at 4000 s
# (PI output +0.050 at 80 A, +0.025 at 90 A; OU 0.118 and 0.122, 0.114 at its lowest); FU 0.79999; the
# anode − cathode pressure difference at most 3.3 Pa (the chapter reports about 62 Pa
# with its isentropic-nozzle valves).
bgc: 1
scenario: sofc_system_closed
model: sofc_system.yaml
description: Load current 100 A -> 80 A at 500 s -> 90 A at 2000 s, feedforward plus PI on the cathode gas temperature (closed loop, Fig. 6.106).
parameters:
  closed_loop: 1.0
inputs:
  i_load: {type: table, time: [0.0, 500.0, 500.01, 2000.0, 2000.01], value: [100.0, 100.0, 80.0, 80.0, 90.0]}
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
time: {end: 4000.0, dt: 5.0}
solver: {method: Radau, rtol: 1.0e-8, atol: 1.0e-12}
record: [states, efforts, flows, signals]
