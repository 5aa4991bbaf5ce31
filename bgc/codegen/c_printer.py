"""sympy → C99 expression text for generated C (sympy's C99 printer, extended for bgc).

Extensions: lookup tables (Interp1/Interp2 and their slopes) print as calls of the
generated table routines, sign as bgc_sign, derivatives of distributions as 0,
Heaviside as bgc_heaviside, Piecewise as a one-line chain of conditional
expressions, and model names as C identifiers (see `c_name`).
"""
from __future__ import annotations

import math
from functools import lru_cache

import sympy as sp
from sympy.printing.c import C99CodePrinter

from ..naming import py_name

# identifiers a model name must not shadow in generated C: keywords, <math.h>, our helpers
C_RESERVED = frozenset("""
auto break case char const continue default do double else enum extern float for goto if inline int long
register restrict return short signed sizeof static struct switch typedef union unsigned void volatile while
_Bool _Complex _Imaginary bool true false NULL
acos asin atan atan2 cos sin tan acosh asinh atanh cosh sinh tanh exp exp2 expm1 frexp ilogb ldexp log log10
log1p log2 logb modf scalbn scalbln cbrt fabs hypot pow sqrt erf erfc lgamma tgamma ceil floor nearbyint rint
lrint llrint round lround llround trunc fmod remainder remquo copysign nan nextafter nexttoward fdim fmax fmin
fma isfinite isinf isnan isnormal signbit fpclassify INFINITY NAN HUGE_VAL M_PI memset memcpy
""".split())


def c_name(name: str) -> str:
    """A C identifier for a (possibly dotted) model name: body.p -> body__p; names that
    are C keywords or <math.h> functions get a trailing underscore (exp -> exp_)."""
    ident = py_name(name)
    if ident in C_RESERVED or ident.startswith("bgc_"):
        ident += "_"
    return ident


class BgcCPrinter(C99CodePrinter):
    def _print_Symbol(self, expr):
        return c_name(expr.name)

    def _print_Interp1(self, expr):
        return f"bgc_table{int(expr.args[1])}({self._print(expr.args[0])})"

    def _print_Interp1Slope(self, expr):
        return f"bgc_dtable{int(expr.args[1])}({self._print(expr.args[0])})"

    def _print_Interp2(self, expr):
        x, y, k = expr.args
        return f"bgc_table{int(k)}({self._print(x)}, {self._print(y)}, 0)"

    def _print_Interp2Slope(self, expr):
        x, y, k, d = expr.args
        return f"bgc_table{int(k)}({self._print(x)}, {self._print(y)}, {int(d)})"

    def _print_sign(self, expr):
        return f"bgc_sign({self._print(expr.args[0])})"

    def _print_DiracDelta(self, expr):
        return "0.0"  # derivative of sign/abs/Heaviside: zero almost everywhere

    def _print_Heaviside(self, expr):
        h0 = expr.args[1] if len(expr.args) > 1 else sp.Rational(1, 2)
        return f"bgc_heaviside({self._print(expr.args[0])}, {self._print(sp.Float(h0))})"

    def _print_Piecewise(self, expr):
        # one line: (c1 ? e1 : (c2 ? e2 : e3)); conditions are evaluated lazily as in Python
        *head, (last, cond) = expr.args
        text = f"({self._print(last)})" if cond == sp.true else \
            f"(({self._print(cond)}) ? ({self._print(last)}) : (NAN))"
        for e, c in reversed(head):
            text = f"(({self._print(c)}) ? ({self._print(e)}) : {text})"
        return text

    # constants as double literals (the values Python's math module uses), not M_PI macros,
    # which strict C99 does not define
    def _print_Pi(self, expr):
        return repr(math.pi)

    def _print_Exp1(self, expr):
        return repr(math.e)

    def _print_BooleanTrue(self, expr):
        return "1"

    def _print_BooleanFalse(self, expr):
        return "0"


_printer = BgcCPrinter({"order": "none", "math_macros": {}})


@lru_cache(maxsize=200_000)
def c_code(expr: sp.Expr) -> str:
    return _printer.doprint(expr)
