"""Energy-audit terms beyond storage, supply and dissipation, computed on the output grid:
the power that leaves the true bond graph into pseudo parts (through an element with both
true and pseudo ports, e.g. the gas C-field's volume port) and the energy a modulated storage
gains or loses when its modulus changes (½ k̇ q² for a C), which no port supplies."""
from __future__ import annotations

import numpy as np


def cumulative_trapezoid(T: np.ndarray, v: np.ndarray) -> np.ndarray:
    """∫ v dt from T[0] to each grid point (trapezoid rule), the same length as T."""
    out = np.zeros(len(T))
    if len(T) > 1:
        out[1:] = np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(T))
    return out


def transfer_energy(T, powers: dict, bridges, fed=()) -> np.ndarray:
    """Energy that left the true part into pseudo parts since the start (negative: the pseudo
    part delivered it, as the gas does when it drives the piston): the power into the bridges'
    true ports minus the power of the true part's sources that pseudo variables drive."""
    if not (bridges or fed) or not len(T):
        return np.zeros(len(T))
    total = sum(np.asarray(powers[n], float) for n in bridges) - sum(np.asarray(powers[n], float) for n in fed)
    return cumulative_trapezoid(T, total * np.ones(len(T)))


def modulation_energy(mod, T, X, U, p, names) -> np.ndarray:
    """Stored energy gained by the modulated storages `names` through their moduli since the
    start. Over each grid interval, the change of a storage's energy with its modulus (time,
    inputs, other elements' states) at its own fixed state, averaged over the interval's two
    end states: ½[(E(q_k, μ_k+1) − E(q_k, μ_k)) + (E(q_k+1, μ_k+1) − E(q_k+1, μ_k))]; exact when
    the state or the modulus is constant over the interval, second order otherwise. The change
    of its own state at a fixed modulus is port power, so the two do not overlap."""
    m = len(T)
    out = np.zeros(m)
    if not names or m < 2:
        return out
    lo, hi = slice(0, m - 1), slice(1, m)
    for name in names:
        own = np.array([s.startswith(name + ".") for s in mod.STATES])
        # the four (own state, modulus) pairs of every interval in one call:
        # (k, k), (k, k+1), (k+1, k), (k+1, k+1)
        def at(q, mu):
            x = np.where(own[:, None], X[:, q], X[:, mu])
            return T[mu], x, U[:, mu]
        parts = [at(q, mu) for q, mu in ((lo, lo), (lo, hi), (hi, lo), (hi, hi))]
        TT = np.concatenate([t for t, _, _ in parts])
        XX = np.concatenate([x for _, x, _ in parts], axis=1)
        UU = np.concatenate([u for _, _, u in parts], axis=1)
        E = np.asarray(mod.energies(TT, XX, UU, p)[name], float) * np.ones(len(TT))
        n = m - 1
        e_kk, e_k_next, e_next_k, e_next_next = E[:n], E[n:2 * n], E[2 * n:3 * n], E[3 * n:]
        out[1:] += np.cumsum(0.5 * ((e_k_next - e_kk) + (e_next_next - e_next_k)))
    return out


def audit_provenance(mod) -> dict[str, str]:
    """What the audit's extra terms are made of, for the results' provenance (names, comma-separated)."""
    out = {}
    if getattr(mod, "AUDIT_TRANSFERS", ()):
        out["audit_to_pseudo"] = ", ".join(mod.AUDIT_TRANSFERS)
    if getattr(mod, "AUDIT_FED", ()):
        out["audit_from_pseudo"] = ", ".join(mod.AUDIT_FED)
    if getattr(mod, "AUDIT_PSEUDO", ()):
        out["audit_pseudo_elements"] = ", ".join(mod.AUDIT_PSEUDO)
    if getattr(mod, "AUDIT_MODULATED", ()):
        out["audit_modulated"] = ", ".join(mod.AUDIT_MODULATED)
    return out
