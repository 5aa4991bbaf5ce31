"""CPU time of the SOFC cell's load step with the energy audit recorded, under the audit
tolerance rule of bgc.simulate.solver_atol (rtol × span × gross power at the start) against
the former rule (the scenario's atol for the audit integrals too), and without the audit.

The scenario is models/fuelcell/sofc_cell_current_step.yaml over its first --span seconds
(default 60: the former rule needs about a minute of CPU time for 600 s). CPU time
(time.process_time; the machine may be shared) of run_prepared alone, median of --repeat
runs, interleaved; the model is compiled and cached before the first run.

Usage: python bench/audit_tolerance.py [--span 60] [--repeat 3]
"""
from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import numpy as np

from bgc import simulate

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "models" / "fuelcell" / "sofc_cell_current_step.yaml"


def former_rule(atol, rtol, n, audit, gross=0.0, span=0.0):
    return np.full(n + 2, float(atol)) if audit else atol


def run(prep, rule):
    saved = simulate.solver_atol
    simulate.solver_atol = rule
    try:
        t = time.process_time()
        res, _ = simulate.run_prepared(prep)
        return time.process_time() - t, res
    finally:
        simulate.solver_atol = saved


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--span", type=float, default=60.0)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    audit = simulate.prepare(SCENARIO, t_end=a.span)
    plain = simulate.prepare(SCENARIO, t_end=a.span)
    plain.record[:] = [r for r in plain.record if not r.startswith(("power.", "energy.", "audit."))]
    cases = {"audit, gross-power rule": (audit, simulate.solver_atol), "audit, former rule": (audit, former_rule),
             "no audit": (plain, simulate.solver_atol)}
    times = {k: [] for k in cases}
    last = {}
    for _ in range(a.repeat):
        for k, (prep, rule) in cases.items():
            dt, res = run(prep, rule)
            times[k].append(dt)
            last[k] = res
    for k, ts in times.items():
        pv, eb = last[k].provenance, last[k].energy_balance
        extra = f", audit residual {eb['residual']:.2g} J of {eb['stored_change']:.4g} J stored" if eb else ""
        print(f"{k:26s} {statistics.median(ts):8.3f} s CPU, {pv['steps']} steps, {pv['nfev']} rhs{extra}")
    new, old = statistics.median(times["audit, gross-power rule"]), statistics.median(times["audit, former rule"])
    print(f"former / gross-power rule: {old / new:.1f}x; gross-power rule / no audit: "
          f"{new / statistics.median(times['no audit']):.2f}x")


if __name__ == "__main__":
    main()
