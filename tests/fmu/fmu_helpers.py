"""Run a bgc scenario through an exported FMU with fmpy, for comparison with `bgc simulate`."""
from __future__ import annotations

from pathlib import Path

import numpy as np

import bgc
from bgc.codegen.c_module import generate_c
from bgc.fmu.package import build_fmu
from bgc.simulate import prepare, run_prepared


def export(model: Path, kind: str, folder: Path) -> Path:
    se = bgc.compile_model(model)
    gc = generate_c(se, source_file=model.name)
    return build_fmu(se, gc, folder / f"{gc.name}_{kind}.fmu", kind)


def bgc_run(scenario: Path, overrides=None):
    """(prepared scenario, time, {signal name: values}) of `bgc simulate` without writing results."""
    prep = prepare(scenario, overrides or {})
    result, outcome = run_prepared(prep)
    assert outcome.status == "success", outcome.message
    return prep, result.time, {s.name: s.values for s in result.signals}


def input_table(prep, kind: str, refine: int = 10):
    """The scenario's inputs as an fmpy input table: sampled on a grid `refine` times finer
    than the output grid (fmpy interpolates linearly). fmpy's masters hold inputs constant
    over a communication step, read at its start. At a breakpoint b, for Model Exchange b
    is given twice (before and after values), which fmpy handles as an input event; for
    Co-Simulation the table steps from the value before b (at b - 1e-12) to the value after
    it (at b), so that the step starting at b sees the new value, as bgc's solver does."""
    if not prep.inputs:
        return None
    t0, t1 = float(prep.t_eval[0]), float(prep.t_eval[-1])
    grid = np.linspace(t0, t1, (len(prep.t_eval) - 1) * refine + 1)
    bps = sorted({b for s in prep.inputs for b in s.breakpoints if t0 < b < t1})
    times = sorted(set(grid.tolist()) - set(bps))
    rows = []
    for t in times:
        rows.append([t] + [s.scalar(t) for s in prep.inputs])
    for b in bps:
        eps = 1e-12 * max(1.0, abs(b))
        rows.append([b - eps if kind == "cs" else b] + [s.scalar(b - eps) for s in prep.inputs])
        rows.append([b] + [s.scalar(b + eps) for s in prep.inputs])
    rows.sort(key=lambda r: r[0])  # stable: before-value first at a breakpoint
    dtype = [("time", np.float64)] + [(s.name, np.float64) for s in prep.inputs]
    return np.array([tuple(r) for r in rows], dtype=dtype)


def fmu_run(fmu: Path, prep, kind: str, outputs, rtol=1e-9, step=None, start_values=None):
    """fmpy.simulate_fmu of the scenario: same start and end time, initial states,
    parameters and inputs; returns (time, {name: values})."""
    import fmpy
    mod = prep.module
    starts = {name: float(v) for name, v in zip(mod.STATES, prep.x0)}
    starts.update({name: float(v) for name, v in zip(mod.PARAMETERS, prep.params)})
    starts.update(start_values or {})
    t0, t1 = float(prep.t_eval[0]), float(prep.t_eval[-1])
    dt = step or float(prep.t_eval[1] - prep.t_eval[0])
    res = fmpy.simulate_fmu(str(fmu), start_time=t0, stop_time=t1, output_interval=dt,
                            relative_tolerance=rtol, start_values=starts, input=input_table(prep, kind),
                            output=list(outputs), fmi_type="ModelExchange" if kind == "me" else "CoSimulation",
                            validate=False)
    return res["time"], {name: res[name] for name in outputs}


def deviation(t_ref, ref: dict, t, got: dict) -> dict:
    """max |got - ref| / max |ref| per signal, got interpolated onto the reference times."""
    out = {}
    for name, values in got.items():
        v = np.interp(t_ref, t, values)
        scale = max(np.max(np.abs(ref[name])), 1e-300)
        out[name] = float(np.max(np.abs(v - ref[name])) / scale)
    return out
