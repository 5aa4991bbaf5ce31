"""Bond-graph diagrams: a checked model → Graphviz DOT text → SVG/PNG/PDF.

Notation: junctions are `0` and `1`, elements `KIND:name` (`TF:ratio`, `GY:modulus`
with the element's name below). A bond is an edge from its tail to its head (the
power direction) ending in a half-arrow; after causality assignment its causal
stroke (`tee`) sits at the end that receives effort. Storage elements with a state
are drawn in a filled box naming the state; storage elements in derivative
causality in a dashed orange box; elements and junctions named by a causal
conflict (BGC401) in red, and bonds left without causality dashed grey. Signal
blocks are dashed boxes joined by full arrows (active bonds) to what they read and
to the elements whose laws use them. Submodel instances are clusters unless `flat`.

Rendering uses Graphviz's `dot` when it is on PATH, else the pip-installable
`graphviz-pure` (SVG and PNG only).
"""
from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

from .errors import BgcError, UsageError

FORMATS = ("dot", "svg", "png", "pdf")
JUNCTIONS = {"0", "1"}
STORAGE = {"C", "I", "CF", "IF"}
MODULUS_KINDS = {"TF", "MTF", "GY", "MGY"}  # drawn as KIND:modulus, the usual notation
MAX_LAW_LABEL = 14  # a longer modulus is shown by the element's name instead

STATE_FILL = "#dbe9f6"
DERIVATIVE_FILL = "#fde3c8"
CONFLICT = "#d62728"


def _q(text: str) -> str:
    """A DOT double-quoted string."""
    return '"' + str(text).replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def _html(text: str) -> str:
    return (str(text).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
            .replace('"', "&quot;"))


def _two_lines(top: str, bottom: str) -> str:
    """An HTML label: `top`, and `bottom` smaller. A table, not <BR/>: with <BR/> an underscore
    of the first line is drawn into the second by both renderers."""
    return (f'<<TABLE BORDER="0" CELLBORDER="0" CELLSPACING="0" CELLPADDING="1"><TR><TD>{_html(top)}</TD></TR>'
            f'<TR><TD><FONT POINT-SIZE="9">{_html(bottom)}</FONT></TD></TR></TABLE>>')


def _short(name: str, owner: str | None) -> str:
    return name[len(owner) + 1:] if owner and name.startswith(owner + ".") else name


def _owner(name: str, paths: list[str]) -> str | None:
    """The innermost instance path `name` belongs to."""
    best = None
    for p in paths:
        if name.startswith(p + ".") and (best is None or len(p) > len(best)):
            best = p
    return best


class Diagram:
    """What the DOT text is made from: the check report of one model file."""

    def __init__(self, report, flat: bool = False):
        self.report = report
        self.graph = report.graph
        self.causal = report.causal
        h = getattr(report.doc, "hierarchy", None)
        self.instances = [] if flat or h is None else list(h.instances)
        self.paths = [i.path for i in self.instances]
        self.flat = flat
        self.derivative = set(self.causal.derivative) if self.causal else set()
        self.states = self._states()
        self.conflict_nodes, self.conflict_bonds = self._conflicts()
        self.ids: dict[str, str] = {}

    def _states(self) -> dict[str, list[str]]:
        """Element → its state variables (storage in integral causality; also the positions
        some elements integrate for a modulus, e.g. a mass's q)."""
        out: dict[str, list[str]] = {}
        if self.causal is None:
            return out
        elements = {e.name for e in self.graph.elements}
        for s in self.causal.states:
            el = s.rpartition(".")[0]
            if el in elements:
                out.setdefault(el, []).append(s)
        return out

    def _conflicts(self) -> tuple[set[str], set[int]]:
        nodes: set[str] = set()
        for d in self.report.diagnostics:
            if d.code == "BGC401" and d.subject:
                nodes.add(d.subject)
                for note in d.notes:
                    if note.startswith("elements involved:"):
                        nodes |= {n.strip() for n in note.split(":", 1)[1].split(",") if n.strip()}
        bonds = set()
        if self.causal is not None:
            bonds = {bc.bond for bc in self.causal.bonds if bc.effort_end not in (0, 1)}
        return nodes, bonds

    # ---------------------------------------------------------------- nodes

    def _node(self, e, owner: str | None) -> str:
        name = _short(e.name, owner)
        attrs = {"tooltip": f"{e.kind} {e.name}" + (f": {e.description}" if e.description else "")}
        if e.kind in JUNCTIONS:
            label = _q(e.kind)
            attrs.update(shape="circle", width="0.3", fixedsize="true", color="none", fontsize="16")
        elif e.kind in MODULUS_KINDS and e.law is not None and len(e.law.text) <= MAX_LAW_LABEL:
            label = _two_lines(f"{e.kind}:{e.law.text}", name)
        else:
            label = _q(f"{e.kind}:{name}")
        if e.name in self.states:
            state = ", ".join(_short(x, owner) for x in self.states[e.name])
            label = _two_lines(f"{e.kind}:{name}", f"state {state}")
            attrs.update(shape="box", style="rounded,filled", fillcolor=STATE_FILL)
        elif e.name in self.derivative:
            label = _two_lines(f"{e.kind}:{name}", "derivative causality")
            attrs.update(shape="box", style="rounded,filled,dashed", fillcolor=DERIVATIVE_FILL, color="#d9822b")
        if e.name in self.conflict_nodes:
            attrs.update(color=CONFLICT, fontcolor=CONFLICT, penwidth="2")
            if attrs.get("shape") not in ("box", "circle"):
                attrs["shape"] = "box"
            if attrs.get("shape") == "circle":
                attrs.update(color=CONFLICT)
            attrs["tooltip"] += " (causal conflict)"
        nid = self.ids[e.name]
        return f"{nid} [label={label}" + "".join(f", {k}={_q(v)}" for k, v in attrs.items()) + "];"

    def _signal_node(self, s, owner: str | None) -> str:
        nid = self.ids[s.name]
        tip = f"{s.kind} {s.name}" + (f": {s.description}" if s.description else "")
        return (f"{nid} [label={_q(_short(s.name, owner))}, shape=box, style=dashed, fontsize=10, "
                f"color=\"#7f7f7f\", tooltip={_q(tip)}];")

    # ---------------------------------------------------------------- edges

    def _bond(self, b) -> str:
        t, h = self.ids[b.tail.element], self.ids[b.head.element]
        attrs = {"label": _short(b.name, _owner(b.name, self.paths)), "tooltip": f"bond {b.name}: {b.tail.element} -> {b.head.element}"}
        stroke = None
        if self.causal is not None:
            bc = self.causal.bonds[b.index]
            if bc.effort_end in (0, 1):
                stroke = "head" if bc.effort_end == 0 else "tail"  # the end that receives effort
                attrs["tooltip"] += f"; effort by {b.end(bc.effort_end).element} ({bc.reason})"
        if stroke == "head":
            attrs.update(arrowhead="teelvee", arrowtail="none", dir="forward")
        elif stroke == "tail":
            attrs.update(arrowhead="lvee", arrowtail="tee", dir="both")
        else:
            attrs.update(arrowhead="lvee", dir="forward")
        attrs["class"] = f"bond stroke-{stroke or 'none'}"
        if {b.tail.element, b.head.element} <= self.conflict_nodes:
            attrs.update(color=CONFLICT, fontcolor=CONFLICT)
        if b.index in self.conflict_bonds and self.causal is not None:
            attrs.update(style="dashed", color="#9a9a9a", fontcolor="#9a9a9a")
        if b.pseudo:
            attrs["style"] = "dotted"
        return f"{t} -> {h} [" + ", ".join(f"{k}={_q(v)}" for k, v in attrs.items()) + "];"

    def _active_bonds(self) -> list[str]:
        """Signal blocks: what they read (element variables, other blocks) and who uses them."""
        g = self.graph
        blocks = {s.name for s in g.signals}
        elements = {e.name for e in g.elements}
        out: set[tuple[str, str]] = set()

        def names(value):
            if hasattr(value, "free_symbols"):
                return [str(x) for x in value.free_symbols]
            if isinstance(value, tuple):
                return [n for v in value for n in names(v)]
            return []

        def source(n: str) -> str | None:
            if n in blocks:
                return n
            el = n.rpartition(".")[0]
            while el:  # `front.tyre.v.f` → element `front.tyre`
                if el in elements:
                    return el
                el = el.rpartition(".")[0]
            return None

        for s in g.signals:
            for _, v in s.values:
                for n in names(v):
                    src = source(n)
                    if src and src != s.name:
                        out.add((src, s.name))
        for e in g.elements:
            for law in (e.laws or ((e.law,) if e.law else ())):
                for n in names(law.expr):
                    if n in blocks:
                        out.add((n, e.name))
        return [f"{self.ids[a]} -> {self.ids[b]} [arrowhead=normal, style=dashed, color=\"#7f7f7f\", "
                f"arrowsize=0.7, class=\"active\"];" for a, b in sorted(out)]

    # ---------------------------------------------------------------- whole graph

    def dot(self) -> str:
        g = self.graph
        for i, e in enumerate(g.elements):
            self.ids[e.name] = f"e{i}"
        for i, s in enumerate(g.signals):
            self.ids[s.name] = f"s{i}"
        members: dict[str | None, list[str]] = {}
        for e in g.elements:
            owner = _owner(e.name, self.paths)
            members.setdefault(owner, []).append(self._node(e, owner))
        for s in g.signals:
            owner = _owner(s.name, self.paths)
            members.setdefault(owner, []).append(self._signal_node(s, owner))
        title = g.name + (" (causal conflict)" if self.conflict_nodes else
                          " (submodel: causality is assigned where it is instantiated)" if g.interface else "")
        lines = [f"digraph {_q(g.name)} {{",
                 f"  graph [rankdir=LR, label={_q(title)}, labelloc=t, fontsize=14, fontname=\"Helvetica\", "
                 "nodesep=0.35, ranksep=0.55];",
                 "  node [shape=plaintext, fontname=\"Helvetica\", fontsize=12];",
                 "  edge [fontname=\"Helvetica\", fontsize=8, arrowsize=1.3, penwidth=1.2];"]
        lines += ["  " + n for n in members.get(None, [])]
        children: dict[str | None, list] = {}
        for inst in self.instances:
            children.setdefault(_owner(inst.path, self.paths), []).append(inst)

        def cluster(inst, depth: int):
            pad = "  " * depth
            out = [f"{pad}subgraph {_q('cluster_' + inst.path)} {{",
                   f"{pad}  label={_q(inst.path + ': ' + Path(inst.definition).stem)}; style=rounded; "
                   "color=\"#8c8c8c\"; fontsize=11;"]
            out += [pad + "  " + n for n in members.get(inst.path, [])]
            for child in children.get(inst.path, []):
                out += cluster(child, depth + 1)
            out.append(pad + "}")
            return out

        for inst in children.get(None, []):
            lines += cluster(inst, 1)
        lines += ["  " + self._bond(b) for b in g.bonds]
        lines += ["  " + a for a in self._active_bonds()]
        for k, (port, element, _) in enumerate(g.interface):
            lines.append(f"  p{k} [label={_q(port)}, shape=cds, fontsize=10, tooltip={_q('port ' + port)}];")
            if element in self.ids:
                lines.append(f"  p{k} -> {self.ids[element]} [dir=none, style=dotted];")
        lines.append("}")
        return "\n".join(lines) + "\n"


def diagram_dot(report, flat: bool = False) -> str:
    """The DOT text of a model's bond graph (see the module docstring for the notation)."""
    return Diagram(report, flat).dot()


def renderer() -> list[str] | None:
    """The Graphviz command to use: `dot` (Graphviz) or `graphviz-pure`; None if neither."""
    for name in (os.environ.get("BGC_DOT"), "dot", "graphviz-pure"):
        if name and shutil.which(name):
            return [shutil.which(name)]
    return None


def render(dot_text: str, fmt: str) -> bytes:
    """Lay out and render DOT text; BgcError with what to install when it cannot."""
    if fmt not in FORMATS:
        raise UsageError(f"unknown drawing format '{fmt}' (use one of: {', '.join(FORMATS)})")
    if fmt == "dot":
        return dot_text.encode()
    cmd = renderer()
    if cmd is None:
        raise BgcError(f"drawing {fmt.upper()} needs Graphviz: pip install 'bgc[draw]' (graphviz-pure) or "
                       "apt-get install graphviz; `-o FILE.dot` writes the DOT text without it")
    pure = Path(cmd[0]).name.startswith("graphviz-pure")
    if pure and fmt == "pdf":
        raise BgcError("graphviz-pure renders SVG and PNG, not PDF: install Graphviz (apt-get install graphviz) "
                       "for PDF, or write SVG")
    extra = ["-Gdpi=150"] if fmt == "png" else []
    with tempfile.TemporaryDirectory(prefix="bgc-draw-") as tmp:
        src = Path(tmp) / "graph.dot"
        src.write_text(dot_text, encoding="utf-8")
        out = Path(tmp) / f"graph.{fmt}"
        proc = subprocess.run(cmd + [f"-T{fmt}", *extra, str(src), "-o", str(out)],
                              capture_output=True, text=True, timeout=300)
        if proc.returncode != 0 and "init_rank" in proc.stderr:
            # dot's classic ranking fails on some clustered graphs ("trouble in init_rank",
            # sofc_system with Graphviz 2.43); its newer ranker lays them out
            proc = subprocess.run(cmd + [f"-T{fmt}", "-Gnewrank=true", *extra, str(src), "-o", str(out)],
                                  capture_output=True, text=True, timeout=300)
        if proc.returncode != 0 or not out.exists():
            raise BgcError(f"{Path(cmd[0]).name} failed to render {fmt}: {proc.stderr.strip()[:500]}")
        return out.read_bytes()


def write_atomic(path: Path, data: bytes) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


CAUSAL_CODES = {"BGC401", "BGC402", "BGC403"}  # causality problems: drawn (highlighted), not refused


def draw_model(model, output, flat: bool = False, fmt: str | None = None):
    """Check MODEL and write its diagram to OUTPUT (format from the suffix unless `fmt`).
    Returns (path, report). A causal conflict is drawn highlighted; other errors raise ModelError."""
    from .api import check_model
    from .errors import ModelError
    model, output = Path(model), Path(output)
    if not model.is_file():
        raise UsageError(f"no such model file: {model}")
    fmt = (fmt or output.suffix.lstrip(".")).lower()
    if fmt not in FORMATS:
        raise UsageError(f"cannot tell the drawing format from '{output.name}': use a .svg, .png, .pdf or .dot "
                         "file, or --format")
    report = check_model(model)
    blocking = [d for d in report.errors if d.code not in CAUSAL_CODES]
    if report.graph is None or blocking:
        raise ModelError(report.diagnostics, report.doc)
    data = render(diagram_dot(report, flat), fmt)
    return write_atomic(output, data), report
