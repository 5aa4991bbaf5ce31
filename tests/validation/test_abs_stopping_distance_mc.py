"""ABS stopping distance over surface friction (models/studies/abs_stopping_distance_mc.yaml).

Checked against things the sweep does not compute:

* the sweep with mu_s fixed gives the scenario's own single run (`bgc simulate`);
* a lower bound from Newton's law alone: the tyre force never exceeds mu_peak F_z with
  F_z = m g (the quarter car's static load), and drag only helps, so with
  m dv/dt = -F_x - c v^2 and |F_x| <= mu_p m g,
      x_stop >= m/(2c) ln((mu_p m g + c v0^2)/(mu_p m g + c v_stop^2)),
  which tends to (v0^2 - v_stop^2)/(2 mu_p g) as c -> 0. That drag-free bound is no bound
  for this model on slippery surfaces: the ABS stops within 1.3-1.4 % of the shortest
  distance the tyre allows, and below mu_s of about 0.73 the drag (77 N at 100 km/h against
  a tyre force of mu_p m g = 1.2 kN on snow) helps more than that;
* the distance falls as the friction rises, over the whole Monte Carlo sample. Scaling the
  Burckhardt curve by mu_s leaves the slip of its peak (0.17) and the ABS thresholds
  (0.2, 0.25) where they are, so the controller holds the same slip band on every surface
  and the tyre force at each slip is mu_s times larger: the deceleration is mu_s mu_0 g with
  an ABS efficiency that the sample shows nearly constant (bound / distance = 0.986-0.987),
  so x_stop ~ v0^2/(2 mu_s eta mu_p g) must fall strictly with mu_s.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from bgc import sweep as sw
from bgc.simulate import simulate

pytest.importorskip("xarray")
pytest.importorskip("h5netcdf")

ROOT = Path(__file__).resolve().parents[2]
STUDY = ROOT / "models" / "studies" / "abs_stopping_distance_mc.yaml"
SCENARIO = ROOT / "models" / "braking" / "abs_quarter_car_lib_mu_stop.yaml"

# model data (models/lib/quarter_vehicle.yaml, wheel.yaml, abs_quarter_car_lib_mu.yaml)
M = 40.0 + 1200.0 / 4          # kg, m_w + m_c/4
G = 9.81                       # m/s^2
C_AERO = 0.1                   # N s^2/m^2
V0 = 9444.444444444445 / M     # m/s: the scenario's initial momentum / mass (100 km/h)
V_STOP = 0.1                   # m/s: the stop event
C1, C2, C3 = 1.2801, 23.99, 0.52


def mu_peak(mu_s: float) -> float:
    """Peak of mu_s [C1 (1 - exp(-C2 s)) - C3 s]: at s* = ln(C1 C2 / C3)/C2."""
    s = math.log(C1 * C2 / C3) / C2
    return mu_s * (C1 * (1 - math.exp(-C2 * s)) - C3 * s)


def distance_bound(mu_s: float, drag: bool = True) -> float:
    """Shortest distance from V0 to V_STOP with the largest tyre force (and, if drag, the drag)."""
    a = mu_peak(mu_s) * M * G
    if not drag:
        return (V0 ** 2 - V_STOP ** 2) / (2 * mu_peak(mu_s) * G)
    return M / (2 * C_AERO) * math.log((a + C_AERO * V0 ** 2) / (a + C_AERO * V_STOP ** 2))


def test_peak_friction_of_dry_asphalt():
    # Burckhardt dry asphalt: peak 1.17 near 17 % slip (Kiencke & Nielsen); the closed form
    # above against a dense numerical maximum (grid spacing 1e-6 in slip: error ~1e-10)
    s = np.linspace(0, 1, 1_000_001)
    assert mu_peak(1.0) == pytest.approx(np.max(C1 * (1 - np.exp(-C2 * s)) - C3 * s), abs=1e-9)
    assert mu_peak(1.0) == pytest.approx(1.17, abs=0.005)


def _summary(ds, name):
    return np.asarray(ds[name].values, dtype=float)


def test_fixed_friction_sweep_equals_the_single_run_and_respects_the_bound(tmp_path):
    """Quick check: two surfaces, serially; the first is the scenario's own run."""
    study = sw.load_sweep(STUDY)
    t_end = 3.2   # mu_s = 0.85 stops at about 2.9 s
    plan = sw.plan_sweep(SCENARIO, {"mu_s": [1.0, 0.85]}, "list", summary=study.summary,
                         record=study.record, t_end=t_end)
    outs, how = sw.execute(plan, jobs=1)
    ds = sw.to_dataset(plan, outs, how)
    assert list(ds["success"].values) == [1, 1] and list(_summary(ds, "stopped")) == [1.0, 1.0]
    x = _summary(ds, "stop_distance")

    result, _ = simulate(SCENARIO, t_end=t_end, output=tmp_path / "single.h5")
    single = {s.name: s for s in result.signals}
    # The same compiled module, inputs, initial state and solver settings: the sweep's run is
    # the single run; 1e-12 relative allows only for rounding, anything more is a changed run.
    assert x[0] == pytest.approx(float(single["x_stop"].values[-1]), rel=1e-12)
    assert np.allclose(ds["x_stop"].values[0], single["x_stop"].values, rtol=1e-12, atol=0)

    assert x[1] > x[0]  # less friction, longer stop
    for mu_s, xi in zip((1.0, 0.85), x):
        assert xi >= distance_bound(mu_s)
        assert xi >= distance_bound(mu_s, drag=False)  # holds for mu_s above about 0.73 (module docstring)
        # the ABS gets close to the peak: measured 1.4 % longer than the shortest distance;
        # 2 % leaves room for a change of the controller's timing by one sample
        assert xi <= 1.02 * distance_bound(mu_s)


@pytest.mark.slow
def test_monte_carlo_over_friction(tmp_path):
    """The shipped study: 24 seeded draws of mu_s in [0.3, 1], on the local pool."""
    plan = sw.plan_from_file(STUDY)
    assert plan.kind == "random" and plan.runs == 24
    path, ds = sw.sweep(plan, tmp_path / "mc.nc", jobs=2)
    assert int(ds.attrs["runs_failed"]) == 0
    mu = _summary(ds, "mu_s")
    x = _summary(ds, "stop_distance")
    assert np.all(_summary(ds, "stopped") == 1.0)   # every run stopped before its 10 s
    assert 0.3 <= mu.min() and mu.max() <= 1.0
    order = np.argsort(mu)
    assert np.all(np.diff(x[order]) < 0), "the stopping distance must fall strictly as the friction rises"
    bounds = np.array([distance_bound(m) for m in mu])
    assert np.all(x >= bounds)
    efficiency = bounds / x   # the ABS's distance relative to the shortest one the tyre allows
    assert efficiency.min() > 0.98, efficiency   # measured 0.986-0.987: see test above for the margin
    # The same seed draws the same surfaces: the file is reproducible
    again = sw.design_from_random(sw.load_sweep(STUDY).random)["mu_s"]
    assert np.array_equal(np.asarray(again), mu)
