# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Solid-oxide fuel cell as a true bond graph (chapter §9.5.3–9.5.4, Fig. 6.97): one planar
# cell, lumped. Efforts are temperatures [K], chemical potentials [J/kg], the reaction
# affinity [J/mol] and voltages; flows entropy flows [W/K], mass flows [kg/s], the reaction
# rate [mol/s] and the current [A]. Every bond carries power.
#
#   fuel supply (MSe T, μ_H, μ_W) → ai ⇒ anode C-field an (H2/H2O) ⇒ ao → anode exhaust (MSe)
#   air supply  (MSe T, μ_O, μ_N) → ci ⇒ cathode C-field ca (O2/N2) ⇒ co → cathode exhaust (MSe)
#   0_μH → TF:tf_H ↘
#   0_μO → TF:tf_O → 1_ξ → TF:tf_W → 0_μW        (stoichiometric TFs ν M, Eq. 6.132–6.135)
#                     1_ξ → TF:tf_e (n_e F) → 1_i → RS:eta (overvoltage, heat → 0_TM)
#                                              1_i → Sf:load (current drawn)
#   0_Tan ⇄ cv1 ⇄ 0_TI1 (interconnect 1, C_I1) ⇄ env1 → T_env;  0_Tan ⇄ cv2 ⇄ 0_TM (MEA, C_M)
#   0_Tca ⇄ cv3 ⇄ 0_TI2 (interconnect 2, C_I2) ⇄ env2 → T_env;  0_Tca ⇄ cv4 ⇄ 0_TM
#   0_Tan → rx_an → 0_TM,  0_Tca → rx_ca → 0_TM   (entropy carried by the reacting species)
# ai, ao, ci, co: models/lib/gas_convection.yaml (6-port convection fields, Eq. 6.121–6.126);
# an, ca: models/lib/gas_mixture.yaml (4-port C-fields, Eq. 6.113–6.120) with rigid walls
# (their volume ports held by zero volume-rate sources: the chapter drops these ports);
# cv1–cv4, env1, env2: models/lib/heat_conduction.yaml (Eq. 6.143); C_M, C_I1, C_I2:
# models/lib/thermal_mass.yaml (Eq. 6.144). Species data: models/lib/gas_species.yaml.
#
# Reaction H2 + ½ O2 → H2O, ν_H = 1, ν_O = ½, ν_W = 1, n_e = 2. The C-fields give μ in
# J/kg; the TFs tf_H, tf_O (ratio 1/(ν M), species side `in`) and tf_W (ratio ν M,
# reaction side `in`) turn them into ν M μ [J/mol] and the reaction rate ξ̇ into the mass
# flows ṁ = ν M ξ̇ (Eq. 6.135). The junction 1_ξ sums
#   −ΔG = ν_H M_H μ_H + ν_O M_O μ_O − ν_W M_W μ_W                      (Eq. 6.130, 6.132)
# and tf_e (ratio n_e F) gives V_r = −ΔG/(n_e F) (Eq. 6.131) and i = n_e F ξ̇ (Eq. 6.134).
# With μ_i = μ_i⁰(T) + R_i T ln(p_i/p°) this is the Nernst equation
#   V_r = −ΔG⁰(T)/(n_e F) + (R T/(n_e F)) ln(p_H p_O^½/(p_W p°^½)).
# Notes on the text: (1) Eq. 6.128 prints dG = ∂G/∂n_W dn_W − ∂G/∂n_H dn_H − ∂G/∂n_O dn_O;
# dG = Σ μ_i dn_i has plus signs throughout; the minus signs belong to dn_H = −ν_H dξ,
# dn_O = −ν_O dξ, after which Eq. 6.129 follows as printed. (2) The prose after Eq. 6.131
# gives the TF factors as "1,000/M_i"; with μ in J/kg and M in g/mol the conversion to
# J/mol is μ·M/1,000 (as Eq. 6.132 has it). Here M is in kg/mol and the factor is M.
# (3) Eq. 6.142 writes iR/(n_e F) (…): R is the molar gas constant, and the whole is
# η i/T_M, which the RS element computes from its law (Ṡ = e·f/T at the heat port).
#
# Overvoltage (Eq. 6.141), j = i/A_c the current density in A/cm²:
#   η = (R T_M/(n_e F)) (2 asinh(j/(2 i0_an)) + 2 asinh(j/(2 i0_ca)) − ln(1 − j/i_L)) + j R_ohm
# on the RS element eta between 1_i and the MEA temperature 0_TM (Ṡ_PL = η i/T_M,
# Eq. 6.142). The four losses are also recorded separately (eta_act_an, eta_act_ca,
# eta_ohm, eta_conc).
#
# Reaction entropy (Eq. 6.146). The species leaving the channels for the reaction carry
# their entropy s_i = (h_i − μ_i)/T (the terms of Eq. 6.146): the chemical ports carry
# only μ ṁ, so the entropy s_i ṁ_i must leave (and the product's enter) the channel
# through its thermal port, or the gas left behind would heat up. rx_an takes
#   Ṡ_an = (ṁ_H s_H − ṁ_W s_W) at T_an
# out of 0_Tan and rx_ca takes Ṡ_ca = ṁ_O s_O at T_ca out of 0_Tca; both deliver the same
# power to the MEA, T_an Ṡ_an/T_M and T_ca Ṡ_ca/T_M into 0_TM. Together with the
# reversible electrical power and the overvoltage heat this delivers the reaction
# enthalpy: the heat T ΔS of Eq. 6.145 appears in the MEA. Eq. 6.146 adds the sum
# Ṡ_r = Ṡ_an + Ṡ_ca to the MEA through a modulated flow source; that source would
# create the power T_M Ṡ_r from nothing while the channels kept the reactants' entropy,
# so this model transfers it instead, which keeps the energy balance exact (the
# entropies agree where T_an = T_ca = T_M). rx_an and rx_ca conserve energy and are not
# dissipators: the entropy they create or destroy, (T_ch/T_M − 1) Ṡ_ch, is the error of
# evaluating the species' entropy at the channel rather than the MEA temperature
# (signal S_rx_imbalance), small while the temperatures are close.
#
# Causality: all storage (4 gas C-fields with 16 ports, 3 thermal C) in integral
# causality; the load source fixes i, hence ξ̇ and the reaction mass flows; the
# convection and heat-transfer fields receive efforts from the 0-junctions; no
# algebraic loop (bgc check).
#
# Reservoirs are given by their partial pressures (positive whatever the parameter values).
#
# Numbers (the chapter refers to [70–72] for them). Cell 10 cm × 10 cm (the IEA
# benchmark cell of Achenbach 1994), humidified hydrogen (97 % H2, 3 % H2O: kept so that
# μ_W of the fuel is finite) and air, design point 30 A (0.3 A/cm²) with FU = 0.8 and
# OU = 0.125 (§9.5.4). Kinetics: i0 of Chan, Khor & Xia (J. Power Sources 93, 2001,
# 130–140): 0.65 A/cm² (anode), 0.25 A/cm² (cathode); i_L = 10 A/cm² (§9.5.4); ohmic:
# YSZ electrolyte resistivity ρ = 2.94e-5 exp(10350/T) Ω m (Achenbach, J. Power Sources
# 49, 1994, 333–348), 150 µm thick, at 1073.15 K: R_ohm = 0.68 Ω cm². Thermal: MEA 0.5 mm
# thick of YSZ-like ceramic (5900 kg/m³, 600 J/(kg K)), interconnects 2 mm of ferritic
# steel (7700 kg/m³, 600 J/(kg K)); convective coefficients from Nu = 4 for laminar,
# fully developed channel flow (Incropera & DeWitt) with D_h = 2 mm and gas
# conductivities at 1073 K of about 0.3 W/(m K) (H2/H2O) and 0.07 W/(m K) (air), as
# Aguiar, Adjiman & Brandon (J. Power Sources 138, 2004, 120–136) do.
bgc: 1
model: sofc_cell
description: >
  Planar SOFC cell as a true bond graph (§9.5.3, Fig. 6.97): anode and cathode 4-port
  gas C-fields, inlet/outlet convection fields from fixed reservoirs, the reaction
  junction with stoichiometric TFs and n_e F, the overvoltage RS element (Eq. 6.141),
  reaction entropy transfer (Eq. 6.146), MEA and interconnect thermal capacities and
  convective conductances, and a current load.
parameters:
  F:      {value: 96485.33212, unit: C/mol, description: Faraday constant, source: "CODATA 2018 (exact: N_A·e)"}
  n_e:    {value: 2.0, unit: "1", description: electrons per H2, source: "H2 + O2- -> H2O + 2 e-", latex: "n_{e}"}
  nu_H:   {value: 1.0, unit: "1", description: stoichiometric coefficient of H2, source: "H2 + 1/2 O2 -> H2O", latex: "\\nu_{H}"}
  nu_O:   {value: 0.5, unit: "1", description: stoichiometric coefficient of O2, source: "H2 + 1/2 O2 -> H2O", latex: "\\nu_{O}"}
  nu_W:   {value: 1.0, unit: "1", description: stoichiometric coefficient of H2O, source: "H2 + 1/2 O2 -> H2O", latex: "\\nu_{W}"}
  A_cm2:  {value: 100.0, unit: cm^2, description: active cell area, source: "10 cm x 10 cm, the IEA benchmark cell (Achenbach 1994)", latex: "A_{c}"}
  i0_an:  {value: 0.65, unit: A/cm^2, description: anode exchange current density, source: "Chan, Khor & Xia, J. Power Sources 93 (2001) 130-140", latex: "i_{0,an}"}
  i0_ca:  {value: 0.25, unit: A/cm^2, description: cathode exchange current density, source: "Chan, Khor & Xia, J. Power Sources 93 (2001) 130-140", latex: "i_{0,ca}"}
  i_L:    {value: 10.0, unit: A/cm^2, description: limiting current density, source: "§9.5.4 (i_L = 10 A/cm²)", latex: "i_{L}"}
  R_ohm:  {value: 0.68, unit: ohm*cm^2, description: area-specific ohmic resistance, source: "Achenbach 1994: YSZ ρ = 2.94e-5 exp(10350/T) Ω m at 1073.15 K (0.455 Ω m) times 150 µm", latex: "R_{ohm}"}
  V_an:   {value: 5.0e-6, unit: m^3, description: anode channel volume, source: "chosen: 100 cm² x 1 mm channels, half open"}
  V_ca:   {value: 5.0e-6, unit: m^3, description: cathode channel volume, source: "chosen: 100 cm² x 1 mm channels, half open"}
  T_fs:   {value: 1073.15, unit: K, description: fuel supply temperature, source: "chosen: preheated fuel at the operating temperature (§9.5.4: 1,073 K)"}
  pH_fs:  {value: 1.0185e5, unit: Pa, description: H2 partial pressure of the fuel supply, source: "chosen: 1.05 bar (slightly above atmospheric, §9.5.4) of 3 % humidified hydrogen, usual in SOFC tests: 0.97 x 1.05 bar"}
  pW_fs:  {value: 0.0315e5, unit: Pa, description: H2O partial pressure of the fuel supply, source: "0.03 x 1.05 bar"}
  T_fx:   {value: 1073.15, unit: K, description: anode exhaust temperature, source: "chosen (matters only on reverse flow)"}
  pH_fx:  {value: 0.194e5, unit: Pa, description: H2 partial pressure of the anode exhaust, source: "1 bar (atmospheric) with the design outlet composition at FU = 0.8: x_H2 = 0.97 (1 − 0.8)"}
  pW_fx:  {value: 0.806e5, unit: Pa, description: H2O partial pressure of the anode exhaust, source: "1 bar x (1 − 0.194)"}
  T_as:   {value: 873.15, unit: K, description: air supply temperature, source: "chosen: air 200 K below the cell cools it (the usual SOFC thermal management)"}
  pO_as:  {value: 0.2205e5, unit: Pa, description: O2 partial pressure of the air supply, source: "1.05 bar (slightly above atmospheric) of dry air, x_O2 = 0.21 (Ar counted as N2)"}
  pN_as:  {value: 0.8295e5, unit: Pa, description: N2 partial pressure of the air supply, source: "0.79 x 1.05 bar"}
  T_ax:   {value: 1073.15, unit: K, description: cathode exhaust temperature, source: "chosen (matters only on reverse flow)"}
  pO_ax:  {value: 0.1887e5, unit: Pa, description: O2 partial pressure of the cathode exhaust, source: "1 bar with the design outlet composition at OU = 0.125: x_O2 = 0.1887"}
  pN_ax:  {value: 0.8113e5, unit: Pa, description: N2 partial pressure of the cathode exhaust, source: "1 bar x (1 − 0.1887)"}
  K_ai:   {value: 1.6668e-10, unit: kg/(s*Pa), description: anode inlet nozzle coefficient, source: "design: 5.000e-7 kg/s (FU 0.8 at 30 A) over 3 kPa"}
  K_ao:   {value: 1.4937e-9, unit: kg/(s*Pa), description: anode outlet nozzle coefficient, source: "design: 2.987e-6 kg/s over 2 kPa"}
  K_ci:   {value: 2.8477e-8, unit: kg/(s*Pa), description: cathode inlet nozzle coefficient, source: "design: 8.543e-5 kg/s (OU 0.125 at 30 A) over 3 kPa"}
  K_co:   {value: 4.1472e-8, unit: kg/(s*Pa), description: cathode outlet nozzle coefficient, source: "design: 8.294e-5 kg/s over 2 kPa"}
  T_0:    {value: 1073.15, unit: K, description: initial temperature of the solids, source: "chosen: the operating temperature (§9.5.4)", latex: "T_{0}"}
  m_M:    {value: 0.0295, unit: kg, description: MEA mass, source: "100 cm² x 0.5 mm x 5900 kg/m³ (YSZ)"}
  c_M:    {value: 600.0, unit: J/(kg*K), description: MEA specific heat, source: "YSZ near 1000 K, about 600 J/(kg K)"}
  m_I:    {value: 0.154, unit: kg, description: mass of one interconnect, source: "100 cm² x 2 mm x 7700 kg/m³ (ferritic steel)"}
  c_I:    {value: 600.0, unit: J/(kg*K), description: interconnect specific heat, source: "ferritic stainless steel near 1000 K, about 600 J/(kg K)"}
  G_an:   {value: 6.0, unit: W/K, description: "convective conductance λ_an A_c, anode gas to each wall", source: "Nu = 4, k = 0.3 W/(m K), D_h = 2 mm: 600 W/(m² K) x 0.01 m²"}
  G_ca:   {value: 1.4, unit: W/K, description: "convective conductance λ_ca A_c, cathode gas to each wall", source: "Nu = 4, k = 0.07 W/(m K), D_h = 2 mm: 140 W/(m² K) x 0.01 m²"}
  G_env:  {value: 0.02, unit: W/K, description: conductance of each interconnect to the surroundings, source: "chosen: a cell inside an insulated stack loses little heat"}
  T_env:  {value: 1073.15, unit: K, description: temperature of the surroundings (neighbouring cells), source: "chosen: the operating temperature"}
inputs:
  i_load: {default: 30.0, unit: A, description: "current drawn by the load (0.3 A/cm² at the design point)"}
  x_ai:   {default: 1.0, unit: "1", description: anode inlet valve position}
  x_ao:   {default: 1.0, unit: "1", description: anode outlet valve position}
  x_ci:   {default: 1.0, unit: "1", description: cathode inlet valve position}
  x_co:   {default: 1.0, unit: "1", description: cathode outlet valve position}

signals:
  mu_fs_H2: {type: function, expr: "sp.h_H2 + sp.cp_H2*(T_fs - sp.T_ref) - T_fs*(sp.s_H2 + sp.cp_H2*log(T_fs/sp.T_ref) - sp.R_H2*log(pH_fs/sp.p_ref))",
     description: "chemical potential of H2 in the fuel supply reservoir (Eq. 6.120, constant c_p) [J/kg]"}
  mu_fs_H2O: {type: function, expr: "sp.h_H2O + sp.cp_H2O*(T_fs - sp.T_ref) - T_fs*(sp.s_H2O + sp.cp_H2O*log(T_fs/sp.T_ref) - sp.R_H2O*log(pW_fs/sp.p_ref))",
     description: "chemical potential of H2O in the fuel supply reservoir (Eq. 6.120, constant c_p) [J/kg]"}
  mu_fx_H2: {type: function, expr: "sp.h_H2 + sp.cp_H2*(T_fx - sp.T_ref) - T_fx*(sp.s_H2 + sp.cp_H2*log(T_fx/sp.T_ref) - sp.R_H2*log(pH_fx/sp.p_ref))",
     description: "chemical potential of H2 in the anode exhaust reservoir (Eq. 6.120, constant c_p) [J/kg]"}
  mu_fx_H2O: {type: function, expr: "sp.h_H2O + sp.cp_H2O*(T_fx - sp.T_ref) - T_fx*(sp.s_H2O + sp.cp_H2O*log(T_fx/sp.T_ref) - sp.R_H2O*log(pW_fx/sp.p_ref))",
     description: "chemical potential of H2O in the anode exhaust reservoir (Eq. 6.120, constant c_p) [J/kg]"}
  mu_as_O2: {type: function, expr: "sp.h_O2 + sp.cp_O2*(T_as - sp.T_ref) - T_as*(sp.s_O2 + sp.cp_O2*log(T_as/sp.T_ref) - sp.R_O2*log(pO_as/sp.p_ref))",
     description: "chemical potential of O2 in the air supply reservoir (Eq. 6.120, constant c_p) [J/kg]"}
  mu_as_N2: {type: function, expr: "sp.h_N2 + sp.cp_N2*(T_as - sp.T_ref) - T_as*(sp.s_N2 + sp.cp_N2*log(T_as/sp.T_ref) - sp.R_N2*log(pN_as/sp.p_ref))",
     description: "chemical potential of N2 in the air supply reservoir (Eq. 6.120, constant c_p) [J/kg]"}
  mu_ax_O2: {type: function, expr: "sp.h_O2 + sp.cp_O2*(T_ax - sp.T_ref) - T_ax*(sp.s_O2 + sp.cp_O2*log(T_ax/sp.T_ref) - sp.R_O2*log(pO_ax/sp.p_ref))",
     description: "chemical potential of O2 in the cathode exhaust reservoir (Eq. 6.120, constant c_p) [J/kg]"}
  mu_ax_N2: {type: function, expr: "sp.h_N2 + sp.cp_N2*(T_ax - sp.T_ref) - T_ax*(sp.s_N2 + sp.cp_N2*log(T_ax/sp.T_ref) - sp.R_N2*log(pN_ax/sp.p_ref))",
     description: "chemical potential of N2 in the cathode exhaust reservoir (Eq. 6.120, constant c_p) [J/kg]"}
  i_cell:   {type: function, expr: "tf_e.out.f", description: "cell current i = n_e F ξ̇ (Eq. 6.134) [A]"}
  j_cell:   {type: function, expr: "i_cell/A_cm2", description: "current density [A/cm²]"}
  xi_dot:   {type: function, expr: "tf_e.in.f", description: "reaction rate ξ̇ [mol/s]"}
  V_r:      {type: function, expr: "tf_e.out.e", description: "reversible (Nernst) voltage −ΔG/(n_e F) (Eq. 6.131) [V]"}
  minus_dG: {type: function, expr: "tf_e.in.e", description: "−ΔG per mole of H2 from the chemical potentials (Eq. 6.132) [J/mol]"}
  V_cell:   {type: function, expr: "load.e", description: "cell voltage V_r − η [V]"}
  P_el:     {type: function, expr: "V_cell*i_cell", description: "electrical power delivered [W]"}
  T_M:      {type: function, expr: "C_M.T", description: "MEA temperature [K]"}
  T_an:     {type: function, expr: "an.T_gas", description: "anode gas temperature [K]"}
  T_ca:     {type: function, expr: "ca.T_gas", description: "cathode gas temperature [K]"}
  eta_act_an: {type: function, expr: "sp.Rg*T_M/(n_e*F)*2*asinh(0.5*j_cell/i0_an)", description: "anode activation overvoltage (Eq. 6.136) [V]"}
  eta_act_ca: {type: function, expr: "sp.Rg*T_M/(n_e*F)*2*asinh(0.5*j_cell/i0_ca)", description: "cathode activation overvoltage (Eq. 6.137) [V]"}
  eta_ohm:    {type: function, expr: "j_cell*R_ohm", description: "ohmic overvoltage (Eq. 6.138) [V]"}
  eta_conc:   {type: function, expr: "-sp.Rg*T_M/(n_e*F)*log(1 - j_cell/i_L)", description: "concentration overvoltage (Eq. 6.140) [V]"}
  S_PL:     {type: function, expr: "eta.heat.f", description: "entropy flow of the polarisation losses into the MEA (Eq. 6.142) [W/K]"}
  mH_r:     {type: function, expr: "nu_H*sp.M_H2*xi_dot", description: "H2 consumed by the reaction [kg/s]"}
  mO_r:     {type: function, expr: "nu_O*sp.M_O2*xi_dot", description: "O2 consumed by the reaction [kg/s]"}
  mW_r:     {type: function, expr: "nu_W*sp.M_H2O*xi_dot", description: "H2O produced by the reaction [kg/s]"}
  sH_an:    {type: function, expr: "(sp.h_H2 + sp.cp_H2*(an.T_gas - sp.T_ref) - an.gas.m1.e)/an.T_gas", description: "specific entropy of H2 in the anode gas, (h − μ)/T [J/(kg K)]"}
  sW_an:    {type: function, expr: "(sp.h_H2O + sp.cp_H2O*(an.T_gas - sp.T_ref) - an.gas.m2.e)/an.T_gas", description: "specific entropy of H2O in the anode gas [J/(kg K)]"}
  sO_ca:    {type: function, expr: "(sp.h_O2 + sp.cp_O2*(ca.T_gas - sp.T_ref) - ca.gas.m1.e)/ca.T_gas", description: "specific entropy of O2 in the cathode gas [J/(kg K)]"}
  S_rx_an:  {type: function, expr: "mH_r*sH_an - mW_r*sW_an", description: "entropy carried out of the anode gas by the reaction (Eq. 6.146, anode terms) [W/K]"}
  S_rx_ca:  {type: function, expr: "mO_r*sO_ca", description: "entropy carried out of the cathode gas by the reaction (Eq. 6.146, cathode term) [W/K]"}
  S_r:      {type: function, expr: "S_rx_an + S_rx_ca", description: "reaction entropy Ṡ_r of Eq. 6.146 [W/K]"}
  S_rx_imbalance: {type: function, expr: "-rx_an.M.f - rx_ca.M.f - S_r", description: "entropy created by transferring Ṡ_r from the channel temperatures to T_M [W/K]"}
  FU:       {type: function, expr: "mH_r/ai.conv.m1_a.f", description: "fuel utilisation: H2 consumed / H2 supplied"}
  OU:       {type: function, expr: "mO_r/ci.conv.m1_a.f", description: "oxygen utilisation: O2 consumed / O2 supplied"}
  dp_an_ca: {type: function, expr: "an.p_gas - ca.p_gas", description: "anode − cathode pressure difference [Pa]"}

instances:
  sp:   {model: ../lib/gas_species.yaml}
  an:   {model: ../lib/gas_mixture.yaml, inputs: {T_r: sp.T_ref, p_r: sp.p_ref, R1: sp.R_H2, cv1: sp.cv_H2, h1: sp.h_H2, s1: sp.s_H2, R2: sp.R_H2O, cv2: sp.cv_H2O, h2: sp.h_H2O, s2: sp.s_H2O}}
  ca:   {model: ../lib/gas_mixture.yaml, inputs: {T_r: sp.T_ref, p_r: sp.p_ref, R1: sp.R_O2, cv1: sp.cv_O2, h1: sp.h_O2, s1: sp.s_O2, R2: sp.R_N2, cv2: sp.cv_N2, h2: sp.h_N2, s2: sp.s_N2}}
  ai:   {model: ../lib/gas_convection.yaml, parameters: {K: K_ai}, inputs: {T_r: sp.T_ref, p_r: sp.p_ref, R1: sp.R_H2, cv1: sp.cv_H2, h1: sp.h_H2, s1: sp.s_H2, R2: sp.R_H2O, cv2: sp.cv_H2O, h2: sp.h_H2O, s2: sp.s_H2O, x_v: x_ai}}
  ao:   {model: ../lib/gas_convection.yaml, parameters: {K: K_ao}, inputs: {T_r: sp.T_ref, p_r: sp.p_ref, R1: sp.R_H2, cv1: sp.cv_H2, h1: sp.h_H2, s1: sp.s_H2, R2: sp.R_H2O, cv2: sp.cv_H2O, h2: sp.h_H2O, s2: sp.s_H2O, x_v: x_ao}}
  ci:   {model: ../lib/gas_convection.yaml, parameters: {K: K_ci}, inputs: {T_r: sp.T_ref, p_r: sp.p_ref, R1: sp.R_O2, cv1: sp.cv_O2, h1: sp.h_O2, s1: sp.s_O2, R2: sp.R_N2, cv2: sp.cv_N2, h2: sp.h_N2, s2: sp.s_N2, x_v: x_ci}}
  co:   {model: ../lib/gas_convection.yaml, parameters: {K: K_co}, inputs: {T_r: sp.T_ref, p_r: sp.p_ref, R1: sp.R_O2, cv1: sp.cv_O2, h1: sp.h_O2, s1: sp.s_O2, R2: sp.R_N2, cv2: sp.cv_N2, h2: sp.h_N2, s2: sp.s_N2, x_v: x_co}}
  C_M:  {model: ../lib/thermal_mass.yaml, parameters: {m: m_M, c: c_M, T_0: T_0}}
  C_I1: {model: ../lib/thermal_mass.yaml, parameters: {m: m_I, c: c_I, T_0: T_0}}
  C_I2: {model: ../lib/thermal_mass.yaml, parameters: {m: m_I, c: c_I, T_0: T_0}}
  cv1:  {model: ../lib/heat_conduction.yaml, parameters: {G: G_an}}
  cv2:  {model: ../lib/heat_conduction.yaml, parameters: {G: G_an}}
  cv3:  {model: ../lib/heat_conduction.yaml, parameters: {G: G_ca}}
  cv4:  {model: ../lib/heat_conduction.yaml, parameters: {G: G_ca}}
  env1: {model: ../lib/heat_conduction.yaml, parameters: {G: G_env}}
  env2: {model: ../lib/heat_conduction.yaml, parameters: {G: G_env}}
elements:
  # reservoirs (fixed states): temperature and the two chemical potentials each
  fs_T:  {type: Se, effort: T_fs, description: fuel supply temperature}
  fs_H:  {type: MSe, effort: mu_fs_H2, description: fuel supply μ_H2}
  fs_W:  {type: MSe, effort: mu_fs_H2O, description: fuel supply μ_H2O}
  fx_T:  {type: Se, effort: T_fx, description: anode exhaust temperature}
  fx_H:  {type: MSe, effort: mu_fx_H2, description: anode exhaust μ_H2}
  fx_W:  {type: MSe, effort: mu_fx_H2O, description: anode exhaust μ_H2O}
  as_T:  {type: Se, effort: T_as, description: air supply temperature}
  as_O:  {type: MSe, effort: mu_as_O2, description: air supply μ_O2}
  as_N:  {type: MSe, effort: mu_as_N2, description: air supply μ_N2}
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
  j_TM:  {type: "0", description: "0_T_M: entropy balance of the MEA"}
  j_TI1: {type: "0", description: "entropy balance of interconnect 1 (anode side)"}
  j_TI2: {type: "0", description: "entropy balance of interconnect 2 (cathode side)"}
  # reaction
  tf_H:  {type: TF, ratio: "1/(nu_H*sp.M_H2)", description: "μ_H [J/kg] → ν_H M_H μ_H [J/mol]; ṁ_H = ν_H M_H ξ̇"}
  tf_O:  {type: TF, ratio: "1/(nu_O*sp.M_O2)", description: "μ_O → ν_O M_O μ_O; ṁ_O = ν_O M_O ξ̇"}
  tf_W:  {type: TF, ratio: "nu_W*sp.M_H2O", description: "ν_W M_W μ_W (reaction side in); ṁ_W = ν_W M_W ξ̇"}
  j_xi:  {type: "1", description: "1_ξ: common reaction rate; sums −ΔG (Eq. 6.132)"}
  tf_e:  {type: TF, ratio: "n_e*F", description: "−ΔG = n_e F V_r (Eq. 6.131), i = n_e F ξ̇ (Eq. 6.134)"}
  j_i:   {type: "1", description: "1_i: cell current; V_r = η + V_cell"}
  eta:   {type: RS,
          effort: "sp.Rg*C_M.mass.e/(n_e*F)*(2*asinh(0.5*f/A_cm2/i0_an) + 2*asinh(0.5*f/A_cm2/i0_ca) - log(1 - f/A_cm2/i_L)) + f/A_cm2*R_ohm",
          description: "overvoltage RS field (Eq. 6.141): activation, concentration and ohmic losses; Ṡ_PL = η i/T_M to the MEA (Eq. 6.142)"}
  load:  {type: Sf, flow: "-i_load", description: "current drawn by the external load (the bond points into it)"}
  rx_an: {type: RF, ports: [a, M],
          flow: {a: "S_rx_an", M: "-e_a*S_rx_an/e_M"},
          description: "entropy of the reacting anode species, out of the anode gas at T_an, into the MEA with the same power (Eq. 6.146)"}
  rx_ca: {type: RF, ports: [a, M],
          flow: {a: "S_rx_ca", M: "-e_a*S_rx_ca/e_M"},
          description: "entropy of the reacting O2, out of the cathode gas at T_ca, into the MEA with the same power (Eq. 6.146)"}
  j_env: {type: "0", description: "the surroundings' temperature"}
  T_surr: {type: Se, effort: T_env, description: "surroundings (neighbouring cells) at T_env"}
bonds:
  # anode: supply → inlet valve → channel → outlet valve → exhaust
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
  - j_i -> eta.port
  - eta.heat -> j_TM
  - j_i -> load
  # reaction entropy into the MEA
  - j_Tan -> rx_an.a
  - rx_an.M -> j_TM
  - j_Tca -> rx_ca.a
  - rx_ca.M -> j_TM
  # heat transfer
  - j_TM -> C_M.th
  - j_Tan -> cv2.a
  - cv2.b -> j_TM
  - j_Tca -> cv4.a
  - cv4.b -> j_TM
  - j_TI1 -> C_I1.th
  - j_TI1 -> cv1.a
  - cv1.b -> j_Tan
  - j_TI2 -> C_I2.th
  - j_TI2 -> cv3.a
  - cv3.b -> j_Tca
  - j_TI1 -> env1.a
  - env1.b -> j_env
  - j_TI2 -> env2.a
  - env2.b -> j_env
  - j_env -> T_surr
