"""Files and names the system cannot use are clear errors (exit 1 or 2), never internal errors.

Only regular files of bounded size are read: a folder, /dev/zero (which reads for
ever), an empty or over-long name, or a name with a NUL byte, given on the command
line, as a scenario's `model:` or as a table's `csv:`, each gets its own message.
"""
from __future__ import annotations

import os
from pathlib import Path

import pytest

from bgc import source
from bgc.cli import main

ROOT = Path(__file__).resolve().parents[2]
QUARTER_CAR = ROOT / "models" / "quarter_car.yaml"
LONG = "y" * 300  # longer than NAME_MAX (255) of every common file system


def bgc(capsys, *args):
    rc = main([str(a) for a in args])
    cap = capsys.readouterr()
    text = cap.out + cap.err
    assert "internal error" not in text and "Traceback" not in text, text
    return rc, text


def scenario_with(tmp_path, model: str, extra: str = "") -> Path:
    p = tmp_path / "s.yaml"
    p.write_text(f"bgc: 1\nscenario: s\nmodel: {model}\n{extra}time: {{end: 0.01}}\n", encoding="utf-8")
    return p


@pytest.mark.parametrize("model, words", [
    (".", "it is a folder"),
    ('""', "the name is empty"),
    ("/dev/zero", "not a regular file"),
    (LONG, "File name too long"),
    ('"a\\0b.yaml"', "embedded null byte"),
], ids=["dot", "empty", "dev-zero", "too-long", "nul"])
def test_unusable_scenario_model_is_a_located_error(tmp_path, capsys, model, words):
    if model == "/dev/zero" and not os.path.exists("/dev/zero"):
        pytest.skip("no /dev/zero here")
    scenario = scenario_with(tmp_path, model)
    rc, text = bgc(capsys, "simulate", scenario, "-o", tmp_path / "out.h5")
    assert rc == 1, text
    assert f"{scenario}:3:8: error[BGC601]" in text and words in text, text
    assert LONG not in text  # long names are shortened in messages


def test_unusable_csv_table_is_a_located_error(tmp_path, capsys):
    scenario = scenario_with(tmp_path, QUARTER_CAR.as_posix(),
                             "inputs:\n  v_road: {type: table, csv: /dev/zero}\n")
    rc, text = bgc(capsys, "simulate", scenario, "-o", tmp_path / "out.h5")
    assert rc == 1 and f"{scenario}:5:" in text and "not a regular file" in text, text


@pytest.mark.parametrize("command", ["check", "simulate"])
def test_unusable_command_line_files(tmp_path, capsys, command):
    rc, text = bgc(capsys, command, "/dev/zero")
    assert rc == 1 and "not a regular file" in text
    rc, text = bgc(capsys, command, tmp_path / LONG)
    assert rc in (1, 2) and "File name too long" in text  # the name given is the location


def test_files_over_the_size_limit_are_refused_unread(tmp_path, monkeypatch):
    big = tmp_path / "big.yaml"
    big.write_text("bgc: 1\n" + "# padding\n" * 200, encoding="utf-8")
    monkeypatch.setattr(source, "MAX_FILE_BYTES", 1000)
    reads = []
    real_open = open
    monkeypatch.setattr("builtins.open", lambda *a, **k: reads.append(a) or real_open(*a, **k))
    doc, diags = source.load_source(big)
    assert doc is None and "larger than" in diags[0].message and diags[0].code == "BGC001"
    assert reads == []  # refused on its size, before opening it


def test_check_of_a_folder_without_models_says_there_is_nothing_to_check(tmp_path, capsys):
    (tmp_path / "notes.txt").write_text("not a model\n", encoding="utf-8")
    (tmp_path / "other.yaml").write_text("just: notes\n", encoding="utf-8")
    rc, text = bgc(capsys, "check", tmp_path)
    assert rc == 2 and "nothing to check" in text and str(tmp_path) in text
    # a scenario file is something to check (against its model, here missing)
    (tmp_path / "scenario.yaml").write_text("bgc: 1\nscenario: s\nmodel: m.yaml\n", encoding="utf-8")
    rc, text = bgc(capsys, "check", tmp_path)
    assert rc == 1 and "scenario.yaml: 1 error" in text
