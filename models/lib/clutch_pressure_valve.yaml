# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Clutch pressure control by an amplifier valve (library submodel), chapter §1.13.1,
# Figs. 6.28-6.29 (after the chapter's ref. [28]): a PWM solenoid whose plunger modulates
# a pilot orifice bridge, the pilot pressure positions a spool, the spool's lands modulate
# the main orifice bridge between the line and the vent, and a hydraulic line carries the
# regulated pressure to the clutch cavity, whose piston presses the clutch pack.
#
# Bond graph (power flows along the arrows when the valve fills the clutch):
#
#   MSe:u_coil -> 1_i{R:R_c, I:L_c} -> GY:K_f -> 1_xp{I:m_p, C:k_p, R:b_p}     (solenoid)
#   Se:P_line -> 0_line -> 1 -> MR:o_sup (x_p) ; 1 -> 0_s{C:C_s} -> MR:o_dr (x_p) (to sump)
#                0_s -> TF:1/A_s -> 1_xs{I:m_s, C:k_s, R:b_s}                  (pilot + spool)
#   0_line -> 1 -> MR:land_sup (x_s) ; 1 -> 0_c{C:C_c} -> MR:land_vent (x_s) (to vent)
#   0_c -> 1_Q{I:I_l, R:R_l} -> 0_cl{C:C_cl, R:R_leak} -> TF:1/A_p -> 1_xc{I:m_c, C:k_c, R:b_c}
#
# Pressures are gauge pressures: sump and vent are at 0 Pa, so the drain orifice and the
# vent land are R elements to ground on their 0-junctions. Port variables: the coil voltage
# and current; pressure and volume flow (Pa, m^3/s) in the hydraulics; force and velocity
# (N, m/s) at the plunger, the spool and the piston.
#
# Solenoid. The coil is R_c in series with L_c; a proportional solenoid's force over its
# working stroke is nearly independent of the air gap, so the electromechanical coupling
# is a gyrator F = K_f·i, u_emf = K_f·ẋ_p (energy-conserving). The plunger is a mass on its
# spring and damper; it is a pilot poppet whose flow forces are neglected, so it modulates
# the two pilot orifices without hydraulic reaction (MR elements modulated by x_p). The
# coil voltage u_coil is an input: a PWM train V_s·{0,1} at the carrier frequency (see
# models/driveline/clutch_valve_rig.yaml, which switches it with events), or its mean
# V_s·D for a run that ignores the ripple. The coil and the plunger are linear, so in
# periodic steady state the mean current is D·V_s/R_c (the mean back-EMF K_f·ẋ_p is zero)
# and the mean plunger stroke is K_f·D·V_s/(R_c·k_p) = D·x_p,max with the values below.
#
# Orifices (Merritt, Hydraulic Control Systems, 1967, Eq. 2-38): turbulent sharp-edged
# flow Q = C_d·A·sqrt(2|Δp|/ρ)·sign(Δp), written as Q = C_d·A·sqrt(2/ρ)·Δp/(Δp² + p_t²)^¼,
# which is that law for |Δp| ≫ p_t and linear (laminar) for |Δp| ≪ p_t: the slope stays
# finite where a valve sits at zero pressure drop (an empty clutch with its vent open), which
# the square root would make infinitely stiff. Pilot areas, linear in the plunger stroke, with a
# small underlap area a_u so that neither orifice ever closes completely (a real seat
# leaks; it also keeps the bridge's pressure defined at the stroke ends):
#   A_sup = a_u + w_p·clip(x_p, 0, X_p),    A_dr = a_u + w_p·(X_p − clip(x_p, 0, X_p)).
# The main lands likewise in the spool stroke x_s (0..X_s): land_sup opens the line to the
# spool chamber as the spool moves right, land_vent opens the chamber to the vent as it
# moves left (§1.13.1: "spool to the extreme right: maximum pressure on the clutch").
#
# Steady state (for the validation; Merritt's bridge of two orifices in series): with no
# flow into the spool chamber's TF, Q_sup = Q_dr, so
#   p_s = P_line·A_sup²/(A_sup² + A_dr²),   x_s = A_s·p_s/k_s,
# and at the main stage land_sup's flow = land_vent's + the leakage p_cl/R_leak, the line
# dropping R_l times the leakage flow. The spool has no feedback of the regulated pressure
# (as Fig. 6.29 draws it): the valve is an open-loop pressure amplifier.
#
# Line and clutch cavity. The pipe carries the oil's inertance I_l = ρ·L/A and its laminar
# resistance R_l = 128·μ·L/(π·d⁴) (Hagen-Poiseuille); the cavity has the oil compliance
# C_cl = V_cl/β and a laminar seal leakage R_leak to the sump. The piston (area A_p, TF
# 1/A_p) moves its mass with damping b_c against the return spring (preload F_r0, rate k_r)
# and, once it has closed the pack clearance x_0, against the clutch pack's effective
# stiffness k_c (plates and separator springs, linear over the engaged range). The pack
# only pushes: its force is k_c·max(x_c − x_0, 0), the clamp force N on the friction
# plates (signal N_clamp), A_p·p_cl − F_r0 − k_r·x_c in steady state. A stiff stop k_stop
# holds the fully retracted piston at x_c = 0. So the clutch fills (the clearance volume
# A_p·x_0 at the kiss-point pressure F_r0/A_p) before it transmits torque, and on release
# the piston backs off the pack on its soft return spring instead of pulling the cavity
# below vapour pressure. Cavitation is represented simply: below the cavitation pressure
# p_vap (air release, 0.2 bar absolute) the cavity's compliance is k_vap times larger (a
# gas cavity that grows at nearly constant pressure; continuous, an energy-storing C), which
# bounds the water hammer when the piston reaches its stop with the oil column still moving
# out: in the upshift of models/driveline/dog_shift_driveline.yaml the cavity reaches −1.08
# bar gauge for a few ms (the soft branch bounds the undershoot, it does not clip it at the
# cavitation pressure; a stiffer contrast k_vap = 1e4 gives −1.02 bar but a run 25 times
# slower). The line resonance with the
# pack engaged: the cavity is stiffened by the piston, whose mass is negligible at these
# frequencies (m_c/A_p² ≪ I_l), so the oil column sees the compliance
# C_cl + A_p²/(k_c + k_r) and rings at ω ≈ 1/sqrt(I_l·(C_cl + A_p²/(k_c + k_r))).
#
# Values. None are in the chapter. Oil: automatic-transmission fluid at about 80 °C,
# ρ = 850 kg/m³, ν ≈ 7 mm²/s (μ = 6e-3 Pa·s), effective bulk modulus 1.0e9 Pa (Merritt
# §2.3 recommends ≈ 100 000 psi = 0.69 GPa for entrained air; 1.0 GPa for well-deaerated
# oil), discharge coefficient 0.61 (Merritt §2.5, sharp-edged orifice). The solenoid values
# are of the order of automotive PWM pressure-control solenoids (12 V supply, a few ohms,
# tens of millihenries, a stroke of about 0.5 mm; estimates); the other geometry is chosen
# for a passenger-car wet clutch (estimates, per parameter below).
#
#   port plate (1_xc): the piston's velocity, power OUT: a clutch pack modelled outside
#              (leave it open when the pack stiffness k_c inside is the whole pack).
bgc: 1
model: clutch_pressure_valve
description: >
  Amplifier valve for clutch pressure control (§1.13.1, Fig. 6.29): PWM solenoid (coil and
  plunger), plunger-modulated pilot orifice bridge, spool on its spring driven by the pilot
  pressure, spool-modulated supply and vent lands, hydraulic line inertance and resistance,
  clutch cavity compliance and leakage, piston and clutch pack. Input: coil voltage, line
  pressure. Output signal: the clamp force N_clamp.
ports:
  plate: {to: j_xc, description: "clutch piston (pressure plate), power out"}
parameters:
  V_s:    {value: 12.0, unit: V, description: PWM supply voltage (amplitude of the coil voltage), source: "12 V vehicle supply"}
  R_c:    {value: 5.0, unit: ohm, description: coil resistance, source: "estimate: PWM pressure-control solenoids have a few ohms"}
  L_c:    {value: 0.01, unit: H, description: coil inductance, source: "estimate: tens of mH for transmission solenoids; L_c/R_c = 2 ms"}
  K_f:    {value: 0.41667, unit: N/A, description: "solenoid force factor F = K_f i (proportional solenoid over its working stroke)",
           source: "chosen so that the full current V_s/R_c = 2.4 A holds the plunger at its full stroke X_p = K_f·2.4 A/k_p = 0.5 mm"}
  m_p:    {value: 0.02, unit: kg, description: plunger (armature) mass, source: "estimate: 20 g armature"}
  k_p:    {value: 2000.0, unit: N/m, description: plunger return spring, source: "estimate: natural frequency sqrt(k_p/m_p) = 316 rad/s (50 Hz), well below the PWM carrier"}
  b_p:    {value: 8.9, unit: N*s/m, description: plunger damping (armature in oil), source: "estimate: damping ratio 0.7"}
  X_p:    {value: 0.0005, unit: m, description: plunger stroke over which the pilot areas change, source: "estimate: 0.5 mm pilot stroke"}
  w_p:    {value: 0.001, unit: m, description: "pilot orifice area gradient (area per stroke)", source: "estimate: 0.5 mm^2 fully open"}
  X_s:    {value: 0.001, unit: m, description: spool stroke over which the lands open, source: "estimate: 1 mm land travel"}
  w_s:    {value: 0.02, unit: m, description: "main land area gradient (area per stroke)", source: "estimate: 20 mm^2 fully open, a port over 80 % of the circumference of an 8 mm spool"}
  a_u:    {value: 1.0e-8, unit: m^2, description: "underlap (leak) area of every orifice when closed", source: "estimate: 0.01 mm^2"}
  p_t:    {value: 1000.0, unit: Pa, description: "pressure drop below which an orifice's flow turns linear (laminar)", source: "modelling choice: keeps the slope finite at zero pressure drop; at 0.4 bar the flow differs from the square-root law by 2e-4"}
  C_d:    {value: 0.61, unit: "1", description: discharge coefficient, source: "Merritt, Hydraulic Control Systems (1967), sect. 2.5: sharp-edged orifices 0.61"}
  rho:    {value: 850.0, unit: kg/m^3, description: oil density, source: "automatic-transmission fluid at about 80 °C"}
  beta:   {value: 1.0e9, unit: Pa, description: effective bulk modulus of the oil, source: "Merritt (1967) sect. 2.3: 1-1.5 GPa for de-aerated mineral oil"}
  V_s_ch: {value: 1.0e-6, unit: m^3, description: pilot (solenoid) cavity volume, source: "estimate: 1 cm^3"}
  V_c_ch: {value: 2.0e-6, unit: m^3, description: spool chamber volume, source: "estimate: 2 cm^3"}
  V_cl:   {value: 3.0e-5, unit: m^3, description: clutch cavity oil volume, source: "estimate: 30 cm^3"}
  A_s:    {value: 5.0265e-5, unit: m^2, description: "spool end area (8 mm diameter)", source: "estimate: pi/4 (8 mm)^2"}
  k_s:    {value: 50265.0, unit: N/m, description: spool spring, source: "chosen so that the full line pressure on A_s moves the spool its full stroke X_s"}
  m_s:    {value: 0.01, unit: kg, description: spool mass, source: "estimate: 10 g steel spool"}
  b_s:    {value: 22.4, unit: N*s/m, description: spool viscous friction, source: "estimate: damping ratio 0.5"}
  I_l:    {value: 1.503e7, unit: kg/m^4, description: "line inertance rho L/A (0.5 m of 6 mm bore)", source: "rho·L/(pi d^2/4) with L = 0.5 m, d = 6 mm"}
  R_l:    {value: 9.42e7, unit: Pa*s/m^3, description: "line laminar resistance 128 mu L/(pi d^4)", source: "Hagen-Poiseuille with mu = 6e-3 Pa*s, L = 0.5 m, d = 6 mm"}
  R_leak: {value: 1.2e12, unit: Pa*s/m^3, description: clutch piston seal leakage (laminar), source: "estimate: 0.05 l/min at 10 bar"}
  p_vap:  {value: -0.8e5, unit: Pa, description: "cavitation pressure, gauge (0.2 bar absolute)", source: "estimate: dissolved air comes out of mineral oil (gaseous cavitation) well above its vapour pressure of about 1 kPa (Merritt 1967 sect. 2.3)"}
  k_vap:  {value: 1000.0, unit: "1", description: "compliance ratio of the cavitated cavity to the oil-filled one", source: "modelling choice: a gas/vapour cavity grows at nearly constant pressure; 1e4 makes the equations much stiffer for little change"}
  A_p:    {value: 0.01225, unit: m^2, description: "clutch piston area (annulus 100/160 mm)", source: "estimate: pi/4 (0.16^2 - 0.1^2) m^2"}
  m_c:    {value: 0.5, unit: kg, description: piston and pressure plate mass, source: "estimate"}
  k_c:    {value: 2.0e7, unit: N/m, description: "clutch pack effective stiffness (plates, separator springs), in contact", source: "estimate: 12 kN clamp force at 0.6 mm travel beyond the clearance"}
  x_0:    {value: 0.0005, unit: m, description: "pack clearance (piston travel to the kiss point)", source: "estimate: 0.1-0.2 mm per friction face"}
  F_r0:   {value: 600.0, unit: N, description: return spring preload at the retracted stop, source: "estimate: kiss-point pressure F_r0/A_p = 0.49 bar"}
  k_r:    {value: 2.0e5, unit: N/m, description: return spring rate, source: "estimate: 100 N over the clearance"}
  k_stop: {value: 1.0e8, unit: N/m, description: stiffness of the retracted-piston stop, source: "modelling choice: a stiff one-sided spring"}
  b_c:    {value: 6000.0, unit: N*s/m, description: piston and pack structural damping, source: "estimate: damping ratio about 0.95 of the piston on the pack"}
inputs:
  u_coil: {unit: V, default: 0, description: "coil voltage: a PWM train 0/V_s, or its mean V_s·D"}
  P_line: {unit: Pa, default: 1.0e6, description: "line (pump) pressure, gauge"}
signals:
  x_p:     {type: saturation, input: "plunger_spring.q", min: 0, max: X_p, description: "plunger stroke, clipped to the pilot's travel [m]"}
  x_s:     {type: saturation, input: "spool_spring.q", min: 0, max: X_s, description: "spool stroke, clipped to the lands' travel [m]"}
  N_clamp: {type: function, expr: "k_c*max(pack.q - x_0, 0)", description: "clamp force of the piston on the clutch plates [N]"}
  p_clutch: {type: function, expr: "cavity.e", description: "clutch cavity pressure [Pa]"}
elements:
  coil_v:   {type: MSe, effort: u_coil, description: coil voltage (PWM driver)}
  j_i:      {type: "1", description: coil current}
  coil_r:   {type: R, resistance: R_c, description: coil resistance}
  coil_l:   {type: I, inductance: L_c, description: coil inductance}
  solenoid: {type: GY, modulus: K_f, description: "electromechanical coupling F = K_f i, u = K_f v"}
  j_xp:     {type: "1", description: plunger velocity}
  plunger:  {type: I, mass: m_p, description: plunger mass}
  plunger_spring: {type: C, stiffness: k_p, description: "plunger return spring (state: stroke x_p)"}
  plunger_damper: {type: R, resistance: b_p, description: plunger damping}
  line:     {type: Se, effort: P_line, description: line (pump) pressure}
  j_line:   {type: "0", description: line pressure node}
  j_sup:    {type: "1", description: pilot supply orifice flow}
  o_sup:    {type: MR, flow: "C_d*(a_u + w_p*x_p)*sqrt(2/rho)*e/(e**2 + p_t**2)**0.25",
             description: "pilot supply orifice, opened by the plunger (Merritt Eq. 2-38)"}
  j_s:      {type: "0", description: pilot (solenoid cavity) pressure p_s}
  cav_s:    {type: C, compliance: V_s_ch/beta, description: pilot cavity oil compliance C_s}
  o_dr:     {type: MR, flow: "C_d*(a_u + w_p*(X_p - x_p))*sqrt(2/rho)*e/(e**2 + p_t**2)**0.25",
             description: "pilot drain orifice to the sump, closed by the plunger"}
  spool_area: {type: TF, ratio: 1/A_s, description: "pilot pressure on the spool end: p = F/A_s, v = Q/A_s"}
  j_xs:     {type: "1", description: spool velocity}
  spool:    {type: I, mass: m_s, description: spool mass}
  spool_spring: {type: C, stiffness: k_s, description: "spool spring (state: stroke x_s)"}
  spool_damper: {type: R, resistance: b_s, description: spool viscous friction}
  j_land:   {type: "1", description: supply land flow (line to spool chamber)}
  land_sup: {type: MR, flow: "C_d*(a_u + w_s*x_s)*sqrt(2/rho)*e/(e**2 + p_t**2)**0.25",
             description: "supply land, line to spool chamber, opened as the spool moves right"}
  j_c:      {type: "0", description: spool chamber pressure p_c}
  chamber:  {type: C, compliance: V_c_ch/beta, description: spool chamber oil compliance C_c}
  land_vent: {type: MR, flow: "C_d*(a_u + w_s*(X_s - x_s))*sqrt(2/rho)*e/(e**2 + p_t**2)**0.25",
              description: "vent land, spool chamber to vent, opened as the spool moves left"}
  j_pipe:   {type: "1", description: line flow to the clutch}
  pipe:     {type: I, inertia: I_l, description: "oil inertance of the line, rho L / A"}
  pipe_r:   {type: R, resistance: R_l, description: laminar line resistance}
  j_cl:     {type: "0", description: clutch cavity pressure p_cl}
  cavity:   {type: C, effort: "q*beta/V_cl + (1/k_vap - 1)*beta/V_cl*min(q - p_vap*V_cl/beta, 0)",
             description: "clutch cavity oil compliance V_cl/beta, k_vap times softer below the vapour pressure (cavitation)"}
  leak:     {type: R, resistance: R_leak, description: piston seal leakage to the sump}
  piston_area: {type: TF, ratio: 1/A_p, description: "pressure on the piston: p = F/A_p, Q = A_p v"}
  j_xc:     {type: "1", description: piston velocity}
  piston:   {type: I, mass: m_c, description: piston and pressure plate}
  pack:     {type: C, effort: "F_r0 + k_r*q + k_c*max(q - x_0, 0) + k_stop*min(q, 0)",
             description: "return spring, pack contact beyond the clearance and the retracted stop (state: piston travel x_c)"}
  pack_damper: {type: R, resistance: b_c, description: piston and pack damping}
bonds:
  - coil_v -> j_i
  - j_i -> coil_r
  - j_i -> coil_l
  - j_i -> solenoid.in
  - solenoid.out -> j_xp
  - j_xp -> plunger
  - j_xp -> plunger_spring
  - j_xp -> plunger_damper
  - line -> j_line
  - j_line -> j_sup
  - j_sup -> o_sup
  - j_sup -> j_s
  - j_s -> cav_s
  - j_s -> o_dr
  - j_s -> spool_area.in
  - spool_area.out -> j_xs
  - j_xs -> spool
  - j_xs -> spool_spring
  - j_xs -> spool_damper
  - j_line -> j_land
  - j_land -> land_sup
  - j_land -> j_c
  - j_c -> chamber
  - j_c -> land_vent
  - j_c -> j_pipe
  - j_pipe -> pipe
  - j_pipe -> pipe_r
  - j_pipe -> j_cl
  - j_cl -> cavity
  - j_cl -> leak
  - j_cl -> piston_area.in
  - piston_area.out -> j_xc
  - j_xc -> piston
  - j_xc -> pack
  - j_xc -> pack_damper
