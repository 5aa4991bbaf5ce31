# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Ackermann steering (library submodel, chapter §1.6, Fig. 6.8, Eq. 6.12-6.13):
#
#   port steering_wheel  1_sw{I: handwheel (J_st)} -> TF:ratio -> 1_st -> MTF:mtf_l -> 1_l  port left
#                                                                      -> MTF:mtf_r -> 1_r  port right
#
#   port steering_wheel (1-junction j_sw: steering-wheel angular speed, driver torque):
#        power flows IN here (`- driver -> steer.steering_wheel`)
#   port left, right    (1-junctions j_l, j_r: road-wheel steer rates about the kingpins,
#        aligning torques): power flows OUT here (`- steer.left -> load`)
#
# Angles are positive for a LEFT turn (counter-clockwise seen from above, z up), so the
# left wheel is the inner one for positive angles. The steering ratio TF turns the
# steering-wheel rate into the rate of the central (bicycle-model) steering angle,
# θ̇_st = θ̇_sw / n_st. The two MTFs carry θ̇_st to the wheels with the moduli of
# Eq. 6.12 and 6.13, written with the angles integrated by the model (signals theta_st,
# theta_l, theta_r: ∫ of the flows at 1_st, 1_l, 1_r; they start at 0, straight ahead):
#
#   θ̇_l = [L cos²θ_l + c tanθ_l cos²θ_l] / [L cos²θ_st − c tanθ_st cos²θ_st] · θ̇_st   (6.12)
#   θ̇_r = [L cos²θ_r − c tanθ_r cos²θ_r] / [L cos²θ_st + c tanθ_st cos²θ_st] · θ̇_st   (6.13)
#
# with L = a + b (wheelbase) and c the half track. tanθ·cos²θ is written sinθ·cosθ, which
# is the same and finite everywhere. Integrating them from straight ahead gives exactly the
# Ackermann geometry (turning centre on the rear-axle line):
#   cot θ_l = cot θ_st − c/L,  cot θ_r = cot θ_st + c/L,
#   i.e. tan θ = L tan θ_st / (L ∓ c tan θ_st)  (− left/inner, + right/outer);
# differentiating the first, θ̇_l/sin²θ_l = θ̇_st/sin²θ_st, which is Eq. 6.12.
#
# Typo in the chapter: the left-hand side of Eq. 6.12 is printed θ̇₁ (subscript one); it is
# the LEFT wheel's rate θ̇_l (its right-hand side is in θ_l), the counterpart of θ̇_r in 6.13.
#
# Torque: each MTF's effort relation is the transpose of its flow relation, so the
# steering-wheel torque balances n_st⁻¹(μ_l M_l + μ_r M_r) (virtual work), with M_l, M_r
# the aligning torques at the ports.
#
# Causality: the steering-wheel inertia fixes the flows of the whole chain, so loads at
# `left` and `right` must accept a flow (C, R, or a source of effort). A wheel with its own
# steer inertia there is rigidly coupled to J_st and takes derivative causality.
bgc: 1
model: ackermann_steering
description: >
  Steering wheel inertia, steering ratio and the two Ackermann MTFs of Eq. 6.12-6.13 whose
  moduli use the integrated wheel angles; ports steering_wheel (driver), left and right
  (road-wheel steer axes).
ports:
  steering_wheel: {to: j_sw, description: "steering wheel (effort: driver torque, flow: angular speed); power in"}
  left:  {to: j_l, description: "left road wheel about its kingpin (effort: torque, flow: steer rate); power out"}
  right: {to: j_r, description: "right road wheel about its kingpin (effort: torque, flow: steer rate); power out"}
parameters:
  J_st: {value: 0.046, unit: kg*m^2, description: "rotary inertia of the steering wheel and column (J_st of Fig. 6.8)",
         source: "J_c = 0.046 kg m^2 in Table 4 of Chen et al., 'Parallel Distributed Compensation/H-infinity Control of Lane-keeping System Based on the Takagi-Sugeno Fuzzy Model', Chinese Journal of Mechanical Engineering 33 (2020), doi:10.1186/s10033-020-00477-9",
         latex: "J_{st}"}
  n_st: {value: 25.0, unit: "1", description: "steering ratio, steering-wheel angle / central road-wheel angle",
         source: "§1.15.2 of the chapter (25:1)", latex: "n_{st}"}
  L:    {value: 2.637, unit: m, description: "wheelbase a + b",
         source: "Volkswagen Golf VII (2012) manufacturer data, 2637 mm; the chapter's vehicle data (its ref. [6]) are lost"}
  c:    {value: 0.7, unit: m, description: half track width, source: "§1.15.1 of the chapter (c = 0.7 m)"}
elements:
  j_sw:   {type: "1", description: steering-wheel angular speed}
  handwheel: {type: I, inertia: J_st, description: "steering wheel and column inertia (state: angular momentum)"}
  ratio:  {type: TF, ratio: 1 / n_st,
           description: "steering ratio: central steer rate = steering-wheel rate / n_st, torque x n_st"}
  j_st:   {type: "1", description: "central (bicycle-model) steering rate"}
  mtf_l:  {type: MTF,
           ratio: "(L*cos(theta_l)**2 + c*sin(theta_l)*cos(theta_l)) / (L*cos(theta_st)**2 - c*sin(theta_st)*cos(theta_st))",
           description: "Eq. 6.12: left (inner in a left turn) wheel rate from the central steer rate"}
  mtf_r:  {type: MTF,
           ratio: "(L*cos(theta_r)**2 - c*sin(theta_r)*cos(theta_r)) / (L*cos(theta_st)**2 + c*sin(theta_st)*cos(theta_st))",
           description: "Eq. 6.13: right (outer in a left turn) wheel rate from the central steer rate"}
  j_l:    {type: "1", description: left wheel steer rate}
  j_r:    {type: "1", description: right wheel steer rate}
signals:
  theta_st: {type: integrator, input: "ratio.out.f", description: "central steering angle θ_st [rad]"}
  theta_l:  {type: integrator, input: "mtf_l.out.f", description: "left road-wheel angle θ_l [rad]"}
  theta_r:  {type: integrator, input: "mtf_r.out.f", description: "right road-wheel angle θ_r [rad]"}
bonds:
  - j_sw -> handwheel
  - j_sw -> ratio.in
  - ratio.out -> j_st
  - j_st -> mtf_l.in
  - j_st -> mtf_r.in
  - mtf_l.out -> j_l
  - mtf_r.out -> j_r
