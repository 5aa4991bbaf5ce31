"""bgc.naming: canonical symbols, Python identifiers and LaTeX forms of model names."""
from __future__ import annotations

import keyword

import pytest
import sympy as sp

from bgc.naming import IDENT, RESERVED, TIME, latex_name, py_name, sym, valid_name


@pytest.mark.parametrize("name, tex", [
    # the forms promised by the docstrings
    ("ms", "m_{s}"),
    ("kt", "k_{t}"),
    ("J", "J"),
    ("alpha_sky", r"\alpha_{\mathrm{sky}}"),
    ("body.p", r"p_{\mathrm{body}}"),
    ("gear.in.f", r"f_{\mathrm{gear},\mathrm{in}}"),
    # short names: first letter, the rest as a subscript
    ("ks", "k_{s}"),
    ("cs", "c_{s}"),
    ("Ra", "R_{a}"),
    ("k2", "k_{2}"),
    # Greek words become Greek letters, also in front of a subscript
    ("omega", r"\omega"),
    ("Omega", r"\Omega"),
    ("tau_load", r"\tau_{\mathrm{load}}"),
    ("theta_0", r"\theta_{0}"),
    # long subscripts are set upright
    ("J_rotor", r"J_{\mathrm{rotor}}"),
    ("v_road", r"v_{\mathrm{road}}"),
    ("r_s", "r_{s}"),
    # bond and element variables: variable, owner as subscript (upright when a word), underscores escaped
    ("b10.f", "f_{b10}"),
    ("j_t.e", r"e_{\mathrm{j\_t}}"),
    ("l_a.p", r"p_{\mathrm{l\_a}}"),
])
def test_latex_name(name, tex):
    assert latex_name(name) == tex


@pytest.mark.parametrize("name", ["ms", "alpha_sky", "body.p", "gear.in.f", "J_rotor", "tau_load", "j_t.e",
                                  "R1_val", "theta_0", "a_b_c", "x1.q"])
def test_latex_name_braces_balance(name):
    tex = latex_name(name)
    depth = 0
    for i, c in enumerate(tex):
        if c == "{" and (i == 0 or tex[i - 1] != "\\"):
            depth += 1
        elif c == "}" and (i == 0 or tex[i - 1] != "\\"):
            depth -= 1
        assert depth >= 0, tex
    assert depth == 0, tex


def test_latex_name_renders_in_sympy():
    """The names plug into sympy.latex(symbol_names=...) as bgc's equation export uses them."""
    ms, body_p = sym("ms"), sym("body.p")
    out = sp.latex(body_p / ms, symbol_names={ms: latex_name("ms"), body_p: latex_name("body.p")})
    assert out == r"\frac{p_{\mathrm{body}}}{m_{s}}"


@pytest.mark.parametrize("word", ["bore", "mass"])
def test_short_words_are_not_split(word):
    assert latex_name(word) != f"{word[0]}_{{{word[1:]}}}"


def test_py_name_maps_dots_and_is_an_identifier():
    for name in ("body.p", "gear.in.f", "b10.e", "ms", "alpha_sky"):
        ident = py_name(name)
        assert ident.isidentifier() and not keyword.iskeyword(ident), ident
    assert py_name("body.p") == "body__p"
    assert py_name("gear.in.f") == "gear__in__f"


def test_py_name_is_injective_on_valid_names():
    """Valid names have no '__', so dotted names cannot collide with plain ones."""
    names = ["body.p", "body_p", "body", "b.o.dy", "gear.in.f", "gear_in.f", "gear.in_f"]
    assert all(valid_name(n) for n in names if "." not in n)
    assert len({py_name(n) for n in names}) == len(names)
    assert not valid_name("body__p")


@pytest.mark.parametrize("name, ok", [("ms", True), ("alpha_sky", True), ("k2", True), ("2k", False),
                                      ("_k", False), ("a__b", False), ("a-b", False), ("", False)])
def test_valid_name(name, ok):
    assert valid_name(name) is ok
    if ok:
        assert IDENT.match(name)


def test_sym_is_real_cached_and_t_is_time():
    assert sym("ms") is sym("ms")
    assert sym("ms").is_real
    assert sym("t") is TIME
    assert "t" in RESERVED


def test_latex_of_instance_names():
    from bgc.naming import latex_name
    assert latex_name("front.wheel.p") == r"p_{\mathrm{front},\mathrm{wheel}}"       # a variable of an element inside
    assert latex_name("front.J_w") == "{J_{w}}^{(\\mathrm{front})}"  # an instance's parameter
    assert latex_name("car.front.slip") == "{\\mathrm{slip}}^{(\\mathrm{car.front})}"
