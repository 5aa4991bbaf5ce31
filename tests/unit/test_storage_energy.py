"""Stored energy of C and I elements for the energy audit (bgc/elements/storage.py).

An element whose energy has no closed form bgc can print is left out of the audit with a
warning naming it; a failure that is not about the user's law (a bug) is not swallowed.
"""
from __future__ import annotations

import pytest
import sympy as sp

from bgc.api import check_model

MODEL = """\
bgc: 1
model: spring_law
parameters: {{k: 2.0}}
elements:
  push: {{type: Se, effort: 1.0}}
  j: {{type: "1"}}
  spring: {{type: C, effort: "{law}"}}
  damper: {{type: R, resistance: 0.5}}
bonds: [push -> j, j -> spring, j -> damper]
"""


def _check(tmp_path, law):
    p = tmp_path / "m.yaml"
    p.write_text(MODEL.format(law=law), encoding="utf-8")
    return check_model(p)


def _audit_warnings(report):
    return [d for d in report.warnings if d.code == "BGC404" and "energy audit" in d.message]


@pytest.mark.parametrize("law", ["k*q + q**3", "k*tanh(q)", "k*sqrt(abs(q))*sign(q)", "k*log(1 + q**2)*q"])
def test_closed_form_energies_are_audited(tmp_path, law):
    r = _check(tmp_path, law)
    assert r.valid and not _audit_warnings(r)
    (name, energy), = r.equations.energies
    assert name == "spring" and not energy.has(sp.Integral)


@pytest.mark.parametrize("law, why", [
    ("k*exp(q**2)", "an antiderivative (erfi) that generated code cannot print"),
    ("k/(1 - q**2)", "a pole at q = 1: sympy's antiderivative is complex (+iπ/2)"),
])
def test_element_without_printable_energy_is_named_in_a_warning(tmp_path, law, why):
    r = _check(tmp_path, law)
    assert r.valid, why
    (w,) = _audit_warnings(r)
    assert "C 'spring'" in w.message and "leaves this element out" in w.message and w.span.line == 7
    assert r.equations.energies == ()


def test_sympy_giving_up_is_a_warning(tmp_path, monkeypatch):
    def cannot(*a, **k):
        raise NotImplementedError("no rule")
    monkeypatch.setattr(sp, "integrate", cannot)
    r = _check(tmp_path, "k*q + q**3")
    assert r.valid and len(_audit_warnings(r)) == 1


def test_a_bug_while_integrating_is_not_swallowed(tmp_path, monkeypatch):
    class Bug(RuntimeError):
        pass

    def broken(*a, **k):
        raise Bug("internal")
    monkeypatch.setattr(sp, "integrate", broken)
    with pytest.raises(Bug):
        _check(tmp_path, "k*q + q**3")
