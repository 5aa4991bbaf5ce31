# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Conventional rear-wheel-drive driveline (§1.9-1.11, Fig. 6.23 without the V8 engine
# model) assembled from library parts: engine torque (a torque-map stand-in) on the
# flywheel, a dry friction clutch pressed by the clutch pressure (input p_c), the
# single-lay-shaft gearbox (models/lib/layshaft_gearbox.yaml, in first gear), the
# propeller shaft's torsional stiffness and damping (C: K_t, R: R_t of Fig. 6.23), the
# final drive, the bevel differential (models/lib/bevel_differential.yaml), two driven
# wheels with Burckhardt tyres (models/lib/wheel.yaml) and the vehicle mass with rolling
# and aerodynamic resistance.
#
#   MSe:τ_e -> 1_e{I:J_e} -> 0_cl -> gb.input;  0_cl -> MR:clutch;   gb.body -> Sf:0
#   gb.output -> 0_p -> 1_p -> TF:1/i_fd -> diff.carrier;  0_p -> 1_tw{C:K_t, R:R_t}
#   diff.left -> rear_l.axle, diff.right -> rear_r.axle;  rear_l.hub, rear_r.hub <- 1_v{I:m, R:aero, R:roll}
#
# Engine (stand-in, no engine submodel): τ_e = thr·T_max − b_f·ω_e + k_idle·max(ω_idle − ω_e, 0)
# (throttle times the full-load torque, friction, an idle governor). Clutch: Coulomb
# friction regularised with tanh, capacity μ·n·r_m·A_p·p_c (two faces); the chapter's
# clutch stiffness and damping (K_c, R_c) are left out (the propeller shaft's compliance
# carries the shuffle mode). Rigid axles: the engine reacts on the body, the gearbox housing
# is mounted on the (fixed) body. Values: illustrative mid-size rear-wheel-drive car; the
# gearbox in first gear (23:35 constant mesh, 17:44 first gear: 3.94:1), final drive 3.7.
bgc: 1
model: conventional_driveline
description: Engine stand-in, dry clutch, lay-shaft gearbox, propeller shaft, differential, two Burckhardt wheels, vehicle mass.
parameters:
  m:       {value: 1400.0, unit: kg, description: vehicle mass, source: "illustrative mid-size car"}
  g:       {value: 9.81, unit: m/s^2, description: gravitational acceleration, source: "standard gravity"}
  c_a:     {value: 0.4, unit: N*s^2/m^2, description: "aero drag 0.5*rho*c_d*A", source: "rho 1.2, c_d 0.3, A 2.2 m^2 (illustrative)"}
  f_r:     {value: 0.012, unit: "1", description: rolling resistance coefficient, source: "passenger tyres 0.010-0.015 (Wong, Theory of Ground Vehicles)"}
  v_eps:   {value: 0.05, unit: m/s, description: rolling resistance regularisation, source: "modelling choice"}
  J_e:     {value: 0.15, unit: kg*m^2, description: engine with flywheel and clutch housing, source: "illustrative"}
  T_max:   {value: 200.0, unit: N*m, description: full-load engine torque (flat stand-in), source: "illustrative 2 l engine"}
  b_f:     {value: 0.05, unit: N*m*s/rad, description: engine friction, source: "illustrative"}
  w_idle:  {value: 85.0, unit: rad/s, description: idle speed (810 rpm), source: "illustrative"}
  k_idle:  {value: 5.0, unit: N*m*s/rad, description: idle governor gain, source: "modelling choice"}
  mu_c:    {value: 0.3, unit: "1", description: clutch facing friction coefficient, source: "organic dry clutch facings 0.25-0.4"}
  r_m:     {value: 0.1, unit: m, description: clutch mean friction radius, source: "illustrative (228 mm disc)"}
  A_p:     {value: 0.01, unit: m^2, description: "effective area turning clutch pressure into clamp force", source: "illustrative"}
  w_c:     {value: 0.5, unit: rad/s, description: "clutch regularisation tanh(slip/w_c)", source: "modelling choice"}
  K_t:     {value: 4000.0, unit: N*m/rad, description: propeller shaft torsional stiffness (with couplings), source: "illustrative"}
  R_t:     {value: 3.0, unit: N*m*s/rad, description: propeller shaft torsional damping, source: "illustrative"}
  i_fd:    {value: 3.7, unit: "1", description: final drive ratio, source: "illustrative"}
inputs:
  thr: {unit: "1", default: 0.2, description: throttle (0-1)}
  p_c: {unit: Pa, default: 0, description: clutch pressure}
instances:
  gb:     {model: ../lib/layshaft_gearbox.yaml, parameters: {r_3: 0.0255, r_4: 0.066}}
  diff:   {model: ../lib/bevel_differential.yaml}
  rear_l: {model: ../lib/wheel.yaml, inputs: {F_z: m*g/4}}
  rear_r: {model: ../lib/wheel.yaml, inputs: {F_z: m*g/4}}
signals:
  tau_e: {type: function, expr: "thr*T_max - b_f*engine.f + k_idle*max(w_idle - engine.f, 0)", description: "engine torque [N*m]"}
elements:
  eng:    {type: MSe, effort: tau_e, description: engine torque stand-in}
  j_e:    {type: "1", description: engine speed}
  engine: {type: I, inertia: J_e, description: engine and flywheel}
  j_cl:   {type: "0", description: "clutch torque; flows: engine = gearbox input + slip"}
  clutch: {type: MR, effort: "2*mu_c*r_m*A_p*max(p_c, 0)*tanh(f/w_c)", description: "dry clutch, two faces (regularised Coulomb)"}
  ground: {type: Sf, flow: 0, description: body (the housing mount's far end)}
  j_p:    {type: "0", description: "propeller shaft torque; flows: gearbox output = axle side + twist rate"}
  j_tw:   {type: "1", description: propeller shaft twist rate}
  shaft:  {type: C, stiffness: K_t, description: propeller shaft stiffness}
  shaft_r: {type: R, resistance: R_t, description: propeller shaft damping}
  j_a:    {type: "1", description: axle-side end of the propeller shaft}
  fd:     {type: TF, ratio: 1/i_fd, description: final drive}
  j_v:    {type: "1", description: vehicle speed}
  car:    {type: I, mass: m, description: vehicle mass}
  aero:   {type: R, effort: "c_a*f*abs(f)", description: aerodynamic drag}
  roll:   {type: R, effort: "f_r*m*g*tanh(f/v_eps)", description: rolling resistance}
bonds:
  - eng -> j_e
  - j_e -> engine
  - j_e -> j_cl
  - j_cl -> gb.input
  - j_cl -> clutch
  - gb.body -> ground
  - gb.output -> j_p
  - j_p -> j_tw
  - j_tw -> shaft
  - j_tw -> shaft_r
  - j_p -> j_a
  - j_a -> fd.in
  - fd.out -> diff.carrier
  - diff.left -> rear_l.axle
  - diff.right -> rear_r.axle
  - j_v -> rear_l.hub
  - j_v -> rear_r.hub
  - j_v -> car
  - j_v -> aero
  - j_v -> roll
