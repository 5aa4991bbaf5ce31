"""Speed of `bgc simulate --backend c` (generated C + SUNDIALS CVODE) against the default
backend (generated Python + scipy Radau), and against hand-written C + CVODE.

Both C integrators are timed: the native driver (bgc/backends/cvode_driver.c: the whole run
in C) and scikit-sundae (CVODE calling the compiled functions through Python). Cases: the
quarter car of models/quarter_car_bump.yaml over 10 s, a chain of 100 mass-spring-damper
cells (bench/compile_scaling.py's chain, 200 states) pushed by a force step over 10 s, the
four-wheel ABS stop with its 1 ms controllers, the full four-wheel vehicle's scenario A
(models/vehicle/four_wheel_vehicle_steer.yaml, 30 s, 55 states, KLU), and with --v8 the V8 start-up
(models/engine/v8_start.yaml, 2 s; the default backend is not run for it: a minute).
Every backend runs the same prepared scenario through bgc.simulate.run_prepared (inputs,
recording, energy audit as the scenario asks); the first run of each C path builds and
caches its libraries and is not timed. CPU time (time.process_time, the machine is shared),
median of --repeat runs, interleaved. "driver" is the CPU time inside the native driver
alone (bgc_advance: integration, output grid, controllers), "prepare" the CPU time of
bgc.simulate.prepare in the native runs (reading the scenario, loading the cached generated
module: with PYTHONDONTWRITEBYTECODE set that recompiles it every time), the rest of a native
run is scheduling the samples, firing events and building the recorded signals. "grid py" is
the native run with the recorded variables computed by the Python module over the grid
(native.GRID_IN_C off) instead of by the C, interleaved with the others.

The hand-written baselines (bench/handwritten_cvode.c: the quarter car, dense LU;
bench/handwritten_chain_cvode.c: the chain, KLU; both with analytic Jacobians and every
state stored at every output point) are built only when the SUNDIALS headers and libraries
are installed (libsundials-dev, libsuitesparse-dev for KLU); otherwise they are skipped with
a message. Each prints its own CPU time (clock(), excluding process start-up).

Usage: python bench/c_backend.py [--repeat 5] [--v8] [--sparse-threshold]
"""
from __future__ import annotations

import argparse
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from bgc.backends import native  # noqa: E402
from bgc.backends.sundials import run_prepared_c  # noqa: E402
from bgc.simulate import prepare, run_prepared  # noqa: E402
from compile_scaling import chain_model  # noqa: E402


def chain_scenario(folder: Path, n: int = 100) -> Path:
    (folder / f"chain_{n}.yaml").write_text(chain_model(n), encoding="utf-8")
    sc = folder / f"chain_{n}_step.yaml"
    sc.write_text(f"bgc: 1\nscenario: chain_{n}_step\nmodel: chain_{n}.yaml\n"
                  "inputs:\n  force: {type: step, at: 0.0, before: 0.0, after: 10.0}\n"
                  "time: {end: 10.0, dt: 0.01}\nsolver: {method: Radau, rtol: 1.0e-6, atol: 1.0e-9}\n"
                  "record: [states]\n", encoding="utf-8")
    return sc


def cpu(fn) -> float:
    t0 = time.process_time()
    fn()
    return time.process_time() - t0


HANDWRITTEN = {
    "quarter car": ("handwritten_cvode.c", ("-lsundials_sunlinsoldense", "-lsundials_sunmatrixdense"), ()),
    "chain": ("handwritten_chain_cvode.c", ("-lsundials_sunlinsolklu", "-lsundials_sunmatrixsparse", "-lklu"),
              ("100",)),
}


def build_handwritten(which: str, folder: Path):
    """The executable of a hand-written C + CVODE baseline, or None (skipped, with a message)."""
    source, libs, _ = HANDWRITTEN[which]
    cc = shutil.which("cc") or shutil.which("gcc")
    if not cc or not Path("/usr/include/cvode/cvode.h").exists():
        print(f"hand-written {which} + CVODE: skipped (no SUNDIALS headers: apt-get install libsundials-dev)")
        return None
    exe = folder / f"baseline_{which.replace(' ', '_')}"
    r = subprocess.run([cc, "-O2", "-I/usr/include/suitesparse", str(ROOT / "bench" / source), "-o", str(exe),
                        "-lsundials_cvode", "-lsundials_nvecserial", *libs, "-lm"], capture_output=True, text=True)
    if r.returncode != 0:
        print(f"hand-written {which} + CVODE: skipped (build failed)\n" + r.stderr[-2000:])
        return None
    return exe


def run_handwritten(which: str, exe: Path) -> float:
    """CPU seconds of one run (the program prints its own CPU time, clock(), without start-up)."""
    out = subprocess.run([str(exe), *HANDWRITTEN[which][2]], capture_output=True, text=True, check=True).stdout
    return float(out.split()[0])


def sparse_threshold(repeat: int) -> None:
    """The native driver's dense LU against KLU on chains of growing size (CPU, whole runs)."""
    print(f"{'states':>6} {'dense LU':>9} {'KLU':>9} {'dense/KLU':>9}   (CPU s, median of {repeat})")
    with tempfile.TemporaryDirectory() as d:
        for cells in (2, 5, 10, 20, 50, 100):
            sc = chain_scenario(Path(d), cells)
            run_prepared_c(prepare(sc), integrator="native")
            times = {}
            for label, thr in (("dense", 10 ** 9), ("klu", 1)):
                native.SPARSE_FROM = thr
                times[label] = statistics.median(cpu(lambda: run_prepared_c(prepare(sc), integrator="native"))
                                                 for _ in range(repeat))
            print(f"{2 * cells:>6} {times['dense']:>9.4f} {times['klu']:>9.4f} {times['dense'] / times['klu']:>9.2f}")


def times(x: float) -> str:
    return f"{x:>8.0f}x" if x >= 100 else f"{x:>8.1f}x"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--v8", action="store_true", help="also the V8 start-up (C paths only)")
    ap.add_argument("--sparse-threshold", action="store_true", help="dense LU against KLU on chains, then stop")
    args = ap.parse_args()
    if args.sparse_threshold:
        sparse_threshold(args.repeat)
        return
    with tempfile.TemporaryDirectory() as d:
        cases = [("quarter car, 10 s bump", ROOT / "models" / "quarter_car_bump.yaml", 10.0, True),
                 ("100-cell chain, 10 s step", chain_scenario(Path(d)), None, True),
                 ("four-wheel ABS stop, 1 ms", ROOT / "models" / "braking" / "abs_four_wheel_stop.yaml", None, True),
                 ("four-wheel vehicle A, 30 s", ROOT / "models" / "vehicle" / "four_wheel_vehicle_steer.yaml", None,
                  True)]
        if args.v8:
            cases.append(("V8 start-up, 2 s", ROOT / "models" / "engine" / "v8_start.yaml", None, False))
        baselines = {"quarter car": build_handwritten("quarter car", Path(d)),
                     "chain": build_handwritten("chain", Path(d))}
        keys = ["quarter car", "chain", None, None, None]
        rows, hw = [], {}
        for (label, sc, t_end, with_python), key in zip(cases, keys):
            exe = baselines.get(key) if key else None
            prep = prepare(sc, t_end=t_end)
            n = len(prep.module.STATES)
            for which in ("native", "scikit-sundae"):     # builds and caches the libraries
                _, out = run_prepared_c(prepare(sc, t_end=t_end), integrator=which)
                assert out.status == "success", out.message
            py, cn, cs, drv, base, prep_cpu, gpy = [], [], [], [], [], [], []
            for _ in range(args.repeat):      # interleaved, so that a change of load hits every column
                if exe is not None:
                    base.append(run_handwritten(key, exe))
                if with_python:
                    py.append(cpu(lambda: run_prepared(prepare(sc, t_end=t_end))))
                cs.append(cpu(lambda: run_prepared_c(prepare(sc, t_end=t_end), integrator="scikit-sundae")))
                c0 = time.process_time()
                prepared = prepare(sc, t_end=t_end)
                prep_cpu.append(time.process_time() - c0)
                run_prepared_c(prepared, integrator="native")
                cn.append(time.process_time() - c0)
                drv.append(native.LAST_RUN["driver_cpu"])
                native.GRID_IN_C = False
                gpy.append(cpu(lambda: run_prepared_c(prepare(sc, t_end=t_end), integrator="native")))
                native.GRID_IN_C = True
            span = float(prep.t_eval[-1] - prep.t_eval[0])
            med = statistics.median
            rows.append((label, n, med(py) if py else None, med(cs), med(cn), med(drv), span, med(prep_cpu), med(gpy)))
            if key:
                hw[key] = med(base) if base else None
    print(f"{'case':<27} {'states':>6} {'python+Radau':>12} {'sksundae':>9} {'native':>8} {'prepare':>8} "
          f"{'driver':>8} {'grid py':>8} {'speed-up':>8} {'real time':>9} {'run rt':>9} {'driver rt':>9}   "
          f"(CPU s, median of {args.repeat})")
    for label, n, py, cs, cn, drv, span, pc, gp in rows:
        pys = f"{py:>12.4f}" if py is not None else f"{'-':>12}"
        up = f"{py / cn:>7.1f}x" if py is not None else f"{'-':>8}"
        print(f"{label:<27} {n:>6} {pys} {cs:>9.4f} {cn:>8.4f} {pc:>8.4f} {drv:>8.4f} {gp:>8.4f} {up} "
              f"{times(span / cn)} {times(span / (cn - pc))} {times(span / drv)}")
    print("real time: simulated span / CPU of the whole native run (prepare + run); run rt: without "
          "prepare; driver rt: the driver alone")
    for key, row in (("quarter car", rows[0]), ("chain", rows[1])):
        if hw.get(key) is not None:
            print(f"hand-written {key} + CVODE: {hw[key]:.4f} s; native / hand-written = {row[4] / hw[key]:.2f}x "
                  f"(whole run: preparing, integrating, recording every signal), driver alone {row[5] / hw[key]:.2f}x; "
                  f"scikit-sundae / hand-written = {row[3] / hw[key]:.1f}x")


if __name__ == "__main__":
    main()
