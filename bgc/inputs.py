"""Scenario input signals → functions of time.

Each signal gives a vectorised `value(t)` and the times where it is not smooth
(`breakpoints`), at which the simulator restarts the integrator instead of
letting step-size control stumble over a discontinuity.
"""
from __future__ import annotations

import bisect
import csv
import io
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np
import sympy as sp

from .errors import Diagnostic, Span, error
from .expr import DictNamespace, parse_expression
from .naming import TIME, py_name, sym
from .source import read_text_file
from . import scenario as sc

MAX_BREAKPOINTS = 10000


@dataclass(frozen=True)
class InputSignal:
    name: str
    value: Callable[[np.ndarray], np.ndarray]       # vectorised, for recording
    breakpoints: tuple[float, ...]
    description: str
    fast: Callable[[float], float] | None = None   # plain-float version, called by the solver

    def scalar(self, t: float) -> float:
        if self.fast is not None:
            return self.fast(t)
        return float(self.value(np.asarray(t, dtype=float)))


def _const(v: float):
    return lambda t: np.full(np.shape(t), float(v))


def make_signal(name: str, spec, t_end: float, base_dir: Path, parameters: dict[str, float],
                span: Span | None = None) -> tuple[InputSignal | None, list[Diagnostic]]:
    """Build one input signal from its scenario entry (number, expression text or mapping)."""
    desc = json.dumps(spec.model_dump() if hasattr(spec, "model_dump") else spec, sort_keys=True)
    if isinstance(spec, (int, float)) and not isinstance(spec, bool):
        v = float(spec)
        return InputSignal(name, _const(v), (), desc, lambda t: v), []
    if isinstance(spec, str):
        spec = sc.Expression(type="expression", expr=spec)
    if isinstance(spec, sc.Constant):
        v = float(spec.value)
        return InputSignal(name, _const(v), (), desc, lambda t: v), []
    if isinstance(spec, sc.Step):
        s = spec
        return InputSignal(name, lambda t: np.where(np.asarray(t) < s.at, s.before, s.after), (s.at,), desc,
                           lambda t: s.before if t < s.at else s.after), []
    if isinstance(spec, sc.Ramp):
        s = spec
        stop = s.stop if s.stop is not None else np.inf

        def ramp(t):
            tt = np.clip(np.asarray(t, dtype=float), s.start, stop)
            return s.initial + s.slope * (tt - s.start)
        bps = (s.start,) + ((s.stop,) if s.stop is not None else ())

        def ramp_fast(t):
            return s.initial + s.slope * (min(max(t, s.start), stop) - s.start)
        return InputSignal(name, ramp, bps, desc, ramp_fast), []
    if isinstance(spec, sc.Sine):
        s = spec

        def sine(t):
            t = np.asarray(t, dtype=float)
            on = s.offset + s.amplitude * np.sin(2 * np.pi * s.frequency * (t - s.start) + s.phase)
            return np.where(t < s.start, s.offset + s.amplitude * np.sin(s.phase), on)
        w, before = 2 * math.pi * s.frequency, s.offset + s.amplitude * math.sin(s.phase)

        def sine_fast(t):
            return before if t < s.start else s.offset + s.amplitude * math.sin(w * (t - s.start) + s.phase)
        return InputSignal(name, sine, (s.start,) if s.start > 0 else (), desc, sine_fast), []
    if isinstance(spec, sc.Pulse):
        s = spec
        if s.period is not None and s.period <= s.width:
            return None, [error("BGC601", f"input '{name}': pulse period must exceed its width", span)]

        def pulse(t):
            t = np.asarray(t, dtype=float)
            rel = t - s.start
            if s.period:
                rel = np.where(rel >= 0, np.mod(rel, s.period), rel)
            return np.where((rel >= 0) & (rel < s.width), s.base + s.amplitude, s.base)
        bps = []
        k = 0
        while True:
            t0 = s.start + k * (s.period or 0)
            if t0 > t_end or len(bps) > MAX_BREAKPOINTS:
                break
            bps += [t0, t0 + s.width]
            if not s.period:
                break
            k += 1
        def pulse_fast(t):
            rel = t - s.start
            if s.period and rel >= 0:
                rel = math.fmod(rel, s.period)
            return s.base + s.amplitude if 0 <= rel < s.width else s.base
        return InputSignal(name, pulse, tuple(bps), desc, pulse_fast), []
    if isinstance(spec, sc.Table):
        if spec.csv is not None:
            path = (base_dir / spec.csv)
            text, problem = read_text_file(path)  # regular files of bounded size only
            if text is None:
                return None, [error("BGC601", f"input '{name}': cannot read table {path}: {problem}", span)]
            try:
                rows = list(csv.DictReader(io.StringIO(text, newline="")))
                tt = np.array([float(r[spec.time_column]) for r in rows])
                vv = np.array([float(r[spec.value_column]) for r in rows])
            except (OSError, KeyError, ValueError, TypeError) as exc:
                what = f"missing column {exc}" if isinstance(exc, KeyError) else str(exc)
                return None, [error("BGC601", f"input '{name}': cannot read table {path}: {what}", span)]
            if len(tt) == 0 or np.any(np.diff(tt) <= 0):
                return None, [error("BGC601", f"input '{name}': table {path} needs strictly increasing times", span)]
        else:
            tt, vv = np.asarray(spec.time, float), np.asarray(spec.value, float)
        bps = tuple(float(x) for x in tt) if len(tt) <= 200 else ()
        tl, vl = tt.tolist(), vv.tolist()

        def table_fast(t):
            if t <= tl[0]:
                return vl[0]
            if t >= tl[-1]:
                return vl[-1]
            i = bisect.bisect_right(tl, t) - 1
            return vl[i] + (vl[i + 1] - vl[i]) * (t - tl[i]) / (tl[i + 1] - tl[i])
        return InputSignal(name, lambda t: np.interp(t, tt, vv), bps, desc, table_fast), []
    if isinstance(spec, sc.Expression):
        ns = DictNamespace({"t": TIME, **{p: sym(p) for p in parameters}})
        expr, d = parse_expression(spec.expr, ns, span, subject=name)
        if expr is None:
            return None, d
        expr = expr.xreplace({sym(p): sp.Float(v) for p, v in parameters.items()})
        # the tree is already validated; lambdify prints that tree, never user text
        fn = sp.lambdify(TIME, expr, modules="numpy")
        fast = sp.lambdify(TIME, expr, modules="math")
        return InputSignal(name, lambda t: np.broadcast_to(np.asarray(fn(np.asarray(t, float)), float),
                                                           np.shape(t)).copy(), (), desc,
                           lambda t: float(fast(t))), []
    return None, [error("BGC601", f"input '{name}': unsupported signal {spec!r}", span)]
