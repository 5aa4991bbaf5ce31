"""Scenario initial values: numbers, safe expressions of parameters and other initial values,
and `steady` (a root of the rates at the start time)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from bgc import simulate
from bgc.errors import ModelError
from bgc.results import read_results

ROOT = Path(__file__).resolve().parents[2]
GRAVITY = (ROOT / "models" / "quarter_car_gravity.yaml").as_posix()
STATIC = ROOT / "models" / "quarter_car_gravity_static.yaml"
# parameters of models/quarter_car_gravity.yaml
MS, MU, KS, KT, G = 240.0, 36.0, 16000.0, 160000.0, 9.80665


def scenario(tmp_path, initial: str, model: str = GRAVITY, extra: str = "inputs: {v_road: 0}\n") -> Path:
    p = tmp_path / "s.yaml"
    p.write_text(f"bgc: 1\nscenario: s\nmodel: {model}\n{extra}initial: {initial}\ntime: {{end: 0.5}}\n",
                 encoding="utf-8")
    return p


def x0_of(prep) -> dict:
    return dict(zip(prep.module.STATES, prep.x0))


def refused(path, **kw):
    with pytest.raises(ModelError) as exc:
        simulate.prepare(path, **kw)
    return exc.value.diagnostics


def test_steady_quarter_car_under_gravity_rests_at_the_static_deflections(tmp_path):
    x = x0_of(simulate.prepare(scenario(tmp_path, "steady")))
    # the springs carry the weights: k_s q_s = m_s g, k_t q_t = (m_s + m_u) g; nothing moves.
    # rtol 1e-9: the root is accepted when the rates fall below 1e-9 of the weights they
    # balance (STEADY_RESIDUAL), i.e. deflections within 1e-9 relative.
    assert x["spring.q"] == pytest.approx(MS * G / KS, rel=1e-9)
    assert x["tyre.q"] == pytest.approx((MS + MU) * G / KT, rel=1e-9)
    # momenta: zero to within 1e-9 of the weight times a second (m g · 1 s ≈ 2.7e3 kg m/s)
    assert abs(x["body.p"]) < 1e-9 * MS * G and abs(x["wheel.p"]) < 1e-9 * MU * G


def test_steady_follows_parameter_overrides(tmp_path):
    x = x0_of(simulate.prepare(scenario(tmp_path, "steady"), overrides={"ms": 300.0, "kt": 2e5}))
    assert x["spring.q"] == pytest.approx(300.0 * G / KS, rel=1e-9)
    assert x["tyre.q"] == pytest.approx((300.0 + MU) * G / 2e5, rel=1e-9)


def test_steady_for_some_states_keeps_the_others_as_given(tmp_path):
    # momenta given (at rest), deflections free: every rate vanishes only when the springs
    # carry the weights, so least squares over all four rates finds the static deflections
    prep = simulate.prepare(scenario(tmp_path, "{body.p: 0, wheel.p: 0, spring.q: steady, tyre.q: steady}"))
    x = x0_of(prep)
    assert x["spring.q"] == pytest.approx(MS * G / KS, rel=1e-9) and x["body.p"] == 0.0
    u = [s.scalar(0.0) for s in prep.inputs]
    rates = dict(zip(prep.module.STATES, prep.module.rhs(0.0, list(prep.x0), u, prep.params)))
    assert max(abs(r) for r in rates.values()) < 1e-9 * MS * G


def test_expression_initial_values_equal_the_steady_state_and_follow_set(tmp_path):
    static = x0_of(simulate.prepare(STATIC))
    steady = x0_of(simulate.prepare(scenario(tmp_path, "steady")))
    for s in ("spring.q", "tyre.q"):
        assert static[s] == pytest.approx(steady[s], rel=1e-9)
    moved = x0_of(simulate.prepare(STATIC, overrides={"ms": 480.0}))
    assert moved["spring.q"] == pytest.approx(2 * static["spring.q"], rel=1e-12)  # exact arithmetic of m g / k
    assert moved["tyre.q"] == pytest.approx((480.0 + MU) * G / KT, rel=1e-12)


def test_the_static_scenario_stays_at_rest(tmp_path):
    result, path = simulate.simulate(STATIC, output=tmp_path / "static.h5")
    r = read_results(path)
    # started at equilibrium: the deflections move by rounding only. Bound: 1e-9 m, the
    # solver's atol on states (1e-9) — a wrong start would move them by centimetres.
    for s in ("spring.q", "tyre.q"):
        v = r.signal(s).values
        assert np.ptp(v) < 1e-9, (s, np.ptp(v))


def test_expressions_may_use_other_initial_values_in_any_order(tmp_path):
    x = x0_of(simulate.prepare(scenario(tmp_path, '{tyre.q: "2*spring.q", spring.q: "body.p + 1", body.p: 3}')))
    assert (x["body.p"], x["spring.q"], x["tyre.q"]) == (3.0, 4.0, 8.0)
    # a state not listed keeps the model's value (0) for the expressions that use it
    assert x0_of(simulate.prepare(scenario(tmp_path, '{tyre.q: "wheel.p + 1"}')))["tyre.q"] == 1.0


@pytest.mark.parametrize("initial, words", [
    ('{spring.q: "tyre.q", tyre.q: "body.p", body.p: "spring.q"}', "cycle: body.p → spring.q → tyre.q → body.p"),
    ('{spring.q: "spring.q + 1"}', "cycle: spring.q → spring.q"),
    ('{spring.q: "tyre.q", tyre.q: steady}', "solved for the steady state"),
    ('{spring.q: "1/(ks - 16000)"}', "no finite value"),
    ('{spring.q: "sqrt(-ks)"}', "not real"),
    ('{spring.q: "kss"}', "unknown name 'kss'"),
    ('{spring.q: "__import__(1)"}', "not allowed"),
    ('{spring.q: Steady}', "lower case"),
    ("Steady", "the word 'steady'"),
    ("5", "must be a mapping"),
])
def test_bad_initial_values_are_located_errors(tmp_path, initial, words):
    diags = refused(scenario(tmp_path, initial))
    assert any(words in d.message for d in diags), [d.message for d in diags]
    assert all(d.span is not None and d.span.line == 5 for d in diags), [d.headline() for d in diags]


def test_no_steady_state_names_the_states_with_the_largest_residual(tmp_path):
    model = tmp_path / "filling.yaml"
    model.write_text("bgc: 1\nmodel: filling\nelements:\n  pump: {type: Sf, flow: 1}\n"
                     "  tank: {type: C, stiffness: 1}\n"
                     "  m: {type: I, mass: 1}\n  k: {type: C, stiffness: 1}\n  j2: {type: '1'}\n"
                     "bonds: [pump -> tank, j2 -> m, j2 -> k]\n", encoding="utf-8")
    d, = refused(scenario(tmp_path, "steady", model=model.as_posix(), extra=""))
    assert "no steady state found" in d.message and "dtank.q/dt = 1" in d.message
    assert d.span.line == 4  # the scenario's initial: (no inputs line here)


def test_initial_expressions_are_not_evaluated_by_python(tmp_path, monkeypatch):
    import builtins
    calls = []
    real_eval = builtins.eval
    monkeypatch.setattr(builtins, "eval", lambda *a, **k: calls.append(a) or real_eval(*a, **k))
    monkeypatch.setattr(sp, "sympify", lambda *a, **k: calls.append(a))
    x = x0_of(simulate.prepare(STATIC))
    assert x["spring.q"] == pytest.approx(MS * G / KS, rel=1e-12)
    assert calls == []
