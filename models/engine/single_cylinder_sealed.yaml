# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# Ports sealed, no fuel, no heat to the block: the crank turns at about 1500 rpm
# (157.08 rad/s on a 100 kg m² flywheel, so that the compression torque changes the
# speed by less than 0.1 %) for two revolutions from TDC. The gas follows the
# isentrope P V^γ = P_0 V_c^γ through both compression-expansions.
bgc: 1
scenario: single_cylinder_sealed
model: single_cylinder.yaml
description: Sealed, adiabatic cylinder motored for two revolutions from TDC.
parameters: {J_fly: 100.0, cyl.ports_open: 0.0, cyl.lam_gb: 0.0}
inputs: {alpha: 0, tau_load: 0}
initial: {flywheel.p: 15708.0}
time: {end: 0.08, dt: 1.0e-4}
solver: {method: Radau, rtol: 1.0e-10, atol: 1.0e-12}
record: [states, efforts, flows, powers, energies, signals, inputs]
