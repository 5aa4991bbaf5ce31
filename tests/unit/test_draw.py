"""Bond-graph diagrams: the DOT text says what the causality says, for every model in models/."""
from __future__ import annotations

import re
from pathlib import Path

import pytest
from model_subset import per_model

from bgc.api import check_model, model_files
from bgc.draw import diagram_dot, render, renderer

ROOT = Path(__file__).resolve().parents[2]
MODELS = per_model(model_files([ROOT / "models"]))   # every model with --slow (tests/model_subset.py)
EDGE = re.compile(r'^\s*(e\d+) -> (e\d+) \[(.*)\];$')
NODE = re.compile(r'^\s*(e\d+) \[label=(.*)\];$')
ATTR = re.compile(r'(\w+)="((?:[^"\\]|\\.)*)"')


def edges(dot: str) -> dict[str, dict]:
    """Bond name (from the label) → the edge's attributes and end node ids."""
    out = {}
    for line in dot.splitlines():
        m = EDGE.match(line)
        if m and 'class="bond' in line:
            attrs = dict(ATTR.findall(m.group(3)))
            attrs.update(tail=m.group(1), head=m.group(2))
            out[attrs["tooltip"].split(":")[0].removeprefix("bond ")] = attrs
    return out


def stroke_end(attrs: dict) -> str | None:
    """Which end of the edge carries the causal stroke, read from the Graphviz arrow shapes."""
    head = "tee" in attrs.get("arrowhead", "")
    tail = "tee" in attrs.get("arrowtail", "") and attrs.get("dir") == "both"
    assert not (head and tail), attrs
    return "head" if head else "tail" if tail else None


@pytest.mark.parametrize("path", MODELS, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_model_draws(path, tmp_path):
    report = check_model(path)
    dot = diagram_dot(report)
    bonds = edges(dot)
    assert len(bonds) == len(report.graph.bonds)
    for b in report.graph.bonds:
        assert "lvee" in bonds[b.name]["arrowhead"]  # the half-arrow: power flows tail → head
    if report.causal is not None and report.causal.complete:
        assert all(stroke_end(a) is not None for a in bonds.values())
    if renderer() is not None:
        svg = render(dot, "svg").decode()
        assert svg.lstrip().startswith("<?xml") and "<svg" in svg
        assert svg.count('class="node') >= len(report.graph.elements)


def test_quarter_car_strokes_follow_the_causality_rules():
    """Strokes derived by hand (SCAP): a flow source receives effort; a C in integral causality
    imposes effort (stroke at the junction), an I receives it (stroke at the I); the rest follows."""
    report = check_model(ROOT / "models" / "quarter_car.yaml")
    bonds = edges(diagram_dot(report))
    by_hand = {"b1": "tail",   # road (Sf) receives effort from j_t
               "b2": "tail",   # tyre (C) imposes effort on j_t
               "b3": "head",   # the 0-junction j_t passes the tyre force to j_u
               "b4": "head",   # wheel (I) receives effort
               "b5": "tail", "b6": "tail",
               "b7": "tail",   # spring (C) imposes effort
               "b8": "tail",   # damper (R) gives effort from the flow of j_rel
               "b9": "head",
               "b10": "head"}  # body (I) receives effort
    assert {k: stroke_end(v) for k, v in bonds.items()} == by_hand
    # and the drawing agrees with the causality the compiler assigned, bond by bond
    for b, bc in zip(report.graph.bonds, report.causal.bonds):
        receiver = "head" if bc.effort_end == 0 else "tail"
        assert stroke_end(bonds[b.name]) == receiver
    # power direction: edges run tail → head of the bond as declared
    ids = {m.group(1): m.group(2) for m in map(NODE.match, diagram_dot(report).splitlines()) if m}
    assert 'Sf:road' in ids[bonds["b1"]["tail"]] and '"0"' in ids[bonds["b1"]["head"]]
    assert "state tyre.q" in ids[bonds["b2"]["head"]]


def test_derivative_causality_and_conflicts_are_marked():
    dot = diagram_dot(check_model(ROOT / "models" / "examples" / "rigid_tf.yaml"))
    assert re.search(r'label=<.*<TD>I:J2</TD>.*derivative causality</FONT>.*dashed', dot)
    assert "state J1.p" in dot
    report = check_model(ROOT / "tests" / "errors" / "causal_conflict.yaml")
    dot = diagram_dot(report)
    red = [line for line in dot.splitlines() if "#d62728" in line and "label=" in line and "->" not in line]
    assert {re.search(r'tooltip="\S+ (\w+)', line).group(1) for line in red} == {"s1", "s2", "j"}
    bonds = edges(dot)
    assert stroke_end(bonds["b3"]) is None and bonds["b3"]["style"] == "dashed"  # left without causality


def test_instances_are_clusters_unless_flat():
    report = check_model(ROOT / "models" / "braking" / "abs_quarter_car_lib.yaml")
    dot = diagram_dot(report)
    assert {"cluster_car", "cluster_front", "cluster_brake", "cluster_ecu"} <= set(re.findall(r'"(cluster_\w+)"', dot))
    assert 'label="R:drag"' in dot            # short names inside a cluster
    flat = diagram_dot(report, flat=True)
    assert "cluster_" not in flat and 'label="R:car.drag"' in flat
    assert edges(flat).keys() == edges(dot).keys()


def test_labels_are_quoted():
    from bgc.draw import _html, _q
    assert _q('a"b\\c\nd') == '"a\\"b\\\\c\\nd"'
    assert _html("<x & y>") == "&lt;x &amp; y&gt;"
