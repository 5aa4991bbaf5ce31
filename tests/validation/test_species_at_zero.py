"""Reaction networks whose species start at zero (bgc/passes/reduce.py, simplify_exp_log).

Each species is a C with the ideal-solution potential μ_i = R T log(k_i q_i) (k_i the
reciprocal of a reference amount), each reaction a 2-port R-field with the mass-action
law of models/thermochemistry/reaction.yaml, ξ̇ = κ (exp(A_F/(R T)) − exp(A_R/(R T))),
A_F and A_R the sums of the reactants' and products' potentials (1-junctions). With
the potentials substituted, ξ̇ = κ (Π_F k_i q_i − Π_R k_j q_j): a polynomial, 0 where a
species is 0, although μ = −∞ there. bgc must simulate such models as given, which needs
exp∘log simplified before code generation (log(0) stopped the run at t = 0).

Checks independent of bgc:
- mass (atoms, moieties) conservation: L q(t) = L q(0) for every conservation law L
  (the left null space of the stoichiometric matrix, computed here with numpy);
- the end state equals the mass-action equilibrium: every reaction at equilibrium
  means μ/(R T) = log(k q) lies in the span of the conservation laws, so
  q_i = exp((Lᵀλ)_i)/k_i, with λ fixed by the totals L q = L q(0); λ minimises the convex
  function Σ_i exp((Lᵀλ)_i)/k_i − λ·(L q(0)), solved here by Newton's method.
"""
from __future__ import annotations

import numpy as np
import pytest

from bgc.simulate import simulate

RG, T = 8.314462618, 300.0


def network_yaml(name, species, reactions, k, kappa):
    """A model with one C per species, one RF per reaction (reactants -> products)."""
    lines = ["bgc: 1", f"model: {name}", "parameters:",
             f"  Rg: {{value: {RG}, unit: J/(mol*K)}}", f"  T: {{value: {T}, unit: K}}"]
    lines += [f"  k_{s}: {{value: {k[s]!r}, unit: 1/mol}}" for s in species]
    lines += [f"  kappa_{i}: {{value: {kappa[i]!r}, unit: mol/s}}" for i in range(len(reactions))]
    lines.append("elements:")
    bonds = []
    for s in species:
        lines.append(f'  {s}: {{type: C, effort: "Rg*T*log(k_{s}*q)"}}')
        lines.append(f'  j_{s}: {{type: "0"}}')
        bonds.append(f"j_{s} -> {s}")
    for i, (left, right) in enumerate(reactions):
        rate = f"kappa_{i}*(exp(e_fwd/(Rg*T)) - exp(e_rev/(Rg*T)))"
        lines.append(f'  r{i}: {{type: RF, ports: [fwd, rev], flow: {{fwd: "{rate}", rev: "-{rate}"}}}}')
        for side, names, port in (("F", left, "fwd"), ("R", right, "rev")):
            ends = []
            for s, nu in names:
                if nu == 1:
                    ends.append(f"j_{s}")
                else:  # stoichiometric coefficient ν: e_out = ν μ on the reaction side
                    lines.append(f"  nu{i}{side}_{s}: {{type: TF, ratio: {1 / nu if side == 'F' else nu!r}}}")
                    if side == "F":
                        bonds.append(f"j_{s} -> nu{i}{side}_{s}.in")
                        ends.append(f"nu{i}{side}_{s}.out")
                    else:
                        bonds.append(f"nu{i}{side}_{s}.out -> j_{s}")
                        ends.append(f"nu{i}{side}_{s}.in")
            if len(ends) == 1:
                bonds.append(f"{ends[0]} -> r{i}.{port}" if side == "F" else f"r{i}.{port} -> {ends[0]}")
                continue
            lines.append(f'  s{i}{side}: {{type: "1"}}')
            if side == "F":
                bonds += [f"{e} -> s{i}F" for e in ends] + [f"s{i}F -> r{i}.fwd"]
            else:
                bonds += [f"r{i}.rev -> s{i}R"] + [f"s{i}R -> {e}" for e in ends]
    lines.append("bonds:")
    lines += [f"  - {b}" for b in bonds]
    return "\n".join(lines) + "\n"


def stoichiometry(species, reactions):
    N = np.zeros((len(species), len(reactions)))
    for r, (left, right) in enumerate(reactions):
        for s, nu in left:
            N[species.index(s), r] -= nu
        for s, nu in right:
            N[species.index(s), r] += nu
    return N


def conservation_laws(N):
    """Rows spanning the left null space of N (from the SVD)."""
    u, sv, _ = np.linalg.svd(N)
    rank = int(np.sum(sv > 1e-10 * sv[0]))
    return u[:, rank:].T


def equilibrium(N, k, q0):
    L = conservation_laws(N)
    totals = L @ q0
    lam = np.zeros(len(L))
    for _ in range(200):  # Newton on the convex dual; a few dozen iterations from λ = 0
        q = np.exp(L.T @ lam) / k
        g = L @ q - totals
        if np.max(np.abs(g)) < 1e-14 * np.max(np.abs(totals) + 1):
            break
        H = (L * q) @ L.T
        step = np.linalg.solve(H, g)
        t = 1.0
        f0 = np.sum(q) - lam @ totals
        while np.sum(np.exp(L.T @ (lam - t * step)) / k) - (lam - t * step) @ totals > f0 and t > 1e-10:
            t /= 2
        lam = lam - t * step
    return np.exp(L.T @ lam) / k, L


def run(tmp_path, name, species, reactions, k, kappa, q0, t_end):
    (tmp_path / f"{name}.yaml").write_text(network_yaml(name, species, reactions, k, kappa), encoding="utf-8")
    initial = ", ".join(f"{s}.q: {float(q0[i])!r}" for i, s in enumerate(species))
    (tmp_path / "run.yaml").write_text(f"""\
bgc: 1
scenario: {name}_run
model: {name}.yaml
initial: {{{initial}}}
time: {{end: {t_end}, points: 201}}
solver: {{method: Radau, rtol: 1.0e-10, atol: 1.0e-14}}
""", encoding="utf-8")  # the default record: states, efforts, flows, powers, energies, ...
    result, _ = simulate(tmp_path / "run.yaml", output=tmp_path / "o.h5")
    assert result.provenance["success"], result.provenance["message"]
    return np.array([result.signal(f"{s}.q").values for s in species])


def test_a_to_2b_from_pure_a(tmp_path):
    """A -> 2B, B = 0 at the start. Equilibrium k_A a = (k_B b)², a + b/2 = 1: the
    quadratic k_B² b² + (k_A/2) b − k_A = 0."""
    species, reactions = ["A", "B"], [([("A", 1)], [("B", 2)])]
    k, kappa = {"A": 2.0, "B": 1.5}, [0.5]
    q = run(tmp_path, "a_to_2b", species, reactions, k, kappa, [1.0, 0.0], 40.0)
    kA, kB = k["A"], k["B"]
    b = (-kA / 2 + np.sqrt(kA ** 2 / 4 + 4 * kB ** 2 * kA)) / (2 * kB ** 2)
    # atoms: a + b/2 = 1 all along; the solver's rtol 1e-10 bounds the drift
    np.testing.assert_allclose(q[0] + q[1] / 2, 1.0, rtol=0, atol=1e-9)
    # relaxation rate κ (k_A + 4 k_B² b) ≈ 4.5/s: after 40 s the distance e^(−180) is nil;
    # the tolerance is the solver's
    np.testing.assert_allclose(q[:, -1], [1 - b / 2, b], rtol=1e-8)
    a_eq = equilibrium(stoichiometry(species, reactions), np.array([kA, kB]), np.array([1.0, 0.0]))[0]
    np.testing.assert_allclose(a_eq, [1 - b / 2, b], rtol=1e-12)  # the general solver agrees


# dual-site phosphorylation of a substrate S by a kinase K with ATP, undone by a
# phosphatase F: 15 species, 11 reversible reactions; only K, F, S0 and ATP start non-zero
SPECIES = ["K", "F", "S0", "S1", "S2", "ATP", "ADP", "Pi", "KA", "KAS0", "KDS1", "KAS1", "KDS2", "FS1", "FS2"]
REACTIONS = [
    ([("K", 1), ("ATP", 1)], [("KA", 1)]),
    ([("KA", 1), ("S0", 1)], [("KAS0", 1)]),
    ([("KAS0", 1)], [("KDS1", 1)]),
    ([("KDS1", 1)], [("K", 1), ("ADP", 1), ("S1", 1)]),
    ([("KA", 1), ("S1", 1)], [("KAS1", 1)]),
    ([("KAS1", 1)], [("KDS2", 1)]),
    ([("KDS2", 1)], [("K", 1), ("ADP", 1), ("S2", 1)]),
    ([("F", 1), ("S2", 1)], [("FS2", 1)]),
    ([("FS2", 1)], [("F", 1), ("S1", 1), ("Pi", 1)]),
    ([("F", 1), ("S1", 1)], [("FS1", 1)]),
    ([("FS1", 1)], [("F", 1), ("S0", 1), ("Pi", 1)]),
]


def test_phosphorylation_network_with_11_of_15_species_at_zero(tmp_path):
    rng = np.random.default_rng(1115)
    k = {s: float(np.round(rng.uniform(0.5, 2.0), 3)) for s in SPECIES}
    kappa = [float(np.round(rng.uniform(0.5, 2.0), 3)) for _ in REACTIONS]
    q0 = np.array([{"K": 0.2, "F": 0.1, "S0": 1.0, "ATP": 2.0}.get(s, 0.0) for s in SPECIES])
    assert np.count_nonzero(q0 == 0) == 11
    q = run(tmp_path, "phospho", SPECIES, REACTIONS, k, kappa, q0, 3000.0)
    N = stoichiometry(SPECIES, REACTIONS)
    q_eq, L = equilibrium(N, np.array([k[s] for s in SPECIES]), q0)
    assert len(L) == 5  # kinase, phosphatase, substrate, adenosine, transferable phosphate
    # conservation along the whole run: the rates conserve every L exactly, so only rounding
    # and the solver's linear algebra drift (measured 1e-15); 1e-10 on O(1) amounts
    np.testing.assert_allclose(L @ q, (L @ q0)[:, None] * np.ones(q.shape[1]), rtol=0, atol=1e-10)
    # the amounts stay non-negative (to the absolute tolerance)
    assert np.min(q) > -1e-12
    # the end state is the equilibrium: the slowest mode (ATP hydrolysis around the kinase/
    # phosphatase cycle) decays with a time constant of about 30 s (distance 9e-5 at 300 s,
    # 4e-11 at 750 s, 2e-15 at 3000 s, measured); 1e-10 absolute on amounts of 0.01-1 mol
    np.testing.assert_allclose(q[:, -1], q_eq, rtol=0, atol=1e-10)
    assert np.all(q_eq > 1e-3)  # a non-trivial equilibrium: every species present
