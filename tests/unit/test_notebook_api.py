"""bgc.load / check / simulate / linearize: the notebook API beyond the examples of docs/api.md."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import bgc
from bgc.errors import ModelError, SimulationError, UsageError
from bgc.notebook import legal_names

ROOT = Path(__file__).resolve().parents[2]
QC = ROOT / "models" / "quarter_car.yaml"
BUMP = {"inputs": {"v_road": {"type": "pulse", "amplitude": 0.5, "start": 0.1, "width": 0.05}},
        "time": {"end": 0.5, "dt": 0.01}}


def test_check_one_file_is_a_report_and_a_folder_a_list():
    assert bgc.check(QC).valid is True
    reports = bgc.check(ROOT / "models" / "examples")
    assert isinstance(reports, list) and len(reports) >= 3


def test_dict_scenario_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    run = bgc.simulate(QC, BUMP)
    assert run.success and run.path is None
    assert list(tmp_path.iterdir()) == []
    assert run.provenance["scenario_file"] == "(scenario given as a dict)"


def test_output_is_written_and_reads_back(tmp_path):
    from bgc.results import read_results
    run = bgc.simulate(QC, BUMP, output=tmp_path / "r.h5")
    back = read_results(tmp_path / "r.h5")
    assert np.array_equal(back.signal("body.p").values, run["body.p"])


def test_parameter_overrides_change_the_run():
    soft, stiff = bgc.simulate(QC, BUMP), bgc.simulate(QC, BUMP, ks=64000)
    assert stiff.parameters["ks"] == 64000.0
    # a stiffer spring transmits more of the bump to the body early on
    assert np.max(np.abs(stiff["body.f"][:20])) > np.max(np.abs(soft["body.f"][:20]))
    assert bgc.simulate(QC, BUMP, parameters={"ks": 64000}) is not None


def test_bad_calls_are_usage_errors():
    with pytest.raises(UsageError, match="unknown parameter 'kss'.*did you mean 'ks'"):
        bgc.simulate(QC, BUMP, kss=1.0)
    with pytest.raises(UsageError, match="time"):
        bgc.simulate(QC, {"inputs": {}})
    with pytest.raises(ModelError, match="BGC303"):
        bgc.load(ROOT / "tests" / "errors" / "unknown_symbol.yaml")
    with pytest.raises(ModelError, match="unknown input 'v_rod'"):
        bgc.simulate(QC, {"inputs": {"v_rod": 1.0}, "time": {"end": 1}})
    with pytest.raises(UsageError, match="not .*quarter_car_free|is for model"):
        bgc.simulate(ROOT / "models" / "examples" / "rigid_tf.yaml", ROOT / "models" / "quarter_car_bump.yaml")


def test_failed_run_raises_with_the_partial_results():
    # a road velocity growing like exp(t^4) overflows: the solver stops and says where
    sc = {"inputs": {"v_road": "exp(t**4)"}, "time": {"end": 10.0, "dt": 0.01}, "solver": {"method": "RK45"}}
    with pytest.raises(SimulationError) as exc:
        bgc.simulate(QC, sc)
    part = exc.value.result
    assert not part.success and 0 < len(part.time) < 1001


def test_errors_in_a_dict_scenario_name_the_dict():
    with pytest.raises(ModelError) as exc:
        bgc.simulate(QC, {"inputs": {"v_road": "exp(t^4)"}, "time": {"end": 1}})
    assert str(exc.value).startswith("scenario dict: error[BGC302]")


def test_legal_names_are_unique_identifiers():
    m = legal_names(["body.p", "body_p", "front.wheel.f", "1x", "body.p"])
    assert m == {"body.p": "body_p", "body_p": "body_p_2", "front.wheel.f": "front_wheel_f", "1x": "_1x"}


def test_linearize_at_a_scenario_start_and_to_control():
    control = pytest.importorskip("control")
    lin = bgc.linearize(QC, {"initial": {"body.p": 1.0}, "time": {"end": 1}}, outputs=["body.f"])
    assert lin.point["body.p"] == 1.0
    sys_ = lin.to_control()
    assert sys_.state_labels == ["tyre_q", "wheel_p", "spring_q", "body_p"]
    # linear model: the same A whatever the operating point
    assert np.allclose(lin.A, bgc.linearize(QC).A)
    assert np.allclose(control.poles(sys_).real.max(), lin.eigenvalues().real.max())


def test_import_bgc_loads_no_optional_library():
    code = ("import sys, bgc; bgc.notebook if False else None; "
            "print(sorted(m for m in ('pandas', 'xarray', 'control') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, check=True)
    assert out.stdout.strip() == "[]"
