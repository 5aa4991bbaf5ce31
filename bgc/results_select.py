"""What a scenario records: expand `record:` groups to signal names, and compute
those signals from the integrated states on the output grid."""
from __future__ import annotations

import difflib

import numpy as np

from .audit_terms import modulation_energy, transfer_energy
from .errors import Diagnostic, error

GROUPS = ("states", "efforts", "flows", "bonds", "powers", "energies", "inputs", "sensors", "discrete", "signals",
          "all")


def _owner(n: str) -> str:
    return n.rpartition(".")[0]


def _element_vars(mod, which: str) -> list[str]:
    bonds, elements = set(mod.BOND_NAMES), mod.ELEMENT_KINDS
    return [n for n in mod.SIGNALS if n.endswith("." + which) and _owner(n) not in bonds
            and (_owner(n) in elements or _owner(_owner(n)) in elements)]


def _is_block_output(n: str, bonds: set, elements) -> bool:
    """A signal block's output: not a variable of an element or a bond (names may be
    hierarchical, front.slip, so dots alone do not tell)."""
    o = _owner(n)
    return not o or (o not in bonds and o not in elements and _owner(o) not in elements)


def available(mod) -> dict[str, list[str]]:
    bonds = set(mod.BOND_NAMES)
    groups = {
        "states": list(mod.STATES),
        "efforts": _element_vars(mod, "e"),
        "flows": _element_vars(mod, "f"),
        "bonds": [n for n in mod.SIGNALS if _owner(n) in bonds],
        "powers": [f"power.{s}" for s in mod.SOURCES] + [f"power.{r}" for r in mod.DISSIPATORS],
        "energies": [f"energy.{c}" for c in mod.ENERGIES],
        "inputs": list(mod.INPUTS),
        "sensors": [f"{s}.{v}" for s, v in mod.SENSORS.items()],
        "discrete": list(getattr(mod, "DISCRETE", ())),
    }
    # sets, not the module's tuples: one lookup per signal keeps this linear in model size
    groups["signals"] = [n for n in mod.SIGNALS if _is_block_output(n, bonds, mod.ELEMENT_KINDS)]
    if groups["energies"] or groups["powers"]:
        groups["energies"] += ["audit.stored", "audit.supplied", "audit.dissipated", "audit.residual"]
        if getattr(mod, "AUDIT_TRANSFERS", ()) or getattr(mod, "AUDIT_FED", ()):
            groups["energies"].insert(-1, "audit.to_pseudo")
        if getattr(mod, "AUDIT_MODULATED", ()):
            groups["energies"].insert(-1, "audit.modulation")
        if getattr(mod, "EVENTS", ()):
            groups["energies"].insert(-1, "audit.reset")
    return groups


def expand_record(record, mod, doc=None) -> tuple[list[str], list[Diagnostic]]:
    groups = available(mod)
    every = [n for g in groups.values() for n in g]
    known = set(every) | set(mod.SIGNALS)
    out, diags = [], []
    for i, item in enumerate(record):
        if item == "all":
            out += every
        elif item in groups:
            out += groups[item]
        elif item in known:
            out.append(item)
        else:
            close = difflib.get_close_matches(item, sorted(known) + list(GROUPS), n=1)
            diags.append(error("BGC601", f"record: unknown signal or group '{item}'",
                               doc.span(("record", i)) if doc else None,
                               suggestion=f"did you mean '{close[0]}'?" if close else None,
                               notes=(f"groups: {', '.join(GROUPS)}",)))
    return list(dict.fromkeys(out)), diags


def build_signals(prep, outcome, audit: bool, hybrid=None):
    from .results import Signal
    mod = prep.module
    n = len(mod.STATES)
    T = outcome.t
    X = outcome.y[:n]
    U = np.array([s.value(T) for s in prep.inputs]) if prep.inputs else np.zeros((0, len(T)))
    d0 = getattr(mod, "DISCRETE_INITIAL", ())
    D = hybrid.discrete_on(T) if hybrid is not None else np.array(
        [np.full(len(T), v) for v in d0]).reshape(len(d0), len(T))
    U = np.vstack([U.reshape(len(prep.inputs), len(T)), D]) if len(D) else U
    p = prep.params
    values = mod.signals(T, X, U, p) if len(T) else {k: np.zeros(0) for k in mod.SIGNALS}
    energies = mod.energies(T, X, U, p) if len(T) else {k: np.zeros(0) for k in mod.ENERGIES}
    transfers, modulated = getattr(mod, "AUDIT_TRANSFERS", ()), getattr(mod, "AUDIT_MODULATED", ())
    transfers_any = transfers or getattr(mod, "AUDIT_FED", ())
    powers = mod.powers(T, X, U, p) if len(T) and (any(n.startswith("power.") for n in prep.record) or (
        audit and transfers_any)) else {
        k: np.zeros(0) for k in (*mod.SOURCES, *mod.DISSIPATORS)}
    in_units = dict(zip(mod.INPUTS, mod.INPUT_UNITS))
    units = getattr(mod, "UNITS", {})
    from .descriptions import ModelDescriptions, model_descriptions
    model_path = getattr(prep, "model_path", None)
    descs = model_descriptions(model_path) if model_path is not None else ModelDescriptions()
    out = []
    balance = None
    for name in prep.record:
        head, _, var = name.partition(".")
        if name in mod.STATES:
            i = mod.STATES.index(name)
            out.append(Signal(name, X[i].copy(), units.get(name, ""), mod.STATE_DESCRIPTIONS[i], "state"))
        elif name in getattr(mod, "DISCRETE", ()):
            i = len(mod.INPUTS) + mod.DISCRETE.index(name)
            out.append(Signal(name, U[i].copy(), mod.DISCRETE_UNITS[mod.DISCRETE.index(name)],
                              descs.discrete.get(name) or "discrete variable (changed by controllers and events)",
                              "discrete"))
        elif name in mod.INPUTS:
            out.append(Signal(name, U[mod.INPUTS.index(name)].copy(), in_units.get(name, ""),
                              descs.inputs.get(name) or "input", "input"))
        elif head == "power":
            v = np.asarray(powers[var], dtype=float)
            if var in mod.SOURCES:
                out.append(Signal(name, v, "W", f"power supplied by {mod.ELEMENT_KINDS[var]} '{var}'", "power"))
            else:
                out.append(Signal(name, v, "W", f"power lost in {mod.ELEMENT_KINDS[var]} '{var}'", "power"))
        elif head == "energy":
            out.append(Signal(name, energies[var], "J", f"energy stored in {mod.ELEMENT_KINDS[var]} '{var}'", "energy"))
        elif head == "audit":
            continue  # below
        elif name in values:
            desc, kind = describe_signal(name, mod, descs)
            out.append(Signal(name, np.asarray(values[name], float).copy(), units.get(name, ""), desc, kind))
    fired = list(getattr(hybrid, "fired", ())) if hybrid is not None else []
    jumps = reset_energies(prep, fired) if audit else np.full(len(fired), np.nan)
    events = {"time": [e.t for e in fired], "name": [e.name for e in fired],
              "energy_jump": [float(j) for j in jumps]} if getattr(mod, "EVENTS", ()) else None
    if audit and len(T):
        stored = sum(energies.values()) if energies else np.zeros_like(T)
        supplied, dissipated = outcome.y[n], outcome.y[n + 1]
        # a reset at te changes the stored energy between the grid point at te (which holds the
        # state just before the reset) and the next one: count it from the first point after te
        reset = np.zeros_like(T)
        for e, j in zip(fired, jumps):
            reset[T > e.t] += j
        # the quadrature's "dissipated" integral holds the power into pseudo parts too: split it
        # (the split on the output grid, the sum exact to the solver's tolerance)
        fed = getattr(mod, "AUDIT_FED", ())
        to_pseudo = transfer_energy(T, powers, transfers, fed)
        bridged = transfer_energy(T, powers, transfers)
        dissipated = dissipated - bridged
        supplied = supplied - (bridged - to_pseudo)  # the fed sources' energy comes from pseudo parts
        modulation = modulation_energy(mod, T, X, U, p, modulated)
        residual = (stored - stored[0]) - (supplied - dissipated - to_pseudo) - reset - modulation
        for name, v, desc in (("audit.stored", stored, "total stored energy of the true part"),
                              ("audit.supplied", supplied, "energy supplied by the sources of the true part since start (not "
                               "those that pseudo variables drive: counted in audit.to_pseudo)"),
                              ("audit.dissipated", dissipated,
                               "energy dissipated by the R elements of the true part since start"),
                              ("audit.to_pseudo", to_pseudo,
                               "energy that left the true part into pseudo parts since start (negative: "
                               "delivered by them)"),
                              ("audit.modulation", modulation,
                               "stored energy gained by modulated storages through their moduli since start "
                               "(supplied by no port: such a storage does not conserve energy)"),
                              ("audit.reset", reset, "stored energy changed by event resets since start"),
                              ("audit.residual", residual,
                               "energy balance residual: ΔE_stored − (W_supplied − W_dissipated − W_to_pseudo) "
                               "− ΔE_resets − ΔE_modulation")):
            if name in prep.record:
                out.append(Signal(name, np.asarray(v, float).copy(), "J", desc, "audit"))
        # scale: the energy that moved, so that a conservative exchange between storages counts
        moved = sum(float(np.max(np.abs(e - e[0]))) for e in energies.values()) if energies else 0.0
        scale = max(abs(supplied[-1]), abs(dissipated[-1]), abs(stored[-1] - stored[0]), moved,
                    float(np.sum(np.abs(jumps))) if len(jumps) else 0.0, abs(to_pseudo[-1]), abs(modulation[-1]),
                    1e-300)
        balance = {"stored_change": float(stored[-1] - stored[0]), "supplied": float(supplied[-1]),
                   "dissipated": float(dissipated[-1]), "reset": float(reset[-1]), "residual": float(residual[-1]),
                   "relative_residual": float(abs(residual[-1]) / scale)}
        if transfers_any or getattr(mod, "AUDIT_PSEUDO", ()):
            balance["to_pseudo"] = float(to_pseudo[-1])
        if modulated:
            balance["modulation"] = float(modulation[-1])
    return out, balance, events


def describe_signal(name: str, mod, descs) -> tuple[str, str]:
    """(description, bgc_kind) of a computed signal: a bond's, a sensor's or an element's
    variable, or a signal block's output. Names may be hierarchical (`front.slip`,
    `front.tyre.v.f`, `car.b1.e`): the owner is looked up by its whole name, never by the
    first dot-separated part alone."""
    from .descriptions import describe_element_variable
    owner, _, var = name.rpartition(".")
    what = {"e": "effort", "f": "flow"}.get(var)
    if what and owner in mod.BOND_NAMES:
        return f"{what} of bond '{owner}'", what
    if what and owner in mod.SENSORS:
        return f"{what} measured by sensor '{owner}'", "sensor"
    found = describe_element_variable(name, mod.ELEMENT_KINDS, descs)
    if found is not None:
        return found  # kind effort, flow, or momentum/displacement of an eliminated storage
    return descs.signals.get(name) or "output of signal block", "signal"


def reset_energies(prep, fired) -> np.ndarray:
    """Stored energy after minus before each event's reset (from the module's `energies`):
    the energy a reset adds to (> 0) or removes from (< 0) the storages."""
    mod = prep.module
    if not fired or not mod.ENERGIES:
        return np.zeros(len(fired))
    T = np.array([e.t for e in fired] * 2)
    X = np.column_stack([e.x_before for e in fired] + [e.x_after for e in fired])
    U = np.array([s.value(T) for s in prep.inputs]).reshape(-1, len(T))
    D = np.array([e.d_before for e in fired] + [e.d_after for e in fired], dtype=float).reshape(len(T), -1).T
    if D.size:
        U = np.vstack([U, D])
    stored = sum(np.asarray(v, float) * np.ones(len(T)) for v in mod.energies(T, X, U, prep.params).values())
    return stored[len(fired):] - stored[:len(fired)]
