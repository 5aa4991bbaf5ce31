"""Laws of expanded multibond elements, once in vector form.

A `dim: 3` element is expanded into components `E.x`, `E.y`, `E.z`. Where the three
components' laws are the same law (the y and z laws are the x law with the component's
own variables), the document prints it once with bold vectors,
`\\mathbf{f}_{\\mathrm{body},P} = \\frac{\\mathbf{p}_{\\mathrm{body},P}}{m}`, instead of three
scalar rows. Components with laws of their own (a diagonal inertia with Jx, Jy, Jz) stay
scalar.
"""
from __future__ import annotations

import re

import sympy as sp

from ..naming import latex_name, sym

COMPONENTS = ("x", "y", "z")
_BASE_AND_SUBSCRIPT = re.compile(r"^(\\[A-Za-z]+|[A-Za-z])(_\{.*\})$")


def bold(tex: str) -> str:
    """The bold (vector) form of a symbol's LaTeX: the letter bold, its subscript kept."""
    m = _BASE_AND_SUBSCRIPT.match(tex)
    if m:
        letter, sub = m.groups()
        return (r"\boldsymbol{" if letter.startswith("\\") else r"\mathbf{") + letter + "}" + sub
    return r"\boldsymbol{" + tex + "}"


def _swap(expr, base: str, a: str, b: str):
    """expr with every variable of component `base.a` renamed to that of `base.b`."""
    head = f"{base}.{a}."
    rep = {s: sym(f"{base}.{b}." + s.name[len(head):])
           for s in expr.free_symbols if s.name.startswith(head)}
    return expr.xreplace(rep) if rep else expr


def vector_laws(laws):
    """The laws [(el, kind, assignments)] with each vector element's three components,
    where they share one law, merged into (base name, kind, assignments of x, True);
    scalar entries as (el.name, kind, assignments, False). Order kept (a vector where its
    x component was)."""
    by_name = {el.name: (el, kind, assigns) for el, kind, assigns in laws}
    merged, out = set(), []
    for el, kind, assigns in laws:
        if el.name in merged:
            continue
        base, _, comp = el.name.rpartition(".")
        if comp == "x" and base and all(f"{base}.{c}" in by_name for c in COMPONENTS[1:]) \
                and _same_law(base, assigns, [by_name[f"{base}.{c}"] for c in COMPONENTS[1:]], kind):
            merged |= {f"{base}.{c}" for c in COMPONENTS[1:]}
            out.append((base, kind, assigns, True))
        else:
            out.append((el.name, kind, assigns, False))
    return out


def _same_law(base: str, assigns, others, kind) -> bool:
    """Every y and z law is the x law with its component's variables (the same expression
    tree, not merely an equal value: the printed vector law must read as each row)."""
    for c, (_, k, other) in zip(COMPONENTS[1:], others):
        if k is not kind or len(other) != len(assigns):
            return False
        by_target = {a.target.name: a for a in other}
        for a in assigns:
            b = by_target.get(_swap(a.target, base, "x", c).name)
            if b is None or _swap(a.expr, base, "x", c) != b.expr:
                return False
    return True


def vector_symbols(expr, base: str, names: dict):
    """expr with the variables of `base.x` as vector symbols (bold LaTeX added to names)."""
    head = f"{base}.x."
    rep = {}
    for s in expr.free_symbols:
        if s.name.startswith(head):
            v = sp.Symbol(f"{base}." + s.name[len(head):] + "[vec]")
            names[v] = bold(latex_name(f"{base}." + s.name[len(head):]))
            rep[s] = v
    return expr.xreplace(rep)
