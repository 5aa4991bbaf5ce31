"""The state of a storage element in derivative causality, read elsewhere.

A C held by an effort source has no state of its own: q = e/k is fixed by the source.
Signals, controllers, modulated elements and `record:` may still read `C1.q`; bgc
defines it as the function of the port variable that the elimination uses
(bgc/passes/equations.py). Once this failed at run time with NameError: C1__q.
"""
from __future__ import annotations

import numpy as np
import pytest

from bgc.simulate import simulate

E, K, M, B = 3.0, 2.0, 1.0, 0.5

HELD = f"""\
bgc: 1
model: held
parameters: {{E: {E}, k: {K}, m: {M}, b: {B}}}
elements:
  src:  {{type: Se, effort: E}}
  j0:   {{type: "0"}}
  C1:   {{type: C, stiffness: k}}
  R1:   {{type: R, resistance: b}}
  push: {{type: MSe, effort: "C1.q"}}
  j1:   {{type: "1"}}
  M1:   {{type: I, mass: m}}
  R2:   {{type: R, resistance: b}}
bonds: [src -> j0, j0 -> C1, j0 -> R1, push -> j1, j1 -> M1, j1 -> R2]
signals:
  twice: {{type: function, expr: "2*C1.q"}}
discrete:
  seen: {{initial: 0}}
controllers:
  sampler: {{period: 0.1, update: {{seen: "C1.q + M1.p"}}}}
"""

RUN = """\
bgc: 1
scenario: held_run
model: held.yaml
time: {end: 2.0, dt: 0.1}
solver: {rtol: 1.0e-10, atol: 1.0e-12}
record: [M1.p, C1.q, twice, seen]
"""


def test_state_held_by_a_source_is_read_by_signals_controllers_and_modulated_elements(tmp_path):
    (tmp_path / "held.yaml").write_text(HELD, encoding="utf-8")
    (tmp_path / "s.yaml").write_text(RUN, encoding="utf-8")
    r, _ = simulate(tmp_path / "s.yaml", output=tmp_path / "o.h5")
    assert r.provenance["success"]
    q = r.signal("C1.q").values
    np.testing.assert_allclose(q, E / K, rtol=1e-15)  # q = e/k with e = E, exact
    np.testing.assert_allclose(r.signal("twice").values, 2 * E / K, rtol=1e-15)
    # the MSe pushes the mass with C1.q: m dv/dt = E/k − b v from rest, v = E/(k b)(1 − e^(−bt/m));
    # tolerance 1e-8 of the final momentum: the run's rtol 1e-10 over 20 steps of a smooth decay
    t = r.time
    p = M * E / (K * B) * (1 - np.exp(-B * t / M))
    np.testing.assert_allclose(r.signal("M1.p").values, p, rtol=0, atol=1e-8 * p[-1])
    # the controller samples C1.q + M1.p every 0.1 s from t = 0, on the output grid: each
    # recorded value is that of the sample at the same instant (the same state: rounding only)
    np.testing.assert_allclose(r.signal("seen").values, E / K + r.signal("M1.p").values, rtol=1e-12)
