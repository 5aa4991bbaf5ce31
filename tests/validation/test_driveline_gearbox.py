"""Single-lay-shaft gearbox (models/lib/layshaft_gearbox.yaml; chapter §1.9, Figs. 6.16-6.17)
on its rig models/driveline/gearbox_rig.yaml, scenario gearbox_rig_tip.yaml: 50 N·m on the
input from rest to a steady run (2 s), then a tip-out to −20 N·m through the backlash.

Checked against what does not depend on the model's junction structure:
* kinematics: in the steady run the speed ratio is the product of the mesh ratios,
  ω_o/ω_1 = (z_1/z_2)(z_3/z_4) from the tooth counts 23:35 and 28:33, the lay shaft turns
  backwards at (z_1/z_2) ω_1 and the housing is at rest;
* statics: in that steady run the housing passes τ_in − τ_out to its mount;
* angular momentum about the gearbox axis (all shafts parallel, internal mesh and bearing
  torques cancel): d/dt Σ J_k ω_k = τ_in − τ_out − τ_mount at every output time;
* the dead zone: while a mesh deflection is inside its backlash gap, the mesh passes no
  torque at all (spring and damper exactly 0).
"""
from __future__ import annotations

import numpy as np
import pytest

Z1, Z2, Z3, Z4 = 23, 35, 28, 33
BETA = 0.002
SCENARIO = "driveline/gearbox_rig_tip.yaml"


@pytest.fixture(scope="module")
def run(run_scenario):
    return run_scenario(SCENARIO)


def sig(r, name):
    return r.signal(name).values


def steady(r):
    return int(np.searchsorted(r.time, 1.99))


def test_steady_speed_ratio_is_the_product_of_the_mesh_ratios(run):
    """At t = 1.99 s (40 time constants of the load after the start) ω_o/ω_1 = (23/35)(28/33)
    = 0.557576 and ω_23/ω_1 = −23/35; what is left of the transient is below 1e-8 relative
    (measured 6e-11), the housing roll below 1e-8 of ω_1."""
    i = steady(run)
    w1, w23, wo, wb = (sig(run, n)[i] for n in ("gb.in_shaft.f", "gb.lay.f", "load.f", "gb.housing.f"))
    assert w1 > 50.0
    assert wo / w1 == pytest.approx((Z1 / Z2) * (Z3 / Z4), rel=1e-8)
    assert w23 / w1 == pytest.approx(-Z1 / Z2, rel=1e-8)
    assert abs(wb) < 1e-8 * w1
    assert sig(run, "gb.ratio")[0] == pytest.approx((Z1 / Z2) * (Z3 / Z4), rel=1e-12)


def test_housing_reaction_in_static_equilibrium(run):
    """τ_housing = τ_in − τ_out with τ_out the torque on the load (bond b2); 50 N·m in,
    about 87 N·m out, so the mount takes about −37 N·m. Tolerance 1e-6 of τ_in: the
    remaining acceleration terms at 1.99 s (measured 2e-7 relative)."""
    i = steady(run)
    t_in, t_out, t_h = sig(run, "drive.e")[i], sig(run, "b2.e")[i], sig(run, "gb.tau_housing")[i]
    assert t_in == 50.0 and t_out > 80.0
    assert t_h == pytest.approx(t_in - t_out, abs=1e-6 * t_in)
    # the mount spring holds it statically: K_b θ = τ_housing
    p = {k: v for k, (v, _) in run.parameters.items()}
    assert p["gb.K_b"] * sig(run, "gb.mount.q")[i] == pytest.approx(t_h, rel=1e-6)


def test_angular_momentum_balance_at_every_time(run):
    """Σ dp_k/dt over the input shaft, lay shaft, output shaft, load and housing (the efforts of
    their I elements) equals τ_in − τ_out,ext − τ_mount, with the load's drag as the external
    output torque. Same states: rounding, 1e-12 of the largest torque (measured 4e-14 N·m)."""
    dL = sum(sig(run, f"{n}.e") for n in ("gb.in_shaft", "gb.lay", "gb.out_shaft", "gb.housing", "load"))
    rhs = sig(run, "drive.e") - sig(run, "drag.e") - sig(run, "gb.tau_housing")
    scale = np.abs(sig(run, "b2.e")).max()
    assert np.abs(dL - rhs).max() < 1e-12 * scale


def test_no_torque_inside_the_backlash_gap(run):
    """After the tip-out both meshes cross their 2 mrad gap (the deflection changes sign); at
    every output time with |δ| < β/2 the spring and the damper pass exactly 0 N·m, and outside
    the gap, in the steady drive, the spring torque is K·(|δ| − β/2)."""
    t = run.time
    p = {k: v for k, (v, _) in run.parameters.items()}
    for m in ("12", "34"):
        q = sig(run, f"gb.mesh_{m}.q")
        gap = np.abs(q) < BETA / 2
        assert gap[t > 2.0].sum() >= 5, m                   # the gap is visited
        assert q[t < 2.0][-1] * q[-1] < 0, m                 # and crossed: the other flank
        assert np.all(sig(run, f"gb.mesh_{m}.e")[gap] == 0.0)
        assert np.all(sig(run, f"gb.damp_{m}.e")[gap] == 0.0)
        i = steady(run)
        k = p[f"gb.K_{m}"]
        assert sig(run, f"gb.mesh_{m}.e")[i] == pytest.approx(k * np.sign(q[i]) * (abs(q[i]) - BETA / 2), rel=1e-12)


def test_energy_balance_closes(run):
    """Supplied = stored change + dissipated to 1e-9 relative (the run's own audit at rtol 1e-8,
    measured 3e-12): the dead-zone springs store K/2·(|δ| − β/2)² outside the gap, nothing inside."""
    assert run.energy_balance["relative_residual"] < 1e-9
