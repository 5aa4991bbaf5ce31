"""Range clutches of the shift system (models/lib/dog_clutch_shift.yaml) pressed by two
amplifier valves (models/driveline/range_clutch_rig.yaml), scenario range_clutch_rig_upshift:
a clutch-to-clutch shift from the low (1st) to the high (4th, direct) clutch, dog in neutral.

Checked: speed ratios on each clutch against the gear ratios, the torque handed over from
one clutch to the other, and the energy audit.
"""
from __future__ import annotations

import numpy as np
import pytest

SCENARIO = "driveline/range_clutch_rig_upshift.yaml"


@pytest.fixture(scope="module")
def run(run_scenario):
    return run_scenario(SCENARIO)


def sig(r, name):
    return r.signal(name).values


def test_energy_audit_closes(run):
    """Bench, coil and line work = stored change + dissipation, to 1e-9 of the work (measured
    1.6e-11): the kinetic energy the input gives up on the upshift is dissipated in the
    clutches and the load."""
    assert run.energy_balance["relative_residual"] < 1e-9


def test_speed_ratio_on_each_clutch(run):
    """ω_d/ω_u = 1/2.80 on the low clutch (0.1-0.3 s) to 1e-3 (measured 1.2e-4) and 1 on the high
    clutch (0.9-1.0 s) to 3e-3 (measured 9.6e-4): a locked clutch of the tanh law keeps the
    micro-slip w_c·atanh(T/T_cap) ≈ 0.5 rad/s · 20/510 = 0.02 rad/s, 1e-3 of the 20 rad/s the
    input turns at in 4th. Without the dog the meshes stay unloaded."""
    t = run.time
    for (a, b), n, tol in (((0.1, 0.3), 1 / 2.8, 1e-3), ((0.9, 1.0), 1.0, 3e-3)):
        k = (t >= a) & (t <= b)
        np.testing.assert_allclose(sig(run, "tr.shafts.d.f")[k] / sig(run, "tr.shafts.u.f")[k], n, rtol=tol)
    assert np.all(sig(run, "tr.mesh_2.e") == sig(run, "tr.mesh_2.e")[0])
    assert np.all(sig(run, "tr.mesh_3.e") == sig(run, "tr.mesh_3.e")[0])


def test_torque_handed_over(run):
    """Before the shift the low clutch carries the bench torque (20 N·m to 1e-3: J_u does not
    accelerate) and the high clutch nothing; at the end the high clutch carries it, its valve
    at the applied pressure, and the low clutch nothing (its clamp force is zero)."""
    t = run.time
    k0 = (t > 0.1) & (t < 0.3)
    np.testing.assert_allclose(sig(run, "tr.c_low.e")[k0], 20.0, rtol=1e-3)
    assert np.all(sig(run, "tr.c_high.e")[k0] == 0.0)
    assert sig(run, "v_low.N_clamp")[-1] == 0.0 and sig(run, "tr.c_low.e")[-1] == 0.0
    assert sig(run, "v_high.N_clamp")[-1] > 1e4
    assert sig(run, "tr.c_high.e")[-1] > 20.0      # still slowing the input to 20 rad/s
