"""Unit-pass scaling: the cell ladder of compile_scaling.py (N mass-spring-damper cells).

Prints, for each N, the median CPU time of bgc.passes.units.infer_units (propagation and
checks), of derive_equations for comparison, their ratio, and the growth exponent of the
unit pass between consecutive sizes (log t2/t1 / log N2/N1; 1.0 is linear). `--unitless`
drops the unit of the input force, so that the scale comes from the element parameters
(the seeding path). CPU time (process_time): the machine may be shared.

Usage: python bench/units_scaling.py [--sizes 100 1000 3000] [--repeat 3] [--unitless]
"""
from __future__ import annotations

import argparse
import math
import statistics
import time

from bgc.api import load_model
from bgc.passes.causality import assign_causality
from bgc.passes.equations import derive_equations
from bgc.passes.units import infer_units
from bgc.units import registry

from compile_scaling import chain_model


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[100, 1000, 3000])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--unitless", action="store_true")
    a = ap.parse_args()
    registry()  # created once per process; not part of the pass
    prev = None
    print(f"{'N':>6} {'equations s':>12} {'units s':>9} {'units/eq':>9} {'exponent':>9}")
    for n in a.sizes:
        text = chain_model(n)
        if a.unitless:
            text = text.replace("force: {unit: N}", "force: {}")
        graph, _, diags = load_model(f"chain_{n}.yaml", text=text)
        causal, _ = assign_causality(graph)
        te, tu = [], []
        for _ in range(a.repeat):
            t0 = time.process_time()
            eqs, _ = derive_equations(causal, tidy=False)
            t1 = time.process_time()
            table, d = infer_units(eqs)
            t2 = time.process_time()
            te.append(t1 - t0)
            tu.append(t2 - t1)
        assert not d and table.text(f"mass{n}.f") == "m/s", (d, table.text(f"mass{n}.f"))
        e, u = statistics.median(te), statistics.median(tu)
        expo = f"{math.log(u / prev[1]) / math.log(n / prev[0]):9.2f}" if prev else f"{'':>9}"
        print(f"{n:>6} {e:12.3f} {u:9.3f} {u / e:9.2f} {expo}")
        prev = (n, u)


if __name__ == "__main__":
    main()
