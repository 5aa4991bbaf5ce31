"""`bgc simulate --backend c`: the generated C integrated by SUNDIALS CVODE (scikit-sundae),
against the default backend on the same scenarios."""
from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("cffi")
pytest.importorskip("sksundae")

from bgc.cli import main as bgc_main  # noqa: E402
from bgc.results import read_results  # noqa: E402
from bgc.simulate import prepare, run_prepared  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
MODELS = ROOT / "models"
pytestmark = pytest.mark.skipif(shutil.which("cc") is None and shutil.which("gcc") is None,
                                reason="no C compiler")


def _signals(result):
    return {s.name: s.values for s in result.signals}


def _both(scenario, cache):
    from bgc.backends.sundials import run_prepared_c
    ref, o1 = run_prepared(prepare(scenario))
    got, o2 = run_prepared_c(prepare(scenario))
    assert o1.status == o2.status == "success", (o1.message, o2.message)
    assert np.array_equal(ref.time, got.time)
    return ref, got


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("BGC_CACHE_DIR", str(tmp_path / "cache"))
    return tmp_path / "cache"


def test_quarter_car_bump_agrees_with_the_default_backend(cache):
    """Both at the scenario's rtol 1e-8 (Radau vs CVODE BDF): every state and signal to
    1e-5 of its amplitude (measured 4e-7), and the energy audit closes (relative
    residual below 1e-5; Radau reaches 2e-11, BDF 2e-7)."""
    ref, got = _both(MODELS / "quarter_car_bump.yaml", cache)
    a, b = _signals(ref), _signals(got)
    assert set(a) == set(b)
    for name in a:
        if name == "audit.residual":
            continue
        scale = max(np.max(np.abs(a[name])), 1e-300)
        assert np.max(np.abs(b[name] - a[name])) <= 1e-5 * scale, name
    assert abs(got.energy_balance["relative_residual"]) < 1e-5
    assert got.provenance["backend"] == "c" and "CVODE" in got.provenance["solver"]
    # the generated C and its library are cached by content hash
    assert len(list((cache / "c").glob("quarter_car_*.json"))) == 1
    assert len(list((cache / "c").glob("quarter_car_*.so"))) == 1


def test_abs_stop_with_sampled_controller_and_event(cache):
    """The 1 ms ABS controller (a bang-bang switch, so individual samples may decide
    differently within solver error: see tests/fmu) and the stop event: the stop time to
    1e-5 and the stopping distance to 1e-4 relative."""
    ref, got = _both(MODELS / "braking" / "abs_quarter_car_stop.yaml", cache)
    a, b = _signals(ref), _signals(got)
    assert b["stopped"][-1] == 1.0
    assert abs(b["t_stop"][-1] - a["t_stop"][-1]) <= 1e-5 * a["t_stop"][-1]
    assert abs(b["x_stop"][-1] - a["x_stop"][-1]) <= 1e-4 * a["x_stop"][-1]
    assert np.count_nonzero(np.diff(b["tau_b"])) > 20


def test_cli_backend_c_writes_results_and_partial_results_on_failure(tmp_path, cache, capsys):
    """dq/dt = exp(q)/r blows up at t = r = 1 s: exit code 4, partial results marked
    failed, the computed part equal to -ln(1 - t) (to 1e-3, as for the default backend)."""
    (tmp_path / "m.yaml").write_text("""\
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
""", encoding="utf-8")
    sc = tmp_path / "s.yaml"
    sc.write_text("bgc: 1\nscenario: blowup\nmodel: m.yaml\ntime: {end: 2.0, dt: 0.001}\n", encoding="utf-8")
    out = tmp_path / "r.h5"
    rc = bgc_main(["simulate", str(sc), "--backend", "c", "-o", str(out)])
    err = capsys.readouterr().err
    assert rc == 4, err
    assert "partial results" in err and "spring.q" in err
    r = read_results(out)
    prov = r.provenance
    assert prov["success"] is False and prov["status"] == "failed" and prov["backend"] == "c"
    assert math.isfinite(prov["t_failed"]) and 0.9 < prov["t_failed"] <= 1.0 + 1e-3
    ok = r.time < 0.9
    np.testing.assert_allclose(r.signal("spring.q").values[ok], -np.log1p(-r.time[ok]), rtol=1e-3, atol=1e-9)


def test_backend_c_refuses_clearly_without_a_compiler(monkeypatch, cache, capsys):
    monkeypatch.setenv("PATH", "/nonexistent")
    monkeypatch.delenv("CC", raising=False)
    rc = bgc_main(["simulate", str(MODELS / "quarter_car_bump.yaml"), "--backend", "c", "-o", "/dev/null"])
    err = capsys.readouterr().err
    assert rc == 2 and "no C compiler" in err


def test_unknown_backend_is_a_usage_error(capsys):
    rc = bgc_main(["simulate", str(MODELS / "quarter_car_bump.yaml"), "--backend", "fortran"])
    assert rc == 2 and "--backend" in capsys.readouterr().err


def test_sparse_linear_solver_on_a_chain_agrees_with_the_default_backend(tmp_path, cache, monkeypatch):
    """35 mass-spring-damper cells (70 states; SPARSE_FROM lowered so that CVODE uses
    SuperLU_MT with the generated CSC Jacobian), with the energy audit: states to 1e-5 of their
    amplitude (Radau and BDF at rtol 1e-9 each; the wave that reaches the far end of the
    chain is small, so 1e-6 runs differ by 1e-4 there) and a closing energy balance."""
    import sys
    sys.path.insert(0, str(ROOT / "bench"))
    from compile_scaling import chain_model
    from bgc.backends import sundials
    monkeypatch.setattr(sundials, "SPARSE_FROM", 60)
    (tmp_path / "chain.yaml").write_text(chain_model(35), encoding="utf-8")
    sc = tmp_path / "s.yaml"
    sc.write_text("bgc: 1\nscenario: chain\nmodel: chain.yaml\n"
                  "inputs:\n  force: {type: step, at: 0.5, before: 0.0, after: 10.0}\n"
                  "time: {end: 3.0, dt: 0.01}\nsolver: {method: Radau, rtol: 1.0e-9, atol: 1.0e-12}\n"
                  "record: [states, energies, powers]\n", encoding="utf-8")
    ref, got = _both(sc, cache)
    a, b = _signals(ref), _signals(got)
    states = [n for n in a if n.endswith(".p") or n.endswith(".q")]
    assert len(states) == 70 >= sundials.SPARSE_FROM
    for name in states:
        scale = max(np.max(np.abs(a[name])), 1e-300)
        assert np.max(np.abs(b[name] - a[name])) <= 1e-5 * scale, name
    assert abs(got.energy_balance["relative_residual"]) < 1e-6
