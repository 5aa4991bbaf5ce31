# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# SOFC system with balance of plant and temperature control (chapter §9.5.5–9.6,
# Figs. 6.101–6.106). The cell is the true bond graph of models/fuelcell/sofc_cell.yaml
# (same channels, convection fields, reaction junction and thermal network; read that
# file for the derivation and the notes on the text), changed as §9.5.6 describes:
#   - the MEA solid in three control volumes, anode (0_an,s), electrolyte (0_el) and
#     cathode (0_ca,s), joined by conduction fields k_ae and k_ec (Eq. 6.143);
#   - the overvoltage split in three RS fields (Eq. 6.148 and the text after it):
#     eta_o (ohmic, Ṡ to the electrolyte), eta_a (anode activation, Ṡ to the anode
#     solid), eta_c (cathode activation and concentration, Ṡ to the cathode solid);
#   - radiation between the anode solid and interconnect 1 (rd1) and between the
#     cathode solid and interconnect 2 (rd2) (Eq. 6.149–6.150, models/lib/radiation.yaml);
#   - the reaction entropy (Eq. 6.146) of the anode species to the anode solid, of O2
#     to the cathode solid (where each half-reaction takes place);
#   - the inlet temperatures of the channels are the cold-fluid temperatures of the
#     heat exchangers (T_ai = HX1's T_c, T_ci = HX2's T_c): the supply reservoirs are
#     modulated effort sources of T and of μ_i(T, p_i) (§9.5.5).
# Balance of plant (pseudo bond graphs, T and Ḣ; models/lib/bop_*.yaml):
#   cell exhausts (ao, co) → ab (afterburner: all H2 burnt) → hx1 hot → hx2 hot → stack
#   fuel at T_cold → hx1 cold → anode inlet;  air at T_cold → hx2 cold → cathode inlet
# The afterburner is modulated by the four outlet species mass flows and the exhaust
# temperature (the c_p-weighted mix of the anode and cathode gas temperatures; the
# chapter names the cathode temperature, which the cathode flow dominates); the heat
# exchangers by the mass flows (NTU law, counterflow) and their inlet temperatures.
# The heat exchanger and afterburner are ideal hydraulically (§9.5.5: "the hydraulic
# storage is neglected … the hydraulic resistance has been already modeled at the fuel
# cell exit"): the cell's outlet valves discharge to 1 bar.
#
# Valves. The four valves are the cell's convection fields ai, ao, ci, co with the
# linear law ṁ = K x (p_a − p_b) (Eq. 6.122). §9.5.6 uses the isentropic nozzle of
# Eq. 6.151 (models/lib/bop_nozzle_valve.yaml) instead; that part is a pseudo p–ṁ
# element and the true-bond-graph convection field (which carries μ and Ṡ) has only the
# linear law, so the nozzle law is not used here. For the small pressure drops of the
# cell (2–3 kPa in 1 bar, far from choking) Eq. 6.151 is itself linear in Δp to within
# about Δp/(2p) = 1.5 %, so the feedforward argument below holds for both.
#
# Control (§9.6). Primary (feedforward) controller: all four valve positions
# proportional to the current, x = i/i_0 (i_0 the design current). The reaction flows
# are proportional to i, so the design channel pressures, compositions, FU and OU are
# a steady state at every current if the temperatures stay (linear valves). They do not:
# the heat released per unit of air changes with the current density. Secondary PI
# controller: u = k_p e + k_i ∫e on e = T_ca − T_set, added to both cathode valve
# positions, x_ci = x_co = i/i_0 + u (the chapter adds it to x_ci and x_co); moving
# both cathode valves together keeps the cathode pressure near its design value.
# closed_loop = 0 disconnects the PI (its error input is multiplied by closed_loop, so
# its integrator stays at 0): open loop, feedforward only.
#
# Numbers. The cell is sofc_cell's design (0.3 A/cm², FU 0.8, OU 0.125) scaled to the
# chapter's 100 A: area, channel volumes, valve coefficients, masses and conductances
# times 10/3 (333.3 cm², e.g. 18.3 cm × 18.3 cm). The chapter gives none of the BOP and
# thermal values (it refers to [70–75]); every value below without a § is chosen or
# from the literature cited beside it, not from the book.
bgc: 1
model: sofc_system
description: >
  SOFC system (§9.5.5–9.6, Fig. 6.104): the true-bond-graph cell with a three-volume MEA,
  radiation and split overvoltage fields, fed through heat exchangers HX1/HX2 heated by
  the afterburner exhaust (pseudo bond graphs), four valves set by a feedforward
  proportional to the current and a PI loop on the cathode gas temperature acting on
  the cathode valves (closed_loop = 0: feedforward only).
parameters:
  F:      {value: 96485.33212, unit: C/mol, description: Faraday constant, source: "CODATA 2018 (exact: N_A·e)"}
  n_e:    {value: 2.0, unit: "1", description: electrons per H2, source: "H2 + O2- -> H2O + 2 e-", latex: "n_{e}"}
  nu_H:   {value: 1.0, unit: "1", description: stoichiometric coefficient of H2, source: "H2 + 1/2 O2 -> H2O", latex: "\\nu_{H}"}
  nu_O:   {value: 0.5, unit: "1", description: stoichiometric coefficient of O2, source: "H2 + 1/2 O2 -> H2O", latex: "\\nu_{O}"}
  nu_W:   {value: 1.0, unit: "1", description: stoichiometric coefficient of H2O, source: "H2 + 1/2 O2 -> H2O", latex: "\\nu_{W}"}
  A_cm2:  {value: 333.3333, unit: cm^2, description: active cell area, source: "sofc_cell's 100 cm² (0.3 A/cm² at 30 A) scaled to the chapter's 100 A (§9.6)", latex: "A_{c}"}
  A_m2:   {value: 0.03333333, unit: m^2, description: "active cell area in m² (radiating and conducting area)", source: "A_cm2 x 1e-4", latex: "A_{m}"}
  i0_an:  {value: 0.65, unit: A/cm^2, description: anode exchange current density, source: "Chan, Khor & Xia, J. Power Sources 93 (2001) 130-140", latex: "i_{0,an}"}
  i0_ca:  {value: 0.25, unit: A/cm^2, description: cathode exchange current density, source: "Chan, Khor & Xia, J. Power Sources 93 (2001) 130-140", latex: "i_{0,ca}"}
  i_L:    {value: 10.0, unit: A/cm^2, description: "limiting current density (the concentration loss is put on the cathode, where O2 diffusion limits)", source: "§9.5.4 (i_L = 10 A/cm²)", latex: "i_{L}"}
  R_ohm:  {value: 0.68, unit: ohm*cm^2, description: area-specific ohmic resistance, source: "Achenbach, J. Power Sources 49 (1994) 333-348: YSZ ρ = 2.94e-5 exp(10350/T) Ω m at 1073.15 K times 150 µm", latex: "R_{ohm}"}
  V_an:   {value: 1.6667e-5, unit: m^3, description: anode channel volume, source: "sofc_cell's 5 cm³ x 10/3"}
  V_ca:   {value: 1.6667e-5, unit: m^3, description: cathode channel volume, source: "sofc_cell's 5 cm³ x 10/3"}
  T_cold: {value: 300.0, unit: K, description: temperature of the fuel and air delivered to the heat exchangers, source: "chosen: ambient (after the fuel regulator and the air blower)"}
  pH_fs:  {value: 1.0185e5, unit: Pa, description: H2 partial pressure of the fuel supply, source: "as sofc_cell: 1.05 bar of 3 % humidified hydrogen (0.97 x 1.05 bar)"}
  pW_fs:  {value: 0.0315e5, unit: Pa, description: H2O partial pressure of the fuel supply, source: "0.03 x 1.05 bar"}
  T_fx:   {value: 1073.15, unit: K, description: anode exhaust temperature, source: "chosen (matters only on reverse flow)"}
  pH_fx:  {value: 0.194e5, unit: Pa, description: H2 partial pressure of the anode exhaust, source: "as sofc_cell: 1 bar with the design outlet composition at FU = 0.8"}
  pW_fx:  {value: 0.806e5, unit: Pa, description: H2O partial pressure of the anode exhaust, source: "1 bar x (1 − 0.194)"}
  pO_as:  {value: 0.2205e5, unit: Pa, description: O2 partial pressure of the air supply, source: "as sofc_cell: 1.05 bar of dry air, x_O2 = 0.21"}
  pN_as:  {value: 0.8295e5, unit: Pa, description: N2 partial pressure of the air supply, source: "0.79 x 1.05 bar"}
  T_ax:   {value: 1073.15, unit: K, description: cathode exhaust temperature, source: "chosen (matters only on reverse flow)"}
  pO_ax:  {value: 0.1887e5, unit: Pa, description: O2 partial pressure of the cathode exhaust, source: "as sofc_cell: 1 bar at OU = 0.125"}
  pN_ax:  {value: 0.8113e5, unit: Pa, description: N2 partial pressure of the cathode exhaust, source: "1 bar x (1 − 0.1887)"}
  K_ai:   {value: 5.556e-10, unit: kg/(s*Pa), description: anode inlet valve coefficient at x = 1, source: "sofc_cell's design value x 10/3 (1.667e-6 kg/s over 3 kPa)"}
  K_ao:   {value: 4.979e-9, unit: kg/(s*Pa), description: anode outlet valve coefficient at x = 1, source: "sofc_cell's design value x 10/3"}
  K_ci:   {value: 9.4923e-8, unit: kg/(s*Pa), description: cathode inlet valve coefficient at x = 1, source: "sofc_cell's design value x 10/3 (OU 0.125 at 100 A)"}
  K_co:   {value: 1.3824e-7, unit: kg/(s*Pa), description: cathode outlet valve coefficient at x = 1, source: "sofc_cell's design value x 10/3"}
  T_0:    {value: 1073.15, unit: K, description: reference temperature of the solids (q = 0), source: "chosen: the operating temperature (§9.5.4)", latex: "T_{0}"}
  m_as:   {value: 0.034417, unit: kg, description: mass of the solid anode, source: "333.3 cm² x 175 µm x 5900 kg/m³ (Ni-YSZ cermet of the order of YSZ; half of the 350 µm of electrodes of sofc_cell's 0.5 mm MEA)"}
  m_el:   {value: 0.0295, unit: kg, description: mass of the electrolyte, source: "333.3 cm² x 150 µm (the R_ohm thickness) x 5900 kg/m³ (YSZ)"}
  m_cs:   {value: 0.034417, unit: kg, description: mass of the solid cathode, source: "333.3 cm² x 175 µm x 5900 kg/m³ (LSM of the order of YSZ)"}
  c_M:    {value: 600.0, unit: J/(kg*K), description: specific heat of the MEA layers, source: "YSZ near 1000 K, about 600 J/(kg K)"}
  G_ae:   {value: 410.26, unit: W/K, description: conductance anode solid - electrolyte (centre to centre), source: "k A/L with k = 2 W/(m K) (YSZ-based ceramics near 1000 K, as Aguiar, Adjiman & Brandon, J. Power Sources 138 (2004) 120-136), L = 87.5 + 75 µm"}
  G_ec:   {value: 410.26, unit: W/K, description: conductance electrolyte - cathode solid (centre to centre), source: "as G_ae"}
  m_I:    {value: 0.51333, unit: kg, description: mass of one interconnect, source: "333.3 cm² x 2 mm x 7700 kg/m³ (ferritic steel)"}
  c_I:    {value: 600.0, unit: J/(kg*K), description: interconnect specific heat, source: "ferritic stainless steel near 1000 K, about 600 J/(kg K)"}
  G_an:   {value: 20.0, unit: W/K, description: "convective conductance, anode gas to each wall", source: "as sofc_cell (Nu = 4, Incropera & DeWitt) x 10/3"}
  G_ca:   {value: 4.6667, unit: W/K, description: "convective conductance, cathode gas to each wall", source: "as sofc_cell x 10/3"}
  G_env:  {value: 0.066667, unit: W/K, description: conductance of each interconnect to the surroundings, source: "as sofc_cell x 10/3 (a cell inside an insulated stack)"}
  T_env:  {value: 1073.15, unit: K, description: temperature of the surroundings (neighbouring cells), source: "chosen: the operating temperature"}
  eps_s:  {value: 0.8, unit: "1", description: emissivity of the electrode surfaces, source: "order used in planar SOFC models for the PEN (e.g. Aguiar, Adjiman & Brandon 2004)", latex: "\\varepsilon_{s}"}
  eps_I:  {value: 0.1, unit: "1", description: emissivity of the interconnects, source: "order used for metallic interconnects (e.g. Aguiar, Adjiman & Brandon 2004)", latex: "\\varepsilon_{I}"}
  UA_1:   {value: 0.06, unit: W/K, description: "conductance UA of the fuel heat exchanger HX1", source: "chosen: NTU ≈ 2.4 on the fuel side (it heats the fuel to about 1,120 K)"}
  UA_2:   {value: 0.65, unit: W/K, description: "conductance UA of the air heat exchanger HX2", source: "chosen: NTU ≈ 2.2 on the air side, which heats the air to about 870 K, 200 K below the cell, so that the air cools it; the steady cell temperature is sensitive to it (UA_2 0.6 → 1,057 K, 0.66 → 1,086 K cathode gas)"}
  cp_fuel: {value: 11900.0, unit: J/(kg*K), description: "c_p of the fuel (97 % H2, 3 % H2O molar; 78 % H2 by mass) in HX1", source: "NIST-JANAF means over 300-1100 K: H2 14.6, H2O 2.05 kJ/(kg K)"}
  cp_air: {value: 1055.0, unit: J/(kg*K), description: "c_p of air in HX2", source: "Incropera & DeWitt, Table A.4: mean over 300-900 K"}
  cp_ex1: {value: 1180.0, unit: J/(kg*K), description: "c_p of the afterburner exhaust in HX1", source: "air-like exhaust (Incropera & DeWitt, Table A.4) with a little water vapour, near 1150 K"}
  cp_ex2: {value: 1110.0, unit: J/(kg*K), description: "c_p of the exhaust in HX2", source: "as cp_ex1, mean over 400-1150 K"}
  C_fl:   {value: 0.25, unit: J/K, description: "thermal capacitance of each fluid in the heat exchangers (C_h, C_c of Fig. 6.102)", source: "chosen: about 0.5 L of gas per side (air 0.29 g at 600 K, 1 bar, times c_p)"}
  C_AB:   {value: 0.5, unit: J/K, description: "thermal capacitance of the afterburner gases", source: "as models/lib/bop_afterburner.yaml"}
  i_0:    {value: 100.0, unit: A, description: "design current of the feedforward (valve positions 1 there)", source: "§9.6: the steady state at 100 A"}
  T_set:  {value: 1081.373, unit: K, description: "set point of the cathode gas temperature", source: "the steady cathode gas temperature at 100 A (end of sofc_system_settle: 1081.373 K)"}
  k_p:    {value: 0.02, unit: 1/K, description: "proportional gain of the cathode temperature PI", source: "chosen: 2 % more air per kelvin"}
  k_i:    {value: 2.0e-4, unit: 1/(K*s), description: "integral gain of the cathode temperature PI", source: "chosen: integral time k_p/k_i = 100 s, below the solids' thermal time constant"}
  u_min:  {value: -0.5, unit: "1", description: "lower limit of the PI correction of the cathode valves", source: "chosen"}
  u_max:  {value: 1.0, unit: "1", description: "upper limit of the PI correction of the cathode valves", source: "chosen"}
  closed_loop: {value: 1.0, unit: "1", description: "1: PI loop on; 0: feedforward only (open loop)", source: "switch"}
  tau_T:  {value: 1.0, unit: s, description: "time constant of the cathode gas temperature measurement", source: "chosen: a sheathed thermocouple in hot gas, of the order of 1 s"}
  tau_m:  {value: 0.1, unit: s, description: "lag of the mass-flow signals modulating the heat exchangers", source: "chosen: well below the exchangers' fluid time constants (C_fl/(ṁ c_p) ≥ 0.8 s)"}
  T_h0:   {value: 1150.0, unit: K, description: "temperature of the BOP fluids at q = 0 (their states are enthalpies from this)", source: "chosen reference"}
inputs:
  i_load: {default: 100.0, unit: A, description: "current drawn by the load"}

signals:
  T_fs:     {type: function, expr: "hx1.T_co", description: "fuel temperature at the anode inlet valve (HX1 cold outlet) [K]"}
  T_as:     {type: function, expr: "hx2.T_co", description: "air temperature at the cathode inlet valve (HX2 cold outlet) [K]"}
  mu_fs_H2: {type: function, expr: "sp.h_H2 + sp.cp_H2*(T_fs - sp.T_ref) - T_fs*(sp.s_H2 + sp.cp_H2*log(T_fs/sp.T_ref) - sp.R_H2*log(pH_fs/sp.p_ref))",
     description: "chemical potential of H2 of the fuel at the anode inlet (Eq. 6.120, constant c_p) [J/kg]"}
  mu_fs_H2O: {type: function, expr: "sp.h_H2O + sp.cp_H2O*(T_fs - sp.T_ref) - T_fs*(sp.s_H2O + sp.cp_H2O*log(T_fs/sp.T_ref) - sp.R_H2O*log(pW_fs/sp.p_ref))",
     description: "chemical potential of H2O of the fuel at the anode inlet [J/kg]"}
  mu_fx_H2: {type: function, expr: "sp.h_H2 + sp.cp_H2*(T_fx - sp.T_ref) - T_fx*(sp.s_H2 + sp.cp_H2*log(T_fx/sp.T_ref) - sp.R_H2*log(pH_fx/sp.p_ref))",
     description: "chemical potential of H2 in the anode exhaust [J/kg]"}
  mu_fx_H2O: {type: function, expr: "sp.h_H2O + sp.cp_H2O*(T_fx - sp.T_ref) - T_fx*(sp.s_H2O + sp.cp_H2O*log(T_fx/sp.T_ref) - sp.R_H2O*log(pW_fx/sp.p_ref))",
     description: "chemical potential of H2O in the anode exhaust [J/kg]"}
  mu_as_O2: {type: function, expr: "sp.h_O2 + sp.cp_O2*(T_as - sp.T_ref) - T_as*(sp.s_O2 + sp.cp_O2*log(T_as/sp.T_ref) - sp.R_O2*log(pO_as/sp.p_ref))",
     description: "chemical potential of O2 of the air at the cathode inlet [J/kg]"}
  mu_as_N2: {type: function, expr: "sp.h_N2 + sp.cp_N2*(T_as - sp.T_ref) - T_as*(sp.s_N2 + sp.cp_N2*log(T_as/sp.T_ref) - sp.R_N2*log(pN_as/sp.p_ref))",
     description: "chemical potential of N2 of the air at the cathode inlet [J/kg]"}
  mu_ax_O2: {type: function, expr: "sp.h_O2 + sp.cp_O2*(T_ax - sp.T_ref) - T_ax*(sp.s_O2 + sp.cp_O2*log(T_ax/sp.T_ref) - sp.R_O2*log(pO_ax/sp.p_ref))",
     description: "chemical potential of O2 in the cathode exhaust [J/kg]"}
  mu_ax_N2: {type: function, expr: "sp.h_N2 + sp.cp_N2*(T_ax - sp.T_ref) - T_ax*(sp.s_N2 + sp.cp_N2*log(T_ax/sp.T_ref) - sp.R_N2*log(pN_ax/sp.p_ref))",
     description: "chemical potential of N2 in the cathode exhaust [J/kg]"}
  # control (§9.6)
  x_ff:     {type: function, expr: "i_load/i_0", description: "primary controller: every valve position proportional to the current"}
  T_ca_m:   {type: lag, input: "ca.T_gas", tau: tau_T, description: "measured cathode gas temperature (thermocouple lag) [K]"}
  # tf: the PI has no derivative term (kd = 0), so the derivative filter state is unused; a
  # 1 s filter keeps that state from being a 10 ms mode the solver must resolve
  pi_ca:    {type: pid, input: "closed_loop*(T_ca_m - T_set)", kp: k_p, ki: k_i, tf: 1.0, min: u_min, max: u_max,
             description: "secondary PI on the cathode gas temperature (error T_ca − T_set: too hot, more air)"}
  x_ai:     {type: function, expr: "x_ff", description: anode inlet valve position}
  x_ao:     {type: function, expr: "x_ff", description: anode outlet valve position}
  x_ci:     {type: function, expr: "x_ff + pi_ca", description: "cathode inlet valve position x_ci¹ + PI (u_min keeps it open)"}
  x_co:     {type: function, expr: "x_ff + pi_ca", description: "cathode outlet valve position x_co¹ + PI"}
  # cell
  i_cell:   {type: function, expr: "tf_e.out.f", description: "cell current i = n_e F ξ̇ (Eq. 6.134) [A]"}
  j_cell:   {type: function, expr: "i_cell/A_cm2", description: "current density [A/cm²]"}
  xi_dot:   {type: function, expr: "tf_e.in.f", description: "reaction rate ξ̇ [mol/s]"}
  V_r:      {type: function, expr: "tf_e.out.e", description: "reversible (Nernst) voltage −ΔG/(n_e F) (Eq. 6.131) [V]"}
  V_cell:   {type: function, expr: "load.e", description: "cell voltage V_r − η [V]"}
  P_el:     {type: function, expr: "V_cell*i_cell", description: "electrical power delivered [W]"}
  T_an:     {type: function, expr: "an.T_gas", description: "anode gas temperature [K]"}
  T_ca:     {type: function, expr: "ca.T_gas", description: "cathode gas temperature [K]"}
  T_as_s:   {type: function, expr: "C_as.T", description: "solid anode temperature [K]"}
  T_el:     {type: function, expr: "C_el.T", description: "electrolyte temperature [K]"}
  T_cs_s:   {type: function, expr: "C_cs.T", description: "solid cathode temperature [K]"}
  eta_act_an: {type: function, expr: "sp.Rg*T_as_s/(n_e*F)*2*asinh(0.5*j_cell/i0_an)", description: "anode activation overvoltage (Eq. 6.136) [V]"}
  eta_act_ca: {type: function, expr: "sp.Rg*T_cs_s/(n_e*F)*2*asinh(0.5*j_cell/i0_ca)", description: "cathode activation overvoltage (Eq. 6.137) [V]"}
  eta_ohm:    {type: function, expr: "j_cell*R_ohm", description: "ohmic overvoltage (Eq. 6.148) [V]"}
  eta_conc:   {type: function, expr: "-sp.Rg*T_cs_s/(n_e*F)*log(1 - j_cell/i_L)", description: "concentration overvoltage (Eq. 6.140, on the cathode) [V]"}
  S_PL:     {type: function, expr: "eta_o.heat.f + eta_a.heat.f + eta_c.heat.f", description: "entropy flow of the polarisation losses into the MEA [W/K]"}
  mH_r:     {type: function, expr: "nu_H*sp.M_H2*xi_dot", description: "H2 consumed by the reaction [kg/s]"}
  mO_r:     {type: function, expr: "nu_O*sp.M_O2*xi_dot", description: "O2 consumed by the reaction [kg/s]"}
  mW_r:     {type: function, expr: "nu_W*sp.M_H2O*xi_dot", description: "H2O produced by the reaction [kg/s]"}
  sH_an:    {type: function, expr: "(sp.h_H2 + sp.cp_H2*(an.T_gas - sp.T_ref) - an.gas.m1.e)/an.T_gas", description: "specific entropy of H2 in the anode gas, (h − μ)/T [J/(kg K)]"}
  sW_an:    {type: function, expr: "(sp.h_H2O + sp.cp_H2O*(an.T_gas - sp.T_ref) - an.gas.m2.e)/an.T_gas", description: "specific entropy of H2O in the anode gas [J/(kg K)]"}
  sO_ca:    {type: function, expr: "(sp.h_O2 + sp.cp_O2*(ca.T_gas - sp.T_ref) - ca.gas.m1.e)/ca.T_gas", description: "specific entropy of O2 in the cathode gas [J/(kg K)]"}
  S_rx_an:  {type: function, expr: "mH_r*sH_an - mW_r*sW_an", description: "entropy carried out of the anode gas by the reaction (Eq. 6.146, anode terms) [W/K]"}
  S_rx_ca:  {type: function, expr: "mO_r*sO_ca", description: "entropy carried out of the cathode gas by the reaction (Eq. 6.146, cathode term) [W/K]"}
  S_rx_imbalance: {type: function, expr: "-rx_an.M.f - rx_ca.M.f - S_rx_an - S_rx_ca", description: "entropy created by moving the reaction entropy from the channel to the solid temperatures [W/K]"}
  mH_in:    {type: function, expr: "ai.conv.m1_a.f", description: "H2 into the anode [kg/s]"}
  mW_in:    {type: function, expr: "ai.conv.m2_a.f", description: "H2O into the anode [kg/s]"}
  mO_in:    {type: function, expr: "ci.conv.m1_a.f", description: "O2 into the cathode [kg/s]"}
  mN_in:    {type: function, expr: "ci.conv.m2_a.f", description: "N2 into the cathode [kg/s]"}
  mH_out:   {type: function, expr: "ao.conv.m1_a.f", description: "H2 out of the anode [kg/s]"}
  mW_out:   {type: function, expr: "ao.conv.m2_a.f", description: "H2O out of the anode [kg/s]"}
  mO_out:   {type: function, expr: "co.conv.m1_a.f", description: "O2 out of the cathode [kg/s]"}
  mN_out:   {type: function, expr: "co.conv.m2_a.f", description: "N2 out of the cathode [kg/s]"}
  FU:       {type: function, expr: "mH_r/mH_in", description: "fuel utilisation: H2 consumed / H2 supplied"}
  OU:       {type: function, expr: "mO_r/mO_in", description: "oxygen utilisation: O2 consumed / O2 supplied"}
  p_an:     {type: function, expr: "an.p_gas", description: "anode channel pressure [Pa]"}
  p_ca:     {type: function, expr: "ca.p_gas", description: "cathode channel pressure [Pa]"}
  dp_an_ca: {type: function, expr: "an.p_gas - ca.p_gas", description: "anode − cathode pressure difference [Pa]"}
  # balance of plant
  Cdot_ao:  {type: function, expr: "mH_out*sp.cp_H2 + mW_out*sp.cp_H2O", description: "capacity rate of the anode exhaust [W/K]"}
  Cdot_co:  {type: function, expr: "mO_out*sp.cp_O2 + mN_out*sp.cp_N2", description: "capacity rate of the cathode exhaust [W/K]"}
  T_ex:     {type: function, expr: "(Cdot_ao*an.T_gas + Cdot_co*ca.T_gas)/(Cdot_ao + Cdot_co)", description: "mixed exhaust temperature into the afterburner [K]"}
  m_ex:     {type: function, expr: "ab.out_H2O + ab.out_O2 + ab.out_N2", description: "afterburner outlet mass flow (through HX1 and HX2 hot sides) [kg/s]"}
  # the mass-flow signals that modulate the heat exchangers, as measured with a short lag
  # (tau_m): their NTU laws take min/max of the capacity rates, and min/max of the full
  # cell expressions makes the symbolic reduction crawl; a lag state cuts that chain
  m_ex_s:   {type: lag, input: m_ex, tau: tau_m, description: "measured exhaust mass flow [kg/s]"}
  m_fuel_s: {type: lag, input: "mH_in + mW_in", tau: tau_m, description: "measured fuel mass flow [kg/s]"}
  m_air_s:  {type: lag, input: "mO_in + mN_in", tau: tau_m, description: "measured air mass flow [kg/s]"}
  T_stack:  {type: function, expr: "hx2.T_ho", description: "exhaust temperature to the stack [K]"}

instances:
  sp:   {model: ../lib/gas_species.yaml}
  an:   {model: ../lib/gas_mixture.yaml, inputs: {T_r: sp.T_ref, p_r: sp.p_ref, R1: sp.R_H2, cv1: sp.cv_H2, h1: sp.h_H2, s1: sp.s_H2, R2: sp.R_H2O, cv2: sp.cv_H2O, h2: sp.h_H2O, s2: sp.s_H2O}}
  ca:   {model: ../lib/gas_mixture.yaml, inputs: {T_r: sp.T_ref, p_r: sp.p_ref, R1: sp.R_O2, cv1: sp.cv_O2, h1: sp.h_O2, s1: sp.s_O2, R2: sp.R_N2, cv2: sp.cv_N2, h2: sp.h_N2, s2: sp.s_N2}}
  ai:   {model: ../lib/gas_convection.yaml, parameters: {K: K_ai}, inputs: {T_r: sp.T_ref, p_r: sp.p_ref, R1: sp.R_H2, cv1: sp.cv_H2, h1: sp.h_H2, s1: sp.s_H2, R2: sp.R_H2O, cv2: sp.cv_H2O, h2: sp.h_H2O, s2: sp.s_H2O, x_v: x_ai}}
  ao:   {model: ../lib/gas_convection.yaml, parameters: {K: K_ao}, inputs: {T_r: sp.T_ref, p_r: sp.p_ref, R1: sp.R_H2, cv1: sp.cv_H2, h1: sp.h_H2, s1: sp.s_H2, R2: sp.R_H2O, cv2: sp.cv_H2O, h2: sp.h_H2O, s2: sp.s_H2O, x_v: x_ao}}
  ci:   {model: ../lib/gas_convection.yaml, parameters: {K: K_ci}, inputs: {T_r: sp.T_ref, p_r: sp.p_ref, R1: sp.R_O2, cv1: sp.cv_O2, h1: sp.h_O2, s1: sp.s_O2, R2: sp.R_N2, cv2: sp.cv_N2, h2: sp.h_N2, s2: sp.s_N2, x_v: x_ci}}
  co:   {model: ../lib/gas_convection.yaml, parameters: {K: K_co}, inputs: {T_r: sp.T_ref, p_r: sp.p_ref, R1: sp.R_O2, cv1: sp.cv_O2, h1: sp.h_O2, s1: sp.s_O2, R2: sp.R_N2, cv2: sp.cv_N2, h2: sp.h_N2, s2: sp.s_N2, x_v: x_co}}
  C_as: {model: ../lib/thermal_mass.yaml, parameters: {m: m_as, c: c_M, T_0: T_0}}
  C_el: {model: ../lib/thermal_mass.yaml, parameters: {m: m_el, c: c_M, T_0: T_0}}
  C_cs: {model: ../lib/thermal_mass.yaml, parameters: {m: m_cs, c: c_M, T_0: T_0}}
  C_I1: {model: ../lib/thermal_mass.yaml, parameters: {m: m_I, c: c_I, T_0: T_0}}
  C_I2: {model: ../lib/thermal_mass.yaml, parameters: {m: m_I, c: c_I, T_0: T_0}}
  k_ae: {model: ../lib/heat_conduction.yaml, parameters: {G: G_ae}}
  k_ec: {model: ../lib/heat_conduction.yaml, parameters: {G: G_ec}}
  cv1:  {model: ../lib/heat_conduction.yaml, parameters: {G: G_an}}
  cv2:  {model: ../lib/heat_conduction.yaml, parameters: {G: G_an}}
  cv3:  {model: ../lib/heat_conduction.yaml, parameters: {G: G_ca}}
  cv4:  {model: ../lib/heat_conduction.yaml, parameters: {G: G_ca}}
  env1: {model: ../lib/heat_conduction.yaml, parameters: {G: G_env}}
  env2: {model: ../lib/heat_conduction.yaml, parameters: {G: G_env}}
  rd1:  {model: ../lib/radiation.yaml, parameters: {A: A_m2, eps_a: eps_s, eps_b: eps_I}}
  rd2:  {model: ../lib/radiation.yaml, parameters: {A: A_m2, eps_a: eps_s, eps_b: eps_I}}
  ab:   {model: ../lib/bop_afterburner.yaml, parameters: {C_AB: C_AB, T_AB0: T_h0},
         inputs: {mdot_H2: mH_out, mdot_H2O: mW_out, mdot_O2: mO_out, mdot_N2: mN_out, T_in: T_ex}}
  hx1:  {model: ../lib/bop_heat_exchanger.yaml, parameters: {UA: UA_1, cp_h: cp_ex1, cp_c: cp_fuel, C_h: C_fl, C_c: C_fl, T_h0: T_h0, T_c0: T_h0},
         inputs: {mdot_h: m_ex_s, mdot_c: m_fuel_s, T_hi: ab.T_AB, T_ci: T_cold}}
  hx2:  {model: ../lib/bop_heat_exchanger.yaml, parameters: {UA: UA_2, cp_h: cp_ex2, cp_c: cp_air, C_h: C_fl, C_c: C_fl, T_h0: T_h0, T_c0: T_h0},
         inputs: {mdot_h: m_ex_s, mdot_c: m_air_s, T_hi: hx1.T_ho, T_ci: T_cold}}
elements:
  # inlet states: temperature and chemical potentials at the HX cold outlet temperatures
  fs_T:  {type: MSe, effort: T_fs, description: "fuel temperature at the anode inlet (HX1 cold fluid)"}
  fs_H:  {type: MSe, effort: mu_fs_H2, description: fuel μ_H2 at the anode inlet}
  fs_W:  {type: MSe, effort: mu_fs_H2O, description: fuel μ_H2O at the anode inlet}
  fx_T:  {type: Se, effort: T_fx, description: anode exhaust temperature}
  fx_H:  {type: MSe, effort: mu_fx_H2, description: anode exhaust μ_H2}
  fx_W:  {type: MSe, effort: mu_fx_H2O, description: anode exhaust μ_H2O}
  as_T:  {type: MSe, effort: T_as, description: "air temperature at the cathode inlet (HX2 cold fluid)"}
  as_O:  {type: MSe, effort: mu_as_O2, description: air μ_O2 at the cathode inlet}
  as_N:  {type: MSe, effort: mu_as_N2, description: air μ_N2 at the cathode inlet}
  ax_T:  {type: Se, effort: T_ax, description: cathode exhaust temperature}
  ax_O:  {type: MSe, effort: mu_ax_O2, description: cathode exhaust μ_O2}
  ax_N:  {type: MSe, effort: mu_ax_N2, description: cathode exhaust μ_N2}
  rigid_an: {type: Sf, flow: 0, description: "rigid anode channel (V̇ = 0)"}
  rigid_ca: {type: Sf, flow: 0, description: "rigid cathode channel (V̇ = 0)"}
  # balances of the channel control volumes
  j_Tan: {type: "0", description: "0_T_an: entropy balance of the anode gas"}
  j_muH: {type: "0", description: "0_μH: H2 mass balance"}
  j_muW: {type: "0", description: "0_μW: H2O mass balance"}
  j_Tca: {type: "0", description: "0_T_ca: entropy balance of the cathode gas"}
  j_muO: {type: "0", description: "0_μO: O2 mass balance"}
  j_muN: {type: "0", description: "0_μN: N2 mass balance"}
  # MEA in three control volumes (§9.5.6) and the interconnects
  j_Tas: {type: "0", description: "0_an,s: entropy balance of the solid anode"}
  j_Tel: {type: "0", description: "0_el: entropy balance of the electrolyte"}
  j_Tcs: {type: "0", description: "0_ca,s: entropy balance of the solid cathode"}
  j_TI1: {type: "0", description: "entropy balance of interconnect 1 (anode side)"}
  j_TI2: {type: "0", description: "entropy balance of interconnect 2 (cathode side)"}
  # reaction
  tf_H:  {type: TF, ratio: "1/(nu_H*sp.M_H2)", description: "μ_H [J/kg] → ν_H M_H μ_H [J/mol]; ṁ_H = ν_H M_H ξ̇"}
  tf_O:  {type: TF, ratio: "1/(nu_O*sp.M_O2)", description: "μ_O → ν_O M_O μ_O; ṁ_O = ν_O M_O ξ̇"}
  tf_W:  {type: TF, ratio: "nu_W*sp.M_H2O", description: "ν_W M_W μ_W (reaction side in); ṁ_W = ν_W M_W ξ̇"}
  j_xi:  {type: "1", description: "1_ξ: common reaction rate; sums −ΔG (Eq. 6.132)"}
  tf_e:  {type: TF, ratio: "n_e*F", description: "−ΔG = n_e F V_r (Eq. 6.131), i = n_e F ξ̇ (Eq. 6.134)"}
  j_i:   {type: "1", description: "1_i: cell current; V_r = η_ohm + η_an + η_ca + V_cell"}
  eta_o: {type: RS, effort: "f/A_cm2*R_ohm",
          description: "RS_O (Eq. 6.148): η_ohm = i R_ohm, Ṡ_el = i² R_ohm/T_el into the electrolyte"}
  eta_a: {type: RS, effort: "sp.Rg*C_as.mass.e/(n_e*F)*2*asinh(0.5*f/A_cm2/i0_an)",
          description: "RS_A,C^an: anode activation overvoltage (Eq. 6.136), its entropy into the solid anode"}
  eta_c: {type: RS, effort: "sp.Rg*C_cs.mass.e/(n_e*F)*(2*asinh(0.5*f/A_cm2/i0_ca) - log(1 - f/A_cm2/i_L))",
          description: "RS_A,C^ca: cathode activation and concentration overvoltage (Eq. 6.137, 6.140), entropy into the solid cathode"}
  load:  {type: Sf, flow: "-i_load", description: "current drawn by the external load (the bond points into it)"}
  rx_an: {type: RF, ports: [a, M],
          flow: {a: "S_rx_an", M: "-e_a*S_rx_an/e_M"},
          description: "entropy of the reacting anode species, out of the anode gas at T_an, into the solid anode with the same power (Eq. 6.146)"}
  rx_ca: {type: RF, ports: [a, M],
          flow: {a: "S_rx_ca", M: "-e_a*S_rx_ca/e_M"},
          description: "entropy of the reacting O2, out of the cathode gas at T_ca, into the solid cathode with the same power (Eq. 6.146)"}
  j_env: {type: "0", description: "the surroundings' temperature"}
  T_surr: {type: Se, effort: T_env, description: "surroundings (neighbouring cells) at T_env"}
bonds:
  # anode: inlet valve → channel → outlet valve → exhaust
  - fs_T -> ai.S_a
  - fs_H -> ai.m1_a
  - fs_W -> ai.m2_a
  - ai.S_b -> j_Tan
  - ai.m1_b -> j_muH
  - ai.m2_b -> j_muW
  - rigid_an -> an.V
  - j_Tan -> an.S
  - j_muH -> an.m1
  - j_muW -> an.m2
  - j_Tan -> ao.S_a
  - j_muH -> ao.m1_a
  - j_muW -> ao.m2_a
  - ao.S_b -> fx_T
  - ao.m1_b -> fx_H
  - ao.m2_b -> fx_W
  # cathode
  - as_T -> ci.S_a
  - as_O -> ci.m1_a
  - as_N -> ci.m2_a
  - ci.S_b -> j_Tca
  - ci.m1_b -> j_muO
  - ci.m2_b -> j_muN
  - rigid_ca -> ca.V
  - j_Tca -> ca.S
  - j_muO -> ca.m1
  - j_muN -> ca.m2
  - j_Tca -> co.S_a
  - j_muO -> co.m1_a
  - j_muN -> co.m2_a
  - co.S_b -> ax_T
  - co.m1_b -> ax_O
  - co.m2_b -> ax_N
  # reaction and electrical port
  - j_muH -> tf_H.in
  - tf_H.out -> j_xi
  - j_muO -> tf_O.in
  - tf_O.out -> j_xi
  - j_xi -> tf_W.in
  - tf_W.out -> j_muW
  - j_xi -> tf_e.in
  - tf_e.out -> j_i
  - j_i -> eta_o.port
  - eta_o.heat -> j_Tel
  - j_i -> eta_a.port
  - eta_a.heat -> j_Tas
  - j_i -> eta_c.port
  - eta_c.heat -> j_Tcs
  - j_i -> load
  # reaction entropy into the electrodes
  - j_Tan -> rx_an.a
  - rx_an.M -> j_Tas
  - j_Tca -> rx_ca.a
  - rx_ca.M -> j_Tcs
  # MEA: three control volumes with conduction between them
  - j_Tas -> C_as.th
  - j_Tel -> C_el.th
  - j_Tcs -> C_cs.th
  - j_Tas -> k_ae.a
  - k_ae.b -> j_Tel
  - j_Tel -> k_ec.a
  - k_ec.b -> j_Tcs
  # gas to solid convection
  - j_Tan -> cv2.a
  - cv2.b -> j_Tas
  - j_Tca -> cv4.a
  - cv4.b -> j_Tcs
  - j_TI1 -> C_I1.th
  - j_TI1 -> cv1.a
  - cv1.b -> j_Tan
  - j_TI2 -> C_I2.th
  - j_TI2 -> cv3.a
  - cv3.b -> j_Tca
  # radiation electrode ↔ interconnect (Eq. 6.149–6.150)
  - j_Tas -> rd1.a
  - rd1.b -> j_TI1
  - j_Tcs -> rd2.a
  - rd2.b -> j_TI2
  # losses to the surroundings
  - j_TI1 -> env1.a
  - env1.b -> j_env
  - j_TI2 -> env2.a
  - env2.b -> j_env
  - j_env -> T_surr
