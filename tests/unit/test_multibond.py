"""Multibonds (bgc/passes/multibond.py): vector bonds, junctions and elements are
expanded into scalar ones before the schema pass; the equations they give are
checked against hand-written scalar graphs and against matrix formulas."""
from __future__ import annotations

import textwrap

import numpy as np
import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from bgc.api import check_model, compile_model
from bgc.passes.multibond import default_components, expand_multibonds
from bgc.source import load_source


def _f(se) -> dict:
    """{state: rate} with every name's dots turned into underscores (scalar hand models
    cannot use dotted names), as sympy expressions."""
    states = [str(s) for s in se.equations.states]
    syms = se.f[0].free_symbols if se.f else set()
    for e in se.f:
        syms |= e.free_symbols
    ren = {s: sp.Symbol(str(s).replace(".", "_")) for s in syms}
    return {s.replace(".", "_"): sp.expand(e.xreplace(ren)) for s, e in zip(states, se.f)}


def _compile(tmp_path, name, text):
    p = tmp_path / f"{name}.yaml"
    p.write_text(textwrap.dedent(text), encoding="utf-8")
    return compile_model(p)


def _check(tmp_path, text, name="m"):
    p = tmp_path / f"{name}.yaml"
    p.write_text(textwrap.dedent(text), encoding="utf-8")
    return check_model(p)


# ---------------------------------------------------------------- dim-n = hand scalar

values = st.integers(min_value=1, max_value=9)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(n=st.integers(min_value=2, max_value=4), data=st.data())
def test_vector_graph_expands_to_the_hand_written_scalar_graph(tmp_path, n, data):
    """A dim-n source–mass–spring–damper chain with per-component or shared laws, one
    component also tied to a scalar element, has exactly the equations of the same
    graph written out component by component (names compared with '.' → '_')."""
    comps = default_components(n)

    def law():  # one shared value, or one per component
        if data.draw(st.booleans()):
            return data.draw(values), None
        per = data.draw(st.lists(values, min_size=n, max_size=n))
        return per, per

    m, m_per = law()
    k, k_per = law()
    r, r_per = law()
    F = data.draw(st.lists(st.integers(-5, 5), min_size=n, max_size=n))
    tie = data.draw(st.sampled_from(comps))
    vec = f"""\
    bgc: 1
    model: vec
    elements:
      F: {{type: Se, dim: {n}, effort: {F}}}
      v: {{type: "1", dim: {n}}}
      M: {{type: I, dim: {n}, mass: {m}}}
      w: {{type: "0", dim: {n}}}
      K: {{type: C, dim: {n}, stiffness: {k}}}
      D: {{type: R, dim: {n}, resistance: {r}}}
      S: {{type: C, stiffness: 3}}
    bonds:
      - F -> v
      - v -> M
      - v -> w
      - w -> K
      - w -> D
      - v.{tie} -> S
    """
    lines = ["bgc: 1", "model: hand", "elements:"]
    bonds = []
    for i, c in enumerate(comps):
        pick = lambda x, per: per[i] if per else x  # noqa: E731
        lines += [f"  F_{c}: {{type: Se, effort: {F[i]}}}", f"  v_{c}: {{type: \"1\"}}",
                  f"  M_{c}: {{type: I, mass: {pick(m, m_per)}}}", f"  w_{c}: {{type: \"0\"}}",
                  f"  K_{c}: {{type: C, stiffness: {pick(k, k_per)}}}",
                  f"  D_{c}: {{type: R, resistance: {pick(r, r_per)}}}"]
        bonds += [f"  - F_{c} -> v_{c}", f"  - v_{c} -> M_{c}", f"  - v_{c} -> w_{c}", f"  - w_{c} -> K_{c}",
                  f"  - w_{c} -> D_{c}"]
    lines += ["  S: {type: C, stiffness: 3}", "bonds:"] + bonds + [f"  - v_{tie} -> S"]
    hand = "\n".join(lines) + "\n"
    got = _f(_compile(tmp_path, "vec", vec))
    want = _f(_compile(tmp_path, "hand", hand))
    assert got == want


# ---------------------------------------------------------------- matrix laws against formulas

def _rates(se, x: dict, params: dict | None = None) -> dict:
    states = [str(s) for s in se.equations.states]
    subs = {s: x[str(s)] for s in se.equations.states}
    subs |= {s: (params or {})[str(s)] for s in se.equations.parameters if str(s) in (params or {})}
    return {name: float(e.subs(subs)) for name, e in zip(states, se.f)}


matrices = st.lists(st.lists(st.integers(-3, 3), min_size=3, max_size=3), min_size=3, max_size=3).filter(
    lambda M: all(any(r) for r in M) and all(any(M[i][j] for i in range(3)) for j in range(3)))


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(M=matrices, x=st.lists(st.floats(-2, 2), min_size=6, max_size=6))
def test_matrix_transformer_is_f_out_M_f_in(tmp_path, M, x):
    """Mass (1-junction v) → TF with matrix M → spring (0-junction w):
    dq/dt = M v, dp/dt = F − Mᵀ K q, with v = p/m (hand formula)."""
    se = _compile(tmp_path, "tfm", f"""\
    bgc: 1
    model: tfm
    elements:
      F: {{type: Se, dim: 3, effort: [1, -2, 0.5]}}
      v: {{type: "1", dim: 3}}
      P: {{type: I, dim: 3, mass: [2, 3, 5]}}
      T: {{type: TF, dim: 3, ratio: {M}}}
      w: {{type: "0", dim: 3}}
      K: {{type: C, dim: 3, stiffness: [7, 11, 13]}}
    bonds:
      - F -> v
      - v -> P
      - v -> T.in
      - T.out -> w
      - w -> K
    """)
    p, q = np.array(x[:3]), np.array(x[3:])
    Mn, m, k, F = np.array(M, float), np.array([2, 3, 5.]), np.array([7, 11, 13.]), np.array([1, -2, .5])
    state = {f"P.{c}.p": p[i] for i, c in enumerate("xyz")} | {f"K.{c}.q": q[i] for i, c in enumerate("xyz")}
    got = _rates(se, state)
    dp, dq = F - Mn.T @ (k * q), Mn @ (p / m)
    for i, c in enumerate("xyz"):
        assert got[f"P.{c}.p"] == pytest.approx(dp[i], abs=1e-12)
        assert got[f"K.{c}.q"] == pytest.approx(dq[i], abs=1e-12)


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(G=matrices, x=st.lists(st.floats(-2, 2), min_size=6, max_size=6))
def test_matrix_gyrator_is_e_in_G_f_out(tmp_path, G, x):
    """Two masses joined by a GY with matrix G: dp1/dt = −G v2, dp2/dt = Gᵀ v1."""
    se = _compile(tmp_path, "gym", f"""\
    bgc: 1
    model: gym
    elements:
      v1: {{type: "1", dim: 3}}
      P1: {{type: I, dim: 3, mass: [2, 3, 5]}}
      G: {{type: GY, dim: 3, modulus: {G}}}
      v2: {{type: "1", dim: 3}}
      P2: {{type: I, dim: 3, mass: 4}}
    bonds:
      - v1 -> P1
      - v1 -> G.in
      - G.out -> v2
      - v2 -> P2
    """)
    p1, p2 = np.array(x[:3]), np.array(x[3:])
    Gn = np.array(G, float)
    state = {f"P1.{c}.p": p1[i] for i, c in enumerate("xyz")} | {f"P2.{c}.p": p2[i] for i, c in enumerate("xyz")}
    got = _rates(se, state)
    d1, d2 = -Gn @ (p2 / 4), Gn.T @ (p1 / np.array([2, 3, 5.]))
    for i, c in enumerate("xyz"):
        assert got[f"P1.{c}.p"] == pytest.approx(d1[i], abs=1e-12)
        assert got[f"P2.{c}.p"] == pytest.approx(d2[i], abs=1e-12)


def test_full_inertia_and_stiffness_matrices_become_fields(tmp_path):
    """An inertia tensor with products of inertia becomes an IF, a stiffness matrix a CF:
    dq/dt = J⁻¹ h, dh/dt = −K q; their variables keep the component names (H.x.p)."""
    se = _compile(tmp_path, "fields", """\
    bgc: 1
    model: fields
    parameters: {Jxy: 0.5}
    elements:
      w: {type: "1", dim: 2, components: [u, v]}
      H: {type: I, dim: 2, components: [u, v], inertia: [[2, Jxy], [Jxy, 3]]}
      K: {type: C, components: [u, v], stiffness: [[10, -1], [-1, 20]]}
    bonds:
      - w -> H
      - w -> K
    """)
    names = [str(s) for s in se.equations.states]
    assert set(names) == {"H.u.p", "H.v.p", "K.u.q", "K.v.q"}
    Jm, Km = np.array([[2, .5], [.5, 3]]), np.array([[10, -1], [-1, 20.]])
    h, q = np.array([0.3, -0.7]), np.array([0.01, 0.02])
    got = _rates(se, {"H.u.p": h[0], "H.v.p": h[1], "K.u.q": q[0], "K.v.q": q[1]}, {"Jxy": 0.5})
    dh, dq = -Km @ q, np.linalg.solve(Jm, h)
    assert [got["H.u.p"], got["H.v.p"]] == pytest.approx(list(dh), abs=1e-12)
    assert [got["K.u.q"], got["K.v.q"]] == pytest.approx(list(dq), abs=1e-12)


def test_modulated_matrix_entries_may_read_model_variables(tmp_path):
    """An MTF's matrix entries are expressions of states (a rotation by an integrated angle)."""
    se = _compile(tmp_path, "rot", """\
    bgc: 1
    model: rot
    elements:
      F: {type: Se, dim: 2, effort: [0, -10]}
      v: {type: "1", dim: 2}
      P: {type: I, dim: 2, mass: 1}
      R: {type: MTF, dim: 2, ratio: [["cos(ang)", "-sin(ang)"], ["sin(ang)", "cos(ang)"]]}
      vi: {type: "1", dim: 2}
      D: {type: R, dim: 2, resistance: 2}
    bonds:
      - v -> P
      - v -> R.in
      - R.out -> vi
      - F -> vi
      - vi -> D
    signals:
      ang: {type: integrator, input: "1"}
    """)
    a, p = 0.4, np.array([1.0, -0.5])
    Rm = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    got = _rates(se, {"P.x.p": p[0], "P.y.p": p[1], "ang.x": a})
    dp = Rm.T @ (np.array([0, -10.]) - 2 * (Rm @ p))
    assert [got["P.x.p"], got["P.y.p"]] == pytest.approx(list(dp), abs=1e-12)


def test_cross_product_matrix_of_a_momentum_couples_translation_and_rotation(tmp_path):
    """The translational Euler junction structure as one MGY between the velocity v and the
    angular velocity ω with the modulus matrix −[p×] (p the linear momentum):
    dp/dt = −ω × p, and the moment on ω is p × v = 0 (p = m v)."""
    se = _compile(tmp_path, "ejs", """\
    bgc: 1
    model: ejs
    elements:
      v: {type: "1", dim: 3}
      P: {type: I, dim: 3, mass: 3}
      w: {type: "1", dim: 3}
      H: {type: I, dim: 3, inertia: [1, 2, 4]}
      E:
        type: MGY
        dim: 3
        modulus: [[0, "P.z.p", "-P.y.p"], ["-P.z.p", 0, "P.x.p"], ["P.y.p", "-P.x.p", 0]]
    bonds:
      - v -> P
      - w -> H
      - v -> E.in
      - E.out -> w
    """)
    rng = np.random.default_rng(3)
    p, h = rng.normal(size=3), rng.normal(size=3)
    got = _rates(se, {f"P.{c}.p": p[i] for i, c in enumerate("xyz")} | {f"H.{c}.p": h[i] for i, c in enumerate("xyz")})
    dp = -np.cross(h / np.array([1, 2, 4.]), p)
    assert [got[f"P.{c}.p"] for c in "xyz"] == pytest.approx(list(dp), abs=1e-12)
    assert [got[f"H.{c}.p"] for c in "xyz"] == pytest.approx([0, 0, 0], abs=1e-12)


# ---------------------------------------------------------------- hierarchy

def test_vector_ports_of_submodels(tmp_path):
    """A dim-3 submodel port takes a dim-3 bond of the parent, or one component of it."""
    (tmp_path / "spring3.yaml").write_text(textwrap.dedent("""\
    bgc: 1
    model: spring3
    ports:
      end: j
    elements:
      j: {type: "0", dim: 3}
      K: {type: C, dim: 3, stiffness: [1, 2, 3]}
    bonds:
      - j -> K
    """), encoding="utf-8")
    report = _check(tmp_path, """\
    bgc: 1
    model: top
    instances:
      s1: {model: spring3.yaml}
      s2: {model: spring3.yaml}
    elements:
      v: {type: "1", dim: 3}
      P: {type: I, dim: 3, mass: 1}
      ju: {type: "1"}
      Q: {type: I, mass: 1}
      zx: {type: Se, effort: 0}
      zy: {type: Se, effort: 0}
    bonds:
      - v -> P
      - v -> s1.end
      - ju -> Q
      - ju -> s2.end.z
      - zx -> s2.end.x
      - zy -> s2.end.y
    """)
    assert report.valid, [str(d) for d in report.errors]
    # s2's x and y springs are held by effort sources (derivative causality): no states
    assert set(report.states) == {"P.x.p", "P.y.p", "P.z.p", "s1.K.x.q", "s1.K.y.q", "s1.K.z.q", "Q.p",
                                  "s2.K.z.q"}


def test_a_parent_port_may_forward_a_vector_port_or_one_component(tmp_path):
    """A word-level model's own ports may stand for an instance's vector port (`s1.end`)
    or one component of it (`s1.end.z`); the grandparent connects them."""
    (tmp_path / "spring3.yaml").write_text(textwrap.dedent("""\
    bgc: 1
    model: spring3
    ports:
      end: j
    elements:
      j: {type: "0", dim: 3}
      K: {type: C, dim: 3, stiffness: [1, 2, 3]}
    bonds:
      - j -> K
    """), encoding="utf-8")
    (tmp_path / "pair.yaml").write_text(textwrap.dedent("""\
    bgc: 1
    model: pair
    ports:
      whole: s1.end
      vertical: s2.end.z
      side: s2.end.x
      fore: s2.end.y
    instances:
      s1: {model: spring3.yaml}
      s2: {model: spring3.yaml}
    """), encoding="utf-8")
    report = _check(tmp_path, """\
    bgc: 1
    model: top
    instances:
      pr: {model: pair.yaml}
    elements:
      v: {type: "1", dim: 3}
      P: {type: I, dim: 3, mass: 1}
    bonds:
      - v -> P
      - v -> pr.whole
      - v.z -> pr.vertical
      - v.x -> pr.side
      - v.y -> pr.fore
    """)
    assert report.valid, [str(d) for d in report.errors]
    assert "pr.s2.K.z.q" in report.states and "pr.s1.K.x.q" in report.states


def test_library_submodels_check_on_their_own():
    from pathlib import Path
    root = Path(__file__).resolve().parents[2]
    for name in ("rigid_body_6dof", "suspension_corner"):
        report = check_model(root / "models" / "lib" / f"{name}.yaml")
        assert report.valid, [str(d) for d in report.errors]


# ---------------------------------------------------------------- errors and unchanged models

def test_dimension_mismatch_names_both_dimensions_and_the_place(tmp_path):
    report = _check(tmp_path, """\
    bgc: 1
    model: bad
    elements:
      v: {type: "1", dim: 3}
      P: {type: I, dim: 3, mass: 1}
      S: {type: C, stiffness: 1}
      T: {type: TF, dim: 2, ratio: 2}
    bonds:
      - v -> P
      - v -> S
      - v -> T.in
      - v.q -> T.out.x
    """)
    errs = report.errors
    assert [(d.code, d.span.line) for d in errs] == [("BGC212", 10), ("BGC212", 11), ("BGC204", 12)]
    assert "'v' has dimension 3 but 'S' has dimension 1" in errs[0].message
    assert "'T.in' has dimension 2" in errs[1].message
    assert errs[0].span.column == 5
    assert "components are x, y, z" in errs[2].message


def test_mismatch_at_an_instance_port_names_the_port_as_written(tmp_path):
    from pathlib import Path
    lib = Path(__file__).resolve().parents[2] / "models" / "lib" / "suspension_corner.yaml"
    report = _check(tmp_path, f"""\
    bgc: 1
    model: top
    instances:
      susp: {{model: {lib}}}
    elements:
      s: {{type: Sf, flow: 0}}
      g: {{type: Sf, dim: 3, flow: 0}}
    bonds:
      - s -> susp.body
      - susp.wheel -> g
    """)
    (err,) = report.errors
    assert err.code == "BGC212" and (err.span.line, err.span.column) == (9, 5)
    assert "'s' has dimension 1 but 'susp.body' has dimension 3" in err.message
    assert err.suggestion.startswith("connect one component (e.g. 'susp.body.x')")


def test_law_of_the_wrong_shape(tmp_path):
    report = _check(tmp_path, """\
    bgc: 1
    model: bad
    elements:
      v: {type: "1", dim: 3}
      P: {type: I, dim: 3, mass: [1, 2]}
      T: {type: TF, dim: 3, ratio: [[1, 2, 0], [0, 0, 0], [0, 0, 1]]}
      w: {type: "0", dim: 3}
      K: {type: C, dim: 3, stiffness: 1}
    bonds:
      - v -> P
      - v -> T.in
      - T.out -> w
      - w -> K
    """)
    codes = [(d.code, d.span.line) for d in report.errors]
    assert codes == [("BGC212", 5), ("BGC213", 6)]


def test_models_without_vectors_are_returned_unchanged():
    from pathlib import Path
    root = Path(__file__).resolve().parents[2]
    doc, _ = load_source(root / "models" / "quarter_car.yaml")
    same, diags = expand_multibonds(doc)
    assert same is doc and diags == []


def test_the_worked_example_of_the_language_page_checks(tmp_path):
    """The Multibonds example of docs/language.md is a valid model with the states it promises."""
    from pathlib import Path
    text = (Path(__file__).resolve().parents[2] / "docs" / "language.md").read_text(encoding="utf-8")
    section = text[text.index("## Multibonds"):]
    block = section[section.index("```yaml\n") + 8:]
    block = block[:block.index("```")]
    report = _check(tmp_path, block, "mass3d")
    assert report.valid, [str(d) for d in report.errors]
    assert report.states == ("P.x.p", "P.y.p", "P.z.p", "K.x.q", "K.y.q", "K.z.q")
