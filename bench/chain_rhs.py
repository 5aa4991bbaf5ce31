"""Generated right-hand side of a 100-cell chain against hand-written numpy `A @ x + b u`.

The cell ladder of compile_scaling.py (100 cells, 200 states, linear). The hand
side is the best numpy can do for a linear model: the constant matrix A (taken
from the generated Jacobian, so both sides are the same system) and the input
column b, dx/dt = A @ x + b·u(t). Measured in one run: per call (timeit, median of
5 batches) both wrapped as the simulator wraps them (fun(t, y) with y a numpy
array), and RK45 end to end (solve_ivp, same tolerances, CPU time, median of
--repeat interleaved runs). Targets: per call <= 1.5×, RK45 <= 1.3×.

The chain is linear in its states, so the generated rhs has the matrix form
A·x + g(t, u, p) (LINEAR = True in the module, A from its sparse Jacobian); the
scalar straight-line form of nonlinear models costs about 100 ns per assignment
(3.8× hand per call at 100 cells, 2.4× with RK45, measured before the matrix form).

Usage: python bench/chain_rhs.py [--cells 100] [--t-end 10] [--repeat 5]
"""
from __future__ import annotations

import argparse
import statistics
import sys
import time
import timeit
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

sys.path.insert(0, str(Path(__file__).resolve().parent))

from chain_module import ConstantInput, chain_module  # noqa: E402

from bgc.simulate import make_functions  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cells", type=int, default=100)
    ap.add_argument("--t-end", type=float, default=10.0)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    mod, p = chain_module(args.cells)
    n = len(mod.STATES)
    gen, _ = make_functions(mod, p, [ConstantInput(1.0)], audit=False, method="RK45")
    A = mod.jac(0.0, [0.0] * n, [0.0], p)
    b = np.asarray(mod.rhs(0.0, [0.0] * n, [1.0], p))   # linear: the input's column

    def hand(t, y):
        return A @ y + b * 1.0

    y = np.random.default_rng(1).uniform(-1, 1, n)
    assert np.allclose(gen(0.0, y), hand(0.0, y), rtol=1e-12, atol=1e-9)
    per = {k: statistics.median(timeit.repeat(lambda f=f: f(0.3, y), number=2000, repeat=5)) / 2000
           for k, f in (("generated", gen), ("hand", hand))}
    times = {"generated": [], "hand": []}
    for _ in range(args.repeat):
        for k, f in (("generated", gen), ("hand", hand)):
            t0 = time.process_time()
            sol = solve_ivp(f, (0.0, args.t_end), np.zeros(n), method="RK45", rtol=1e-6, atol=1e-9)
            times[k].append(time.process_time() - t0)
    med = {k: statistics.median(v) for k, v in times.items()}
    print(f"generated rhs in matrix form (LINEAR): {mod.LINEAR}")
    print(f"chain of {args.cells} cells ({n} states), RK45 0 … {args.t_end:g} s ({sol.nfev} rhs calls)")
    print(f"  per call: generated {1e6 * per['generated']:.1f} µs, hand A @ x {1e6 * per['hand']:.1f} µs, "
          f"ratio {per['generated'] / per['hand']:.2f} (target 1.5)")
    print(f"  RK45 end to end: generated {med['generated']:.3f} s, hand {med['hand']:.3f} s, "
          f"ratio {med['generated'] / med['hand']:.2f} (target 1.3)")


if __name__ == "__main__":
    main()
