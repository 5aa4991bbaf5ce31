"""The solver's energy audit on the SOFC cell (models/fuelcell/sofc_cell.yaml), an open
true bond graph: gross enthalpy flows of ~2.8 kW through the reservoirs against a net
of a few W. The audit integrals take an absolute tolerance of rtol × span × the gross
power at the start (bgc.simulate.solver_atol), so they no longer steer the step size.
"""
from __future__ import annotations

import numpy as np
import pytest

from bgc import simulate

STEADY, STEP = "fuelcell/sofc_cell_steady.yaml", "fuelcell/sofc_cell_current_step.yaml"


def gross_power_at_start(result) -> float:
    return float(sum(abs(s.values[0]) for s in result.signals if s.name.startswith("power.")))


@pytest.mark.parametrize("scenario", [STEADY, STEP])
def test_the_audit_closes(run_scenario, scenario):
    r = run_scenario(scenario)
    assert r.provenance["success"]
    eb = r.energy_balance
    span = float(r.time[-1] - r.time[0])
    # bound: the audit integrals' own absolute tolerance, rtol × span × gross power (8e-2 J
    # for the 3000 s step); what the balance leaves must be within it. Measured: 2.6e-6 J
    # (current step, 6439 J stored), 5.7e-11 J (steady, 0.57 J stored).
    bound = r.provenance["rtol"] * span * gross_power_at_start(r)
    assert abs(eb["residual"]) <= bound
    # and far below the energy moved: 1e-8 of the stored change, ten times the rtol 1e-8
    # of the states whose energy it is (measured 4e-10 for the step)
    assert abs(eb["residual"]) <= 1e-8 * max(abs(eb["stored_change"]), 1.0) * 10


def test_the_audit_tolerance_follows_the_gross_power():
    # the rule itself: audit integrals rtol × gross × span, never below the scenario's atol
    a = simulate.solver_atol(1e-12, 1e-8, 3, True, gross=2760.0, span=600.0)
    assert list(a[:3]) == [1e-12] * 3 and a[3] == a[4] == pytest.approx(1e-8 * 2760.0 * 600.0)
    assert list(simulate.solver_atol(1e-9, 1e-6, 2, True, gross=0.0, span=10.0)) == [1e-9] * 4
    assert simulate.solver_atol(1e-9, 1e-6, 2, False) == 1e-9
