"""Storage elements in derivative causality.

1. Two inertias rigidly coupled by a gear (models/examples/rigid_tf.yaml): the
   causality procedure gives the second inertia J2 derivative causality (its
   speed is n times that of J1). bgc eliminates it by reflecting its inertia
   onto J1's state, so the run must match the lumped system written by hand
   (torque balance on the input shaft, with the output-shaft torque
   τ_out = J_out dω_out/dt + b_out ω_out passed back through the gear as n·τ_out):

       (J_in + n² J_out) dω_in/dt = τ - n² b_out ω_in
       ⇒ ω_in(t) = τ/(n² b_out) · (1 - exp(-n² b_out t / (J_in + n² J_out))).

2. Derivative causality that cannot be eliminated (an inertia whose speed is
   imposed by a flow source: its momentum would need the time derivative of an
   input) must be refused clearly: exit code 1, an error naming the element and
   saying it is in derivative causality, no traceback, no results file.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from bgc.api import check_model
from bgc.cli import main

MODELS = Path(__file__).resolve().parents[2] / "models"
J_IN, J_OUT, N, B_OUT, TAU = 0.01, 0.2, 0.25, 0.01, 1.0


def test_check_reports_j2_in_derivative_causality():
    doc = check_model(MODELS / "examples" / "rigid_tf.yaml").to_json()
    assert doc["valid"]
    assert [d["element"] for d in doc["derivative_causality"]] == ["J2"]
    assert doc["states"] == ["J1.p"]


def test_rigid_gear_runs_as_the_lumped_inertia(run_scenario):
    """rigid_tf_drive.yaml against the closed form above.

    Tolerance 1e-6 relative to the final speed: a linear first-order system
    integrated by Radau at the default rtol 1e-6 / atol 1e-9 with time constant
    J_eq/(n² b) = 36 s ≫ the 1 s run, i.e. a nearly linear speed ramp that the
    integrator follows almost exactly (measured 5e-12). Without the reflected
    inertia (J_eq = J_in) the speed would come out 2.25 times too high.
    """
    r = run_scenario("examples/rigid_tf_drive.yaml")
    j_eq, b_eq = J_IN + N ** 2 * J_OUT, N ** 2 * B_OUT
    w = TAU / b_eq * (1 - np.exp(-b_eq * r.time / j_eq))
    np.testing.assert_allclose(r.signal("J1.f").values, w, rtol=0, atol=1e-6 * w[-1])
    np.testing.assert_allclose(r.signal("J2.f").values, N * w, rtol=0, atol=1e-6 * N * w[-1])
    np.testing.assert_allclose(r.signal("J1.p").values, J_IN * w, rtol=0, atol=1e-6 * J_IN * w[-1])
    # both inertias store energy, J2 at the geared-down speed
    np.testing.assert_allclose(r.signal("energy.J2").values, J_OUT * (N * w) ** 2 / 2,
                               rtol=0, atol=1e-6 * J_OUT * (N * w[-1]) ** 2)
    b = r.energy_balance
    assert b["stored_change"] == pytest.approx(j_eq * w[-1] ** 2 / 2, rel=1e-6)
    assert b["relative_residual"] < 1e-6, b


DRIVEN_MASS = """\
bgc: 1
model: driven_mass
parameters:
  m: {value: 2.0, unit: kg}
  b: {value: 0.5, unit: N*s/m}
inputs:
  v_in: {unit: m/s}
elements:
  drive: {type: Sf, flow: v_in}
  j: {type: "1"}
  mass: {type: I, mass: m}
  fric: {type: R, resistance: b}
bonds:
  - drive -> j
  - j -> mass
  - j -> fric
"""

DRIVEN_MASS_RUN = """\
bgc: 1
scenario: driven_mass_ramp
model: driven_mass.yaml
inputs:
  v_in: {type: ramp, slope: 1.0}
time: {end: 1.0, dt: 0.01}
"""


def test_simulate_refuses_derivative_causality_it_cannot_eliminate(tmp_path, capsys):
    (tmp_path / "driven_mass.yaml").write_text(DRIVEN_MASS, encoding="utf-8")
    scenario = tmp_path / "driven_mass_ramp.yaml"
    scenario.write_text(DRIVEN_MASS_RUN, encoding="utf-8")
    out = tmp_path / "driven.h5"
    rc = main(["simulate", str(scenario), "-o", str(out), "-q"])
    captured = capsys.readouterr()
    err = captured.err
    assert rc == 1, err
    assert "Traceback" not in captured.out + err
    assert "internal error" not in err
    assert "error[BGC501]" in err
    assert "mass" in err and "derivative causality" in err
    assert "v_in" in err                          # says why: it would need dv_in/dt
    assert not out.exists()                       # refused before anything ran


def test_eliminated_momentum_is_recorded(tmp_path):
    """J2.p, the momentum of the inertia in derivative causality, is not a state but a
    function of J1's: J2.p = J_out·ω_out = J_out·n·J1.p/J_in. Recording it used to fail
    in the generated code (NameError: J2__p). Both sides are computed from the same
    state in double precision: rtol 1e-12 is rounding only."""
    from bgc.simulate import simulate
    (tmp_path / "rigid_tf.yaml").write_text((MODELS / "examples" / "rigid_tf.yaml").read_text(encoding="utf-8"),
                                            encoding="utf-8")
    (tmp_path / "s.yaml").write_text("bgc: 1\nscenario: s\nmodel: rigid_tf.yaml\ninputs: {tau_in: 1.0}\n"
                                     "time: {end: 1.0, dt: 0.01}\nrecord: [J1.p, J2.p]\n", encoding="utf-8")
    r, _ = simulate(tmp_path / "s.yaml", output=tmp_path / "o.h5")
    p1, p2 = r.signal("J1.p").values, r.signal("J2.p").values
    assert p1[-1] > 0
    np.testing.assert_allclose(p2, J_OUT * N * p1 / J_IN, rtol=1e-12, atol=0)
