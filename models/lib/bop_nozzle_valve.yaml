# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Isentropic nozzle valve of the fuel-cell balance of plant (library submodel; chapter
# §9.5.6, Eq. 6.151), as a pseudo bond graph: pressure p [Pa] as effort and mass flow
# ṁ [kg/s] as flow (§9.5.5: the balance of plant is modelled with pseudo bonds).
#
#   port up   (0-junction j_u: upstream pressure p_1): mass flows IN here for forward flow,
#             so draw the bond towards it (`- tank.out -> valve.up`)
#   port down (0-junction j_d: downstream pressure p_2): mass flows OUT here
#             (`- valve.down -> next`)
#   inputs x_v (valve position 0..1, A(x) = A x: the chapter's linear valve characteristic),
#          T_1, T_2 (gas temperatures on either side [K]; the upstream one enters the law)
#
#   j_u -> 1_v{MR:nozzle} -> j_d        (pseudo bonds: p and ṁ)
#
# Law (Eq. 6.151), with p_u, T_u the upstream and p_d the downstream state:
#   ṁ = A x p_u/sqrt(T_u) sqrt(2γ/(R(γ − 1))) sqrt(P_r^(2/γ) − P_r^((γ+1)/γ)),
#   P_r = max(p_d/p_u, P_cr),  P_cr = (2/(γ + 1))^(γ/(γ − 1)).
# Choking: Eq. 6.151 is printed without it; below the critical pressure ratio its
# bracket decreases again to 0 at P_r = 0, which is not physical (the throat is sonic
# and the flow stays at its maximum). The ratio is held at P_cr there, as the chapter
# does for the engine valves (Eq. 6.26-6.27, with the typo of Eq. 6.26 corrected as in
# models/engine/gas_chamber.yaml).
# Flow reversal: when p_2 > p_1 the roles swap (upstream = side 2, temperature T_2) and
# ṁ is negative: the law is one expression with if_ on the sign of the pressure drop.
# Near P_r = 1 the flow goes as sqrt(|Δp|) (infinite slope); sqrt(ψ) is replaced by
# ψ/(ψ² + δ²)^(1/4), δ = psi_reg, as in models/engine/gas_chamber.yaml: equal to sqrt(ψ)
# to better than 1e-6 (relative) for ψ > 5e-4.
# The enthalpy the flow carries, Ḣ = ṁ c_p T_u (the input of the next pseudo part, the
# chapter's CETF element), is the signal H_dot.
bgc: 1
model: bop_nozzle_valve
description: >
  Isentropic nozzle valve (Eq. 6.151) with a linear valve characteristic, choking at
  the critical pressure ratio and flow reversal, as a pseudo-bond-graph MR element
  between two pressure ports; the carried enthalpy flow as a signal.
ports:
  up:   {to: j_u, description: "side 1 (effort: pressure p_1 [Pa], flow: mass flow in, forward)"}
  down: {to: j_d, description: "side 2 (effort: pressure p_2 [Pa], flow: mass flow out, forward)"}
inputs:
  x_v: {unit: "1", default: 1, description: "valve position: A(x) = A x (linear characteristic)"}
  T_1: {unit: K, default: 1073.0, description: "gas temperature on side 1"}
  T_2: {unit: K, default: 1073.0, description: "gas temperature on side 2"}
parameters:
  A_v:   {value: 1.0e-5, unit: m^2, description: "fully open flow area times discharge coefficient (A of Eq. 6.151)",
          source: "chosen for this example (a 3.6 mm orifice)", latex: "A"}
  Rg:    {value: 287.0, unit: J/(kg*K), description: "specific gas constant of the mixture (R of Eq. 6.151)",
          source: "air: Çengel & Boles, Thermodynamics, Table A-2 (0.2870 kJ/(kg K)); set the mixture's value where used", latex: "R"}
  gam_e: {value: 0.4, unit: "1", description: "γ − 1, the excess over 1 of the mixture's ratio of specific heats γ (given as γ − 1 so that every positive value is a gas)",
          source: "air near room temperature, γ = 1.4: Çengel & Boles, Table A-2; set the mixture's value where used", latex: "\\gamma_{e}"}
  cp:    {value: 1004.5, unit: J/(kg*K), description: "specific heat at constant pressure, c_p = γR/(γ − 1), for the carried enthalpy",
          source: "γ R/(γ − 1) with the defaults above", latex: "c_{p}"}
  psi_reg: {value: 1.0e-6, unit: "1", description: "regularisation of sqrt(ψ) near P_r = 1",
            source: "as models/engine/gas_chamber.yaml (ThermoPower's sqrtReg form)", latex: "\\delta_{\\psi}"}
signals:
  p_1:   {type: function, expr: "b_u.e", description: "pressure on side 1 [Pa]"}
  p_2:   {type: function, expr: "b_d.e", description: "pressure on side 2 [Pa]"}
  gam:   {type: function, expr: "1 + gam_e", description: "ratio of specific heats γ"}
  P_cr:  {type: function, expr: "(2/(gam + 1))**(gam/(gam - 1))", description: "critical pressure ratio"}
  fwd:   {type: function, expr: "if_(p_1 >= p_2, 1, -1)", description: "+1 for flow from side 1 to side 2, −1 reversed"}
  p_u:   {type: function, expr: "if_(p_1 >= p_2, p_1, p_2)", description: "upstream pressure [Pa]"}
  p_d:   {type: function, expr: "if_(p_1 >= p_2, p_2, p_1)", description: "downstream pressure [Pa]"}
  T_u:   {type: function, expr: "if_(p_1 >= p_2, T_1, T_2)", description: "upstream temperature [K]"}
  P_r:   {type: function, expr: "max(p_d/p_u, P_cr)", description: "pressure ratio, held at P_cr when choked"}
  psi:   {type: function, expr: "P_r**(2/gam) - P_r**((gam + 1)/gam)", description: "bracket of Eq. 6.151"}
  choked: {type: function, expr: "if_(p_d/p_u < P_cr, 1, 0)", description: "1 while the throat is sonic"}
  mdot:  {type: function, expr: "nozzle.f", description: "mass flow from side 1 to side 2 [kg/s]"}
  H_dot: {type: function, expr: "nozzle.f*cp*T_u", description: "enthalpy flow carried, ṁ c_p T_u [W]"}
elements:
  j_u:    {type: "0", description: "side 1 pressure"}
  j_v:    {type: "1", description: "mass flow through the valve; pressure drop p_1 − p_2"}
  nozzle: {type: MR,
           flow: "fwd*A_v*x_v*p_u/sqrt(T_u)*sqrt(2*gam/(Rg*(gam - 1)))*psi/(psi**2 + psi_reg**2)**(1/4)",
           description: "isentropic nozzle, Eq. 6.151 with choking and flow reversal"}
  j_d:    {type: "0", description: "side 2 pressure"}
bonds:
  - {from: j_u, to: j_v, name: b_u, pseudo: true, description: "p_1, ṁ (pseudo)"}
  - j_v -> nozzle
  - {from: j_v, to: j_d, name: b_d, pseudo: true, description: "p_2, ṁ (pseudo)"}
