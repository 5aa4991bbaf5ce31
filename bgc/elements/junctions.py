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
        others = [b for i, b in enumerate(bonds) if i != k]
        if dk in (1, -1) and all(b[2] in (1, -1) for b in others):
            # -dk·Σ d_i v_i built as one sum of ±v_i: the same expression as distributing -dk
            # over the sum (what Mul does), without building the sum twice or going through
            # sympify and Mul's flattening for each ±1 factor
            ctx.assign(bonds[k][summed], sp.Add(*[b[summed] if -dk * b[2] == 1 else -b[summed] for b in others]))
        else:
            ctx.assign(bonds[k][summed], -dk * sp.Add(*[b[2] * b[summed] for b in others]))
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
