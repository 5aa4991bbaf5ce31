# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Test rig of the amplifier valve (models/lib/clutch_pressure_valve.yaml, §1.13.1,
# Figs. 6.28-6.29) on a wet clutch slip bench: a PWM driver switches the coil between 0 and
# V_s at the carrier frequency with the commanded duty cycle D (input `duty`), the valve
# fills the clutch cavity, and the piston's clamp force presses a wet multi-plate clutch
# whose input side a bench motor turns at a fixed speed ω_in while its output is held.
# The clutch slips all the time, so its torque is its capacity and follows the pressure:
#
#   T_c = n_f·μ_c·r_m·N_clamp·tanh(slip/w_c)   (slip = ω_in ≫ w_c: T_c = n_f·μ_c·r_m·N_clamp)
#
#   Sf:ω_in -> 0_cl{MR:clutch} -> Sf:0 (held output);   valve.plate left open
#
# PWM. A triangular carrier c(t) = 1 − acos(cos(2π f_pwm t))/π (1 at t = 0, 0 at half a
# period) is compared with the duty: the coil is on while c < D, which is a fraction D of
# each period. The switching instants are events on the guard D − c (rising: on, falling:
# off), so that the solver integrates smooth equations between switches and never steps
# over a pulse; the discrete variable pwm_on holds the state of the driver (0 at t = 0,
# where c = 1 ≥ D). A freewheeling diode across the coil is not modelled: the driver
# short-circuits the coil when off (u_coil = 0), which is what a low-side driver with a
# recirculation diode does as long as the current stays positive.
bgc: 1
model: clutch_valve_rig
description: PWM-driven amplifier valve pressing a wet clutch on a slip bench (input speed fixed, output held).
parameters:
  f_pwm:  {value: 400.0, unit: Hz, description: PWM carrier frequency, source: "estimate: transmission pressure-control solenoids are driven at a few hundred Hz"}
  w_in:   {value: 100.0, unit: rad/s, description: bench motor speed (clutch input), source: "chosen for this rig"}
  n_f:    {value: 6.0, unit: "1", description: "number of friction faces (three plates)", source: "estimate: passenger-car wet clutch pack"}
  mu_c:   {value: 0.12, unit: "1", description: wet friction coefficient (paper on steel in ATF), source: "estimate: 0.10-0.15 for paper facings in ATF"}
  r_m:    {value: 0.065, unit: m, description: mean friction radius, source: "estimate: facings 100-160 mm"}
  w_c:    {value: 0.5, unit: rad/s, description: "clutch regularisation tanh(slip/w_c)", source: "modelling choice, as in models/driveline/conventional_driveline.yaml"}
inputs:
  duty: {unit: "1", default: 0.5, description: PWM duty cycle D (0-1)}
instances:
  valve: {model: ../lib/clutch_pressure_valve.yaml, inputs: {u_coil: "valve.V_s*pwm_on"}}
discrete:
  pwm_on: {initial: 0, unit: "1", description: "PWM driver state: 1 while the coil is switched to V_s"}
signals:
  carrier: {type: function, expr: "1 - acos(cos(2*pi*f_pwm*t))/pi", description: "triangular PWM carrier (0-1)"}
  T_cap:   {type: function, expr: "n_f*mu_c*r_m*valve.N_clamp", description: "clutch capacity from the clamp force [N*m]"}
events:
  pwm_rise: {when: "duty - carrier", direction: rising, set: {pwm_on: 1}}
  pwm_fall: {when: "duty - carrier", direction: falling, set: {pwm_on: 0}}
elements:
  motor:  {type: Sf, flow: w_in, description: bench motor at fixed speed (clutch input)}
  j_cl:   {type: "0", description: "clutch torque; flows: ω_in = slip + ω_out"}
  clutch: {type: MR, effort: "n_f*mu_c*r_m*max(valve.N_clamp, 0)*tanh(f/w_c)", description: "wet multi-plate clutch, regularised Coulomb"}
  held:   {type: Sf, flow: 0, description: held clutch output}
bonds:
  - motor -> j_cl
  - j_cl -> clutch
  - j_cl -> held
