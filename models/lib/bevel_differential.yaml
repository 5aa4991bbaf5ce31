# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Bevel-gear differential (library submodel), chapter §1.10, Eq. 6.43, Figs. 6.21-6.22,
# with the optional limited-slip clutch that §1.10 describes in words.
#
# Kinematics (Eq. 6.43, side gears of radii r_1, r_2, carrier speed ω_c):
#   (ω_1 − ω_c)/(ω_c − ω_2) = r_2/r_1   <=>   r_1 ω_1 + r_2 ω_2 = (r_1 + r_2) ω_c
# and for equal side gears (r_1 = r_2, "most differentials", Fig. 6.22) ω_1 + ω_2 = 2 ω_c.
# The carrier junction feeds a 0-junction (common effort τ_0 = the carrier torque) from
# which two TFs of modulus (r_1 + r_2)/r_k lead to the side-gear shafts (bgc's TF law:
# e_in = m·e_out, f_out = m·f_in):
#
#   carrier -> 1_c -> 0_τ -> TF:(r1+r2)/r1 -> 1_1 (left)
#                         -> TF:(r1+r2)/r2 -> 1_2 (right)
#   1_1 -> 0_cl -> 1_c,  0_cl -> R:clutch          (limited-slip clutch, side gear 1 to carrier)
#
# so ω_c = r_1 ω_1/(r_1 + r_2) + r_2 ω_2/(r_1 + r_2) and the side-gear torques are
# τ_1 = r_1 τ_c/(r_1 + r_2), τ_2 = r_2 τ_c/(r_1 + r_2): half the carrier torque each for
# equal gears. The open differential is lossless.
#
# A note on the chapter's text (§1.10, after Fig. 6.22): it says that when one wheel is
# free the other "does not spin and the slipping wheel spins at the same speed as that of
# the input shaft". Eq. 6.43 says otherwise: with one side gear at rest (ω_2 = 0) the other
# turns at ω_1 = 2 ω_c (equal gears), twice the carrier (input) speed. The statement would
# hold only if "input shaft" meant a shaft geared up 2:1 from the carrier. The model follows
# Eq. 6.43 (tests/validation/test_driveline_differential.py checks ω_1 = 2 ω_c with ω_2 = 0).
#
# Limited slip (§1.10: "if any wheel slips beyond a threshold value, the corresponding bevel
# gear in the differential is clutched to the carrier"): a friction clutch between side gear
# 1 and the case, on the relative speed Δω = ω_1 − ω_c = r_2 (ω_1 − ω_2)/(r_1 + r_2). Its
# torque is a regularised Coulomb law that engages only above the slip threshold w_th,
#   τ_cl = T_lsd · tanh(max(|Δω| − w_th, 0)/w_eps) · sign(Δω),
# continuous (zero inside |Δω| ≤ w_th, T_lsd once |Δω| − w_th ≫ w_eps), so the solver needs
# no events; its power τ_cl·Δω ≥ 0 is dissipated. T_lsd = 0 (the default) is the open
# differential; the chapter gives no clutch values, so T_lsd, w_th, w_eps are choices.
#
#   port carrier (1-junction j_c, carrier/crown-wheel speed ω_c): power IN (from the final drive)
#   port left    (1-junction j_1, side gear 1 / left half-shaft ω_1): power OUT to the wheel
#   port right   (1-junction j_2, side gear 2 / right half-shaft ω_2): power OUT to the wheel
# The final-drive (pinion/crown) ratio is not part of this submodel: put a TF before `carrier`.
# Causality: with wheel inertias on left and right, the carrier speed follows from them and
# the carrier port must receive a torque (a shaft compliance, a torque source, or an inertia,
# which then is in derivative causality and is reflected onto the wheels).
bgc: 1
model: bevel_differential
description: Bevel-gear differential (§1.10, Eq. 6.43) with an optional limited-slip clutch; ports carrier (in), left, right (out).
ports:
  carrier: {to: j_c, description: "differential case / crown wheel (power in)"}
  left:    {to: j_1, description: "side gear 1, left half-shaft (power out)"}
  right:   {to: j_2, description: "side gear 2, right half-shaft (power out)"}
parameters:
  r_1:   {value: 1.0, unit: "1", description: "pitch radius of side gear 1 (only r_1/r_2 matters)",
          source: "equal side gears, the usual case (§1.10, Fig. 6.22)"}
  r_2:   {value: 1.0, unit: "1", description: "pitch radius of side gear 2 (only r_1/r_2 matters)",
          source: "equal side gears, the usual case (§1.10, Fig. 6.22)"}
  T_lsd: {value: 0.0, unit: N*m, description: "limited-slip clutch torque capacity (0: open differential)",
          source: "modelling choice; §1.10 describes the clutch in words only (a plate-type LSD holds a few hundred N*m)"}
  w_th:  {value: 2.0, unit: rad/s, description: "slip threshold |omega_1 - omega_c| above which the clutch engages",
          source: "modelling choice (§1.10 names a threshold but no value)"}
  w_eps: {value: 0.5, unit: rad/s, description: "regularisation of the clutch's Coulomb law above the threshold",
          source: "modelling choice (smooth engagement, no events)"}
elements:
  j_c:    {type: "1", description: carrier speed ω_c}
  j_0:    {type: "0", description: "carrier torque τ_0 (common effort); ω_c = r_1 ω_1/(r_1+r_2) + r_2 ω_2/(r_1+r_2)"}
  tf_1:   {type: TF, ratio: (r_1 + r_2)/r_1, description: "to side gear 1: ω_1 = (r_1+r_2)/r_1 times its share; τ_1 = r_1 τ_0/(r_1+r_2)"}
  tf_2:   {type: TF, ratio: (r_1 + r_2)/r_2, description: "to side gear 2: τ_2 = r_2 τ_0/(r_1+r_2)"}
  j_1:    {type: "1", description: side gear 1 speed ω_1}
  j_2:    {type: "1", description: side gear 2 speed ω_2}
  j_cl:   {type: "0", description: "clutch torque (common effort) between side gear 1 and the case; flow ω_1 − ω_c"}
  clutch: {type: R, effort: "T_lsd*tanh(max(abs(f) - w_th, 0)/w_eps)*sign(f)",
           description: "limited-slip clutch: engages above the slip threshold (0 for the open differential)"}
bonds:
  - j_c -> j_0
  - j_0 -> tf_1.in
  - tf_1.out -> j_1
  - j_0 -> tf_2.in
  - tf_2.out -> j_2
  - j_1 -> j_cl
  - j_cl -> j_c
  - j_cl -> clutch
