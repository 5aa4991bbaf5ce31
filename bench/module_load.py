"""Loading a cached generated module: source compiled at every load against the cached code object.

With PYTHONDONTWRITEBYTECODE set (or a read-only __pycache__), Python writes no .pyc for
the generated modules in bgc's cache, so every `prepare` compiled the module's source
again. bgc now keeps the marshalled code object beside the cached module
(bgc/codegen/cache.py: compiled_code). For each model this prints the median CPU time
of one load both ways (the model is compiled into the cache first, outside the timing)
and their ratio, measured in one run.

Usage: python bench/module_load.py [--repeat 7] [MODEL.yaml ...]
"""
from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from bgc.codegen import cache

ROOT = Path(__file__).resolve().parents[1]
DEFAULT = [ROOT / "models/braking/abs_four_wheel.yaml", ROOT / "models/engine/v8_engine.yaml",
           ROOT / "models/quarter_car.yaml"]


def cpu(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.process_time()
        fn()
        times.append(time.process_time() - t0)
    return statistics.median(times)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("models", nargs="*", type=Path, default=DEFAULT)
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    print(f"{'model':<28} {'source kB':>9} {'compile source':>15} {'cached code':>12} {'ratio':>7}  (CPU ms, median of {args.repeat})")
    for model in args.models:
        mod, _, _ = cache.load_generated(model)
        path = Path(mod.__file__)
        cache.compiled_code(path)   # make sure the code object is cached
        old = cpu(lambda: cache.import_source(path, "bench_module", cache_code=False), args.repeat)
        new = cpu(lambda: cache.import_source(path, "bench_module", cache_code=True), args.repeat)
        print(f"{model.stem:<28} {path.stat().st_size / 1024:>9.0f} {old * 1e3:>15.1f} {new * 1e3:>12.1f} "
              f"{old / new:>6.1f}x")


if __name__ == "__main__":
    main()
