"""Controller sample schedule: the former Python loop against bgc.simulate.sample_schedule (numpy).

Prints, for two schedules, the number of sample times, the median CPU time of each way
and their ratio, measured in one run, and checks that both give the same schedule.

Usage: python bench/sample_schedule.py [--repeat 7]
"""
from __future__ import annotations

import argparse
import statistics
import time

from bgc.simulate import sample_schedule


def loop_schedule(controllers, t0: float, t_end: float) -> dict:
    """The loop Hybrid used before (verbatim but for the tuple values)."""
    samples: dict = {}
    for k, (_, period, offset, _) in enumerate(controllers):
        j = 0
        while True:
            ts = t0 + offset + j * period
            if ts > t_end + 1e-12 * max(1.0, abs(t_end)):
                break
            samples.setdefault(round(ts, 12), []).append(k)
            j += 1
            if j > 10_000_000:
                break
    return {key: tuple(v) for key, v in samples.items()}


CASES = [("1 controller at 1 ms, 10.4 s", [("abs", 1e-3, 0.0, ())], 10.399),
         ("4 controllers 1-10 ms, 20 s", [("a", 1e-3, 0.0, ()), ("b", 2e-3, 0.0, ()),
                                          ("c", 5e-3, 1e-3, ()), ("d", 1e-2, 0.0, ())], 20.0)]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    print(f"{'schedule':<30} {'samples':>8} {'loop ms':>8} {'numpy ms':>9} {'ratio':>6}  (CPU, median of {args.repeat})")
    for name, ctrls, t_end in CASES:
        old, new = [], []
        for _ in range(args.repeat):
            t = time.process_time()
            a = loop_schedule(ctrls, 0.0, t_end)
            old.append(time.process_time() - t)
            t = time.process_time()
            b = sample_schedule(ctrls, 0.0, t_end)
            new.append(time.process_time() - t)
        assert a == b, "schedules differ"
        o, n = statistics.median(old), statistics.median(new)
        print(f"{name:<30} {len(b):>8} {o * 1e3:>8.2f} {n * 1e3:>9.2f} {o / n:>5.1f}x")


if __name__ == "__main__":
    main()
