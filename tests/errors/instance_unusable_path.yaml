# Instance paths the system cannot use are located errors, not crashes.
bgc: 1
model: instance_unusable_path
instances:
  long: {model: xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx.yaml}
  empty: {model: ""}
  here: {model: "."}
  folder: {model: ../../models}
  device: {model: /dev/zero}
  nul: {model: "lib\0.yaml"}
elements:
  mass: {type: I, mass: 1}
  src: {type: Se, effort: 1}
bonds:
  - src -> mass
# expect: 5:17: BGC701
# expect: 6:18: BGC701
# expect: 7:17: BGC701
# expect: 8:19: BGC701
# expect: 9:19: BGC701
# expect: 10:16: BGC701
