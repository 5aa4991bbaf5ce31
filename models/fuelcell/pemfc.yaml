# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Proton exchange membrane fuel cell, one cell (chapter §9.7-9.9, Eq. 6.152-6.160,
# Fig. 6.109-6.111): static one-dimensional model with thermal transients and the
# double-layer dynamics.
#
#   chemical (true: μ [J/mol], ṅ [mol/s])
#     MSe:hydrogen ---------------------> 1_J -> TF:n_eF -> 1_i        (Fig. 6.109: anode block)
#     MSe:oxygen -> TF:half (ν_O2 = 1/2) -> 1_J                         (cathode block, TF 1/2)
#     1_J -> MSe:water                                                   (product)
#   electrical (true: V, A)
#     1_i -> 0_dla{C:dl_a, RS:act_a}, 1_i -> 0_dlc{C:dl_c, RS:act_c}    (Fig. 6.110)
#     1_i -> RS:conc, 1_i -> RS:ohm, 1_i -> Sf:load                      (Fig. 6.111)
#   thermal (true: T [K], Ṡ [W/K]), 1-D through the cell
#     ambient/coolant <- plate_a - an - mem - ca - plate_c -> coolant/ambient
#     RS heat ports -> an (act_a), mem (ohm), ca (act_c, conc); MSf:rev_heat -> ca
#   gas supply (pseudo: p [bar], D [m^3/s], Eq. 6.153)
#     Se:p_an -> 0_an_gas -> MSf:D_H2 ;  Se:p_ca -> 0_ca_gas -> MSf:D_O2
#
# Nernst conversion and the sign of Eq. 6.156. Eq. 6.154 writes E = −ΔG/(n_e F)
# = (ΔG_c − ΔG_a)/(n_e F) and Eq. 6.156 ΔG_c = ΔG_c° − (RT/2) ln P_O2,
# ΔG_a = ΔG_a° − RT ln P_H2. Put together they give
# E = E° + (RT/(n_e F))(ln P_H2 − ½ ln P_O2): raising the oxygen pressure would
# lower the cell voltage, against the Nernst equation (and against the chapter's
# own remark for the SOFC that a higher pressure raises the Nernst voltage). Here
# the reaction H2 + ½ O2 -> H2O (Eq. 6.152 per mole of H2, n_e = 2) is written as
# chemical bonds: the 1-junction 1_J sums the efforts μ_H2 + ½ μ_O2 − μ_H2O = −ΔG
# (the reaction affinity), with μ_i = h_i(T) − T s_i(T, p_i) and
# s_i = s_i° + c_p,i ln(T/T_0) − R ln(p_i/p°) for the gases, and the TF of
# modulus n_e F turns it into E = −ΔG/(n_e F) = E°(T) + (RT/(n_e F)) ln(p_H2 p_O2^½)
# (both reactant pressures raise E; Larminie & Dicks 2003, Eq. 2.8 form). The product
# water is liquid (T < 100 °C, Nafion, §9.7) at unit activity: it has no pressure term,
# as in Eq. 6.156. Eq. 6.157-6.160 with constant c_p (the zero-order case of the
# chapter's c_p polynomial) give ΔH(T) = ΔH° + Δc_p (T − T_0),
# ΔS(T) = ΔS° + Δc_p ln(T/T_0), which is what the species potentials sum to.
#
# Reaction heat (Eq. 6.145-6.146). The chemical sources deliver −ΔG·J to the
# electrical side; the rest of the reaction enthalpy, −TΔS·J, enters the cathode
# catalyst layer as the entropy flow Ṡ_r = −ΔS·J (MSf rev_heat, the PEMFC form of
# Eq. 6.146: Σ ṁ(h − μ)/T). All of the reaction is placed at the cathode
# temperature T_ca, where the water forms: ΔG, ΔS and the rate J are evaluated there.
#
# Double layer and overvoltages (§9.9.2). Each electrode is a double-layer capacitor
# C_dl in parallel with its activation RS element (the equivalent circuit of
# Larminie & Dicks 2003, §3.8, Fig. 3.20). The activation law is the chapter's
# Eq. 6.141 term, η = (RT/(n_e F))·2 asinh(0.5 i/i_0), written in the flow form the
# causality needs, i = 2 i_0 sinh(n_e F η/(2RT)) (explicit, so no algebraic loop). Its
# argument is clipped to ±x_max = ±40 (η ≈ 1.2 V, above the reversible voltage, so never
# reached in operation) so that a steady-state solver's trial points cannot overflow.
# The concentration loss of Eq. 6.140, η = −(RT/(n_e F)) ln(1 − i/i_L), is a separate
# RS element in series, on the oxygen side (the cathode temperature): keeping it out
# of the parallel branch keeps every law explicit (their sum could not be inverted in
# closed form). The ohmic loss i R_ohm (Eq. 6.148) heats the membrane (RS ohm). The
# reaction rate is the cell current, J = i/(n_e F) (Eq. 6.155): the double-layer
# charge is counted with the reaction, the simplification of that equivalent circuit.
#
# External load. An electronic load in current mode (a flow source drawing the input
# i_load): the polarisation curve is a current staircase, the double-layer transient
# a current step. Its effort is the terminal voltage V_cell. The current must stay
# below the limiting current i_L·A (160 A), where Eq. 6.140 is not defined.
#
# Open-circuit voltage. With pure H2 and O2 at 1 bar and 80 °C the reversible voltage,
# and so the open-circuit voltage of this model, is 1.183 V; the chapter's "around
# 1.1 volts" (§9.7) is a round figure. Measured PEM cells show less (about 1.0 V) because
# of hydrogen crossover and mixed potentials (Larminie & Dicks 2003, §3.5), which the
# chapter's model does not include, and neither does this one.
#
# Thermal network (§9.9.3). Five lumped temperatures through the cell (anode end
# plate, anode GDL + catalyst layer, membrane, cathode, cathode end plate), thermal
# capacities by Eq. 6.144, T = T_0 exp(S/(m c)) (state: entropy since the start, so
# every node starts at T_op), conduction between neighbours as 2-port R-fields of the
# form of Eq. 6.143 (Ṡ_in = G ΔT/T_hot, Ṡ_out = G ΔT/T_cold: the heat is conserved and
# entropy G ΔT²/(T_hot T_cold) is produced). At each end plate heat leaves by
# conduction to the stack frame (ambient), forced convection to the coolant and
# radiation to the surroundings (Eq. 6.149 with the surroundings black:
# Ṡ = σ ε A (T⁴ − T_amb⁴)/T), each a 2-port R-field of the same kind. The ambient and
# the coolant are sources of effort (§9.9.3: "the environment temperature T_0 is
# modeled by sources of effort"). These thermal parts are written in this file,
# as the PEMFC needs them.
#
# True and pseudo parts. The thermal side uses T and Ṡ (true bonds), so that the RS
# heat ports join it directly and the energy audit covers chemistry, electricity and
# heat. The gas supply uses the chapter's pseudo variables (§9.9.1): pressure in bar
# and volume flow D = J V_m, V_m = 10⁻⁵ R T/p (Eq. 6.153); with the cell pressure
# constant (an assumption of §9.9) this part only reports the gas consumption.
#
# Numbers. The chapter gives none (its refs. [60], [63] are not reproduced). Each
# parameter names its source; none are the book's.
bgc: 1
model: pemfc
description: >
  One PEM fuel cell (§9.7-9.9, Eq. 6.152-6.160, Fig. 6.109-6.111): chemical bonds of
  H2, O2 and liquid water summed to −ΔG and turned into the Nernst voltage by a TF
  n_e F; double-layer capacitors with asinh activation RS elements at both
  electrodes; concentration and ohmic RS elements; a current-mode electronic load;
  a five-node thermal network (Eq. 6.144 capacities, conduction, coolant convection,
  end-plate radiation) fed by the RS heat ports and the reversible reaction heat;
  pseudo gas-supply bonds (Eq. 6.153).
parameters:
  Rg:    {value: 8.314462618, unit: J/(mol*K), description: molar gas constant, source: "CODATA 2018 (exact)", latex: "R"}
  Fa:    {value: 96485.33212, unit: C/mol, description: Faraday constant, source: "CODATA 2018 (exact)", latex: "F"}
  n_e:   {value: 2, unit: "1", description: "electrons per mole of H2 (Eq. 6.152, 6.154)", source: "stoichiometry of Eq. 6.152", latex: "n_{e}"}
  sigma: {value: 5.670374419e-8, unit: W/(m^2*K^4), description: Stefan-Boltzmann constant, source: "CODATA 2018", latex: "\\sigma"}
  T_0:   {value: 298.15, unit: K, description: "reference temperature of the tabulated species data", source: "standard reference temperature", latex: "T_{0}"}
  p_std: {value: 1.0, unit: bar, description: "standard pressure p° (the chapter's reference of 1 bar, §9.9.1)", source: "IUPAC standard pressure", latex: "p^{\\circ}"}
  h_W:   {value: -285830.0, unit: J/mol, description: "enthalpy of formation of liquid water at T_0", source: "CODATA Key Values for Thermodynamics (Cox, Wagman, Medvedev 1989): ΔfH°(H2O, l) = −285.830 kJ/mol", latex: "h_{W}^{0}"}
  s_W:   {value: 69.95, unit: J/(mol*K), description: "standard molar entropy of liquid water at T_0", source: "CODATA Key Values for Thermodynamics (1989): S°(H2O, l) = 69.95 J/(mol K)", latex: "s_{W}^{0}"}
  s_H:   {value: 130.68, unit: J/(mol*K), description: "standard molar entropy of H2(g) at T_0 (ΔfH = 0: element)", source: "CODATA Key Values for Thermodynamics (1989): S°(H2, g) = 130.680 J/(mol K)", latex: "s_{H}^{0}"}
  s_O:   {value: 205.152, unit: J/(mol*K), description: "standard molar entropy of O2(g) at T_0 (ΔfH = 0: element)", source: "CODATA Key Values for Thermodynamics (1989): S°(O2, g) = 205.152 J/(mol K)", latex: "s_{O}^{0}"}
  cp_W:  {value: 75.33, unit: J/(mol*K), description: "molar heat capacity of liquid water (taken constant, 298-373 K)", source: "NIST Chemistry WebBook, water (liquid), Cp at 298 K ≈ 75.3 J/(mol K)", latex: "c_{p,W}"}
  cp_H:  {value: 28.84, unit: J/(mol*K), description: "molar heat capacity of H2(g) (taken constant)", source: "NIST-JANAF Thermochemical Tables (Chase 1998), H2: Cp(298.15 K) = 28.836 J/(mol K)", latex: "c_{p,H}"}
  cp_O:  {value: 29.38, unit: J/(mol*K), description: "molar heat capacity of O2(g) (taken constant)", source: "NIST-JANAF Thermochemical Tables (Chase 1998), O2: Cp(298.15 K) = 29.376 J/(mol K)", latex: "c_{p,O}"}
  p_H2:  {value: 1.0, unit: bar, description: "hydrogen pressure in the anode channel (pure H2, §9.9)", source: "chosen for this example: the chapter's reference pressure of 1 bar", latex: "p_{H_2}"}
  p_O2:  {value: 1.0, unit: bar, description: "oxygen pressure in the cathode channel (pure O2, §9.9)", source: "chosen for this example: the chapter's reference pressure of 1 bar", latex: "p_{O_2}"}
  A_cell: {value: 100.0, unit: cm^2, description: active cell area, source: "chosen for this example (a laboratory single cell)", latex: "A_{c}"}
  i0_c:  {value: 6.7e-5, unit: A/cm^2, description: "exchange current density of the cathode (oxygen electrode)", source: "Larminie & Dicks, Fuel Cell Systems Explained, 2nd ed. 2003, §3.10: i_0 = 0.067 mA/cm² for a typical low-temperature PEMFC", latex: "i_{0,c}"}
  i0_a:  {value: 0.2, unit: A/cm^2, description: "exchange current density of the anode (hydrogen electrode, Pt/C)", source: "chosen for this example: hydrogen on a Pt/C electrode is faster than the oxygen electrode by orders of magnitude (Larminie & Dicks 2003, §3.4); gives an anode loss below 0.05 V at 1 A/cm²", latex: "i_{0,a}"}
  i_L:   {value: 1.6, unit: A/cm^2, description: "limiting current density (Eq. 6.140)", source: "chosen for this example: PEMFC limiting current densities are of the order of 1-2 A/cm² (Barbir, PEM Fuel Cells: Theory and Practice, 2005, ch. 3)", latex: "i_{L}"}
  r_ohm: {value: 0.03, unit: ohm*cm^2, description: "area-specific ohmic resistance (membrane and contacts)", source: "Larminie & Dicks 2003, §3.10: r = 30e-6 kΩ cm² for a typical low-temperature PEMFC", latex: "r_{ohm}"}
  c_dl:  {value: 0.03, unit: F/cm^2, description: "double-layer capacitance per electrode area", source: "chosen for this example: Larminie & Dicks 2003, §3.8 ('a few Farads' for a practical cell); 3 F per electrode for 100 cm²", latex: "c_{dl}"}
  x_max: {value: 40.0, unit: "1", description: "bound on the magnitude of the sinh argument of the activation laws (only against overflow while a solver iterates)", source: "chosen: 40 corresponds to η = 40·2RT/(n_e F) ≈ 1.2 V at 353 K, above the reversible voltage, never reached by a cell", latex: "x_{max}"}
  T_op:  {value: 353.15, unit: K, description: "initial temperature of every node (80 °C)", source: "typical Nafion PEMFC operating temperature (§9.7: 50-120 °C; Pukrushpan, Stefanopoulou & Peng 2004: 80 °C)", latex: "T_{op}"}
  T_amb: {value: 298.15, unit: K, description: ambient temperature (frame and surroundings), source: "chosen for this example", latex: "T_{amb}"}
  T_cool: {value: 348.15, unit: K, description: coolant temperature at the end plates, source: "chosen for this example (coolant 5 K below the initial temperature)", latex: "T_{cool}"}
  m_p:   {value: 0.054, unit: kg, description: "mass of one end (bipolar) plate", source: "chosen: 100 cm² × 3 mm graphite composite, 1800 kg/m³", latex: "m_{p}"}
  c_p:   {value: 710.0, unit: J/(kg*K), description: "specific heat of the graphite plates and electrodes", source: "Incropera & DeWitt, Fundamentals of Heat and Mass Transfer, Table A.1 (graphite, 300 K: 710 J/(kg K))", latex: "c_{gr}"}
  m_e:   {value: 1.0e-3, unit: kg, description: "mass of one electrode (gas diffusion + catalyst layer)", source: "chosen: 100 cm² × 0.25 mm carbon paper, 400 kg/m³", latex: "m_{e}"}
  m_m:   {value: 1.0e-3, unit: kg, description: "mass of the membrane", source: "chosen: 100 cm² × 50 µm Nafion, 2000 kg/m³", latex: "m_{m}"}
  c_m:   {value: 1100.0, unit: J/(kg*K), description: "specific heat of the membrane", source: "order of Nafion's specific heat, about 1.1 kJ/(kg K) (as used e.g. in PEMFC thermal models); chosen for this example", latex: "c_{m}"}
  G_em:  {value: 40.0, unit: W/K, description: "conductance electrode-membrane (half thicknesses)", source: "chosen: k A / L with k ≈ 0.2 W/(m K) (Nafion) over about 50 µm, 100 cm²", latex: "G_{em}"}
  G_pe:  {value: 20.0, unit: W/K, description: "conductance end plate-electrode (carbon paper and contact)", source: "chosen: k ≈ 0.5 W/(m K) through-plane over 0.25 mm, 100 cm²", latex: "G_{pe}"}
  G_fr:  {value: 0.2, unit: W/K, description: "conduction from an end plate to the stack frame (ambient)", source: "chosen for this example", latex: "G_{fr}"}
  h_cool: {value: 500.0, unit: W/(m^2*K), description: "forced-convection coefficient at the end plate (coolant)", source: "chosen: forced liquid cooling, 100-1000 W/(m² K) (Incropera & DeWitt, Table 1.1)", latex: "h_{c}"}
  cm2_per_m2: {value: 1.0e+4, unit: cm^2/m^2, description: "unit conversion: square centimetres per square metre (keeps the area's unit checkable)", latex: "c_{A}"}
  eps_p: {value: 0.8, unit: "1", description: "emissivity of the end plates (graphite)", source: "order of oxidised graphite emissivity 0.7-0.9 (Incropera & DeWitt, Table A.11)", latex: "\\varepsilon_{p}"}
inputs:
  i_load: {unit: A, default: 0, description: "current drawn by the electronic load"}
signals:
  A_m2:    {type: function, expr: "A_cell/cm2_per_m2", description: "cell area [m^2]"}
  T_ca:    {type: function, expr: "ca.e", description: "cathode temperature, where the reaction is evaluated [K]"}
  J:       {type: function, expr: "nF.in.f", description: "reaction rate J = i/(n_e F), Eq. 6.155 [mol/s]"}
  mu_H:    {type: function, expr: "cp_H*(T_ca - T_0) - T_ca*(s_H + cp_H*log(T_ca/T_0) - Rg*log(p_H2/p_std))",
            description: "chemical potential of H2 at T_ca, p_H2 [J/mol]"}
  mu_O:    {type: function, expr: "cp_O*(T_ca - T_0) - T_ca*(s_O + cp_O*log(T_ca/T_0) - Rg*log(p_O2/p_std))",
            description: "chemical potential of O2 at T_ca, p_O2 [J/mol]"}
  mu_W:    {type: function, expr: "h_W + cp_W*(T_ca - T_0) - T_ca*(s_W + cp_W*log(T_ca/T_0))",
            description: "chemical potential of liquid water at T_ca [J/mol]"}
  dS_r:    {type: function, expr: "(s_W + cp_W*log(T_ca/T_0)) - (s_H + cp_H*log(T_ca/T_0) - Rg*log(p_H2/p_std)) - (s_O + cp_O*log(T_ca/T_0) - Rg*log(p_O2/p_std))/2",
            description: "reaction entropy ΔS(T, p) of H2 + ½O2 -> H2O(l) (Eq. 6.160 with constant c_p) [J/(mol K)]"}
  dH_r:    {type: function, expr: "h_W + (cp_W - cp_H - cp_O/2)*(T_ca - T_0)", description: "reaction enthalpy ΔH(T) (Eq. 6.159) [J/mol]"}
  E_nernst: {type: function, expr: "(mu_H + mu_O/2 - mu_W)/(n_e*Fa)", description: "reversible voltage E = −ΔG/(n_e F) (Eq. 6.154) [V]"}
  V_cell:  {type: function, expr: "load.e", description: "terminal voltage [V]"}
  eta_act_a: {type: function, expr: "dl_a.e", description: "anode activation overvoltage (double-layer voltage) [V]"}
  eta_act_c: {type: function, expr: "dl_c.e", description: "cathode activation overvoltage (double-layer voltage) [V]"}
  eta_conc: {type: function, expr: "conc.port.e", description: "concentration overvoltage [V]"}
  eta_ohm: {type: function, expr: "ohm.port.e", description: "ohmic loss [V]"}
  Q_gen:   {type: function, expr: "act_a.port.e*act_a.port.f + act_c.port.e*act_c.port.f + conc.port.e*conc.port.f + ohm.port.e*ohm.port.f + T_ca*rev_heat.f",
            description: "heat generated in the cell: overvoltage losses and reversible heat −TΔS·J [W]"}
  Q_out:   {type: function, expr: "-(T_amb*(fr_a.b.f + rad_a.b.f + fr_c.b.f + rad_c.b.f) + T_cool*(cool_a.b.f + cool_c.b.f))",
            description: "heat leaving to the ambient and the coolant [W]"}
elements:
  # chemistry (Fig. 6.109): species potentials summed at 1_J
  hydrogen: {type: MSe, effort: mu_H, description: "H2 supplied to the anode: μ_H2 (ΔG_a of Eq. 6.156, sign resolved)"}
  oxygen:   {type: MSe, effort: mu_O, description: "O2 supplied to the cathode: μ_O2"}
  half:     {type: TF, ratio: 2, description: "ν_O2 = 1/2: e_out = μ_O2/2, ṅ_O2 = J/2 (Fig. 6.111: TF with modulus 1/2)"}
  water:    {type: MSe, effort: mu_W, description: "liquid water produced: μ_H2O (the bond points into it)"}
  rxn:      {type: "1", description: "reaction rate J; sums the affinity −ΔG = μ_H2 + ½μ_O2 − μ_H2O"}
  nF:       {type: TF, ratio: n_e*Fa, description: "−ΔG = n_e F E and i = n_e F J (Eq. 6.154-6.155)"}
  # electrical (Fig. 6.110-6.111)
  j_i:      {type: "1", description: "cell current i; E = η_a + η_c + η_conc + η_ohm + V_cell"}
  j_dla:    {type: "0", description: "anode double layer: common voltage η_act,a"}
  dl_a:     {type: C, capacitance: c_dl*A_cell, description: "anode double-layer capacitor"}
  act_a:    {type: RS, flow: "2*i0_a*A_cell*sinh(max(-x_max, min(n_e*Fa*e/(2*Rg*an.e), x_max)))",
             description: "anode activation, η = (RT/(n_e F))·2 asinh(0.5 i/i_0,a) (Eq. 6.141), at the anode temperature"}
  j_dlc:    {type: "0", description: "cathode double layer: common voltage η_act,c"}
  dl_c:     {type: C, capacitance: c_dl*A_cell, description: "cathode double-layer capacitor"}
  act_c:    {type: RS, flow: "2*i0_c*A_cell*sinh(max(-x_max, min(n_e*Fa*e/(2*Rg*ca.e), x_max)))",
             description: "cathode activation, η = (RT/(n_e F))·2 asinh(0.5 i/i_0,c) (Eq. 6.141), at the cathode temperature"}
  conc:     {type: RS, effort: "-Rg*ca.e/(n_e*Fa)*log(1 - f/(i_L*A_cell))",
             description: "concentration loss −(RT/(n_e F)) ln(1 − i/i_L) (Eq. 6.140), heat to the cathode"}
  ohm:      {type: RS, resistance: r_ohm/A_cell, description: "ohmic loss i R_ohm (Eq. 6.148), heat to the membrane"}
  load:     {type: Sf, flow: "-i_load", description: "electronic load drawing i_load: the bond points into it, so the nominal (outward) flow is −i_load"}
  # thermal nodes (Eq. 6.144)
  plate_a:  {type: C, effort: "T_op*exp(q/(m_p*c_p))", description: "anode end plate, T = T_op exp(S/(m c))"}
  an:       {type: C, effort: "T_op*exp(q/(m_e*c_p))", description: "anode electrode (GDL + catalyst layer)"}
  mem:      {type: C, effort: "T_op*exp(q/(m_m*c_m))", description: "membrane"}
  ca:       {type: C, effort: "T_op*exp(q/(m_e*c_p))", description: "cathode electrode (GDL + catalyst layer)"}
  plate_c:  {type: C, effort: "T_op*exp(q/(m_p*c_p))", description: "cathode end plate"}
  j_pa:     {type: "0", description: "anode end-plate temperature"}
  j_an:     {type: "0", description: "anode temperature"}
  j_mem:    {type: "0", description: "membrane temperature"}
  j_ca:     {type: "0", description: "cathode temperature"}
  j_pc:     {type: "0", description: "cathode end-plate temperature"}
  rev_heat: {type: MSf, flow: "-dS_r*J", description: "reversible reaction heat as entropy flow Ṡ_r = −ΔS·J into the cathode (Eq. 6.146)"}
  # conduction, convection, radiation: 2-port R-fields (Eq. 6.143, 6.149)
  k_pa:     {type: RF, ports: [a, b], flow: {a: "G_pe*(e_a - e_b)/e_a", b: "G_pe*(e_b - e_a)/e_b"}, description: "conduction anode plate - anode"}
  k_am:     {type: RF, ports: [a, b], flow: {a: "G_em*(e_a - e_b)/e_a", b: "G_em*(e_b - e_a)/e_b"}, description: "conduction anode - membrane"}
  k_mc:     {type: RF, ports: [a, b], flow: {a: "G_em*(e_a - e_b)/e_a", b: "G_em*(e_b - e_a)/e_b"}, description: "conduction membrane - cathode"}
  k_cp:     {type: RF, ports: [a, b], flow: {a: "G_pe*(e_a - e_b)/e_a", b: "G_pe*(e_b - e_a)/e_b"}, description: "conduction cathode - cathode plate"}
  fr_a:     {type: RF, ports: [a, b], flow: {a: "G_fr*(e_a - e_b)/e_a", b: "G_fr*(e_b - e_a)/e_b"}, description: "conduction anode plate - frame (ambient)"}
  fr_c:     {type: RF, ports: [a, b], flow: {a: "G_fr*(e_a - e_b)/e_a", b: "G_fr*(e_b - e_a)/e_b"}, description: "conduction cathode plate - frame (ambient)"}
  cool_a:   {type: RF, ports: [a, b], flow: {a: "h_cool*A_m2*(e_a - e_b)/e_a", b: "h_cool*A_m2*(e_b - e_a)/e_b"}, description: "forced convection anode plate - coolant"}
  cool_c:   {type: RF, ports: [a, b], flow: {a: "h_cool*A_m2*(e_a - e_b)/e_a", b: "h_cool*A_m2*(e_b - e_a)/e_b"}, description: "forced convection cathode plate - coolant"}
  rad_a:    {type: RF, ports: [a, b], flow: {a: "sigma*eps_p*A_m2*(e_a**4 - e_b**4)/e_a", b: "sigma*eps_p*A_m2*(e_b**4 - e_a**4)/e_b"}, description: "radiation anode plate - surroundings (Eq. 6.149-6.150)"}
  rad_c:    {type: RF, ports: [a, b], flow: {a: "sigma*eps_p*A_m2*(e_a**4 - e_b**4)/e_a", b: "sigma*eps_p*A_m2*(e_b**4 - e_a**4)/e_b"}, description: "radiation cathode plate - surroundings (Eq. 6.149-6.150)"}
  ambient:  {type: Se, effort: T_amb, description: "ambient temperature (frame, surroundings)"}
  j_amb:    {type: "0", description: ambient}
  coolant:  {type: Se, effort: T_cool, description: "coolant temperature"}
  j_cool:   {type: "0", description: coolant}
  # gas supply, pseudo (Eq. 6.153)
  p_an:     {type: Se, effort: p_H2, description: "anode supply pressure [bar]"}
  j_an_gas: {type: "0", description: anode channel pressure}
  D_H2:     {type: MSf, flow: "J*1e-5*Rg*T_ca/p_H2", description: "hydrogen volume flow consumed, D = J V_m, V_m = 10⁻⁵ R T/p (Eq. 6.153) [m^3/s]"}
  p_ca:     {type: Se, effort: p_O2, description: "cathode supply pressure [bar]"}
  j_ca_gas: {type: "0", description: cathode channel pressure}
  D_O2:     {type: MSf, flow: "J/2*1e-5*Rg*T_ca/p_O2", description: "oxygen volume flow consumed, ½J V_m (Eq. 6.153) [m^3/s]"}
bonds:
  - hydrogen -> rxn
  - oxygen -> half.in
  - half.out -> rxn
  - rxn -> water
  - rxn -> nF.in
  - nF.out -> j_i
  - j_i -> j_dla
  - j_dla -> dl_a
  - j_dla -> act_a.port
  - j_i -> j_dlc
  - j_dlc -> dl_c
  - j_dlc -> act_c.port
  - j_i -> conc.port
  - j_i -> ohm.port
  - j_i -> load
  - act_a.heat -> j_an
  - act_c.heat -> j_ca
  - conc.heat -> j_ca
  - ohm.heat -> j_mem
  - rev_heat -> j_ca
  - j_pa -> plate_a
  - j_an -> an
  - j_mem -> mem
  - j_ca -> ca
  - j_pc -> plate_c
  - j_pa -> k_pa.a
  - j_an -> k_pa.b
  - j_an -> k_am.a
  - j_mem -> k_am.b
  - j_mem -> k_mc.a
  - j_ca -> k_mc.b
  - j_ca -> k_cp.a
  - j_pc -> k_cp.b
  - j_pa -> fr_a.a
  - j_amb -> fr_a.b
  - j_pc -> fr_c.a
  - j_amb -> fr_c.b
  - j_pa -> cool_a.a
  - j_cool -> cool_a.b
  - j_pc -> cool_c.a
  - j_cool -> cool_c.b
  - j_pa -> rad_a.a
  - j_amb -> rad_a.b
  - j_pc -> rad_c.a
  - j_amb -> rad_c.b
  - ambient -> j_amb
  - coolant -> j_cool
  - p_an -> j_an_gas
  - {from: j_an_gas, to: D_H2, pseudo: true, description: "anode gas consumption: p [bar], D [m^3/s] (pseudo)"}
  - p_ca -> j_ca_gas
  - {from: j_ca_gas, to: D_O2, pseudo: true, description: "cathode gas consumption (pseudo)"}
