"""0- and 1-junctions: power-conserving, any number of bonds.

Signs: a bond pointing into the junction counts +1, out of it −1.
  0-junction: all efforts equal, Σ ±f = 0; exactly one bond imposes the effort.
  1-junction: all flows equal,   Σ ±e = 0; exactly one bond imposes the flow.
"""
from __future__ import annotations

import sympy as sp

from .registry import ElementKind, ExactlyOne


def _junction(common_is_effort: bool):
    def relations(ctx):
        bonds = ctx.bonds()  # (e, f, direction, element sets effort on it)
        # the bond that imposes the common variable on the junction
        k = next(i for i, b in enumerate(bonds) if b[3] is (not common_is_effort))
        ek, fk, dk, _ = bonds[k]
        common, summed = (0, 1) if common_is_effort else (1, 0)
        for i, b in enumerate(bonds):
            if i != k:
                ctx.assign(b[common], bonds[k][common])
        # ±v by a sign test: int * Symbol goes through sympify and Mul's flattening (the same result, slower)
        total = sp.Add(*[(b[summed] if b[2] == 1 else -b[summed] if b[2] == -1 else b[2] * b[summed])
                         for i, b in enumerate(bonds) if i != k])
        ctx.assign(bonds[k][summed], -dk * total)
    return relations


KINDS = (
    ElementKind(
        name="0", family="junctions",
        description="common-effort junction: equal efforts, flows sum to zero",
        ports=None, laws=(), law_required=False, rule=ExactlyOne(odd=False),
        causality_doc="exactly one bond imposes effort on the junction",
        relations=_junction(common_is_effort=True),
    ),
    ElementKind(
        name="1", family="junctions",
        description="common-flow junction: equal flows, efforts sum to zero",
        ports=None, laws=(), law_required=False, rule=ExactlyOne(odd=True),
        causality_doc="exactly one bond imposes flow on the junction",
        relations=_junction(common_is_effort=False),
    ),
)
