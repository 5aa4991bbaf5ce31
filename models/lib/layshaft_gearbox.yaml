# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Single-lay-shaft gearbox (library submodel), chapter §1.9, Figs. 6.16-6.17 (after the
# chapter's ref. [28]): input shaft with gear 1, lay shaft with gears 2 and 3, output shaft
# with gear 4, all carried in a housing block that rolls on its mounts.
#
# Bond graph (power flows along the arrows when the engine drives):
#
#   input  -> 1_ω1{I:J_1}   -> 0 -> 1_ω1/b{R:R_i} <- engine   (0: ω_1 − ω_b, reaction on 1_ωb)
#   1_ω1/b -> TF:m_12 -> 0_12 -> 1_δ12{C:K_12 (backlash), MR:R_12}
#                         0_12 -> 1_ω23/b{R:R_23b} <- 0 <- 1_ω23{I:J_23}   (0: ω_23 − ω_b)
#   1_ω23/b -> TF:m_34 -> 0_34 -> 1_δ34{C:K_34 (backlash), MR:R_34}
#                         0_34 -> 1_ωo/b{R:R_o} <- 0 <- 1_ωo{I:J_o} -> output
#   1_ωb{I:J_b} -> 0 -> 1_ωb/body{C:K_b, R:R_b} ; 0 -> body
#
# Every "0" between an absolute shaft junction 1_ωk and the housing junction 1_ωb forms the
# relative speed ω_k − ω_b (flows ω_k = ω_b + (ω_k − ω_b)) and applies the same torque to the
# shaft and, as reaction, to the housing: the bearings (R_i, R_23b, R_o), the gear meshes and
# the engine torque (port `engine`) all react on the housing, which is what the chapter
# says ("The total reaction torque acting on the housing is summation of ..."). The chapter
# draws several copies of 1_ωb; here it is one junction.
#
# TF modulus sign convention. bgc's TF law is f_out = m·f_in, e_in = m·e_out. An external
# mesh reverses the sense of rotation and scales the speed by driver radius over driven
# radius, so the lay shaft's speed relative to the housing is −(r_1/r_2)(ω_1 − ω_b):
# m_12 = −r_1/r_2 and m_34 = −r_3/r_4. The chapter gives −r_2/r_1 for the first mesh, which
# is right only in the opposite convention f_in = m·f_out, and −r_3/r_4 for the second,
# which is right only in this one: the two moduli of §1.9 mix the two conventions (a typo in
# one of them). With the housing at rest the output turns at ω_o = (r_1 r_3)/(r_2 r_4)·ω_1,
# in the input's sense (two reversals).
#
# Gear mesh: stiffness and damping of each pair on the mesh deflection rate δ̇ (the speed of
# the driven gear that the driver imposes through the TF minus its actual speed, both
# relative to the housing, in the driven gear's coordinates). Backlash (total angular
# clearance β, in the driven gear's coordinates) is a dead-zone C, exact, not smoothed:
#   τ_mesh = K·(max(δ − β/2, 0) + min(δ + β/2, 0))   (zero for |δ| ≤ β/2)
# The law is continuous with a kink at the flanks; the adaptive implicit solver's step
# control resolves the kink (no events). The mesh damping acts only in contact and grows
# with the penetration over d_c (a Hunt-Crossley-like regularisation of the damper,
#   τ_d = R·δ̇·min(max(|δ| − β/2, 0)/d_c, 1)),
# so the mesh torque is continuous at contact (a Kelvin-Voigt damper would jump by R·δ̇ on
# impact) and exactly zero inside the gap: no torque is transmitted there.
#
# The chapter names the housing's roll stiffness and damping K_b, R_b (§1.9, Fig. 6.16) and
# the suspension of the housing on the body K_be, R_be (Fig. 6.17); both describe the
# housing mount, modelled once here (K_b, R_b, between the housing roll ω_b and the body
# roll at the `body` port).
#
#   port input  (1_ω1): input shaft, power IN; a clutch or shaft whose reaction is elsewhere
#   port engine (1_ω1/b): torque between input shaft and housing, power IN: an engine bolted
#               to the gearbox (its torque on the crank, its reaction on the block)
#   port output (1_ωo): output shaft, power OUT (to the propeller shaft)
#   port body   (1_ωbody): far end of the housing mount, power OUT (to the body roll, or to a
#               zero-speed source for a gearbox on a fixed bench)
# An unused port is left unconnected (its junction then passes no torque).
#
# Values: none are given in the chapter. Gear radii: module 3 mm, constant mesh 23:35 and a
# third-gear pair 28:33 (radii m·z/2; ratio 0.5576, i.e. 1.79:1, a plausible third gear).
# Mesh stiffness 5e5 N·m/rad: k_h ≈ 3.8e8 N/m (the spur pair of Kahraman & Singh, J. Sound
# Vib. 142 (1990)) at a 36 mm radius, rounded; mesh damping ratio ≈ 0.07 (same source);
# backlash 2 mrad (0.1 mm on a 50 mm radius, the range of passenger-car gearboxes). Housing
# mount: roll mode near 12 Hz with ζ ≈ 0.1 (powertrain mounts are tuned to 10-20 Hz roll).
# Inertias and bearing friction: illustrative orders for a passenger-car gearbox.
bgc: 1
model: layshaft_gearbox
description: Single-lay-shaft gearbox (§1.9, Figs. 6.16-6.17) with housing roll, mesh stiffness, damping and backlash; ports input, engine, output, body.
ports:
  input:  {to: j_1, description: "input shaft (power in)"}
  engine: {to: j_1b, description: "torque between input shaft and housing (an engine on the block; power in)"}
  output: {to: j_o, description: "output shaft (power out)"}
  body:   {to: j_body, description: "far end of the housing mount (power out)"}
parameters:
  r_1:  {value: 0.0345, unit: m, description: "pitch radius of gear 1 (input, 23 teeth, module 3 mm)", source: "illustrative choice (see header)"}
  r_2:  {value: 0.0525, unit: m, description: "pitch radius of gear 2 (lay shaft, 35 teeth)", source: "illustrative choice (see header)"}
  r_3:  {value: 0.042, unit: m, description: "pitch radius of gear 3 (lay shaft, 28 teeth)", source: "illustrative choice (see header)"}
  r_4:  {value: 0.0495, unit: m, description: "pitch radius of gear 4 (output, 33 teeth)", source: "illustrative choice (see header)"}
  J_1:  {value: 0.01, unit: kg*m^2, description: input shaft and gear 1 inertia, source: "illustrative"}
  J_23: {value: 0.015, unit: kg*m^2, description: lay shaft with gears 2 and 3, source: "illustrative"}
  J_o:  {value: 0.01, unit: kg*m^2, description: output shaft and gear 4 inertia, source: "illustrative"}
  J_b:  {value: 2.0, unit: kg*m^2, description: housing block roll inertia, source: "illustrative (a 40 kg housing, radius of gyration 0.22 m)"}
  K_12: {value: 5.0e5, unit: N*m/rad, description: "mesh stiffness of pair 1-2 (in gear 2 coordinates)",
         source: "k_h = 3.8e8 N/m (Kahraman & Singh, J. Sound Vib. 142, 1990) times r_2^2, rounded"}
  K_34: {value: 5.0e5, unit: N*m/rad, description: "mesh stiffness of pair 3-4 (in gear 4 coordinates)",
         source: "as K_12"}
  R_12: {value: 12.0, unit: N*m*s/rad, description: "mesh damping of pair 1-2 in contact",
         source: "damping ratio about 0.07 (Kahraman & Singh 1990) on K_12 and the lay-shaft inertia"}
  R_34: {value: 10.0, unit: N*m*s/rad, description: "mesh damping of pair 3-4 in contact",
         source: "damping ratio about 0.07 on K_34 and the output inertia"}
  beta_12: {value: 0.002, unit: rad, description: "total backlash of pair 1-2 (gear 2 coordinates)",
            source: "0.1 mm on a 50 mm radius, the usual range for passenger-car gears"}
  beta_34: {value: 0.002, unit: rad, description: "total backlash of pair 3-4 (gear 4 coordinates)",
            source: "as beta_12"}
  d_c:  {value: 1.0e-5, unit: rad, description: "penetration over which the mesh damping builds up (regularisation)",
         source: "modelling choice: small against the static mesh deflection (1e-4 rad at 50 N*m)"}
  R_i:  {value: 0.01, unit: N*m*s/rad, description: input shaft bearing friction, source: "illustrative"}
  R_23b: {value: 0.01, unit: N*m*s/rad, description: lay shaft bearing friction, source: "illustrative"}
  R_o:  {value: 0.01, unit: N*m*s/rad, description: output shaft bearing friction, source: "illustrative"}
  K_b:  {value: 1.2e4, unit: N*m/rad, description: housing mount roll stiffness, source: "roll mode near 12 Hz with J_b (illustrative)"}
  R_b:  {value: 30.0, unit: N*m*s/rad, description: housing mount roll damping, source: "damping ratio about 0.1 (illustrative)"}
signals:
  ratio: {type: function, expr: "r_1*r_3/(r_2*r_4)", description: "speed ratio omega_o/omega_1 with the housing at rest"}
  tau_housing: {type: function, expr: "mount.e + mount_damper.e", description: "torque the housing passes to its mount (reaction on the body)"}
elements:
  j_1:    {type: "1", description: input shaft speed ω_1}
  in_shaft: {type: I, inertia: J_1, description: input shaft and gear 1}
  j_b:    {type: "1", description: housing roll speed ω_b}
  housing: {type: I, inertia: J_b, description: housing block roll inertia}
  rel_1:  {type: "0", description: "ω_1 = ω_b + (ω_1 − ω_b); torque on the input shaft and its reaction on the housing"}
  j_1b:   {type: "1", description: input speed relative to the housing ω_1 − ω_b}
  bear_i: {type: R, resistance: R_i, description: input bearing friction}
  tf_12:  {type: TF, ratio: -r_1/r_2, description: "mesh 1-2: lay-shaft speed imposed by gear 1, −(r_1/r_2)(ω_1 − ω_b)"}
  j_m12:  {type: "0", description: "mesh torque of pair 1-2; flows: imposed = actual + deflection rate"}
  j_d12:  {type: "1", description: mesh 1-2 deflection rate}
  mesh_12: {type: C, effort: "K_12*(max(q - beta_12/2, 0) + min(q + beta_12/2, 0))", description: "mesh 1-2 stiffness with backlash (exact dead zone)"}
  damp_12: {type: MR, effort: "R_12*f*min(max(abs(mesh_12.q) - beta_12/2, 0)/d_c, 1)", description: "mesh 1-2 damping, in contact only"}
  j_23b:  {type: "1", description: lay shaft speed relative to the housing ω_23 − ω_b}
  bear_23: {type: R, resistance: R_23b, description: lay shaft bearing friction}
  rel_23: {type: "0", description: "ω_23 = ω_b + (ω_23 − ω_b)"}
  j_23:   {type: "1", description: lay shaft speed ω_23}
  lay:    {type: I, inertia: J_23, description: lay shaft with gears 2 and 3}
  tf_34:  {type: TF, ratio: -r_3/r_4, description: "mesh 3-4: output speed imposed by gear 3, −(r_3/r_4)(ω_23 − ω_b)"}
  j_m34:  {type: "0", description: mesh torque of pair 3-4}
  j_d34:  {type: "1", description: mesh 3-4 deflection rate}
  mesh_34: {type: C, effort: "K_34*(max(q - beta_34/2, 0) + min(q + beta_34/2, 0))", description: "mesh 3-4 stiffness with backlash (exact dead zone)"}
  damp_34: {type: MR, effort: "R_34*f*min(max(abs(mesh_34.q) - beta_34/2, 0)/d_c, 1)", description: "mesh 3-4 damping, in contact only"}
  j_ob:   {type: "1", description: output speed relative to the housing ω_o − ω_b}
  bear_o: {type: R, resistance: R_o, description: output bearing friction}
  rel_o:  {type: "0", description: "ω_o = ω_b + (ω_o − ω_b)"}
  j_o:    {type: "1", description: output shaft speed ω_o}
  out_shaft: {type: I, inertia: J_o, description: output shaft and gear 4}
  rel_m:  {type: "0", description: "ω_b = ω_body + (ω_b − ω_body): mount torque"}
  j_mnt:  {type: "1", description: housing roll relative to the body}
  mount:  {type: C, stiffness: K_b, description: housing mount roll stiffness}
  mount_damper: {type: R, resistance: R_b, description: housing mount roll damping}
  j_body: {type: "1", description: body roll speed at the mount}
bonds:
  - j_1 -> in_shaft
  - j_b -> housing
  - j_1 -> rel_1
  - rel_1 -> j_b
  - rel_1 -> j_1b
  - j_1b -> bear_i
  - j_1b -> tf_12.in
  - tf_12.out -> j_m12
  - j_m12 -> j_d12
  - j_d12 -> mesh_12
  - j_d12 -> damp_12
  - j_m12 -> j_23b
  - rel_23 -> j_23b
  - j_23 -> rel_23
  - rel_23 -> j_b
  - j_23 -> lay
  - j_23b -> bear_23
  - j_23b -> tf_34.in
  - tf_34.out -> j_m34
  - j_m34 -> j_d34
  - j_d34 -> mesh_34
  - j_d34 -> damp_34
  - j_m34 -> j_ob
  - rel_o -> j_ob
  - j_o -> rel_o
  - rel_o -> j_b
  - j_ob -> bear_o
  - j_o -> out_shaft
  - j_b -> rel_m
  - rel_m -> j_body
  - rel_m -> j_mnt
  - j_mnt -> mount
  - j_mnt -> mount_damper
