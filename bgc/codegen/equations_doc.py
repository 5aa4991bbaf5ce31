"""StateEquations → equations for people: LaTeX, Markdown or plain text.

Lists the parameters, inputs, states, the constitutive laws (each element's
equations in the causality it received), the sorted causal equations and the
reduced state equations ẋ = f(x, u, p, t).
"""
from __future__ import annotations

import re

import sympy as sp

from ..elements import REGISTRY
from ..elements.storage import Ddt
from ..ir import ImplicitBlock, StateEquations
from .latex_vectors import vector_laws, vector_symbols
from .latex_layout import TEXT_WIDTH_PT, Layout, align_rows, group_end, width_pt
from ..naming import instance_latex, latex_name, sym

_TEX_ESCAPE = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_",
               "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}"}


_GREEK_TEX = {c: "$\\" + n + "$" for c, n in zip(
    "αβγδεζηθικλμνξπρστυφχψωΓΔΘΛΞΠΣΦΨΩ",
    ["alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa", "lambda", "mu",
     "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon", "varphi", "chi", "psi", "omega", "Gamma", "Delta",
     "Theta", "Lambda", "Xi", "Pi", "Sigma", "Phi", "Psi", "Omega"])}
_SYMBOL_TEX = {"§": r"\S{}", "·": r"$\cdot$", "–": "--", "—": "---", "∫": r"$\int$", "≥": r"$\geq$",
               "≤": r"$\leq$", "×": r"$\times$", "²": r"$^2$", "³": r"$^3$", "¹": r"$^1$", "⁻": "-",
               "ẋ": r"$\dot{x}$", "°": r"\textdegree{}", "±": r"$\pm$", "√": r"$\surd$", "∂": r"$\partial$",
               "→": r"$\rightarrow$", "≈": r"$\approx$", "Ø": r"\O{}", "ø": r"\o{}", "µ": r"$\mu$",
               "“": "``", "”": "''", "’": "'", "‘": "`", "…": r"\ldots{}", "Ṡ": r"$\dot{S}$"}


def tex_text(s: str) -> str:
    """Plain text for pdflatex: specials escaped; Greek and common symbols as math; other
    Latin-1 letters (ä, é) kept, since LaTeX reads UTF-8 input by default; anything else
    is written as its Unicode name so that nothing is silently lost."""
    import unicodedata
    out = []
    for c in str(s):
        if c in _TEX_ESCAPE:
            out.append(_TEX_ESCAPE[c])
        elif ord(c) < 128:
            out.append(c)
        elif c in _GREEK_TEX:
            out.append(_GREEK_TEX[c])
        elif c in _SYMBOL_TEX:
            out.append(_SYMBOL_TEX[c])
        elif ord(c) < 256 and c.isalpha():
            out.append(c)
        else:
            out.append("[" + unicodedata.name(c, "U+%04X" % ord(c)).lower() + "]")
    return "".join(out)


class _Tex:
    def __init__(self, se: StateEquations):
        syms = set()
        eqs = se.equations
        for a in eqs.assignments:
            syms |= a.expr.free_symbols | {a.target}
        syms |= set(eqs.states) | set(eqs.parameters) | set(eqs.inputs) | set(eqs.discrete)
        self.names = {s: latex_name(s.name) for s in syms}
        for p in eqs.causal.graph.parameters:  # symbols the model file chose itself
            if getattr(p, "latex", None):
                owner = p.name.rpartition(".")[0]  # an instance's parameter keeps its symbol, path added
                self.names[sym(p.name)] = instance_latex(p.latex, owner) if owner else p.latex

    def __call__(self, expr) -> str:
        return sp.latex(expr, symbol_names=self.names, mul_symbol="dot")

    def dot(self, s) -> str:
        return dotted(self.names.get(s, latex_name(s.name)))


_BASE_AND_SUBSCRIPT = re.compile(r"^(\\[A-Za-z]+|[A-Za-z])_(\{.*\})$")


def dotted(tex: str) -> str:
    """The time derivative of a symbol: the dot on its letter, not over its subscript
    (`\\dot{q}_{\\mathrm{tyre}}`)."""
    m = _BASE_AND_SUBSCRIPT.match(tex)
    if m and group_end(tex, m.start(2)) == len(tex):      # the subscript is one group
        return r"\dot{" + m.group(1) + "}_" + m.group(2)
    return r"\dot{" + tex + "}"


def _laws(se: StateEquations):
    """(element, kind, [assignments written by the element]) in declaration order."""
    eqs = se.equations
    by_origin: dict[str, list] = {}
    for a in eqs.assignments:
        by_origin.setdefault(a.origin, []).append(a)
    out = []
    for el in eqs.causal.graph.elements:
        kind = REGISTRY[el.kind]
        if kind.is_junction or el.name not in by_origin:
            continue
        out.append((el, kind, by_origin[el.name]))
    return out


def _hybrid_rows(se: StateEquations):
    """(section title, [(lhs symbol or text, expression, note)]) for the parts beyond ẋ = f."""
    eqs = se.equations
    out = []
    if se.blocks:
        rows = []
        for b in se.blocks:
            for r in b.residuals:
                rows.append(("0", r, f"Newton, loop through {b.origin}"))
        out.append(("Implicit algebraic loops (solved numerically at every evaluation)", rows))
    if eqs.discrete:
        out.append(("Discrete variables", [(d, sp.Float(v), "initial value") for d, v in
                                            zip(eqs.discrete, eqs.discrete_initial)]))
    for c in eqs.controllers:
        out.append((f"Controller {c.name} (every {c.period:g} s from t0 + {c.offset:g} s)",
                    [(sp.Symbol(t), e, "new value") for t, e in c.updates]))
    for e in eqs.events:
        when = {1: "rising", -1: "falling", 0: "either way"}[e.direction]
        out.append((f"Event {e.name} (when the guard crosses zero, {when})",
                    [("guard", e.condition, "")] + [(sp.Symbol(t), v, "set to") for t, v in e.sets]))
    return out


def render_equations(se: StateEquations, fmt: str = "latex", fragment: bool = False,
                     hide_identities: bool = False) -> str:
    """The equations of se as a LaTeX document (or its body, `fragment`), Markdown or text.
    `hide_identities` (LaTeX): junction and port equalities substituted, not listed."""
    if fmt == "latex":
        return _latex(se, fragment, hide_identities)
    if fmt == "markdown":
        return _markdown(se)
    if fmt == "text":
        return _text(se)
    raise ValueError(f"unknown format {fmt!r}")


def _state_rows(se):
    from ..passes.equations import state_description
    eqs = se.equations
    for i, s in enumerate(eqs.states):
        yield i, s, state_description(eqs, i).replace(" (∫ flow)", "").replace(" (∫ effort)", "")


# Units in the tables: siunitx where the host has it (version 3 defines \\unit), otherwise
# the same input upright in math
_UNIT_PREAMBLE = [r"\IfFileExists{siunitx.sty}{\usepackage{siunitx}}{}",
                  r"\providecommand\unit[1]{\ensuremath{\mathrm{#1}}}"]
_UNIT_TEXT = re.compile(r"^[A-Za-z0-9*/^.() +\-]*$")


def tex_unit(unit: str | None) -> str:
    """A unit for a table cell: `\\unit{kg.m/s^{2}}` (siunitx's literal form) from `kg*m/s**2`."""
    if not unit:
        return ""
    if not _UNIT_TEXT.match(unit) or unit.count("(") != unit.count(")"):
        return tex_text(unit)
    u = unit.replace("**", "^").replace("*", ".").replace(" ", "")
    u = re.sub(r"\^\(?(-?[0-9.]+)\)?", r"^{\1}", u)
    return r"\unit{" + u + "}"


# the widest note (an element's kind and name) kept beside its equation; a wider one is
# set on its own line by amsmath, so the right-hand side need not leave room for it
_NOTE_ROOM_PT = 150.0
# the gap between the columns of align* and the relation sign
_ALIGN_GAP_PT = 30.0
# a state equation is printed substituted down to states, inputs and parameters when it
# fits on this many rows; otherwise in terms of the sorted causal equations' variables
_SUBSTITUTED_ROWS = 2


def _is_identity(a) -> bool:
    """A junction or port equality: the right-hand side is one variable."""
    return isinstance(a.expr, sp.Symbol)


def _substituted_within(r, defs: dict, tx, room: float, depth: int = 30):
    """r with the sorted equations substituted level by level while it prints within room:
    the rate as close to states, inputs and parameters as fits."""
    for _ in range(depth):
        nxt = r.xreplace(defs)
        if nxt == r or sp.count_ops(nxt) > 60 * _SUBSTITUTED_ROWS or width_pt(tx(nxt)) > room:
            break
        r = nxt
    return r


def _align(lay: Layout, rows) -> list[str]:
    """align* of (lhs, relation, expr, note) rows, each right-hand side laid out to fit,
    the intermediates it needs listed before it."""
    out = []
    # every row's left side is set as wide as the widest one (one column of align*)
    lhs_pt = max((width_pt(lhs) for lhs, *_ in rows), default=0.0)
    lay.width = TEXT_WIDTH_PT - lhs_pt - _ALIGN_GAP_PT      # for the intermediates listed here
    for lhs, rel, expr, note in rows:
        tag = r"\text{" + note + "}" if note else None
        room = TEXT_WIDTH_PT - lhs_pt - _ALIGN_GAP_PT - (min(width_pt(tag), _NOTE_ROOM_PT) if tag else 0)
        body = lay.rows(expr, room) if isinstance(expr, sp.Basic) else [expr]
        for name, def_rows in lay.take():
            out.append(align_rows(name, ":=", def_rows))
        out.append(align_rows(lhs, rel, body, tag))
    return [r"\begin{align*}", " \\\\\n".join(out), r"\end{align*}"] if out else []


def _table(head: str, cols: str, rows: list[str]) -> list[str]:
    """A longtable (it breaks across pages) with a ruled head."""
    return [r"\begin{longtable}{" + cols + "}", head + r"\\ \hline\endhead"] + rows + [r"\end{longtable}"]


def _latex(se: StateEquations, fragment: bool, hide_identities: bool = False) -> str:
    eqs = se.equations
    g = eqs.causal.graph
    tx = _Tex(se)
    lay = Layout(tx, tx.names)
    L = []
    if not fragment:
        L += [r"\documentclass[10pt]{article}", r"\usepackage[margin=2cm]{geometry}", r"\usepackage{amsmath}",
              r"\usepackage{longtable}", *_UNIT_PREAMBLE, r"\allowdisplaybreaks", r"\begin{document}",
              r"\section*{Model \texttt{" + tex_text(g.name) + "}}"]
    if g.description:
        L.append(tex_text(g.description.strip()) + "\n")
    if g.parameters:
        L.append(r"\subsection*{Parameters}")
        L += _table("symbol & value & unit & description", r"lllp{0.5\linewidth}",
                    [f"${tx.names.get(sym(p.name)) or latex_name(p.name)}$ & {p.value:g} & {tex_unit(p.unit)} & "
                     f"{tex_text(p.description or '')}\\\\" for p in g.parameters])
    if g.inputs:
        L.append(r"\subsection*{Inputs}")
        L += _table("symbol & unit & description", r"llp{0.6\linewidth}",
                    [f"${latex_name(i.name)}$ & {tex_unit(i.unit)} & {tex_text(i.description or '')}\\\\"
                     for i in g.inputs])
    L.append(r"\subsection*{States}")
    if eqs.states:
        L += _table("state & symbol & description", r"llp{0.6\linewidth}",
                    [f"$x_{{{i + 1}}}$ & ${tx.names[s]}$ & {tex_text(desc)}\\\\" for i, s, desc in _state_rows(se)])
    else:
        L.append("The model has no states.")
    alias = {k: v for k, v in se.outputs.items()} if hide_identities else {}
    L.append(r"\subsection*{Constitutive laws (in the assigned causality)}")
    rows = []
    for name, kind, assigns, vector in vector_laws(_laws(se)):
        for a in assigns:
            if hide_identities and (a.target in alias or _is_identity(a)):
                continue
            lhs, rhs = a.target, a.expr.xreplace(alias) if alias else a.expr
            if vector:   # the three components' one law, in bold vectors
                lhs, rhs = vector_symbols(lhs, name, tx.names), vector_symbols(rhs, name, tx.names)
            rows.append((tx.names[lhs], "=", rhs,
                         f"{tex_text(kind.name)} {tex_text(name)}" + (" (x, y, z)" if vector else "")))
    L += _align(lay, rows)
    L.append(r"\subsection*{Sorted causal equations}")
    kept = [a for a in se.compact if not isinstance(a, ImplicitBlock)]
    if hide_identities:
        L.append(f"Evaluated top to bottom; the {len(eqs.assignments) - len(se.compact)} identities "
                 "(junction and port equalities) are substituted.")
        shown = kept
    else:
        L.append(f"Evaluated top to bottom; {len(eqs.assignments)} equations, of which "
                 f"{len(eqs.assignments) - len(se.compact)} are identities (junction and port equalities).")
        shown = eqs.assignments
    L += _align(lay, [(tx.names[a.target], ":=", a.expr, None) for a in shown])
    solved = {a.target for a in eqs.assignments if a.expr.has(Ddt)}
    if solved and not hide_identities:
        L.append(r"\subsection*{Derivative causality, eliminated}")
        L.append("The rates of the storages in derivative causality, solved in terms of the states.")
        L += _align(lay, [(tx.names[a.target], ":=", a.expr, None) for a in kept if a.target in solved])
    for title, hrows in _hybrid_rows(se):
        L.append(r"\subsection*{" + tex_text(title) + "}")
        lines = []
        for lhs, expr, note in hrows:
            left = lhs if isinstance(lhs, str) else tx.names.get(lhs, latex_name(str(lhs)))
            left = r"\text{guard}" if left == "guard" else left
            lines.append((left, "=" if left == "0" or "guard" in left else ":=", expr, None))
        L += _align(lay, lines)
    L.append(r"\subsection*{State equations}")
    if eqs.states:
        rows, compact = [], 0
        defs = {a.target: a.expr for a in kept}
        for s, f, r in zip(eqs.states, se.f, se.rates):
            room = _SUBSTITUTED_ROWS * (TEXT_WIDTH_PT - width_pt(tx.dot(s)) - _ALIGN_GAP_PT)
            small = sp.count_ops(f) < 60 * _SUBSTITUTED_ROWS and width_pt(tx(f)) <= room
            compact += not small
            rows.append((tx.dot(s), "=", f if small else _substituted_within(r, defs, tx, room), None))
        if compact:
            L.append(f"{compact} of the {len(eqs.states)} rates run over more than {_SUBSTITUTED_ROWS} lines "
                     "when substituted down to states, inputs and parameters; they are written in terms "
                     "of the sorted causal equations' variables, substituted as far as fits.")
        L += _align(lay, rows)
    if not fragment:
        L.append(r"\end{document}")
    return "\n".join(L) + "\n"


def _markdown(se: StateEquations) -> str:
    eqs = se.equations
    g = eqs.causal.graph
    tx = _Tex(se)
    L = [f"# Model `{g.name}`", ""]
    if g.description:
        L += [g.description.strip(), ""]
    if g.parameters:
        L += ["## Parameters", "", "| name | value | unit | description |", "|---|---|---|---|"]
        L += [f"| `{p.name}` | {p.value:g} | {p.unit or ''} | {p.description or ''} |" for p in g.parameters]
        L.append("")
    if g.inputs:
        L += ["## Inputs", "", "| name | unit | description |", "|---|---|---|"]
        L += [f"| `{i.name}` | {i.unit or ''} | {i.description or ''} |" for i in g.inputs]
        L.append("")
    L += ["## States", ""]
    L += [f"{i + 1}. `{s}` — {desc}" for i, s, desc in _state_rows(se)] or ["(none)"]
    L += ["", "## Constitutive laws", ""]
    for el, kind, assigns in _laws(se):
        for a in assigns:
            L.append(f"- {kind.name} `{el.name}`: ${tx.names[a.target]} = {tx(a.expr)}$")
    L += ["", "## Sorted causal equations", "", "$$", r"\begin{aligned}"]
    L.append(" \\\\\n".join(f"{tx.names[a.target]} &:= {tx(a.expr)}" for a in eqs.assignments))
    L += [r"\end{aligned}", "$$", ""]
    for title, rows in _hybrid_rows(se):
        L += [f"## {title}", ""]
        L += [f"- `{lhs}` {'=' if str(lhs) in ('0', 'guard') else ':='} ${tx(expr)}$" + (f" ({note})" if note else "")
              for lhs, expr, note in rows]
        L.append("")
    L += ["## State equations", ""]
    if eqs.states:
        L += ["$$", r"\begin{aligned}"]
        L.append(" \\\\\n".join(f"{tx.dot(s)} &= {tx(f)}" for s, f in zip(eqs.states, se.f)))
        L += [r"\end{aligned}", "$$"]
    return "\n".join(L) + "\n"


def _text(se: StateEquations) -> str:
    eqs = se.equations
    g = eqs.causal.graph
    L = [f"model {g.name}"]
    if g.parameters:
        L.append("parameters:")
        L += [f"  {p.name} = {p.value:g} {p.unit or ''}".rstrip() for p in g.parameters]
    if g.inputs:
        L.append("inputs: " + ", ".join(i.name for i in g.inputs))
    L.append("states:")
    L += [f"  x{i + 1} = {s}  ({desc})" for i, s, desc in _state_rows(se)]
    L.append("constitutive laws:")
    for el, kind, assigns in _laws(se):
        for a in assigns:
            L.append(f"  [{kind.name} {el.name}] {a.target} = {a.expr}")
    L.append("sorted causal equations:")
    L += [f"  {a.target} := {a.expr}" for a in eqs.assignments]
    for title, rows in _hybrid_rows(se):
        L.append(title[0].lower() + title[1:] + ":")
        L += [f"  {lhs} {'=' if str(lhs) in ('0', 'guard') else ':='} {expr}" + (f"  ({note})" if note else "")
              for lhs, expr, note in rows]
    L.append("state equations:")
    L += [f"  d({s})/dt = {f}" for s, f in zip(eqs.states, se.f)]
    return "\n".join(L) + "\n"
