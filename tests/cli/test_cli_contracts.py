"""Contracts every command keeps: `-o -` writes to stdout (or is refused with the reason),
`-` reads a model from stdin, --format json has one shape, --help shows readable metavars."""
from __future__ import annotations

import io
import json
import re
from pathlib import Path

import pytest

from bgc.cli import main

ROOT = Path(__file__).resolve().parents[2]
QUARTER_CAR = ROOT / "models" / "quarter_car.yaml"


def run(capsys, *args, stdin: str | None = None, monkeypatch=None):
    if stdin is not None:
        monkeypatch.setattr("sys.stdin", io.TextIOWrapper(io.BytesIO(stdin.encode())))
    rc = main([*map(str, args)])
    cap = capsys.readouterr()
    return rc, cap.out, cap.err


@pytest.mark.parametrize("fmt", ["text", "markdown", "latex"])
def test_export_equations_to_stdout_with_dash(capsys, fmt):
    rc, to_stdout, err = run(capsys, "export", "equations", QUARTER_CAR, "--format", fmt)
    assert rc == 0 and err == ""
    rc, dash, err = run(capsys, "export", "equations", QUARTER_CAR, "--format", fmt, "-o", "-")
    assert rc == 0 and err == "" and dash == to_stdout and "wrote" not in dash


def test_export_from_stdin_equals_export_of_the_file(capsys, monkeypatch):
    text = QUARTER_CAR.read_text(encoding="utf-8")
    _, from_file, _ = run(capsys, "export", "equations", QUARTER_CAR, "--format", "text")
    rc, from_stdin, err = run(capsys, "export", "equations", "-", "--format", "text", "-o", "-",
                              stdin=text, monkeypatch=monkeypatch)
    assert rc == 0 and err == "" and from_stdin == from_file
    rc, module, err = run(capsys, "export", "python", "-", stdin=text, monkeypatch=monkeypatch)
    assert rc == 0 and "(<stdin>)" in module and "STATES = (" in module
    compile(module, "<generated>", "exec")


def test_a_composed_model_on_stdin_finds_its_submodels_from_the_cwd(capsys, monkeypatch):
    braking = ROOT / "models" / "braking"
    text = (braking / "abs_quarter_car_lib.yaml").read_text(encoding="utf-8")
    monkeypatch.chdir(braking)
    rc, out, err = run(capsys, "export", "equations", "-", "--format", "text", stdin=text, monkeypatch=monkeypatch)
    assert rc == 0, err
    assert "front.wheel.p" in out
    monkeypatch.chdir(ROOT)   # elsewhere the relative ../lib/ paths do not exist: a located error
    rc, out, err = run(capsys, "export", "equations", "-", stdin=text, monkeypatch=monkeypatch)
    assert rc == 1 and "<stdin>:" in err and "BGC701" in err and "Traceback" not in err


def test_bad_model_on_stdin_is_located(capsys, monkeypatch):
    rc, out, err = run(capsys, "export", "equations", "-", stdin="bgc: 1\nmodel: m\nelements:\n  a: {type: Q}\n",
                       monkeypatch=monkeypatch)
    assert rc == 1 and out == "" and re.search(r"^<stdin>:4:\d+: error\[BGC201\]", err, re.M)


@pytest.mark.parametrize("args, why", [
    (["simulate", ROOT / "models" / "quarter_car_bump.yaml"], "HDF5, which needs a seekable file"),
    (["export", "c", QUARTER_CAR], "writes two files"),
    (["export", "fmu", QUARTER_CAR], "zip archive"),
    (["freqresp", QUARTER_CAR, "--outputs", "body.f"], "HDF5, which needs a seekable file"),
    (["draw", QUARTER_CAR], "format follows the file's suffix"),
    (["plot", ROOT / "no.h5", "body.f"], "format follows the file's suffix"),
    (["tyre-curves"], "format follows the file's suffix"),
])
def test_dash_output_refused_where_a_pipe_cannot_hold_the_result(capsys, args, why):
    rc, out, err = run(capsys, *args, "-o", "-")
    assert rc == 2 and out == "" and why in err and "Traceback" not in err


def test_elements_json_has_the_same_shape_both_ways(capsys):
    _, a, _ = run(capsys, "elements", "--json")
    _, b, _ = run(capsys, "elements", "--format", "json")
    assert a == b and isinstance(json.loads(a), list)


COMMANDS = [["check"], ["simulate"], ["export", "equations"], ["export", "python"], ["export", "c"],
            ["export", "fmu"], ["linearize"], ["freqresp"], ["plot"], ["draw"], ["sweep"], ["sweep-map"],
            ["tyre-curves"], ["elements"], ["schema"]]


@pytest.mark.parametrize("command", COMMANDS, ids=" ".join)
def test_help_shows_named_metavars(capsys, monkeypatch, command):
    monkeypatch.setenv("COLUMNS", "200")
    monkeypatch.setenv("NO_COLOR", "1")
    rc, out, err = run(capsys, *command, "--help")
    assert rc == 0, err
    # typer's generic placeholders for a str, a number or a list of str say nothing about the value
    options = [line for line in out.splitlines() if re.match(r"^│\s+(\*\s+)?--", line)]
    assert options
    for line in options:
        for generic in ("TEXT", "<str>", "<list[str]>", "<float>", "<int>", "<list[Path]>", "<path>"):
            assert generic not in line, (generic, line)
    usage = next(line for line in out.splitlines() if "Usage:" in line)
    for arg in re.findall(r"\{(\w[^}]*)\}", usage):
        assert arg.isupper() or "." in arg or "|" in arg, usage   # MODEL, SCENARIO, RESULTS.nc, PATH
