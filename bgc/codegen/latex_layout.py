"""Equations laid out to fit a printed page.

A printed right-hand side is measured by an estimate of its typeset width (glyphs,
not characters of TeX commands: `\\frac{a}{b}` is as wide as the wider of a and b,
a subscript is smaller, `\\mathrm{tyre}` is four letters). A right-hand side wider
than the line is broken:

- a sum is split into rows at its top-level terms (`&\\quad + ...` continuation rows);
- any other expression (a product, a power, a function, a fraction) gets an
  intermediate symbol w_k for its widest argument, until it fits; the intermediate's
  own definition is laid out the same way and listed before the equation using it;
- a case split below the top of an expression always becomes an intermediate, since
  `\\begin{cases}` inside an exponent or a fraction cannot be read.

The same subexpression gets the same intermediate symbol throughout one document.
"""
from __future__ import annotations

import re

import sympy as sp

# the article class at 10 pt with 2 cm margins on letter paper: 8.5 in - 4 cm = 500 pt,
# less 25 pt of room for the estimate's error on rows of many fractions and subscripts
TEXT_WIDTH_PT = 475.0
# an average math glyph at 10 pt (italic letters are 4-6 pt, digits 5 pt, operators with
# their spacing more): an over-estimate, so that the estimate errs towards breaking
GLYPH_PT = 6.0
_OPS = {"+": 2.2, "-": 2.2, "=": 2.2, "<": 2.2, ">": 2.2, ",": 0.6, "(": 0.7, ")": 0.7, "[": 0.7, "]": 0.7,
        "|": 0.5, ".": 0.5, " ": 0.0, "'": 0.5, "&": 0.0, "~": 1.0, ":": 1.0, "!": 0.6}
_WIDE_CMDS = {"cdot": 1.8, "quad": 1.8, "qquad": 3.6, "leq": 2.2, "geq": 2.2, "neq": 2.2, "times": 2.2,
              "wedge": 2.2, "vee": 2.2, "neg": 1.0, "left": 0.0, "right": 0.0, "middle": 0.0, ",": 0.3,
              ";": 0.5, ":": 0.4, "!": 0.0, "infty": 1.3, "limits": 0.0, "displaystyle": 0.0}
_TEXT_CMDS = {"mathrm", "text", "operatorname", "mathit", "mathbf", "mathsf", "mathtt", "boldsymbol",
              "textrm", "mathbb", "mathcal"}


def _group(s: str, i: int) -> tuple[str, int]:
    """The braced group (or single token) starting at s[i]: (its content, index after it)."""
    if i >= len(s):
        return "", i
    if s[i] == "{":
        depth, j = 0, i
        while j < len(s):
            if s[j] == "{":
                depth += 1
            elif s[j] == "}":
                depth -= 1
                if depth == 0:
                    return s[i + 1:j], j + 1
            elif s[j] == "\\":
                j += 1
            j += 1
        return s[i + 1:], len(s)
    if s[i] == "\\":
        m = re.match(r"\\([A-Za-z]+|.)", s[i:])
        return m.group(0), i + len(m.group(0))
    return s[i], i + 1


def group_end(s: str, i: int) -> int:
    """Index just after the braced group (or token) starting at s[i]."""
    return _group(s, i)[1]


def _env_end(s: str, i: int, env: str) -> int:
    """Index of the `\\end{env}` matching the `\\begin{env}` before i."""
    depth, j = 1, i
    begin, end = "\\begin{" + env + "}", "\\end{" + env + "}"
    while j < len(s):
        if s.startswith(begin, j):
            depth += 1
            j += len(begin)
        elif s.startswith(end, j):
            depth -= 1
            if depth == 0:
                return j
            j += len(end)
        else:
            j += 1
    return len(s)


def _split_top(s: str, sep: str) -> list[str]:
    """s split at `sep` outside braces and environments."""
    out, depth, start, j = [], 0, 0, 0
    while j < len(s):
        if s.startswith("\\begin", j):
            depth += 1
        elif s.startswith("\\end", j):
            depth -= 1
        if s[j] == "\\" and not s.startswith(sep, j):
            j += 2
            continue
        if s[j] == "{":
            depth += 1
        elif s[j] == "}":
            depth -= 1
        elif depth == 0 and s.startswith(sep, j):
            out.append(s[start:j])
            j += len(sep)
            start = j
            continue
        j += 1
    out.append(s[start:])
    return out


def glyphs(s: str) -> float:
    """Estimated typeset width of math-mode TeX `s`, in average glyphs."""
    w, i, n = 0.0, 0, len(s)
    while i < n:
        c = s[i]
        if c == "\\":
            m = re.match(r"\\([A-Za-z]+|.)", s[i:])
            name = m.group(1)
            i += len(m.group(0))
            if name in ("frac", "dfrac", "tfrac"):
                num, i = _group(s, i)
                den, i = _group(s, i)
                w += max(glyphs(num), glyphs(den)) + 0.4
            elif name == "sqrt":
                if i < n and s[i] == "[":
                    k = s.index("]", i)
                    w += 0.6 * glyphs(s[i + 1:k])
                    i = k + 1
                arg, i = _group(s, i)
                w += glyphs(arg) + 1.2
            elif name in _TEXT_CMDS:
                arg, i = _group(s, i)
                w += glyphs(arg) * (1.0 if name != "text" else 0.9)
            elif name in ("dot", "hat", "bar", "tilde", "vec", "ddot", "mathring"):
                arg, i = _group(s, i)
                w += glyphs(arg)
            elif name == "begin":
                env, i = _group(s, i)
                end = _env_end(s, i, env)
                body = s[i:end]
                i = end + len("\\end{" + env + "}")
                if env in ("cases", "matrix", "pmatrix", "bmatrix", "aligned", "array"):
                    body = re.sub(r"^\{[^}]*\}", "", body) if env == "array" else body
                    rows = _split_top(body, "\\\\")
                    cols = [_split_top(r, "&") for r in rows]
                    k = max(len(r) for r in cols)
                    widths = [max((glyphs(r[c]) if c < len(r) else 0.0) for r in cols) for c in range(k)]
                    w += sum(widths) + 1.5 * k + 1.0
                else:
                    w += glyphs(body)
            elif name in _WIDE_CMDS:
                w += _WIDE_CMDS[name]
            elif name in ("sin", "cos", "tan", "exp", "log", "ln", "tanh", "sinh", "cosh", "max", "min",
                          "arctan", "arcsin", "arccos", "sign", "operatorname", "atan", "asin", "acos"):
                w += len(name) * 0.9 + 0.3
            else:
                w += 1.0          # a Greek letter or another symbol
        elif c in "_^":
            arg, i = _group(s, i + 1)
            w += 0.72 * glyphs(arg)
        elif c in "{}":
            i += 1
        else:
            w += _OPS.get(c, 1.0)
            i += 1
    return w


def width_pt(s: str) -> float:
    """Estimated typeset width of math-mode TeX `s` in points at 10 pt."""
    return glyphs(s) * GLYPH_PT


class Layout:
    """Right-hand sides that fit `width` points, with intermediate symbols w_k.

    `tex` prints a sympy expression (symbols by their document names); `names` is that
    printer's symbol→LaTeX map, to which the intermediates are added; `width` is the room
    for an intermediate's right-hand side where it is listed. `pending` holds the
    definitions made since the last `take()`, inner ones first.
    """

    def __init__(self, tex, names: dict, width: float = TEXT_WIDTH_PT, letter: str = "w"):
        self.tex = tex
        self.names = names
        self.width = width
        used = set(names.values())
        while any(v.startswith(letter + "_") for v in used):
            letter = {"w": "z", "z": r"\zeta", r"\zeta": r"\varpi"}.get(letter, letter + "'")
        self.letter = letter
        self.known: dict = {}                 # subexpression -> its intermediate symbol
        self.count = 0
        self.pending: list[tuple[str, list[str]]] = []

    # ------------------------------------------------------------ intermediates
    def intermediate(self, expr) -> sp.Symbol:
        if expr in self.known:
            return self.known[expr]
        self.count += 1
        w = sp.Dummy(f"w{self.count}")
        self.names[w] = f"{self.letter}_{{{self.count}}}"
        self.known[expr] = w
        rows = self.rows(expr, self.width)
        self.pending.append((self.names[w], rows))
        return w

    def take(self) -> list[tuple[str, list[str]]]:
        out, self.pending = self.pending, []
        return out

    # ------------------------------------------------------------ fitting
    @staticmethod
    def _children(e) -> list:
        """The expressions inside e that may become intermediates (through condition pairs,
        relations and tuples, which are not expressions of their own)."""
        out = []
        for a in e.args:
            if isinstance(a, (sp.logic.boolalg.Boolean, sp.Tuple)) or type(a).__name__ == "ExprCondPair":
                out += Layout._children(a) if not a.is_Atom else []
            elif isinstance(a, sp.Expr) and not a.is_Atom:
                out.append(a)
        return out

    def _hoist_cases(self, e, top: bool = True):
        """e with every case split below its top replaced by an intermediate."""
        if e.is_Atom or not e.has(sp.Piecewise):
            return e
        if isinstance(e, sp.Piecewise) and not top:
            return self.intermediate(self._hoist_cases(e, top=True))
        new = [self._hoist_cases(a, top=False) if isinstance(a, sp.Basic) else a for a in e.args]
        if isinstance(e, sp.Piecewise):   # its own branches are at the top of their rows
            new = [type(a)(self._hoist_cases(a.args[0], True), self._hoist_cases(a.args[1], False))
                   for a in e.args]
        return e.func(*new) if any(x is not y for x, y in zip(new, e.args)) else e

    def shrink(self, e, width: float):
        """e with intermediates for its widest arguments until it prints within width."""
        while width_pt(self.tex(e)) > width:
            kids = [k for k in self._children(e) if not k.is_Atom and not isinstance(k, sp.Dummy)]
            if not kids:
                break
            widest = max(kids, key=lambda k: width_pt(self.tex(k)))
            e = e.xreplace({widest: self.intermediate(widest)})
        return e

    def rows(self, e, width: float) -> list[str]:
        """The printed rows of e, each within width: the first plain, the others starting
        with their sign (a sum broken at its terms)."""
        e = self._hoist_cases(sp.sympify(e))
        if width_pt(self.tex(e)) <= width:
            return [self.tex(e)]
        if not isinstance(e, sp.Add):
            return [self.tex(self.shrink(e, width))]
        cont = width - 2 * GLYPH_PT            # the \quad of a continuation row
        rows: list[str] = []
        line, used = "", 0.0
        for k, term in enumerate(e.as_ordered_terms()):
            neg = term.could_extract_minus_sign()
            body = self.shrink(-term if neg else term, cont - 3 * GLYPH_PT)
            piece = self.tex(body)
            if isinstance(body, sp.Add):
                piece = r"\left(" + piece + r"\right)"
            sign = "-" if neg else ("+" if k else "")
            wp = width_pt(sign + piece) + (GLYPH_PT if k else 0)
            if line and used + wp > (cont if rows else width):
                rows.append(line)
                line, used = "", 0.0
            line = (line + " " if line else "") + (sign + " " if sign else "") + piece
            used += wp
        rows.append(line)
        return rows


def align_rows(lhs: str, rel: str, rows: list[str], tag: str | None = None) -> str:
    """One equation of an align* environment: `lhs &rel row0 \\\\ &\\quad row1 ...`."""
    first = f"{lhs} &{rel} {rows[0]}" + (f" \\tag*{{{tag}}}" if tag else "")
    rest = [f"&\\quad {{}}{r}" for r in rows[1:]]
    return " \\\\\n".join([first] + rest)
