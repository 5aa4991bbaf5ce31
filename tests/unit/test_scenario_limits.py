"""Settings no run can honour are refused with a reason before anything is allocated."""
from __future__ import annotations

from pathlib import Path

import pytest

from bgc import simulate
from bgc.errors import ModelError, Severity, UsageError
from bgc.scenario import MAX_OUTPUT_POINTS, MAX_SOLVER_STEPS, TimeSpec

ROOT = Path(__file__).resolve().parents[2]
QUARTER_CAR = (ROOT / "models" / "quarter_car.yaml").as_posix()


def scenario(tmp_path, text: str) -> Path:
    p = tmp_path / "s.yaml"
    p.write_text(f"bgc: 1\nscenario: s\nmodel: {QUARTER_CAR}\n{text}", encoding="utf-8")
    return p


def refused(path, **kw) -> list:
    with pytest.raises(ModelError) as exc:
        simulate.prepare(path, **kw)
    return exc.value.diagnostics


@pytest.mark.parametrize("spec, words", [
    ({"end": 1, "points": 10**9}, "more than the limit of 10,000,000"),
    ({"end": 1, "dt": 1e-12}, "1e+12 output points"),
    ({"end": float("inf")}, "finite"),
    ({"start": float("-inf"), "end": 1}, "finite"),
    ({"end": 1, "dt": float("nan")}, ""),
])
def test_time_grids_beyond_the_limits_are_refused(spec, words):
    with pytest.raises(ValueError) as exc:
        TimeSpec.model_validate(spec)
    assert words in str(exc.value)


def test_the_largest_grid_allowed_is_accepted():
    assert TimeSpec.model_validate({"end": 1, "points": MAX_OUTPUT_POINTS}).points == MAX_OUTPUT_POINTS
    TimeSpec.model_validate({"end": 1, "dt": 1 / (MAX_OUTPUT_POINTS - 2)})


def test_a_huge_grid_is_refused_before_it_is_allocated(tmp_path, monkeypatch):
    calls = []
    monkeypatch.setattr(simulate, "output_grid", lambda *a: calls.append(a))
    d, = refused(scenario(tmp_path, "time: {end: 1, points: 1000000000}\n"))
    assert d.span.line == 4 and "output points" in d.message
    with pytest.raises(UsageError, match="--t-end"):
        simulate.prepare(scenario(tmp_path, "time: {end: 1, dt: 0.001}\n"), t_end=1e7)
    assert calls == []


def test_output_values_are_bounded_by_points_times_signals(tmp_path):
    d, = refused(scenario(tmp_path, "time: {end: 1, points: 9000000}\nrecord: [all]\n"))
    assert "signals" in d.message and "GB" in d.message and d.span.line == 4


def test_max_step_absurdly_small_for_the_span(tmp_path):
    d, = refused(scenario(tmp_path, "time: {end: 10}\nsolver: {max_step: 1e-9}\n"))
    assert "max_step" in d.message and f"{MAX_SOLVER_STEPS:,}" in d.message and (d.span.line, d.span.column) == (5, 20)
    # the bound is on steps over the span, not on max_step alone
    assert simulate.prepare(scenario(tmp_path, "time: {end: 1e-6}\nsolver: {max_step: 1e-13}\n")).warnings == []


def test_an_input_faster_than_any_run_can_follow_is_an_error(tmp_path):
    d, = refused(scenario(tmp_path, "inputs:\n  v_road: {type: sine, frequency: 1e9}\ntime: {end: 1}\n"))
    assert "1e+09 periods" in d.message and d.span.line == 5
    d, = refused(scenario(tmp_path, "inputs:\n  v_road: {type: pulse, width: 1e-10, period: 1e-9}\n"
                                    "time: {end: 1}\n"))
    assert "pulse train" in d.message


def test_an_output_grid_that_aliases_an_input_is_a_warning(tmp_path):
    # 600 Hz needs a sample every 1/1200 s; dt = 0.01 s gives 12 periods per sample
    prep = simulate.prepare(scenario(tmp_path, "inputs:\n  v_road: {type: sine, frequency: 600}\n"
                                               "time: {end: 0.2, dt: 0.01}\n"))
    w, = prep.warnings
    assert w.severity is Severity.WARNING and "alias" in w.message and "every 0.01 s" in w.message
    # at exactly two samples per period there is nothing to say
    prep = simulate.prepare(scenario(tmp_path, "inputs:\n  v_road: {type: sine, frequency: 50}\n"
                                               "time: {end: 0.2, dt: 0.01}\n"))
    assert prep.warnings == []
