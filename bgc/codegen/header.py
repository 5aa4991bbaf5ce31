"""The input and parameter vectors as header lines, shared by the Python and C writers."""
from __future__ import annotations


def input_parameter_lines(g, eqs, model_inputs, discrete) -> list[str]:
    """Lines listing u (inputs, then discrete variables) and p, with units and descriptions."""
    out = ["Input vector u (inputs, then discrete variables):" if (model_inputs or discrete)
           else "Input vector u: (none)"]
    for i, inp in enumerate(g.inputs):
        out.append(f"    u[{i}]  {inp.name:<20} [{inp.unit or '-'}] {inp.description or ''}".rstrip())
    for j, d in enumerate(discrete):
        out.append(f"    u[{len(model_inputs) + j}]  {d:<20} discrete, initial {eqs.discrete_initial[j]!r}")
    out.append("Parameter vector p:" if g.parameters else "Parameter vector p: (none)")
    for i, p in enumerate(g.parameters):
        out.append(f"    p[{i}]  {p.name:<20} = {p.value!r} [{p.unit or '-'}] {p.description or ''}".rstrip())
    return out
