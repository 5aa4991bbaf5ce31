# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# The library 6-DOF body on four library suspension corners whose wheel sides are
# held at rest (ground): the body under gravity settles to the static corner loads,
# m g b/(2L) at each front corner and m g a/(2L) at each rear corner (L = a + b;
# left/right equal by symmetry). The rear springs are softer in the ratio a/b, so that
# front and rear deflect equally and the body sinks without pitching: the corner forces
# stay vertical and the split is exactly the lever rule (with equal springs the body
# pitches a little and the CG height h shifts the split by about h·theta/L).
bgc: 1
model: body_on_corners
description: "6-DOF body on four suspension corners with the wheel centres fixed (static corner loads)"
parameters:
  k_front: {value: 30000.0, unit: N/m, description: "front suspension stiffness", source: "illustrative"}
  k_rear:  {value: 25714.285714285714, unit: N/m, description: "rear suspension stiffness, k_front*a/b",
            source: "equal static deflection front and rear (a = 1.2 m, b = 1.4 m of the body)"}
instances:
  body: {model: ../lib/rigid_body_6dof.yaml}
  susp_fl: {model: ../lib/suspension_corner.yaml, parameters: {k_z: k_front}}
  susp_fr: {model: ../lib/suspension_corner.yaml, parameters: {k_z: k_front}}
  susp_rl: {model: ../lib/suspension_corner.yaml, parameters: {k_z: k_rear}}
  susp_rr: {model: ../lib/suspension_corner.yaml, parameters: {k_z: k_rear}}
elements:
  ground_fl: {type: Sf, dim: 3, flow: 0, description: "wheel centre at rest"}
  ground_fr: {type: Sf, dim: 3, flow: 0}
  ground_rl: {type: Sf, dim: 3, flow: 0}
  ground_rr: {type: Sf, dim: 3, flow: 0}
  no_force:  {type: Se, dim: 3, effort: 0}
  no_moment: {type: Se, dim: 3, effort: 0}
bonds:
  - body.corner_fl -> susp_fl.body
  - body.corner_fr -> susp_fr.body
  - body.corner_rl -> susp_rl.body
  - body.corner_rr -> susp_rr.body
  - susp_fl.wheel -> ground_fl
  - susp_fr.wheel -> ground_fr
  - susp_rl.wheel -> ground_rl
  - susp_rr.wheel -> ground_rr
  - no_force -> body.cg
  - no_moment -> body.omega
