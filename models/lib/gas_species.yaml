# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Species data of the fuel-cell gases H2, H2O, O2 and N2: the one data file the
# thermofluid models share. A model takes it as an instance,
#   instances: {gas: {model: ../lib/gas_species.yaml, parameters: {T_ref: 1073.15}}}
# and reads the constant-property values at its reference temperature as signals
# (gas.R_H2, gas.cp_H2, gas.cv_H2, gas.h_H2, gas.s_H2, …), all on a MASS basis
# (J/kg, J/(kg K)) as the chapter's C-fields use them (§9.5.1, Eq. 6.120).
#
# Source. NASA 7-coefficient polynomials (McBride, Gordon & Reno, NASA TM-4513,
# 1993, "Coefficients for calculating thermodynamic and transport properties of
# individual species") in the form distributed with GRI-Mech 3.0 (Smith et al.,
# thermo30.dat, http://combustion.berkeley.edu/gri-mech/version30/files30/thermo30.dat),
# high-temperature range 1000–3500 K (N2: 1000–5000 K), which holds the SOFC's
# 1073 K. The polynomials give, per mole (R the molar gas constant, T in K):
#   c_p/R   = a1 + a2 T + a3 T² + a4 T³ + a5 T⁴
#   h/(R T) = a1 + a2 T/2 + a3 T²/3 + a4 T³/4 + a5 T⁴/5 + a6/T
#   s°/R    = a1 ln T + a2 T + a3 T²/2 + a4 T³/3 + a5 T⁴/4 + a7      (at p° = 1 bar)
# with h including the enthalpy of formation at 298.15 K (h(H2O) − h(H2) − h(O2)/2
# is the reaction enthalpy). The chapter's Eq. 6.147, h = R(a1 T + a2 T² + a3 T³ +
# a4 T⁴ + a5 T⁵) + h0, is printed without the divisors 2, 3, 4, 5 of the
# integrated polynomial and with T⁵ for the a5 term; the form above is the
# correct one (h = ∫c_p dT + a6 R), and a6 R plays the role of h0.
#
# Molar masses from the IUPAC 2013 standard atomic weights (H 1.008, O 15.999,
# N 14.007). Molar gas constant: CODATA 2018 (exact).
#
# The constant-property values (signals) are the polynomials evaluated at T_ref:
# the chapter's gas C-field (Eq. 6.114–6.118) assumes constant specific heats, so a
# model uses c_p(T_ref), and h and s at T_ref as the reference state; the
# enthalpy and entropy are then exact at T_ref and off by O((T − T_ref)²) elsewhere.
bgc: 1
model: gas_species
description: NASA-7 species data (GRI-Mech 3.0 thermo30.dat) for H2, H2O, O2, N2, evaluated at T_ref on a mass basis.
# a data submodel: no power ports; users read its signals (gas.R_H2, ...) as instance signals
ports: {}
parameters:
  Rg:     {value: 8.314462618, unit: J/(mol*K), description: molar gas constant, source: "CODATA 2018 (exact: N_A·k_B)", latex: "R"}
  T_ref:  {value: 1073.15, unit: K, description: "reference temperature of the constant-property values",
           source: "chosen: the SOFC operating temperature of §9.5.4 (1,073 K); override per model"}
  T_unit: {value: 1.0, unit: K, description: "the kelvin the NASA-7 polynomials are written in: their a1 ln T term is ln(T / 1 K)", source: "NASA TM-4513 (polynomials in T/K)", latex: "T_{u}"}
  p_ref:  {value: 1.0e5, unit: Pa, description: "standard pressure p° of the polynomials' entropy", source: "NASA TM-4513 (1 bar)", latex: "p^{\\circ}"}
  M_H2:   {value: 2.016e-3, unit: kg/mol, description: molar mass of H2, source: "IUPAC 2013 standard atomic weights"}
  M_H2O:  {value: 18.015e-3, unit: kg/mol, description: molar mass of H2O, source: "IUPAC 2013 standard atomic weights"}
  M_O2:   {value: 31.998e-3, unit: kg/mol, description: molar mass of O2, source: "IUPAC 2013 standard atomic weights"}
  M_N2:   {value: 28.014e-3, unit: kg/mol, description: molar mass of N2, source: "IUPAC 2013 standard atomic weights"}
  H2_a1:  {value: 3.33727920E+00, unit: "1", description: "H2 NASA-7 a1 (1000–3500 K)", source: "GRI-Mech 3.0 thermo30.dat (NASA TM-4513)"}
  H2_a2:  {value: -4.94024731E-05, unit: 1/K, description: "H2 NASA-7 a2", source: "GRI-Mech 3.0 thermo30.dat"}
  H2_a3:  {value: 4.99456778E-07, unit: 1/K^2, description: "H2 NASA-7 a3", source: "GRI-Mech 3.0 thermo30.dat"}
  H2_a4:  {value: -1.79566394E-10, unit: 1/K^3, description: "H2 NASA-7 a4", source: "GRI-Mech 3.0 thermo30.dat"}
  H2_a5:  {value: 2.00255376E-14, unit: 1/K^4, description: "H2 NASA-7 a5", source: "GRI-Mech 3.0 thermo30.dat"}
  H2_a6:  {value: -9.50158922E+02, unit: K, description: "H2 NASA-7 a6", source: "GRI-Mech 3.0 thermo30.dat"}
  H2_a7:  {value: -3.20502331E+00, unit: "1", description: "H2 NASA-7 a7", source: "GRI-Mech 3.0 thermo30.dat"}
  H2O_a1: {value: 3.03399249E+00, unit: "1", description: "H2O NASA-7 a1 (1000–3500 K)", source: "GRI-Mech 3.0 thermo30.dat (NASA TM-4513)"}
  H2O_a2: {value: 2.17691804E-03, unit: 1/K, description: "H2O NASA-7 a2", source: "GRI-Mech 3.0 thermo30.dat"}
  H2O_a3: {value: -1.64072518E-07, unit: 1/K^2, description: "H2O NASA-7 a3", source: "GRI-Mech 3.0 thermo30.dat"}
  H2O_a4: {value: -9.70419870E-11, unit: 1/K^3, description: "H2O NASA-7 a4", source: "GRI-Mech 3.0 thermo30.dat"}
  H2O_a5: {value: 1.68200992E-14, unit: 1/K^4, description: "H2O NASA-7 a5", source: "GRI-Mech 3.0 thermo30.dat"}
  H2O_a6: {value: -3.00042971E+04, unit: K, description: "H2O NASA-7 a6", source: "GRI-Mech 3.0 thermo30.dat"}
  H2O_a7: {value: 4.96677010E+00, unit: "1", description: "H2O NASA-7 a7", source: "GRI-Mech 3.0 thermo30.dat"}
  O2_a1:  {value: 3.28253784E+00, unit: "1", description: "O2 NASA-7 a1 (1000–3500 K)", source: "GRI-Mech 3.0 thermo30.dat (NASA TM-4513)"}
  O2_a2:  {value: 1.48308754E-03, unit: 1/K, description: "O2 NASA-7 a2", source: "GRI-Mech 3.0 thermo30.dat"}
  O2_a3:  {value: -7.57966669E-07, unit: 1/K^2, description: "O2 NASA-7 a3", source: "GRI-Mech 3.0 thermo30.dat"}
  O2_a4:  {value: 2.09470555E-10, unit: 1/K^3, description: "O2 NASA-7 a4", source: "GRI-Mech 3.0 thermo30.dat"}
  O2_a5:  {value: -2.16717794E-14, unit: 1/K^4, description: "O2 NASA-7 a5", source: "GRI-Mech 3.0 thermo30.dat"}
  O2_a6:  {value: -1.08845772E+03, unit: K, description: "O2 NASA-7 a6", source: "GRI-Mech 3.0 thermo30.dat"}
  O2_a7:  {value: 5.45323129E+00, unit: "1", description: "O2 NASA-7 a7", source: "GRI-Mech 3.0 thermo30.dat"}
  N2_a1:  {value: 2.92664000E+00, unit: "1", description: "N2 NASA-7 a1 (1000–5000 K)", source: "GRI-Mech 3.0 thermo30.dat (NASA TM-4513)"}
  N2_a2:  {value: 1.48797680E-03, unit: 1/K, description: "N2 NASA-7 a2", source: "GRI-Mech 3.0 thermo30.dat"}
  N2_a3:  {value: -5.68476000E-07, unit: 1/K^2, description: "N2 NASA-7 a3", source: "GRI-Mech 3.0 thermo30.dat"}
  N2_a4:  {value: 1.00970380E-10, unit: 1/K^3, description: "N2 NASA-7 a4", source: "GRI-Mech 3.0 thermo30.dat"}
  N2_a5:  {value: -6.75335100E-15, unit: 1/K^4, description: "N2 NASA-7 a5", source: "GRI-Mech 3.0 thermo30.dat"}
  N2_a6:  {value: -9.22797700E+02, unit: K, description: "N2 NASA-7 a6", source: "GRI-Mech 3.0 thermo30.dat"}
  N2_a7:  {value: 5.98052800E+00, unit: "1", description: "N2 NASA-7 a7", source: "GRI-Mech 3.0 thermo30.dat"}
signals:
  R_H2:  {type: function, expr: "Rg/M_H2", description: "specific gas constant of H2 [J/(kg K)]"}
  cp_H2: {type: function, expr: "Rg/M_H2*(H2_a1 + H2_a2*T_ref + H2_a3*T_ref**2 + H2_a4*T_ref**3 + H2_a5*T_ref**4)",
           description: "c_p of H2 at T_ref [J/(kg K)]"}
  cv_H2: {type: function, expr: "cp_H2 - R_H2", description: "c_v = c_p − R of H2 at T_ref [J/(kg K)]"}
  h_H2:  {type: function, expr: "Rg/M_H2*T_ref*(H2_a1 + H2_a2*T_ref/2 + H2_a3*T_ref**2/3 + H2_a4*T_ref**3/4 + H2_a5*T_ref**4/5 + H2_a6/T_ref)",
           description: "specific enthalpy of H2 at T_ref, formation enthalpy included [J/kg]"}
  s_H2:  {type: function, expr: "Rg/M_H2*(H2_a1*log(T_ref/T_unit) + H2_a2*T_ref + H2_a3*T_ref**2/2 + H2_a4*T_ref**3/3 + H2_a5*T_ref**4/4 + H2_a7)",
           description: "specific entropy of H2 at T_ref and p° [J/(kg K)]"}
  R_H2O:  {type: function, expr: "Rg/M_H2O", description: "specific gas constant of H2O [J/(kg K)]"}
  cp_H2O: {type: function, expr: "Rg/M_H2O*(H2O_a1 + H2O_a2*T_ref + H2O_a3*T_ref**2 + H2O_a4*T_ref**3 + H2O_a5*T_ref**4)",
           description: "c_p of H2O at T_ref [J/(kg K)]"}
  cv_H2O: {type: function, expr: "cp_H2O - R_H2O", description: "c_v = c_p − R of H2O at T_ref [J/(kg K)]"}
  h_H2O:  {type: function, expr: "Rg/M_H2O*T_ref*(H2O_a1 + H2O_a2*T_ref/2 + H2O_a3*T_ref**2/3 + H2O_a4*T_ref**3/4 + H2O_a5*T_ref**4/5 + H2O_a6/T_ref)",
           description: "specific enthalpy of H2O at T_ref, formation enthalpy included [J/kg]"}
  s_H2O:  {type: function, expr: "Rg/M_H2O*(H2O_a1*log(T_ref/T_unit) + H2O_a2*T_ref + H2O_a3*T_ref**2/2 + H2O_a4*T_ref**3/3 + H2O_a5*T_ref**4/4 + H2O_a7)",
           description: "specific entropy of H2O at T_ref and p° [J/(kg K)]"}
  R_O2:  {type: function, expr: "Rg/M_O2", description: "specific gas constant of O2 [J/(kg K)]"}
  cp_O2: {type: function, expr: "Rg/M_O2*(O2_a1 + O2_a2*T_ref + O2_a3*T_ref**2 + O2_a4*T_ref**3 + O2_a5*T_ref**4)",
           description: "c_p of O2 at T_ref [J/(kg K)]"}
  cv_O2: {type: function, expr: "cp_O2 - R_O2", description: "c_v = c_p − R of O2 at T_ref [J/(kg K)]"}
  h_O2:  {type: function, expr: "Rg/M_O2*T_ref*(O2_a1 + O2_a2*T_ref/2 + O2_a3*T_ref**2/3 + O2_a4*T_ref**3/4 + O2_a5*T_ref**4/5 + O2_a6/T_ref)",
           description: "specific enthalpy of O2 at T_ref, formation enthalpy included [J/kg]"}
  s_O2:  {type: function, expr: "Rg/M_O2*(O2_a1*log(T_ref/T_unit) + O2_a2*T_ref + O2_a3*T_ref**2/2 + O2_a4*T_ref**3/3 + O2_a5*T_ref**4/4 + O2_a7)",
           description: "specific entropy of O2 at T_ref and p° [J/(kg K)]"}
  R_N2:  {type: function, expr: "Rg/M_N2", description: "specific gas constant of N2 [J/(kg K)]"}
  cp_N2: {type: function, expr: "Rg/M_N2*(N2_a1 + N2_a2*T_ref + N2_a3*T_ref**2 + N2_a4*T_ref**3 + N2_a5*T_ref**4)",
           description: "c_p of N2 at T_ref [J/(kg K)]"}
  cv_N2: {type: function, expr: "cp_N2 - R_N2", description: "c_v = c_p − R of N2 at T_ref [J/(kg K)]"}
  h_N2:  {type: function, expr: "Rg/M_N2*T_ref*(N2_a1 + N2_a2*T_ref/2 + N2_a3*T_ref**2/3 + N2_a4*T_ref**3/4 + N2_a5*T_ref**4/5 + N2_a6/T_ref)",
           description: "specific enthalpy of N2 at T_ref, formation enthalpy included [J/kg]"}
  s_N2:  {type: function, expr: "Rg/M_N2*(N2_a1*log(T_ref/T_unit) + N2_a2*T_ref + N2_a3*T_ref**2/2 + N2_a4*T_ref**3/3 + N2_a5*T_ref**4/4 + N2_a7)",
           description: "specific entropy of N2 at T_ref and p° [J/(kg K)]"}
