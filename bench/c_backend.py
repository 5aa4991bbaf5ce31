"""Speed of `bgc simulate --backend c` (generated C + SUNDIALS CVODE) against the default
backend (generated Python + scipy Radau), and against hand-written C + CVODE.

Cases: the quarter car of models/quarter_car_bump.yaml over 10 s, a chain of 100
mass-spring-damper cells (bench/compile_scaling.py's chain, 200 states) pushed by a
force step over 10 s, and the four-wheel ABS stop with its 1 ms controllers (the
real-time factor: simulated time / CPU time). Both backends run the same prepared scenario through
bgc.simulate.run_prepared (inputs, recording, energy audit off unless the scenario
records it); the first run of the C backend builds and caches the library and is not
timed. CPU time (time.process_time, the machine is shared), median of --repeat runs,
interleaved. The hand-written baseline (bench/handwritten_cvode.c) is built only when
the SUNDIALS headers and libraries are installed (libsundials-dev); otherwise it is
skipped with a message.

Usage: python bench/c_backend.py [--repeat 5]
"""
from __future__ import annotations

import argparse
import ctypes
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


def handwritten(repeat: int):
    """CPU seconds of the hand-written quarter car + CVODE for the same 10 s bump, or None."""
    cc = shutil.which("cc") or shutil.which("gcc")
    if not cc or not Path("/usr/include/cvode/cvode.h").exists():
        print("hand-written C + CVODE: skipped (no SUNDIALS headers: apt-get install libsundials-dev)")
        return None
    with tempfile.TemporaryDirectory() as d:
        exe = Path(d) / "qc"
        r = subprocess.run([cc, "-O2", str(ROOT / "bench" / "handwritten_cvode.c"), "-o", str(exe),
                            "-lsundials_cvode", "-lsundials_nvecserial", "-lsundials_sunlinsoldense",
                            "-lsundials_sunmatrixdense", "-lm"], capture_output=True, text=True)
        if r.returncode != 0:
            print("hand-written C + CVODE: skipped (build failed)\n" + r.stderr[-2000:])
            return None
        times = []
        for _ in range(repeat):
            out = subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout
            times.append(float(out.split()[0]))   # the program prints its own CPU time (clock())
        return statistics.median(times)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        cases = [("quarter car, 10 s bump", ROOT / "models" / "quarter_car_bump.yaml", 10.0),
                 ("100-cell chain, 10 s step", chain_scenario(Path(d)), None),
                 ("four-wheel ABS stop, 1 ms", ROOT / "models" / "braking" / "abs_four_wheel_stop.yaml", None)]
        rows = []
        for label, sc, t_end in cases:
            prep = prepare(sc, t_end=t_end)
            n = len(prep.module.STATES)
            _, out = run_prepared_c(prepare(sc, t_end=t_end))    # builds and caches the library
            assert out.status == "success", out.message
            py, c = [], []
            for _ in range(args.repeat):
                py.append(cpu(lambda: run_prepared(prepare(sc, t_end=t_end))))
                c.append(cpu(lambda: run_prepared_c(prepare(sc, t_end=t_end))))
            span = float(prep.t_eval[-1] - prep.t_eval[0])
            rows.append((label, n, statistics.median(py), statistics.median(c), span))
        hw = handwritten(args.repeat)
    print(f"{'case':<28} {'states':>6} {'python+Radau':>13} {'C+CVODE':>9} {'speed-up':>9} {'C real time':>12}"
          f"   (CPU s, median of {args.repeat})")
    for label, n, py, c, span in rows:
        print(f"{label:<28} {n:>6} {py:>13.4f} {c:>9.4f} {py / c:>8.1f}x {span / c:>11.0f}x")
    if hw is not None:
        c_qc = rows[0][3]
        print(f"hand-written C + CVODE, quarter car: {hw:.4f} s; bgc --backend c / hand-written = {c_qc / hw:.1f}x "
              "(includes preparing the scenario and recording every signal)")


if __name__ == "__main__":
    main()
