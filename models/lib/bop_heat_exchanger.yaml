# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Gas-gas heat exchanger of the fuel-cell balance of plant (library submodel; chapter
# §9.5.5, Fig. 6.102: HX1, HX2), as a pseudo bond graph with temperature T [K] as effort
# and enthalpy (heat) flow Ḣ [W] as flow.
#
#   port hot  (0-junction j_h: hot-fluid temperature T_h = hot outlet temperature)
#   port cold (0-junction j_c: cold-fluid temperature T_c = cold outlet temperature)
#             both for extra heat paths (wall losses, a wall capacity); may stay open
#   inputs mdot_h, mdot_c (mass flows [kg/s]), T_hi, T_ci (inlet temperatures [K]):
#          the signals of the chapter's CETF elements and of the fuel-cell model
#
#   MSf:h_in (ṁ_h c_ph T_hi) -> j_h -> C:fluid_h ; j_h -> MSf:h_out (−ṁ_h c_ph T_h)
#   MSf:c_in (ṁ_c c_pc T_ci) -> j_c -> C:fluid_c ; j_c -> MSf:c_out (−ṁ_c c_pc T_c)
#   j_h -> 1_q{MR:transfer} -> j_c                (heat flow Q from the hot to the cold side)
#
# As in the chapter: the hydraulic storage is neglected, pressures and mass flows do not
# change between inlet and outlet, the thermal capacities of the hot and cold fluids are
# C_h and C_c (fully mixed: their temperatures are the outlet temperatures; enthalpy
# h = c_p T with constant c_p), no wall capacity. The heat transfer is the MR element
# "modulated with mass flow rate signals using the NTU formulation": counterflow,
#   C_min = min(ṁ_h c_ph, ṁ_c c_pc), C_r = C_min/C_max, NTU = UA/C_min,
#   ε = (1 − exp(−NTU(1 − C_r)))/(1 − C_r exp(−NTU(1 − C_r)))   (ε = NTU/(1 + NTU) at C_r = 1),
#   Q = ε C_min (T_hi − T_ci).
# In steady state the outlet temperatures are then exactly those of the ε-NTU method,
# T_ho = T_hi − Q/(ṁ_h c_ph), T_co = T_ci + Q/(ṁ_c c_pc); during transients Q follows the
# inlet conditions at once and the fluid capacities lag (time constants C/(ṁ c_p)).
# Q is written as a law of the inlet state, not of the MR's own effort T_h − T_c: in
# counterflow the cold outlet may leave hotter than the hot outlet (T_co > T_ho) while
# heat still flows from hot to cold, so Q is not a function of the outlet difference.
# Configuration: the chapter does not state one; counterflow is the usual recuperator
# arrangement (Incropera & DeWitt, Fundamentals of Heat and Mass Transfer, Table 11.3).
bgc: 1
model: bop_heat_exchanger
description: >
  Counterflow gas-gas heat exchanger (Fig. 6.102) as a pseudo bond graph (T, Ḣ): hot and
  cold fluid capacities, enthalpy flows in and out as modulated sources, and the NTU heat
  transfer as an MR element modulated by the mass flows and inlet temperatures.
ports:
  hot:  {to: j_h, description: "hot fluid (effort: T_h [K], flow: heat flow in [W])"}
  cold: {to: j_c, description: "cold fluid (effort: T_c [K], flow: heat flow in [W])"}
inputs:
  mdot_h: {unit: kg/s, default: 0.01, description: hot-side mass flow}
  mdot_c: {unit: kg/s, default: 0.01, description: cold-side mass flow}
  T_hi:   {unit: K, default: 1200.0, description: hot inlet temperature}
  T_ci:   {unit: K, default: 300.0, description: cold inlet temperature}
parameters:
  UA:    {value: 20.0, unit: W/K, description: "overall conductance U A of the exchanger",
          source: "chosen for this example (NTU ≈ 1.8 at 0.01 kg/s of air)", latex: "UA"}
  cp_h:  {value: 1100.0, unit: J/(kg*K), description: "specific heat of the hot gas",
          source: "order of air and combustion gas at 800-1200 K (Incropera & DeWitt, Table A.4: air 1.10 kJ/(kg K) at 900 K); set the mixture's value where used", latex: "c_{p,h}"}
  cp_c:  {value: 1010.0, unit: J/(kg*K), description: "specific heat of the cold gas",
          source: "air at 300-400 K (Incropera & DeWitt, Table A.4: 1.007-1.014 kJ/(kg K))", latex: "c_{p,c}"}
  C_h:   {value: 10.0, unit: J/K, description: "thermal capacitance of the hot fluid in the exchanger (C_h of Fig. 6.102)",
          source: "chosen for this example", latex: "C_{h}"}
  C_c:   {value: 15.0, unit: J/K, description: "thermal capacitance of the cold fluid in the exchanger (C_c of Fig. 6.102)",
          source: "chosen for this example", latex: "C_{c}"}
  T_h0:  {value: 1200.0, unit: K, description: hot-fluid temperature at t = 0, source: "chosen for this example", latex: "T_{h,0}"}
  T_c0:  {value: 300.0, unit: K, description: cold-fluid temperature at t = 0, source: "chosen for this example", latex: "T_{c,0}"}
  C_eps: {value: 1.0e-6, unit: "1", description: "|1 − C_r| below which the C_r = 1 limit of ε is used",
          source: "chosen: there the general formula loses about 1e-10 to cancellation", latex: "\\epsilon_{C}"}
signals:
  Cdot_h: {type: function, expr: "max(mdot_h*cp_h, 1e-12)", description: "hot capacity rate ṁ_h c_ph [W/K]"}
  Cdot_c: {type: function, expr: "max(mdot_c*cp_c, 1e-12)", description: "cold capacity rate ṁ_c c_pc [W/K]"}
  C_min:  {type: function, expr: "min(Cdot_h, Cdot_c)", description: "C_min [W/K]"}
  C_r:    {type: function, expr: "min(Cdot_h, Cdot_c)/max(Cdot_h, Cdot_c)", description: "capacity ratio C_min/C_max"}
  NTU:    {type: function, expr: "UA/C_min", description: "number of transfer units"}
  eps:    {type: function,
           expr: "if_(1 - C_r < C_eps, NTU/(1 + NTU), (1 - exp(-NTU*(1 - C_r)))/(1 - C_r*exp(-NTU*(1 - C_r))))",
           description: "counterflow effectiveness ε(NTU, C_r)"}
  Q:      {type: function, expr: "transfer.f", description: "heat flow from the hot to the cold fluid [W]"}
  T_ho:   {type: function, expr: "fluid_h.e", description: "hot outlet temperature [K]"}
  T_co:   {type: function, expr: "fluid_c.e", description: "cold outlet temperature [K]"}
elements:
  h_in:     {type: MSf, flow: "mdot_h*cp_h*T_hi", description: "enthalpy flow in, hot side (CETF of Fig. 6.102)"}
  h_out:    {type: MSf, flow: "-mdot_h*cp_h*fluid_h.e", description: "enthalpy flow out, hot side"}
  j_h:      {type: "0", description: "hot fluid temperature"}
  fluid_h:  {type: C, effort: "T_h0 + q/C_h", description: "hot-fluid capacity C_h (state: enthalpy since t = 0)"}
  c_in:     {type: MSf, flow: "mdot_c*cp_c*T_ci", description: "enthalpy flow in, cold side (CETF)"}
  c_out:    {type: MSf, flow: "-mdot_c*cp_c*fluid_c.e", description: "enthalpy flow out, cold side (MSf of Fig. 6.102)"}
  j_c:      {type: "0", description: "cold fluid temperature"}
  fluid_c:  {type: C, effort: "T_c0 + q/C_c", description: "cold-fluid capacity C_c"}
  j_q:      {type: "1", description: "heat transferred from hot to cold"}
  transfer: {type: MR, flow: "eps*C_min*(T_hi - T_ci)", description: "NTU heat transfer, modulated by the mass flows (and inlet temperatures)"}
bonds:
  - {from: h_in, to: j_h, pseudo: true}
  - {from: j_h, to: h_out, pseudo: true}
  - {from: j_h, to: fluid_h, pseudo: true}
  - {from: c_in, to: j_c, pseudo: true}
  - {from: j_c, to: c_out, pseudo: true}
  - {from: j_c, to: fluid_c, pseudo: true}
  - {from: j_h, to: j_q, pseudo: true}
  - {from: j_q, to: transfer, pseudo: true}
  - {from: j_q, to: j_c, pseudo: true}
