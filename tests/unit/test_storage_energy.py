"""Stored energy of C and I elements for the energy audit (bgc/elements/storage.py).

An element whose energy has no closed form bgc can print is left out of the audit with a
warning naming it; a failure that is not about the user's law (a bug) is not swallowed.
"""
from __future__ import annotations

import pytest
import sympy as sp

from bgc.api import check_model
from bgc.elements import storage


@pytest.fixture(autouse=True)
def fresh_energy_cache():
    """Stored energies are cached per law in canonical symbols: the tests that replace
    sympy's integrator must not see an energy computed before."""
    storage._stored_energy_canonical.cache_clear()
    yield
    storage._stored_energy_canonical.cache_clear()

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


@pytest.mark.parametrize("law", ["k*(q - max(-b, min(b, q)))", "k*(q - b) if q > b else (k*(q + b) if q < -b else 0)"])
def test_dead_zone_spring_energy_is_right_on_both_sides(tmp_path, law):
    # sympy's definite ∫₀^q of the min/max form is 0 for q < 0; the quadrature check rejects
    # it and the indefinite antiderivative F(q) − F(0) is used instead
    p = tmp_path / "m.yaml"
    p.write_text(MODEL.replace("{{k: 2.0}}", "{{k: 2.0, b: 0.5}}").format(law=law), encoding="utf-8")
    r = check_model(p)
    assert r.valid and not _audit_warnings(r)
    (_, energy), = r.equations.energies
    q = next(s for s in energy.free_symbols if s.name.endswith("q"))
    b, k = (next(s for s in energy.free_symbols if s.name == n) for n in ("b", "k"))
    for qv, expected in [(-1.0, 0.25), (-0.2, 0.0), (0.3, 0.0), (2.0, 2.25)]:
        value = float(energy.subs({q: qv, b: 0.5, k: 2.0}))
        assert value == pytest.approx(expected, abs=1e-12)   # ½ k (|q| − b)² outside the play


def test_sympy_antiderivative_that_disagrees_with_quadrature_is_refused(monkeypatch):
    from bgc.elements import storage
    s, q = sp.symbols("s q", real=True)
    wrong = lambda integrand, var, lo, hi: hi ** 2   # noqa: E731 (the upper limit squared: wrong on purpose)
    monkeypatch.setattr(storage, "_by_antiderivative", wrong)
    monkeypatch.setattr(storage, "_definite", wrong)
    assert storage.stored_energy(s, (s, 0, q)) is None
    monkeypatch.undo()
    storage._stored_energy_canonical.cache_clear()
    assert storage.stored_energy(s, (s, 0, q)) == q ** 2 / 2


def test_one_law_in_two_instances_is_integrated_once(monkeypatch):
    """The energy is cached per law in canonical symbols: a second instance of the same
    law (other symbol names) reuses it, and gets it back in its own symbols."""
    calls = []
    real = storage._definite
    monkeypatch.setattr(storage, "_definite", lambda *a: calls.append(a) or real(*a))
    s = sp.Dummy("s", real=True)
    energies = []
    for prefix in ("fl", "fr"):
        q, k, b = sp.symbols(f"{prefix}.q {prefix}.k {prefix}.b", real=True)
        law = k * (s - sp.Max(-b, sp.Min(b, s)))
        energies.append((q, k, b, storage.stored_energy(law, (s, 0, q))))
    assert len(calls) == 1
    for q, k, b, energy in energies:
        assert energy.free_symbols <= {q, k, b}
        assert float(energy.subs({q: 2.0, k: 3.0, b: 0.5})) == pytest.approx(3.0 * 1.5 ** 2 / 2, abs=1e-12)
