"""`bgc check` on good and bad input: exit codes, gcc-style lines, code frames, JSON."""
from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from bgc.cli import main

ROOT = Path(__file__).resolve().parents[2]
QUARTER_CAR = ROOT / "models" / "quarter_car.yaml"
HEADLINE = re.compile(r"^(?P<file>.+?):(?P<line>\d+):(?P<col>\d+): (?P<sev>error|warning)\[(?P<code>BGC\d{3})\]: .+$")


def run(capsys, *args):
    rc = main(["check", *map(str, args)])
    cap = capsys.readouterr()
    return rc, cap.out, cap.err


def write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


BROKEN = """\
bgc: 1
model: broken
parameters:
  ks: 1000
elements:
  wall:   {type: Sf, flow: 0}
  j:      {type: "0"}
  spring: {type: C, stiffness: 2 * kss}
  gear:   {type: TF, ratio: 3}
bonds:
  - wall -> j
  - j -> spring
  - j -> gear.inn
"""


def test_valid_model_exits_0(capsys):
    rc, out, err = run(capsys, QUARTER_CAR)
    assert rc == 0 and "ok: model 'quarter_car'" in out and "4 states" in out


def test_verbose_lists_every_bond(capsys):
    rc, out, _ = run(capsys, "-v", QUARTER_CAR)
    assert rc == 0 and out.count("stroke at") == 10


def test_broken_model_exits_1_with_gcc_style_lines_in_file_order(tmp_path, capsys):
    p = write(tmp_path, "broken.yaml", BROKEN)
    rc, out, err = run(capsys, p)
    assert rc == 1 and "Traceback" not in out + err
    heads = [HEADLINE.match(line) for line in out.splitlines() if "error[" in line]
    assert all(heads), out
    found = [(int(m["line"]), int(m["col"]), m["code"]) for m in heads]
    assert found == [(8, 36, "BGC303"), (13, 15, "BGC204")]
    assert all(m["file"] == str(p) for m in heads)
    assert out.rstrip().endswith(f"{p}: 2 errors")


def test_code_frame_carets_sit_under_the_offending_token(tmp_path, capsys):
    p = write(tmp_path, "broken.yaml", BROKEN)
    _, out, _ = run(capsys, p)
    lines = out.splitlines()
    for i, line in enumerate(lines):
        m = HEADLINE.match(line)
        if not m:
            continue
        src, caret = lines[i + 1], lines[i + 2]
        start = caret.index("^")
        token = src[start:start + caret.count("^")]
        assert token in ("kss", "inn"), (src, caret)
    assert "did you mean 'ks'?" in out and "did you mean 'gear.in'?" in out


def test_malformed_yaml_still_gets_a_code_frame(tmp_path, capsys):
    p = write(tmp_path, "bad.yaml", "bgc: 1\nmodel: x\nelements: {a: {type: C\nbonds: []\n")
    rc, out, _ = run(capsys, p)
    assert rc == 1 and "error[BGC002]" in out and " | " in out and "^" in out


def test_json_output(tmp_path, capsys):
    p = write(tmp_path, "broken.yaml", BROKEN)
    rc, out, _ = run(capsys, "--format", "json", p)
    doc = json.loads(out)
    assert rc == 1 and doc["valid"] is False
    assert [(e["line"], e["column"], e["code"]) for e in doc["errors"]] == [(8, 36, "BGC303"), (13, 15, "BGC204")]
    assert {e["subject"] for e in doc["errors"]} == {"spring", "b3"}
    assert doc["errors"][0]["suggestion"] == "did you mean 'ks'?"


def test_json_of_several_files_is_a_list(tmp_path, capsys):
    p = write(tmp_path, "broken.yaml", BROKEN)
    rc, out, _ = run(capsys, "--format", "json", p, QUARTER_CAR)
    docs = json.loads(out)
    assert rc == 1 and [d["valid"] for d in docs] == [False, True]


def test_a_folder_is_searched_and_scenarios_are_skipped(tmp_path, capsys):
    write(tmp_path, "good.yaml", QUARTER_CAR.read_text(encoding="utf-8"))
    write(tmp_path, "sub/broken.yaml".replace("/", "_"), BROKEN)
    write(tmp_path, "run.yaml", "bgc: 1\nscenario: s\nmodel: good.yaml\ntime: {end: 1}\n")
    write(tmp_path, "notes.yaml", "just: notes\n")
    rc, out, _ = run(capsys, tmp_path)
    assert rc == 1
    assert "good.yaml: ok" in out and "sub_broken.yaml: 2 errors" in out
    assert "run.yaml" not in out and "notes.yaml" not in out


def test_a_scenario_given_by_name_is_explained(tmp_path, capsys):
    p = write(tmp_path, "run.yaml", "bgc: 1\nscenario: s\nmodel: good.yaml\ntime: {end: 1}\n")
    rc, out, _ = run(capsys, p)
    assert rc == 1 and "scenario file" in out


def test_missing_path_is_a_usage_error(tmp_path, capsys):
    rc, out, err = run(capsys, tmp_path / "nope.yaml")
    assert rc == 2 and "usage error" in err


# typer >= 0.16 raises its vendored copy of click's exceptions; bgc.cli.main must still
# answer them as usage errors (exit 2), not as internal errors.
@pytest.mark.parametrize("args", [["--preferred", "sideways", str(QUARTER_CAR)], ["--bogus", str(QUARTER_CAR)],
                                  ["--format", "xml", str(QUARTER_CAR)], []])
def test_bad_options_are_usage_errors(capsys, args):
    rc = main(["check", *args])
    assert rc == 2


@pytest.mark.parametrize("content", [b"\xff\xfe\x00\x01", b"bgc: 1\nmodel: \xc3\x28\n"])
def test_unreadable_bytes(tmp_path, capsys, content):
    p = tmp_path / "bin.yaml"
    p.write_bytes(content)
    rc, out, err = run(capsys, p)
    assert rc == 1 and "error[BGC001]" in out and "Traceback" not in out + err


def test_empty_file(tmp_path, capsys):
    p = write(tmp_path, "empty.yaml", "")
    rc, out, _ = run(capsys, p)
    assert rc == 1 and "error[BGC101]" in out and "empty" in out


def test_a_very_long_line_is_shown_as_a_window(tmp_path, capsys):
    expr = " + ".join(["ks"] * 200) + " + kss"
    p = write(tmp_path, "long.yaml", BROKEN.replace("2 * kss", expr).replace("  - j -> gear.inn\n", "  - j -> gear.in\n  - gear.out -> j\n"))
    rc, out, _ = run(capsys, p)
    assert rc == 1
    frame = [line for line in out.splitlines() if line.lstrip().startswith("8 |")]
    assert frame and len(frame[0]) < 140 and "…" in frame[0]
    caret = out.splitlines()[out.splitlines().index(frame[0]) + 1]
    assert frame[0][caret.index("^"):caret.index("^") + 3] == "kss"


def test_warnings_do_not_fail_the_check(tmp_path, capsys):
    rigid = ROOT / "models" / "examples" / "rigid_tf.yaml"
    rc, out, _ = run(capsys, rigid)
    assert rc == 0 and "warning[BGC402]" in out and "derivative causality" in out


def test_an_injection_attempt_is_just_an_error(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    p = write(tmp_path, "evil.yaml", BROKEN.replace("2 * kss", "\"__import__('os').system('touch pwned')\""))
    rc, out, err = run(capsys, p)
    assert rc == 1 and "error[BGC302]" in out and "'__import__'" in out
    assert not (tmp_path / "pwned").exists()


def test_render_keeps_the_suggestion_when_there_is_no_frame():
    from bgc.cli.render import render_diagnostic
    from bgc.errors import Span, error
    d = error("BGC203", "missing", Span("m.yaml", 99, 1), suggestion="did you mean 'x'?", notes=("n",))
    assert render_diagnostic(d, "a: 1\n").splitlines() == [
        "m.yaml:99:1: error[BGC203]: missing", "  = help: did you mean 'x'?", "  = note: n"]
    assert "= help" in render_diagnostic(d, None)
    d = error("BGC203", "missing", Span("m.yaml", 1, 4, 1), suggestion="did you mean 'x'?")
    frame = render_diagnostic(d, "a: 1\n").splitlines()
    assert frame[2].endswith("^ did you mean 'x'?")


# ------------------------------------------------------------------ composed models

COMPOSED = ROOT / "models" / "braking" / "abs_quarter_car_lib.yaml"


def test_composed_model_lists_instances_states_and_interface_causality(capsys):
    rc, out, _ = run(capsys, COMPOSED)
    assert rc == 0
    assert "3 states (car.body.p, front.wheel.p, car.body.q)" in out
    assert "instance front (../lib/wheel.yaml): states front.wheel.p; ports hub (bond b1: effort from inside); " \
           "axle (bond b2: flow from inside)" in out
    rc, out, _ = run(capsys, COMPOSED, "--format", "json")
    doc = json.loads(out)
    inst = {i["path"]: i for i in doc["instances"]}
    assert set(inst) == {"car", "front", "brake", "ecu"}
    hub = inst["front"]["ports"][0]
    assert hub == {"port": "hub", "target": "front.j_v", "bond": "b1", "effort_by": "front.j_v",
                   "flow_by": "car.j_v", "inside_sets": "effort"}
    assert inst["car"]["file"].endswith("models/lib/quarter_vehicle.yaml")


def test_submodel_file_checked_alone(capsys):
    rc, out, _ = run(capsys, ROOT / "models" / "lib" / "wheel.yaml")
    assert rc == 0 and "ok: submodel 'wheel', 4 elements, 3 bonds; ports hub → j_v, axle → j_w" in out
    assert "BGC704" in out


def test_error_in_a_submodel_shows_its_own_line_and_the_instance(capsys, tmp_path):
    lib = write(tmp_path, "wheel.yaml", (ROOT / "models" / "lib" / "wheel.yaml").read_text(encoding="utf-8")
                .replace("inertia: J_w,", "inertia: J_ww,"))
    top = write(tmp_path, "car.yaml", COMPOSED.read_text(encoding="utf-8")
                .replace("../lib/wheel.yaml", "wheel.yaml").replace("../lib/", str(ROOT / "models" / "lib") + "/"))
    rc, out, _ = run(capsys, top)
    assert rc == 1
    lines = out.splitlines()
    head = next(i for i, ln in enumerate(lines) if "error[BGC303]" in ln)
    assert lines[head].startswith(f"{lib}:") and "J_ww" in lines[head]
    assert "inertia: J_ww" in lines[head + 1]                      # the code frame is the submodel's line
    assert any("instantiated as 'front' at" in ln and "car.yaml:" in ln for ln in lines[head:head + 5])


# an inertia whose speed an input imposes: derivative causality that bgc simulate cannot
# eliminate (its momentum would need dv_in/dt), which check alone used to accept silently
DRIVEN_MASS = """\
bgc: 1
model: driven_mass
parameters: {m: 2.0, b: 0.5}
inputs:
  v_in: {unit: m/s}
elements:
  drive: {type: Sf, flow: v_in}
  j: {type: "1"}
  mass: {type: I, mass: m}
  fric: {type: R, resistance: b}
bonds: [drive -> j, j -> mass, j -> fric]
"""


def test_check_warns_about_a_model_simulate_refuses(tmp_path, capsys):
    p = write(tmp_path, "driven_mass.yaml", DRIVEN_MASS)
    rc, out, err = run(capsys, p)
    assert rc == 0 and "Traceback" not in out + err
    heads = [HEADLINE.match(line) for line in out.splitlines()]
    bgc501 = [h for h in heads if h and h["code"] == "BGC501"]
    assert len(bgc501) == 1 and bgc501[0]["sev"] == "warning"
    assert bgc501[0]["line"] == "9"  # the element `mass`
    assert "v_in" in out and "--strict" in out
    assert "ok: model 'driven_mass'" in out


def test_check_strict_makes_it_an_error(tmp_path, capsys):
    p = write(tmp_path, "driven_mass.yaml", DRIVEN_MASS)
    rc, out, err = run(capsys, "--strict", p)
    assert rc == 1 and "Traceback" not in out + err
    assert re.search(r"driven_mass\.yaml:9:\d+: error\[BGC501\]: .*mass.*derivative causality", out)
    rc, out, _ = run(capsys, "--strict", "--format", "json", p)
    doc = json.loads(out)
    assert rc == 1 and not doc["valid"]
    assert [d["code"] for d in doc["errors"]] == ["BGC501"]


def test_check_strict_accepts_derivative_causality_that_simulate_eliminates(capsys):
    rc, out, _ = run(capsys, "--strict", ROOT / "models" / "examples" / "rigid_tf.yaml")
    assert rc == 0 and "BGC501" not in out and "derivative causality: J2" in out
