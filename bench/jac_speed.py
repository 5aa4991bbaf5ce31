"""Per-call cost of the generated Jacobian against the right-hand side, on the bicycle model.

models/braking/bicycle_abs.yaml (10 states, sin/cos of the tyre and steering
geometry). Measured per call (timeit, median of 5 batches, same state):

  rhs                 the generated right-hand side
  jac_values          ∂rhs/∂x in forward mode over the sorted assignments (CSC values)
  jac (dense)         the same values scattered into an n × n array
  substituted jac     the previous construction, rebuilt here for the comparison: every
                      entry ∂f_i/∂x_j of the fully substituted f, one dense line per entry
                      (no shared subexpressions)

Prints each per-call time, the ratios jac / rhs (target <= 10) and substituted /
forward, the largest difference between the two Jacobians, and the source size of
each. Usage: python bench/jac_speed.py [--model models/braking/bicycle_abs.yaml]
"""
from __future__ import annotations

import argparse
import statistics
import tempfile
import timeit
from pathlib import Path

import numpy as np

from bgc.api import compile_model
from bgc.codegen.cache import import_source
from bgc.codegen.printer import scalar_code
from bgc.codegen.python_module import generate_module
from bgc.naming import py_name
from bgc.passes.reduce import fast_diff

ROOT = Path(__file__).resolve().parents[1]
TARGET = 10.0


def substituted_jacobian(se, mod) -> str:
    """Source of the former dense Jacobian: ∂f_i/∂x_j of the fully substituted f, entry by entry."""
    states = list(se.equations.states)
    index = {s: j for j, s in enumerate(states)}
    lines = ["def jac_substituted(t, x, u, p):",
             f"    {', '.join(py_name(s) for s in mod.STATES)}, = x",
             f"    {', '.join(py_name(s) for s in mod.INPUTS + mod.DISCRETE)}{',' if mod.INPUTS + mod.DISCRETE else ''} = u"
             if mod.INPUTS + mod.DISCRETE else "",
             f"    {', '.join(py_name(s) for s in mod.PARAMETERS)}, = p",
             f"    _J = numpy.zeros(({len(states)}, {len(states)}))"]
    for i, fi in enumerate(se.f):
        for s in sorted(fi.free_symbols & index.keys(), key=index.get):
            d = fast_diff(fi, s)
            if d != 0:
                lines.append(f"    _J[{i}, {index[s]}] = {scalar_code(d)}")
    lines.append("    return _J")
    return "\n".join(lines) + "\n"


def per_call(fn, number) -> float:
    return statistics.median(timeit.repeat(fn, number=number, repeat=5)) / number


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", default=str(ROOT / "models" / "braking" / "bicycle_abs.yaml"))
    args = ap.parse_args()
    se = compile_model(args.model)
    gm = generate_module(se)
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "model_mod.py"
        path.write_text(gm.source)
        mod = import_source(path, "model_mod")
        old_src = substituted_jacobian(se, mod)
        old = Path(d) / "model_old.py"
        old.write_text(gm.source + "\n\n" + old_src)
        mod_old = import_source(old, "model_old")
    rng = np.random.default_rng(1)
    x = (np.array(mod.INITIAL, dtype=float) + rng.uniform(0.1, 0.5, len(mod.STATES))).tolist()
    u = [0.3] * len(mod.INPUTS) + [float(v) for v in mod.DISCRETE_INITIAL]
    p = mod.PARAMETER_DEFAULTS
    t_rhs = per_call(lambda: mod.rhs(0.1, x, u, p), 5000)
    t_val = per_call(lambda: mod.jac_values(0.1, x, u, p), 2000)
    t_den = per_call(lambda: mod.jac(0.1, x, u, p), 2000)
    t_old = per_call(lambda: mod_old.jac_substituted(0.1, x, u, p), 100)
    diff = np.max(np.abs(mod.jac(0.1, x, u, p) - mod_old.jac_substituted(0.1, x, u, p)))
    scale = np.max(np.abs(mod_old.jac_substituted(0.1, x, u, p)))
    size = lambda name: len(gm.source.split(f"\ndef {name}(")[1].split("\n\n\n")[0])  # noqa: E731
    print(f"{Path(args.model).name}: {len(mod.STATES)} states, {len(mod.JAC_INDICES)} Jacobian entries")
    print(f"  rhs               {1e6 * t_rhs:9.1f} µs   source {size('rhs') / 1e3:6.1f} kB")
    print(f"  jac_values        {1e6 * t_val:9.1f} µs   {t_val / t_rhs:6.1f}× rhs   source {size('jac_values') / 1e3:6.1f} kB")
    print(f"  jac (dense)       {1e6 * t_den:9.1f} µs   {t_den / t_rhs:6.1f}× rhs")
    print(f"  substituted jac   {1e6 * t_old:9.1f} µs   {t_old / t_rhs:6.1f}× rhs   source {len(old_src) / 1e3:6.1f} kB")
    print(f"  substituted / forward: {t_old / t_den:.1f}×; max |ΔJ| = {diff:.2e} (max |J| = {scale:.2e})")
    print(f"  target jac <= {TARGET:g}× rhs: {'PASS' if t_den / t_rhs <= TARGET else 'FAIL'}")


if __name__ == "__main__":
    main()
