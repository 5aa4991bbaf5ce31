"""Expression inputs of a scenario as C functions of t, for the native CVODE driver.

The expression is parsed again by bgc's own parser (bgc.expr.parse_expression, as
bgc.inputs.make_signal does: the validated tree, never the user's text), its parameters
replaced by their values, and printed by bgc's C printer. One small shared library per set
of expressions, compiled once per content hash; the driver calls its functions through
pointers. Anything that cannot be printed stays with the Python callback.
"""
from __future__ import annotations

import hashlib
from functools import lru_cache
from pathlib import Path

import sympy as sp


def expression_c(text: str, parameters: dict[str, float]) -> str | None:
    """C99 code of an input expression in t, or None when it cannot be compiled."""
    from ..codegen.c_printer import c_code
    from ..expr import DictNamespace, parse_expression
    from ..naming import TIME, sym
    ns = DictNamespace({"t": TIME, **{p: sym(p) for p in parameters}})
    expr, diags = parse_expression(text, ns, None, subject="input")
    if expr is None or any(d.is_error for d in diags):
        return None
    expr = expr.xreplace({sym(p): sp.Float(v) for p, v in parameters.items()})
    if expr.free_symbols - {TIME} or expr.atoms(sp.Function) - expr.atoms(sp.sign, sp.Heaviside, *_MATH):
        return None
    try:
        return c_code(sp.Float(expr) if expr.is_number else expr)
    except Exception:  # noqa: BLE001 - a construct the printer lacks: the callback evaluates it
        return None


# functions <math.h> has under the names sympy's C99 printer uses
_MATH = (sp.sin, sp.cos, sp.tan, sp.asin, sp.acos, sp.atan, sp.atan2, sp.sinh, sp.cosh, sp.tanh,
         sp.asinh, sp.acosh, sp.atanh, sp.exp, sp.log, sp.Abs, sp.floor, sp.ceiling, sp.Min, sp.Max,
         sp.Piecewise)

HELPERS = {
    "bgc_sign(": "static double bgc_sign(double v) { return (double)(v > 0) - (double)(v < 0); }",
    "bgc_heaviside(": "static double bgc_heaviside(double v, double h0) { return v > 0 ? 1.0 : (v < 0 ? 0.0 : h0); }",
}


def inputs_source(codes: list[str]) -> str:
    """One C file with `double bgc_input_K(double t)` for each code."""
    body = [f"double bgc_input_{k}(double t) {{ (void)t; return {code}; }}" for k, code in enumerate(codes)]
    text = "\n".join(body)
    helpers = [h for key, h in HELPERS.items() if key in text]
    return "/* scenario inputs for bgc's native CVODE driver (generated) */\n#include <math.h>\n" + \
        "\n".join(helpers + body) + "\n"


@lru_cache(maxsize=64)
def inputs_library(source: str, cc: str, cache: str) -> Path:
    from .c_build import CFLAGS, compile_shared, compiler_identity
    key = hashlib.sha256("\0".join([source, compiler_identity(cc), *CFLAGS]).encode()).hexdigest()[:20]
    target = Path(cache) / f"bgc_inputs_{key}.so"
    if not target.exists():
        compile_shared({"inputs.c": source}, target, cc)
    return target


@lru_cache(maxsize=64)
def _open(library: str, count: int):
    import cffi
    ffi = cffi.FFI()
    ffi.cdef("\n".join(f"double bgc_input_{k}(double t);" for k in range(count)))
    return ffi, ffi.dlopen(library)


def compiled_inputs(codes: list[str]) -> list[int]:
    """Addresses of the compiled functions of `codes` (kept loaded for the process)."""
    from .c_build import c_cache_dir, find_compiler
    lib_path = inputs_library(inputs_source(codes), find_compiler(), str(c_cache_dir()))
    ffi, lib = _open(str(lib_path), len(codes))
    return [int(ffi.cast("uintptr_t", ffi.addressof(lib, f"bgc_input_{k}"))) for k in range(len(codes))]
