# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Suspension corner (library submodel), §1.4, Fig. 6.6 (linear motion).
#
# A spring K and a damper D in parallel act on the relative velocity of the body's
# suspension reference point and the wheel centre, in body axes (x forward, y left,
# z up): the real suspension stiffness k_z and damping d_z in z, and much stiffer
# penalty springs k_pen and dampers d_pen in x and y, which stand for the links that
# keep the wheel from moving along and across the body (the chapter's constraint
# forces). The wheel turns freely about the axle: the angular motion of Fig. 6.6 is
# left to the wheel model (the body's omega port carries moments).
#
#   vb (3-vector 1-junction) -> n (0-junction) -> vw (wheel side);
#   n -> rel (1-junction, relative velocity vb - vw) -> K, D
#
# Ports (3-vector, body axes; power flows in at `body` and out at `wheel`):
#   body  — connect a corner of the body: `body.corner_fl -> susp_fl.body`;
#           flow = corner velocity, effort = suspension force along +x, +y, +z as the
#           body pushes on it (the force on the body is −effort).
#   wheel — connect the wheel centre (or a ground flow source): `susp_fl.wheel -> wheel.hub`.
#   travel — optional (may stay unconnected): the relative velocity body − wheel, for an
#           anti-roll bar on `.z` (its force then adds to the spring's; F_z leaves it out).
# Spring states K.x.q, K.y.q, K.z.q: extension of the corner (body relative to wheel),
# 0 at the unloaded length; K.z.q < 0 is compression.
# Signals F_x, F_y, F_z: the force the corner puts on the body (body axes); F_z > 0 holds
# the body up (the wheel's normal load for a tyre law).
bgc: 1
model: suspension_corner
description: "Suspension corner: real spring and damper in z, penalty spring and damper in x and y (3-vector ports body, wheel)"
ports:
  body:  {to: vb, description: "body side (suspension reference point), 3-vector, body axes"}
  wheel: {to: vw, description: "wheel side (wheel centre), 3-vector, body axes"}
  travel: {to: rel, description: "relative velocity body - wheel (3-vector; for an anti-roll bar on .z; may stay open)"}
parameters:
  k_z:   {value: 30000.0, unit: N/m, description: "suspension stiffness (z)", latex: "k_{s}",
          source: "illustrative passenger-car corner (ride frequency about 1.3 Hz with 375 kg)"}
  d_z:   {value: 3000.0, unit: N*s/m, description: "suspension damping (z)", latex: "d_{s}",
          source: "illustrative (damping ratio about 0.4)"}
  k_pen: {value: 1.0e+6, unit: N/m, description: "penalty stiffness of the constraint in x and y",
          source: "§1.4: much stiffer than k_z"}
  d_pen: {value: 2.0e+4, unit: N*s/m, description: "penalty damping of the constraint in x and y",
          source: "§1.4: much higher than d_z"}
elements:
  vb:  {type: "1", dim: 3, description: "body-side velocity"}
  vw:  {type: "1", dim: 3, description: "wheel-side velocity"}
  n:   {type: "0", dim: 3, description: "suspension force node"}
  rel: {type: "1", dim: 3, description: "relative velocity body - wheel"}
  K:   {type: C, dim: 3, stiffness: [k_pen, k_pen, k_z], description: "spring (penalty in x, y)"}
  D:   {type: R, dim: 3, resistance: [d_pen, d_pen, d_z], description: "damper (penalty in x, y)"}
bonds:
  - vb -> n
  - n -> vw
  - n -> rel
  - rel -> K
  - rel -> D
signals:
  F_x: {type: function, expr: "-(K.x.e + D.x.e)", description: "force on the body along x (body axes)"}
  F_y: {type: function, expr: "-(K.y.e + D.y.e)", description: "force on the body along y (body axes)"}
  F_z: {type: function, expr: "-(K.z.e + D.z.e)", description: "force on the body along z (body axes); > 0 holds it up"}
