# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Power-split device (library submodel), chapter §7.2, Eq. 6.90-6.94, Fig. 6.80: a
# planetary gear set whose sun, ring and carrier ("arm") shafts meet at one 0-junction
# through three transformers. Eq. 6.92 (Willis, from the relative speeds of Eq. 6.90-6.91)
#   (ω_s − ω_a)/(ω_r − ω_a) = −N_r/N_s   <=>   N_s ω_s + N_r ω_r = (N_s + N_r) ω_a
# with the meshing condition N_s + 2 N_p = N_r (Eq. 6.93) and the form factor n = N_s/N_p
# becomes Eq. 6.94,
#   n ω_s + (2 + n) ω_r − 2 (1 + n) ω_a = 0.
# Bond graph (Fig. 6.80): the junction's flows are the shaft speeds scaled by TFs of
# modulus n (sun), 2 + n (ring) and −2(1 + n) (carrier):
#
#   sun   -> TF:n        -> 0_τ  <- TF:2+n <- ring
#                            ^
#   carrier -> TF:−2(1+n) ---+
#
# bgc's TF law is e_in = m·e_out, f_out = m·f_in. All three ports take power IN (draw the
# bonds towards the device); the sum of the flows into 0_τ is Eq. 6.94. The carrier's
# modulus carries the minus sign because its bond also points into the junction: with
# Fig. 6.80's positive 2(1 + n) the carrier bond must leave the junction instead. With the
# common effort τ_0 of 0_τ the torques the shafts apply to the device (power-in sense) are
#   τ_s = n τ_0,   τ_r = (2 + n) τ_0,   τ_a = −2(1 + n) τ_0,
# i.e. τ_s : τ_r : τ_a = n : (2 + n) : −2(1 + n); the device stores and dissipates nothing,
# τ_s ω_s + τ_r ω_r + τ_a ω_a = τ_0·(Eq. 6.94) = 0. Planet inertia and mesh losses are
# neglected (as the chapter's reduced model does); shaft inertias and friction belong to
# the user's shafts.
#
#   port sun     (tf_s.in): power IN when the sun shaft drives the device (MG1 motoring)
#   port ring    (tf_r.in): power IN when the ring drives it (a driven load has negative power)
#   port carrier (tf_a.in): power IN when the carrier drives it (the engine)
#
# Causality: the junction needs exactly one bond that imposes the torque τ_0. With inertias
# on all three shafts one of them is in derivative causality (its speed follows from the
# other two); bgc eliminates it and reflects its inertia onto the others.
#
# Values: the power-split planetary of the Toyota Prius (third generation, P410 transaxle),
# sun 30 and ring 78 teeth, as quoted from Toyota's New Car Features document on
# priuschat.com (the same set as the library's models/drivetrain/planetary_gear.yaml; the
# second-generation THS II uses the same 30/78 pair). Eq. 6.93 then gives N_p = 24, the
# default set of the issue. The published pinion has 23 teeth (30 + 2·23 = 76 ≠ 78: the
# gears are profile-shifted, and Eq. 6.93 holds for the operating pitch circles rather than
# the tooth counts). Eq. 6.94 depends only on N_r/N_s once N_p is taken from Eq. 6.93, so
# N_p = (N_r − N_s)/2 is used here, and it is a derived parameter, not an independent one.
bgc: 1
model: power_split_device
description: Power-split planetary gear (§7.2, Eq. 6.94, Fig. 6.80), massless and lossless; ports sun, ring, carrier (power in at each).
ports:
  sun:     {to: tf_s.in, description: "sun gear shaft (MG1 in the Toyota hybrid); power in"}
  ring:    {to: tf_r.in, description: "ring gear shaft (MG2 and the final drive); power in"}
  carrier: {to: tf_a.in, description: "planet carrier (arm) shaft (the engine); power in"}
parameters:
  N_s: {value: 30, unit: "1", description: teeth of the sun gear,
        source: "Toyota Prius power-split planetary: sun 30 teeth (Toyota New Car Features, as quoted on priuschat.com)"}
  N_r: {value: 78, unit: "1", description: teeth of the ring gear,
        source: "Toyota Prius power-split planetary: ring 78 teeth (Toyota New Car Features, as quoted on priuschat.com)"}
signals:
  N_p:   {type: function, expr: "(N_r - N_s)/2", description: "planet teeth from the meshing condition N_s + 2 N_p = N_r (Eq. 6.93): 24"}
  n_ff:  {type: function, expr: "2*N_s/(N_r - N_s)", description: "form factor n = N_s/N_p (§7.2): 1.25"}
elements:
  tf_s: {type: TF, ratio: "2*N_s/(N_r - N_s)", description: "sun: flow n ω_s into the junction, τ_s = n τ_0"}
  tf_r: {type: TF, ratio: "2 + 2*N_s/(N_r - N_s)", description: "ring: flow (2 + n) ω_r into the junction, τ_r = (2 + n) τ_0"}
  tf_a: {type: TF, ratio: "-2*(1 + 2*N_s/(N_r - N_s))", description: "carrier: flow −2(1 + n) ω_a into the junction, τ_a = −2(1 + n) τ_0"}
  j_0:  {type: "0", description: "common effort τ_0; the flows sum to Eq. 6.94"}
bonds:
  - tf_s.out -> j_0
  - tf_r.out -> j_0
  - tf_a.out -> j_0
