# yaml-language-server: $schema=../../schemas/bgc-scenario.schema.json
# From reactants: 2 mol A (NO) and 1.5 mol B (O2) with a trace of C (NO2).
# C could start at exactly zero (the rates are polynomials in the mole numbers once
# bgc has simplified exp(μ/(R T)), docs/language.md), but μ_C = R T ln(n_C/n_Σ) and
# the reaction's dissipation A·ξ̇ are then infinite at t = 0 and the run would go
# without the energy audit; the trace keeps the audit. The element inventories
# n_A + n_C = 2.01 mol and 2 n_B − n_A = 1 mol are those of
# reaction_reverse.yaml, so both runs end at the same equilibrium
# (n ≈ 0.7954, 0.8977, 1.2146 mol).
bgc: 1
scenario: reaction_forward
model: reaction.yaml
description: 2A + B -> 2C from reactants to equilibrium, isothermal at 700 K and 1 bar.
initial: {species.A.q: 2.0, species.B.q: 1.5, species.C.q: 0.01}
time: {end: 120.0, dt: 0.1}
solver: {method: Radau, rtol: 1.0e-10, atol: 1.0e-13}
record: [states, efforts, flows, powers, energies, signals]
