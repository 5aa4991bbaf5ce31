"""Canonical symbol names, their Python identifiers and their LaTeX forms.

Model variables are dotted (`body.p`, `gear.in.f`, `b3.e`); every sympy symbol
bgc creates comes from `sym` so that assumptions (real) are the same everywhere.
"""
from __future__ import annotations

import re
from functools import lru_cache

import sympy as sp

from .source import printable

IDENT = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
# names that generated code or the expression language use themselves
RESERVED = frozenset({"t", "pi", "e", "f", "p", "q", "in", "out", "x", "u", "np", "numpy", "math"})

TIME = sp.Symbol("t", real=True)

GREEK = {
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa",
    "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi",
    "omega", "Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Phi", "Psi", "Omega",
}


@lru_cache(maxsize=None)
def sym(name: str) -> sp.Symbol:
    return TIME if name == "t" else sp.Symbol(name, real=True)


def valid_name(name: str) -> bool:
    return bool(IDENT.match(name)) and "__" not in name


def py_name(name: str) -> str:
    """A Python identifier for a (possibly dotted) model name: body.p -> body__p."""
    return name.replace(".", "__")


def _latex_base(name: str) -> str:
    # alpha_sky -> \alpha_{sky}; ms -> m_{s}; kt -> k_{t}; J -> J
    if "_" in name:
        head, tail = name.split("_", 1)
        return f"{_latex_word(head)}_{{{_latex_tail(tail)}}}"
    # short names read as a symbol with a subscript: ms -> m_{s}, kt -> k_{t}, cd1 -> c_{d1}
    m = re.match(r"^([A-Za-z])([A-Za-z0-9]{1,2})$", name)
    if m and name not in GREEK:
        return f"{m.group(1)}_{{{_latex_tail(m.group(2))}}}"
    return _latex_word(name)


def _latex_word(w: str) -> str:
    if w in GREEK:
        return "\\" + w
    if len(w) == 1:
        return w
    return r"\mathrm{" + w.replace("_", r"\_") + "}"


# a subscript that reads as one symbol (a letter, digits, a letter with digits) stays
# italic; a word (tyre, sky, front_left) is a label and is set upright
_SYMBOL_SUBSCRIPT = re.compile(r"^[A-Za-z]?[0-9]*$")


def _latex_label(p: str) -> str:
    if p in GREEK:
        return "\\" + p
    return p if _SYMBOL_SUBSCRIPT.match(p) else r"\mathrm{" + p.replace("_", r"\_") + "}"


def _latex_tail(t: str) -> str:
    return ",".join(_latex_label(p) for p in t.split("_"))


def latex_name(name: str) -> str:
    """body.p -> p_{\\mathrm{body}}; gear.in.f -> f_{\\mathrm{gear},\\mathrm{in}}; b2.e -> e_{b2};
    ms -> m_{s}; alpha_sky -> \\alpha_{\\mathrm{sky}}."""
    parts = name.split(".")
    if len(parts) == 1:
        return _latex_base(name)
    var, owner = parts[-1], parts[:-1]
    owner_tex = ",".join(_latex_label(o) for o in owner)
    if len(var) > 1:  # a parameter, signal or input of an instance: front.J_w -> J_{w}^{(front)}
        return instance_latex(_latex_base(var), ".".join(owner))
    return f"{var}_{{{owner_tex}}}"


def instance_latex(tex: str, path: str) -> str:
    """A symbol of an instance: its own LaTeX with the instance path as a superscript."""
    escaped = path.replace("_", "\\_")
    return "{" + tex + "}^{(\\mathrm{" + escaped + "})}"


# ------------------------------------------------------------ LaTeX symbols written in model files

# A parameter's `latex:` symbol is copied into LaTeX and Markdown exports, so it may hold
# only what typesets a symbol: no command that reads files, runs programs, defines macros
# or leaves math mode. Everything outside this subset is refused (latex_problem).
LATEX_GREEK = GREEK | {"varepsilon", "vartheta", "varpi", "varrho", "varsigma", "varphi", "Upsilon"}
LATEX_ACCENTS = frozenset({"hat", "bar", "tilde", "dot", "ddot", "vec", "widehat", "widetilde", "overline"})
LATEX_FONTS = frozenset({"mathrm", "mathit", "mathbf", "mathcal", "mathsf", "mathtt", "boldsymbol",
                         "operatorname"})
LATEX_SYMBOLS = frozenset({"circ", "prime", "ast", "star", "infty", "partial", "nabla", "ell", "hbar", "cdot",
                           "times", "pm", "mp", "dagger", "ddagger"})
LATEX_COMMANDS = LATEX_GREEK | LATEX_ACCENTS | LATEX_FONTS | LATEX_SYMBOLS
LATEX_SPACES = frozenset(",;!")             # \, \; \! (thin, thick, negative space)
LATEX_CHARS = frozenset("_^{}'()[]|,.+-/*= ")  # besides ASCII letters and digits
MAX_LATEX_LENGTH = 200
MAX_LATEX_DEPTH = 10                          # braces inside each other


def latex_problem(tex: str) -> tuple[int, int, str] | None:
    """(start, end, reason) of the first part of `tex` outside the safe LaTeX subset, or None.

    Accepted: ASCII letters and digits, `_ ^ { } ' ( ) [ ] | , . + - / * =` and spaces,
    balanced braces, and the commands of LATEX_COMMANDS (Greek letters, accents, math
    fonts, a few symbols) and the spaces `\\,` `\\;` `\\!`. `^^` (TeX's way of writing any
    character, a backslash included) is refused, and so is a `_` or `^` with nothing to
    act on.
    """
    if len(tex) > MAX_LATEX_LENGTH:
        return MAX_LATEX_LENGTH, len(tex), f"is longer than {MAX_LATEX_LENGTH} characters"
    depth, opened = 0, []
    i, n = 0, len(tex)
    while i < n:
        c = tex[i]
        if c == "\\":
            j = i + 1
            while j < n and tex[j].isascii() and tex[j].isalpha():
                j += 1
            name = tex[i + 1:j]
            if not name:
                if j < n and tex[j] in LATEX_SPACES:
                    i = j + 1
                    continue
                shown = tex[i:i + 2]
                return i, min(i + 2, n), f"'{printable(shown)}' is not allowed in a symbol"
            if name not in LATEX_COMMANDS:
                return i, j, (f"the command '\\{name}' is not allowed in a symbol (only Greek letters, accents such "
                              "as \\hat, fonts such as \\mathrm and a few symbols such as \\circ)")
            i = j
            continue
        if c in "_^":
            if tex[i + 1:i + 2] == c and c == "^":
                return i, i + 2, "'^^' (a character code) is not allowed in a symbol"
            nxt = tex[i + 1:i + 2]
            if not nxt or not (nxt.isascii() and (nxt.isalnum() or nxt in "{\\'")):
                return i, i + 1, f"'{c}' needs a letter, digit or {{...}} after it"
        elif c == "{":
            depth += 1
            opened.append(i)
            if depth > MAX_LATEX_DEPTH:
                return i, i + 1, f"braces are nested more than {MAX_LATEX_DEPTH} deep"
        elif c == "}":
            if depth == 0:
                return i, i + 1, "this '}' closes no '{'"
            depth -= 1
            opened.pop()
        elif not (c.isascii() and c.isalnum()) and c not in LATEX_CHARS:
            what = {"$": "'$' (it would leave math mode)", "%": "'%' (a comment in LaTeX)",
                    "#": "'#' (a macro parameter)", "&": "'&' (an alignment tab)"}.get(c)
            if what is None:
                what = f"the character {c!r}" + (" (write Greek letters as \\alpha, \\mu, …)" if not c.isascii()
                                                 else "")
            return i, i + 1, f"{what} is not allowed in a symbol"
        i += 1
    if opened:
        return opened[-1], opened[-1] + 1, "this '{' is never closed"
    if not tex.strip():
        return 0, max(1, n), "the symbol is empty"
    return None
