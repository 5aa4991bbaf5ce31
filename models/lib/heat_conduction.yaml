# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Heat conduction or convection between two bodies as a 2-port R-field of a true bond
# graph (chapter Eq. 6.143): heat Q̇ = G (T_a − T_b) with the conductance G = λ A (a
# convective coefficient times area, or k A/L for conduction), entering at the entropy
# flow Ṡ_a = Q̇/T_a and leaving at Ṡ_b = Q̇/T_b.
#   port a: bond INTO the field (from body a),  port b: bond OUT of it (to body b)
# Power T_a Ṡ_a = T_b Ṡ_b = Q̇: the field conserves energy; it produces entropy
# Ṡ_b − Ṡ_a = G (T_a − T_b)²/(T_a T_b) ≥ 0 for every pair of temperatures.
bgc: 1
model: heat_conduction
description: Conduction/convection 2-port R-field, Q̇ = G (T_a − T_b), Ṡ = Q̇/T at each side (Eq. 6.143).
ports:
  a: {to: rf.a, description: "side a (T_a, Ṡ_a): bond into the field"}
  b: {to: rf.b, description: "side b (T_b, Ṡ_b): bond out of the field"}
parameters:
  G: {value: 1.0, unit: W/K, description: "thermal conductance λ A", source: "placeholder; override per use"}
signals:
  Q:     {type: function, expr: "G*(rf.a.e - rf.b.e)", description: "heat flow a → b [W]"}
  S_gen: {type: function, expr: "-rf.b.f - rf.a.f", description: "entropy produced, Ṡ_b − Ṡ_a [W/K]"}
elements:
  rf: {type: RF, ports: [a, b],
       flow: {a: "G*(e_a - e_b)/e_a", b: "-G*(e_a - e_b)/e_b"},
       description: "Eq. 6.143: Ṡ_a = G (T_a − T_b)/T_a in, Ṡ_b = G (T_a − T_b)/T_b out"}
