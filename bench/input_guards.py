"""CPU time of bgc's guards against hostile input (the tests bound their work, not their time).

Prints, for each case, the median CPU time of parsing it (process time, so that other load on
the machine does not count) and its ratio to parsing a small ordinary law measured in the same
run: the guards should cost a small multiple of an ordinary parse, whatever the input asks for.
Usage: python bench/input_guards.py [--repeat 5]
"""
from __future__ import annotations

import argparse
import statistics
import time

from bgc.expr import MAX_DEPTH, DictNamespace, parse_expression
from bgc.naming import sym
from bgc.source import parse_source

NS = DictNamespace({n: sym(n) for n in ("x", "y", "k")})


def alias_bomb(levels: int = 9) -> str:
    lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x]"]
    lines += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]" for i in range(1, levels + 1)]
    return "\n".join(lines) + "\n"


CASES = {
    "ordinary law 'k*x + 2*y'": lambda: parse_expression("k*x + 2*y", NS),
    "huge power 10**10**10": lambda: parse_expression("10**10**10", NS),
    "symbolic power (x + 1)**10**6": lambda: parse_expression("(x + 1)**10**6", NS),
    f"nesting sin(...) {MAX_DEPTH + 5} deep": lambda: parse_expression(
        "sin(" * (MAX_DEPTH + 5) + "x" + ")" * (MAX_DEPTH + 5), NS),
    "300 terms": lambda: parse_expression(" + ".join(f"{i} * x**{i % 7}" for i in range(300)), NS),
    "80 roots of 2000-bit numbers": lambda: parse_expression(
        " + ".join(f"sqrt(2**2000 + {i})" for i in range(1, 81)), NS),
    "alias bomb (9 levels, 9**10 values)": lambda: parse_source("bomb.yaml", alias_bomb(9)),
    "alias bomb (40 levels)": lambda: parse_source("bomb.yaml", alias_bomb(40)),
}


def median_cpu(fn, repeat: int) -> float:
    from sympy.core.cache import clear_cache
    times = []
    for _ in range(repeat):
        clear_cache()  # each repeat builds its expressions anew
        t0 = time.process_time()
        fn()
        times.append(time.process_time() - t0)
    return statistics.median(times)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    base = None
    for name, fn in CASES.items():
        t = median_cpu(fn, args.repeat)
        base = base or max(t, 1e-6)
        print(f"{name:40s} {t * 1e3:9.2f} ms CPU  {t / base:8.1f} x ordinary")


if __name__ == "__main__":
    main()
