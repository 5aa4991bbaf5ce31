# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Free rigid body: the library 6-DOF body with gravity and drag switched off and
# nothing at its corners (zero force), so that no external force or moment acts:
# kinetic energy and the angular momentum are conserved, and a spin about the
# principal axis of intermediate inertia (y: Jx < Jy < Jz) is unstable.
bgc: 1
model: free_rigid_body
description: "Torque-free 6-DOF body (library rigid_body_6dof with g = 0, no drag, free corners)"
instances:
  body: {model: ../lib/rigid_body_6dof.yaml, parameters: {g: 0, CdA: 0}}
elements:
  free_fl: {type: Se, dim: 3, effort: 0, description: "free corner (no force)"}
  free_fr: {type: Se, dim: 3, effort: 0}
  free_rl: {type: Se, dim: 3, effort: 0}
  free_rr: {type: Se, dim: 3, effort: 0}
  no_force:  {type: Se, dim: 3, effort: 0, description: "no force at the centre of mass"}
  no_moment: {type: Se, dim: 3, effort: 0, description: "no moment"}
bonds:
  - body.corner_fl -> free_fl
  - body.corner_fr -> free_fr
  - body.corner_rl -> free_rl
  - body.corner_rr -> free_rr
  - no_force -> body.cg
  - no_moment -> body.omega
