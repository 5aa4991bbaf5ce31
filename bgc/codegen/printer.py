"""sympy → Python expression text, with model names mapped to identifiers.

Two dialects: `scalar` (math module, for the right-hand side called once per
solver step with plain floats) and `vector` (numpy, for evaluating recorded
signals over a whole time grid at once).

The shapes bgc emits (sums, products, powers, symbols, numbers and the usual
one-argument functions) are printed by a direct walk (`_Fast`), several times
faster than sympy's generic printer, which stays the fallback for everything
else (Piecewise, min/max, relations, tables). Long sums are printed as nested
partial sums of at most CHUNK terms: CPython's compiler recurses once per `+`
of a flat chain and fails between 1 000 and 3 000 terms.
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import PythonCodePrinter

from ..naming import py_name

CHUNK = 32          # terms per partial sum: nesting depth CHUNK · log_CHUNK(terms)

_ATOM, _POW, _MUL, _ADD = 4, 3, 2, 1   # binding strength of the printed text

_FUNCS = {sp.sin: "sin", sp.cos: "cos", sp.tan: "tan", sp.asin: "asin", sp.acos: "acos", sp.atan: "atan",
          sp.sinh: "sinh", sp.cosh: "cosh", sp.tanh: "tanh", sp.exp: "exp", sp.log: "log"}
_NUMPY_NAMES = {"asin": "arcsin", "acos": "arccos", "atan": "arctan"}


class _Tables:
    """Lookup tables print as calls of the generated routines _table<k> (scalar) / _vtable<k>."""

    prefix = ""

    def _print_Interp1(self, expr):
        return f"_{self.prefix}table{int(expr.args[1])}({self._print(expr.args[0])})"

    def _print_Interp1Slope(self, expr):
        return f"_{self.prefix}dtable{int(expr.args[1])}({self._print(expr.args[0])})"

    def _print_Interp2(self, expr):
        x, y, k = expr.args
        return f"_{self.prefix}table{int(k)}({self._print(x)}, {self._print(y)})"

    def _print_Interp2Slope(self, expr):
        x, y, k, d = expr.args
        return f"_{self.prefix}table{int(k)}({self._print(x)}, {self._print(y)}, {int(d)})"


class _Distributions:
    """Derivatives of sign/abs/Heaviside: zero almost everywhere (solvers need finite values)."""

    def _print_DiracDelta(self, expr):
        return "0.0"


class _Fast:
    """Direct printing of sums, products, powers, symbols, numbers and elementary functions.

    `module` is the prefix of elementary functions (math or numpy), `sign` the name of the
    sign function. Anything else goes back to the sympy printer this class is mixed into.
    """

    module = "math"
    sign = "_sign"

    def _print(self, expr, **kw):
        return self._code(expr)[0]

    def _code(self, e) -> tuple[str, int]:
        if not isinstance(e, sp.Basic):
            return super()._print(e), _ATOM
        if e.is_Symbol:
            return py_name(e.name), _ATOM
        if e.is_Number:
            return self._number(e)
        if e.is_Add:
            return self._add(e), _ADD
        if e.is_Mul:
            return self._mul(e)
        if e.is_Pow:
            return self._pow(e)
        f = type(e)
        if f in _FUNCS:
            name = _FUNCS[f]
            if self.module == "numpy":
                name = _NUMPY_NAMES.get(name, name)
            if len(e.args) == 1:
                return f"{self.module}.{name}({self._code(e.args[0])[0]})", _ATOM
        elif f is sp.Abs:
            return f"abs({self._code(e.args[0])[0]})", _ATOM
        elif f is sp.sign:
            return f"{self.sign}({self._code(e.args[0])[0]})", _ATOM
        elif e is sp.pi:
            return f"{self.module}.pi", _ATOM
        elif e is sp.E:
            return f"{self.module}.e", _ATOM
        # fallback: sympy's own printer for this node (its children come back here); weakest
        # binding, so that an operator around it parenthesises it
        return super()._print(e), _ADD

    def _number(self, e) -> tuple[str, int]:
        if e.is_Integer:
            v = int(e)
            return str(v), (_ATOM if v >= 0 else _ADD)
        if e.is_Rational:
            return f"{e.p}/{e.q}", _MUL - (1 if e.p < 0 else 0)
        if e.is_Float:
            v = float(e)
            if v != v or v in (float("inf"), float("-inf")):
                return super()._print(e), _ADD
            return repr(v), (_ATOM if v >= 0 else _ADD)
        return super()._print(e), _ADD

    def _wrap(self, e, above: int) -> str:
        text, strength = self._code(e)
        return text if strength > above else f"({text})"

    def _add(self, e) -> str:
        terms = list(e.args)
        if len(terms) > CHUNK:  # nested partial sums (see the module docstring)
            size = CHUNK
            while len(terms) > size * CHUNK:
                size *= CHUNK
            return " + ".join(f"({self._add(sp.Add(*terms[k:k + size], evaluate=False))})"
                              if len(terms[k:k + size]) > 1 else self._wrap(terms[k], _ADD)
                              for k in range(0, len(terms), size))
        out = []
        for k, t in enumerate(terms):
            neg = False
            if t.is_Mul and t.args[0].is_Number and t.args[0].is_negative:
                neg, t = True, -t
            elif t.is_Number and t.is_negative:
                neg, t = True, -t
            text, strength = self._code(t)
            if k == 0:
                out.append(("-" if neg else "") + (text if not neg or strength >= _MUL else f"({text})"))
            else:
                out.append((" - " if neg else " + ") + (text if not neg or strength > _ADD else f"({text})"))
        return "".join(out)

    def _mul(self, e) -> tuple[str, int]:
        c, rest = e.as_coeff_Mul()
        num, den = [], []
        for f in (rest.args if rest.is_Mul else (rest,)):
            if f.is_Pow and f.exp.is_Rational and f.exp.is_negative:
                den.append(f.base if f.exp == -1 else sp.Pow(f.base, -f.exp, evaluate=False))
            else:
                num.append(f)
        sign = ""
        if c.is_negative:
            sign, c = "-", -c
        parts = [] if c == 1 else [f"({c.p}/{c.q})" if c.is_Rational and not c.is_Integer
                                          else self._wrap(c, _MUL - 1)]
        parts += [self._wrap(f, _MUL - 1) if not (f.is_Number) else self._wrap(f, _MUL) for f in num]
        text = "*".join(parts) if parts else "1"
        if den:
            if len(den) == 1:
                text += "/" + self._wrap(den[0], _MUL)
            else:
                text += "/(" + "*".join(self._wrap(f, _MUL - 1) for f in den) + ")"
        return sign + text, (_ADD if sign else _MUL)

    def _pow(self, e) -> tuple[str, int]:
        b, x = e.base, e.exp
        if x == sp.S.Half:
            return f"{self.module}.sqrt({self._code(b)[0]})", _ATOM
        if x.is_Rational and x.is_negative:
            if x == -1:
                return "1/" + self._wrap(b, _MUL), _MUL
            return "1/" + self._wrap(sp.Pow(b, -x, evaluate=False), _MUL), _MUL
        if b is sp.E:
            return f"{self.module}.exp({self._code(x)[0]})", _ATOM
        base = self._wrap(b, _POW)
        if x.is_Integer:
            return f"{base}**{int(x)}", _POW
        if x.is_Rational:
            return f"{base}**({x.p}/{x.q})", _POW
        return f"{base}**{self._wrap(x, _POW - 1) if not x.is_Number else self._wrap(x, _POW)}", _POW


class ScalarPrinter(_Fast, _Distributions, _Tables, PythonCodePrinter):
    def _print_Symbol(self, expr):
        return py_name(expr.name)

    def _print_sign(self, expr):
        a = self._print(expr.args[0])
        return f"_sign({a})"


class VectorPrinter(_Fast, _Distributions, _Tables, NumPyPrinter):
    prefix = "v"
    module = "numpy"
    sign = "numpy.sign"

    def __init__(self, settings=None):
        super().__init__({"fully_qualified_modules": True, "order": "none", **(settings or {})})

    def _print_Symbol(self, expr):
        return py_name(expr.name)

    # sympy prints `a | b` as numpy.logical_or.reduce((a, b)), which fails when one operand
    # is a scalar (a parameter test) and the other an array over the time grid: nest the
    # binary ufunc, which broadcasts
    def _print_Or(self, expr):
        return self._nested_logical("numpy.logical_or", expr.args)

    def _print_And(self, expr):
        return self._nested_logical("numpy.logical_and", expr.args)

    def _nested_logical(self, ufunc, args):
        text = self._print(args[-1])
        for a in reversed(args[:-1]):
            text = f"{ufunc}({self._print(a)}, {text})"
        return text


# order="none": keep sympy's internal term order instead of sorting every sum (slow on big models)
_scalar = ScalarPrinter({"fully_qualified_modules": True, "standard": "python3", "order": "none"})
_vector = VectorPrinter()


# a module prints the same assignment in several functions (rhs, signals, powers, audit):
# memoised, each expression is printed once per dialect
@lru_cache(maxsize=200_000)
def scalar_code(expr: sp.Expr) -> str:
    return _scalar._print(expr)


@lru_cache(maxsize=200_000)
def vector_code(expr: sp.Expr) -> str:
    return _vector._print(expr)
