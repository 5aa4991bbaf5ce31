"""`bgc simulate` through `bgc.cli.main`: every shipped scenario, the options,
and the exit codes (0 ok, 1 model/scenario errors, 2 usage, 4 solver failure).
"""
from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
from model_subset import per_model
import xarray as xr

from bgc.cli import main
from bgc.results import read_results

ROOT = Path(__file__).resolve().parents[2]
MODELS = ROOT / "models"
SCHEMA = ROOT / "schemas" / "bgc-scenario.schema.json"
BUMP = MODELS / "quarter_car_bump.yaml"
LOOP = MODELS / "examples" / "algebraic_loop_step.yaml"


def _is_scenario(path: Path) -> bool:
    lines = path.read_text(encoding="utf-8").splitlines()
    # a sweep file names a scenario too, but is run by `bgc sweep` (tests/cli/test_sweep_cli.py)
    return any(line.startswith("scenario:") for line in lines) and not any(line.startswith("sweep:") for line in lines)


SCENARIOS = sorted(p for p in MODELS.rglob("*.yaml") if _is_scenario(p))
# the scenarios the per-scenario tests run: those of the representative models, all with --slow
RUN_SCENARIOS = per_model(SCENARIOS, scenarios=True)


@pytest.fixture(scope="module", autouse=True)
def bgc_cache(tmp_path_factory):
    """Generated modules go to a temporary cache, never to the user's home cache."""
    mp = pytest.MonkeyPatch()
    mp.setenv("BGC_CACHE_DIR", str(tmp_path_factory.mktemp("bgc-cache")))
    yield
    mp.undo()


def bgc(capsys, *args):
    rc = main([str(a) for a in args])
    out = capsys.readouterr()
    assert "Traceback" not in out.out + out.err
    return rc, out.out, out.err


def _points(scenario: Path) -> int:
    import yaml
    spec = yaml.safe_load(scenario.read_text(encoding="utf-8"))["time"]
    start = spec.get("start", 0.0)
    if "dt" in spec:
        return int(round((spec["end"] - start) / spec["dt"])) + 1
    return spec.get("points", 1001)


# ------------------------------------------------------------------ shipped scenarios


def test_there_are_scenarios_for_every_model():
    from bgc.api import model_files
    import yaml
    used = {(s.parent / yaml.safe_load(s.read_text(encoding="utf-8"))["model"]).resolve() for s in SCENARIOS}
    missing = [m.relative_to(ROOT).as_posix() for m in model_files([MODELS], submodels=False)
               if m.resolve() not in used]
    assert not missing, f"models without a scenario: {missing}"


@pytest.mark.parametrize("scenario", RUN_SCENARIOS, ids=[s.relative_to(MODELS).as_posix() for s in RUN_SCENARIOS])
def test_scenario_declares_its_schema(scenario):
    first = scenario.read_text(encoding="utf-8").splitlines()[0]
    m = re.fullmatch(r"# yaml-language-server: \$schema=(\S+)", first)
    assert m, f"{scenario.name}: first line must be the yaml-language-server $schema comment"
    assert (scenario.parent / m.group(1)).resolve() == SCHEMA.resolve()


@pytest.mark.parametrize("scenario", RUN_SCENARIOS, ids=[s.relative_to(MODELS).as_posix() for s in RUN_SCENARIOS])
def test_every_scenario_simulates_and_opens_in_xarray(scenario, tmp_path, capsys):
    # the first tenth of each run (the validation tests run them whole): the command line,
    # the file and its layout are what is checked here
    import yaml
    spec = yaml.safe_load(scenario.read_text(encoding="utf-8"))["time"]
    extra, points = [], _points(scenario)
    if "dt" in spec and points > 11:
        k = max(1, round((points - 1) / 10))
        extra, points = ["--t-end", repr(spec.get("start", 0.0) + k * spec["dt"])], k + 1
    out = tmp_path / f"{scenario.stem}.h5"
    rc, stdout, err = bgc(capsys, "simulate", scenario, "-o", out, *extra)
    assert rc == 0, err
    assert str(out) in stdout
    with xr.open_dataset(out, engine="h5netcdf") as ds:
        assert "time" in ds.coords
        assert ds.sizes["time"] == points
        assert ds["time"].values[0] == 0.0
        assert len(ds.data_vars) > 0
        assert all(v.dims == ("time",) for v in ds.data_vars.values())
        r = read_results(out)
        assert r.provenance["success"] is True and r.provenance["status"] == "success"
        for name in r.names()[:3]:
            np.testing.assert_array_equal(ds[name].values, r.signal(name).values)
        assert all(np.isfinite(v.values).all() for v in ds.data_vars.values())


def test_same_scenario_twice_gives_identical_data(tmp_path, capsys):
    a, b = tmp_path / "a.h5", tmp_path / "b.h5"
    for path in (a, b):
        rc, _, err = bgc(capsys, "simulate", BUMP, "--t-end", "0.3", "-o", path, "-q")
        assert rc == 0, err
    ra, rb = read_results(a), read_results(b)
    np.testing.assert_array_equal(ra.time, rb.time)
    assert ra.names() == rb.names()
    for name in ra.names():
        np.testing.assert_array_equal(ra.signal(name).values, rb.signal(name).values, err_msg=name)
    assert ra.energy_balance == rb.energy_balance
    assert ra.parameters == rb.parameters
    for key in ("nfev", "steps", "model_sha256", "scenario_sha256"):
        assert ra.provenance[key] == rb.provenance[key]


# ------------------------------------------------------------------ options


def test_set_overrides_a_parameter(tmp_path, capsys):
    """--set R3_val=20 on the Thevenin circuit: the final current follows the new value."""
    out = tmp_path / "loop.h5"
    rc, _, err = bgc(capsys, "simulate", LOOP, "--set", "R3_val=20", "--set", "L_val=0.005", "-o", out, "-q")
    assert rc == 0, err
    r = read_results(out)
    assert r.parameters["R3_val"][0] == 20.0 and r.parameters["L_val"][0] == 0.005
    assert r.parameters["R1_val"][0] == 10.0          # the others keep their model values
    r1, r2, r3, e = 10.0, 100.0, 20.0, 10.0
    i_inf = e * r2 / (r1 + r2) / (r1 * r2 / (r1 + r2) + r3)
    # τ = 0.005 / 29.09 = 0.17 ms: settled long before the end (5 ms after the step)
    assert r.signal("L.f").values[-1] == pytest.approx(i_inf, rel=1e-6)


def test_t_end_shortens_the_run(tmp_path, capsys):
    out = tmp_path / "short.h5"
    rc, _, err = bgc(capsys, "simulate", BUMP, "--t-end", "0.25", "-o", out, "-q")
    assert rc == 0, err
    r = read_results(out)
    assert r.time[-1] == pytest.approx(0.25) and len(r.time) == 251
    np.testing.assert_allclose(np.diff(r.time), 0.001, rtol=1e-9)
    # an end time off the dt grid is still the last output point
    rc, _, err = bgc(capsys, "simulate", BUMP, "--t-end", "0.2505", "-o", out, "-q")
    assert rc == 0, err
    assert read_results(out).time[-1] == 0.2505


def test_output_option_and_default_output(tmp_path, capsys, monkeypatch):
    nested = tmp_path / "a" / "b" / "run.h5"
    rc, stdout, err = bgc(capsys, "simulate", BUMP, "--t-end", "0.2", "-o", nested)
    assert rc == 0, err
    assert nested.is_file() and str(nested) in stdout
    assert "energy balance" in stdout
    # without -o: outputs/<scenario>.h5 under the working directory
    monkeypatch.chdir(tmp_path)
    rc, _, err = bgc(capsys, "simulate", BUMP, "--t-end", "0.2", "-q")
    assert rc == 0, err
    default = tmp_path / "outputs" / "quarter_car_bump.h5"
    assert default.is_file()
    assert read_results(default).provenance["scenario"] == "quarter_car_bump"


# ------------------------------------------------------------------ usage errors: exit 2


def test_unknown_parameter_in_set_is_a_usage_error(tmp_path, capsys):
    out = tmp_path / "x.h5"
    rc, _, err = bgc(capsys, "simulate", BUMP, "--set", "kss=20000", "-o", out)
    assert rc == 2
    assert "kss" in err and "did you mean 'ks'?" in err
    assert not out.exists()


@pytest.mark.parametrize("args, words", [
    (["--set", "ks"], "NAME=VALUE"),
    (["--set", "ks=stiff"], "not a number"),
    (["--t-end", "-1"], "after the start time"),
])
def test_other_usage_errors(tmp_path, capsys, args, words):
    out = tmp_path / "x.h5"
    rc, _, err = bgc(capsys, "simulate", BUMP, *args, "-o", out)
    assert rc == 2, err
    assert words in err
    assert not out.exists()


# ------------------------------------------------------------------ solver failure: exit 4

# tests-only models whose solutions leave the domain of their laws or blow up
SQRT_SPRING = """\
bgc: 1
model: sqrt_spring
parameters:
  k: {value: 100.0, unit: N/m^0.5}
  v: {value: 1.0, unit: m/s}
elements:
  pull: {type: Sf, flow: -v}
  j: {type: "0"}
  spring: {type: C, effort: k * sqrt(q)}
bonds:
  - pull -> j
  - j -> spring
"""
# q(t) = 0.01 - t: sqrt of a negative number just after t = 0.01 s

EXP_SPRING = """\
bgc: 1
model: exp_spring
parameters:
  r: {value: 1.0, unit: N*s/m}
elements:
  spring: {type: C, effort: -exp(q)}
  j: {type: "1"}
  damper: {type: R, resistance: r}
bonds:
  - j -> spring
  - j -> damper
"""
# dq/dt = exp(q)/r: q(t) = -ln(1 - t/r), infinite at t = r = 1 s

NEGATIVE_DAMPING = """\
bgc: 1
model: negative_damping
parameters:
  c: {value: 1.0e-3, unit: m/N}
  r: {value: -1.0, unit: N*s/m}
elements:
  spring: {type: C, compliance: c}
  j: {type: "1"}
  damper: {type: R, resistance: r}
bonds:
  - j -> spring
  - j -> damper
"""
# dq/dt = -q/(r c) = +1000 q: grows as e^{1000 t}; the squared quantities (the
# energy audit) overflow first, near t = 0.36 s


# scipy's Radau warns about the overflow on its way to failing; that is expected here
@pytest.mark.filterwarnings("ignore:overflow encountered:RuntimeWarning",
                            "ignore:invalid value encountered:RuntimeWarning")
@pytest.mark.parametrize("model, initial, t_end, t_fail, exact", [
    (SQRT_SPRING, 0.01, 0.1, 0.01, lambda t: 0.01 - t),
    (EXP_SPRING, 0.0, 2.0, 1.0, lambda t: -np.log1p(-t)),
    (NEGATIVE_DAMPING, 1e-3, 2.0, None, lambda t: 1e-3 * np.exp(1000 * t)),
], ids=["sqrt-of-negative", "finite-time-blow-up", "negative-damping"])
def test_diverging_scenario_exits_4_with_partial_results(tmp_path, capsys, model, initial, t_end, t_fail, exact):
    (tmp_path / "m.yaml").write_text(model, encoding="utf-8")
    scenario = tmp_path / "diverge.yaml"
    scenario.write_text("bgc: 1\nscenario: diverge\nmodel: m.yaml\n"
                        f"initial: {{spring.q: {initial}}}\ntime: {{end: {t_end}, dt: 0.001}}\n",
                        encoding="utf-8")
    out = tmp_path / "diverge.h5"
    rc, _, err = bgc(capsys, "simulate", scenario, "-o", out)
    assert rc == 4, err
    assert "error[BGC602]" in err and "internal error" not in err
    m = re.search(r"t = ([0-9.eE+-]+)", err)
    assert m, err
    t_reported = float(m.group(1))
    assert "spring.q" in err                       # names the states
    if t_fail is not None:
        # the last state the solver accepted: within its last step of the true failure (the
        # default rtol 1e-3, with the audit integrals at rtol x span x gross power, takes
        # steps of a few % of t there)
        assert t_reported == pytest.approx(t_fail, rel=5e-2)
    assert "partial results" in err and str(out) in err
    # the partial file: marked failed, holds the run up to the failure
    r = read_results(out)
    prov = r.provenance
    assert prov["success"] is False and prov["status"] == "failed"
    assert math.isfinite(prov["t_failed"]) and prov["t_failed"] == pytest.approx(t_reported, rel=1e-6)
    assert 0 < len(r.time) and r.time[-1] <= prov["t_failed"] < t_end
    # what was computed before the failure is the true solution (compared up to
    # 90 % of the failure time, away from the singularity)
    ok = r.time < 0.9 * prov["t_failed"]
    assert ok.sum() >= 5
    np.testing.assert_allclose(r.signal("spring.q").values[ok], exact(r.time[ok]), rtol=1e-3, atol=1e-9)
    with xr.open_dataset(out, engine="h5netcdf") as ds:
        assert ds.sizes["time"] == len(r.time)


# ------------------------------------------------------------------ scenario errors: exit 1


# the scenario's first three lines are bgc/scenario/model; the faulty key comes next
@pytest.mark.parametrize("text, line, col, words", [
    ("inputs:\n  v_rood: 0\n", 5, 3, ["unknown input 'v_rood'", "did you mean 'v_road'?"]),
    ("initial:\n  body.q: 0.1\n", 5, 3, ["unknown state 'body.q'", "did you mean 'body.p'?"]),
    ("record: [states, body.vel]\n", 4, 18, ["unknown signal or group 'body.vel'"]),
    ("parameters:\n  kss: 1\n", 5, 3, ["unknown parameter 'kss'", "did you mean 'ks'?"]),
], ids=["input", "state", "record", "parameter"])
def test_unknown_names_in_scenario_exit_1_with_file_line(tmp_path, capsys, text, line, col, words):
    scenario = tmp_path / "bad.yaml"
    scenario.write_text(f"bgc: 1\nscenario: bad\nmodel: {(MODELS / 'quarter_car.yaml').as_posix()}\n"
                        f"{text}time: {{end: 0.1}}\n", encoding="utf-8")
    out = tmp_path / "bad.h5"
    rc, _, err = bgc(capsys, "simulate", scenario, "-o", out)
    assert rc == 1, err
    assert f"{scenario}:{line}:{col}: error[BGC601]" in err
    for w in words:
        assert w in err
    assert not out.exists()


def test_all_scenario_errors_reported_at_once(tmp_path, capsys):
    scenario = tmp_path / "bad.yaml"
    scenario.write_text(
        "bgc: 1\n"
        "scenario: bad\n"
        f"model: {(MODELS / 'quarter_car.yaml').as_posix()}\n"
        "inputs:\n"
        "  v_rood: 0\n"             # line 5
        "initial:\n"
        "  body.q: 0.1\n"           # line 7
        "time: {end: 0.1}\n"
        "record: [states, body.vel]\n",   # line 9
        encoding="utf-8")
    rc, _, err = bgc(capsys, "simulate", scenario)
    assert rc == 1
    for where in (":5:3:", ":7:3:", ":9:18:"):
        assert f"{scenario}{where} error[BGC601]" in err


def test_not_a_scenario_and_missing_files_exit_1(tmp_path, capsys):
    rc, _, err = bgc(capsys, "simulate", MODELS / "quarter_car.yaml")
    assert rc == 1 and "not a scenario file" in err
    rc, _, err = bgc(capsys, "simulate", tmp_path / "nowhere.yaml")
    assert rc == 1 and "nowhere.yaml" in err
    scenario = tmp_path / "lost.yaml"
    scenario.write_text("bgc: 1\nscenario: lost\nmodel: no_such_model.yaml\ntime: {end: 1}\n", encoding="utf-8")
    rc, _, err = bgc(capsys, "simulate", scenario)
    assert rc == 1 and f"{scenario}:3:" in err and "no_such_model.yaml" in err
