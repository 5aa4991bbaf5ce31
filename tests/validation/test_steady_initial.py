"""`initial: steady` on the fuel-cell models: Newton, pseudo-transient continuation when
Newton fails, and the steady state against the long-run state of the same model.

The long run is the model's own generated rhs/Jacobian integrated by scipy's BDF (not by
bgc's solve) to 1e7 s with the inputs at their start values: far beyond the slowest
thermal time constant of either cell (minutes to hours), so what is left of the
transient is below the integration's own tolerance.
Measured (python -m pytest tests/validation/test_steady_initial.py): steady against long run
9e-15 (PEM) and 1e-13 (SOFC) relative; Newton corrections left 8e-15 and 4e-14 relative.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy.integrate import solve_ivp

from bgc import simulate
from bgc.errors import ModelError

ROOT = Path(__file__).resolve().parents[2]
FUELCELL = ROOT / "models" / "fuelcell"


def scenario(tmp_path, model: str, initial, extra: dict | None = None) -> Path:
    doc = {"bgc": 1, "scenario": "s", "model": (FUELCELL / model).as_posix(), "initial": initial,
           "time": {"end": 1.0}, **(extra or {})}
    p = tmp_path / "s.yaml"
    p.write_text(yaml.safe_dump(doc, sort_keys=False), encoding="utf-8")
    return p


def frozen(prep):
    """(rhs(x), jac(x)) of the prepared model with inputs and discrete values at the start."""
    m, t0 = prep.module, float(prep.t_eval[0])
    u = [s.scalar(t0) for s in prep.inputs] + list(getattr(m, "DISCRETE_INITIAL", ()))
    p = tuple(prep.params)
    return (lambda x: np.asarray(m.rhs(t0, list(x), u, p), float),
            lambda x: np.asarray(m.jac(t0, list(x), u, p), float))


def newton_correction(prep) -> np.ndarray:
    """|J⁻¹ ẋ| / |x| per moving state at the solved x0: how far the rates left put each state
    from the exact root (states with identically zero rate, the held volumes, left out)."""
    rhs, jac = frozen(prep)
    f, J = rhs(prep.x0), jac(prep.x0)
    moving = ~((f == 0) & np.all(J == 0, axis=1))
    dx = np.linalg.solve(J[np.ix_(moving, moving)], f[moving])
    return np.abs(dx) / np.abs(prep.x0[moving])


def long_run(prep, x_start) -> np.ndarray:
    rhs, jac = frozen(prep)
    # rtol 1e-10, atol 1e-14 (below the smallest state, gas masses of ~2e-8 kg, by 6 decades);
    # Radau: BDF at this rtol crawls once the state is steady (its steps shrink on rounding noise)
    sol = solve_ivp(lambda t, x: rhs(x), (0.0, 1e7), x_start, method="Radau", rtol=1e-10, atol=1e-14,
                    jac=lambda t, x: jac(x))
    assert sol.success, sol.message
    return sol.y[:, -1]


def test_pemfc_steady_needs_continuation_and_equals_the_long_run(tmp_path, monkeypatch):
    from bgc import initial_values
    used = []
    real = initial_values._pseudo_transient
    monkeypatch.setattr(initial_values, "_pseudo_transient", lambda *a: used.append(1) or real(*a))
    prep = simulate.prepare(scenario(tmp_path, "pemfc.yaml", "steady", {"inputs": {"i_load": 50.0}}))
    # from the model's values (double layers empty) Newton alone does not converge
    assert used, "Newton alone converged: this test no longer exercises the continuation"
    # each state is fixed by its rates to 1e-9 relative (the solve's polish gives ~1e-14)
    assert newton_correction(prep).max() < 1e-9
    x_long = long_run(prep, np.array(prep.module.INITIAL, float))
    # 1e-9 relative: ten times the long run's rtol (measured: 9e-15)
    np.testing.assert_allclose(prep.x0, x_long, rtol=1e-9)


def sofc_guess() -> dict:
    """The near-steady starting values of the shipped design-point scenario."""
    doc = yaml.safe_load((FUELCELL / "sofc_cell_steady.yaml").read_text(encoding="utf-8"))
    return dict(doc["initial"])


@pytest.mark.parametrize("guess", ["shipped", "solids_at_T0"])
def test_sofc_steady_from_a_guess_equals_the_long_run(tmp_path, guess):
    initial = {"steady": "all", **sofc_guess()}
    if guess == "solids_at_T0":  # a cruder start: MEA and interconnects at 1073.15 K
        for s in ("C_M.mass.q", "C_I1.mass.q", "C_I2.mass.q"):
            initial[s] = 0.0
    prep = simulate.prepare(scenario(tmp_path, "sofc_cell.yaml", initial, {"inputs": {"i_load": 30.0}}))
    assert newton_correction(prep).max() < 1e-9
    x_start = simulate.prepare(scenario(tmp_path, "sofc_cell.yaml", sofc_guess(),
                                        {"inputs": {"i_load": 30.0}})).x0
    x_long = long_run(prep, x_start)
    # 1e-9 relative: ten times the long run's rtol (measured: 1e-13)
    np.testing.assert_allclose(prep.x0, x_long, rtol=1e-9)
    # the held volumes keep their given values (5 cm³ channels)
    states = list(prep.module.STATES)
    assert prep.x0[states.index("an.gas.V.q")] == x_start[states.index("an.gas.V.q")]


def test_sofc_steady_from_zero_states_is_a_clear_error(tmp_path):
    with pytest.raises(ModelError) as exc:
        simulate.prepare(scenario(tmp_path, "sofc_cell.yaml", "steady", {"inputs": {"i_load": 30.0}}))
    d, = exc.value.diagnostics
    assert d.code == "BGC601" and d.span is not None
    assert "cannot be evaluated at the starting guess" in d.message and "an.gas.V.q" in d.message
    assert "steady: all" in d.message


def test_steady_key_takes_only_all(tmp_path):
    with pytest.raises(ModelError) as exc:
        simulate.prepare(scenario(tmp_path, "sofc_cell.yaml", {"steady": "yes", **sofc_guess()},
                                  {"inputs": {"i_load": 30.0}}))
    assert any("takes the value 'all'" in d.message and d.span is not None for d in exc.value.diagnostics)
