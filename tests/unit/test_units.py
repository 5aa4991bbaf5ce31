"""Units: the guarded parser, UDUNITS text, propagation through the equations and the
dimensional checks (BGC801-805)."""
from __future__ import annotations

import builtins
import json
import re
from pathlib import Path

import pytest
from model_subset import per_model

from bgc.api import check_model, model_files
from bgc.passes.units import infer_units
from bgc.units import UnitTextError, format_unit, parse_unit, registry

ROOT = Path(__file__).resolve().parents[2]
MODELS = per_model(model_files([ROOT / "models"], submodels=False))   # all with --slow (tests/model_subset.py)


# ---------------------------------------------------------------------------------------------
# parsing

@pytest.mark.parametrize("text, udunits", [
    ("N*m", "N m"), ("kg*m^2", "kg m^2"), ("N*m*s/rad", "N m s/rad"), ("J/(mol*K)", "J/mol/K"),
    ("m s-1", "m/s"), ("m2", "m^2"), ("1", "1"), ("1/s", "1/s"), ("ohm", "ohm"), ("kN", "kN"),
    ("degree", "degree"), ("deg", "degree"), ("%", "percent"), ("rpm", "rpm"), ("km/h", "km/h"),
    ("kg/(s*Pa^0.5)", "kg/s/Pa^(1/2)"), ("kWh", "kW h"), ("rev/min", "revolution/min"),
])
def test_accepted_units_are_written_as_udunits_text(text, udunits):
    assert format_unit(parse_unit(text)) == udunits


@pytest.mark.parametrize("text, suggestion", [("furlongs", None), ("Nm", "N*m"), ("Ohm", "ohm"),
                                              ("kgm", "kg*m"), ("Newton", "newton")])
def test_unknown_units_are_refused_with_a_suggestion(text, suggestion):
    with pytest.raises(UnitTextError, match="unknown unit") as exc:
        parse_unit(text)
    assert exc.value.suggestion == suggestion


@pytest.mark.parametrize("text", ["m**99999999", "km^1000", "m^13", "__import__('os')", "m; import os",
                                  "exp(1)", "", " ", "x" * 200, "kdegree", "N\u00b7m", "lambda: 0",
                                  # towers of small exponents: 10**10**10 would be computed by pint (found
                                  # by the mutation property test, which hung on it)
                                  "10**10**10", "m**2**3", "10^(10)^10", "(10**10)**10", "10^3"])
def test_unsafe_or_malformed_unit_text_is_refused(text):
    with pytest.raises(UnitTextError):
        parse_unit(text)


def test_parsing_never_evaluates_python(monkeypatch):
    calls = []
    monkeypatch.setattr(builtins, "eval", lambda *a, **k: calls.append(a) or 0)
    monkeypatch.setattr(builtins, "exec", lambda *a, **k: calls.append(a))
    registry()  # created before: pint's own definitions are not user text
    for text in ["N*m/rad", "kg*m^2", "J/(mol*K)", "m s-1"]:
        parse_unit(text)
    with pytest.raises(UnitTextError):
        parse_unit("__import__('os').system('true')")
    assert calls == []


# ---------------------------------------------------------------------------------------------
# UDUNITS text

# UDUNITS-2 product grammar as bgc writes it: factors ID[^INT] separated by spaces, then
# /ID[^INT] divisors; a fractional power is written ID^(P/Q) (UDUNITS refuses it: see format_unit)
_FACTOR = r"[A-Za-z]+(\^-?\d+)?"
UDUNITS = re.compile(rf"(1|{_FACTOR}( {_FACTOR})*)(/{_FACTOR})*")
FRACTIONAL = re.compile(r"\^\(-?\d+/\d+\)")


def udunits_problem(text: str) -> str | None:
    """Why `text` is not UDUNITS text of the unit pint reads from it (None when it is)."""
    if FRACTIONAL.search(text):
        return None if parse_unit(text) is not None else "unreadable"
    if not UDUNITS.fullmatch(text):
        return "outside the UDUNITS product grammar"
    try:
        import cf_units
    except ImportError:
        return None
    base = registry().Quantity(1, parse_unit(text)).to_base_units()
    base_text = format_unit(base.units).replace("radian", "rad")
    try:
        got = cf_units.Unit(text).convert(1.0, cf_units.Unit(base_text))
    except Exception as exc:  # noqa: BLE001 - any refusal by UDUNITS is the finding
        return f"UDUNITS: {exc}"
    return None if got == pytest.approx(base.magnitude, rel=1e-12) else f"UDUNITS reads {got} {base_text}"


def test_the_grammar_check_can_fail():
    assert udunits_problem("N m") is None and udunits_problem("m/s") is None
    assert all(udunits_problem(format_unit(parse_unit(t))) is None
               for t in ("kWh", "rev/min", "rpm", "degree", "percent", "MPa", "km/h", "J/(mol*K)", "1"))
    assert udunits_problem("N*m") is not None and udunits_problem("kg m**2") is not None


# ---------------------------------------------------------------------------------------------
# every model: every recorded signal has a unit, and it is UDUNITS text

# Unit warnings in shipped models, known and not hidden (strict xfails, so a fix shows):
# the gas-mixture C-field's log((m1 R1 T_r/(V p_r))²) gets a dimensional argument from the
# unit inference of the species signals bound into it; the four-wheel vehicle's speed
# controller adds its anti-windup back-calculation (a torque) to the speed error.
UNIT_WARNINGS_KNOWN = {"sofc_cell", "sofc_system", "gas_mixing_rig", "four_wheel_vehicle"}


@pytest.mark.parametrize("path", [pytest.param(m, marks=pytest.mark.xfail(
    strict=True, reason="known unit warnings (see UNIT_WARNINGS_KNOWN)")) if m.stem in UNIT_WARNINGS_KNOWN else m
    for m in MODELS], ids=lambda p: p.stem)
def test_every_variable_of_every_model_has_a_udunits_unit(path):
    r = check_model(path, simulation=False)
    eqs = r.equations
    assert eqs is not None, [d.headline() for d in r.errors]
    table, diags = infer_units(eqs)
    assert [d.headline() for d in diags] == []          # the shipped models are consistent
    names = ([str(x) for x in eqs.states] + [str(a.target) for a in eqs.assignments]
             + [i.name for i in r.graph.inputs] + [str(d) for d in eqs.discrete])
    missing = [n for n in names if not table.text(n)]
    assert missing == []
    bad = {n: (table.text(n), udunits_problem(table.text(n))) for n in names if udunits_problem(table.text(n))}
    assert bad == {}


def test_a_mass_given_as_an_expression_keeps_its_unit():
    # models/lib/quarter_vehicle.yaml: I element `body` with mass "m_w + m_c/4" (kg): the
    # vehicle speed, position and tyre force used to be written without units
    r = check_model(ROOT / "models/braking/abs_quarter_car_lib.yaml", simulation=False)
    t = infer_units(r.equations)[0]
    got = {n: t.text(n) for n in ("car.body.p", "car.body.f", "car.body.q", "front.tyre.v.e", "front.slip",
                                  "front.wheel.f", "front.wheel.e")}
    assert got == {"car.body.p": "N s", "car.body.f": "m/s", "car.body.q": "m", "front.tyre.v.e": "N",
                   "front.slip": "1", "front.wheel.f": "rad/s", "front.wheel.e": "N m"}


# ---------------------------------------------------------------------------------------------
# checks

HEAD = """bgc: 1
model: m
parameters:
  m: {value: 2, unit: kg}
  k: {value: 1000, unit: N/m}
  J: {value: 0.1, unit: kg*m^2}
  r: {value: 0.3, unit: m}
  x0: {value: 1, unit: mm}
  v0: {value: 1, unit: m/s}
inputs:
  F: {unit: N}
"""


def _check(tmp_path, body, strict=False):
    f = tmp_path / "m.yaml"
    f.write_text(HEAD + body, encoding="utf-8")
    r = check_model(f, simulation=False, strict=strict)
    return [(d.code, d.severity.value, d.span.line if d.span else 0, d.subject) for d in r.diagnostics
            if d.code.startswith("BGC8")], r


def test_a_consistent_model_has_no_unit_diagnostics(tmp_path):
    got, r = _check(tmp_path, """elements:
  push:   {type: Se, effort: F}
  j:      {type: "1"}
  spring: {type: C, stiffness: k}
  mass:   {type: I, mass: m}
bonds:
  - push -> j
  - j -> spring
  - j -> mass
""")
    assert got == [] and r.valid


def test_adding_a_force_to_a_speed_is_reported(tmp_path):
    got, _ = _check(tmp_path, """elements:
  push:   {type: Se, effort: "F + v0"}
  j:      {type: "1"}
  mass:   {type: I, mass: m}
bonds:
  - push -> j
  - j -> mass
""")
    assert got == [("BGC802", "warning", 13, "push")]


def test_strict_makes_unit_warnings_errors(tmp_path):
    got, r = _check(tmp_path, """elements:
  push:   {type: Se, effort: "F + v0"}
  j:      {type: "1"}
  mass:   {type: I, mass: m}
bonds:
  - push -> j
  - j -> mass
""", strict=True)
    assert got == [("BGC802", "error", 13, "push")] and not r.valid


def test_units_of_different_size_are_not_added(tmp_path):
    # bgc converts nothing: 1 mm + 1 m is 1.001 of neither
    got, _ = _check(tmp_path, """elements:
  push:   {type: Se, effort: F}
  j:      {type: "1"}
  spring: {type: C, effort: "k*(q + x0)"}
  mass:   {type: I, mass: m}
bonds:
  - push -> j
  - j -> spring
  - j -> mass
""")
    assert ("BGC802", "warning", 15, "spring") in got


def test_a_transformer_whose_ratio_does_not_match_its_bonds_is_reported(tmp_path):
    # r (m) between two translational sides: e_in = r e_out gives N m, not N
    got, _ = _check(tmp_path, """elements:
  push:   {type: Se, effort: F}
  j:      {type: "1"}
  mass:   {type: I, mass: m}
  gear:   {type: TF, ratio: r}
  j2:     {type: "1"}
  load:   {type: I, mass: m}
  spring: {type: C, stiffness: k}
bonds:
  - push -> j
  - j -> mass
  - j -> gear.in
  - gear.out -> j2
  - j2 -> load
  - j2 -> spring
""")
    assert [g for g in got if g[3] == "gear"] == [("BGC804", "warning", 16, "gear")]


def test_a_transformer_from_rotation_to_translation_is_consistent(tmp_path):
    got, r = _check(tmp_path, """elements:
  push:   {type: Se, effort: F}
  j:      {type: "1"}
  mass:   {type: I, mass: m}
  wheel:  {type: TF, ratio: r}
  j2:     {type: "1"}
  hub:    {type: I, inertia: J}
bonds:
  - push -> j
  - j -> mass
  - j2 -> wheel.in
  - wheel.out -> j
  - j2 -> hub
""")
    t = infer_units(r.equations)[0]
    assert got == [] and t.text("hub.f") == "rad/s" and t.text("hub.e") == "N m" and t.text("hub.p") == "N m s"


def test_a_junction_joining_a_force_and_a_torque_is_reported(tmp_path):
    got, _ = _check(tmp_path, """elements:
  push:   {type: Se, effort: F}
  j:      {type: "0"}
  spring: {type: C, stiffness: k}
  hub:    {type: I, inertia: J}
bonds:
  - push -> j
  - j -> spring
  - j -> hub
""")
    assert got and all(c in ("BGC804", "BGC805") for c, *_ in got)


def test_a_function_of_a_dimensional_argument_is_reported(tmp_path):
    got, _ = _check(tmp_path, """elements:
  push:   {type: Se, effort: "F*exp(v0)"}
  j:      {type: "1"}
  mass:   {type: I, mass: m}
bonds:
  - push -> j
  - j -> mass
""")
    assert got == [("BGC803", "warning", 13, "push")]


def test_a_difference_of_logarithms_needs_only_a_dimensionless_ratio(tmp_path):
    got, _ = _check(tmp_path, """elements:
  push:   {type: Se, effort: "F*(1 + log(v0) - log(mass.f))"}
  j:      {type: "1"}
  mass:   {type: I, mass: m}
bonds:
  - push -> j
  - j -> mass
""")
    assert got == []


def test_unknown_units_are_errors_reported_together(tmp_path):
    f = tmp_path / "m.yaml"
    f.write_text("""bgc: 1
model: m
parameters:
  m: {value: 2, unit: furlongs}
  k: {value: 1000, unit: Nm}
inputs:
  F: {unit: "m**99999999"}
elements:
  push:   {type: Se, effort: F}
  j:      {type: "1"}
  spring: {type: C, stiffness: k}
  mass:   {type: I, mass: m}
bonds:
  - push -> j
  - j -> spring
  - j -> mass
""", encoding="utf-8")
    r = check_model(f)
    got = [(d.code, d.span.line, d.span.column, d.subject, d.suggestion) for d in r.errors]
    assert got == [("BGC801", 4, 23, "m", None), ("BGC801", 5, 26, "k", "N*m"), ("BGC801", 7, 13, "F", None)]


# ---------------------------------------------------------------------------------------------
# the generated modules (the golden code of every model, which tests/golden keeps equal to
# what `bgc export python` writes): what results record, they give a unit

GOLDEN = sorted((ROOT / "tests/golden/code").glob("*.py"))


def _constants(path: Path) -> dict:
    import ast
    out = {}
    for node in ast.parse(path.read_text(encoding="utf-8")).body:
        if isinstance(node, ast.Assign) and len(node.targets) == 1 and isinstance(node.targets[0], ast.Name):
            name = node.targets[0].id
            if name in ("STATES", "SIGNALS", "UNITS", "INPUTS", "INPUT_UNITS", "DISCRETE", "DISCRETE_UNITS"):
                v = node.value
                if isinstance(v, ast.Call):  # a large constant is written json.loads('...')
                    out[name] = json.loads(ast.literal_eval(v.args[0]))
                else:
                    out[name] = ast.literal_eval(v)
    return out


@pytest.mark.parametrize("path", GOLDEN, ids=lambda p: p.stem)
def test_every_recorded_signal_of_the_generated_module_has_a_unit(path):
    c = _constants(path)
    units = c["UNITS"]
    assert [s for s in (*c["STATES"], *c["SIGNALS"]) if not units.get(s)] == []
    assert len(c["INPUT_UNITS"]) == len(c["INPUTS"]) and all(c["INPUT_UNITS"])
    assert len(c["DISCRETE_UNITS"]) == len(c["DISCRETE"]) and all(c["DISCRETE_UNITS"])
    texts = {*units.values(), *c["INPUT_UNITS"], *c["DISCRETE_UNITS"]}
    assert {t: udunits_problem(t) for t in texts if udunits_problem(t)} == {}
