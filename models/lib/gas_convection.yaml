# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Convection of a two-species gas mixture through a valve (chapter §9.5.2, Eq. 6.121–6.126,
# Fig. 6.96) as one 6-port R-field: the MR element of Fig. 6.96 with its RS-field, MTFs,
# 1_ṁ, 1_Ṡ and 0 junctions collapsed into its vector law (Eq. 6.121), efforts in, flows out.
#
#   side a: ports S_a (Ṡ, T), m1_a (ṁ1, μ1), m2_a (ṁ2, μ2)  — draw the bonds INTO these
#   side b: ports S_b, m1_b, m2_b                              — draw the bonds OUT of these
# so that positive bond flows go from a to b; each side joins the 0-junctions (or the
# C-field ports, or reservoir sources) of a gas volume holding the same two species,
# whose efforts the field reads (μ in J/kg, as gas_mixture.yaml gives them).
#
# The law, for flow from a to b (upstream u = a, downstream d = b):
#   p_ij = p_r exp((μ_ij − μ°_j(T_i))/(R_j T_i)),  μ°_j(T) = h_j(T) − T (s_j,r + c_pj ln(T/T_r))
#        the partial pressures from the efforts (Eq. 6.126; see the typo note below),
#        h_j(T) = h_j,r + c_pj (T − T_r), p_i = p_i1 + p_i2,
#   w_1i = ρ_i1/(ρ_i1 + ρ_i2), ρ_ij = p_ij/(R_j T_i)      mass fractions
#   s_i  = Σ_j w_ji (h_j(T_i) − μ_ji)/T_i                 specific entropy (Eq. 6.123; with
#        h = c_p T, the chapter's reference, this is Eq. 6.123 exactly)
#   ṁ    = K x_v (p_a − p_b)                               linear nozzle (Eq. 6.122), valve x_v
#   ṁ1 = ṁ w_1u, ṁ2 = ṁ w_2u,  Ṡ_u = ṁ s_u              carried with the upstream state
#   Ṡ_gen = ṁ B/T_d,  B = s_u (T_u − T_d) + w_1u (μ_1u − μ_1d) + w_2u (μ_2u − μ_2d)
#                                                       (Eq. 6.125, right-hand form)
#   Ṡ_d  = Ṡ_u + Ṡ_gen                                   (the 0-junction of Fig. 6.96)
# Power: Σ e·f = ṁ B − T_d Ṡ_gen = 0, the field conserves energy exactly (power
# conservation is how the chapter derives Eq. 6.125); the irreversibility appears as
# the entropy Ṡ_gen. Eq. 6.124 (Gibbs–Duhem) equates B with v (p_u − p_d), to first
# order in the differences; the left-hand form of Eq. 6.125, ṁ v (p_u − p_d)/T_d, is
# therefore the same generation to first order, and B is used because only it keeps
# the power balance exact.
# Second law. With the ideal-gas constant-c_p potentials,
#   B = Σ w_ju c_pj [(T_u − T_d) − T_d ln(T_u/T_d)] + (R T_d/M_u)[Σ x_ju ln(x_ju/x_jd) + ln(p_u/p_d)]
# (x mole fractions, M_u the upstream molar mass): the first bracket is ≥ 0 (convexity
# of ln), the second is a relative entropy (≥ 0) plus ln(p_u/p_d) ≥ 0 for flow from
# the higher pressure. So Ṡ_gen ≥ 0 for every state, not only near equilibrium.
# Flow reversal. When p_b > p_a the roles swap: upstream is b, ṁ < 0, and Ṡ_gen
# (computed with u = b, d = a) is added at side a. The switch is an `if_` on the sign of
# p_a − p_b (no event): every flow is proportional to ṁ, which is zero at the switch,
# so the flows are continuous across it (their slope is not); the solver needs no
# restart there.
# Typo of Eq. 6.126. It prints the exponent of (T_u/T_u⁰) as c_v/R; eliminating v from
# p = R T/v, s = s⁰ + c_v ln(T/T⁰) + R ln(v/v⁰) and μ = c_p T − T s (the chapter's
# h = c_p T) gives p = p⁰ exp(μ/(R T) − μ⁰/(R T⁰)) (T/T⁰)^(c_p/R): the exponent is
# c_p/R. The form above is the same relation written with μ°_j(T).
bgc: 1
model: gas_convection
description: Convection of a two-species gas mixture through a valve-modulated linear nozzle (6-port R-field, Eq. 6.121-6.126).
ports:
  S_a:  {to: conv.S_a, description: "side a, thermal (Ṡ, T): bond into the field"}
  m1_a: {to: conv.m1_a, description: "side a, species 1 (ṁ1, μ1): bond into the field"}
  m2_a: {to: conv.m2_a, description: "side a, species 2 (ṁ2, μ2): bond into the field"}
  S_b:  {to: conv.S_b, description: "side b, thermal: bond out of the field"}
  m1_b: {to: conv.m1_b, description: "side b, species 1: bond out of the field"}
  m2_b: {to: conv.m2_b, description: "side b, species 2: bond out of the field"}
parameters:
  K: {value: 1.0e-8, unit: kg/(s*Pa), description: "nozzle coefficient of Eq. 6.122 at full opening x = 1",
      source: "placeholder; override per use"}
inputs:
  x_v: {default: 1.0, unit: "1", description: "valve position (0 shut, 1 fully open)"}
  T_r: {default: 1073.15, unit: K, description: "reference temperature of the species data"}
  p_r: {default: 1.0e5, unit: Pa, description: "reference pressure of the species entropies"}
  R1:  {default: 4124.237, unit: J/(kg*K), description: "gas constant of species 1"}
  cv1: {default: 10987.37, unit: J/(kg*K), description: "c_v of species 1 at T_r"}
  h1:  {default: 1.13611e7, unit: J/kg, description: "specific enthalpy of species 1 at T_r"}
  s1:  {default: 83519.68, unit: J/(kg*K), description: "specific entropy of species 1 at T_r, p_r"}
  R2:  {default: 461.53, unit: J/(kg*K), description: "gas constant of species 2"}
  cv2: {default: 1884.691, unit: J/(kg*K), description: "c_v of species 2 at T_r"}
  h2:  {default: -1.181047e7, unit: J/kg, description: "specific enthalpy of species 2 at T_r"}
  s2:  {default: 13082.68, unit: J/(kg*K), description: "specific entropy of species 2 at T_r, p_r"}
signals:
  pa1:  {type: function, expr: "p_r*exp((conv.m1_a.e - h1 - (cv1 + R1)*(conv.S_a.e - T_r) + conv.S_a.e*(s1 + (cv1 + R1)*log(conv.S_a.e/T_r)))/(R1*conv.S_a.e))",
         description: "partial pressure of species 1 at side a, from μ1 and T (Eq. 6.126, c_p exponent) [Pa]"}
  pa2:  {type: function, expr: "p_r*exp((conv.m2_a.e - h2 - (cv2 + R2)*(conv.S_a.e - T_r) + conv.S_a.e*(s2 + (cv2 + R2)*log(conv.S_a.e/T_r)))/(R2*conv.S_a.e))",
         description: "partial pressure of species 2 at side a [Pa]"}
  pb1:  {type: function, expr: "p_r*exp((conv.m1_b.e - h1 - (cv1 + R1)*(conv.S_b.e - T_r) + conv.S_b.e*(s1 + (cv1 + R1)*log(conv.S_b.e/T_r)))/(R1*conv.S_b.e))",
         description: "partial pressure of species 1 at side b [Pa]"}
  pb2:  {type: function, expr: "p_r*exp((conv.m2_b.e - h2 - (cv2 + R2)*(conv.S_b.e - T_r) + conv.S_b.e*(s2 + (cv2 + R2)*log(conv.S_b.e/T_r)))/(R2*conv.S_b.e))",
         description: "partial pressure of species 2 at side b [Pa]"}
  p_a:  {type: function, expr: "pa1 + pa2", description: "total pressure at side a [Pa]"}
  p_b:  {type: function, expr: "pb1 + pb2", description: "total pressure at side b [Pa]"}
  w1a:  {type: function, expr: "(pa1/R1)/(pa1/R1 + pa2/R2)", description: "mass fraction of species 1 at side a"}
  w1b:  {type: function, expr: "(pb1/R1)/(pb1/R1 + pb2/R2)", description: "mass fraction of species 1 at side b"}
  s_a:  {type: function, expr: "(w1a*(h1 + (cv1 + R1)*(conv.S_a.e - T_r) - conv.m1_a.e) + (1 - w1a)*(h2 + (cv2 + R2)*(conv.S_a.e - T_r) - conv.m2_a.e))/conv.S_a.e",
         description: "specific entropy of the gas at side a (Eq. 6.123) [J/(kg K)]"}
  s_b:  {type: function, expr: "(w1b*(h1 + (cv1 + R1)*(conv.S_b.e - T_r) - conv.m1_b.e) + (1 - w1b)*(h2 + (cv2 + R2)*(conv.S_b.e - T_r) - conv.m2_b.e))/conv.S_b.e",
         description: "specific entropy of the gas at side b [J/(kg K)]"}
  mdot: {type: function, expr: "K*x_v*(p_a - p_b)", description: "mixture mass flow a → b (Eq. 6.122) [kg/s]"}
  w1u:  {type: function, expr: "if_(p_a >= p_b, w1a, w1b)", description: "upstream mass fraction of species 1"}
  s_u:  {type: function, expr: "if_(p_a >= p_b, s_a, s_b)", description: "upstream specific entropy [J/(kg K)]"}
  S_gen: {type: function,
          expr: "if_(p_a >= p_b, mdot*(s_a*(conv.S_a.e - conv.S_b.e) + w1a*(conv.m1_a.e - conv.m1_b.e) + (1 - w1a)*(conv.m2_a.e - conv.m2_b.e))/conv.S_b.e, -mdot*(s_b*(conv.S_b.e - conv.S_a.e) + w1b*(conv.m1_b.e - conv.m1_a.e) + (1 - w1b)*(conv.m2_b.e - conv.m2_a.e))/conv.S_a.e)",
          description: "entropy generated (Eq. 6.125), ≥ 0 [W/K]"}
elements:
  conv: {type: RF, ports: [S_a, m1_a, m2_a, S_b, m1_b, m2_b],
         flow: {S_a: "mdot*s_u - if_(p_a >= p_b, 0, S_gen)",
                m1_a: "mdot*w1u",
                m2_a: "mdot*(1 - w1u)",
                S_b: "-(mdot*s_u + if_(p_a >= p_b, S_gen, 0))",
                m1_b: "-mdot*w1u",
                m2_b: "-mdot*(1 - w1u)"},
         description: "6-port convection field: flows from the six efforts (Eq. 6.121); own flows at side b are the negatives of the bond flows"}
