"""Cost of the four-wheel vehicle (models/vehicle/four_wheel_vehicle.yaml), scenario A
(four_wheel_vehicle_steer.yaml: 50 km/h, 0.1 rad road-wheel angle from t = 12 s).

Prints
  - model size (elements, bonds, states, compact assignments, Jacobian entries);
  - CPU time of `bgc check` (api.check_model), of the front end (load, causality,
    equations, reduction) and of code generation, median of --repeat-compile runs;
  - CPU time of --t-end seconds (30 by default) of scenario A with its own solver
    (Radau, generated Jacobian), median of --repeat runs, and the real-time factor
    (simulated seconds per CPU second; > 1 is faster than real time);
  - with --profile, where the CPU time of one run goes.

CPU time (time.process_time), because the machine is shared. A benchmark, not a test:
it prints PASS (faster than real time) or FAIL and always exits with status 0.

Usage: python bench/four_wheel_vehicle.py [--t-end 30] [--repeat 3] [--repeat-compile 1] [--profile]
"""
from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from bgc.api import check_model  # noqa: E402
from bgc.simulate import prepare  # noqa: E402
from v8_engine import where_time_goes  # noqa: E402
import v8_engine  # noqa: E402

MODEL = ROOT / "models" / "vehicle" / "four_wheel_vehicle.yaml"
SCENARIO = ROOT / "models" / "vehicle" / "four_wheel_vehicle_steer.yaml"


def check_once() -> float:
    c0 = time.process_time()
    check_model(MODEL)
    return time.process_time() - c0


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--t-end", type=float, default=30.0)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--repeat-compile", type=int, default=1)
    ap.add_argument("--profile", action="store_true")
    args = ap.parse_args()

    v8_engine.MODEL, v8_engine.SCENARIO = MODEL, SCENARIO   # reuse its timing helpers
    chk = statistics.median(check_once() for _ in range(args.repeat_compile))
    comp = [v8_engine.compile_once() for _ in range(args.repeat_compile)]
    print("model size: " + ", ".join(f"{k} {v}" for k, v in comp[0]["size"].items()))
    fe = statistics.median(c["front end"] for c in comp)
    cg = statistics.median(c["codegen"] for c in comp)
    print(f"CPU, median of {args.repeat_compile}: check {chk:.2f} s, front end {fe:.2f} s, codegen {cg:.2f} s")

    prepare(SCENARIO, t_end=1e-3)  # the generated module is cached before timing
    runs = [v8_engine.simulate_once(args.t_end, False) for _ in range(args.repeat)]
    cpu = statistics.median(r[0] for r in runs)
    out = runs[0][1]
    rtf = args.t_end / cpu
    print(f"scenario A, {args.t_end:g} s simulated (Radau, generated Jacobian; CPU, median of {args.repeat}): "
          f"{cpu:.2f} s -> real-time factor {rtf:.1f}; status {out.status}")
    print(f"  rhs evaluations {out.nfev}, Jacobians {out.njev}, LU decompositions {out.nlu}, steps {out.steps}")
    if args.profile:
        _, _, _, pr, _ = v8_engine.simulate_once(args.t_end, True)
        where_time_goes(pr)
    print(f"{'PASS' if rtf > 1 else 'FAIL'}: real-time factor {rtf:.1f} (target > 1)")


if __name__ == "__main__":
    main()
