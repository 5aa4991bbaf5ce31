"""Stiff chain: Radau and BDF with the generated Jacobian as a sparse (CSC) matrix vs dense.

The cell ladder of compile_scaling.py with stiff springs and dampers (k = 1e6 N/m,
c = 50 N·s/m, m = 1 kg: eigenvalues from about 1 to 1e5 1/s spread over the chain),
pushed by a constant force from rest. Both sides use the same generated module and
the same wrapper, bgc.simulate.make_functions, once with sparse=False (the dense
n × n matrix, as before sparse Jacobians) and once with sparse=True (CSC matrix:
sparse LU). scipy.integrate.solve_ivp, same tolerances; CPU time (process_time),
median of --repeat interleaved runs; the largest difference between the two
solutions is printed beside the ratio. Target: dense / sparse >= 5 at 500 cells.

--threshold runs smaller chains to show where sparse starts to pay (this is how
bgc.simulate.SPARSE_MIN_STATES was chosen).

Usage: python bench/stiff_chain.py [--cells 500] [--t-end 0.05] [--repeat 3] [--threshold]
"""
from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

sys.path.insert(0, str(Path(__file__).resolve().parent))

from chain_module import ConstantInput, chain_module  # noqa: E402

from bgc.simulate import make_functions  # noqa: E402

TARGET = 5.0


def run(fun, jac, method, n, args):
    t0 = time.process_time()
    sol = solve_ivp(fun, (0.0, args.t_end), np.zeros(n), method=method, jac=jac, rtol=args.rtol, atol=args.atol)
    cpu = time.process_time() - t0
    if not sol.success:
        raise RuntimeError(f"{method}: {sol.message}")
    return cpu, sol


def compare(cells: int, args, methods=("Radau", "BDF")) -> dict:
    mod, p = chain_module(cells, m=1.0, k=1.0e6, c=50.0)
    n = len(mod.STATES)
    out = {}
    for method in methods:
        sides = {s: make_functions(mod, p, [ConstantInput(1.0)], audit=False, method=method, sparse=(s == "sparse"))
                 for s in ("dense", "sparse")}
        times = {s: [] for s in sides}
        sols = {}
        for _ in range(args.repeat):
            for s, (fun, jac) in sides.items():
                cpu, sols[s] = run(fun, jac, method, n, args)
                times[s].append(cpu)
        med = {s: statistics.median(v) for s, v in times.items()}
        diff = float(np.max(np.abs(sols["dense"].y[:, -1] - sols["sparse"].y[:, -1])))
        scale = float(np.max(np.abs(sols["dense"].y[:, -1])))
        out[method] = (med["dense"], med["sparse"], diff, scale, sols["sparse"].nfev, sols["sparse"].njev)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cells", type=int, default=500)
    ap.add_argument("--t-end", type=float, default=0.05)
    ap.add_argument("--rtol", type=float, default=1e-6)
    ap.add_argument("--atol", type=float, default=1e-9)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--threshold", action="store_true", help="also 5, 10, 20, 50, 100 cells")
    args = ap.parse_args()
    sizes = ([5, 10, 20, 50, 100] if args.threshold else []) + [args.cells]
    print(f"stiff chain (k = 1e6, c = 50, m = 1), t = 0 … {args.t_end:g} s, rtol {args.rtol:g}, atol {args.atol:g}; "
          f"CPU s, median of {args.repeat}")
    print(f"{'cells':>6} {'states':>7} {'method':>6} {'dense':>9} {'sparse':>9} {'ratio':>7}  max |Δy(end)| / max |y|")
    for cells in sizes:
        for method, (d, s, diff, scale, nfev, njev) in compare(cells, args).items():
            verdict = ("PASS" if d / s >= TARGET else "FAIL") if cells == args.cells else ""
            print(f"{cells:>6} {2 * cells:>7} {method:>6} {d:>9.3f} {s:>9.3f} {d / s:>7.2f}  "
                  f"{diff:.1e} / {scale:.1e}  (nfev {nfev}, njev {njev}) {verdict}")


if __name__ == "__main__":
    main()
