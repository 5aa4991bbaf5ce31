# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# 2nd -> 3rd upshift at 54 km/h under half throttle: clutch release, dog through neutral,
# dog into 3rd, clutch re-engagement (the events of dog_shift_driveline.yaml). The run starts
# in steady driving in 2nd: engine and transmission input at 15·i_fd/(r_w·n_2) = 286.8 rad/s,
# the valve at its steady state for D = 0.7 (pilot 835.1 kPa, spool chamber 961.7 kPa,
# clutch 961.6 kPa: the orifice-bridge values of tests/validation/test_clutch_pressure_valve.py),
# the meshes and the propeller shaft loaded by about 150 N·m.
# Plots (speeds; clutch pressure; propeller shaft spring torque and clutch torque):
#   bgc simulate models/driveline/dog_shift_driveline_upshift.yaml -o outputs/upshift.h5
#   bgc plot outputs/upshift.h5 engine.f tr.shafts.u.f tr.shafts.d.f valve.cavity.e shaft.e clutch.e --from 0.3 --to 1.2 -o outputs/upshift.png
# What they show: the torque hole while the clutch is open (0.55-0.66 s), the dog clash when
# 3rd engages with the free input shaft 40 rad/s above its synchronous speed (0.605 s), the
# clutch refilling its clearance before it grips (0.62-0.66 s), and the re-engagement shock.
bgc: 1
scenario: dog_shift_driveline_upshift
model: dog_shift_driveline.yaml
description: 2nd -> 3rd upshift with clutch release, dog shift and re-engagement, from 54 km/h at half throttle.
inputs:
  thr: 0.5
initial:
  car.p: "m*15"
  tr.shafts.d.p: "tr.J_d*15*i_fd/r_w"
  tr.shafts.u.p: "tr.J_u*15*i_fd/(r_w*tr.n_2)"
  engine.p: "J_e*15*i_fd/(r_w*tr.n_2)"
  tr.mesh_2.q: "150/tr.K_m"
  shaft.q: "150/K_t"
  valve.coil_l.p: "valve.L_c*0.7*valve.V_s/valve.R_c"
  valve.plunger_spring.q: "0.7*valve.X_p"
  valve.cav_s.q: "valve.V_s_ch/valve.beta*835058.5"
  valve.spool_spring.q: "valve.A_s*835058.5/valve.k_s"
  valve.chamber.q: "valve.V_c_ch/valve.beta*961666.5"
  valve.cavity.q: "valve.V_cl/valve.beta*961591.0"
  valve.pack.q: "(valve.A_p*961591.0 - valve.F_r0 + valve.k_c*valve.x_0)/(valve.k_c + valve.k_r)"
  duty_r.y: 0.7
time: {end: 1.5, dt: 0.0005}
solver: {method: Radau, rtol: 1.0e-6, atol: 1.0e-16}
record: [states, efforts, flows, powers, energies, inputs, signals]
