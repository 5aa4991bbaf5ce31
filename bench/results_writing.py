"""Writing a results file with many signals: dimension scales attached per signal (h5py's
attach_scale, the former way) against DIMENSION_LIST/REFERENCE_LIST written directly.

For each number of signals N (a 10 000-cell chain records ~120 000: an effort and a flow
per bond) this writes a file of N signals of --points samples both ways and prints the
CPU time of each, their ratio and the growth exponent of each between consecutive sizes
(1.0 is linear). The former way is reproduced by replacing bgc.results' REFERENCE_LIST
writer with one that attaches the scale to each signal with attach_scale, as the writer
did before (the rest of the file is written by the same code). The file written the new
way is opened with xarray (netCDF4 engine) to show that readers still see the dimension.

Usage: python bench/results_writing.py [--sizes 2000 8000 20000] [--points 11]
"""
from __future__ import annotations

import argparse
import math
import tempfile
import time
from pathlib import Path

import numpy as np

from bgc import results
from bgc.results import Signal, SimulationResult, write_results


def make_result(n_signals: int, points: int) -> SimulationResult:
    t = np.linspace(0.0, 1.0, points)
    signals = [Signal(f"b{i}.e", np.sin(t + i), "N", f"effort on bond b{i}", "effort") for i in range(n_signals)]
    return SimulationResult(time=t, signals=signals, parameters={"k": (1000.0, "N/m")}, inputs={},
                            provenance={"model": "chain", "success": True})


def attach_each(scale, refs) -> None:
    """The former way: one attach_scale per signal (rewrites the scale's REFERENCE_LIST each time)."""
    f = scale.file
    for r in refs:
        d = f[r]
        del d.attrs["DIMENSION_LIST"]
        d.dims[0].attach_scale(scale)


def timed_write(result, path, old: bool) -> float:
    saved = results._write_reference_list
    if old:
        results._write_reference_list = attach_each
    try:
        t0 = time.process_time()
        write_results(result, path)
        return time.process_time() - t0
    finally:
        results._write_reference_list = saved


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[2000, 8000, 20000])
    ap.add_argument("--points", type=int, default=11)
    args = ap.parse_args()
    print(f"{'signals':>8} {'attach_scale s':>15} {'direct s':>9} {'ratio':>7} {'exp old':>8} {'exp new':>8}  (CPU)")
    prev = None
    with tempfile.TemporaryDirectory() as d:
        for n in args.sizes:
            r = make_result(n, args.points)
            old = timed_write(r, Path(d) / "old.nc", True)
            new = timed_write(r, Path(d) / "new.nc", False)
            ex = (f"{math.log(old / prev[1]) / math.log(n / prev[0]):>8.2f} "
                  f"{math.log(new / prev[2]) / math.log(n / prev[0]):>8.2f}") if prev else f"{'':>8} {'':>8}"
            print(f"{n:>8} {old:>15.2f} {new:>9.2f} {old / new:>6.1f}x {ex}", flush=True)
            prev = (n, old, new)
        try:
            import xarray as xr
        except ImportError:
            return
        with xr.open_dataset(Path(d) / "new.nc", engine="netcdf4") as ds:
            print(f"xarray: {len(ds.data_vars)} variables along {dict(ds.sizes)}")


if __name__ == "__main__":
    main()
