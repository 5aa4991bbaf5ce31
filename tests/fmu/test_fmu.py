"""FMI 2.0 export (bgc export fmu), checked with fmpy against `bgc simulate`.

Tolerances are on max |FMU − bgc| over the run relative to the signal's largest value
(the run's amplitude). Each states which solvers meet and why it holds.
"""
from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
pytest.importorskip("cffi")
from fmpy.validation import validate_fmu  # noqa: E402

from fmu_helpers import bgc_run, deviation, export, fmu_run  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
MODELS = ROOT / "models"
QUARTER_CAR = MODELS / "quarter_car.yaml"
ABS = MODELS / "braking" / "abs_quarter_car.yaml"
LIQUID = MODELS / "suspension" / "liquid_spring.yaml"

pytestmark = pytest.mark.skipif(shutil.which("cc") is None and shutil.which("gcc") is None,
                                reason="no C compiler")


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    folder = tmp_path_factory.mktemp("fmu")
    built = {}

    def get(model: Path, kind: str) -> Path:
        if (model, kind) not in built:
            built[model, kind] = export(model, kind, folder)
        return built[model, kind]
    return get


# a model with an implicit block, one with lookup tables, one with events and controllers
VALIDATED = [QUARTER_CAR, ABS, LIQUID, MODELS / "examples" / "nonlinear_loop.yaml",
             MODELS / "drivetrain" / "torque_converter.yaml", MODELS / "braking" / "abs_four_wheel.yaml"]


@pytest.mark.parametrize("kind", ["me", "cs"])
@pytest.mark.parametrize("model", VALIDATED, ids=[m.stem for m in VALIDATED])
def test_fmpy_validates_the_fmu(model, kind, fmus):
    import zipfile
    path = fmus(model, kind)
    assert validate_fmu(str(path)) == []
    names = set(zipfile.ZipFile(path).namelist())
    assert "modelDescription.xml" in names and any(n.startswith("binaries/linux64/") for n in names)
    assert {"sources/fmi2_wrapper.c", "sources/fmi2Functions.h"} <= names


def test_model_description_lists_every_variable_with_its_structure(fmus):
    from fmpy import read_model_description
    md = read_model_description(str(fmus(QUARTER_CAR, "me")))
    by_name = {v.name: v for v in md.modelVariables}
    assert by_name["v_road"].causality == "input" and by_name["v_road"].unit == "m/s"
    assert by_name["ks"].causality == "parameter" and float(by_name["ks"].start) == 16000.0
    assert by_name["ks"].description == "suspension stiffness"
    assert by_name["body.p"].initial == "exact" and by_name["body.p"].unit == "N s"
    ders = {d.variable.name: d for d in md.derivatives}
    assert set(ders) == {f"der({s})" for s in ("tyre.q", "wheel.p", "spring.q", "body.p")}
    assert ders["der(body.p)"].variable.derivative.name == "body.p"
    # d(body.p)/dt = spring force + damper force: depends on wheel.p, spring.q, body.p, not the road
    deps = {v.name for v in ders["der(body.p)"].dependencies}
    assert deps == {"wheel.p", "spring.q", "body.p"}
    assert {v.name for v in ders["der(tyre.q)"].dependencies} == {"wheel.p", "v_road"}


@pytest.mark.parametrize("kind, rtol, tol", [
    # bgc: Radau at rtol 1e-8 (the scenario's); fmpy's CVode at 1e-9: measured 8e-8
    ("me", 1e-9, 1e-6),
    # the embedded ode23s (order 2) at rtol 1e-9, global error ~10x local: measured 5e-7
    ("cs", 1e-9, 5e-6),
])
def test_quarter_car_bump_agrees_with_bgc(kind, rtol, tol, fmus):
    prep, t, ref = bgc_run(MODELS / "quarter_car_bump.yaml")
    names = list(prep.module.STATES)
    tt, got = fmu_run(fmus(QUARTER_CAR, kind), prep, kind, names, rtol=rtol)
    dev = deviation(t, ref, tt, got)
    assert max(dev.values()) < tol, dev


@pytest.mark.parametrize("kind", ["me", "cs"])
def test_parameter_and_input_set_through_fmi_change_the_result_as_in_bgc(kind, fmus, tmp_path):
    """A stiffer spring (parameter) and a doubled bump (input) give bgc's result for the
    same changes, which differs from the default run by far more than the tolerance."""
    sc = tmp_path / "bump2.yaml"
    sc.write_text((MODELS / "quarter_car_bump.yaml").read_text().replace("amplitude: 0.5", "amplitude: 1.0")
                  .replace("model: quarter_car.yaml", f"model: {QUARTER_CAR}"))
    prep0, t0, ref0 = bgc_run(MODELS / "quarter_car_bump.yaml")
    prep, t, ref = bgc_run(sc, {"ks": 25000.0})
    names = list(prep.module.STATES)
    tt, got = fmu_run(fmus(QUARTER_CAR, kind), prep, kind, names, rtol=1e-9)
    assert prep.params[prep.module.PARAMETERS.index("ks")] == 25000.0
    dev = deviation(t, ref, tt, got)
    assert max(dev.values()) < 5e-6, dev
    changed = deviation(t, ref, t0, {n: ref0[n] for n in names})
    assert min(changed.values()) > 0.1, changed


def test_abs_stop_with_its_sampled_controller_agrees_with_bgc(fmus):
    """The 1 ms ABS controller is a bang-bang switch on the slip: a sample whose slip lies
    within solver error of a threshold may switch either way, and then the wheel speeds
    part (bgc at rtol 1e-6 and 1e-9 part at 1.7 s). So: states to 2e-4 of their amplitude
    up to the first sample where the brake torque differs (bgc runs at the scenario's rtol
    1e-6; measured 6e-5), and the stop (an event) to 1e-5 in time and 1e-4 in distance
    (measured: 3e-7 s of 2.44 s, 2e-5 relative)."""
    prep, t, ref = bgc_run(MODELS / "braking" / "abs_quarter_car_stop.yaml")
    names = list(prep.module.STATES) + ["tau_b", "t_stop", "x_stop", "stopped"]
    for kind, step in (("me", None), ("cs", None), ("cs", 0.01)):
        # cs with 10 ms communication steps: ten controller samples inside each doStep
        tt, got = fmu_run(fmus(ABS, kind), prep, kind, names, rtol=1e-9, step=step)
        assert got["stopped"][-1] == 1.0
        assert abs(got["t_stop"][-1] - ref["t_stop"][-1]) < 1e-5 * ref["t_stop"][-1], kind
        assert abs(got["x_stop"][-1] - ref["x_stop"][-1]) < 1e-4 * ref["x_stop"][-1], kind
        tau = np.interp(t, tt, got["tau_b"])
        switches = np.count_nonzero(np.diff(ref["tau_b"]))
        assert switches > 20  # the controller really works during the stop
        if step is None:
            differ = np.flatnonzero(tau != ref["tau_b"])
            upto = differ[0] if differ.size else len(t)
            assert t[upto - 1] > 0.5, (kind, t[upto - 1])
            for n in prep.module.STATES:
                v = np.interp(t[:upto], tt, got[n])
                scale = np.max(np.abs(ref[n]))
                assert np.max(np.abs(v - ref[n][:upto])) < 2e-4 * scale, (kind, n)


@pytest.mark.parametrize("kind, rtol", [
    # fmpy's CVode at 1e-8 (measured 3e-8); at 1e-9 it stops on its step limit where
    # the orifice flow ~ sqrt|Δp| settles (an infinitely stiff Jacobian at Δp = 0)
    ("me", 1e-8),
    # the embedded ode23s at 1e-7: measured 2e-6
    ("cs", 1e-7),
])
def test_liquid_spring_agrees_with_bgc(kind, rtol, fmus, tmp_path):
    """The liquid spring pushed at 0.5 m/s for 0.1 s, then left to settle (piecewise
    constant input: fmpy's masters hold inputs over a communication step, so a smooth
    input would add their sample-and-hold error to the comparison)."""
    sc = tmp_path / "ls_pulse.yaml"
    sc.write_text(f"""bgc: 1
scenario: liquid_spring_pulse
model: {LIQUID}
inputs:
  v_rod: {{type: pulse, amplitude: 0.5, start: 0.05, width: 0.1}}
time: {{end: 0.5, dt: 0.001}}
solver: {{method: Radau, rtol: 1.0e-9, atol: 1.0e-12}}
record: [states]
""")
    prep, t, ref = bgc_run(sc)
    names = list(prep.module.STATES)
    tt, got = fmu_run(fmus(LIQUID, kind), prep, kind, names, rtol=rtol)
    dev = deviation(t, ref, tt, got)
    assert max(dev.values()) < 2e-5, dev


@pytest.mark.parametrize("model", VALIDATED, ids=[m.stem for m in VALIDATED])
def test_fmu_sources_compile_warning_free(model, tmp_path):
    """The wrapper and the model's C pass -std=c99 -Wall -Wextra -Werror (gcc, and clang if present)."""
    import subprocess
    import bgc
    from bgc.codegen.c_module import generate_c
    from bgc.fmu.package import fmu_sources
    se = bgc.compile_model(model)
    for name, text in fmu_sources(generate_c(se)).items():
        (tmp_path / name).write_text(text)
    for cc in filter(None, (shutil.which("gcc"), shutil.which("clang"))):
        r = subprocess.run([cc, "-std=c99", "-Wall", "-Wextra", "-Werror", "-O2", "-fsyntax-only",
                            str(tmp_path / "fmi2_wrapper.c")], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
