# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Upshift with the dog actuator (§1.13.2, Figs. 6.30-6.31) in a driveline assembled from
# library parts: an engine torque stand-in on the engine inertia, a wet input clutch pressed
# by the amplifier valve (models/lib/clutch_pressure_valve.yaml, §1.13.1), the shift system
# (models/lib/dog_clutch_shift.yaml: I-field, range clutches, dog gears 2nd/3rd), the
# propeller shaft's stiffness and damping, final drive and wheel radius into the vehicle
# mass with rolling and aerodynamic resistance (rigid tyres: no slip).
#
#   MSe:τ_e -> 1_e{I:J_e} -> 0_cl{MR:clutch} -> tr.input ;  valve (N_clamp -> clutch)
#   tr.output -> 0_p -> 1_tw{C:K_t, R:R_t} ;  0_p -> 1_a -> TF:r_w/i_fd -> 1_v{I:m, R:aero, R:roll}
#
# Engine: τ_e = (1 − cut)·thr·T_max − b_f·ω_e (a flat full-load torque times the throttle,
# with the shift's torque cut, and friction). The valve's coil is driven with the mean of
# its PWM voltage, V_s·D (the carrier filtered by coil and plunger; models/driveline/
# clutch_valve_rig.yaml runs the PWM itself and shows the mean pressure follows the duty).
# The duty commands of the sequence below are ramped (duty_r, a rate limiter), because the
# model has no cavitation: a step release lets the oil column in the line pull the clutch
# cavity below vapour pressure.
#
# Shift sequence (events; `phase` records it): 0 driving in 2nd with the clutch applied
# (duty D_on); at t_shift the shift starts: duty 0 (the clutch releases), torque cut;
# 1 -> 2 when the clamp force is below N_rel and the 2nd-gear mesh torque below tau_dog (a
# loaded dog cannot be pulled out): the dog leaves 2nd (neutral, no torque through the
# gearbox); 2 -> 3 after the dog travel time T_dog: the dog engages 3rd (the
# free input shaft is synchronised by the dog clash through the 3rd-gear mesh) and the clutch
# is re-applied with duty D_apply; 3 -> 4 when the clutch slip falls below w_lock: the
# clutch has locked, full duty D_on again and the torque cut ends.
bgc: 1
model: dog_shift_driveline
description: Engine stand-in, valve-controlled wet clutch, dog-actuator shift system, propeller shaft, vehicle; a 2nd -> 3rd upshift by events.
parameters:
  m:      {value: 1400.0, unit: kg, description: vehicle mass, source: "illustrative mid-size car"}
  g:      {value: 9.81, unit: m/s^2, description: gravitational acceleration, source: "standard gravity"}
  c_a:    {value: 0.4, unit: N*s^2/m^2, description: "aero drag 0.5*rho*c_d*A", source: "rho 1.2, c_d 0.3, A 2.2 m^2 (illustrative)"}
  f_r:    {value: 0.012, unit: "1", description: rolling resistance coefficient, source: "passenger tyres 0.010-0.015 (Wong, Theory of Ground Vehicles)"}
  v_eps:  {value: 0.05, unit: m/s, description: rolling resistance regularisation, source: "modelling choice"}
  r_w:    {value: 0.3, unit: m, description: wheel rolling radius, source: "illustrative (205/55 R16)"}
  i_fd:   {value: 3.7, unit: "1", description: final drive ratio, source: "illustrative"}
  J_e:    {value: 0.15, unit: kg*m^2, description: engine with flywheel, source: "illustrative"}
  T_max:  {value: 200.0, unit: N*m, description: full-load engine torque (flat stand-in), source: "illustrative 2 l engine"}
  b_f:    {value: 0.05, unit: N*m*s/rad, description: engine friction, source: "illustrative"}
  K_t:    {value: 4000.0, unit: N*m/rad, description: propeller shaft torsional stiffness, source: "illustrative, as models/driveline/conventional_driveline.yaml"}
  R_t:    {value: 20.0, unit: N*m*s/rad, description: propeller shaft torsional damping, source: "illustrative"}
  n_fc:   {value: 6.0, unit: "1", description: friction faces of the input clutch, source: "estimate: three plates"}
  mu_cl:  {value: 0.12, unit: "1", description: wet friction coefficient of the input clutch, source: "estimate: 0.10-0.15 paper on steel in ATF"}
  r_cl:   {value: 0.065, unit: m, description: mean friction radius of the input clutch, source: "estimate"}
  w_cl:   {value: 0.5, unit: rad/s, description: "clutch regularisation tanh(slip/w_cl)", source: "modelling choice"}
  t_shift: {value: 0.5, unit: s, description: start of the upshift, source: "chosen for the scenario"}
  N_rel:  {value: 100.0, unit: N, description: clamp force below which the dog may move, source: "chosen: under 1 % of the applied clamp force"}
  T_dog:  {value: 0.05, unit: s, description: dog travel from 2nd through neutral to 3rd, source: "estimate: tens of ms for a hydraulic dog actuator"}
  D_on:   {value: 0.7, unit: "1", description: duty cycle with the clutch applied (capacity about 550 N*m), source: "chosen"}
  D_apply: {value: 0.5, unit: "1", description: duty cycle while the clutch re-engages (capacity about 290 N*m), source: "chosen"}
  T_release: {value: 0.04, unit: s, description: time over which the duty ramps from D_on to 0 on release, source: "chosen: a step to 0 lets the line's oil column pull the cavity below vapour pressure, which the model does not represent"}
  T_apply: {value: 0.02, unit: s, description: time over which the duty would ramp from 0 to D_on on apply, source: "chosen"}
  tau_dog: {value: 5.0, unit: N*m, description: mesh torque below which the dog can be pulled out of 2nd, source: "chosen: about 3 % of the driving mesh torque"}
  w_lock: {value: 1.0, unit: rad/s, description: clutch slip below which it counts as locked, source: "chosen: two regularisation widths"}
inputs:
  thr: {unit: "1", default: 0.5, description: throttle (0-1)}
instances:
  valve: {model: ../lib/clutch_pressure_valve.yaml, inputs: {u_coil: "valve.V_s*duty_r"}}
  tr:    {model: ../lib/dog_clutch_shift.yaml, inputs: {dog: dog}}
discrete:
  duty:  {initial: 0.7, unit: "1", description: valve duty cycle command}
  dog:   {initial: -1, unit: "1", description: "dog position command: −1 2nd, 0 neutral, +1 3rd"}
  cut:   {initial: 0, unit: "1", description: "engine torque cut during the shift (1: cut)"}
  phase: {initial: 0, unit: "1", description: "shift phase: 0 before, 1 releasing, 2 neutral, 3 re-engaging, 4 done"}
  t_neutral: {initial: 1.0e6, unit: s, description: time the dog reached neutral}
signals:
  tau_e: {type: function, expr: "(1 - cut)*thr*T_max - b_f*engine.f", description: "engine torque [N*m]"}
  duty_r: {type: rate_limiter, input: duty, rising: "D_on/T_apply", falling: "-D_on/T_release", tau: 1.0e-4,
           description: "duty cycle applied to the valve: the command ramped (the ECU's pressure profile)"}
  T_clutch: {type: function, expr: "clutch.e", description: "input clutch torque [N*m]"}
  slip: {type: function, expr: "clutch.f", description: "input clutch slip speed ω_e − ω_u [rad/s]"}
  T_shaft: {type: function, expr: "shaft.e + shaft_r.e", description: "propeller shaft torque [N*m]"}
events:
  shift_start: {when: "t - t_shift", direction: rising, set: {phase: 1, duty: 0, cut: 1}}
  # each condition relative to its threshold (a force and a torque), so the max compares numbers
  released:  {when: "max(valve.N_clamp/N_rel - 1, abs(tr.mesh_2.e)/tau_dog - 1)", direction: falling,
              set: {dog: "if_(phase > 0.5 and phase < 1.5, 0, dog)", t_neutral: "if_(phase > 0.5 and phase < 1.5, t, t_neutral)",
                    phase: "if_(phase > 0.5 and phase < 1.5, 2, phase)"}}
  dog_in:    {when: "t - t_neutral - T_dog", direction: rising, set: {dog: 1, duty: D_apply, phase: 3}}
  locked:    {when: "slip - w_lock", direction: falling,
              set: {duty: "if_(phase > 2.5 and phase < 3.5, D_on, duty)", cut: "if_(phase > 2.5 and phase < 3.5, 0, cut)",
                    phase: "if_(phase > 2.5 and phase < 3.5, 4, phase)"}}
elements:
  eng:    {type: MSe, effort: tau_e, description: engine torque stand-in}
  j_e:    {type: "1", description: engine speed}
  engine: {type: I, inertia: J_e, description: engine and flywheel}
  j_cl:   {type: "0", description: "input clutch torque; flows: engine = transmission input + slip"}
  clutch: {type: MR, effort: "n_fc*mu_cl*r_cl*max(valve.N_clamp, 0)*tanh(f/w_cl)", description: "wet input clutch pressed by the valve's piston"}
  j_p:    {type: "0", description: "propeller shaft torque; flows: transmission output = axle side + twist rate"}
  j_tw:   {type: "1", description: propeller shaft twist rate}
  shaft:  {type: C, stiffness: K_t, description: propeller shaft stiffness}
  shaft_r: {type: R, resistance: R_t, description: propeller shaft damping}
  j_a:    {type: "1", description: axle-side end of the propeller shaft}
  fd:     {type: TF, ratio: r_w/i_fd, description: "final drive and wheel radius: v = (r_w/i_fd)·ω"}
  j_v:    {type: "1", description: vehicle speed}
  car:    {type: I, mass: m, description: vehicle mass}
  aero:   {type: R, effort: "c_a*f*abs(f)", description: aerodynamic drag}
  roll:   {type: R, effort: "f_r*m*g*tanh(f/v_eps)", description: rolling resistance}
bonds:
  - eng -> j_e
  - j_e -> engine
  - j_e -> j_cl
  - j_cl -> clutch
  - j_cl -> tr.input
  - tr.output -> j_p
  - j_p -> j_tw
  - j_tw -> shaft
  - j_tw -> shaft_r
  - j_p -> j_a
  - j_a -> fd.in
  - fd.out -> j_v
  - j_v -> car
  - j_v -> aero
  - j_v -> roll
