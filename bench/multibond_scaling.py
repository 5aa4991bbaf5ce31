"""Cost of the multibond expansion (bgc/passes/multibond.py) against model size.

A model of N vector cells (a 3-vector 1-junction, a diagonal mass, a 3×3 matrix TF
with 6 nonzero entries, a 0-junction and a shared-law spring: 20 scalar elements and
24 scalar bonds per cell) is expanded for N = 100 and N = 400. CPU time
(time.process_time, the machine is shared), median of --repeat runs; the printed
ratio should be about 4 (linear growth).

Usage: python bench/multibond_scaling.py [--repeat 5]
"""
from __future__ import annotations

import argparse
import statistics
import time

from bgc.passes.multibond import expand_multibonds
from bgc.source import load_source


def model_text(n: int) -> str:
    elements, bonds = ["bgc: 1", "model: cells", "elements:"], ["bonds:"]
    for i in range(n):
        elements += [f"  v{i}: {{type: \"1\", dim: 3}}", f"  P{i}: {{type: I, dim: 3, mass: [1, 2, 3]}}",
                     f"  T{i}: {{type: TF, dim: 3, ratio: [[1, 2, 0], [0, 1, 3], [4, 0, 1]]}}",
                     f"  w{i}: {{type: \"0\", dim: 3}}", f"  K{i}: {{type: C, dim: 3, stiffness: 5}}"]
        bonds += [f"  - v{i} -> P{i}", f"  - v{i} -> T{i}.in", f"  - T{i}.out -> w{i}", f"  - w{i} -> K{i}"]
    return "\n".join(elements + bonds) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    cost = {}
    for n in (100, 400):
        doc, _ = load_source("cells.yaml", model_text(n))
        runs = []
        for _ in range(args.repeat):
            t0 = time.process_time()
            expand_multibonds(doc)
            runs.append(time.process_time() - t0)
        cost[n] = statistics.median(runs)
        print(f"N = {n:4d} cells: {cost[n] * 1e3:8.1f} ms CPU (median of {args.repeat})")
    print(f"ratio N=400 / N=100: {cost[400] / cost[100]:.2f} (4 = linear)")


if __name__ == "__main__":
    main()
