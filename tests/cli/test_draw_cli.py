"""`bgc draw`: formats from the suffix, exit codes, and what it prints."""
from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from bgc.cli import main
from bgc.draw import renderer

ROOT = Path(__file__).resolve().parents[2]
QC = ROOT / "models" / "quarter_car.yaml"


def run(capsys, *args):
    rc = main(["draw", *map(str, args)])
    cap = capsys.readouterr()
    return rc, cap.out, cap.err


def test_dot_needs_no_graphviz(tmp_path, capsys):
    rc, out, _ = run(capsys, QC, "-o", tmp_path / "qc.dot")
    assert rc == 0 and "11 elements, 10 bonds" in out
    assert (tmp_path / "qc.dot").read_text().startswith('digraph "quarter_car"')


@pytest.mark.skipif(renderer() is None, reason="no Graphviz renderer (dot or graphviz-pure)")
@pytest.mark.parametrize("fmt,magic", [("svg", b"<?xml"), ("png", b"\x89PNG")])
def test_pictures(tmp_path, capsys, fmt, magic):
    rc, _, err = run(capsys, ROOT / "models" / "braking" / "abs_quarter_car_lib.yaml", "-o", tmp_path / f"g.{fmt}")
    assert rc == 0, err
    assert (tmp_path / f"g.{fmt}").read_bytes().startswith(magic)


def test_format_option_and_flat(tmp_path, capsys):
    rc, _, _ = run(capsys, ROOT / "models" / "braking" / "abs_quarter_car_lib.yaml", "-o", tmp_path / "g.txt",
                   "--format", "dot", "--flat")
    assert rc == 0 and "cluster_" not in (tmp_path / "g.txt").read_text()


def test_conflict_is_drawn_and_reported(tmp_path, capsys):
    rc, out, err = run(capsys, ROOT / "tests" / "errors" / "causal_conflict.yaml", "-o", tmp_path / "c.dot")
    assert rc == 0 and "1 causal conflict(s) drawn in red" in out
    assert "error[BGC401]" in err


def test_bad_input(tmp_path, capsys):
    rc, _, err = run(capsys, QC, "-o", tmp_path / "g.jpg")
    assert rc == 2 and "cannot tell the drawing format" in err
    rc, _, err = run(capsys, tmp_path / "missing.yaml", "-o", tmp_path / "g.svg")
    assert rc == 2 and "no such model file" in err
    rc, _, err = run(capsys, ROOT / "tests" / "errors" / "unknown_symbol.yaml", "-o", tmp_path / "g.dot")
    assert rc == 1 and "error[BGC303]" in err and not (tmp_path / "g.dot").exists()


@pytest.mark.skipif(shutil.which("graphviz-pure") is None, reason="graphviz-pure not installed")
def test_graphviz_pure_renders_svg_and_says_it_has_no_pdf(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("BGC_DOT", "graphviz-pure")
    rc, _, _ = run(capsys, QC, "-o", tmp_path / "g.svg")
    assert rc == 0 and b"graphviz-pure" in (tmp_path / "g.svg").read_bytes()
    rc, _, err = run(capsys, QC, "-o", tmp_path / "g.pdf")
    assert rc == 1 and "not PDF" in err and not (tmp_path / "g.pdf").exists()


@pytest.mark.skipif(shutil.which("dot") is None, reason="Graphviz's dot not installed")
def test_graphviz_dot_renders_pdf(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("BGC_DOT", "dot")
    rc, _, err = run(capsys, QC, "-o", tmp_path / "g.pdf")
    assert rc == 0, err
    assert (tmp_path / "g.pdf").read_bytes().startswith(b"%PDF")
