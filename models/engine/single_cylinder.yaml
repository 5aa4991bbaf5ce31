# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Single-cylinder two-stroke engine (chapter §1.7-1.8, Fig. 6.15): the library
# cylinder models/lib/engine_cylinder.yaml (slider-crank, piston, ring friction,
# gas C-field, ports, fuel and combustion; its header gives the physics, sign
# conventions, sources and the chapter's typos) on a crankshaft with a flywheel,
# bearing friction and a load torque, and the metallic body (Eq. 6.37).
#
#   1_crank{I:flywheel, R:bearing, Se:load} -> cyl.crank
#   cyl.heat -> 0_block{C:block, MSf:cooling}
#
# Block. A true thermal capacity (effort T_b, flow Ṡ): with the constant heat
# capacity C_b = m_b C_pb, dS = C_b dT/T gives T_b = T_0 exp(S/C_b), S = 0 at
# T_b = T_0 as at the start of Eq. 6.37, and the stored ∫T dS = C_b (T_b − T_0). The
# cooling to the air λ_ba (T_b − T_0) (Eq. 6.37) leaves as the entropy flow
# λ_ba (T_b − T_0)/T_b (MSf `cooling`, drawn into the junction with a negative flow).
#
# Sign conventions: crank angle flywheel.q from cylinder TDC (theta of the
# cylinder, zero at t = 0); power into the cylinder at its crank port is positive
# when the crank compresses the gas; the load torque absorbs tau_load·ω.
#
# Plots (after `python -m bgc simulate models/engine/single_cylinder_firing.yaml`):
#   python -m bgc plot outputs/single_cylinder_firing.h5 cyl.P_bar --x cyl.V_cm3 --from 0.25   (P-V loop)
#   python -m bgc plot outputs/single_cylinder_firing.h5 flywheel.f cyl.P_gas cyl.T_b
bgc: 1
model: single_cylinder
description: >
  Single-cylinder two-stroke engine (§1.7-1.8, Eq. 6.14-6.39, Fig. 6.15): the library
  cylinder on a crankshaft with flywheel, bearing friction and load, heating an
  engine block cooled to the air.
parameters:
  J_fly:  {value: 0.3, unit: kg*m^2, description: "flywheel and crankshaft moment of inertia",
           source: "estimate: passenger-car flywheel with crankshaft; chosen for this example"}
  b_fly:  {value: 0.02, unit: N*m*s/rad, description: "viscous friction of the crankshaft bearings",
           source: "estimate, chosen for this example (about 3 N m at 1500 rpm)"}
  C_b:    {value: 4600.0, unit: J/K, description: "heat capacity m_b C_pb of the metal around the cylinder (Eq. 6.37)",
           source: "10 kg of cast iron, c_p ≈ 0.46 kJ/(kg K) (Çengel & Boles, Table A-3); chosen for this example", latex: "m_{b} C_{p,b}"}
  lam_ba: {value: 20.0, unit: W/K, description: "block-to-air heat transfer coefficient λ_ba (Eq. 6.37)",
           source: "estimate: about 1 kW of cooling at 50 K above ambient; chosen for this example", latex: "\\lambda_{ba}"}
  T_0:    {value: 288.15, unit: K, description: "ambient temperature (the block starts at T_0, Eq. 6.37)",
           source: "ISO 2533 standard atmosphere, sea level", latex: "T_{0}"}
inputs:
  alpha:    {unit: "1", default: 0, description: "fuel-air ratio α (set by the throttle)"}
  tau_load: {unit: N*m, default: 0, description: "load torque on the crankshaft (τ_c of Eq. 6.25)"}
instances:
  cyl: {model: ../lib/engine_cylinder.yaml, inputs: {theta: flywheel.q, alpha: alpha}}
elements:
  j_crank:  {type: "1", description: "crankshaft angular speed ω"}
  flywheel: {type: I, inertia: J_fly, description: "flywheel (state: angular momentum; flywheel.q = crank angle)"}
  bearing:  {type: R, resistance: b_fly, description: "crankshaft bearing friction"}
  load:     {type: Se, effort: tau_load, description: "load torque (absorbs tau_load·ω)"}
  j_block:  {type: "0", description: "block temperature T_b (0_Tb of Fig. 6.13)"}
  block:    {type: C, effort: "T_0*exp(q/C_b)", description: "thermal capacity of the block: T_b = T_0 exp(S/C_b)"}
  cooling:  {type: MSf, flow: "-lam_ba*(block.e - T_0)/block.e", description: "cooling to the air, Ṡ = −λ_ba (T_b − T_0)/T_b"}
bonds:
  - j_crank -> flywheel
  - j_crank -> bearing
  - j_crank -> load
  - j_crank -> cyl.crank
  - cyl.heat -> j_block
  - j_block -> block
  - cooling -> j_block
