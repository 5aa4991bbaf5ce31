"""The safe expression language shared by every law.

Text is parsed with Python's `ast` and walked against a whitelist of node types,
names and functions; sympy objects are built directly from the tree. Nothing is
ever evaluated: `sympify`/`parse_expr` run Python and must not see user text.

Grammar (a subset of Python expressions):
  numbers, names, dotted variable names (`body.p`, `gear.in.f`), + - * / ** unary -,
  comparisons (< <= > >= == !=), and/or/not, `a if cond else b`, calls of the
  functions in FUNCTIONS.

Conditions (comparisons, and/or/not) are only allowed where a condition is
expected: in `a if cond else b`, as the first argument of `if_`, and inside
and/or/not. A law itself is always a number.

Guards against expressions that would take sympy forever: the text is at most
MAX_LENGTH characters, trees at most MAX_DEPTH deep (a long sum or product
counts once), exact numbers at most MAX_INT_BITS bits (and passed to functions
and roots as floats beyond BIG_EXACT_BITS), and a symbolic base may not be
raised to a constant power beyond MAX_EXPONENT.
"""
from __future__ import annotations

import ast
import difflib
import math
import re
import warnings
from dataclasses import dataclass
from typing import Callable

import sympy as sp

from .errors import Diagnostic, Span, error
from .source import offset_span, one_line

MAX_LENGTH = 4000
MAX_DEPTH = 60
MAX_INT_BITS = 4096       # exact integers and rationals (numerator and denominator)
MAX_EXPONENT = 1000       # |n| in x**n when x is symbolic and n a constant
BIG_EXACT_BITS = 256      # exact numbers beyond this go to functions and roots as floats

# What sympy raises when the text asks for something it refuses: arithmetic beyond its
# limits (OverflowError "too many digits in integer" from a float power of a huge exact
# number), comparisons of non-real or NaN values (TypeError), arguments a function does
# not take (ValueError), cases it does not implement. Other exceptions (AttributeError,
# KeyError, NameError, AssertionError, ...) are bugs of bgc's and reach the user as
# internal errors that name themselves.
USER_INPUT_ERRORS = (ArithmeticError, TypeError, ValueError, NotImplementedError, MemoryError)


def _if(c, a, b):
    return sp.Piecewise((a, c), (b, True))


def _sign(x):
    return sp.sign(x)


# name -> (sympy builder, allowed argument counts)
FUNCTIONS: dict[str, tuple[Callable, tuple[int, ...]]] = {
    "sin": (sp.sin, (1,)), "cos": (sp.cos, (1,)), "tan": (sp.tan, (1,)),
    "asin": (sp.asin, (1,)), "acos": (sp.acos, (1,)), "atan": (sp.atan, (1,)),
    "atan2": (sp.atan2, (2,)), "sinh": (sp.sinh, (1,)), "cosh": (sp.cosh, (1,)),
    "tanh": (sp.tanh, (1,)), "asinh": (sp.asinh, (1,)), "acosh": (sp.acosh, (1,)),
    "atanh": (sp.atanh, (1,)), "exp": (sp.exp, (1,)), "log": (sp.log, (1,)),
    "sqrt": (sp.sqrt, (1,)), "abs": (sp.Abs, (1,)), "sign": (_sign, (1,)),
    "min": (sp.Min, (2, 3, 4, 5, 6)), "max": (sp.Max, (2, 3, 4, 5, 6)),
    "if_": (_if, (3,)),
}
from .tyre import FUNCTIONS as _TYRE_FUNCTIONS  # noqa: E402 - tyre-road laws (Eq. 6.1-6.4)

FUNCTIONS.update(_TYRE_FUNCTIONS)
CONSTANTS = {"pi": sp.pi}

# names people reach for that are spelled differently here
_FUNCTION_HINTS = {
    "ln": "log", "log10": "log(x) / log(10)", "arcsin": "asin", "arccos": "acos", "arctan": "atan",
    "arctan2": "atan2", "fabs": "abs", "Abs": "abs", "sgn": "sign", "signum": "sign",
    "pow": "x**y", "power": "x**y", "square": "x**2", "sqr": "x**2",
    "heaviside": "if_(x > 0, 1, 0)", "step": "if_(x > 0, 1, 0)", "ifelse": "if_", "where": "if_",
    "If": "if_", "Piecewise": "if_", "Min": "min", "Max": "max", "amin": "min", "amax": "max",
    "clip": "min(max(x, lo), hi)", "sat": "min(max(x, lo), hi)",
}

_BINOPS = {
    ast.Add: lambda a, b: a + b, ast.Sub: lambda a, b: a - b,
    ast.Mult: lambda a, b: a * b, ast.Div: lambda a, b: a / b,
    ast.Pow: lambda a, b: a ** b,
}
_OP_TEXT = {ast.Mod: "%", ast.FloorDiv: "//", ast.MatMult: "@", ast.LShift: "<<", ast.RShift: ">>",
            ast.BitOr: "|", ast.BitAnd: "&", ast.BitXor: "^", ast.Invert: "~"}
_CMPOPS = {
    ast.Lt: sp.Lt, ast.LtE: sp.Le, ast.Gt: sp.Gt, ast.GtE: sp.Ge,
    ast.Eq: sp.Eq, ast.NotEq: sp.Ne,
}
_CMP_TEXT = {ast.In: "in", ast.NotIn: "not in", ast.Is: "is", ast.IsNot: "is not"}
_FAMILY = {ast.Add: "sum", ast.Sub: "sum", ast.Mult: "product", ast.Div: "product"}


class Namespace:
    """What names mean in one law. Subclasses resolve dotted names to symbols."""

    def resolve(self, parts: tuple[str, ...]) -> sp.Symbol | str:
        """Return the symbol, or an error message naming what was wrong."""
        raise NotImplementedError

    def candidates(self) -> list[str]:
        return []


class Unresolved(str):
    """A message returned by `Namespace.resolve` that also carries its error code
    (BGC303 unknown symbol, BGC306 variable not allowed) and a suggestion."""

    code: str
    suggestion: str | None

    def __new__(cls, message: str, code: str = "BGC303", suggestion: str | None = None):
        obj = super().__new__(cls, message)
        obj.code, obj.suggestion = code, suggestion
        return obj


@dataclass
class DictNamespace(Namespace):
    symbols: dict

    def resolve(self, parts):
        name = ".".join(parts)
        if name in self.symbols:
            return self.symbols[name]
        return f"unknown name '{name}'"

    def candidates(self):
        return list(self.symbols)


class _Reject(Exception):
    def __init__(self, code: str, message: str, node: ast.AST | None, suggestion: str | None = None,
                 where: tuple[int, int] | None = None):
        super().__init__(message)
        self.code, self.message, self.node, self.suggestion, self.where = code, message, node, suggestion, where


def _dotted(node: ast.AST) -> tuple[str, ...] | None:
    parts = []
    while isinstance(node, ast.Attribute):
        parts.append(node.attr)
        node = node.value
    if isinstance(node, ast.Name):
        parts.append(node.id)
        return tuple(reversed(parts))
    return None


def _bits(n: sp.Basic) -> int:
    """Size of an exact number: bits of numerator or denominator."""
    if isinstance(n, sp.Rational):
        return max(int(n.p).bit_length(), int(n.q).bit_length())
    return 0


def _inexact(x):
    """A huge exact number as a float: sympy's exact evaluation of roots and functions of
    such numbers (perfect-power and factor searches) can take seconds each."""
    if isinstance(x, sp.Rational) and _bits(x) > BIG_EXACT_BITS:
        return sp.Float(x, 30)
    return x


def _power(base, ex):
    """base**ex, once check_power has bounded its size (one place, so tests can watch it)."""
    return base ** ex


def _short(src: str, limit: int = 60) -> str:
    return src if len(src) <= limit else src[:limit - 1] + "…"


# `in` is a Python keyword but also the name of a port: 'gear.in.f', or 'in.f' in a two-port's own law
_DOT_KEYWORD = re.compile(r"(?<=[A-Za-z0-9_])(\s*\.\s*)in(?![A-Za-z0-9_])"
                          r"|(?<![A-Za-z0-9_.])()in(?=\s*\.\s*[A-Za-z_])")
_PORT_PLACEHOLDER = "in_"


class _Source:
    """The text of an expression and the way from AST positions back to it."""

    def __init__(self, text: str):
        flat = text.replace("\r", " ").replace("\n", " ")  # same length: offsets stay put
        stripped = flat.lstrip()
        self.lead = len(flat) - len(stripped)
        src = stripped.rstrip()
        self.rewrites: list[int] = []  # char index (in self.src) of each rewritten 'in'
        out, last, shift = [], 0, 0
        for m in _DOT_KEYWORD.finditer(src):
            out.append(src[last:m.end()])
            out.append("_")
            self.rewrites.append(m.start() + len(m.group(1) or "") + shift)
            shift += 1
            last = m.end()
        out.append(src[last:])
        self.src = "".join(out)
        self.original = src
        self._bytes = self.src.encode("utf-8")

    def char(self, byte_col: int) -> int:
        return len(self._bytes[:max(0, byte_col)].decode("utf-8", errors="ignore"))

    def text_offset(self, c: int) -> int:
        """src char index -> index in the expression text as given."""
        return self.lead + c - sum(1 for r in self.rewrites if c > r + 2)

    def node_range(self, node: ast.AST) -> tuple[int, int] | None:
        if not hasattr(node, "col_offset") or getattr(node, "lineno", 1) != 1:
            return None
        a = self.char(node.col_offset)
        end = getattr(node, "end_col_offset", None)
        b = self.char(end) if end is not None and getattr(node, "end_lineno", 1) == 1 else a + 1
        return a, max(b, a + 1)

    def attr_range(self, node: ast.Attribute) -> tuple[int, int] | None:
        r = self.node_range(node)
        if r is None:
            return None
        return r[1] - len(node.attr), r[1]

    def is_port_in(self, node: ast.AST) -> bool:
        if isinstance(node, ast.Name):
            r = self.node_range(node)
            return node.id == _PORT_PLACEHOLDER and r is not None and r[0] in self.rewrites
        r = self.attr_range(node)
        return node.attr == _PORT_PLACEHOLDER and r is not None and r[0] in self.rewrites

    def between(self, left: ast.AST, right: ast.AST) -> tuple[int, int] | None:
        """The operator text between two operands."""
        a, b = self.node_range(left), self.node_range(right)
        if a is None or b is None:
            return None
        seg = self.src[a[1]:b[0]]
        lo = len(seg) - len(seg.lstrip(" ()"))
        hi = len(seg.rstrip(" ()"))
        return (a[1] + lo, a[1] + max(hi, lo + 1))


class _Builder:
    def __init__(self, ns: Namespace, source: _Source):
        self.ns, self.s = ns, source
        self.errors: list[_Reject] = []

    # ------------------------------------------------------------ checks

    def names(self, node) -> tuple[str, ...] | None:
        parts = []
        while isinstance(node, ast.Attribute):
            parts.append("in" if self.s.is_port_in(node) else node.attr)
            node = node.value
        if isinstance(node, ast.Name):
            parts.append("in" if self.s.is_port_in(node) else node.id)
            return tuple(reversed(parts))
        return None

    def screen(self, tree: ast.AST) -> list[_Reject]:
        """Forbidden names first (they are what an attack looks like), then
        forbidden constructs, then depth. Never descends into a rejected node."""
        found: list[_Reject] = []
        for node in ast.walk(tree):
            bad = None
            if isinstance(node, ast.Name):
                bad, where = node.id, self.s.node_range(node)
            elif isinstance(node, ast.Attribute) and not self.s.is_port_in(node):
                bad, where = node.attr, self.s.attr_range(node)
            elif isinstance(node, ast.keyword) and node.arg:
                bad, where = node.arg, None
            if bad is not None and (bad.startswith("_") or "__" in bad):
                found.append(_Reject("BGC302", f"name '{bad}' is not allowed (names may not start with '_' "
                                     "or contain '__')", node, where=where))
        if found:
            return found
        stack = [(tree, 0, None)]
        while stack:
            node, depth, parent = stack.pop()
            if depth > MAX_DEPTH:
                return [_Reject("BGC302", f"expression is nested more than {MAX_DEPTH} levels deep", node)]
            problem = self.forbidden(node)
            if problem is not None:
                found.append(problem)
                continue
            children = list(self.children(node))
            for child in reversed(children):
                # a chain such as a + b - c + d counts as one level
                same = (isinstance(node, ast.BinOp) and isinstance(child, ast.BinOp) and child is node.left
                        and _FAMILY.get(type(child.op)) is not None
                        and _FAMILY.get(type(child.op)) == _FAMILY.get(type(node.op)))
                stack.append((child, depth if same else depth + 1, node))
        found.sort(key=lambda r: (self.where(r) or (0, 0)))
        return found

    def children(self, node):
        if isinstance(node, ast.Expression):
            yield node.body
        elif isinstance(node, ast.BinOp):
            yield node.left
            yield node.right
        elif isinstance(node, ast.UnaryOp):
            yield node.operand
        elif isinstance(node, ast.BoolOp):
            yield from node.values
        elif isinstance(node, ast.Compare):
            yield node.left
            yield from node.comparators
        elif isinstance(node, ast.IfExp):
            yield node.test
            yield node.body
            yield node.orelse
        elif isinstance(node, ast.Call):
            yield from node.args
        # Name, Attribute (dotted), Constant: leaves

    def forbidden(self, node) -> _Reject | None:
        if isinstance(node, (ast.Expression, ast.Name, ast.IfExp, ast.BoolOp)):
            return None
        if isinstance(node, ast.Constant):
            v = node.value
            if isinstance(v, bool):
                return _Reject("BGC302", f"'{v}' is not a number", node,
                               suggestion="write a comparison such as 'x > 0' where a condition is meant")
            if isinstance(v, (int, float)):
                return None
            what = {str: "strings (text in quotes)", bytes: "byte strings",
                    complex: "complex numbers"}.get(type(v))
            if what is None:
                return _Reject("BGC302", f"'{v!r}' is not allowed", node)
            return _Reject("BGC302", f"{what} are not allowed", node)
        if isinstance(node, ast.BinOp):
            if type(node.op) in _BINOPS:
                return None
            op = _OP_TEXT.get(type(node.op), type(node.op).__name__)
            hint = "write '**' for a power" if isinstance(node.op, ast.BitXor) else None
            if isinstance(node.op, ast.Mod):
                hint = "there is no remainder operator"
            msg = f"'{op}' is not a power operator" if isinstance(node.op, ast.BitXor) \
                else f"operator '{op}' is not allowed"
            return _Reject("BGC302", msg, node, suggestion=hint, where=self.s.between(node.left, node.right))
        if isinstance(node, ast.UnaryOp):
            if isinstance(node.op, (ast.USub, ast.UAdd, ast.Not)):
                return None
            r = self.s.node_range(node)
            return _Reject("BGC302", "operator '~' is not allowed", node,
                           suggestion="write 'not' for a negated condition", where=(r[0], r[0] + 1) if r else None)
        if isinstance(node, ast.Compare):
            for op, left, right in zip(node.ops, [node.left] + node.comparators, node.comparators):
                if type(op) not in _CMPOPS:
                    return _Reject("BGC302", f"comparison '{_CMP_TEXT.get(type(op), type(op).__name__)}' "
                                   "is not allowed", node, where=self.s.between(left, right))
            return None
        if isinstance(node, ast.Attribute):
            if self.names(node) is not None:
                return None
            return _Reject("BGC302", f"attribute access ('.{node.attr}') is not allowed", node,
                           where=self.s.attr_range(node))
        if isinstance(node, ast.Call):
            f = node.func
            if isinstance(f, ast.Attribute):
                return _Reject("BGC302", f"method calls ('.{f.attr}(…)') are not allowed; "
                               "only the functions of the expression language can be called", f,
                               where=self.s.attr_range(f))
            if isinstance(f, ast.Lambda):
                return _Reject("BGC302", "lambdas are not allowed", f)
            if not isinstance(f, ast.Name):
                return _Reject("BGC302", "only named functions such as sin(x) can be called", f)
            if node.keywords:
                return _Reject("BGC302", f"keyword arguments are not allowed (in {f.id}(…))", node.keywords[0].value
                               if node.keywords[0].arg is None else node)
            for a in node.args:
                if isinstance(a, ast.Starred):
                    return _Reject("BGC302", "starred arguments are not allowed", a)
            return None
        kind = {
            ast.Subscript: "subscripts ('[…]')", ast.Lambda: "lambdas", ast.ListComp: "comprehensions",
            ast.GeneratorExp: "comprehensions", ast.SetComp: "comprehensions", ast.DictComp: "comprehensions",
            ast.Starred: "starred expressions", ast.List: "lists", ast.Tuple: "tuples", ast.Dict: "dicts",
            ast.Set: "sets", ast.JoinedStr: "f-strings", ast.NamedExpr: "assignments (':=')",
            ast.Await: "'await'", ast.Yield: "'yield'", ast.YieldFrom: "'yield'", ast.Slice: "slices",
        }.get(type(node), f"'{type(node).__name__}' expressions")
        where = None
        if isinstance(node, ast.Subscript):
            v, r = self.s.node_range(node.value), self.s.node_range(node)
            if v and r:
                where = (v[1], r[1])
        return _Reject("BGC302", f"{kind} are not allowed", node, where=where)

    def where(self, r: _Reject) -> tuple[int, int] | None:
        if r.where is not None:
            return r.where
        return self.s.node_range(r.node) if r.node is not None else None

    # ------------------------------------------------------------ building
    # every builder returns (sympy object, is_condition)

    def fail(self, *args, **kw):
        self.errors.append(_Reject(*args, **kw))
        return sp.Dummy("bad", real=True)

    def number(self, node, d):
        value, cond = self.build(node, d)
        if cond:
            raise _Reject("BGC302", "a condition (true or false) is not a number", node,
                          suggestion="write if_(condition, value_if_true, value_if_false)")
        return value

    def condition(self, node, d):
        value, cond = self.build(node, d)
        if not cond:
            raise _Reject("BGC302", "a number is not a condition", node,
                          suggestion="compare it, e.g. 'x > 0'")
        return value

    def exact(self, value, node):
        if _bits(value) > MAX_INT_BITS:
            raise _Reject("BGC302", f"number too large (more than {MAX_INT_BITS} bits)", node)
        return value

    def build(self, node: ast.AST, d: int = 0):
        if isinstance(node, ast.Expression):
            return self.build(node.body, d + 1)
        if isinstance(node, ast.Constant):
            v = node.value
            if isinstance(v, int):
                if v.bit_length() > MAX_INT_BITS:
                    raise _Reject("BGC302", f"number too large (more than {MAX_INT_BITS} bits)", node)
                return sp.Integer(v), False
            if not math.isfinite(v):
                raise _Reject("BGC302", "number too large for a float (it would be infinite)", node)
            return sp.Float(v), False
        if isinstance(node, ast.BinOp):
            fam = _FAMILY.get(type(node.op))
            if fam is not None:
                # flatten a chain of + and - (or * and /) into one sympy call
                chain, cur = [], node
                while isinstance(cur, ast.BinOp) and _FAMILY.get(type(cur.op)) == fam:
                    chain.append((cur.op, cur.right))
                    cur = cur.left
                first = self.number(cur, d + 1)
                terms = [first]
                for op, right in reversed(chain):
                    x = self.number(right, d + 1)
                    if isinstance(op, ast.Sub):
                        x = -x
                    elif isinstance(op, ast.Div):
                        x = sp.Pow(x, -1)
                    terms.append(x)
                if fam == "sum":
                    return self.exact(sp.Add(*terms), node), False
                if sum(_bits(t) for t in terms) > 2 * MAX_INT_BITS:
                    raise _Reject("BGC302", f"number too large (more than {MAX_INT_BITS} bits)", node)
                return self.exact(sp.Mul(*terms), node), False
            base, ex = self.number(node.left, d + 1), self.number(node.right, d + 1)
            self.check_power(base, ex, node)
            if not ex.is_Integer:  # a root of a huge exact number: sympy would hunt for perfect powers
                base = _inexact(base)
            return self.exact(_power(base, ex), node), False
        if isinstance(node, ast.UnaryOp):
            if isinstance(node.op, ast.Not):
                return sp.Not(self.condition(node.operand, d + 1)), True
            x = self.number(node.operand, d + 1)
            return (-x if isinstance(node.op, ast.USub) else x), False
        if isinstance(node, ast.BoolOp):
            args = [self.condition(v, d + 1) for v in node.values]
            return (sp.And(*args) if isinstance(node.op, ast.And) else sp.Or(*args)), True
        if isinstance(node, ast.Compare):
            terms = []
            left = self.number(node.left, d + 1)
            for op, comp in zip(node.ops, node.comparators):
                right = self.number(comp, d + 1)
                try:
                    terms.append(_CMPOPS[type(op)](left, right))
                except TypeError as exc:
                    raise _Reject("BGC301", f"cannot compare these values ({exc})", node)
                left = right
            return (terms[0] if len(terms) == 1 else sp.And(*terms)), True
        if isinstance(node, ast.IfExp):
            c = self.condition(node.test, d + 1)
            return _if(c, self.number(node.body, d + 1), self.number(node.orelse, d + 1)), False
        if isinstance(node, (ast.Name, ast.Attribute)):
            parts = self.names(node)
            return self.name(parts, node), False
        if isinstance(node, ast.Call):
            return self.call(node, d)
        raise _Reject("BGC302", f"'{type(node).__name__}' expressions are not allowed", node)

    def check_power(self, base, ex, node):
        if not ex.is_Number:
            return
        if base.is_Rational and ex.is_Rational:
            if base in (sp.Integer(0), sp.Integer(1), sp.Integer(-1)):
                return
            if abs(ex) * _bits(base) > MAX_INT_BITS:
                raise _Reject("BGC302", f"power too large: the result would have more than {MAX_INT_BITS} bits",
                              node, where=self.s.between(node.left, node.right))
        elif not base.is_Number and abs(ex) > MAX_EXPONENT:
            raise _Reject("BGC302", f"exponent too large (more than {MAX_EXPONENT})", node.right)

    def call(self, node: ast.Call, d: int):
        fname = node.func.id
        if fname not in FUNCTIONS:
            hint = _FUNCTION_HINTS.get(fname)
            close = difflib.get_close_matches(fname, list(FUNCTIONS), n=1)
            sugg = f"write {hint}" if hint and not hint.isidentifier() else (
                f"did you mean '{hint or close[0]}'?" if (hint or close) else None)
            what = f"unknown function '{fname}'"
            if fname in CONSTANTS or fname in self.ns.candidates():
                what = f"'{fname}' is not a function"
            self.fail("BGC304", what, node.func, suggestion=sugg,
                      where=self.s.node_range(node.func))
            for a in node.args:  # still look inside for more problems
                try:
                    self.build(a, d + 1)
                except _Reject as r:
                    self.errors.append(r)
            return sp.Dummy("bad", real=True), False
        fn, arity = FUNCTIONS[fname]
        if len(node.args) not in arity:
            counts = (f"{arity[0]} to {arity[-1]}" if len(arity) > 2 else " or ".join(map(str, arity)))
            plural = "" if arity == (1,) else "s"
            self.fail("BGC305", f"{fname}() takes {counts} argument{plural}, got {len(node.args)}", node)
            return sp.Dummy("bad", real=True), False
        if fname == "if_":
            args = [self.condition(node.args[0], d + 1)] + [self.number(a, d + 1) for a in node.args[1:]]
        else:
            args = [self.number(a, d + 1) for a in node.args]
        args = [_inexact(a) for a in args]
        try:
            return fn(*args), False
        except USER_INPUT_ERRORS as exc:
            raise _Reject("BGC301", f"{fname}() cannot take these arguments ({_short(str(exc), 120)})", node)

    def name(self, parts: tuple[str, ...], node):
        if len(parts) == 1 and parts[0] in CONSTANTS:
            return CONSTANTS[parts[0]]
        res = self.ns.resolve(parts)
        if isinstance(res, str) and len(parts) == 1 and parts[0] in FUNCTIONS:
            return self.fail("BGC302", f"'{parts[0]}' is a function; call it with arguments, "
                             f"e.g. {parts[0]}(x)", node, where=self.s.node_range(node))
        if isinstance(res, str):
            name = ".".join(parts)
            if isinstance(res, Unresolved):
                code, sugg = res.code, res.suggestion
            else:
                code = "BGC306" if "not allowed" in res or "not available" in res else "BGC303"
                sugg = None
            if sugg is None and code == "BGC303" and name in ("π", "Pi", "PI"):
                sugg = "did you mean 'pi'?"
            if sugg is None and code == "BGC303":
                close = difflib.get_close_matches(name, list(self.ns.candidates()) + list(CONSTANTS), n=1)
                sugg = f"did you mean '{close[0]}'?" if close else None
            return self.fail(code, str(res), node, suggestion=sugg, where=self.s.node_range(node))
        return res


def _span_of(span: Span | None, raw: str | None, text: str, where: tuple[int, int] | None) -> Span | None:
    if span is None or where is None:
        return span
    return offset_span(span, raw if raw is not None else text, text, where[0], where[1])


def parse_expression(text, ns: Namespace, span: Span | None = None, raw: str | None = None,
                     subject: str | None = None) -> tuple[sp.Expr | None, list[Diagnostic]]:
    """Parse a law or signal expression into sympy without evaluating anything.

    `raw` is the source text of the YAML scalar at `span` (from its first
    character on, quotes included), used to point into the expression.
    Returns (expression or None, diagnostics); every problem found is reported.
    """
    expr, diags = _parse(text, ns, span, raw, subject)
    return expr, one_line(diags)


def _parse(text, ns: Namespace, span: Span | None, raw: str | None,
           subject: str | None) -> tuple[sp.Expr | None, list[Diagnostic]]:
    """The work of parse_expression."""
    if isinstance(text, bool):
        return None, [error("BGC302", "expected a number or an expression, got a boolean (true/false)", span,
                            subject=subject)]
    if isinstance(text, int):
        if text.bit_length() > MAX_INT_BITS:
            return None, [error("BGC302", f"number too large (more than {MAX_INT_BITS} bits)", span,
                                subject=subject)]
        return sp.Integer(text), []
    if isinstance(text, float):
        if not math.isfinite(text):
            return None, [error("BGC302", f"the number {text} is not finite", span, subject=subject)]
        return sp.Float(text), []
    if not isinstance(text, str):
        return None, [error("BGC101", f"expected a number or an expression, got {type(text).__name__}",
                            span, subject=subject)]
    if len(text) > MAX_LENGTH:
        return None, [error("BGC302", f"expression longer than {MAX_LENGTH} characters ({len(text)})", span,
                            subject=subject)]
    source = _Source(text)
    if not source.src:
        return None, [error("BGC301", "empty expression", span, subject=subject)]
    shown = _short(source.original)

    def diag(code, message, where, suggestion=None):
        loc = None
        if where is not None:
            loc = (source.text_offset(where[0]), source.text_offset(where[1]))
        return error(code, message, _span_of(span, raw, text, loc), suggestion=suggestion, subject=subject)

    try:
        with warnings.catch_warnings():  # e.g. "invalid decimal literal" for 1if x else 2: not ours to print
            warnings.simplefilter("ignore")
            tree = ast.parse(source.src, mode="eval")
    except SyntaxError as exc:
        col = max(0, (exc.offset or 1) - 1) if (exc.lineno or 1) == 1 else 0
        col = min(col, len(source.src))
        msg = exc.msg
        hint = None
        if re.search(r"(?<![=<>!])=(?!=)", source.src):
            hint = "write '==' to compare; an expression cannot assign"
        return None, [diag("BGC301", f"syntax error in expression '{shown}': {msg}", (col, col + 1), hint)]
    except (ValueError, RecursionError, MemoryError, OverflowError) as exc:
        what = "nested too deeply" if isinstance(exc, (RecursionError, MemoryError)) else str(exc)
        return None, [error("BGC301", f"cannot parse expression '{shown}': {what}", span, subject=subject)]

    builder = _Builder(ns, source)
    try:
        rejected = builder.screen(tree)
    except RecursionError:  # pragma: no cover - screen is iterative
        rejected = [_Reject("BGC302", "expression is nested too deeply", None)]
    if rejected:
        return None, [diag(r.code, f"{r.message} in '{shown}'", builder.where(r), r.suggestion) for r in rejected]

    result = None
    try:
        result = builder.number(tree, 0)
    except _Reject as r:
        builder.errors.append(r)
    except RecursionError:
        builder.errors.append(_Reject("BGC302", "expression is nested too deeply", None))
    except USER_INPUT_ERRORS as exc:  # sympy refusing what the text asks for; anything else is a bug of bgc's
        builder.errors.append(_Reject("BGC301", f"invalid expression ({type(exc).__name__}: {_short(str(exc), 120)})",
                                      None))
    if builder.errors:
        seen, out = set(), []
        for r in builder.errors:
            d = diag(r.code, f"{r.message} in '{shown}'", builder.where(r), r.suggestion)
            key = (d.code, d.message, d.span)
            if key not in seen:
                seen.add(key)
                out.append(d)
        out.sort(key=lambda x: (x.span.line, x.span.column) if x.span else (0, 0))
        return None, out
    undefined = result.has(sp.zoo, sp.nan, sp.oo, -sp.oo)
    complex_ = not undefined and result.has(sp.I)
    if undefined:
        return None, [error("BGC301", f"expression '{shown}' has no finite value (division by zero?)", span,
                            subject=subject)]
    if complex_:
        return None, [error("BGC301", f"expression '{shown}' is not real (square root of a negative number?)",
                            span, subject=subject)]
    return result, []
