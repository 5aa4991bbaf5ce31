"""Compile-time scaling: a chain of N mass–spring–damper cells.

Prints, for N = 10, 100, 1000, the median wall time of each stage (check =
load + build + causality, equations = sorted causal equations, reduce = state
equations and Jacobian, codegen = Python module) and the growth ratio per 10×.
Usage: python bench/compile_scaling.py [--sizes 10 100 1000] [--repeat 3]
"""
from __future__ import annotations

import argparse
import statistics
import time

from bgc.api import load_model
from bgc.codegen.python_module import generate_module
from bgc.passes.causality import assign_causality
from bgc.passes.equations import derive_equations
from bgc.passes.reduce import reduce_equations


def chain_model(n: int, m: float = 1.0, k: float = 1000.0, c: float = 2.0) -> str:
    """The cell ladder: per cell a 0-junction, a 1-junction with C (k) and R (c), a 1-junction with I (m)."""
    lines = ["bgc: 1", f"model: chain_{n}", "parameters:", f"  m: {{value: {m!r}, unit: kg}}",
             f"  k: {{value: {k!r}, unit: N/m}}", f"  c: {{value: {c!r}, unit: N*s/m}}",
             "inputs:", "  force: {unit: N}", "elements:", "  ground: {type: Sf, flow: 0}",
             "  m0: {type: '1'}", "  push: {type: Se, effort: force}"]
    bonds = ["ground -> m0"]
    for i in range(1, n + 1):
        lines += [f"  n{i}: {{type: '0'}}", f"  r{i}: {{type: '1'}}", f"  k{i}: {{type: C, stiffness: k}}",
                  f"  c{i}: {{type: R, resistance: c}}", f"  m{i}: {{type: '1'}}", f"  mass{i}: {{type: I, mass: m}}"]
        bonds += [f"m{i - 1} -> n{i}", f"n{i} -> m{i}", f"n{i} -> r{i}", f"r{i} -> k{i}", f"r{i} -> c{i}",
                  f"m{i} -> mass{i}"]
    bonds.append(f"push -> m{n}")
    lines.append("bonds:")
    lines += [f"  - {b}" for b in bonds]
    return "\n".join(lines) + "\n"


def run_once(n: int) -> dict:
    text = chain_model(n)
    t = {}
    t0 = time.perf_counter()
    graph, _, diags = load_model(f"chain_{n}.yaml", text=text)
    causal, d = assign_causality(graph)
    t["check"] = time.perf_counter() - t0
    assert not [x for x in diags + d if x.is_error], diags + d
    t0 = time.perf_counter()
    eqs, _ = derive_equations(causal)
    t["equations"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    se, _ = reduce_equations(eqs)
    t["reduce"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    gm = generate_module(se)
    compile(gm.source, "chain", "exec")
    t["codegen"] = time.perf_counter() - t0
    t["states"] = len(eqs.states)
    return t


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[10, 100, 1000])
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    stages = ("check", "equations", "reduce", "codegen")
    print(f"{'N':>6} {'states':>7} " + " ".join(f"{s:>10}" for s in stages) + f" {'total':>10}   (median of {args.repeat}, s)")
    prev = None
    for n in args.sizes:
        runs = [run_once(n) for _ in range(args.repeat)]
        med = {s: statistics.median(r[s] for r in runs) for s in stages}
        total = sum(med.values())
        growth = f"  ×{total / prev:.1f} vs previous" if prev else ""
        print(f"{n:>6} {runs[0]['states']:>7} " + " ".join(f"{med[s]:>10.3f}" for s in stages) + f" {total:>10.3f}{growth}")
        prev = total


if __name__ == "__main__":
    main()
