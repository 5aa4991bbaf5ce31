# yaml-language-server: $schema=../../schemas/bgc-model.schema.json
# Test rig of the afterburner (models/lib/bop_afterburner.yaml): the exhaust species mass
# flows and their temperature are inputs; the port stays open (adiabatic).
bgc: 1
model: bop_afterburner_rig
description: Afterburner driven by anode and cathode exhaust flows.
inputs:
  mdot_H2:  {unit: kg/s, default: 0.0, description: hydrogen mass flow in}
  mdot_H2O: {unit: kg/s, default: 0.0, description: water-vapour mass flow in}
  mdot_O2:  {unit: kg/s, default: 0.0, description: oxygen mass flow in}
  mdot_N2:  {unit: kg/s, default: 0.0, description: nitrogen mass flow in}
  T_in:     {unit: K, default: 1073.0, description: exhaust temperature}
instances:
  ab: {model: ../lib/bop_afterburner.yaml, inputs: {mdot_H2: mdot_H2, mdot_H2O: mdot_H2O, mdot_O2: mdot_O2, mdot_N2: mdot_N2, T_in: T_in}}
