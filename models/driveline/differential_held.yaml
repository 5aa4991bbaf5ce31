# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# The library bevel differential (models/lib/bevel_differential.yaml) with one side gear
# held (a flow source of zero speed on the right half-shaft, e.g. a locked brake) and the
# other wheel free: the case of the chapter's remark after Fig. 6.22. The carrier has an
# inertia (crown wheel and case) and a drive torque; Eq. 6.43 fixes its speed from the free
# wheel's, so the carrier inertia is in derivative causality (bgc reflects it onto the
# wheel): one state. Eq. 6.43 gives ω_1 = 2 ω_c, not ω_c as the text says.
bgc: 1
model: differential_held
description: Bevel differential with the right side gear held and the left wheel free.
parameters:
  J_c: {value: 0.05, unit: kg*m^2, description: carrier (case and crown wheel) inertia, source: "illustrative"}
  J_w: {value: 1.2, unit: kg*m^2, description: free wheel inertia, source: "illustrative passenger-car wheel, as models/lib/wheel.yaml"}
  b_w: {value: 0.5, unit: N*m*s/rad, description: viscous load on the free wheel, source: "illustrative"}
  w_hold: {value: 0.0, unit: rad/s, description: speed of the held side gear, source: "the held wheel"}
inputs:
  tau_c: {unit: N*m, default: 0, description: torque on the carrier}
instances:
  diff: {model: ../lib/bevel_differential.yaml}
elements:
  drive:  {type: Se, effort: tau_c, description: torque on the carrier}
  j_c:    {type: "1", description: carrier speed}
  case:   {type: I, inertia: J_c, description: carrier inertia}
  j_1:    {type: "1", description: free wheel speed}
  wheel1: {type: I, inertia: J_w, description: free wheel inertia}
  road1:  {type: R, resistance: b_w, description: viscous load of the free wheel}
  hold:   {type: Sf, flow: w_hold, description: "the held side gear (bond from the differential into it: it absorbs the reaction)"}
bonds:
  - drive -> j_c
  - j_c -> case
  - j_c -> diff.carrier
  - diff.left -> j_1
  - j_1 -> wheel1
  - j_1 -> road1
  - diff.right -> hold
