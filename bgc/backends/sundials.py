"""`bgc simulate --backend c`: the generated C, compiled, integrated by SUNDIALS CVODE.

The scenario is prepared, recorded and written by bgc.simulate exactly as for the
default backend (prepare, Hybrid, run_prepared, build_signals); only the integrator
differs: CVODE (BDF, variable order 1-5) through scikit-sundae, with the generated
Jacobian, SUNDIALS' dense direct linear solver up to SPARSE_FROM unknowns and
SuperLU_MT with the CSC pattern above. It restarts at input breakpoints and controller samples and stops on
event guards (root finding in the event's direction), like bgc's own loop.
"""
from __future__ import annotations

import math
import time as _time

import numpy as np

from ..errors import UsageError
from ..simulate import MAX_EVENTS, Outcome, _describe, run_prepared

# unknowns from which the sparse direct solver (SuperLU_MT) is used: below, SUNDIALS' dense LU
# is faster (chains of 200 and 600 states: 0.12 s against 0.6 s, 0.58 s against 0.88 s)
SPARSE_FROM = 1000


def _require_sksundae():
    try:
        from sksundae.cvode import CVODE  # noqa: F401
    except ImportError:
        raise UsageError("--backend c needs scikit-sundae and cffi: pip install 'bgc[c]'") from None


def _require_cffi():
    # both integrators load the compiled model with cffi; without it the native driver would
    # fail only after building, with an ImportError
    try:
        import cffi  # noqa: F401
    except ImportError:
        raise UsageError("--backend c needs cffi (and scikit-sundae, or SUNDIALS' headers for the "
                         "native driver): pip install 'bgc[c]'") from None


def compiled_model(prep):
    """The CModel of a prepared scenario's model (generated C and library from the cache)."""
    from .c_build import CModel, build_library
    from .c_cache import load_generated_c
    gc = load_generated_c(prep.model_path, prep.model_sha256)
    return CModel(gc, build_library(gc))


class _Functions:
    """rhs, Jacobian and guards of the compiled model for CVODE, with u = inputs at t
    followed by the discrete values (which controllers and events change in place)."""

    def __init__(self, cm, prep, hybrid, audit: bool):
        ffi, lib, P = cm.ffi, cm.lib, cm.gc.name
        self.cm, self.ffi, self.n, self.audit = cm, ffi, cm.n, audit
        self.scalars = [s.scalar for s in prep.inputs]
        self.hybrid = hybrid
        self.u = np.zeros(max(cm.nu, 1))
        self.p = np.array(prep.params, dtype=float) if len(prep.params) else np.zeros(1)
        self.pw = np.zeros(2)
        c = cm.counts
        self.jv = np.zeros(max(c["JAC_NNZ"], 1))
        self.aj = np.zeros(max(2 * self.n, 1))
        self.g = np.zeros(max(c["N_EVENTS"], 1))
        ptr = lambda a: ffi.cast("double *", ffi.from_buffer(a))  # noqa: E731
        self._ptr = ptr
        self.up, self.pp, self.pwp = ptr(self.u), ptr(self.p), ptr(self.pw)
        self.jvp, self.ajp, self.gp = ptr(self.jv), ptr(self.aj), ptr(self.g)
        self.ws = cm.ws
        self.xb, self.dxb = np.zeros(max(self.n, 1)), np.zeros(max(self.n, 1))
        self.xp, self.dxp = ptr(self.xb), ptr(self.dxb)
        if self.n:
            self.dxb = self.dxb[:self.n]
        self.f_rhs = getattr(lib, f"{P}_rhs")
        self.f_jac = getattr(lib, f"{P}_jac")
        self.f_pow = getattr(lib, f"{P}_audit_powers")
        self.f_ajac = getattr(lib, f"{P}_audit_jac", None) if c["HAS_AUDIT_JAC"] else None
        self.f_guards = getattr(lib, f"{P}_event_guards")
        colptr, rowind = cm.jac_pattern
        cols = np.concatenate([np.full(colptr[j + 1] - colptr[j], j) for j in range(self.n)]) \
            if self.n else np.zeros(0, dtype=int)
        self.rows, self.cols = rowind, cols.astype(np.intp)
        self.failed = None
        self.nfev = self.njev = 0

    def set_u(self, t):
        k = 0
        for s in self.scalars:
            self.u[k] = s(t)
            k += 1
        if self.hybrid is not None:
            for v in self.hybrid.d:
                self.u[k] = v
                k += 1

    def rhs(self, t, y, yp):
        self.nfev += 1
        # copies into our own buffers (pointers cast once) cost less than casting
        # SUNDIALS' arrays on every call
        self.set_u(t)
        n = self.n
        self.xb[:] = y[:n]
        if self.f_rhs(t, self.xp, self.up, self.pp, self.ws, self.dxp):
            self.failed = f"a nonlinear algebraic loop did not converge at t = {t:.9g}"
            yp[:] = np.nan
            return
        if self.audit:
            self.f_pow(t, self.xp, self.up, self.pp, self.ws, self.pwp)
            yp[:n] = self.dxb
            yp[n:] = self.pw
        else:
            yp[:] = self.dxb

    def jac_dense(self, t, y, yp, JJ):
        self.njev += 1
        self.set_u(t)
        yptr = self.ffi.cast("double *", self.ffi.from_buffer(y))
        self.f_jac(t, yptr, self.up, self.pp, self.ws, self.jvp)
        JJ[:, :] = 0.0
        JJ[self.rows, self.cols] = self.jv[:len(self.rows)]
        if self.audit and self.f_ajac is not None:
            self.f_ajac(t, yptr, self.up, self.pp, self.ws, self.ajp)
            JJ[self.n:, :self.n] = self.aj[:2 * self.n].reshape(2, self.n)

    def sparse_pattern(self):
        m = self.n + (2 if self.audit else 0)
        S = np.zeros((m, m))
        S[self.rows, self.cols] = 1
        if self.audit and self.f_ajac is not None:
            S[self.n:, :self.n] = 1
        return S

    def jac_sparse_factory(self):
        """JJ in CSC order of sparse_pattern(): the model's entries per column, then the
        two audit rows."""
        S = self.sparse_pattern()
        m = S.shape[0]
        order = []          # for each CSC slot: ("j", k) model entry k, or ("a", i, j) audit entry
        colptr, rowind = self.cm.jac_pattern
        for j in range(m):
            for i in np.flatnonzero(S[:, j]):
                if i < self.n:
                    k = colptr[j] + int(np.flatnonzero(rowind[colptr[j]:colptr[j + 1]] == i)[0])
                    order.append(k)
                else:
                    order.append(-(1 + (i - self.n) * self.n + j))
        order = np.array(order, dtype=np.intp)
        model_slots = np.flatnonzero(order >= 0)
        model_idx = order[model_slots]
        audit_slots = np.flatnonzero(order < 0)
        audit_idx = -order[audit_slots] - 1

        def jac(t, y, yp, JJ):
            self.njev += 1
            self.set_u(t)
            yptr = self.ffi.cast("double *", self.ffi.from_buffer(y))
            self.f_jac(t, yptr, self.up, self.pp, self.ws, self.jvp)
            JJ[model_slots] = self.jv[model_idx]
            if audit_slots.size:
                self.f_ajac(t, yptr, self.up, self.pp, self.ws, self.ajp)
                JJ[audit_slots] = self.aj[audit_idx]
        return S, jac

    def guards(self, t, y, events):
        self.set_u(t)
        yptr = self.ffi.cast("double *", self.ffi.from_buffer(y))
        if self.f_guards(t, yptr, self.up, self.pp, self.ws, self.ffi.cast("double *", self.ffi.from_buffer(events))):
            events[:] = np.nan


def make_integrator(cm, prep):
    """An integrate_ode replacement (same signature and Outcome) that runs CVODE on `cm`."""
    from sksundae.cvode import CVODE

    def integrate(fun, jac, t0, y0, t_eval, breakpoints, method="Radau", rtol=1e-6, atol=1e-9,
                  max_step=None, first_step=None, progress=None, names=(), hybrid=None, timeout=None) -> Outcome:
        n = cm.n
        audit = len(y0) == n + 2
        F = _Functions(cm, prep, hybrid, audit)
        t_end = float(t_eval[-1])
        Y = np.full((len(y0), len(t_eval)), np.nan)
        out = Outcome(t_eval, Y, "success", "the solver reached the end time")
        if len(y0) == 0:
            return Outcome(t_eval, Y, "success", "no states: the outputs are algebraic")
        m = len(y0)
        atol_v = np.broadcast_to(np.asarray(atol, dtype=float), (m,)).copy()
        if not np.all(np.isfinite(atol_v)):
            atol_v[~np.isfinite(atol_v)] = 1e300  # audit integrals kept out of error control
        opts = dict(method="BDF", rtol=float(rtol), atol=atol_v, max_num_steps=100000)
        if max_step:
            opts["max_step"] = float(max_step)
        if cm.counts["HAS_JACOBIAN"] and cm.counts["JAC_NNZ"] and (not audit or F.f_ajac is not None):
            if m >= SPARSE_FROM:
                S, jacfn = F.jac_sparse_factory()
                opts.update(linsolver="sparse", sparsity=S, jacfn=jacfn)
            else:
                opts.update(linsolver="dense", jacfn=F.jac_dense)
        events = tuple(hybrid.events) if hybrid else ()
        if events:
            def eventsfn(t, y, ev):  # a plain function: sksundae reads attributes from it
                F.guards(t, y, ev)
            eventsfn.terminal = [True] * len(events)
            eventsfn.direction = [int(e[1]) for e in events]
            opts.update(eventsfn=eventsfn, num_events=len(events))
        import warnings
        with warnings.catch_warnings():  # sksundae notes that our jacfn replaces its own sparse estimate
            warnings.filterwarnings("ignore", message="Custom sparse Jacobian approximation")
            solver = CVODE(F.rhs, **opts)
        samples = sorted(hybrid.samples) if hybrid else []
        cuts = sorted({float(b) for b in list(breakpoints) + samples if t0 < b < t_end}) + [t_end]
        input_breaks = {float(b) for b in breakpoints}
        k = 0
        t, y = float(t0), np.asarray(y0, dtype=float).copy()
        if hybrid:
            hybrid.sample(t, y)
        if t_eval[0] <= t0:
            Y[:, 0] = y
            k = 1

        def finish(status, message, t_fail=math.nan):
            out.nfev, out.njev = F.nfev, F.njev
            out.status, out.message, out.t_failed = status, message, t_fail
            out.t, out.y = t_eval[:k], Y[:, :k]
            return out

        deadline = _time.monotonic() + timeout if timeout else None

        def out_of_time(t_now):
            return deadline is not None and _time.monotonic() > deadline

        def timed_out(t_now):
            return finish("timeout", f"the wall-clock timeout of {timeout:g} s ran out at t = {t_now:.9g}", t_now)

        def failure(r):
            tf = float(r.t)
            return finish("failed", f"CVODE failed near t = {tf:.9g}: {F.failed or r.message}; "
                          f"state: {_describe(np.asarray(r.y), names)}", tf)

        if not (hybrid and hybrid.samples):
            # no controller: one solve per stretch between input breakpoints (the fastest path
            # through scikit-sundae), restarted after each event
            ci = 0
            while ci < len(cuts):
                seg_end = cuts[ci]
                if seg_end <= t:
                    ci += 1
                    continue
                if out_of_time(t):
                    return timed_out(t)
                tiny = 1e-12 * max(1.0, abs(seg_end))
                rest = t_eval[k:]
                inside = rest[(rest > t + tiny) & (rest < seg_end - tiny)]
                tspan = np.concatenate([[t], inside, [seg_end]])
                try:
                    sol = solver.solve(tspan, y)
                except KeyboardInterrupt:
                    return finish("interrupted", f"interrupted by the user near t = {t:.9g}", t)
                out.steps += len(sol.t) - 1
                ts, ys = np.asarray(sol.t), np.asarray(sol.y)
                hit_event = bool(events) and sol.status == 2  # CV_ROOT_RETURN: a terminal event
                # the requested output times come first, in order (an event row is appended last)
                reached = len(ts) - 1 - (1 if hit_event else 0)
                num = max(0, min(len(inside), reached))
                Y[:, k:k + num] = ys[1:1 + num].T
                k += num
                if F.failed or not sol.success:
                    tf = float(ts[-1]) if len(ts) else t
                    return finish("failed", f"CVODE failed near t = {tf:.9g}: {F.failed or sol.message}; "
                                  f"state: {_describe(ys[-1], names) if len(ys) else '?'}", tf)
                if not np.all(np.isfinite(ys[-1])):
                    bad = [names[i] if i < len(names) else f"y[{i}]" for i in np.flatnonzero(~np.isfinite(ys[-1]))]
                    return finish("failed", f"the solution became NaN/inf near t = {ts[-1]:.9g} in {', '.join(bad)}",
                                  float(ts[-1]))
                if not hit_event and k < len(t_eval) and abs(t_eval[k] - seg_end) <= tiny:
                    Y[:, k] = ys[-1]
                    k += 1
                if hit_event:
                    te, ye = float(sol.t_events[-1]), np.array(sol.y_events[-1], dtype=float)
                    if k < len(t_eval) and abs(t_eval[k] - te) <= 1e-12 * max(1.0, abs(te)):
                        Y[:, k] = ye  # the value reached, before the event's changes (as bgc's loop records)
                        k += 1
                    fired = np.flatnonzero(np.asarray(sol.i_events[-1]))
                    for i in fired:
                        ye = hybrid.fire(int(i), te, ye)
                    if hybrid.n_events_fired > MAX_EVENTS:
                        return finish("failed", f"more than {MAX_EVENTS} events (chattering?) by t = {te:.9g}", te)
                    t, y = te, ye
                    continue
                t, y = float(seg_end), ys[-1].copy()
                if progress is not None:
                    progress(t)
                if hybrid:
                    try:
                        hybrid.sample(t, y)
                    except (ValueError, ZeroDivisionError, OverflowError, ArithmeticError) as exc:
                        return finish("failed", f"a controller update at t = {t:.9g} failed: {type(exc).__name__}: {exc}",
                                      t)
                ci += 1
            return finish("success", "the solver reached the end time")

        # with controllers: one CVODE run, stepped output by output and re-initialised only
        # where the solution or its right-hand side jumps: input breakpoints, events, and
        # samples that change a discrete value
        solver.init_step(t, y)
        ci = 0
        while ci < len(cuts):
            seg_end = cuts[ci]
            if seg_end <= t:
                ci += 1
                continue
            tiny = 1e-12 * max(1.0, abs(seg_end))
            event = None
            try:
                while True:
                    target = t_eval[k] if k < len(t_eval) and t_eval[k] < seg_end - tiny else seg_end
                    r = solver.step(float(target), tstop=float(seg_end))
                    out.steps += 1
                    if out_of_time(float(r.t)):
                        return timed_out(float(r.t))
                    if F.failed or not r.success:
                        return failure(r)
                    if not np.all(np.isfinite(r.y)):
                        bad = [names[i] if i < len(names) else f"y[{i}]" for i in np.flatnonzero(~np.isfinite(r.y))]
                        return finish("failed", f"the solution became NaN/inf near t = {float(r.t):.9g} in "
                                      f"{', '.join(bad)}", float(r.t))
                    if events and r.status == 2:  # CV_ROOT_RETURN: an event guard crossed
                        event = r
                        break
                    if target == seg_end:
                        break
                    Y[:, k] = r.y
                    k += 1
                    if progress is not None and k % 1000 == 0:
                        progress(float(r.t))
            except KeyboardInterrupt:
                return finish("interrupted", f"interrupted by the user near t = {t:.9g}", t)
            if event is not None:
                te, ye = float(event.t), np.array(event.y, dtype=float)
                if k < len(t_eval) and abs(t_eval[k] - te) <= 1e-12 * max(1.0, abs(te)):
                    Y[:, k] = ye  # the value reached, before the event's changes (as bgc's loop records)
                    k += 1
                for i in np.flatnonzero(np.asarray(event.i_events[-1])):
                    ye = hybrid.fire(int(i), te, ye)
                if hybrid.n_events_fired > MAX_EVENTS:
                    return finish("failed", f"more than {MAX_EVENTS} events (chattering?) by t = {te:.9g}", te)
                t, y = te, ye
                solver.init_step(t, y)
                continue
            t, y = float(seg_end), np.array(r.y, dtype=float)
            if k < len(t_eval) and abs(t_eval[k] - seg_end) <= tiny:
                Y[:, k] = y
                k += 1
            if progress is not None:
                progress(t)
            restart = seg_end in input_breaks
            if hybrid:
                before = list(hybrid.d)
                try:
                    hybrid.sample(t, y)
                except (ValueError, ZeroDivisionError, OverflowError, ArithmeticError) as exc:
                    return finish("failed", f"a controller update at t = {t:.9g} failed: {type(exc).__name__}: {exc}",
                                  t)
                restart = restart or hybrid.d != before
            if restart:
                solver.init_step(t, y)
            ci += 1
        return finish("success", "the solver reached the end time")
    return integrate


_compiled_memo: dict = {}


def _compiled(prep):
    """(GeneratedC, library path) of a prepared scenario's model; remembered per process while
    the library exists (a 1 ms controller run is over in tens of milliseconds: looking up the
    cache entry, hashing and searching PATH for the compiler again would be a tenth of it)."""
    import os
    from .c_build import build_library, c_cache_dir
    from .c_cache import load_generated_c
    key = (str(prep.model_path), prep.model_sha256, str(c_cache_dir()), os.environ.get("CC"), os.environ.get("PATH"))
    hit = _compiled_memo.get(key)
    if hit is not None and hit[1].exists():
        return hit
    gc = load_generated_c(prep.model_path, prep.model_sha256)
    hit = _compiled_memo[key] = (gc, build_library(gc))
    return hit


INTEGRATORS = ("auto", "native", "scikit-sundae")
_notes_shown: set = set()


def choose_integrator(requested: str | None = None) -> tuple[str, str | None]:
    """(integrator, why the native driver is not used or None): the native CVODE driver when
    SUNDIALS' headers and libraries are found, else scikit-sundae. `requested` (or
    $BGC_C_INTEGRATOR): auto, native or scikit-sundae."""
    import os
    from .native import NoSundials, driver_library
    want = requested or os.environ.get("BGC_C_INTEGRATOR") or "auto"
    if want not in INTEGRATORS:
        raise UsageError(f"BGC_C_INTEGRATOR must be one of {', '.join(INTEGRATORS)}, got '{want}'")
    if want == "scikit-sundae":
        return want, "scikit-sundae was asked for"
    try:
        driver_library()
        return "native", None
    except NoSundials as exc:
        if want == "native":
            raise
        return "scikit-sundae", str(exc).split("\n")[0]


def run_prepared_c(prep, progress=None, timeout=None, integrator: str | None = None):
    """run_prepared with the compiled model and CVODE; returns (SimulationResult, Outcome).

    `integrator`: "native" (bgc's C driver: the whole run in C), "scikit-sundae" (CVODE
    through scikit-sundae, calling the compiled functions from Python) or "auto" (native
    when it can be built)."""
    import sys
    _require_cffi()
    gc, library = _compiled(prep)
    which, why = choose_integrator(integrator)
    if which == "native":
        import dataclasses
        from . import native
        integrate = native.make_native_integrator(gc, library, prep)
        # the recorded variables over the output grid are computed by the C as well
        run = dataclasses.replace(prep, module=native.grid_module(gc, library, prep)) if native.GRID_IN_C else prep
        result, outcome = run_prepared(run, progress, timeout, integrator=integrate)
        result.provenance["solver"] = getattr(integrate, "solver_name", "CVODE (BDF, SUNDIALS, native driver)")
    else:
        _require_sksundae()
        if why and why not in _notes_shown and (integrator or "auto") == "auto":
            _notes_shown.add(why)
            print(f"note: --backend c runs CVODE through scikit-sundae: {why}", file=sys.stderr)
        from .c_build import CModel
        cm = CModel(gc, library)
        result, outcome = run_prepared(prep, progress, timeout, integrator=make_integrator(cm, prep))
        result.provenance["solver"] = "CVODE (BDF, SUNDIALS via scikit-sundae)"
    result.provenance["backend"] = "c"
    return result, outcome
