# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Clutch-to-clutch upshift 1st -> 4th on the range-clutch rig. Start in steady running on the
# low clutch: input at T_in/(n_low²·b_L) = 156.8 rad/s, output at n_low times that, the low
# valve at its steady state for D = 0.7 (the values of dog_shift_driveline_upshift.yaml), the
# high valve empty with its piston on the stop.
bgc: 1
scenario: range_clutch_rig_upshift
model: range_clutch_rig.yaml
description: Clutch-to-clutch shift from the low to the high range clutch at 0.3 s.
initial:
  tr.shafts.u.p: "tr.J_u*T_in/(tr.n_low**2*b_L)"
  tr.shafts.d.p: "tr.J_d*T_in/(tr.n_low*b_L)"
  v_low.coil_l.p: "v_low.L_c*0.7*v_low.V_s/v_low.R_c"
  v_low.plunger_spring.q: "0.7*v_low.X_p"
  v_low.cav_s.q: "v_low.V_s_ch/v_low.beta*835058.5"
  v_low.spool_spring.q: "v_low.A_s*835058.5/v_low.k_s"
  v_low.chamber.q: "v_low.V_c_ch/v_low.beta*961666.5"
  v_low.cavity.q: "v_low.V_cl/v_low.beta*961591.0"
  v_low.pack.q: "(v_low.A_p*961591.0 - v_low.F_r0 + v_low.k_c*v_low.x_0)/(v_low.k_c + v_low.k_r)"
  v_high.pack.q: "-v_high.F_r0/v_high.k_stop"
  d_low.y: 0.7
time: {end: 1.0, dt: 0.0005}
solver: {method: Radau, rtol: 1.0e-6, atol: 1.0e-16}
record: [states, efforts, flows, powers, energies, inputs, signals]
