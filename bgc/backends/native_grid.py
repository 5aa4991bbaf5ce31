"""The recorded variables of a native run, evaluated over the output grid by the generated C.

After a run bgc.results_select.build_signals asks the model module for its signals,
energies and powers on the whole output grid. The generated Python computes every signal
of the model as a numpy array and broadcasts each to the grid; for the four-wheel vehicle
(1748 signals, 3001 points) that is most of the time of a 30 s run outside CVODE. The
native backend hands build_signals this stand-in for the module instead: the same module,
except that these three functions loop over the grid in C (bgc_eval_grid in
cvode_driver.c) and return only the signals the scenario records.

Each function is first compared with the Python module at the grid's first, middle and last
points (the same tolerances as tests/unit/test_c_module.py: 1e-12 of the values' scale,
1e-9 with implicit blocks, NaN where Python has NaN); where it differs, or where the C
function fails at a point, that function falls back to the Python module for the run.
"""
from __future__ import annotations

import numpy as np


# (library, function, recorded names) -> whether C agreed with Python at the probe points: a
# later run of the same model in this process (a sweep, a Monte Carlo, a benchmark) skips the
# probe, which costs about as much as the Python function over a short grid
_verdicts: dict = {}


class GridModule:
    """prep.module with signals, energies and powers over a grid computed in C."""

    def __init__(self, module, gc, library, ffi, mlib, lib, record):
        # the module's names as plain attributes (every lookup of the run's hot Python paths
        # is then a dict hit, not a __getattr__ call), except the three computed here
        self.__dict__.update({k: v for k, v in vars(module).items()
                              if k not in ("signals", "energies", "powers") and not k.startswith("__")})
        self._module, self._gc, self._ffi, self._mlib, self._lib = module, gc, ffi, mlib, lib
        self._library = str(library)
        counts = dict(gc.counts)
        self._counts = counts
        self._blocks = "bgc_newton(" in gc.source   # implicit blocks: Newton's rounding, not the formula's
        wanted = set(record)
        self._signal_names = [s for s in module.SIGNALS if s in wanted]
        self.used_c: dict = {}     # function name -> True where C computed it (for tests)

    def __getattr__(self, name):
        return getattr(self._module, name)

    # -- the three functions build_signals (and the audit terms) call over a grid --
    def signals(self, t, X, U, p):
        got = self._over_grid("signals", self._counts.get("N_SIGNALS", 0), self._signal_names,
                              list(self._module.SIGNALS), t, X, U, p)
        return got if got is not None else self._module.signals(t, X, U, p)

    def energies(self, t, X, U, p):
        names = list(self._module.ENERGIES)
        got = self._over_grid("energies", self._counts.get("N_ENERGIES", 0), names, names, t, X, U, p)
        return got if got is not None else self._module.energies(t, X, U, p)

    def powers(self, t, X, U, p):
        names = list(self._module.SOURCES) + list(self._module.DISSIPATORS)
        got = self._over_grid("powers", self._counts.get("N_SOURCES", 0) + self._counts.get("N_DISSIPATORS", 0),
                              names, names, t, X, U, p)
        return got if got is not None else self._module.powers(t, X, U, p)

    # -- in C --
    def _over_grid(self, fname, size, wanted, order, t, X, U, p):
        """{name: values on the grid} for `wanted` (outputs of C's `fname`, in `order`), or None
        (Python computes it): C disagrees with Python at the probe points, or failed."""
        T = np.ascontiguousarray(np.atleast_1d(np.asarray(t, dtype=float)))
        k = len(T)
        # a single point (the audit's gross power at the start) is Python's to evaluate: a
        # verdict probed there alone (often all zeros) would not test C at all
        if k < 2 or size != len(order) or not wanted:
            return None
        nx, nu = len(self._module.STATES), self._counts.get("N_INPUTS", 0)
        Xc = np.ascontiguousarray(np.asarray(X, dtype=float).reshape(nx, k))
        Uc = np.ascontiguousarray(np.asarray(U, dtype=float).reshape(-1, k))
        if Uc.shape[0] != nu:
            return None
        index = {n: i for i, n in enumerate(order)}
        pick = np.array([index[n] for n in wanted], dtype=np.int32)
        P = np.ascontiguousarray(np.asarray(p if len(p) else [0.0], dtype=float))
        key = (self._library, fname, tuple(wanted))
        if key not in _verdicts:
            probe = np.unique([0, k // 2, k - 1])
            _verdicts[key] = self._agrees(fname, T[probe], Xc[:, probe], Uc[:, probe], p, P, pick, wanted)
        if not _verdicts[key]:
            return None
        out = self._eval(fname, T, Xc, Uc, P, pick)
        if out is None:
            return None
        self.used_c[fname] = True
        return dict(zip(wanted, out))

    def _eval(self, fname, T, Xc, Uc, P, pick):
        ffi, lib = self._ffi, self._lib
        T, Xc, Uc = (np.ascontiguousarray(a) for a in (T, Xc, Uc))
        k, nx, nu = len(T), Xc.shape[0], Uc.shape[0]
        out = np.empty((len(pick), k))
        ws = ffi.new("double[]", max(self._counts.get("N_WORK", 1), 1))
        getattr(self._mlib, f"{self._gc.name}_init_work")(ws)
        c = self._counts
        size = max(c.get("N_SIGNALS", 0), c.get("N_ENERGIES", 0), c.get("N_SOURCES", 0) + c.get("N_DISSIPATORS", 0), 1)

        def ptr(a, ctype="double"):
            return ffi.cast(ctype + " *", ffi.from_buffer(a)) if a.size else ffi.NULL

        failed = lib.bgc_eval_grid(ffi.addressof(self._mlib, f"{self._gc.name}_{fname}"), k, ptr(T), ptr(Xc), nx,
                                   ptr(Uc), nu, ptr(P), ws, ptr(pick, "int"), len(pick),
                                   ffi.new("double[]", max(nx, 1)), ffi.new("double[]", max(nu, 1)),
                                   ffi.new("double[]", size), ptr(out))
        return None if failed else out

    def _agrees(self, fname, T, Xc, Uc, p, P, pick, wanted) -> bool:
        got = self._eval(fname, T, Xc, Uc, P, pick)
        if got is None:
            return False
        try:
            with np.errstate(all="ignore"):
                ref = getattr(self._module, fname)(T, Xc, Uc, p)
            want = np.array([np.broadcast_to(np.asarray(ref[n], dtype=float), T.shape) for n in wanted])
        except (KeyError, ValueError, ZeroDivisionError, OverflowError, ArithmeticError):
            return False
        if not np.array_equal(np.isnan(got), np.isnan(want)):
            return False
        finite = np.isfinite(want)
        if not np.array_equal(finite, np.isfinite(got)):
            return False
        scale = np.max(np.abs(want[finite])) if finite.any() else 0.0
        rel = 1e-9 if self._blocks else 1e-12
        return bool(np.all(np.abs(got[finite] - want[finite]) <= rel * (np.abs(want[finite]) + scale)))
