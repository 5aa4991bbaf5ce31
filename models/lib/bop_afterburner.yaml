# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Afterburner of the SOFC system (library submodel; chapter §9.5.5, Fig. 6.102), as a
# pseudo bond graph with temperature T [K] as effort and enthalpy flow Ḣ [W] as flow.
# The anode and cathode exhaust gases (H2, H2O, O2, N2) enter at T_in; all the hydrogen
# burns at once (H2 + ½O2 -> H2O: "the combustion reaction time constant is sufficiently
# small compared to the other dynamics"); the gas in the afterburner has the thermal
# capacitance C_AB.
#
#   port gas (0-junction j_ab: afterburner temperature T_AB; for heat losses, may stay open)
#   inputs mdot_H2, mdot_H2O, mdot_O2, mdot_N2 (species mass flows in [kg/s]), T_in [K]
#
#   MSf:h_in (Ḣ_abi) -> j_ab ; MSf:h_r (Ḣ_r) -> j_ab ; j_ab -> C:gas_ab ; j_ab -> MSf:h_out
#
# Enthalpies relative to the reference state of the heating value (T_ref = 298.15 K,
# water as vapour), constant c_p per species:
#   Ḣ_abi = Σ ṁ_i,in c_p,i (T_in − T_ref),       Ḣ_r = ṁ_H2,in · LHV,
#   Ḣ_out = Σ ṁ_i,out c_p,i (T_AB − T_ref),       C_AB dT_AB/dt = Ḣ_abi + Ḣ_r − Ḣ_out,
# outlet species: ṁ_H2,out = 0, ṁ_H2O,out = ṁ_H2O,in + ṁ_H2,in M_H2O/M_H2,
#   ṁ_O2,out = ṁ_O2,in − ½ ṁ_H2,in M_O2/M_H2, ṁ_N2,out = ṁ_N2,in.
# The outlet species flows are signals (they modulate the next part, HX1's CETF). The
# model assumes excess oxygen (the cathode exhaust carries far more O2 than the anode
# exhaust's H2 needs); the signal O2_excess (ṁ_O2,out/ṁ_O2,in) shows it, and a
# negative ṁ_O2,out would mean the assumption is broken.
# c_p: constant values at 1000 K (the afterburner's range); a NASA polynomial fit would
# refine this (the species data file of the true-bond-graph parts).
bgc: 1
model: bop_afterburner
description: >
  Afterburner (Fig. 6.102) as a pseudo bond graph (T, Ḣ): inlet enthalpy flow and the
  heat of burning all the hydrogen as modulated flow sources, the gas capacity C_AB, the
  outlet enthalpy flow of the burnt mixture; outlet species flows as signals.
ports:
  gas: {to: j_ab, description: "afterburner gas (effort: T_AB [K], flow: heat flow in [W])"}
inputs:
  mdot_H2:  {unit: kg/s, default: 0.0, description: hydrogen mass flow in}
  mdot_H2O: {unit: kg/s, default: 0.0, description: water-vapour mass flow in}
  mdot_O2:  {unit: kg/s, default: 0.0, description: oxygen mass flow in}
  mdot_N2:  {unit: kg/s, default: 0.0, description: nitrogen mass flow in}
  T_in:     {unit: K, default: 1073.0, description: inlet temperature of the exhaust gases}
parameters:
  LHV:    {value: 1.1996051e8, unit: J/kg, description: "lower heating value of hydrogen at 298.15 K",
           source: "NIST-JANAF (Chase 1998): ΔfH°(H2O, g) = −241.826 kJ/mol over M_H2 = 2.01588 g/mol", latex: "LHV"}
  T_ref:  {value: 298.15, unit: K, description: "reference temperature of the heating value", source: "standard reference temperature", latex: "T_{ref}"}
  M_H2:   {value: 2.01588e-3, unit: kg/mol, description: molar mass of H2, source: "IUPAC standard atomic weights", latex: "M_{H_2}"}
  M_H2O:  {value: 18.01528e-3, unit: kg/mol, description: molar mass of H2O, source: "IUPAC standard atomic weights", latex: "M_{H_2O}"}
  M_O2:   {value: 31.9988e-3, unit: kg/mol, description: molar mass of O2, source: "IUPAC standard atomic weights", latex: "M_{O_2}"}
  cp_H2:  {value: 14983.53, unit: J/(kg*K), description: "c_p of H2", source: "NIST-JANAF (Chase 1998): H2, Cp(1000 K) = 30.205 J/(mol K)", latex: "c_{p,H_2}"}
  cp_H2O: {value: 2290.722, unit: J/(kg*K), description: "c_p of H2O (vapour)", source: "NIST-JANAF (Chase 1998): H2O(g), Cp(1000 K) = 41.268 J/(mol K)", latex: "c_{p,H_2O}"}
  cp_O2:  {value: 1089.728, unit: J/(kg*K), description: "c_p of O2", source: "NIST-JANAF (Chase 1998): O2, Cp(1000 K) = 34.870 J/(mol K)", latex: "c_{p,O_2}"}
  cp_N2:  {value: 1167.191, unit: J/(kg*K), description: "c_p of N2", source: "NIST-JANAF (Chase 1998): N2, Cp(1000 K) = 32.697 J/(mol K)", latex: "c_{p,N_2}"}
  C_AB:   {value: 0.5, unit: J/K, description: "thermal capacitance of the afterburner gases (C_AB of Fig. 6.102)", source: "chosen for this example: about 0.45 g of gas (1.5 L at 1100 K, 1 bar) at 1.1 kJ/(kg K)", latex: "C_{AB}"}
  T_AB0:  {value: 1073.0, unit: K, description: afterburner temperature at t = 0, source: "chosen for this example", latex: "T_{AB,0}"}
signals:
  out_H2O:   {type: function, expr: "mdot_H2O + mdot_H2*M_H2O/M_H2", description: "water-vapour mass flow out [kg/s]"}
  out_O2:    {type: function, expr: "mdot_O2 - mdot_H2*M_O2/(2*M_H2)", description: "oxygen mass flow out [kg/s]"}
  out_N2:    {type: function, expr: "mdot_N2", description: "nitrogen mass flow out [kg/s]"}
  O2_excess: {type: function, expr: "out_O2/max(mdot_O2, 1e-30)", description: "fraction of the oxygen left over (must stay > 0)"}
  cp_in:     {type: function, expr: "mdot_H2*cp_H2 + mdot_H2O*cp_H2O + mdot_O2*cp_O2 + mdot_N2*cp_N2", description: "Σ ṁ c_p in [W/K]"}
  cp_out:    {type: function, expr: "out_H2O*cp_H2O + out_O2*cp_O2 + out_N2*cp_N2", description: "Σ ṁ c_p out [W/K]"}
  T_AB:      {type: function, expr: "gas_ab.e", description: "afterburner (outlet) temperature [K]"}
  H_out:     {type: function, expr: "-h_out.f", description: "enthalpy flow out (to HX1) [W]"}
elements:
  h_in:   {type: MSf, flow: "cp_in*(T_in - T_ref)", description: "inlet enthalpy flow Ḣ_abi"}
  h_r:    {type: MSf, flow: "mdot_H2*LHV", description: "heat of burning all the hydrogen, Ḣ_r"}
  j_ab:   {type: "0", description: "afterburner temperature"}
  gas_ab: {type: C, effort: "T_AB0 + q/C_AB", description: "gas capacity C_AB (state: enthalpy since t = 0)"}
  h_out:  {type: MSf, flow: "-cp_out*(gas_ab.e - T_ref)", description: "outlet enthalpy flow (bond points into it)"}
bonds:
  - {from: h_in, to: j_ab, pseudo: true}
  - {from: h_r, to: j_ab, pseudo: true}
  - {from: j_ab, to: gas_ab, pseudo: true}
  - {from: h_out, to: j_ab, pseudo: true}
