"""The native CVODE driver (cvode_driver.c): a whole run of the generated C integrated in C.

bgc_advance runs CVODE from one return to Python to the next: the end, the first event
root, a failure, a timeout, Ctrl-C, a full log of discrete changes, or a progress report.
Controllers run in C at their samples (NAME_update); events are fired here by bgc's
Hybrid (so their history is recorded as by the default backend). The driver is compiled
once per content hash against Debian's SUNDIALS (libsundials-dev: CVODE 6, KLU when
present; the source also follows SUNDIALS 7's interface, untested here) and loaded with cffi next to the model's library; its functions reach the model
through function pointers, so one driver serves every model.
"""
from __future__ import annotations

import hashlib
import math
import signal
import threading
import time as _time
from functools import lru_cache
from pathlib import Path

import numpy as np

from ..errors import UsageError
from ..simulate import MAX_EVENTS, Outcome, _describe

HERE = Path(__file__).resolve().parent
SOURCE, HEADER = HERE / "cvode_driver.c", HERE / "cvode_driver.h"
SUNDIALS_INCLUDE = ("-I/usr/include/suitesparse",)
LIBS = ("-lsundials_cvode", "-lsundials_nvecserial", "-lsundials_sunlinsoldense", "-lsundials_sunmatrixdense")
KLU_LIBS = ("-lsundials_sunlinsolklu", "-lsundials_sunmatrixsparse", "-lklu")
# from this many unknowns on, KLU with the generated CSC pattern (below, SUNDIALS' dense LU is
# faster); measured with `python bench/c_backend.py --sparse-threshold`, see docs/compiled.md
SPARSE_FROM = 20
# the last run's own figures, for benchmarks: CPU seconds inside the driver (bgc_advance),
# steps, restarts
LAST_RUN: dict = {}
# signals, energies and powers over the output grid by the generated C (bgc.backends.native_grid);
# False: by the Python module, as the default backend (benchmarks compare the two)
GRID_IN_C = True
LOG_ROWS = 4096                     # discrete changes held in C between two returns
KINDS = {"constant": 0, "step": 1, "ramp": 2, "sine": 3, "pulse": 4, "table": 5, "callback": 6, "compiled": 7}
END, ROOT, PAUSE, LOG_FULL = 0, 1, 2, 3
FAIL, MODEL_FAIL, NONFINITE, TIMEOUT, INTERRUPT, CTRL_FAIL, SETUP_FAIL = -1, -2, -3, -4, -5, -6, -7


class NoSundials(UsageError):
    """SUNDIALS' CVODE headers or libraries were not found: the native driver cannot be built."""


def _declarations() -> str:
    return "\n".join(line for line in HEADER.read_text(encoding="utf-8").splitlines()
                     if not line.lstrip().startswith("#"))


def driver_library(cc: str | None = None) -> tuple[Path, bool]:
    """(path of the compiled driver, whether it has KLU), built once per content hash.

    Raises NoSundials when it cannot be built against SUNDIALS (headers or libraries missing)."""
    import os
    from .c_build import c_cache_dir, find_compiler
    where = (cc, os.environ.get("CC"), os.environ.get("PATH"), str(c_cache_dir()), LIBS)
    hit = _found.get(where)
    if hit is None or not hit[0].exists():
        hit = _found[where] = _driver_library(find_compiler(cc), where[3], LIBS)
    return hit


_found: dict = {}   # (compiler choice, $CC, $PATH, cache folder, libraries) -> driver_library()


# where the compiler looks for SUNDIALS' and KLU's headers (besides $CPATH, $C_INCLUDE_PATH)
INCLUDE_DIRS = ("/usr/include", "/usr/local/include", "/usr/include/suitesparse", "/usr/local/include/suitesparse")
HEADERS = ("cvode/cvode.h", "sundials/sundials_config.h", "nvector/nvector_serial.h",
           "sunlinsol/sunlinsol_klu.h", "klu.h")


def header_presence() -> tuple:
    """Which of the driver's headers are found where, with their modification times: part of
    the key of a failed build, so that installing (or updating) the headers retries it."""
    import os
    dirs = [d for var in ("CPATH", "C_INCLUDE_PATH") for d in os.environ.get(var, "").split(os.pathsep) if d]
    dirs += INCLUDE_DIRS
    found = []
    for name in HEADERS:
        for d in dirs:
            path = Path(d) / name
            try:
                found.append((name, str(path), path.stat().st_mtime_ns))
                break
            except OSError:
                continue
        else:
            found.append((name, None, None))
    return tuple(found)


def sundials_major() -> int | None:
    """SUNDIALS' major version from the sundials_config.h the compiler would find, or None."""
    import re
    for name, path, _ in header_presence():
        if name == "sundials/sundials_config.h" and path:
            try:
                m = re.search(r"#define\s+SUNDIALS_VERSION_MAJOR\s+(\d+)", Path(path).read_text(encoding="utf-8"))
            except OSError:
                return None
            return int(m.group(1)) if m else None
    return None


@lru_cache(maxsize=None)
def _driver_library(cc: str, cache: str, libraries: tuple) -> tuple[Path, bool]:
    from .c_build import compile_shared, compiler_identity
    if (sundials_major() or 0) >= 7:   # SUNDIALS 7 moved the context and its error handling there
        libraries = libraries + ("-lsundials_core",)
    text = SOURCE.read_text(encoding="utf-8")
    head = HEADER.read_text(encoding="utf-8")
    builds = []
    for klu in (True, False):
        flags = ("-DBGC_WITH_KLU",) * klu + SUNDIALS_INCLUDE
        libs = libraries + KLU_LIBS * klu + ("-lm",)
        key = hashlib.sha256("\0".join([text, head, compiler_identity(cc), *flags, *libs]).encode()).hexdigest()[:20]
        builds.append((Path(cache) / f"bgc_cvode_{key}.so", klu, flags, libs))
    for target, klu, _, _ in builds:   # a build from an earlier run (with KLU if there is one)
        if target.exists():
            return target, klu
    # a build that failed in an earlier process, with the same compiler, sources, libraries
    # and headers, fails again: its message is kept, so that each process does not pay for
    # the failed compiler runs (about 0.2 s) before falling back
    failed = Path(cache) / ("bgc_cvode_" + hashlib.sha256("\0".join(
        [text, head, compiler_identity(cc), *SUNDIALS_INCLUDE, *libraries, *KLU_LIBS,
         repr(header_presence())]).encode()).hexdigest()[:20] + ".failed")
    try:
        kept = failed.read_text(encoding="utf-8")
    except OSError:
        kept = None
    if kept is not None:
        raise NoSundials(kept + f"\n(remembered from an earlier build; it is tried again when the compiler or "
                         f"these headers change, or after deleting {failed})")
    errors = []
    for target, klu, flags, libs in builds:   # KLU needs SuiteSparse's headers (libsuitesparse-dev)
        try:
            compile_shared({"cvode_driver.c": text, "cvode_driver.h": head}, target, cc, flags, libs)
            return target, klu
        except RuntimeError as exc:
            errors.append(str(exc))
    message = ("the native CVODE driver needs SUNDIALS' headers and libraries (Debian/Ubuntu: "
               "apt-get install libsundials-dev); building it failed:\n" + errors[-1][-1500:])
    _remember_failure(failed, message)
    raise NoSundials(message)


def _remember_failure(path: Path, message: str) -> None:
    """Write the failed build's message atomically (a cache that cannot be written only costs
    the next process the failed build again)."""
    import os
    import tempfile
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, part = tempfile.mkstemp(dir=path.parent, suffix=".part")
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(message)
        os.replace(part, path)
    except OSError:
        pass


@lru_cache(maxsize=32)
def _open(model_declarations: str, model_library: str, driver: str):
    """One cffi FFI for the driver and the model's library (function pointers pass between them)."""
    import cffi
    ffi = cffi.FFI()
    ffi.cdef(_declarations())
    ffi.cdef(model_declarations)
    return ffi, ffi.dlopen(model_library), ffi.dlopen(driver)


def grid_module(gc, library, prep):
    """prep.module with its signals, energies and powers over a grid computed by the
    generated C (bgc.backends.native_grid)."""
    from .native_grid import GridModule
    driver, _ = driver_library()
    ffi, mlib, lib = _open(gc.declarations, str(library), str(driver))
    return GridModule(prep.module, gc, library, ffi, mlib, lib, prep.record)


def _csv_table(spec, base_dir: Path):
    """(times, values) of a CSV table input, read as bgc/inputs.py reads it, or None."""
    import csv
    import io
    from ..source import read_text_file
    text, problem = read_text_file(base_dir / spec.csv)
    if text is None:
        return None
    try:
        rows = list(csv.DictReader(io.StringIO(text, newline="")))
        return [float(r[spec.time_column]) for r in rows], [float(r[spec.value_column]) for r in rows]
    except (KeyError, ValueError, TypeError):
        return None


def _input_spec(spec, base_dir: Path | None = None):
    """(kind, parameters) of a scenario input the driver evaluates itself, or None."""
    from .. import scenario as sc
    if isinstance(spec, (int, float)) and not isinstance(spec, bool):
        return "constant", [float(spec)]
    if isinstance(spec, sc.Constant):
        return "constant", [float(spec.value)]
    if isinstance(spec, sc.Step):
        return "step", [spec.at, spec.before, spec.after]
    if isinstance(spec, sc.Ramp):
        return "ramp", [spec.start, math.inf if spec.stop is None else spec.stop, spec.initial, spec.slope]
    if isinstance(spec, sc.Sine):
        return "sine", [spec.start, spec.offset + spec.amplitude * math.sin(spec.phase), spec.offset,
                        spec.amplitude, 2 * math.pi * spec.frequency, spec.phase]
    if isinstance(spec, sc.Pulse):
        return "pulse", [spec.start, spec.period or 0.0, spec.width, spec.base, spec.amplitude]
    if isinstance(spec, sc.Table):
        tv = (spec.time, spec.value) if spec.csv is None else \
            (_csv_table(spec, base_dir) if base_dir is not None else None)
        if tv is not None and len(tv[0]) and len(tv[0]) == len(tv[1]):
            return "table", [len(tv[0]), *map(float, tv[0]), *map(float, tv[1])]
    return None


def _probe_times(sig, t0: float, t1: float, knots=()) -> list[float]:
    """Where an input evaluated in C is compared with bgc's own signal: the ends, two inner
    points, around the first breakpoints, and the first knots of a table and between them."""
    ts = {t0, t1, 0.5 * (t0 + t1), t0 + 0.1234 * (t1 - t0)}
    knots = list(knots[:50])
    ts.update(knots)
    ts.update(0.5 * (a + b) for a, b in zip(knots, knots[1:]))
    for b in sig.breakpoints[:50]:
        ts.update((b, b - 1e-9 * max(1.0, abs(b)), b + 1e-9 * max(1.0, abs(b))))
    return sorted(ts)


def _expression_code(raw, parameters: dict):
    """C code of an expression input (a string or {type: expression}), or None."""
    from .. import scenario as sc
    from .native_inputs import expression_c
    text = raw if isinstance(raw, str) else (raw.expr if isinstance(raw, sc.Expression) else None)
    return expression_c(text, parameters) if text is not None else None


class NativeRun:
    """The driver's bgc_run for one prepared scenario, with every buffer it points at."""

    _compile_inputs = True   # expression inputs compiled to C (False: Python callbacks)

    def __init__(self, gc, library, prep, hybrid, audit: bool, rtol, atol, max_step, t_eval, breakpoints):
        driver, klu = driver_library()
        c = dict(gc.counts)
        self.ffi, self.mlib, self.lib = ffi, mlib, lib = _open(gc.declarations, str(library), str(driver))
        P = gc.name
        n = self.n = c["N_STATES"]
        m = self.m = n + (2 if audit else 0)
        keep = self._keep = []

        def buf(a, ctype="double"):
            a = np.ascontiguousarray(a)
            keep.append(a)
            return ffi.cast(ctype + " *", ffi.from_buffer(a)) if a.size else ffi.NULL

        def fn(name):
            return ffi.addressof(mlib, f"{P}_{name}")

        r = self.r = ffi.new("bgc_run *")
        r.n, r.m, r.audit = n, m, int(audit)
        self.n_in = r.n_in = c["N_MODEL_INPUTS"]
        self.n_disc = r.n_disc = c["N_DISCRETE"]
        self.hybrid = hybrid
        self.events = tuple(hybrid.events) if hybrid else ()
        r.n_ev = len(self.events)
        r.rhs, r.jac, r.apow, r.guards = fn("rhs"), fn("jac"), fn("audit_powers"), fn("event_guards")
        r.ajac = fn("audit_jac") if c["HAS_AUDIT_JAC"] else ffi.NULL
        r.update = ffi.addressof(mlib, f"{P}_update")
        colptr, rowind = (np.asarray(v, dtype=np.int32) for v in (gc.jac_colptr, gc.jac_rowind))
        r.colptr, r.rowind = buf(colptr, "int"), buf(rowind, "int")
        r.jac_nnz = int(c["JAC_NNZ"])
        r.use_jac = int(bool(c["HAS_JACOBIAN"]))
        r.sparse = int(klu and r.use_jac and m >= SPARSE_FROM)
        if r.sparse:
            self._sparse_pattern(r, buf, colptr, rowind, audit and bool(c["HAS_AUDIT_JAC"]))
        self.u = np.zeros(max(c["N_INPUTS"], 1))
        if self.n_disc:
            self.u[self.n_in:self.n_in + self.n_disc] = hybrid.d if hybrid else \
                getattr(prep.module, "DISCRETE_INITIAL", [0.0] * self.n_disc)
        r.u = ffi.cast("double *", ffi.from_buffer(self.u))
        self.p = np.array(prep.params if len(prep.params) else [0.0], dtype=float)
        r.p = ffi.cast("double *", ffi.from_buffer(self.p))
        self.ws = ffi.new("double[]", max(c["N_WORK"], 1))
        getattr(mlib, f"{P}_init_work")(self.ws)
        r.ws = self.ws
        self._inputs(r, buf, prep, float(t_eval[0]), float(t_eval[-1]))
        r.rtol = float(rtol)
        a = np.broadcast_to(np.asarray(atol, dtype=float), (m,)).copy()
        a[~np.isfinite(a)] = 1e300  # audit integrals kept out of error control (as the default backend)
        r.atol = buf(a)
        r.max_step = float(max_step) if max_step and math.isfinite(max_step) else 0.0
        r.ev_dir = buf(np.array([int(e[1]) for e in self.events] or [0], dtype=np.int32), "int")
        self._schedule(r, buf, c, gc, hybrid, float(t_eval[0]), float(t_eval[-1]), breakpoints)
        self.t_eval = np.ascontiguousarray(t_eval, dtype=float)
        r.n_out, r.t_out = len(self.t_eval), buf(self.t_eval)
        self.Y = np.full((len(self.t_eval), m), np.nan)
        r.Y = ffi.cast("double *", ffi.from_buffer(self.Y))
        self.log = np.zeros((LOG_ROWS, 1 + self.n_disc))
        r.log_cap, r.log = LOG_ROWS, ffi.cast("double *", ffi.from_buffer(self.log))
        r.t_pause = math.inf
        r.deadline = math.inf
        self.y = np.zeros(max(m, 1))
        r.y = ffi.cast("double *", ffi.from_buffer(self.y))
        self.roots = np.zeros(max(r.n_ev, 1), dtype=np.int32)
        r.roots = ffi.cast("int *", ffi.from_buffer(self.roots))
        self.solver_name = "CVODE (BDF, SUNDIALS, native driver" + (", KLU)" if r.sparse else ", dense LU)")

    def _sparse_pattern(self, r, buf, colptr, rowind, audit_rows: bool):
        """The m x m CSC pattern for KLU: the model's entries, the audit rows, the whole diagonal
        (SUNDIALS forms I - gamma J in place; a missing diagonal entry would reallocate)."""
        n, m = self.n, self.m
        rows, cols, src = [], [], []
        for j in range(n):
            for s in range(colptr[j], colptr[j + 1]):
                rows.append(int(rowind[s])), cols.append(j), src.append(s)
            if audit_rows:
                rows += [n, n + 1]
                cols += [j, j]
                src += [-(1 + j), -(1 + n + j)]
        have = set(zip(rows, cols))
        for i in range(m):
            if (i, i) not in have:
                rows.append(i), cols.append(i), src.append(None)
        order = sorted(range(len(rows)), key=lambda q: (cols[q], rows[q]))
        sp_rowind = np.array([rows[q] for q in order], dtype=np.int64)
        sp_colptr = np.zeros(m + 1, dtype=np.int64)
        np.add.at(sp_colptr, np.array([cols[q] + 1 for q in order], dtype=np.int64), 1)
        sp_colptr = np.cumsum(sp_colptr)
        model_slot = np.zeros(max(r.jac_nnz, 1), dtype=np.int32)
        audit_slot = np.full(max(2 * n, 1), -1, dtype=np.int32)
        for slot, q in enumerate(order):
            s = src[q]
            if s is None:
                continue
            if s >= 0:
                model_slot[s] = slot
            else:
                audit_slot[-s - 1] = slot
        r.sp_nnz = len(order)
        r.sp_colptr, r.sp_rowind = buf(sp_colptr, "long long"), buf(sp_rowind, "long long")
        r.sp_model_slot, r.sp_audit_slot = buf(model_slot, "int"), buf(audit_slot, "int")

    def _inputs(self, r, buf, prep, t0: float, t1: float):
        """Each input as the driver evaluates it: the kinds of bgc/inputs.py in C, expressions
        compiled to C (bgc.backends.native_inputs); a Python callback where neither applies (a
        CSV file that cannot be read again, an expression the C printer cannot print) or where
        the values would differ from bgc's own signal at the probe times."""
        sigs = list(prep.inputs)[:self.n_in]
        mod = prep.module
        defaults = dict(zip(mod.INPUTS, getattr(mod, "INPUT_DEFAULTS", ())))
        kinds, offs, data, codes = [], [], [], []
        parameters = dict(zip(mod.PARAMETERS, prep.params))
        for sig in sigs:
            raw = prep.scenario.inputs.get(sig.name, defaults.get(sig.name))
            spec = _input_spec(raw, Path(prep.scenario_path).parent)
            if spec is None and self._compile_inputs:
                code = _expression_code(raw, parameters)
                if code is not None:
                    spec = ("compiled", [len(codes)])
                    codes.append(code)
            kind, par = spec if spec else ("callback", [])
            kinds.append(KINDS[kind])
            offs.append(len(data))
            data += par
        self.scalars = [s.scalar for s in sigs]
        ffi = self.ffi
        if codes:
            from .native_inputs import compiled_inputs
            try:
                self._fns = ffi.new("bgc_scalar_fn[]", [ffi.cast("bgc_scalar_fn", a) for a in compiled_inputs(codes)])
                r.in_fns = self._fns
            except (RuntimeError, OSError):   # not compiled: Python evaluates them
                kinds = [KINDS["callback"] if k == KINDS["compiled"] else k for k in kinds]

        @ffi.callback("double(int, double)")
        def callback(i, t):
            try:
                return float(self.scalars[i](t))
            except Exception:  # noqa: BLE001 - a failing input shows as NaN: the solver reports it
                return math.nan
        self._callback = callback
        r.in_kind, r.in_off = buf(np.array(kinds or [0], dtype=np.int32), "int"), \
            buf(np.array(offs or [0], dtype=np.int32), "int")
        r.in_data = buf(np.array(data or [0.0], dtype=float))
        r.in_cb = callback
        changed = False
        for i, sig in enumerate(sigs):
            if kinds[i] == KINDS["callback"]:
                continue
            knots = ()
            if kinds[i] == KINDS["table"]:
                count = int(data[offs[i]])
                knots = data[offs[i] + 1:offs[i] + 1 + count]
            for t in _probe_times(sig, t0, t1, knots):
                a, b = self.lib.bgc_input_value(r, i, t), sig.scalar(t)
                if not (a == b or abs(a - b) <= 1e-13 * max(abs(a), abs(b))):
                    kinds[i] = KINDS["callback"]
                    changed = True
                    break
        if changed:
            r.in_kind = buf(np.array(kinds, dtype=np.int32), "int")
        self.input_kinds = kinds

    def _schedule(self, r, buf, c, gc, hybrid, t0: float, t1: float, breakpoints):
        tiny = 1e-12 * max(1.0, abs(t0))
        bps = sorted({float(b) for b in breakpoints if t0 + tiny < b < t1})
        r.n_bp, r.bp = len(bps), buf(np.array(bps or [0.0]))
        times, ptr, ctrl = [], [0], []
        if hybrid:
            for ts in sorted(hybrid.samples):
                if ts > t0 + tiny:
                    times.append(float(ts))
                    ctrl += hybrid.samples[ts]
                    ptr.append(len(ctrl))
        r.n_samp = len(times)
        r.samp = buf(np.array(times or [0.0]))
        r.samp_ptr, r.samp_ctrl = buf(np.array(ptr, dtype=np.int32), "int"), \
            buf(np.array(ctrl or [0], dtype=np.int32), "int")
        counts = [len(tg) for tg in gc.ctrl_targets]
        starts = np.concatenate([[0], np.cumsum(counts)]).astype(np.int32) if counts else np.zeros(1, np.int32)
        targets = [int(i) for tg in gc.ctrl_targets for i in tg]
        r.ctrl_count = buf(np.array(counts or [0], dtype=np.int32), "int")
        r.ctrl_start = buf(starts, "int")
        r.ctrl_targets = buf(np.array(targets or [0], dtype=np.int32), "int")
        r.ctrl_buf = buf(np.zeros(max(sum(counts), 1)))

    def drain_log(self):
        """Discrete changes the controllers made in C, into the Hybrid's history and values."""
        r, h = self.r, self.hybrid
        if r.log_len and h is not None:
            rows = self.log[:r.log_len].tolist()
            h.history.extend((row[0], tuple(row[1:])) for row in rows)
            h.d[:] = rows[-1][1:]
        r.log_len = 0

    def push_discrete(self):
        """The Hybrid's discrete values (after an event) into the driver's u."""
        if self.n_disc and self.hybrid is not None:
            self.u[self.n_in:self.n_in + self.n_disc] = self.hybrid.d


def _catch_sigint(lib) -> bool:
    """Let the driver catch SIGINT while it runs (Python's handler cannot run inside C); only
    in the main thread and only where Python handles SIGINT itself."""
    if threading.current_thread() is not threading.main_thread():
        return False
    if not callable(signal.getsignal(signal.SIGINT)):
        return False
    lib.bgc_catch_sigint(1)
    return True


def make_native_integrator(gc, library, prep):
    """An integrate_ode replacement (same signature and Outcome) that runs the native driver
    on the generated C `gc` compiled into `library`."""
    n_states = dict(gc.counts)["N_STATES"]

    def integrate(fun, jac, t0, y0, t_eval, breakpoints, method="Radau", rtol=1e-6, atol=1e-9,
                  max_step=None, first_step=None, progress=None, names=(), hybrid=None, timeout=None) -> Outcome:
        from .. import interrupts
        Y0 = np.full((len(y0), len(t_eval)), np.nan)
        if len(y0) == 0:
            return Outcome(t_eval, Y0, "success", "no states: the outputs are algebraic")
        audit = len(y0) == n_states + 2
        y = np.asarray(y0, dtype=float).copy()
        t = float(t0)
        # the samples at the start, as bgc's loop takes them
        changed = bool(hybrid.sample(t, y)) if hybrid else False
        nr = NativeRun(gc, library, prep, hybrid, audit, rtol, atol, max_step, t_eval, breakpoints)
        nr.r.tracking = int(changed)
        r, lib = nr.r, nr.lib
        integrate.solver_name = nr.solver_name
        out = Outcome(t_eval, Y0, "success", "the solver reached the end time")
        span = float(t_eval[-1]) - float(t_eval[0])
        if timeout:
            r.deadline = _time.monotonic() + timeout
        caught = False

        def finish(status, message, t_fail=math.nan):
            k = int(r.k)
            out.nfev, out.njev, out.steps, out.solvers = int(r.nfev), int(r.njev), int(r.nsteps), 1 + int(r.nrestarts)
            out.status, out.message, out.t_failed = status, message, t_fail
            out.t, out.y = t_eval[:k], nr.Y[:k].T.copy()
            return out

        try:
            if lib.bgc_start(r, t, nr.ffi.cast("double *", nr.ffi.from_buffer(y))) != 0:
                return finish("failed", f"CVODE could not be set up: {nr.ffi.string(r.message).decode()}", t)
            caught = _catch_sigint(lib)
            interrupts.hook("native")
            LAST_RUN.clear()
            driver_cpu = 0.0
            while True:
                if progress is not None:
                    r.t_pause = float(r.t) + span / 100
                c0 = _time.process_time()
                code = lib.bgc_advance(r)
                driver_cpu += _time.process_time() - c0
                LAST_RUN.update(driver_cpu=driver_cpu, steps=int(r.nsteps), restarts=int(r.nrestarts))
                nr.drain_log()
                t = float(r.t)
                if code == END:
                    if progress is not None:
                        progress(t)
                    return finish("success", "the solver reached the end time")
                if code in (PAUSE, LOG_FULL):
                    if progress is not None:
                        progress(t)
                    continue
                if code == ROOT:
                    te, ye = t, nr.y[:nr.m].copy()
                    for i in np.flatnonzero(nr.roots[:len(nr.events)]):
                        ye = hybrid.fire(int(i), te, ye)
                    if hybrid.n_events_fired > MAX_EVENTS:
                        return finish("failed", f"more than {MAX_EVENTS} events (chattering?) by t = {te:.9g}", te)
                    nr.push_discrete()
                    y = np.ascontiguousarray(ye, dtype=float)
                    lib.bgc_restart(r, te, nr.ffi.cast("double *", nr.ffi.from_buffer(y)))
                    if progress is not None:
                        progress(te)
                    continue
                msg = nr.ffi.string(r.message).decode(errors="replace")
                if code == INTERRUPT:
                    raise KeyboardInterrupt
                if code == TIMEOUT:
                    return finish("timeout", f"the wall-clock timeout of {timeout:g} s ran out at t = {t:.9g}", t)
                if code == NONFINITE:
                    yv = nr.y[:nr.m]
                    bad = [names[i] if i < len(names) else f"y[{i}]" for i in np.flatnonzero(~np.isfinite(yv))]
                    return finish("failed", f"the solution became NaN/inf near t = {t:.9g} in {', '.join(bad)}", t)
                if code == CTRL_FAIL:
                    return finish("failed", f"a controller update at t = {t:.9g} failed: {msg}", t)
                tf = float(r.t_fail) if math.isfinite(r.t_fail) else t
                return finish("failed", f"CVODE failed near t = {tf:.9g}: {msg}; "
                              f"state: {_describe(nr.y[:nr.m], names)}", tf)
        except KeyboardInterrupt:
            return finish("interrupted", f"interrupted by the user near t = {float(r.t):.9g}", float(r.t))
        finally:
            if caught:
                lib.bgc_catch_sigint(0)
                if lib.bgc_sigint_seen():
                    _deliver_sigint()
            lib.bgc_free(r)
    return integrate


def _deliver_sigint():
    """A SIGINT the driver caught, handed to Python's own handler (bgc.interrupts remembers it)."""
    try:
        signal.raise_signal(signal.SIGINT)
    except KeyboardInterrupt:
        pass
