"""Rendering of diagnostics for people (gcc-style lines with a code frame).

Diagnostics go to standard error. On a terminal the severity is coloured (rich); with
NO_COLOR set, or into a file or a pipe, the text is plain, byte for byte what
`render_diagnostic` returns (FORCE_COLOR colours a pipe too).
"""
from __future__ import annotations

import sys

from ..errors import Diagnostic
from ..source import code_frame

_STYLES = {"error": "bold red", "warning": "bold yellow", "note": "bold cyan"}


def render_diagnostic(d: Diagnostic, text, doc=None) -> str:
    """`text` is the source the span points into; with `doc` (a SourceDoc) a span in another
    file of the model (a submodel) shows that file's line."""
    if doc is not None and d.span is not None:
        text = doc.text_of(d.span.file) if hasattr(doc, "text_of") else (text if d.span.file == doc.file else None)
    lines = [d.headline()]
    frame = code_frame(text, d.span) if text and d.span and d.span.line else ""
    if frame:
        if d.suggestion:
            frame += " " + d.suggestion
        lines.append(frame)
    elif d.suggestion:
        lines.append(f"  = help: {d.suggestion}")
    for n in d.notes:
        lines.append(f"  = note: {n}")
    return "\n".join(lines)


def _is_terminal(stream) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):
        return False


def _console(stream):
    """A rich Console writing to `stream` when it is a terminal (colours), else None (plain)."""
    import os
    if os.environ.get("NO_COLOR"):  # https://no-color.org: no styling at all, not even bold
        return None
    if not _is_terminal(stream) and not os.environ.get("FORCE_COLOR"):
        return None
    from rich.console import Console
    console = Console(file=stream, highlight=False, markup=False, emoji=False, soft_wrap=True)
    return console if console.color_system else None  # NO_COLOR, or a terminal without colours


def _styled(d: Diagnostic, rendered: str):
    from rich.text import Text
    t = Text(rendered)
    sev = d.severity.value
    head = rendered.split("\n", 1)[0]
    at = head.find(f"{sev}[{d.code}]")
    if at >= 0:
        t.stylize("bold", 0, at)
        t.stylize(_STYLES.get(sev, "bold"), at, at + len(sev) + len(d.code) + 2)
    return t


def print_diagnostics(diags, text: str | None, stream=None, doc=None) -> None:
    stream = stream if stream is not None else sys.stderr
    console = _console(stream) if diags else None
    for d in diags:
        rendered = render_diagnostic(d, text, doc)
        if console is None:
            print(rendered, file=stream)
        else:
            console.print(_styled(d, rendered))
