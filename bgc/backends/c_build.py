"""Generated C compiled into a shared library, cached by content hash, loaded with cffi.

Key: SHA-256 of the generated header and source, the compiler's identity and the
flags. Location: <bgc cache dir>/c (see bgc.codegen.cache.cache_dir). The library
is loaded in cffi's ABI mode (dlopen), so no Python headers are needed to build it.
"""
from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
from functools import lru_cache
from pathlib import Path

import numpy as np

from ..codegen.c_module import GeneratedC
from ..errors import UsageError

CFLAGS = ("-std=c99", "-O2", "-fPIC")
STRICT = ("-Wall", "-Wextra", "-Werror")


class NoCompiler(UsageError):
    """No C compiler found (the compiled backend and FMU export need one)."""


def find_compiler(cc: str | None = None) -> str:
    """The C compiler to use: `cc`, else $CC, else cc, gcc or clang on PATH."""
    for cand in ([cc] if cc else []) + ([os.environ["CC"]] if os.environ.get("CC") else []) + ["cc", "gcc", "clang"]:
        path = shutil.which(cand)
        if path:
            return path
    raise NoCompiler("no C compiler found (looked for $CC, cc, gcc and clang on PATH); "
                     "install one (e.g. `apt-get install gcc`) or use the default Python backend")


@lru_cache(maxsize=None)
def compiler_identity(cc: str) -> str:
    try:
        out = subprocess.run([cc, "--version"], capture_output=True, text=True, timeout=30).stdout
    except (OSError, subprocess.SubprocessError):
        out = ""
    return cc + "\n" + out.split("\n")[0]


def c_cache_dir() -> Path:
    from ..codegen.cache import cache_dir
    return cache_dir() / "c"


def compile_shared(sources: dict[str, str], output: Path, cc: str, flags=(), libs=("-lm",)) -> None:
    """Write `sources` (file name -> text) into a temporary folder and link the .c files
    into the shared library `output` (written atomically)."""
    output.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as d:
        for name, text in sources.items():
            (Path(d) / name).write_text(text, encoding="utf-8")
        tmp = Path(d) / ("lib" + output.name)
        cfiles = [str(Path(d) / n) for n in sources if n.endswith(".c")]
        cmd = [cc, *CFLAGS, *flags, "-shared", "-o", str(tmp), *cfiles, *libs]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError(f"C compiler failed ({' '.join(cmd[:1] + list(CFLAGS) + list(flags))}):\n"
                               + r.stderr[-4000:])
        fd, part = tempfile.mkstemp(dir=output.parent, suffix=".part")
        os.close(fd)
        shutil.copyfile(tmp, part)
        os.replace(part, output)


def build_library(gc: GeneratedC, cc: str | None = None, flags=(), use_cache: bool = True,
                  folder: Path | None = None) -> Path:
    """The shared library of a generated model, compiled once per content hash."""
    cc = find_compiler(cc)
    key = hashlib.sha256("\0".join([gc.sha256, compiler_identity(cc), *CFLAGS, *flags]).encode()).hexdigest()[:20]
    target = (folder or c_cache_dir()) / f"{gc.name}_{key}.so"
    if use_cache and target.exists():
        return target
    compile_shared({f"{gc.name}.c": gc.source, f"{gc.name}.h": gc.header}, target, cc, flags)
    return target


@lru_cache(maxsize=64)
def _open(declarations: str, library: str):
    """cffi's (FFI, library) for a built library, once per process (parsing the
    declarations costs tens of milliseconds)."""
    import cffi
    ffi = cffi.FFI()
    ffi.cdef(declarations)
    return ffi, ffi.dlopen(library)


class CModel:
    """A compiled model: numpy-friendly calls of the generated C functions.

    Each instance owns its workspace (the implicit blocks' Newton guesses)."""

    def __init__(self, gc: GeneratedC, library: Path):
        self.gc = gc
        self.ffi, self.lib = _open(gc.declarations, str(library))
        c = dict(gc.counts)
        self.n, self.nu, self.np = c["N_STATES"], c["N_INPUTS"], c["N_PARAMETERS"]
        self.counts = c
        self.ws = self.ffi.new("double[]", c["N_WORK"])
        getattr(self.lib, f"{gc.name}_init_work")(self.ws)
        self._fn = {}

    def fn(self, name: str):
        f = self._fn.get(name)
        if f is None:
            f = self._fn[name] = getattr(self.lib, f"{self.gc.name}_{name}")
        return f

    def _ptr(self, a):
        a = np.ascontiguousarray(a, dtype=float)
        return a, self.ffi.cast("double *", self.ffi.from_buffer(a)) if a.size else self.ffi.NULL

    def call(self, name: str, size: int, t, x, u, p, k: int | None = None) -> np.ndarray:
        out = np.empty(max(size, 1))
        xa, xp = self._ptr(x)
        ua, up = self._ptr(u)
        pa, pp = self._ptr(p)
        op = self.ffi.cast("double *", self.ffi.from_buffer(out))
        args = (float(t), xp, up, pp, self.ws, op)
        rc = self.fn(name)(k, *args) if k is not None else self.fn(name)(*args)
        if rc != 0:
            raise ArithmeticError(f"{self.gc.name}_{name}: a nonlinear algebraic loop did not converge")
        return out[:size]

    def rhs(self, t, x, u, p):
        return self.call("rhs", self.n, t, x, u, p)

    def jac_values(self, t, x, u, p):
        return self.call("jac", self.counts["JAC_NNZ"], t, x, u, p)

    @property
    def jac_pattern(self) -> tuple[np.ndarray, np.ndarray]:
        """(colptr, rowind) of the CSC Jacobian."""
        from ..codegen.c_module import csc_pattern
        return csc_pattern(self.gc)

    def jac(self, t, x, u, p):
        J = np.zeros((self.n, self.n))
        colptr, rowind = self.jac_pattern
        v = self.jac_values(t, x, u, p)
        for j in range(self.n):
            J[rowind[colptr[j]:colptr[j + 1]], j] = v[colptr[j]:colptr[j + 1]]
        return J

    def signals(self, t, x, u, p):
        return self.call("signals", self.counts["N_SIGNALS"], t, x, u, p)

    def energies(self, t, x, u, p):
        return self.call("energies", self.counts["N_ENERGIES"], t, x, u, p)

    def powers(self, t, x, u, p):
        return self.call("powers", self.counts["N_SOURCES"] + self.counts["N_DISSIPATORS"], t, x, u, p)

    def audit_powers(self, t, x, u, p):
        return self.call("audit_powers", 2, t, x, u, p)

    def audit_jac(self, t, x, u, p):
        return self.call("audit_jac", 2 * self.n, t, x, u, p).reshape(2, self.n)

    def event_guards(self, t, x, u, p):
        return self.call("event_guards", self.counts["N_EVENTS"], t, x, u, p)

    def update(self, k, size, t, x, u, p):
        return self.call("update", size, t, x, u, p, k=k)

    def event(self, k, size, t, x, u, p):
        return self.call("event", size, t, x, u, p, k=k)
