# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Two solid bodies (thermal masses, Eq. 6.144) exchanging heat by conduction (Eq. 6.143)
# and by radiation (Eq. 6.149–6.150) in parallel, in a true bond graph (T, Ṡ). Isolated:
# the total energy m c T summed over both bodies is constant, and both fields produce
# entropy until the temperatures meet at the heat-capacity-weighted mean.
#   hot{th} <- 0_hot -> cond.a   cond.b -> 0_cold -> cold{th}
#              0_hot -> rad.a    rad.b  -> 0_cold
bgc: 1
model: heat_transfer_rig
description: Two thermal masses joined by a conduction and a radiation R-field (Eq. 6.143, 6.144, 6.149-6.150).
parameters:
  T_hot:  {value: 1173.15, unit: K, description: initial temperature of the hot body, source: "chosen for this example"}
  T_cold: {value: 973.15, unit: K, description: initial temperature of the cold body, source: "chosen for this example"}
instances:
  hot:  {model: ../lib/thermal_mass.yaml, parameters: {m: 0.2, c: 600.0, T_0: T_hot}}
  cold: {model: ../lib/thermal_mass.yaml, parameters: {m: 0.1, c: 450.0, T_0: T_cold}}
  cond: {model: ../lib/heat_conduction.yaml, parameters: {G: 0.5}}
  rad:  {model: ../lib/radiation.yaml, parameters: {A: 0.01, eps_a: 0.8, eps_b: 0.6}}
elements:
  j_hot:  {type: "0", description: "temperature of the hot body: entropy balance"}
  j_cold: {type: "0", description: "temperature of the cold body: entropy balance"}
bonds:
  - j_hot -> hot.th
  - j_hot -> cond.a
  - cond.b -> j_cold
  - j_hot -> rad.a
  - rad.b -> j_cold
  - j_cold -> cold.th
