# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# One cylinder of a ported two-stroke spark-ignition engine (library submodel):
# the chapter's single-cylinder engine of §1.7-1.8 (Eq. 6.14-6.39, Fig. 6.9-6.15).
#
#   port crank (crank.in: crankshaft angular speed ω, torque): power flows IN here
#              when the crank drives the piston (compression, motoring), so draw the
#              bond towards it (`- j_crankshaft -> cyl.crank`); when the gas drives
#              the crank the power on that bond is negative
#   port heat  (0-junction j_heat: block temperature T_b, entropy flow Ṡ): heat flows
#              OUT of the cylinder into the engine block (`- cyl.heat -> j_block`);
#              connect it to a thermal capacity whose effort is T_b
#   input theta: crankshaft angle [rad], zero at t = 0 (bind it to the flywheel's
#              angle, `inputs: {theta: flywheel.q}`); the cylinder's own crank angle
#              from its top dead centre is θ = theta + phase
#
#   crank.in <- MTF:crank -> 1_piston{RS:ring_friction -> 0_heat, Se:crankcase}
#                            1_piston -> TF:A_P -> CF:chamber.V               (−P, V̇: true)
#   Se:intake -> 1_i{MR:port_i} -> 0_m -> CF:chamber.m                         (P, ṁ: pseudo)
#                                  0_m -> 1_o{MR:port_o} -> Se:exhaust
#   MSf: work, enthalpy_i, enthalpy_o, combustion, to_block -> 0_E -> CF:chamber.E  (T, Ė: pseudo)
#   MSf:heat_in (Ṡ = Q̇_gb/T_b) -> 0_heat ; RS:ring_friction.heat -> 0_heat ; 0_heat = port heat
#
# Kinematics (Eq. 6.14-6.17). As in models/drivetrain/slider_crank.yaml the MTF is
# written crank -> piston with n = 1/μ_T = r[(r/l) sin 2θ/(2 sqrt(1 − (r/l)² sin²θ)) + sin θ]
# (piston speed = n·ω, crank torque = n·piston force), finite at the dead centres
# where the chapter's μ_T of Eq. 6.17 is infinite. The piston displacement x is
# measured from top dead centre away from the head, x = r(1 − cos θ) + l − sqrt(l² − r² sin²θ),
# so V = V_c + A_P x and V̇ = A_P ẋ. The chapter (Eq. 6.25, Fig. 6.11) counts ẋ_P
# towards the head (V̇ = −A_P ẋ_P, F_P = −P A_P); here the TF A_P takes ẋ in and gives
# V̇ = A_P ẋ, and its input effort A_P·(−P) is the gas force on the piston in the
# +x direction with the volume-port convention of models/engine/gas_chamber.yaml.
# The atmosphere under the piston (P_0 A_P of Eq. 6.25) is the source `crankcase`
# (the bond points into it: it absorbs P_0 A_P ẋ when the piston moves down); over a
# revolution it does no net work.
#
# Gas (Eq. 6.19-6.24). The 3-port pseudo C-field of models/engine/gas_chamber.yaml,
# states ∫ṁ, ∫V̇, ∫Ė from zero. The initial volume follows from the piston position
# at t = 0 (theta = 0, θ = phase): V_0 = V_c + A_P x(phase), and m_0, E_0 from Eq. 6.24
# at P_0, T_0 (signals of parameters, as in the gas chamber; a scenario's `initial:`
# takes numbers only).
#
# Friction. The chapter's piston-cylinder resistance R_P (Eq. 6.25) is the RS element
# `ring_friction` (§1.8.2): force R_P ẋ, and its heat R_P ẋ² enters the block as the
# entropy flow R_P ẋ²/T_b at the heat port. The text of §1.8.2 says this heat goes to
# the metallic body, but the body's balance Eq. 6.37 omits it (only λ_gb(T − T_b) and
# λ_ba(T_b − T_0) appear); here it is included.
#
# Heat to the block (Eq. 6.36-6.37). The gas loses Q̇_gb = λ_gb (T − T_b) (MSf
# `to_block` on 0_E, pseudo side) and the block receives the same heat as the true
# entropy flow Ṡ = Q̇_gb/T_b (MSf `heat_in` on 0_heat). The block itself (thermal C,
# cooling λ_ba(T_b − T_0) to the air) is outside, shared by all cylinders of an engine.
#
# Cycle: two-stroke. The chapter shows a two-stroke valve timing diagram
# (Fig. 6.12) and fires eight cylinders at 45° crank intervals (§1.11): 8 × 45° = 360°,
# one firing per cylinder per revolution, i.e. a two-stroke cycle. A four-stroke
# cycle would need a 720° cam phase and other timings (not built here: the expression
# language has no mod/floor, so the 720° windows would be written on the half angle,
# e.g. ignition on sin((θ − θ_t)/2) rising and valve windows on cos(θ/2 − centre),
# with cam-driven valve lift tables instead of piston ports, and a four-stroke V8
# fires every 90°, not 45°).
# Gas exchange through piston-controlled ports, symmetric about bottom dead centre
# as in a loop-scavenged two-stroke: the exhaust port opens at theta_EO = 100° after
# TDC and closes at 260°, the inlet (transfer) port opens at 120° and closes at 240°
# (timings of the order given for loop-scavenged two-strokes by Heywood,
# Internal Combustion Engine Fundamentals, 1988, §6.6, and Blair, The Basic Design
# of Two-Stroke Engines, 1990; chosen for this example). A rectangular port whose
# bottom edge is at the piston's BDC position is uncovered in proportion to the
# piston travel past its top edge, so the discharge coefficient as a function of
# crank angle is C_d(θ) = C_d,max · max(0, x(θ) − x(θ_open))/(2r − x(θ_open)): the
# port-area ("lift") table of such a port in closed form, 0 outside the open
# interval, 1 at BDC. Each port passes flow in its own direction only (Eq. 6.28-6.29,
# the corrected nozzle law of models/engine/gas_chamber.yaml, with its sqrt
# regularisation).
#
# Scavenge pressure (a documented departure). The chapter's inlet draws from the
# atmosphere (P_0, T_0 in Eq. 6.28, 6.33). A two-stroke whose inlet is at P_0 can take
# in charge only while the descending piston holds P below P_0, after blow-down; with
# the ports above, a run at 1500 rpm trapped about 0.12 g of fresh charge of the 0.6 g
# the cylinder could hold, and the engine barely sustains its own friction. Real two-strokes
# deliver the charge from a crankcase or blower pump; here the inlet's upstream state
# is P_s, T_s (defaults 1.5 bar, T_0), a pressure source: the pump and its work are not
# modelled (the enthalpy ṁ_i C_p T_s enters the gas as Eq. 6.33 says). Setting
# P_s = P_0 restores the chapter's intake.
#
# Fuel (Eq. 6.38, §1.8.4). ṁ_f = α ṁ_i with α the fuel-air ratio (an input: the
# throttle sets it, §1.8.3). m_f is an integrator reset to zero at the end of each
# combustion window (the chapter resets it "every time after the exhaust": "any
# unburnt fuel is discarded completely with the exhaust"). Between the end of the
# burn and the opening of the inlet port no charge enters, so resetting at the end
# of the burn (while the burn ends before θ = theta_IO, i.e. below about 2000 rad/s)
# gives the same m_f as resetting at the exhaust, with one event less per cylinder
# and revolution (each event restarts the implicit solver). Documented choice:
# while both ports are open the charge that leaves through the exhaust takes its
# fuel with it in proportion to the fuel's mass fraction, ṁ_f = α ṁ_i − (m_f/m) ṁ_o
# (the chapter's single zone; without it fuel short-circuited to the exhaust would
# still be burnt).
#
# Combustion (Eq. 6.39). Q̇_c = η m_f q_hc/Δt for Δt after the crank passes θ_t just
# after TDC. The window is kept by two events: `ignite` when θ crosses θ_t (every
# revolution: sin(θ − θ_t) rising) sets burning = 1 and t_ign = t; `burnt` at
# t = t_ign + Δt sets burning = 0 and m_f = 0. Exactly η m_f q_hc is released per cycle (the
# ports are shut and m_f constant during the window); the chapter's crank window
# θ_t < θ < θ_t + Δt θ̇ is the same interval at constant speed. η is a constant
# (the chapter's efficiency map [24] is not given).
#
# Typos of the chapter corrected: Eq. 6.26 (2/(γ + 1), not 2/(γ − 1)) and the bracket
# exponent (γ + 1)/γ of Eq. 6.28-6.29, as in models/engine/gas_chamber.yaml.
#
# Numbers. Table 6.1 (the chapter's engine parameters, from its ref. [7]) is lost;
# none of the values below are the chapter's. Geometry: the 86 mm × 86 mm cylinder,
# r/l = 0.30 and compression ratio 10 of models/drivetrain/slider_crank.yaml and
# models/engine/gas_chamber.yaml; other sources per parameter.
bgc: 1
model: engine_cylinder
description: >
  One two-stroke cylinder (§1.7-1.8, Eq. 6.14-6.39): slider-crank MTF, piston TF,
  RS ring friction heating the block, 3-port pseudo C-field (m, V, E), inlet and
  exhaust ports as nozzle MR elements with crank-angle-dependent discharge
  coefficients, fuel integrator with reset, combustion window after TDC and heat
  loss to the block. Ports crank (rotation) and heat (block temperature).
ports:
  crank: {to: crank.in, description: "crankshaft (effort: torque, flow: angular speed); power in when motoring"}
  heat:  {to: j_heat, description: "engine block (effort: temperature T_b, flow: entropy flow); heat flows out"}
inputs:
  theta: {unit: rad, default: 0, description: "crankshaft angle, zero at t = 0 (bind to the flywheel angle)"}
  alpha: {unit: "1", default: 0, description: "fuel-air ratio α of the inlet flow, ṁ_f = α ṁ_i (set by the throttle)"}
parameters:
  Rg:    {value: 287.0, unit: J/(kg*K), description: "characteristic gas constant of air (R of Eq. 6.20-6.29)",
          source: "Çengel & Boles, Thermodynamics: An Engineering Approach, Table A-2", latex: "R"}
  Cv:    {value: 718.0, unit: J/(kg*K), description: "specific heat of air at constant volume (Eq. 6.19)",
          source: "Çengel & Boles, Thermodynamics: An Engineering Approach, Table A-2 (air at 300 K)", latex: "C_{v}"}
  P_0:   {value: 101325.0, unit: Pa, description: "atmospheric pressure (Eq. 6.24-6.29)",
          source: "ISO 2533 standard atmosphere, sea level", latex: "P_{0}"}
  T_0:   {value: 288.15, unit: K, description: "atmospheric temperature (Eq. 6.24, 6.28, 6.33, 6.37)",
          source: "ISO 2533 standard atmosphere, sea level", latex: "T_{0}"}
  r_crank: {value: 0.043, unit: m, description: "crank radius r (half the stroke, Eq. 6.14-6.17)",
            source: "86 mm stroke, as models/drivetrain/slider_crank.yaml; chosen for this example"}
  l_rod: {value: 0.143, unit: m, description: "connecting-rod length l (Eq. 6.14-6.17)",
          source: "r/l = 0.30, inside the usual 0.28-0.33 (van Basshuysen & Schäfer, Internal Combustion Engine Handbook)"}
  A_P:   {value: 5.808805e-3, unit: m^2, description: "piston area A_P = π/4·(86 mm)² (Eq. 6.25)",
          source: "86 mm bore, as models/drivetrain/slider_crank.yaml", latex: "A_{P}"}
  V_c:   {value: 5.55064e-5, unit: m^3, description: "clearance volume V_c = V_s/(r_c − 1), swept volume V_s = 2 r A_P",
          source: "compression ratio r_c = 10, typical of spark-ignition engines (Heywood 1988, ch. 1); as models/engine/gas_chamber.yaml", latex: "V_{c}"}
  phase: {value: 0.0, unit: rad, description: "crank angle of this cylinder at theta = 0 (θ = theta + phase; 0: at TDC at the start)",
          source: "§1.11: successive cylinders of the V8 at 45° steps"}
  R_p:   {value: 27.0, unit: N*s/m, description: "viscous piston-cylinder friction R_P (Eq. 6.25), heat to the block (RS)",
          source: "estimate: the friction work per revolution, ≈ R_p ω π r², equals 0.5 bar × V_s at 1500 rpm, about half (the piston assembly's share) of the friction mean effective pressure fmep ≈ 1.2 bar there (Heywood 1988, §13.6: fmep = 0.97 + 0.15 N/1000 + 0.05 (N/1000)² bar)"}
  P_s:   {value: 1.5e5, unit: Pa, description: "scavenge pressure upstream of the inlet port (P_0 in the chapter's Eq. 6.28)",
          source: "crankcase- or blower-scavenged two-strokes deliver the charge at 1.2-1.5 bar (of the order of Heywood 1988, §6.6); 1.5 bar chosen for this example; P_s = P_0 gives the chapter's Eq. 6.28", latex: "P_{s}"}
  T_s:   {value: 288.15, unit: K, description: "temperature upstream of the inlet port (T_0 in Eq. 6.28, 6.33)",
          source: "the charge at ambient temperature (the chapter's T_0)", latex: "T_{s}"}
  Cd_i:  {value: 0.7, unit: "1", description: "discharge coefficient of the inlet port, fully open",
          source: "as models/engine/gas_chamber.yaml (order of port and valve discharge coefficients, Heywood 1988, ch. 6)", latex: "C_{d,i}"}
  A_vi:  {value: 9.621e-4, unit: m^2, description: "full opening area of the inlet port (A_vi of Eq. 6.28)",
          source: "as models/engine/gas_chamber.yaml; chosen for this example", latex: "A_{v,i}"}
  Cd_o:  {value: 0.7, unit: "1", description: "discharge coefficient of the exhaust port, fully open",
          source: "as Cd_i", latex: "C_{d,o}"}
  A_vo:  {value: 7.069e-4, unit: m^2, description: "full opening area of the exhaust port (A_vo of Eq. 6.29)",
          source: "as models/engine/gas_chamber.yaml; chosen for this example", latex: "A_{v,o}"}
  ports_open: {value: 1.0, unit: "1", description: "1: ports work; 0: ports sealed (validation of the closed cylinder)",
               source: "modelling switch"}
  theta_EO: {value: 1.745329, unit: rad, description: "exhaust port opens (100° after TDC; closes at 360° − 100°)",
             source: "loop-scavenged two-stroke port timing, of the order of Heywood 1988 §6.6 and Blair 1990; chosen for this example"}
  theta_IO: {value: 2.094395, unit: rad, description: "inlet (transfer) port opens (120° after TDC; closes at 240°)",
             source: "as theta_EO; chosen for this example"}
  psi_reg: {value: 1.0e-6, unit: "1", description: "regularisation width of sqrt(ψ) in the nozzle law",
            source: "as models/engine/gas_chamber.yaml (ThermoPower sqrtReg)", latex: "\\delta_{\\psi}"}
  lam_gb: {value: 12.0, unit: W/K, description: "gas-to-block heat transfer coefficient λ_gb (Eq. 6.36-6.37)",
           source: "cycle-averaged coefficient h ≈ 500 W/(m² K) (order of Woschni's correlation at part load, Heywood 1988, §12.4) times ≈ 0.025 m² of wall at mid-stroke; chosen for this example", latex: "\\lambda_{gb}"}
  q_hc:  {value: 44.40e6, unit: J/kg, description: "lower heating value of gasoline (q_hc of Eq. 6.38)",
          source: "chapter §1.8.4: 44.40 MJ/kg", latex: "q_{hc}"}
  eta_c: {value: 0.95, unit: "1", description: "combustion efficiency η (Eq. 6.38), constant",
          source: "SI engines at lean to stoichiometric mixtures burn 95-98 % of the fuel (Heywood 1988, §4.9.4); the chapter's map [24] is not given"}
  theta_t: {value: 0.0349066, unit: rad, description: "crank angle θ_t at which combustion starts, just after TDC (2°, Eq. 6.39)",
            source: "chapter §1.8.4 (\"just passed the top dead center\"); 2° chosen for this example"}
  dt_burn: {value: 0.001, unit: s, description: "combustion duration Δt (Eq. 6.39)",
            source: "chapter: a short, near-impulse window; 1 ms is 9° of crank at 1500 rpm and 25° at 4000 rpm, shorter than the 30-60° of real burns (Heywood 1988, §9.2), as the chapter assumes; chosen for this example"}
signals:
  gam:   {type: function, expr: "1 + Rg/Cv", description: "γ = C_p/C_v = 1 + R/C_v"}
  P_cr:  {type: function, expr: "(2/(gam + 1))**(gam/(gam - 1))", description: "critical pressure ratio, Eq. 6.26 corrected"}
  th:    {type: function, expr: "theta + phase", description: "crank angle of this cylinder from its TDC [rad]"}
  x_p:   {type: function, expr: "r_crank*(1 - cos(th)) + l_rod - sqrt(l_rod**2 - r_crank**2*sin(th)**2)",
          description: "piston displacement from TDC, away from the head [m]"}
  x_EO:  {type: function, expr: "r_crank*(1 - cos(theta_EO)) + l_rod - sqrt(l_rod**2 - r_crank**2*sin(theta_EO)**2)",
          description: "piston position at which the exhaust port opens [m]"}
  x_IO:  {type: function, expr: "r_crank*(1 - cos(theta_IO)) + l_rod - sqrt(l_rod**2 - r_crank**2*sin(theta_IO)**2)",
          description: "piston position at which the inlet port opens [m]"}
  u_o:   {type: function, expr: "ports_open*max(x_p - x_EO, 0)/(2*r_crank - x_EO)",
          description: "exhaust port open fraction: C_do(θ) = Cd_o·u_o"}
  u_i:   {type: function, expr: "ports_open*max(x_p - x_IO, 0)/(2*r_crank - x_IO)",
          description: "inlet port open fraction: C_di(θ) = Cd_i·u_i"}
  V_0:   {type: function, expr: "V_c + A_P*(r_crank*(1 - cos(phase)) + l_rod - sqrt(l_rod**2 - r_crank**2*sin(phase)**2))",
          description: "initial volume from the initial piston position [m^3]"}
  m_0:   {type: function, expr: "P_0*V_0/(Rg*T_0)", description: "initial mass, Eq. 6.24 [kg]"}
  E_0:   {type: function, expr: "m_0*Cv*T_0", description: "initial internal energy, Eq. 6.24 [J]"}
  m_gas: {type: function, expr: "m_0 + chamber.m.q", description: "mass in the cylinder [kg]"}
  V_gas: {type: function, expr: "V_0 + chamber.V.q", description: "cylinder volume [m^3]"}
  E_gas: {type: function, expr: "E_0 + chamber.E.q", description: "internal energy of the gas [J]"}
  P_gas: {type: function, expr: "chamber.m.e", description: "cylinder pressure (Eq. 6.23) [Pa]"}
  T_gas: {type: function, expr: "chamber.E.e", description: "gas temperature (Eq. 6.22) [K]"}
  T_b:   {type: function, expr: "ring_friction.heat.e", description: "block temperature seen at the heat port [K]"}
  P_bar: {type: function, expr: "P_gas/1e5", description: "cylinder pressure in bar (for P-V plots) [bar]"}
  V_cm3: {type: function, expr: "V_gas*1e6", description: "cylinder volume in cm³ (for P-V plots) [cm^3]"}
  Pr_i:  {type: function, expr: "if_(P_gas/P_s > P_cr, P_gas/P_s, P_cr)", description: "inlet pressure ratio P/P_s (Eq. 6.27)"}
  Pr_o:  {type: function, expr: "if_(P_0/P_gas > P_cr, P_0/P_gas, P_cr)", description: "exhaust pressure ratio (Eq. 6.27)"}
  psi_i: {type: function, expr: "Pr_i**(2/gam) - Pr_i**((gam + 1)/gam)", description: "bracket of Eq. 6.28, corrected"}
  psi_o: {type: function, expr: "Pr_o**(2/gam) - Pr_o**((gam + 1)/gam)", description: "bracket of Eq. 6.29, corrected"}
  m_f:   {type: integrator, input: "alpha*port_i.f - m_f.x/m_gas*port_o.f",
          description: "fuel in the cylinder m_f (Eq. 6.38), reset at the end of each burn [kg]"}
  Q_c:   {type: function, expr: "burning*eta_c*m_f.x*q_hc/dt_burn", description: "combustion heat release rate (Eq. 6.39) [W]"}
discrete:
  burning: {initial: 0, description: "1 inside the combustion window"}
  t_ign:   {initial: -1, unit: s, description: "time of the last ignition"}
events:
  ignite:    {when: "sin(th - theta_t)", direction: rising, set: {burning: 1, t_ign: t},
              description: "θ passes θ_t just after TDC: combustion window opens (Eq. 6.39)"}
  burnt:     {when: "t - t_ign - dt_burn", direction: rising, set: {burning: 0, m_f.x: 0},
              description: "Δt after ignition: combustion window closes, the fuel is burnt and its count restarts"}
elements:
  crank:    {type: MTF,
             ratio: "r_crank*((r_crank/l_rod)*sin(2*th)/(2*sqrt(1 - (r_crank/l_rod)**2*sin(th)**2)) + sin(th))",
             description: "slider-crank, 1/μ_T of Eq. 6.17: piston speed = n·ω, crank torque = n·piston force"}
  j_piston: {type: "1", description: "piston speed ẋ (away from the head)"}
  crankcase: {type: Se, effort: "P_0*A_P", description: "atmosphere under the piston, P_0 A_P towards the head (Eq. 6.25)"}
  ring_friction: {type: RS, resistance: R_p, description: "piston-cylinder friction R_P ẋ; its heat R_P ẋ² goes to the block (§1.8.2)"}
  piston:   {type: TF, ratio: A_P, description: "piston area: V̇ = A_P ẋ, gas force A_P·(−P) on the piston"}
  chamber:  {type: CF, ports: [m, V, E],
             effort: {m: "Rg*(E_0 + q_E)/(Cv*(V_0 + q_V))",
                      V: "-Rg*(E_0 + q_E)/(Cv*(V_0 + q_V))",
                      E: "(E_0 + q_E)/((m_0 + q_m)*Cv)"},
             description: "3-port pseudo C-field: P at the mass port, −P at the volume port (Eq. 6.23), T at the energy port (Eq. 6.22)"}
  intake:   {type: Se, effort: P_s, description: "scavenge air at P_s upstream of the inlet port"}
  j_i:      {type: "1", description: "inlet mass flow ṁ_i; pressure drop P_s − P"}
  port_i:   {type: MR,
             flow: "if_(e > 0, u_i*Cd_i*A_vi*P_s/sqrt(T_s)*sqrt(2*gam/(Rg*(gam - 1)))*psi_i/(psi_i**2 + psi_reg**2)**(1/4), 0)",
             description: "inlet nozzle flow, Eq. 6.28 (corrected), only into the cylinder"}
  j_m:      {type: "0", description: "material balance (0_H of Fig. 6.13)"}
  j_o:      {type: "1", description: "exhaust mass flow ṁ_o; pressure drop P − P_0"}
  port_o:   {type: MR,
             flow: "if_(e > 0, u_o*Cd_o*A_vo*P_gas/sqrt(T_gas)*sqrt(2*gam/(Rg*(gam - 1)))*psi_o/(psi_o**2 + psi_reg**2)**(1/4), 0)",
             description: "exhaust nozzle flow, Eq. 6.29 (corrected), only out of the cylinder"}
  exhaust:  {type: Se, effort: P_0, description: "atmosphere downstream of the exhaust port (the bond points into it)"}
  j_E:      {type: "0", description: "energy balance of the gas (0_T of Fig. 6.13-6.14, Eq. 6.36)"}
  work:     {type: MSf, flow: "chamber.V.e*chamber.V.f", description: "work on the gas −P V̇ (Eq. 6.35)"}
  enthalpy_i: {type: MSf, flow: "port_i.f*(Cv + Rg)*T_s", description: "enthalpy in, Q̇_i = ṁ_i C_p T_s (Eq. 6.33 with T_s for T_0)"}
  enthalpy_o: {type: MSf, flow: "-port_o.f*(Cv + Rg)*chamber.E.e", description: "enthalpy out, Q̇_o = ṁ_o C_p T (Eq. 6.34)"}
  combustion: {type: MSf, flow: "Q_c", description: "combustion heat Q̇_c (Eq. 6.39, MSf of Fig. 6.14)"}
  to_block: {type: MSf, flow: "-lam_gb*(chamber.E.e - ring_friction.heat.e)", description: "heat to the block, −λ_gb (T − T_b) (Eq. 6.36)"}
  j_heat:   {type: "0", description: "block temperature T_b at the cylinder (0_Tb of Fig. 6.13)"}
  heat_in:  {type: MSf, flow: "lam_gb*(chamber.E.e - ring_friction.heat.e)/ring_friction.heat.e",
             description: "the same heat into the block as entropy flow λ_gb (T − T_b)/T_b (Eq. 6.37)"}
bonds:
  - crank.out -> j_piston
  - j_piston -> crankcase
  - j_piston -> ring_friction.port
  - {from: j_piston, to: piston.in}
  - {from: piston.out, to: chamber.V, name: b_V, description: "volume port: −P and V̇, true power −P V̇ into the gas"}
  - intake -> j_i
  - j_i -> port_i
  - j_i -> j_m
  - {from: j_m, to: chamber.m, name: b_m, pseudo: true, description: "mass port: P and ṁ (pseudo)"}
  - j_m -> j_o
  - j_o -> port_o
  - j_o -> exhaust
  - work -> j_E
  - enthalpy_i -> j_E
  - enthalpy_o -> j_E
  - combustion -> j_E
  - to_block -> j_E
  - {from: j_E, to: chamber.E, name: b_E, pseudo: true, description: "energy port: T and Ė (pseudo)"}
  - ring_friction.heat -> j_heat
  - heat_in -> j_heat
