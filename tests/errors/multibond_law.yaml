# Vector laws of the wrong shape: a list of 2 for a 3-vector, a matrix law of a kind
# that has none (a full compliance matrix), and a vector of an element kind without one.
bgc: 1
model: multibond_law
elements:
  v: {type: "1", dim: 3}
  P: {type: I, dim: 3, mass: [1, 2]}
  K: {type: C, dim: 3, compliance: [[1, 2, 0], [2, 1, 0], [0, 0, 1]]}
  H: {type: RS, dim: 3, resistance: 1}
bonds:
  - v -> P
  - v -> K
  - v -> H.port
# expect: 7:30: BGC212
# expect: 8:36: BGC213
# expect: 9:17: BGC213
