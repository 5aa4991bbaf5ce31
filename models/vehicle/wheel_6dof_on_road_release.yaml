# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# The wheel rolls at 20 m/s (spin 20/r_w) with a side velocity of 1 m/s (slip angle
# -2.9 degrees), the tyre at its static deflection under the hub load and the wheel mass:
# the side force stops the side motion within a few tenths of a second.
bgc: 1
scenario: wheel_6dof_on_road_release
model: wheel_6dof_on_road.yaml
description: A rolling wheel released with a side velocity on the road.
initial:
  wheel.M.x.p: "wheel.m_w*20"
  wheel.M.y.p: "wheel.m_w*1"
  wheel.spin.p: "wheel.J_w*20/wheel.r_w"
  wheel.tyre_k.q: "-(F_load + wheel.m_w*9.81)/wheel.k_t"
time: {end: 1.0, dt: 0.001}
solver: {method: Radau, rtol: 1.0e-8, atol: 1.0e-10}
record: [states, signals, powers, energies]
