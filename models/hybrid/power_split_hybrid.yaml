# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Power-split (series-parallel) hybrid vehicle after the chapter's §7 (Figs. 6.81b-6.82):
# engine on the planet carrier, MG1 on the sun, MG2 through its reduction gear on the ring,
# ring -> final drive -> bevel differential -> two driven wheels -> vehicle mass with rolling
# and aerodynamic resistance; both machines on one DC bus with a boost converter and the
# battery; friction brakes on the driven wheels. Library parts: power_split_device.yaml
# (§7.2, Eq. 6.94), bevel_differential.yaml (§1.10), battery.yaml (§6).
#
# Bond graph (power flows along the arrows when the engine drives; {…}: elements on a junction):
#
#   MSe:τ_e -> 1_e{I:J_e, R:b_e} -> 0_dmp -> 1_c -> psd.carrier;  0_dmp -> 1_tw{C:K_d, R:R_d}
#   1_g{I:J_g} -> psd.sun;   1_g -> GY:K_1 -> 1_i1{R:R_1, I:L_1} -> MTF:d_1 -> 0_bus
#   1_m -> TF:1/k_red -> 1_r -> psd.ring (power in; negative when the engine drives)
#   1_m -> GY:K_2 -> 1_i2{R:R_2, I:L_2} -> MTF:d_2 -> 0_bus
#   1_r -> TF:1/i_fd -> diff.carrier;  diff.left -> 1_w1{MR:brake_1} -> TF:r_w -> 1_v
#                                      diff.right -> 1_w2{MR:brake_2} -> TF:r_w -> 1_v
#   1_v{I:m_v + reflected wheels and MG2, R:aero, R:roll};   0_bus -> TF:k_boost -> pack.terminal
#
# Machines (as in models/braking/regen_quarter_car.yaml): each motor/generator is a gyrator
# K (emf K·ω, torque K·i) written in generator convention (power flows from the shaft into
# GY.in; the armature current i is positive when generating, the machine's torque on its
# shaft is −K·i), with winding resistance and inductance on the armature junction. The
# permanent-magnet synchronous machines of the Toyota system are represented by these DC
# equivalents; the inverter is an averaged modulation ratio d (MTF: armature voltage
# d·V_bus, bus current d·i), held by the controller. The boost converter is a fixed-ratio
# TF (V_bus = k_boost·V_battery, lossless, averaged; the real converter varies its ratio).
# The armature inductances make the currents states: no algebraic loop.
#
# Kinematics and inertias: with rigid rolling (no tyre slip: each wheel is a TF r_w to the
# vehicle speed) the two wheel speeds are equal, the differential's carrier turns at v/r_w,
# the ring at i_fd·v/r_w and MG2 at k_red·i_fd·v/r_w. The wheels' and the MG2 rotor's
# inertias are rigidly tied to the vehicle speed and are reflected into the vehicle mass by
# hand, m_v + 2 J_w/r_w² + J_m (k_red i_fd/r_w)² (bgc could eliminate them in derivative
# causality, but together with the differential's kinematic loop between the two rigid
# wheels that makes the symbolic reduction very large). The engine reaches the carrier
# through the transaxle's torsional damper (a spring and damper, as in the Toyota
# transaxle), so engine, MG1 and vehicle are independent inertias and the PSD's constraint
# is kept exactly: the massless carrier's speed follows from the sun and ring speeds
# (Eq. 6.94 holds by construction). The tyre slip is left out on purpose: the cycle asks
# for at most 1.56 m/s² (slip ≲ 1 %), and the slip mode's millisecond time constant would
# dominate the cost of a 200 s run. The differential's two rigid paths to the vehicle form a
# small linear algebraic loop, solved symbolically.
#
# Engine: a torque-map stand-in (no engine submodel yet): a first-order torque response
# (time constant tau_eng, manifold filling) to the command, maximum torque T_e_max, and the
# fuel power from the Willans line, P_fuel = (τ_e ω_e + τ_0 ω_e)/e_W (Guzzella & Sciarretta,
# Vehicle Propulsion Systems, Springer, ch. 4: P_e = e·P_fuel − P_0 with P_0 = p_me0·V_d·ω/4π),
# with τ_0 = p_me0·V_d/(4π) the friction torque; when the engine is off no fuel is burned.
# The fuel energy is reported (fuel_energy); the energy audit starts at the engine shaft
# (the MSe's power τ_e ω_e is what the audit counts as supplied).
#
# Energy management (controller `ecu`, sampled every T_c = 50 ms, commands held), rule-based:
#  1. driver: a PI speed follower on the cycle speed v_ref gives the tractive force demand
#     F_dem = m_v·(a_ff + k_pv·e_v + k_iv·∫e_v) + road load (rolling + aero at the measured
#     speed), a_ff the slope of v_ref over the last sample; wheel torque T_dem = F_dem·r_w.
#  2. engine on/off with hysteresis on the power request P_req = F_dem·v + k_soc·(SOC_t − SOC)
#     (charge sustaining): on above P_on, off below P_off, off while braking or standing
#     still; on whenever SOC < SOC_low and the vehicle is driven.
#  3. operating line (stand-in for the map's efficient line): the engine power
#     P_e = clamp(P_req, P_e_min, P_e_max) at the torque tau_line (speed P_e/tau_line within
#     [w_idle, w_e_max]); its torque is commanded once the engine turns above 0.8·w_idle.
#  4. MG1 sets the engine speed: τ_g = −N_s/(N_s+N_r)·τ_e (the lossless PSD reaction,
#     Eq. 6.94) + PI on the engine speed error; the engine is brought to 0 rad/s when off.
#  5. MG2 fills the driver's demand: τ_m = (T_dem/i_fd − N_r/(N_s+N_r)·τ_e)/k_red (the
#     engine's torque reaching the ring subtracted), within ±T_m_max and the power limit;
#     when braking it regenerates, weighted down as SOC approaches SOC_hi (the shape of
#     Eq. 6.88's weight) and faded out below v_fade; the friction brakes supply what
#     regeneration does not (blending); a standing car is held by the brakes.
#  6. inverters: each closes a fast current loop around the held torque command (the
#     inverter hardware, not the ECU): its modulation ratio is continuous in the state,
#     d = (K·ω − R·i* + k_c·(i − i*))/V_hold, i* = −τ*/K (generator convention), V_hold the
#     bus voltage sampled by the ECU, so the armature current follows i* with the time
#     constant L/(R + k_c) and the machine torque −K·i follows τ*. (The modulation is left
#     unclamped; the test checks that |d| < 1 along the run, i.e. the commands are feasible.)
#
# Values: Toyota Prius (third generation, 2010) published data where available: engine
# 73 kW, 142 N*m (2ZR-FXE, 1.8 l), MG2 60 kW / 207 N*m, MG2 reduction planetary 22/58
# (motor speed reduction 58/22 = 2.636), final drive 3.267 (counter gear 54:55 and final
# gear 24:77, as quoted from Toyota's New Car Features on priuschat.com), battery 201.6 V,
# 6.5 Ah NiMH, boost to 650 V; curb mass 1380 kg, c_d = 0.25; tyre 195/65 R15. Inertias,
# resistances, inductances, DC-equivalent machine constants and controller gains are
# plausible choices stated at each parameter, not published values.
bgc: 1
model: power_split_hybrid
description: >
  Toyota-style power-split hybrid (Figs. 6.81b-6.82): engine (torque-map stand-in) on the
  carrier, MG1 on the sun, MG2 on the ring, final drive, differential, rigid wheels with
  friction brakes, vehicle with rolling and aero resistance, battery with SOC and boost
  converter, and a rule-based energy management sampled at 20 Hz.
parameters:
  m_v:     {value: 1460.0, unit: kg, description: "vehicle test mass", source: "Prius (2010) curb mass 1380 kg (Toyota specifications) + 80 kg driver"}
  g:       {value: 9.81, unit: m/s^2, description: gravitational acceleration, source: "standard gravity"}
  r_w:     {value: 0.317, unit: m, description: "wheel radius, 195/65 R15", source: "tyre geometry: (15*25.4/2 + 0.65*195) mm = 317 mm"}
  J_w:     {value: 0.9, unit: kg*m^2, description: "inertia of one driven wheel with tyre, brake disc, half-shaft", source: "illustrative (15-inch wheel)"}
  c_a:     {value: 0.33, unit: N*s^2/m^2, description: "aerodynamic drag 0.5*rho*c_d*A", source: "rho = 1.2 kg/m^3, c_d = 0.25 (Toyota, 2010 Prius), A = 2.2 m^2 (estimate)"}
  f_r:     {value: 0.009, unit: "1", description: rolling resistance coefficient, source: "low-rolling-resistance passenger tyres, 0.008-0.010 (Wong, Theory of Ground Vehicles)"}
  v_eps:   {value: 0.05, unit: m/s, description: "rolling resistance regularisation F_r*tanh(v/v_eps)", source: "modelling choice"}
  w_eps:   {value: 0.05, unit: rad/s, description: "brake regularisation tau*w/sqrt(w^2 + w_eps^2)", source: "modelling choice, as regen_quarter_car.yaml"}
  i_fd:    {value: 3.267, unit: "1", description: "final drive ratio ring/differential carrier", source: "Prius (2010): counter 55/54 times final 77/24 = 3.267 (Toyota New Car Features, as quoted on priuschat.com)"}
  k_red:   {value: 2.636, unit: "1", description: "MG2 speed reduction (MG2 speed / ring speed)", source: "Prius (2010) motor speed reduction planetary, ring 58 / sun 22 (Toyota New Car Features, as quoted on priuschat.com)"}
  J_e:     {value: 0.18, unit: kg*m^2, description: "engine with flywheel, damper and planet carrier", source: "illustrative (1.8 l four-cylinder)"}
  K_d:     {value: 1000.0, unit: N*m/rad, description: "torsional stiffness of the transaxle damper between engine and carrier", source: "illustrative: clutch-disc-type torsional dampers are 500-1500 N*m/rad"}
  R_d:     {value: 5.0, unit: N*m*s/rad, description: "damping of the transaxle damper", source: "illustrative (damping ratio about 0.2)"}
  b_e:     {value: 0.02, unit: N*m*s/rad, description: "carrier bearing and engine drag (the engine's friction when fired is in the Willans offset)", source: "illustrative"}
  J_g:     {value: 0.025, unit: kg*m^2, description: MG1 rotor with sun gear, source: "illustrative"}
  J_m:     {value: 0.035, unit: kg*m^2, description: MG2 rotor, source: "illustrative"}
  K_1:     {value: 0.5, unit: V*s/rad, description: "MG1 DC-equivalent machine constant", source: "chosen: emf 524 V at 10000 rpm stays below the 650 V bus"}
  R_1:     {value: 0.05, unit: ohm, description: MG1 winding resistance, source: "chosen: about 95 % efficiency at 20 kW"}
  L_1:     {value: 5.0e-4, unit: H, description: MG1 winding inductance, source: "chosen: L/R = 10 ms"}
  K_2:     {value: 0.4, unit: V*s/rad, description: "MG2 DC-equivalent machine constant", source: "chosen: emf 565 V at 13500 rpm stays below the 650 V bus"}
  R_2:     {value: 0.03, unit: ohm, description: MG2 winding resistance, source: "chosen: about 95 % efficiency at 30 kW"}
  L_2:     {value: 5.0e-4, unit: H, description: MG2 winding inductance, source: "chosen: L/R = 17 ms"}
  k_boost: {value: 3.224, unit: "1", description: "boost converter ratio V_bus/V_battery", source: "Prius (2010): 201.6 V battery boosted to 650 V (Toyota); fixed here"}
  T_e_max: {value: 142.0, unit: N*m, description: engine maximum torque, source: "2ZR-FXE: 142 N*m (Toyota, 2010 Prius)"}
  P_e_max: {value: 60000.0, unit: W, description: "engine power used by the energy management (rated 73 kW)", source: "2ZR-FXE 73 kW (Toyota); capped here"}
  tau_eng: {value: 0.15, unit: s, description: engine torque response time constant, source: "typical manifold-filling time constant of a port-injected SI engine at part load (0.1-0.2 s)"}
  e_W:     {value: 0.40, unit: "1", description: "Willans-line indicated efficiency", source: "Guzzella & Sciarretta, Vehicle Propulsion Systems (Willans model); about 0.4 for an Atkinson-cycle engine"}
  tau_0:   {value: 14.3, unit: N*m, description: "Willans friction torque p_me0*V_d/(4*pi)", source: "p_me0 = 1 bar (typical), V_d = 1.798 l"}
  tau_line: {value: 110.0, unit: N*m, description: "engine torque on the operating line (stand-in for the map's efficient line)", source: "modelling choice: 77 % of T_e_max, where the Willans efficiency e_W*tau/(tau + tau_0) is 0.35"}
  w_idle:  {value: 105.0, unit: rad/s, description: "lowest engine speed on the operating line (1000 rpm)", source: "modelling choice"}
  w_e_max: {value: 545.0, unit: rad/s, description: "highest engine speed (5200 rpm, rated power)", source: "2ZR-FXE rated speed 5200 rpm (Toyota)"}
  P_on:    {value: 12000.0, unit: W, description: engine start threshold of the power request, source: "modelling choice (EV drive below)"}
  P_off:   {value: 6000.0, unit: W, description: engine stop threshold (hysteresis), source: "modelling choice"}
  P_e_min: {value: 8000.0, unit: W, description: lowest engine power while on, source: "modelling choice"}
  SOC_t:   {value: 0.6, unit: "1", description: target state of charge, source: "modelling choice (Prius-like window 0.4-0.8)"}
  SOC_low: {value: 0.45, unit: "1", description: "below this SOC the engine runs whenever the car is driven", source: "modelling choice"}
  SOC_knee: {value: 0.75, unit: "1", description: "regeneration weight 1 up to here (Eq. 6.88 shape)", source: "modelling choice"}
  SOC_hi:  {value: 0.8, unit: "1", description: "regeneration weight 0 here", source: "modelling choice"}
  k_soc:   {value: 50000.0, unit: W, description: "charge-sustaining gain: power request per unit SOC error", source: "modelling choice"}
  T_g_max: {value: 80.0, unit: N*m, description: MG1 torque limit, source: "chosen: above the 39 N*m reaction of T_e_max"}
  T_m_max: {value: 207.0, unit: N*m, description: MG2 torque limit, source: "Prius (2010) MG2: 207 N*m (Toyota)"}
  P_m_max: {value: 60000.0, unit: W, description: MG2 power limit, source: "Prius (2010) MG2: 60 kW (Toyota)"}
  v_fade:  {value: 1.5, unit: m/s, description: "regeneration fades out linearly below this speed", source: "modelling choice (the friction brakes stop the car)"}
  v_hold:  {value: 0.3, unit: m/s, description: "below this speed, with v_ref = 0, the brakes hold the car", source: "modelling choice"}
  T_hold:  {value: 600.0, unit: N*m, description: "brake torque holding a standing car (both wheels)", source: "modelling choice"}
  k_pv:    {value: 1.5, unit: 1/s, description: "driver PI: proportional gain (acceleration per speed error)", source: "modelling choice (bandwidth about 1.5 rad/s)"}
  k_iv:    {value: 0.5, unit: 1/s^2, description: "driver PI: integral gain", source: "modelling choice"}
  i_v_max: {value: 2.0, unit: m, description: driver PI integrator clamp, source: "modelling choice (anti-windup)"}
  kp_e:    {value: 1.3, unit: N*m*s/rad, description: "MG1 engine-speed PI: proportional gain (sun torque)", source: "chosen for a 5 rad/s, critically damped engine-speed loop (J_e + J_g*(2(1+n)/n)^2 = 0.5 kg*m^2)"}
  ki_e:    {value: 3.3, unit: N*m/rad, description: "MG1 engine-speed PI: integral gain", source: "as kp_e"}
  i_e_max: {value: 20.0, unit: rad, description: engine-speed PI integrator clamp, source: "modelling choice (anti-windup)"}
  T_min_on: {value: 5.0, unit: s, description: "minimum engine run time once started (no stop before)", source: "modelling choice (avoids on/off cycling)"}
  k_c:     {value: 2.0, unit: ohm, description: "gain of the inverters' current loop (armature current error to voltage)", source: "modelling choice: current time constant L/(R + k_c) = 0.25 ms, far faster than the 50 ms ECU (inverters close their current loops at kHz rates)"}
  T_c:     {value: 0.05, unit: s, description: "controller period (must equal the period of ecu)", source: "modelling choice: 20 Hz"}
inputs:
  v_ref: {unit: m/s, default: 0, description: "cycle speed (driver's target)"}
instances:
  psd:  {model: ../lib/power_split_device.yaml}
  diff: {model: ../lib/bevel_differential.yaml}
  pack: {model: ../lib/battery.yaml, parameters: {V_0: 201.6, C_b: 1160.7, R_i: 0.3}}
signals:
  eng_lag:    {type: lag, input: tau_e_cmd, tau: tau_eng, description: "engine torque: first-order response to the command [N*m]"}
  fuel_power: {type: function, expr: "(max(eng_lag, 0) + tau_0*eng_on)*max(engine.f, 0)/e_W", description: "fuel power, Willans line [W]"}
  fuel_energy: {type: integrator, input: fuel_power, description: "fuel energy burned since the start [J]"}
  V_bus:      {type: function, expr: "boost.in.e", description: "DC bus voltage [V]"}
  tau_g:      {type: function, expr: "-K_1*gy_1.out.f", description: "MG1 torque on its shaft (driving sense) [N*m]"}
  tau_m:      {type: function, expr: "-K_2*gy_2.out.f", description: "MG2 torque on its shaft (driving sense) [N*m]"}
  e_v:        {type: function, expr: "v_ref - car.f", description: "speed error of the driver [m/s]"}
  stopped:    {type: function, expr: "if_(v_ref < 0.01 and car.f < v_hold, 1, 0)", description: "1 when the car is to stand still"}
  i_v_new:    {type: function, expr: "if_(stopped > 0.5, 0, min(max(i_v + e_v*T_c, -i_v_max), i_v_max))", description: driver PI integral (reset while standing)}
  F_road:     {type: function, expr: "f_r*m_v*g*tanh(car.f/v_eps) + c_a*car.f*abs(car.f)", description: "road load at the measured speed [N]"}
  F_dem:      {type: function, expr: "m_v*((v_ref - v_prev)/T_c + k_pv*e_v + k_iv*i_v_new) + F_road", description: "tractive force demand [N]"}
  T_dem:      {type: function, expr: "if_(stopped > 0.5, 0, F_dem*r_w)", description: "wheel torque demand (both wheels) [N*m]"}
  P_req:      {type: function, expr: "T_dem*car.f/r_w + k_soc*(SOC_t - pack.soc)", description: "power request to the engine [W]"}
  on_new:     {type: function, expr: "if_(T_dem <= 0 or stopped > 0.5, 0, if_(pack.soc < SOC_low, 1, if_(eng_on > 0.5, if_(P_req < P_off and t - t_on > T_min_on, 0, 1), if_(P_req > P_on, 1, 0))))", description: engine on/off decision}
  P_e_new:    {type: function, expr: "on_new*min(max(P_req, P_e_min), P_e_max)", description: "engine power on the operating line [W]"}
  w_ref_new:  {type: function, expr: "if_(on_new > 0.5, min(max(P_e_new/tau_line, w_idle), w_e_max), 0)", description: "engine speed reference [rad/s]"}
  tau_e_new:  {type: function, expr: "if_(on_new > 0.5 and engine.f > 0.8*w_idle, min(P_e_new/max(w_ref_new, w_idle), T_e_max), 0)", description: "engine torque command [N*m]"}
  t_on_new:   {type: function, expr: "if_(on_new > 0.5 and eng_on < 0.5, t, t_on)", description: engine start time}
  i_e_new:    {type: function, expr: "if_(on_new > 0.5 and eng_on > 0.5, min(max(i_e + (w_ref_new - engine.f)*T_c, -i_e_max), i_e_max), 0)", description: "engine-speed PI integral (reset at start and while off)"}
  tau_g_new:  {type: function, expr: "min(max(-psd.N_s/(psd.N_s + psd.N_r)*eng_lag + kp_e*(w_ref_new - engine.f) + ki_e*i_e_new, -T_g_max), T_g_max)", description: "MG1 torque command [N*m]"}
  W_regen:    {type: function, expr: "min(max((SOC_hi - pack.soc)/(SOC_hi - SOC_knee), 0), 1)*min(max(car.f/v_fade, 0), 1)", description: regeneration weight (SOC and speed)}
  T_ring_e:   {type: function, expr: "psd.N_r/(psd.N_s + psd.N_r)*eng_lag", description: "engine torque reaching the ring (lossless PSD) [N*m]"}
  tau_m_raw:  {type: function, expr: "(T_dem/i_fd - T_ring_e)/k_red", description: "MG2 torque that fills the demand [N*m]"}
  tau_m_lim:  {type: function, expr: "min(T_m_max, P_m_max/max(abs(gy_2.in.f), 1))", description: "MG2 torque limit at its speed [N*m]"}
  tau_m_new:  {type: function, expr: "if_(tau_m_raw >= 0, min(tau_m_raw, tau_m_lim), max(tau_m_raw, -tau_m_lim*W_regen))", description: "MG2 torque command [N*m]"}
  brk_new:    {type: function, expr: "if_(stopped > 0.5, T_hold, max(0, (tau_m_new*k_red + T_ring_e)*i_fd - T_dem))", description: "friction brake torque (both wheels) [N*m]"}
  d_1:        {type: function, expr: "(K_1*mg1.f + R_1*tau_g_cmd/K_1 + k_c*(l_1.f + tau_g_cmd/K_1))/Vb_hold", description: "MG1 inverter modulation ratio (current loop: armature current -> -tau_g_cmd/K_1)"}
  d_2:        {type: function, expr: "(K_2*gy_2.in.f + R_2*tau_m_cmd/K_2 + k_c*(l_2.f + tau_m_cmd/K_2))/Vb_hold", description: "MG2 inverter modulation ratio (current loop: armature current -> -tau_m_cmd/K_2)"}
discrete:
  eng_on:    {initial: 0, unit: "1", description: engine on}
  i_v:       {initial: 0, unit: m, description: driver PI integral}
  i_e:       {initial: 0, unit: rad, description: engine-speed PI integral}
  v_prev:    {initial: 0, unit: m/s, description: cycle speed at the previous sample}
  tau_e_cmd: {initial: 0, unit: N*m, description: engine torque command}
  w_e_ref:   {initial: 0, unit: rad/s, description: engine speed reference}
  tau_g_cmd: {initial: 0, unit: N*m, description: MG1 torque command}
  Vb_hold:   {initial: 650.0, unit: V, description: "bus voltage measured at the last sample (initial: k_boost*V_0)"}
  t_on:      {initial: -100.0, unit: s, description: time the engine was last started}
  tau_m_cmd: {initial: 0, unit: N*m, description: MG2 torque command}
  tau_brk:   {initial: 0, unit: N*m, description: friction brake torque command (both wheels)}
controllers:
  ecu:
    period: 0.05
    update: {eng_on: on_new, i_v: i_v_new, i_e: i_e_new, v_prev: v_ref, tau_e_cmd: tau_e_new, w_e_ref: w_ref_new,
             tau_g_cmd: tau_g_new, tau_m_cmd: tau_m_new, tau_brk: brk_new, Vb_hold: V_bus, t_on: t_on_new}
    description: rule-based energy management, driver PI and inverter commands every 50 ms
elements:
  eng_src: {type: MSe, effort: eng_lag, description: engine torque on the carrier}
  j_e:     {type: "1", description: engine / carrier speed}
  engine:  {type: I, inertia: J_e, description: engine with flywheel and carrier}
  eng_drag: {type: R, resistance: b_e, description: carrier bearing and engine drag}
  j_dmp:   {type: "0", description: "transaxle damper torque (common effort); flows: engine = carrier + twist rate"}
  j_tw:    {type: "1", description: damper twist rate (engine speed minus carrier speed)}
  damper:  {type: C, stiffness: K_d, description: transaxle torsional damper spring}
  damper_r: {type: R, resistance: R_d, description: transaxle damper hysteresis as viscous damping}
  j_c:     {type: "1", description: planet carrier speed}
  j_g:     {type: "1", description: MG1 / sun speed}
  mg1:     {type: I, inertia: J_g, description: MG1 rotor and sun gear}
  gy_1:    {type: GY, modulus: K_1, description: "MG1 (generator convention): emf K_1*w, torque K_1*i on the shaft's bond"}
  j_i1:    {type: "1", description: MG1 armature current (positive generating)}
  r_1:     {type: R, resistance: R_1, description: MG1 winding resistance}
  l_1:     {type: I, inductance: L_1, description: MG1 winding inductance}
  inv_1:   {type: MTF, ratio: "(K_1*mg1.f + R_1*tau_g_cmd/K_1 + k_c*(l_1.f + tau_g_cmd/K_1))/Vb_hold", description: "MG1 inverter: armature voltage d_1*V_bus, bus current d_1*i"}
  j_m:     {type: "1", description: "MG2 speed (its rotor inertia is reflected into the vehicle mass)"}
  gy_2:    {type: GY, modulus: K_2, description: "MG2 (generator convention)"}
  j_i2:    {type: "1", description: MG2 armature current (positive generating)}
  r_2:     {type: R, resistance: R_2, description: MG2 winding resistance}
  l_2:     {type: I, inductance: L_2, description: MG2 winding inductance}
  inv_2:   {type: MTF, ratio: "(K_2*gy_2.in.f + R_2*tau_m_cmd/K_2 + k_c*(l_2.f + tau_m_cmd/K_2))/Vb_hold", description: "MG2 inverter: armature voltage d_2*V_bus, bus current d_2*i"}
  red:     {type: TF, ratio: 1/k_red, description: "MG2 speed reduction: ring speed = MG2 speed / k_red"}
  j_r:     {type: "1", description: ring speed}
  fd:      {type: TF, ratio: 1/i_fd, description: "final drive: differential carrier speed = ring speed / i_fd"}
  j_w1:    {type: "1", description: wheel 1 speed}
  brake_1: {type: MR, effort: "0.5*tau_brk*f/sqrt(f**2 + w_eps**2)", description: friction brake wheel 1 (regularised Coulomb)}
  tyre_1:  {type: TF, ratio: r_w, description: "rolling without slip: v = r_w*w"}
  j_w2:    {type: "1", description: wheel 2 speed}
  brake_2: {type: MR, effort: "0.5*tau_brk*f/sqrt(f**2 + w_eps**2)", description: friction brake wheel 2}
  tyre_2:  {type: TF, ratio: r_w, description: "rolling without slip"}
  j_v:     {type: "1", description: vehicle speed}
  car:     {type: I, mass: m_v + 2*J_w/r_w**2 + J_m*(k_red*i_fd/r_w)**2, description: "vehicle mass with the wheels' and MG2 rotor's inertia reflected (state: momentum)"}
  aero:    {type: R, effort: "c_a*f*abs(f)", description: aerodynamic drag}
  roll:    {type: R, effort: "f_r*m_v*g*tanh(f/v_eps)", description: rolling resistance (regularised sign)}
  bus:     {type: "0", description: DC bus (one voltage)}
  boost:   {type: TF, ratio: k_boost, description: "boost converter: V_bus = k_boost*V_battery, battery current = k_boost*bus current"}
bonds:
  - eng_src -> j_e
  - j_e -> engine
  - j_e -> eng_drag
  - j_e -> j_dmp
  - j_dmp -> j_c
  - j_dmp -> j_tw
  - j_tw -> damper
  - j_tw -> damper_r
  - j_c -> psd.carrier
  - j_g -> mg1
  - j_g -> psd.sun
  - j_g -> gy_1.in
  - gy_1.out -> j_i1
  - j_i1 -> r_1
  - j_i1 -> l_1
  - j_i1 -> inv_1.in
  - inv_1.out -> bus
  - j_m -> gy_2.in
  - gy_2.out -> j_i2
  - j_i2 -> r_2
  - j_i2 -> l_2
  - j_i2 -> inv_2.in
  - inv_2.out -> bus
  - j_m -> red.in
  - red.out -> j_r
  - j_r -> psd.ring
  - j_r -> fd.in
  - fd.out -> diff.carrier
  - diff.left -> j_w1
  - j_w1 -> brake_1
  - j_w1 -> tyre_1.in
  - tyre_1.out -> j_v
  - diff.right -> j_w2
  - j_w2 -> brake_2
  - j_w2 -> tyre_2.in
  - tyre_2.out -> j_v
  - j_v -> car
  - j_v -> aero
  - j_v -> roll
  - bus -> boost.in
  - boost.out -> pack.terminal
