# yaml-language-server: $schema=../schemas/bgc-scenario.schema.json
# The quarter car under gravity, started at its static equilibrium instead of from
# unloaded springs (compare quarter_car_gravity_settle.yaml): the springs carry
# the weights, k_s q_s = m_s g and k_t q_t = (m_s + m_u) g. The initial values are
# expressions of the parameters (and the tyre's of the spring's), so they follow
# `--set ms=...`; `initial: steady` finds the same state numerically.
bgc: 1
scenario: quarter_car_gravity_static
model: quarter_car_gravity.yaml
description: At rest on its springs under gravity, road at rest; nothing moves.
inputs:
  v_road: 0
initial:
  spring.q: "ms*g/ks"
  tyre.q: "spring.q*ks/kt + mu*g/kt"
  body.p: 0
  wheel.p: 0
time: {end: 1.0, dt: 0.01}
# atol 1e-9: at rest the weights (2.7 kN) and spring forces cancel to rounding, about
# 1e-12 N; a smaller atol on the momenta would ask the solver to resolve that noise.
solver: {method: Radau, rtol: 1.0e-9, atol: 1.0e-9}
record: [states, efforts, flows, energies, inputs]
