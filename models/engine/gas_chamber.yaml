# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Collapsible gas chamber of a piston engine (chapter §1.8.1, Eq. 6.18-6.24,
# Fig. 6.10) with the nozzle-flow valves of §1.8.3 (Eq. 6.26-6.29, 6.33-6.36,
# Fig. 6.13), as a pseudo bond graph.
#
#   Sf:piston ------------------------------------> CF:chamber.V    (−P, V̇: true power)
#   Se:atm_i -> 1_i{MR:valve_i} -> 0_m ------------> CF:chamber.m    (P, ṁ: pseudo)
#                                  0_m -> 1_o{MR:valve_o} -> Se:atm_o
#   MSf:work, MSf:enthalpy_i, MSf:enthalpy_o -> 0_E -> CF:chamber.E  (T, Ė: pseudo)
#
# Notes on the model follow its description below.
bgc: 1
model: gas_chamber
description: >
  Collapsible gas chamber (§1.8.1, Eq. 6.19-6.24) as a 3-port pseudo-bond-graph
  C-field with mass, volume and energy ports (efforts P, −P, T), driven by a
  prescribed volume rate, with inlet and exhaust valves to the atmosphere as
  nozzle-flow MR elements (Eq. 6.26-6.29) and the enthalpy they carry
  (Eq. 6.33-6.36). States: the integrals of ṁ, V̇ and Ė since t = 0.
#
# The C-field. The chapter's three ports are mass, volume and energy, with
# flows ṁ, V̇, Ė and efforts P, P, T ("We define ṁ, V̇ and Ė as the flow
# variables and P, P, and T as the corresponding effort variables"). In
# integral causality the field computes (Eq. 6.22, 6.23, from Eq. 6.19-6.21)
#   T = (∫Ė dt + E_0) / ((∫ṁ dt + m_0) C_v),   P = R (∫Ė dt + E_0) / ((∫V̇ dt + V_0) C_v).
# The field's states are these integrals, chamber.m.q = ∫ṁ dt,
# chamber.V.q = ∫V̇ dt, chamber.E.q = ∫Ė dt, all zero at t = 0 (the scenarios
# set no initial values), and the initial values enter as in Eq. 6.22-6.23:
# V_0 is a parameter, and m_0 and E_0 follow from the chamber being at
# atmospheric pressure and temperature at the start (Eq. 6.24),
#   m_0 = P_0 V_0 / (R T_0),   E_0 = m_0 C_v T_0.
# The signals m_gas, V_gas, E_gas, P_gas and T_gas give the absolute values.
#
# Sign of the volume port. In Fig. 6.10-6.11 the volume bond carries P and V̇
# and its power P·V̇ leaves the chamber for the piston (the TF of Fig. 6.11
# turns it into F_P = −P A_P, V̇ = −A_P ẋ_P). A bgc field port takes power in
# along its bond; with the bond drawn from the piston into the field, so that
# chamber.V.q = ∫V̇ dt exactly as in Eq. 6.23, the effort of the volume port is
# −P = ∂E/∂V at constant entropy and mass, and e·f = −P V̇ is the power the
# piston delivers to the gas. The mass port carries P as in the chapter.
#
# Pseudo and true parts. T·Ė and P·ṁ are not power: the bonds of the mass and
# energy ports are declared pseudo (and with them every bond joined to them
# by the junctions 0_m, 1_i, 1_o, 0_E). −P·V̇ is true power, so the volume
# bond stays a true bond: the work the piston source supplies leaves the
# true bond graph through the chamber (the energy audit reports it as audit.to_pseudo)
# and enters the energy port as the modulated flow source `work`, Ė = −P V̇
# (Eq. 6.35). This is the "additional source" that keeps a pseudo bond graph
# energetically consistent (§1.8.1).
#
# Energy balance at 0_E (Eq. 6.36 without combustion heat Q̇_c and without
# heat transfer to the body, λ_gb = 0):
#   Ė = Q̇_i − Q̇_o − P V̇,   Q̇_i = ṁ_i C_p T_0 (Eq. 6.33),  Q̇_o = ṁ_o C_p T (Eq. 6.34),
# with C_p = C_v + R (ideal gas) and γ = C_p/C_v = 1 + R/C_v.
#
# Valves (Eq. 6.26-6.29). The inlet MR sits on the 1-junction between the
# atmosphere and the chamber, its effort is the pressure drop e = P_0 − P,
# and it passes the nozzle flow of Eq. 6.28 when e > 0 (atmosphere upstream,
# P_r = P/P_0); the exhaust MR's effort is e = P − P_0 and it passes the
# nozzle flow of Eq. 6.29 when e > 0 (chamber upstream, P_r = P_0/P, upstream
# temperature T = chamber.E.e). "For the flows to take place, it is not just
# enough to have the valve open. The pressure difference must be so that the
# flow takes place in the desired direction": each valve passes flow in its
# own direction only. The opening of each valve is an input u_i, u_o in
# [0, 1] scaling the discharge coefficient (C_d as a function of the cam
# position, §1.8.3). Below P_cr the ratio is held at P_cr (Eq. 6.27: choked
# flow). The signals Pr_i, Pr_o, psi_i, psi_o are the ratios and brackets.
#
# Regularisation. With ψ = P_r^(2/γ) − P_r^((γ+1)/γ) ≈ (1 − P_r)(γ − 1)/γ near
# P_r = 1, the flow of Eq. 6.28-6.29 goes as sqrt(|P − P_0|): its slope is
# infinite at P = P_0, the pressure reaches P_0 in finite time, and an
# implicit solver with the exact Jacobian fails there (1/sqrt(0) in the
# Jacobian, or steps shrinking without end). sqrt(ψ) is therefore replaced
# by ψ/(ψ² + δ²)^(1/4) with δ = psi_reg = 1e-6: equal to sqrt(ψ) to better
# than 1e-6 (relative) for ψ > 5e-4, i.e. for |P − P_0| > about 180 Pa, and
# with a finite slope at ψ = 0, so that the last ~0.4 Pa of the approach to
# P_0 are exponential instead of finite-time.
#
# Typos of the chapter corrected here:
#  - Eq. 6.26 prints P_cr = (2/(γ − 1))^(γ/(γ − 1)); the critical pressure
#    ratio is (2/(γ + 1))^(γ/(γ − 1)) (≈ 0.528 for γ = 1.4). The printed form
#    is 279 for γ = 1.4, larger than any pressure ratio, so no flow would ever
#    be subsonic.
#  - Eq. 6.28 and 6.29 print the bracket as P_r^(2/γ) − P_r^((γ − 1)/γ); the
#    isentropic nozzle (orifice) equation has P_r^(2/γ) − P_r^((γ + 1)/γ)
#    (e.g. Heywood, Internal Combustion Engine Fundamentals, 1988, App. C).
#    The printed bracket is negative for every 0 < P_r < 1, so its square root
#    would not be real.
# The rest of Eq. 6.28-6.29 is used as printed:
#   ṁ = C_d A_v P_u / sqrt(T_u) · sqrt(2γ/(R(γ − 1)) · [P_r^(2/γ) − P_r^((γ+1)/γ)]).
#
# Numbers. The chapter gives none. Air as an ideal gas with constant specific
# heats; atmosphere at ISA sea level; the cylinder of the slider-crank model
# (models/drivetrain/slider_crank.yaml: 86 mm bore, 86 mm stroke) with a
# compression ratio of 10, so that V_0 = V_c (piston at top dead centre at
# t = 0, the chapter's example after Eq. 6.23).
parameters:
  Rg:   {value: 287.0, unit: J/(kg*K), description: "characteristic gas constant of air (R of Eq. 6.20-6.29)",
         source: "Çengel & Boles, Thermodynamics: An Engineering Approach, Table A-2 (air: R = 0.2870 kJ/(kg K))", latex: "R"}
  Cv:   {value: 718.0, unit: J/(kg*K), description: "specific heat of air at constant volume (C_v of Eq. 6.19)",
         source: "Çengel & Boles, Thermodynamics: An Engineering Approach, Table A-2 (air at 300 K: c_v = 0.718 kJ/(kg K))", latex: "C_{v}"}
  P_0:  {value: 101325.0, unit: Pa, description: "atmospheric pressure (P_0 of Eq. 6.24-6.29)",
         source: "ISO 2533 standard atmosphere, sea level", latex: "P_{0}"}
  T_0:  {value: 288.15, unit: K, description: "atmospheric temperature (T_0 of Eq. 6.24, 6.28, 6.33)",
         source: "ISO 2533 standard atmosphere, sea level", latex: "T_{0}"}
  V_0:  {value: 5.55064e-5, unit: m^3, description: "chamber volume at t = 0 (V_0 of Eq. 6.23-6.24); default: the clearance volume V_c",
         source: "V_c = V_s/(r_c − 1) with the swept volume V_s = π/4·0.086²·0.086 m³ = 4.99557e-4 m³ of the 86 mm × 86 mm cylinder of models/drivetrain/slider_crank.yaml and a compression ratio r_c = 10 (typical of spark-ignition engines); chosen for this example", latex: "V_{0}"}
  Cd_i: {value: 0.7, unit: "1", description: "discharge coefficient of the inlet valve, fully open (C_di of Eq. 6.28)",
         source: "order of poppet-valve discharge coefficients at full lift (Heywood, Internal Combustion Engine Fundamentals, 1988, ch. 6); chosen for this example", latex: "C_{d,i}"}
  A_vi: {value: 9.621e-4, unit: m^2, description: "full opening area of the inlet valve (A_vi of Eq. 6.28)",
         source: "π/4·(35 mm)², one 35 mm valve for the 86 mm bore; chosen for this example", latex: "A_{v,i}"}
  Cd_o: {value: 0.7, unit: "1", description: "discharge coefficient of the exhaust valve, fully open (C_do of Eq. 6.29)",
         source: "as Cd_i; chosen for this example", latex: "C_{d,o}"}
  A_vo: {value: 7.069e-4, unit: m^2, description: "full opening area of the exhaust valve (A_vo of Eq. 6.29)",
         source: "π/4·(30 mm)², one 30 mm valve for the 86 mm bore; chosen for this example", latex: "A_{v,o}"}
  psi_reg: {value: 1.0e-6, unit: "1", description: "regularisation width of the square root of the nozzle bracket ψ (see the header)",
            source: "chosen for this example: the flow law departs from Eq. 6.28-6.29 by more than 1e-6 (relative) only within about 180 Pa of P_0; the form x/(x² + δ²)^(1/4) is ThermoPower's Functions.sqrtReg (Casella & Leva), also Modelica.Fluid.Utilities.regRoot", latex: "\\delta_{\\psi}"}
inputs:
  dVdt: {unit: m^3/s, description: "volume rate imposed by the piston (V̇ = −A_P ẋ_P, Fig. 6.11)"}
  u_i:  {unit: "1", description: "inlet valve opening, 0 (shut) to 1 (fully open): C_di·u_i is the discharge coefficient"}
  u_o:  {unit: "1", description: "exhaust valve opening, 0 (shut) to 1 (fully open)"}
signals:
  gam:   {type: function, expr: "1 + Rg/Cv", description: "γ = C_p/C_v = 1 + R/C_v"}
  P_cr:  {type: function, expr: "(2/(gam + 1))**(gam/(gam - 1))",
          description: "critical pressure ratio, Eq. 6.26 corrected (2/(γ+1), not 2/(γ−1))"}
  m_0:   {type: function, expr: "P_0*V_0/(Rg*T_0)", description: "initial mass, Eq. 6.24 [kg]"}
  E_0:   {type: function, expr: "m_0*Cv*T_0", description: "initial internal energy, Eq. 6.24 [J]"}
  m_gas: {type: function, expr: "m_0 + chamber.m.q", description: "mass in the chamber [kg]"}
  V_gas: {type: function, expr: "V_0 + chamber.V.q", description: "chamber volume [m^3]"}
  E_gas: {type: function, expr: "E_0 + chamber.E.q", description: "internal energy of the gas [J]"}
  P_gas: {type: function, expr: "chamber.m.e", description: "chamber pressure (Eq. 6.23) [Pa]"}
  T_gas: {type: function, expr: "chamber.E.e", description: "gas temperature (Eq. 6.22) [K]"}
  Pr_i:  {type: function, expr: "if_(P_gas/P_0 > P_cr, P_gas/P_0, P_cr)",
          description: "pressure ratio of the inlet valve, P_r = P_d/P_u = P/P_0 or P_cr (Eq. 6.27, 6.28)"}
  Pr_o:  {type: function, expr: "if_(P_0/P_gas > P_cr, P_0/P_gas, P_cr)",
          description: "pressure ratio of the exhaust valve, P_r = P_0/P or P_cr (Eq. 6.27, 6.29)"}
  psi_i: {type: function, expr: "Pr_i**(2/gam) - Pr_i**((gam + 1)/gam)",
          description: "bracket of Eq. 6.28, exponent corrected to (γ+1)/γ"}
  psi_o: {type: function, expr: "Pr_o**(2/gam) - Pr_o**((gam + 1)/gam)",
          description: "bracket of Eq. 6.29, exponent corrected to (γ+1)/γ"}
elements:
  chamber:  {type: CF, ports: [m, V, E],
             effort: {m: "Rg*(E_0 + q_E)/(Cv*(V_0 + q_V))",
                      V: "-Rg*(E_0 + q_E)/(Cv*(V_0 + q_V))",
                      E: "(E_0 + q_E)/((m_0 + q_m)*Cv)"},
             description: "3-port pseudo C-field: P at the mass port and −P at the volume port (Eq. 6.23), T at the energy port (Eq. 6.22)"}
  piston:   {type: Sf, flow: dVdt, description: "prescribed volume rate V̇ (the piston)"}
  atm_i:    {type: Se, effort: P_0, description: atmosphere upstream of the inlet valve}
  j_i:      {type: "1", description: "inlet mass flow ṁ_i; valve pressure drop P_0 − P"}
  valve_i:  {type: MR,
             flow: "if_(e > 0, u_i*Cd_i*A_vi*P_0/sqrt(T_0)*sqrt(2*gam/(Rg*(gam - 1)))*psi_i/(psi_i**2 + psi_reg**2)**(1/4), 0)",
             description: "inlet nozzle flow, Eq. 6.28 with P_r = P/P_0 = (P_0 − e)/P_0 (Eq. 6.27), only into the chamber"}
  j_m:      {type: "0", description: "material balance at the chamber (0_H of Fig. 6.13)"}
  j_o:      {type: "1", description: "exhaust mass flow ṁ_o; valve pressure drop P − P_0"}
  valve_o:  {type: MR,
             flow: "if_(e > 0, u_o*Cd_o*A_vo*P_gas/sqrt(T_gas)*sqrt(2*gam/(Rg*(gam - 1)))*psi_o/(psi_o**2 + psi_reg**2)**(1/4), 0)",
             description: "exhaust nozzle flow, Eq. 6.29 with P_r = P_0/P (Eq. 6.27), upstream temperature T, only out of the chamber"}
  atm_o:    {type: Se, effort: P_0, description: "atmosphere downstream of the exhaust valve (the bond points into it)"}
  j_E:      {type: "0", description: "energy balance of the gas (0_T of Fig. 6.13, Eq. 6.36)"}
  work:     {type: MSf, flow: "chamber.V.e*chamber.V.f", description: "work on the gas, −P V̇ (Eq. 6.35): the power entering the volume port"}
  enthalpy_i: {type: MSf, flow: "valve_i.f*(Cv + Rg)*T_0", description: "enthalpy carried in, Q̇_i = ṁ_i C_p T_0 (Eq. 6.33)"}
  enthalpy_o: {type: MSf, flow: "-valve_o.f*(Cv + Rg)*chamber.E.e", description: "enthalpy carried out, Q̇_o = ṁ_o C_p T (Eq. 6.34)"}
bonds:
  - {from: piston, to: chamber.V, name: b_V, description: "volume port: −P and V̇, true power −P V̇ from the piston into the gas"}
  - atm_i -> j_i
  - j_i -> valve_i
  - j_i -> j_m
  - {from: j_m, to: chamber.m, name: b_m, pseudo: true, description: "mass port: P and ṁ (pseudo)"}
  - j_m -> j_o
  - j_o -> valve_o
  - j_o -> atm_o
  - work -> j_E
  - enthalpy_i -> j_E
  - enthalpy_o -> j_E
  - {from: j_E, to: chamber.E, name: b_E, pseudo: true, description: "energy port: T and Ė (pseudo)"}
