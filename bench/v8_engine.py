"""Cost of the V8 start-up model (models/engine/v8_engine.yaml, scenario v8_start).

Prints
  - model size: elements, bonds, states, events of the elaborated model, and the
    number of compact assignments and Jacobian entries of the reduced equations;
  - compile time: load + causality + equations + reduction, and code generation,
    median of --repeat-compile runs (CPU time of this process, so that other load on
    the machine does not count);
  - simulation: the scenario with its own solver (Radau with the generated
    Jacobian) over --t-end seconds of engine time, median of --repeat runs: CPU
    seconds, simulated seconds per CPU second, CPU seconds per simulated second,
    right-hand-side and Jacobian evaluations, LU decompositions, steps, events;
  - with --profile, where the CPU time of one run goes (generated rhs, generated
    Jacobian, energy-audit powers, event guards, the rest of scipy's Radau).

Target: one second of engine time in well under a minute (CPU).
This is a benchmark, not a test: it prints PASS or FAIL and always exits with status 0.

Usage: python bench/v8_engine.py [--t-end 1.0] [--repeat 1] [--repeat-compile 1] [--profile]
"""
from __future__ import annotations

import argparse
import cProfile
import pstats
import statistics
import time

import sympy as sp
from pathlib import Path

from bgc.api import load_model
from bgc.codegen.python_module import generate_module
from bgc.passes.causality import assign_causality
from bgc.passes.equations import derive_equations
from bgc.passes.reduce import reduce_equations
from bgc.simulate import prepare, run_prepared

ROOT = Path(__file__).resolve().parents[1]
MODEL = ROOT / "models" / "engine" / "v8_engine.yaml"
SCENARIO = ROOT / "models" / "engine" / "v8_start.yaml"
TARGET_CPU_PER_SIM_SECOND = 60.0


def compile_once() -> dict:
    t = {}
    c0 = time.process_time()
    graph, _, diags = load_model(MODEL)
    causal, d = assign_causality(graph)
    eqs, _ = derive_equations(causal)
    se, _ = reduce_equations(eqs)
    t["front end"] = time.process_time() - c0
    c0 = time.process_time()
    gm = generate_module(se)
    compile(gm.source, str(MODEL), "exec")
    t["codegen"] = time.process_time() - c0
    t["size"] = {"elements": len(graph.elements) if hasattr(graph, "elements") else "?",
                 "bonds": len(graph.bonds) if hasattr(graph, "bonds") else "?",
                 "states": len(eqs.states),
                 "compact assignments": len(se.compact),
                 "jacobian entries": len(se.jacobian),
                 "jacobian operations": sum(sp.count_ops(e) for _, _, e in se.jacobian),
                 "source lines": gm.source.count("\n"), "source bytes": len(gm.source)}
    return t


def simulate_once(t_end: float, profile: bool):
    prep = prepare(SCENARIO, t_end=t_end)
    pr = cProfile.Profile() if profile else None
    c0 = time.process_time()
    if pr:
        pr.enable()
    res, out = run_prepared(prep)
    if pr:
        pr.disable()
    cpu = time.process_time() - c0
    events = int(res.provenance.get("events_fired", -1)) if hasattr(res, "provenance") else -1
    return cpu, out, events, pr, len(prep.module.EVENTS) if hasattr(prep.module, "EVENTS") else "?"


def where_time_goes(pr) -> None:
    """Cumulative time of the generated functions (with the math they call) against the whole run."""
    st = pstats.Stats(pr)
    names = {"rhs": "generated rhs", "jac": "generated Jacobian", "audit_powers": "audit powers",
             "event_guards": "event guards"}
    groups = dict.fromkeys(names.values(), 0.0)
    total = 0.0
    for (file, _, name), (_, _, tt, ct, _) in st.stats.items():
        total += tt
        if "bgc" in file and name in names and "simulate.py" not in file:
            groups[names[name]] += ct
    rest = total - sum(groups.values())
    print("  where the time goes (profiled run; profiling inflates the times, the shares are what counts):")
    for k, v in list(groups.items()) + [("everything else (scipy Radau, LU, dense output, bgc loop)", rest)]:
        print(f"    {k:<58} {v:7.2f} s  {100 * v / total:5.1f} %")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--t-end", type=float, default=1.0)
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--repeat-compile", type=int, default=1)
    ap.add_argument("--profile", action="store_true")
    args = ap.parse_args()

    comp = [compile_once() for _ in range(args.repeat_compile)]
    size = comp[0]["size"]
    print("model size: " + ", ".join(f"{k} {v}" for k, v in size.items()))
    fe = statistics.median(c["front end"] for c in comp)
    cg = statistics.median(c["codegen"] for c in comp)
    print(f"compile (CPU, median of {args.repeat_compile}): front end {fe:.2f} s, codegen {cg:.2f} s, "
          f"total {fe + cg:.2f} s")

    prepare(SCENARIO, t_end=1e-3)  # the generated module is cached before timing
    runs = [simulate_once(args.t_end, False) for _ in range(args.repeat)]
    cpu = statistics.median(r[0] for r in runs)
    out = runs[0][1]
    print(f"simulate {args.t_end:g} s of engine time (Radau, generated Jacobian; CPU, median of {args.repeat}): "
          f"{cpu:.2f} s -> {args.t_end / cpu:.4f} simulated s per CPU s, {cpu / args.t_end:.1f} CPU s per "
          f"simulated s; status {out.status}")
    print(f"  rhs evaluations {out.nfev}, Jacobians {out.njev}, LU decompositions {out.nlu}, steps {out.steps}")
    if args.profile:
        _, _, _, pr, _ = simulate_once(args.t_end, True)
        where_time_goes(pr)
    ok = cpu / args.t_end < TARGET_CPU_PER_SIM_SECOND
    print(f"{'PASS' if ok else 'FAIL'}: {cpu / args.t_end:.1f} CPU s per simulated second "
          f"(target < {TARGET_CPU_PER_SIM_SECOND:.0f})")


if __name__ == "__main__":
    main()
