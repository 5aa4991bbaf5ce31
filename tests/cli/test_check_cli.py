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
    """(exit code, everything shown: stdout then stderr, stderr). JSON goes to stdout and
    nothing to stderr, so `json.loads` of the second works for --format json."""
    rc = main(["check", *map(str, args)])
    cap = capsys.readouterr()
    return rc, cap.out + cap.err, cap.err


def streams(capsys, *args):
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
    rc, out, err = streams(capsys, p)
    assert rc == 1 and "Traceback" not in out + err
    heads = [HEADLINE.match(line) for line in err.splitlines() if "error[" in line]
    assert all(heads), err
    found = [(int(m["line"]), int(m["col"]), m["code"]) for m in heads]
    assert found == [(8, 36, "BGC303"), (13, 15, "BGC204")]
    assert all(m["file"] == str(p) for m in heads)
    # diagnostics on stderr (plain: not a terminal), the verdict alone on stdout
    assert out == f"{p}: 2 errors\n"
    assert "\x1b[" not in err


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
    rc, out, err = streams(capsys, "--format", "json", p)
    [doc] = json.loads(out)   # one file: a list of one report, like several files and a folder
    assert err == ""
    assert rc == 1 and doc["valid"] is False and doc["kind"] == "model"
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
    assert "notes.yaml" not in out
    # the scenario is checked against its model, without running it
    assert "run.yaml: ok: scenario 's' of " in out


def test_a_scenario_of_a_missing_model_is_an_error(tmp_path, capsys):
    p = write(tmp_path, "run.yaml", "bgc: 1\nscenario: s\nmodel: good.yaml\ntime: {end: 1}\n")
    rc, out, err = streams(capsys, p)
    assert rc == 1 and out == f"{p}: 1 error\n"
    assert f"{p}:3:8: error[BGC601]: model file 'good.yaml' not found" in err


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
    rc, out, _ = streams(capsys, COMPOSED, "--format", "json")
    [doc] = json.loads(out)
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
    rc, out, _ = streams(capsys, "--strict", "--format", "json", p)
    [doc] = json.loads(out)
    assert rc == 1 and not doc["valid"]
    assert [d["code"] for d in doc["errors"]] == ["BGC501"]


def test_check_strict_accepts_derivative_causality_that_simulate_eliminates(capsys):
    rc, out, _ = run(capsys, "--strict", ROOT / "models" / "examples" / "rigid_tf.yaml")
    assert rc == 0 and "BGC501" not in out and "derivative causality: J2" in out


def test_json_has_one_shape_for_a_file_several_files_and_a_folder(tmp_path, capsys):
    write(tmp_path, "good.yaml", QUARTER_CAR.read_text(encoding="utf-8"))
    write(tmp_path, "run.yaml", "bgc: 1\nscenario: s\nmodel: good.yaml\ntime: {end: 1}\nparameters: {kss: 1}\n")
    shapes = []
    for args in ([tmp_path / "good.yaml"], [tmp_path / "good.yaml", tmp_path / "run.yaml"], [tmp_path]):
        rc, out, err = streams(capsys, "--format", "json", *args)
        docs = json.loads(out)
        assert isinstance(docs, list) and len(docs) == len(args) if args != [tmp_path] else len(docs) == 2
        shapes.append({d["kind"]: sorted(d) for d in docs})
    assert shapes[1] == shapes[2] and shapes[0]["model"] == shapes[1]["model"]
    scenario = json.loads(streams(capsys, "--format", "json", tmp_path / "run.yaml")[1])[0]
    assert scenario["kind"] == "scenario" and scenario["valid"] is False
    assert [(e["code"], e["line"], e["suggestion"]) for e in scenario["errors"]] == [
        ("BGC601", 5, "did you mean 'ks'?")]
    for key in ("file", "kind", "valid", "errors", "warnings", "notes"):
        assert key in scenario and key in shapes[0]["model"]


def test_a_scenario_is_checked_without_running_it(tmp_path, capsys, monkeypatch):
    import bgc.simulate as sim
    monkeypatch.setattr(sim, "run_prepared", lambda *a, **k: pytest.fail("bgc check integrated"))
    scenario = ROOT / "models" / "quarter_car_bump.yaml"
    rc, out, err = streams(capsys, scenario)
    assert rc == 0 and err == ""
    assert out.startswith(f"{scenario}: ok: scenario 'quarter_car_bump' of ")
    bad = write(tmp_path, "bad.yaml", (
        f"bgc: 1\nscenario: bad\nmodel: {QUARTER_CAR}\ninputs: {{v_roadd: 1}}\n"
        "initial: {body.pp: 0}\ntime: {end: 1, dt: 1.0e-9}\nrecord: [body.ff]\n"))
    rc, out, err = streams(capsys, bad)
    assert rc == 1 and out == f"{bad}: 1 error\n"   # the time grid is refused by the schema first
    assert "time.dt = 1e-09 s over 1 s asks for" in err
    bad.write_text(bad.read_text().replace("dt: 1.0e-9", "dt: 0.001"))
    rc, out, err = streams(capsys, bad)
    codes = [(m["line"], m["code"]) for m in map(HEADLINE.match, err.splitlines()) if m]
    assert rc == 1 and codes == [("4", "BGC601"), ("5", "BGC601"), ("7", "BGC601")], err
    assert "did you mean 'v_road'?" in err and "did you mean 'body.p'?" in err and "did you mean 'body.f'?" in err


def test_a_scenario_of_a_broken_model_points_at_its_model_line(tmp_path, capsys):
    write(tmp_path, "broken.yaml", BROKEN)
    run_file = write(tmp_path, "run.yaml", "bgc: 1\nscenario: s\nmodel: broken.yaml\ntime: {end: 1}\n")
    rc, out, err = streams(capsys, tmp_path)
    assert rc == 1 and "Traceback" not in err
    assert f"{run_file}:3:8: error[BGC601]: its model broken.yaml has errors (reported above)" in err
    rc, out, err = streams(capsys, run_file)   # alone: the model's first error is named
    assert rc == 1 and f"{run_file}:3:8: error[BGC601]: its model does not compile: BGC" in err
    assert "and 1 more" in err


def test_a_sweep_file_is_checked_against_its_scenario(tmp_path, capsys):
    study = ROOT / "models" / "studies" / "abs_stopping_distance_mc.yaml"
    rc, out, err = streams(capsys, study)
    assert rc == 0, err
    assert "ok: sweep 'abs_stopping_distance_mc': 24 runs (random over mu_s)" in out
    bad = write(tmp_path, "bad.yaml", study.read_text().replace("../braking/", str(ROOT / "models" / "braking") + "/")
                .replace("mu_s: {uniform", "mu_ss: {uniform"))
    rc, out, err = streams(capsys, bad)
    assert rc == 1 and "'mu_ss' is not a parameter, state or input" in err and "did you mean 'mu_s'" in err


def test_a_model_on_standard_input(tmp_path, capsys, monkeypatch):
    import io
    monkeypatch.chdir(ROOT / "models" / "braking")   # relative submodel paths resolve against the cwd
    text = (ROOT / "models" / "braking" / "abs_quarter_car_lib.yaml").read_text(encoding="utf-8")
    monkeypatch.setattr("sys.stdin", io.TextIOWrapper(io.BytesIO(text.encode())))
    rc, out, err = streams(capsys, "-")
    assert rc == 0, err
    assert out.startswith("<stdin>: ok: model 'abs_quarter_car_lib'")
    monkeypatch.setattr("sys.stdin", io.TextIOWrapper(io.BytesIO(BROKEN.encode())))
    rc, out, err = streams(capsys, "-")
    assert rc == 1 and "<stdin>:8:36: error[BGC303]" in err and "    8 |   spring:" in err


def test_diagnostics_are_coloured_on_a_terminal_only(tmp_path, monkeypatch):
    from bgc.cli.render import print_diagnostics
    from bgc.errors import error
    from bgc.source import Span

    import io

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    d = error("BGC303", "unknown name 'kss'", Span("m.yaml", 1, 1))
    monkeypatch.delenv("NO_COLOR", raising=False)
    monkeypatch.delenv("FORCE_COLOR", raising=False)
    monkeypatch.setenv("TERM", "xterm-256color")
    tty = Terminal()
    print_diagnostics([d], None, tty)
    assert "\x1b[" in tty.getvalue() and "error[BGC303]" in tty.getvalue()
    monkeypatch.setenv("NO_COLOR", "1")
    tty = Terminal()
    print_diagnostics([d], None, tty)
    assert tty.getvalue() == "m.yaml:1:1: error[BGC303]: unknown name 'kss'\n"
