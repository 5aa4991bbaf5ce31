"""Compile-time scaling: a chain of N mass–spring–damper cells (the cell ladder).

Prints, for each N, the median CPU time of each stage (check = load + build +
causality, equations = sorted causal equations, reduce = state equations and
Jacobian, codegen = Python module text and its byte-compilation), the total, the
peak memory of the whole run so far (ru_maxrss), the growth exponent of the total
between consecutive sizes (log t2/t1 / log N2/N1; 1.0 is linear), and, with
--simulate, a short simulation of the compiled module (Radau with the sparse
Jacobian, t = 0 … --t-end) to show that the module runs at that size.
CPU time (process_time), not wall time: the machine may be shared. The GC thresholds
are those the `bgc` command sets (bgc.cli.tune_gc; --default-gc for Python's own).
Targets: 10 000 cells under 30 s CPU and 1.5 GiB; exponent <= 1.1 from 1 000 to 10 000.

Usage: python bench/compile_scaling.py [--sizes 10 100 1000 3000 10000] [--repeat 1] [--simulate]
"""
from __future__ import annotations

import argparse
import math
import resource
import statistics
import sys
import tempfile
import time
from pathlib import Path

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


def run_once(n: int) -> tuple[dict, str]:
    text = chain_model(n)
    t = {}
    t0 = time.process_time()
    graph, _, diags = load_model(f"chain_{n}.yaml", text=text)
    causal, d = assign_causality(graph)
    t["check"] = time.process_time() - t0
    assert not [x for x in diags + d if x.is_error], diags + d
    t0 = time.process_time()
    eqs, _ = derive_equations(causal)
    t["equations"] = time.process_time() - t0
    t0 = time.process_time()
    se, _ = reduce_equations(eqs)
    t["reduce"] = time.process_time() - t0
    t0 = time.process_time()
    gm = generate_module(se)
    compile(gm.source, "chain", "exec")
    t["codegen"] = time.process_time() - t0
    t["states"] = len(eqs.states)
    return t, gm.source


def simulate(source: str, n: int, t_end: float) -> str:
    """Import the module and integrate it as `bgc simulate` would (make_functions, Radau)."""
    import numpy as np
    from scipy.integrate import solve_ivp
    from bgc.codegen.cache import import_source
    from bgc.simulate import make_functions

    class Force:
        scalar = staticmethod(lambda t: 1.0)

    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / f"chain_{n}.py"
        path.write_text(source)
        mod = import_source(path, f"chain_{n}")
    fun, jac = make_functions(mod, mod.PARAMETER_DEFAULTS, [Force()], audit=True, method="Radau")
    y0 = np.zeros(len(mod.STATES) + 2)
    t0 = time.process_time()
    sol = solve_ivp(fun, (0.0, t_end), y0, method="Radau", jac=jac, rtol=1e-6, atol=1e-9)
    cpu = time.process_time() - t0
    return (f"simulated 0 … {t_end:g} s: {sol.message} ({cpu:.2f} s CPU, {sol.nfev} rhs, {sol.njev} jac, "
            f"{type(jac(0.0, y0)).__name__})")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[10, 100, 1000, 3000, 10000])
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--simulate", action="store_true", help="also integrate each module briefly")
    ap.add_argument("--t-end", type=float, default=0.01)
    ap.add_argument("--default-gc", action="store_true", help="keep Python's default GC thresholds")
    args = ap.parse_args()
    sys.setrecursionlimit(max(sys.getrecursionlimit(), 10_000))
    if not args.default_gc:
        from bgc.cli import tune_gc
        tune_gc()   # as the `bgc` command does
    stages = ("check", "equations", "reduce", "codegen")
    print(f"{'N':>6} {'states':>7} " + " ".join(f"{s:>10}" for s in stages)
          + f" {'total':>10} {'peak MiB':>9} {'exponent':>9}   (CPU s, median of {args.repeat})")
    prev = None
    for n in args.sizes:
        runs = [run_once(n) for _ in range(args.repeat)]
        med = {s: statistics.median(r[0][s] for r in runs) for s in stages}
        total = sum(med.values())
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
        expo = f"{math.log(total / prev[1]) / math.log(n / prev[0]):>9.2f}" if prev else f"{'':>9}"
        print(f"{n:>6} {runs[0][0]['states']:>7} " + " ".join(f"{med[s]:>10.3f}" for s in stages)
              + f" {total:>10.3f} {peak:>9.0f} {expo}", flush=True)
        if args.simulate:
            print(f"{'':>15}{simulate(runs[0][1], n, args.t_end)}", flush=True)
        prev = (n, total)


if __name__ == "__main__":
    main()
