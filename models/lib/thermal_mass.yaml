# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Thermal capacity of a solid in a true bond graph (temperature T effort, entropy flow Ṡ
# flow), chapter Eq. 6.144: T = T_0 exp((S − S_0)/(m c)), from dS = m c dT/T at constant
# specific heat c. The state q = S − S_0 is the entropy taken in since the start
# (q = 0: T = T_0); the stored energy ∫T dS = m c (T − T_0).
#   port th: bond INTO it (entropy flow in heats the mass)
bgc: 1
model: thermal_mass
description: Thermal capacity T = T_0 exp((S − S_0)/(m c)) (Eq. 6.144); port th (T, Ṡ).
ports:
  th: {to: mass, description: "thermal port (T, Ṡ): entropy flow in"}
parameters:
  m:   {value: 1.0, unit: kg, description: mass, source: "placeholder; override per use"}
  c:   {value: 500.0, unit: J/(kg*K), description: specific heat capacity, source: "placeholder (order of steels); override per use"}
  T_0: {value: 1073.15, unit: K, description: temperature at q = 0 (the start), source: "placeholder; override per use", latex: "T_{0}"}
signals:
  T: {type: function, expr: "mass.e", description: "temperature [K]"}
elements:
  mass: {type: C, effort: "T_0*exp(q/(m*c))", description: "thermal capacity (Eq. 6.144), state S − S_0"}
