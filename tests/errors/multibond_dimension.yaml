# A 3-vector junction bonded to a scalar spring and to a 2-vector transformer, and a
# component that does not exist: every problem at once, each naming both dimensions.
bgc: 1
model: multibond_dimension
elements:
  v: {type: "1", dim: 3}
  P: {type: I, dim: 3, mass: 1}
  S: {type: C, stiffness: 1}
  T: {type: TF, dim: 2, ratio: 2}
  w: {type: "0", dim: 2}
  K: {type: C, dim: 2, stiffness: 1}
bonds:
  - v -> P
  - v -> S
  - v -> T.in
  - T.out -> w
  - w -> K
  - v.w -> K.x
# expect: 14:5: BGC212
# expect: 15:5: BGC212
# expect: 18:5: BGC204
