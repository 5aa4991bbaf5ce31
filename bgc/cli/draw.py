"""`bgc draw`: the bond graph of a model as a Graphviz diagram."""
from __future__ import annotations

import sys
from enum import Enum
from pathlib import Path
from typing import Optional

import typer


class DrawFormat(str, Enum):
    svg = "svg"
    png = "png"
    pdf = "pdf"
    dot = "dot"


def draw(
    model: Path = typer.Argument(..., metavar="MODEL", help="model file"),
    output: Path = typer.Option(..., "-o", "--output", metavar="FILE",
                                help="picture to write: .svg, .png, .pdf or .dot (Graphviz text)"),
    flat: bool = typer.Option(False, "--flat", help="draw submodel instances expanded, not as clusters"),
    fmt: Optional[DrawFormat] = typer.Option(None, "--format", help="format, when the suffix does not say"),
) -> None:
    """Draw MODEL's bond graph: half-arrows in the power direction, causal strokes, states,
    derivative causality and causal conflicts marked, submodel instances as clusters."""
    from ..draw import draw_model
    from .render import print_diagnostics
    path, report = draw_model(model, output, flat, fmt.value if fmt else None)
    conflicts = [d for d in report.errors if d.code == "BGC401"]
    if conflicts:
        print_diagnostics(conflicts, report.doc.text if report.doc else None, sys.stderr)
    note = f" ({len(conflicts)} causal conflict(s) drawn in red)" if conflicts else ""
    print(f"wrote {path}: {len(report.graph.elements)} elements, {len(report.graph.bonds)} bonds{note}")
