# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Radiation between two parallel grey surfaces as a 2-port R-field of a true bond graph
# (chapter Eq. 6.149–6.150): Q̇ = σ A (T_a⁴ − T_b⁴)/(1/ε_a + 1/ε_b − 1), with Ṡ_a = Q̇/T_a
# in at a and Ṡ_b = Q̇/T_b out at b (the chapter's R_rd1 between the solid anode and the
# interconnect). Energy conserving; entropy produced Q̇ (1/T_b − 1/T_a) ≥ 0, since Q̇
# has the sign of T_a − T_b.
#   port a: bond INTO the field,  port b: bond OUT of it
bgc: 1
model: radiation
description: Grey-body radiation 2-port R-field, Q̇ = σA(T_a⁴ − T_b⁴)/(1/ε_a + 1/ε_b − 1) (Eq. 6.149-6.150).
ports:
  a: {to: rf.a, description: "surface a (T_a, Ṡ_a): bond into the field"}
  b: {to: rf.b, description: "surface b (T_b, Ṡ_b): bond out of the field"}
parameters:
  sigma: {value: 5.670374419e-8, unit: W/(m^2*K^4), description: Stefan–Boltzmann constant, source: "CODATA 2018", latex: "\\sigma"}
  A:     {value: 0.01, unit: m^2, description: "radiating area A_c", source: "placeholder; override per use"}
  eps_a: {value: 0.8, unit: "1", description: emissivity of surface a, source: "placeholder; override per use", latex: "\\varepsilon_{a}"}
  eps_b: {value: 0.8, unit: "1", description: emissivity of surface b, source: "placeholder; override per use", latex: "\\varepsilon_{b}"}
signals:
  Q:     {type: function, expr: "sigma*A*(rf.a.e**4 - rf.b.e**4)/(1/eps_a + 1/eps_b - 1)", description: "radiated heat a → b [W]"}
  S_gen: {type: function, expr: "-rf.b.f - rf.a.f", description: "entropy produced, Ṡ_b − Ṡ_a [W/K]"}
elements:
  rf: {type: RF, ports: [a, b],
       flow: {a: "sigma*A*(e_a**4 - e_b**4)/((1/eps_a + 1/eps_b - 1)*e_a)",
              b: "-sigma*A*(e_a**4 - e_b**4)/((1/eps_a + 1/eps_b - 1)*e_b)"},
       description: "Eq. 6.149-6.150: entropy flows Q̇/T_a in and Q̇/T_b out"}
