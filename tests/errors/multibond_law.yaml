# Vector laws of the wrong shape: a list of 2 for a 3-vector, a matrix law of a kind
# that has none (a full compliance matrix), a vector of an element kind without one, a
# vector element without a law (its key misspelt) and an unknown key (reported once).
bgc: 1
model: multibond_law
elements:
  v: {type: "1", dim: 3}
  P: {type: I, dim: 3, mass: [1, 2]}
  K: {type: C, dim: 3, compliance: [[1, 2, 0], [2, 1, 0], [0, 0, 1]]}
  H: {type: RS, dim: 3, resistance: 1}
  Q: {type: I, dim: 3, masss: 1}
  D: {type: R, dim: 3, resistance: 1, colour: red}
bonds:
  - v -> P
  - v -> K
  - v -> H.port
  - v -> Q
  - v -> D
# expect: 8:30: BGC212
# expect: 9:36: BGC213
# expect: 10:17: BGC213
# expect: 11:3: BGC211
# expect: 12:39: BGC101
