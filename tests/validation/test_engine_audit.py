"""Energy audit of the engine: the pseudo parts (the gas: mass and energy bonds, T·Ė and
P·ṁ are not power) are reported apart from the true mechanical and thermal parts, whose
balance closes. Checked against the work and heat written out here from the recorded
pressure, volume and temperatures (models/engine/single_cylinder_firing.yaml), not against
the audit's own powers."""
from __future__ import annotations

import numpy as np
import pytest

from tests.validation.test_engine_cylinder import LAM_GB, sig, trap


def test_pseudo_parts_are_reported_apart_and_the_true_part_closes(run_scenario):
    """What the true part receives from the pseudo part is the indicated work ∫P dV plus the
    heat λ_gb (T − T_b) the gas loses to the block, so audit.to_pseudo = −(∫P dV +
    ∫λ_gb (T − T_b) dt). Both sides are
    trapezoid sums on the 0.1 ms output grid of different signals (P·V̇ at the samples against
    P over the sampled V): they agree to 1e-4 of the transfer (measured 2e-6), far above the
    rounding and below the second-order grid error of a 2-ms combustion spike. The true
    part's dissipation is now positive (it was the negative sum of friction and gas work
    before the split); its balance closes to 1e-9 of the energy moved (solver tolerance:
    measured 4e-11)."""
    r = run_scenario("engine/single_cylinder_firing.yaml")
    b = r.energy_balance
    t = r.time
    P, V, T, Tb = sig(r, "cyl.P_gas"), sig(r, "cyl.V_gas"), sig(r, "cyl.T_gas"), sig(r, "cyl.T_b")
    delivered = trap(P, V) + trap(LAM_GB * (T - Tb), t)
    assert delivered > 1000  # a firing engine: the gas delivers work and heat to the true part
    assert b["to_pseudo"] == pytest.approx(-delivered, rel=1e-4)
    assert r.signal("audit.to_pseudo").values[-1] == pytest.approx(b["to_pseudo"])
    assert b["dissipated"] > 0
    assert abs(b["residual"]) < 1e-9 * abs(b["to_pseudo"])
    # the provenance names what crosses: the gas C-field's volume port and the heat source
    prov = r.provenance
    assert prov["audit_to_pseudo"] == "cyl.chamber"
    assert prov["audit_from_pseudo"] == "cyl.heat_in"
    assert "cyl.chamber" not in prov["audit_pseudo_elements"].split(", ")
    assert "cyl.to_block" in prov["audit_pseudo_elements"].split(", ")


def test_a_model_without_pseudo_parts_has_no_pseudo_term(run_scenario):
    """The quarter car has no pseudo bonds: no audit.to_pseudo, no modulation term."""
    r = run_scenario("suspension/passive_quarter_car_road.yaml")
    assert r.energy_balance is not None
    assert "to_pseudo" not in r.energy_balance and "modulation" not in r.energy_balance
    assert "audit.to_pseudo" not in [s.name for s in r.signals]
