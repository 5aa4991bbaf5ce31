"""The V8's clutch pedal within one run (models/engine/v8_clutch.yaml): the clutch of
models/engine/v8_engine.yaml is a C and an R whose stiffness K_c·pedal and damping
R_c·pedal follow the pedal input; the pedal is up (unclutched) until 50 ms, at 0.3
(partial) from 60 to 110 ms, down (clutched) from 120 ms, while the starter cranks the
engine with first gear engaged and the vehicle at rest. Checked against relations
written out here: the transmitted torque is the clutch's effort K_c·pedal·q + R_c·pedal·
(ω − ω_g); the energy the moving pedal puts into the clutch spring is
∫½ K_c (d pedal/dt) q² dt with d pedal/dt from the pedal table."""
from __future__ import annotations

import numpy as np
import pytest

K_C = 5000.0
PEDAL_T, PEDAL_V = [0, 0.05, 0.06, 0.11, 0.12, 0.2], [0, 0, 0.3, 0.3, 1, 1]


def sig(r, name):
    return r.signal(name).values


@pytest.fixture(scope="module")
def run(run_scenario):
    return run_scenario("engine/v8_clutch.yaml")


def test_the_pedal_sequence_sets_the_transmitted_torque(run):
    """Unclutched: no torque at all (exactly 0: K_c·0 and R_c·0), the vehicle at rest.
    Partial: the torque rises as the clutch winds up under the slip, and the vehicle
    starts to move. Clutched: the torque is several times the partial clutch's (mean over
    the phase more than twice that of the partial phase; measured 4.8×) and the vehicle,
    in first gear, drags the cranking engine down from the starter's 20.9 rad/s to below
    a quarter of it."""
    r = run
    t, torque, veh, w = r.time, sig(r, "clutch_torque"), sig(r, "vehicle.p"), sig(r, "flywheel.f")
    np.testing.assert_allclose(sig(r, "clutch"), np.interp(t, PEDAL_T, PEDAL_V), atol=1e-12)
    up = t < 0.05
    assert np.all(torque[up] == 0) and np.all(veh[up] == 0)
    assert w[up][-1] > 19.0  # cranking at about ω_st before the pedal moves
    partial = (t > 0.06) & (t < 0.11)
    clutched = t > 0.12
    assert torque[partial][-1] > torque[partial][0] > 0
    assert veh[partial][-1] > veh[partial][0] > 0
    assert torque[clutched].mean() > 2 * torque[partial].mean()
    assert abs(w[-1]) < 0.25 * w[up][-1]


def test_the_audit_names_the_modulated_spring_and_its_term(run):
    """The audit reports the modulated C's energy as its own term: audit.modulation equals
    ∫½ K_c (d pedal/dt) q² dt written out here from the pedal table's slopes and the
    recorded wind-up q (per 0.1 ms grid interval ½ ΔK (q_k² + q_k+1²)/2, the rule the audit
    applies to the module's energies; agreement 1e-9, measured 1e-15). Without the term the
    balance would miss its whole size (the modulation is above 1 kJ); with it the residual,
    which compares the solver's integrated powers with the stored energy, is below 5e-3 of
    the modulation (measured 2.0e-3: the term is a trapezoid sum on the output grid, not
    the solver's quadrature, and q oscillates at the clutch's ~500 rad/s, 120 samples per
    period). The results' provenance names the element."""
    r = run
    t, q = r.time, sig(r, "clutch_spring.q")
    mid = 0.5 * (t[1:] + t[:-1])
    slope = np.zeros_like(mid)
    for (t0, t1), (v0, v1) in zip(zip(PEDAL_T, PEDAL_T[1:]), zip(PEDAL_V, PEDAL_V[1:])):
        slope[(mid > t0) & (mid < t1)] = (v1 - v0) / (t1 - t0)
    expected = float(np.sum(0.5 * K_C * slope * 0.5 * (q[1:] ** 2 + q[:-1] ** 2) * np.diff(t)))
    b = r.energy_balance
    assert b["modulation"] > 1000
    assert b["modulation"] == pytest.approx(expected, rel=1e-9)
    assert abs(b["residual"]) < 5e-3 * b["modulation"]
    assert abs(b["residual"] + b["modulation"]) > 0.5 * b["modulation"]
    assert r.provenance["audit_modulated"] == "clutch_spring"
    assert r.signal("audit.modulation").values[-1] == pytest.approx(b["modulation"])


def test_check_warns_that_the_modulated_clutch_does_not_conserve_energy():
    """`bgc check` names the modulated C (BGC407) and not the fixed-stiffness propeller shaft."""
    from bgc.api import check_model
    rep = check_model("models/engine/v8_engine.yaml")
    mine = [d for d in rep.diagnostics if d.code == "BGC407"]
    assert [d.subject for d in mine] == ["clutch_spring"]
    assert "audit.modulation" in mine[0].message
