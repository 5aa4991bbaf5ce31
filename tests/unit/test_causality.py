"""Unit tests of the causality pass (SCAP) on small hand-written models."""
from __future__ import annotations

import json
import textwrap
from pathlib import Path

import pytest

from bgc.api import check_model

ROOT = Path(__file__).resolve().parents[2]
QUARTER_CAR = ROOT / "models" / "quarter_car.yaml"


def check(text: str, preferred: str = "integral", name: str = "unit.yaml"):
    return check_model(name, preferred=preferred, text=textwrap.dedent(text))


def bond(report, name: str) -> dict:
    """The JSON entry of one bond."""
    return next(b for b in report.to_json()["bonds"] if b["name"] == name)


def effort_by(report, name: str) -> str:
    return bond(report, name)["causality"]["effort_by"]


def codes(report) -> list[str]:
    return [d.code for d in report.diagnostics]


def diag(report, code: str):
    found = [d for d in report.diagnostics if d.code == code]
    assert found, f"expected a {code} diagnostic, got {codes(report)}"
    return found


# ------------------------------------------------------------ storage on sources

def test_flow_source_on_zero_junction_with_c_is_integral():
    r = check("""
        bgc: 1
        model: sf_c
        parameters: {k: 2.0}
        inputs: {w: {}}
        elements:
          src: {type: Sf, flow: w}
          j:   {type: "0"}
          c:   {type: C, stiffness: k}
        bonds:
          - src -> j
          - j -> c
        """)
    assert r.valid
    assert r.states == ("c.q",)
    assert r.causal.integral == ("c",) and r.causal.derivative == ()
    assert effort_by(r, "b1") == "j"      # the source imposes flow on the junction
    assert effort_by(r, "b2") == "c"      # C imposes the common effort from its state
    assert "BGC402" not in codes(r)


def test_effort_source_through_resistor_on_zero_junction_with_c_is_integral():
    # RC charging circuit: Se -> 1{R} -> 0{C}
    r = check("""
        bgc: 1
        model: rc
        parameters: {R_: 10.0, C_: 1.0e-3}
        inputs: {v: {}}
        elements:
          src: {type: Se, effort: v}
          j_r: {type: "1"}
          res: {type: R, resistance: R_}
          j_c: {type: "0"}
          cap: {type: C, capacitance: C_}
        bonds:
          - src -> j_r
          - j_r -> res
          - j_r -> j_c
          - j_c -> cap
        """)
    assert r.valid
    assert r.states == ("cap.q",)
    assert r.causal.derivative == ()
    assert effort_by(r, "b1") == "src"
    assert effort_by(r, "b4") == "cap"
    assert effort_by(r, "b3") == "j_c"    # the capacitor voltage acts on the resistor's junction
    assert effort_by(r, "b2") == "j_r"    # R in conductance causality: voltage in, current out
    assert "BGC402" not in codes(r)


def test_effort_source_directly_on_zero_junction_with_c_is_derivative():
    # the 0-junction's common effort is the source's: the C cannot also impose it
    r = check("""
        bgc: 1
        model: se_c
        parameters: {k: 2.0}
        inputs: {w: {}}
        elements:
          src: {type: Se, effort: w}
          j:   {type: "0"}
          c:   {type: C, stiffness: k}
        bonds:
          - src -> j
          - j -> c
        """)
    assert r.valid
    assert r.causal.derivative == ("c",)
    (w,) = diag(r, "BGC402")
    assert w.subject == "c" and "src" in w.message


def test_two_effort_sources_on_one_zero_junction_conflict():
    r = check("""
        bgc: 1
        model: two_se
        parameters: {k: 1.0}
        inputs: {u1: {}, u2: {}}
        elements:
          s1: {type: Se, effort: u1}
          s2: {type: Se, effort: u2}
          j:  {type: "0"}
          c:  {type: C, stiffness: k}
        bonds:
          - s1 -> j
          - s2 -> j
          - j -> c
        """)
    assert not r.valid
    errors = [d for d in r.errors if d.code == "BGC401"]
    assert errors, codes(r)
    # the conflict names both sources
    assert any("'s1'" in d.message and "'s2'" in d.message for d in errors), [d.message for d in errors]
    doc = r.to_json()
    assert doc["valid"] is False
    assert {e["code"] for e in doc["errors"]} == {"BGC401"}


# ------------------------------------------------------------ transducers

RIGID_TF = """
    bgc: 1
    model: rigid
    parameters: {J_a: 0.01, J_b: 0.2, n: 0.25}
    inputs: {tau: {}}
    elements:
      drive: {type: Se, effort: tau}
      j_a:   {type: "1"}
      J1:    {type: I, inertia: J_a}
      gear:  {type: TF, ratio: n}
      j_b:   {type: "1"}
      J2:    {type: I, inertia: J_b}
    bonds:
      - drive -> j_a
      - j_a -> J1
      - j_a -> gear.in
      - gear.out -> j_b
      - j_b -> J2
    """


def test_rigid_tf_gives_derivative_causality_warning():
    r = check(RIGID_TF)
    assert r.valid
    assert r.states == ("J1.p",)
    assert r.causal.derivative == ("J2",)
    (w,) = diag(r, "BGC402")
    assert w.subject == "J2" and "'J2'" in w.message
    assert r.to_json()["derivative_causality"][0]["element"] == "J2"


def test_rigid_tf_warning_names_the_forcing_element():
    (w,) = diag(check(RIGID_TF), "BGC402")
    assert "I 'J1'" in w.message, w.message


def test_planetary_gear_with_carrier_inertia_is_derivative():
    r = check("""
        bgc: 1
        model: planetary_carrier_inertia
        parameters: {r_s: 0.015, r_r: 0.039, J_s: 0.005, J_r: 0.02, J_c: 0.05}
        inputs: {tau_s: {}, tau_r: {}, tau_c: {}}
        elements:
          drive_s:   {type: Se, effort: tau_s}
          j_sun:     {type: "1"}
          sun:       {type: I, inertia: J_s}
          tf_s:      {type: TF, ratio: r_s / (r_s + r_r)}
          drive_r:   {type: Se, effort: tau_r}
          j_ring:    {type: "1"}
          ring:      {type: I, inertia: J_r}
          tf_r:      {type: TF, ratio: r_r / (r_s + r_r)}
          j_torque:  {type: "0"}
          j_carrier: {type: "1"}
          carrier:   {type: I, inertia: J_c}
          load:      {type: Se, effort: tau_c}
        bonds:
          - drive_s -> j_sun
          - j_sun -> sun
          - j_sun -> tf_s.in
          - tf_s.out -> j_torque
          - drive_r -> j_ring
          - j_ring -> ring
          - j_ring -> tf_r.in
          - tf_r.out -> j_torque
          - j_torque -> j_carrier
          - j_carrier -> carrier
          - j_carrier -> load
        """)
    assert r.valid
    assert r.causal.integral == ("sun", "ring")
    assert r.causal.derivative == ("carrier",)
    assert r.states == ("sun.p", "ring.p")
    (w,) = diag(r, "BGC402")
    assert w.subject == "carrier"


TRANSDUCER_ON_C = """
    bgc: 1
    model: transducer_{kind}
    parameters: {{k: 100.0, m: 0.5}}
    inputs: {{w: {{}}}}
    elements:
      src:  {{type: Se, effort: w}}
      conv: {{type: {kind}, {law}: m}}
      j:    {{type: "0"}}
      c:    {{type: C, stiffness: k}}
    bonds:
      - src -> conv.in
      - conv.out -> j
      - j -> c
    """


def test_gyrator_swaps_causality():
    # effort in at port 'in' -> the GY receives effort at 'out' as well (imposes flow on both ports),
    # so the 0-junction's effort comes from the C, which stays integral
    r = check(TRANSDUCER_ON_C.format(kind="GY", law="modulus"))
    assert r.valid
    assert effort_by(r, "b1") == "src"
    assert effort_by(r, "b2") == "j"
    assert effort_by(r, "b3") == "c"
    assert r.causal.integral == ("c",) and "BGC402" not in codes(r)


def test_transformer_passes_causality():
    # effort in at port 'in' -> the TF imposes effort at 'out' on the 0-junction,
    # so the C there is forced into derivative causality
    r = check(TRANSDUCER_ON_C.format(kind="TF", law="ratio"))
    assert r.valid
    assert effort_by(r, "b1") == "src"
    assert effort_by(r, "b2") == "conv"
    assert effort_by(r, "b3") == "j"
    assert r.causal.derivative == ("c",)
    assert diag(r, "BGC402")[0].subject == "c"


@pytest.mark.parametrize("kind,law", [("MTF", "ratio"), ("MGY", "modulus")])
def test_modulated_transducers_follow_their_unmodulated_rules(kind, law):
    base = check(TRANSDUCER_ON_C.format(kind=kind[1:], law=law))
    mod = check(TRANSDUCER_ON_C.format(kind=kind, law=law).replace(": m}", ": m * (1 + c.q**2)}"))
    assert mod.valid, [d.message for d in mod.diagnostics]
    assert [b["causality"] and b["causality"]["effort_by"] for b in mod.to_json()["bonds"]] == \
           [b["causality"] and b["causality"]["effort_by"] for b in base.to_json()["bonds"]]


# ------------------------------------------------------------ preferred derivative causality

def test_quarter_car_preferred_derivative_is_structurally_controllable():
    r = check_model(QUARTER_CAR, preferred="derivative")
    assert r.valid
    storage = ("tyre", "wheel", "spring", "body")
    assert r.causal.integral == ()
    assert set(r.causal.derivative) == set(storage)
    doc = r.to_json()
    assert doc["preference"] == "derivative"
    assert doc["integral_causality"] == []
    assert doc["structurally_controllable"] is True
    assert "BGC402" not in codes(r)          # derivative causality is what was asked for
    assert any(d.code == "BGC405" for d in r.diagnostics)


def test_quarter_car_preferred_derivative_cli(capsys):
    from bgc.cli import main
    rc = main(["check", str(QUARTER_CAR), "--preferred", "derivative", "--format", "json"])
    [doc] = json.loads(capsys.readouterr().out)
    assert rc == 0
    assert doc["structurally_controllable"] is True
    assert doc["integral_causality"] == []


def test_quarter_car_integral_is_not_shown_controllable():
    doc = check_model(QUARTER_CAR).to_json()
    assert "structurally_controllable" not in doc
    assert doc["integral_causality"] == ["tyre", "wheel", "spring", "body"]


# ------------------------------------------------------------ fixed and preferred strokes

SF_RC = """
    bgc: 1
    model: strokes
    parameters: {{k: 100.0, b: 2.0}}
    inputs: {{w: {{}}}}
    elements:
      src: {{type: Sf, flow: w}}
      j:   {{type: "0"}}
      c:   {{type: C, stiffness: k}}
      r:   {{type: R, resistance: b}}
    bonds:
      - src -> j
      - j -> c
      - {r_bond}
    """


def test_without_stroke_c_sets_the_effort():
    r = check(SF_RC.format(r_bond="j -> r"))
    assert r.valid
    assert effort_by(r, "b2") == "c" and effort_by(r, "b3") == "j"
    assert r.causal.integral == ("c",)


def test_fixed_stroke_is_honoured():
    # stroke at 'from': the junction receives effort, i.e. R imposes it; fixed strokes come
    # before storage preferences, so the C is forced into derivative causality
    r = check(SF_RC.format(r_bond="{from: j, to: r, stroke: from}"))
    assert r.valid
    b = bond(r, "b3")["causality"]
    assert b["stroke"] == "from" and b["effort_by"] == "r" and b["reason"] == "fixed"
    assert r.causal.derivative == ("c",)
    assert diag(r, "BGC402")[0].subject == "c"


def test_fixed_stroke_consistent_with_a_source_is_accepted():
    # an Sf imposes flow: the junction imposes effort, the stroke sits at the source's end
    r = check(SF_RC.format(r_bond="j -> r").replace("- src -> j", "- {from: src, to: j, stroke: from}"))
    assert r.valid
    assert effort_by(r, "b1") == "j"


def test_fixed_stroke_against_a_source_is_a_conflict():
    # stroke at 'to' would make the Sf impose effort
    r = check(SF_RC.format(r_bond="j -> r").replace("- src -> j", "- {from: src, to: j, stroke: to}"))
    assert not r.valid
    (e,) = [d for d in r.errors if d.code == "BGC401"]
    assert "b1" in e.message or e.subject == "b1"


ALGEBRAIC = """
    bgc: 1
    model: prefer
    parameters: {{R1_: 10.0, R2_: 100.0, R3_: 5.0, L_: 0.01}}
    inputs: {{v: {{}}}}
    elements:
      src: {{type: Se, effort: v}}
      j_a: {{type: "1"}}
      R1:  {{type: R, resistance: R1_}}
      j_m: {{type: "0"}}
      R2:  {{type: R, resistance: R2_}}
      j_b: {{type: "1"}}
      R3:  {{type: R, resistance: R3_}}
      L:   {{type: I, inductance: L_}}
    bonds:
      - src -> j_a
      - {r1_bond}
      - j_a -> j_m
      - j_m -> R2
      - j_m -> j_b
      - j_b -> R3
      - j_b -> L
    """


def test_free_resistors_default_to_resistance_causality_first():
    r = check(ALGEBRAIC.format(r1_bond="j_a -> R1"))
    assert r.valid
    b = bond(r, "b2")["causality"]
    assert b["effort_by"] == "R1" and b["reason"] == "arbitrary"
    assert effort_by(r, "b4") == "j_m"           # R2 then in conductance causality
    loops = r.to_json()["algebraic_loops"]
    assert [sorted(l["elements"]) for l in loops] == [["R1", "R2"]] and loops[0]["linear"] is True
    assert diag(r, "BGC403")


def test_preferred_stroke_is_honoured():
    # stroke at 'to': R1 receives effort (conductance causality) instead of the default
    r = check(ALGEBRAIC.format(r1_bond="{from: j_a, to: R1, prefer_stroke: to}"))
    assert r.valid
    b = bond(r, "b2")["causality"]
    assert b["stroke"] == "to" and b["effort_by"] == "j_a" and b["reason"] == "preferred"
    assert effort_by(r, "b3") == "j_m"           # the current of R1 now comes through the 0-junction


def test_preferred_stroke_yields_to_forced_causality():
    # a preference that contradicts the source is overridden, without an error
    r = check(ALGEBRAIC.format(r1_bond="j_a -> R1").replace("- src -> j_a", "- {from: src, to: j_a, prefer_stroke: from}"))
    assert r.valid
    b = bond(r, "b1")["causality"]
    assert b["effort_by"] == "src" and b["reason"] == "fixed"


def test_cli_exits_1_on_a_causal_conflict(tmp_path, capsys):
    from bgc.cli import main
    f = tmp_path / "two_se.yaml"
    f.write_text(textwrap.dedent("""
        bgc: 1
        model: two_se
        parameters: {k: 1.0}
        inputs: {u1: {}, u2: {}}
        elements:
          s1: {type: Se, effort: u1}
          s2: {type: Se, effort: u2}
          j:  {type: "0"}
          c:  {type: C, stiffness: k}
        bonds:
          - s1 -> j
          - s2 -> j
          - j -> c
        """), encoding="utf-8")
    rc = main(["check", str(f)])
    capsys.readouterr()
    assert rc == 1
