# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Test rig of the shift system's range clutches (models/lib/dog_clutch_shift.yaml, §1.13.2,
# Fig. 6.31) driven by two amplifier valves (models/lib/clutch_pressure_valve.yaml,
# §1.13.1): a bench torque on the transmission input, a viscous load on its output, the dog
# in neutral, the low (1st) and high (4th, direct) clutches each pressed by its own valve.
# A clutch-to-clutch upshift 1st -> 4th: at t_shift the low clutch's duty ramps to 0 and
# the high clutch's to D_on (both valves driven by the mean PWM voltage V_s·D).
#
#   Se:T_in -> tr.input ;  tr.output -> R:b_L ;  v_low.N_clamp -> tr.N_low, v_high.N_clamp -> tr.N_high
bgc: 1
model: range_clutch_rig
description: Low and high range clutches of the shift system, each pressed by an amplifier valve; clutch-to-clutch upshift.
parameters:
  T_in:   {value: 20.0, unit: N*m, description: bench torque on the transmission input, source: "chosen for this rig"}
  b_L:    {value: 1.0, unit: N*m*s/rad, description: viscous load on the output, source: "chosen for this rig"}
  t_shift: {value: 0.3, unit: s, description: start of the clutch-to-clutch shift, source: "chosen for this rig"}
  D_on:   {value: 0.7, unit: "1", description: duty cycle of an applied clutch, source: "chosen"}
  T_ramp: {value: 0.04, unit: s, description: duty ramp time on release and apply, source: "chosen"}
instances:
  tr:     {model: ../lib/dog_clutch_shift.yaml, inputs: {dog: 0, N_low: v_low.N_clamp, N_high: v_high.N_clamp}}
  v_low:  {model: ../lib/clutch_pressure_valve.yaml, inputs: {u_coil: "v_low.V_s*d_low"}}
  v_high: {model: ../lib/clutch_pressure_valve.yaml, inputs: {u_coil: "v_high.V_s*d_high"}}
discrete:
  cmd_low:  {initial: 0.7, unit: "1", description: low clutch duty command}
  cmd_high: {initial: 0, unit: "1", description: high clutch duty command}
signals:
  d_low:  {type: rate_limiter, input: cmd_low, rising: "D_on/T_ramp", falling: "-D_on/T_ramp", tau: 1.0e-4, description: low clutch valve duty (ramped)}
  d_high: {type: rate_limiter, input: cmd_high, rising: "D_on/T_ramp", falling: "-D_on/T_ramp", tau: 1.0e-4, description: high clutch valve duty (ramped)}
events:
  shift: {when: "t - t_shift", direction: rising, set: {cmd_low: 0, cmd_high: D_on}}
elements:
  bench: {type: Se, effort: T_in, description: bench torque on the input}
  load:  {type: R, resistance: b_L, description: viscous load on the output}
bonds:
  - bench -> tr.input
  - tr.output -> load
