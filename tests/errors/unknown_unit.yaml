# Units that are not units, all reported at once: an unknown name, two units run
# together, an exponent too large to be meant and a string trying to be Python.
bgc: 1
model: unknown_unit
parameters:
  m: {value: 2, unit: furlongs}
  k: {value: 1000, unit: Nm}
  c: {value: 3, unit: "m**99999999"}
inputs:
  F: {unit: "__import__('os').system('touch pwned')"}
elements:
  push:   {type: Se, effort: F}
  j:      {type: "1"}
  spring: {type: C, stiffness: k}
  damper: {type: R, resistance: c}
  mass:   {type: I, mass: m}
bonds:
  - push -> j
  - j -> spring
  - j -> damper
  - j -> mass
# expect: 6:23: BGC801
# expect: 7:26: BGC801
# expect: 8:23: BGC801
# expect: 10:13: BGC801
