# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Shift system of an automatic transmission with range clutches and a dog actuator
# (library submodel), chapter §1.13.2, Figs. 6.30-6.31 (after the chapter's ref. [28]):
# the transmission's input (turbine side, "up") and output ("down") inertias as a 2-port
# I-field without cross-coupling, the low (1st), high (4th, direct) and reverse range
# clutches as modulated R elements in series with their gear-ratio TFs, and the 2nd and 3rd
# gears engaged by the dog actuator through TFs whose moduli are switched by the dog position
# (zero when the dog does not engage that gear), each with gear-mesh stiffness and damping so
# that the I-field keeps integral causality.
#
#   input -> 1_u ;  1_d -> output ;  1_u -> IF.u, 1_d -> IF.d   (IF: diag(J_u, J_d))
#   range clutch k (low, high, rev):  1_u -> 0_k{MR:clutch_k} -> TF:n_k -> 1_d
#   dog gear g (2nd, 3rd):  1_u -> MTF:μ_ug -> 0_g <- MTF:μ_dg <- 1_d ;  0_g -> 1_δg{C:K_g, R:R_g}
#
# TF convention (bgc): f_out = n·f_in, e_in = n·e_out. A clutch path's TF takes the clutch's
# driven half to the output: n_k = ω_d/ω_driven, the speed ratio of that gear (reverse < 0);
# the clutch's slip is ω_u − ω_d/n_k. The dog gears: μ_ug = n_g·s_g and μ_dg = −s_g, with
# s_g = 1 while the dog engages gear g and 0 otherwise (the discrete input `dog`: −1 = 2nd,
# 0 = neutral, +1 = 3rd), so that the mesh deflection rate is δ̇_g = s_g·(n_g·ω_u − ω_d): the
# speed the input imposes on the output through the gear minus the output's speed. When the
# dog leaves gear g both moduli are zero: the mesh is cut off from both shafts and passes no
# torque; its deflection is frozen (a free gear pair carries no load, so it was unloaded
# when the clutch upstream had opened — the shift sequence of the user sees to that). The
# switching is instantaneous (events of the user set `dog`): engaging a gear whose two sides
# turn at different speeds loads the mesh spring at once, the dog clash, which the mesh
# damping and the input side's slip (a clutch or the torque converter upstream) absorb.
#
# Range clutches: wet multi-plate, T = n_f·μ_c·r_m·N_k·tanh(slip/w_c), the clamp forces N_k
# inputs (bind them to clutch_pressure_valve instances' N_clamp, §1.13.1).
#
#   port input  (1_u): transmission input shaft, power IN (from a launch clutch or turbine)
#   port output (1_d): transmission output shaft, power OUT (to the propeller shaft)
#
# Values: none in the chapter. Ratios (estimates of a four-speed automatic's spread): 1st
# 2.80, 2nd 1.55, 3rd 1.35, 4th 1.00 (direct), reverse 2.90; the mesh stiffness is of the
# order of models/lib/layshaft_gearbox.yaml's (cited there) with shaft twist in series.
bgc: 1
model: dog_clutch_shift
description: >
  Automatic-transmission shift system (§1.13.2, Fig. 6.31): 2-port I-field of the input and
  output inertias, low, high and reverse range clutches (MR, clamp forces as inputs) with
  their ratio TFs, and 2nd/3rd gears engaged by a dog whose position switches the TF moduli
  (zero when disengaged), with gear-mesh stiffness and damping.
ports:
  input:  {to: j_u, description: "input shaft, power in"}
  output: {to: j_d, description: "output shaft, power out"}
parameters:
  J_u:   {value: 0.05, unit: kg*m^2, description: "input-side inertia (input shaft, clutch drums, gears)", source: "estimate"}
  J_d:   {value: 0.08, unit: kg*m^2, description: "output-side inertia (output shaft, gears)", source: "estimate"}
  n_low: {value: 0.35714285714285715, unit: "1", description: "1st gear speed ratio ω_d/ω_u (1/2.80)", source: "estimate: four-speed automatic 1st gear 2.80"}
  n_2:   {value: 0.6451612903225806, unit: "1", description: "2nd gear speed ratio (1/1.55)", source: "estimate: four-speed automatic 2nd gear 1.55"}
  n_3:   {value: 0.7407407407407407, unit: "1", description: "3rd gear speed ratio (1/1.35)", source: "estimate: 3rd gear 1.35"}
  n_high: {value: 1.0, unit: "1", description: "4th gear, direct drive", source: "direct drive"}
  n_rev: {value: -0.3448275862068966, unit: "1", description: "reverse speed ratio (−1/2.90)", source: "estimate: reverse 2.90"}
  K_m:   {value: 5.0e4, unit: N*m/rad, description: "mesh (and lay-shaft) torsional stiffness of the dog gears, at the output", source: "estimate: mesh stiffness of models/lib/layshaft_gearbox.yaml with the shaft twist in series"}
  R_m:   {value: 30.0, unit: N*m*s/rad, description: "mesh damping of the dog gears, at the output", source: "estimate: damping ratio about 0.2 against the input inertia"}
  n_f:   {value: 6.0, unit: "1", description: friction faces per range clutch, source: "estimate: three plates"}
  mu_c:  {value: 0.12, unit: "1", description: wet friction coefficient, source: "estimate: 0.10-0.15 paper on steel in ATF"}
  r_m:   {value: 0.065, unit: m, description: mean friction radius of the range clutches, source: "estimate"}
  w_c:   {value: 0.5, unit: rad/s, description: "clutch regularisation tanh(slip/w_c)", source: "modelling choice"}
inputs:
  dog:    {unit: "1", default: -1, description: "dog position: −1 engages 2nd, 0 neutral, +1 engages 3rd"}
  N_low:  {unit: N, default: 0, description: low (1st) clutch clamp force}
  N_high: {unit: N, default: 0, description: high (4th) clutch clamp force}
  N_rev:  {unit: N, default: 0, description: reverse clutch clamp force}
signals:
  s_2: {type: function, expr: "if_(dog < -0.5, 1, 0)", description: "1 while the dog engages 2nd"}
  s_3: {type: function, expr: "if_(dog > 0.5, 1, 0)", description: "1 while the dog engages 3rd"}
elements:
  j_u:     {type: "1", description: input shaft speed ω_u}
  j_d:     {type: "1", description: output shaft speed ω_d}
  shafts:  {type: IF, ports: [u, d], mass_matrix: [[J_u, 0], [0, J_d]], description: "input and output inertias, no cross-coupling (§1.13.2)"}
  j_low:   {type: "0", description: "low clutch torque; ω_u = slip + ω_d/n_low"}
  c_low:   {type: MR, effort: "n_f*mu_c*r_m*max(N_low, 0)*tanh(f/w_c)", description: low range clutch}
  tf_low:  {type: TF, ratio: n_low, description: 1st gear}
  j_high:  {type: "0", description: "high clutch torque"}
  c_high:  {type: MR, effort: "n_f*mu_c*r_m*max(N_high, 0)*tanh(f/w_c)", description: high range clutch}
  tf_high: {type: TF, ratio: n_high, description: 4th gear (direct)}
  j_rev:   {type: "0", description: "reverse clutch torque"}
  c_rev:   {type: MR, effort: "n_f*mu_c*r_m*max(N_rev, 0)*tanh(f/w_c)", description: reverse clutch}
  tf_rev:  {type: TF, ratio: n_rev, description: reverse gear}
  mu_u2:   {type: MTF, ratio: "n_2*s_2", description: "2nd gear, input side, switched by the dog"}
  mu_d2:   {type: MTF, ratio: "-s_2", description: "2nd gear, output side, switched by the dog"}
  j_m2:    {type: "0", description: "2nd gear mesh torque"}
  j_dl2:   {type: "1", description: 2nd gear mesh deflection rate}
  mesh_2:  {type: C, stiffness: K_m, description: 2nd gear mesh stiffness}
  mesh_2r: {type: R, resistance: R_m, description: 2nd gear mesh damping}
  mu_u3:   {type: MTF, ratio: "n_3*s_3", description: "3rd gear, input side, switched by the dog"}
  mu_d3:   {type: MTF, ratio: "-s_3", description: "3rd gear, output side, switched by the dog"}
  j_m3:    {type: "0", description: "3rd gear mesh torque"}
  j_dl3:   {type: "1", description: 3rd gear mesh deflection rate}
  mesh_3:  {type: C, stiffness: K_m, description: 3rd gear mesh stiffness}
  mesh_3r: {type: R, resistance: R_m, description: 3rd gear mesh damping}
bonds:
  - j_u -> shafts.u
  - j_d -> shafts.d
  - j_u -> j_low
  - j_low -> c_low
  - j_low -> tf_low.in
  - tf_low.out -> j_d
  - j_u -> j_high
  - j_high -> c_high
  - j_high -> tf_high.in
  - tf_high.out -> j_d
  - j_u -> j_rev
  - j_rev -> c_rev
  - j_rev -> tf_rev.in
  - tf_rev.out -> j_d
  - j_u -> mu_u2.in
  - mu_u2.out -> j_m2
  - j_d -> mu_d2.in
  - mu_d2.out -> j_m2
  - j_m2 -> j_dl2
  - j_dl2 -> mesh_2
  - j_dl2 -> mesh_2r
  - j_u -> mu_u3.in
  - mu_u3.out -> j_m3
  - j_d -> mu_d3.in
  - mu_d3.out -> j_m3
  - j_m3 -> j_dl3
  - j_dl3 -> mesh_3
  - j_dl3 -> mesh_3r
