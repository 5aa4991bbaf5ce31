# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Two-species ideal-gas mixture as a 4-port C-field (chapter §9.5.1, Eq. 6.113–6.120,
# Fig. 6.95): the storage element of the SOFC's anode (H2/H2O) and cathode (O2/N2)
# channels. A true bond graph: every effort·flow is power.
#
#   port V  (V̇, −p)   mechanical: state V [m³]; the effort is −p = ∂U/∂V, so that
#                      e·f = −p V̇ is the power the surroundings do on the gas (the
#                      convention of models/engine/gas_chamber.yaml)
#   port S  (Ṡ, T)    thermal: state S [J/K], effort T = ∂U/∂S [K]
#   port m1 (ṁ1, μ1)  material, species 1: state m1 [kg], effort μ1 = ∂U/∂m1 [J/kg]
#   port m2 (ṁ2, μ2)  material, species 2
# Bonds point INTO the field (flows are inflows). The states are absolute (V, S, m1,
# m2): a scenario gives their initial values (e.g. m1 = p1 V/(R1 T)).
#
# Laws. Constant specific heats (the chapter's assumption before Eq. 6.115), reference
# state T_r, p_r with the specific entropies s_i(T_r, p_r) and enthalpies h_i(T_r) of
# models/lib/gas_species.yaml. The entropy of species i, Eq. 6.114–6.116 integrated
# from the reference state (v_i = V/m_i, v_i,r = R_i T_r/p_r):
#   s_i = s_i,r + c_vi ln(T/T_r) + R_i ln(v_i/v_i,r)
# and S = m1 s1 + m2 s2 (Eq. 6.117) solved for T (Eq. 6.118):
#   ln(T/T_r) = θ = [S − Σ m_i (s_i,r − R_i L_i)] / (m1 c_v1 + m2 c_v2),
#   L_i = ln(m_i R_i T_r/(V p_r)) = ln(p_i/p_r) at T = T_r.
# Eq. 6.118 as printed is this relation with the reference state taken as the initial
# state (T⁰, V⁰, m_i⁰, S_i⁰ = m_i⁰ s_i⁰): its α equals (S − Σ m_i S_i⁰/m_i⁰)/Σ m_i c_vi
# and its three power factors are exp(−Σ m_i R_i ln(V m_i⁰/(V⁰ m_i))/Σ m_i c_vi), the
# R_i L_i terms here (verified term by term; tests/validation/test_gas_mixture.py
# checks T against Eq. 6.118 written out as printed).
# Internal energy U = Σ m_i (u_i,0 + c_vi T), u_i,0 = h_i(T_r) − c_pi T_r, whence
#   T = ∂U/∂S,  p = −∂U/∂V = (m1 R1 + m2 R2) T/V (Eq. 6.119),
#   μ_i = ∂U/∂m_i = h_i(T) − T s_i = h_i(T_r) + c_pi (T − T_r) − T (s_i,r + c_vi θ − R_i L_i),
# which is Eq. 6.120 on a mass basis, μ_i = μ_i⁰(T) + R_i T ln(p_i/p_r), with
# μ_i⁰(T) = h_i(T) − T (s_i,r + c_pi ln(T/T_r)) (p_i = m_i R_i T/V). The efforts are
# the gradient of one function U(V, S, m1, m2), so the field is conservative and its
# Maxwell relations (∂T/∂V = −∂p/∂S, …) hold exactly; bgc computes the stored energy
# by integrating the efforts, and U is homogeneous of degree one, so that it is
# U = TS − pV + μ1 m1 + μ2 m2 (Euler).
# The logarithms are written ln(x²)/2: the same function and derivatives for x > 0, but
# defined at every nonzero state, so that a solver's trial step or a test at random states
# (negative masses) meets no math domain error (as models/thermochemistry/reaction.yaml).
# The species data are inputs (bind them to a gas_species instance's signals); the
# defaults are H2 (1) and H2O (2) at 1073.15 K from gas_species.yaml.
bgc: 1
model: gas_mixture
description: Two-species ideal-gas mixture as a 4-port C-field (Eq. 6.113–6.120); ports V, S, m1, m2.
ports:
  V:  {to: gas.V, description: "mechanical port (V̇, −p): power in when the gas is compressed"}
  S:  {to: gas.S, description: "thermal port (Ṡ, T)"}
  m1: {to: gas.m1, description: "species-1 port (ṁ1, μ1), μ in J/kg"}
  m2: {to: gas.m2, description: "species-2 port (ṁ2, μ2), μ in J/kg"}
inputs:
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
  T_gas: {type: function, expr: "gas.S.e", description: "gas temperature (Eq. 6.118) [K]"}
  p_gas: {type: function, expr: "-gas.V.e", description: "total pressure (Eq. 6.119) [Pa]"}
  p1: {type: function, expr: "gas.m1.q*R1*gas.S.e/gas.V.q", description: "partial pressure of species 1 [Pa]"}
  p2: {type: function, expr: "gas.m2.q*R2*gas.S.e/gas.V.q", description: "partial pressure of species 2 [Pa]"}
  w1: {type: function, expr: "gas.m1.q/(gas.m1.q + gas.m2.q)", description: "mass fraction of species 1"}
elements:
  gas: {type: CF, ports: [V, S, m1, m2],
        effort: {S: "T_r*exp((q_S - q_m1*(s1 - R1*log((q_m1*R1*T_r/(q_V*p_r))**2)/2) - q_m2*(s2 - R2*log((q_m2*R2*T_r/(q_V*p_r))**2)/2))/(q_m1*cv1 + q_m2*cv2))",
                 V: "-(q_m1*R1 + q_m2*R2)*T_r*exp((q_S - q_m1*(s1 - R1*log((q_m1*R1*T_r/(q_V*p_r))**2)/2) - q_m2*(s2 - R2*log((q_m2*R2*T_r/(q_V*p_r))**2)/2))/(q_m1*cv1 + q_m2*cv2))/q_V",
                 m1: "h1 + (cv1 + R1)*(T_r*exp((q_S - q_m1*(s1 - R1*log((q_m1*R1*T_r/(q_V*p_r))**2)/2) - q_m2*(s2 - R2*log((q_m2*R2*T_r/(q_V*p_r))**2)/2))/(q_m1*cv1 + q_m2*cv2)) - T_r) - T_r*exp((q_S - q_m1*(s1 - R1*log((q_m1*R1*T_r/(q_V*p_r))**2)/2) - q_m2*(s2 - R2*log((q_m2*R2*T_r/(q_V*p_r))**2)/2))/(q_m1*cv1 + q_m2*cv2))*(s1 + cv1*(q_S - q_m1*(s1 - R1*log((q_m1*R1*T_r/(q_V*p_r))**2)/2) - q_m2*(s2 - R2*log((q_m2*R2*T_r/(q_V*p_r))**2)/2))/(q_m1*cv1 + q_m2*cv2) - R1*log((q_m1*R1*T_r/(q_V*p_r))**2)/2)",
                 m2: "h2 + (cv2 + R2)*(T_r*exp((q_S - q_m1*(s1 - R1*log((q_m1*R1*T_r/(q_V*p_r))**2)/2) - q_m2*(s2 - R2*log((q_m2*R2*T_r/(q_V*p_r))**2)/2))/(q_m1*cv1 + q_m2*cv2)) - T_r) - T_r*exp((q_S - q_m1*(s1 - R1*log((q_m1*R1*T_r/(q_V*p_r))**2)/2) - q_m2*(s2 - R2*log((q_m2*R2*T_r/(q_V*p_r))**2)/2))/(q_m1*cv1 + q_m2*cv2))*(s2 + cv2*(q_S - q_m1*(s1 - R1*log((q_m1*R1*T_r/(q_V*p_r))**2)/2) - q_m2*(s2 - R2*log((q_m2*R2*T_r/(q_V*p_r))**2)/2))/(q_m1*cv1 + q_m2*cv2) - R2*log((q_m2*R2*T_r/(q_V*p_r))**2)/2)"},
        description: "two-species ideal-gas mixture: T, −p, μ1, μ2 from V, S, m1, m2 (Eq. 6.118–6.120)"}
