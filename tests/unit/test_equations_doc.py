"""Equations for people: bgc.codegen.equations_doc.render_equations in LaTeX, Markdown and text."""
from __future__ import annotations

import re
import shutil
import subprocess
from functools import lru_cache
from pathlib import Path

import pytest
from model_subset import per_model
import sympy as sp
from sympy.parsing.sympy_parser import parse_expr, standard_transformations

import bgc
from bgc.api import model_files
from bgc.codegen.equations_doc import render_equations, tex_text
from bgc.errors import ModelError
from bgc.naming import latex_name, py_name, sym

ROOT = Path(__file__).resolve().parents[2]
MODELS = ROOT / "models"
ALL_MODEL_FILES = model_files([MODELS], submodels=False) if MODELS.is_dir() else []
MODEL_FILES = per_model(ALL_MODEL_FILES)   # every model with --slow (tests/model_subset.py)
IDS = [f.relative_to(MODELS).as_posix() for f in MODEL_FILES]
# Models whose LaTeX is too wide for TeX ("Dimension too large"): the solution of their
# derivative-causality elimination is printed unsimplified (~37 000 characters a line).
# Known, not hidden: strict xfails, so a fix shows; readable LaTeX (intermediate symbols,
# line breaks) is the open work that removes them.
# The 6-DOF wheel's composite-slip tyre law, written out in the states (level and steer
# rotations of the hub momenta inside the magic formula), is one line wider than TeX's
# largest dimension.
TOO_WIDE_FOR_TEX = {"driveline/psd_rig.yaml", "vehicle/four_wheel_vehicle.yaml", "vehicle/wheel_6dof_on_road.yaml"}
# Models whose printed laws of the gas-convection field (models/lib/gas_convection.yaml,
# its signals written out in every flow) make one line longer than TeX's input buffer
# (200 000 characters): the same open work.
TOO_LONG_FOR_TEX = {"fuelcell/sofc_cell.yaml", "fuelcell/sofc_system.yaml", "thermofluid/gas_mixing_rig.yaml"}
QUARTER_CAR = MODELS / "quarter_car.yaml"
PDFLATEX = shutil.which("pdflatex")
needs_pdflatex = pytest.mark.skipif(PDFLATEX is None, reason="pdflatex is not installed")


@lru_cache(maxsize=None)
def _compiled(path: Path):
    try:
        return bgc.compile_model(path)
    except ModelError as exc:
        return exc


def _se(path: Path):
    se = _compiled(path)
    if isinstance(se, ModelError):
        pytest.skip(f"{path.name} does not compile: {str(se).splitlines()[0]}")
    return se


def _pdflatex(tex: str, folder: Path, name: str = "doc") -> None:
    src = folder / f"{name}.tex"
    src.write_text(tex, encoding="utf-8")
    proc = subprocess.run([PDFLATEX, "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape",
                           f"{name}.tex"], cwd=folder, capture_output=True, text=True, errors="replace",
                          timeout=120)
    log = (folder / f"{name}.log")
    text = log.read_text(encoding="utf-8", errors="replace") if log.exists() else proc.stdout
    errors = [line for line in text.splitlines() if line.startswith("!")]
    assert proc.returncode == 0 and (folder / f"{name}.pdf").exists(), (
        f"pdflatex failed on {name}.tex: {errors or text[-2000:]}")
    assert not errors, errors


# ------------------------------------------------------------ every model, every format
@pytest.mark.parametrize("path", MODEL_FILES, ids=IDS)
def test_text(path):
    se = _se(path)
    eqs = se.equations
    out = render_equations(se, "text")
    lines = out.splitlines()
    assert lines[0] == f"model {eqs.causal.graph.name}"
    for head in ("states:", "constitutive laws:", "sorted causal equations:", "state equations:"):
        assert head in lines, head
    states = [s.name for s in eqs.states]
    listed = lines[lines.index("states:") + 1:lines.index("constitutive laws:")]
    assert [ln.split("  (")[0] for ln in listed] == [f"  x{i + 1} = {n}" for i, n in enumerate(states)]
    tail = lines[lines.index("state equations:") + 1:]
    assert [re.match(r"  d\((.+?)\)/dt = ", ln).group(1) for ln in tail] == states
    start = lines.index("sorted causal equations:") + 1
    end = next(i for i in range(start, len(lines)) if not lines[i].startswith("  "))
    assert len(lines[start:end]) == len(eqs.assignments)
    for p in eqs.causal.graph.parameters:
        assert any(ln.startswith(f"  {p.name} = ") for ln in lines), p.name


@pytest.mark.parametrize("path", MODEL_FILES, ids=IDS)
def test_markdown(path):
    se = _se(path)
    eqs = se.equations
    out = render_equations(se, "markdown")
    assert out.startswith(f"# Model `{eqs.causal.graph.name}`\n")
    for head in ("## States", "## Constitutive laws", "## Sorted causal equations", "## State equations"):
        assert f"\n{head}\n" in out, head
    for i, s in enumerate(eqs.states):
        assert f"\n{i + 1}. `{s.name}` — " in out
        assert r"\dot{" + latex_name(s.name) + "}" in out
    assert out.count("$$") % 2 == 0


@pytest.mark.parametrize("path", MODEL_FILES, ids=IDS)
def test_latex_document_and_fragment(path):
    se = _se(path)
    doc = render_equations(se, "latex")
    frag = render_equations(se, "latex", fragment=True)
    assert doc.startswith(r"\documentclass") and doc.rstrip().endswith(r"\end{document}")
    assert r"\documentclass" not in frag and r"\begin{document}" not in frag and r"\end{document}" not in frag
    # the fragment is the document's body
    body = doc[doc.index(r"\begin{document}") + len(r"\begin{document}") + 1:doc.rindex(r"\end{document}")]
    assert frag in body
    assert doc.count(r"\begin{align*}") == doc.count(r"\end{align*}")
    for s in se.equations.states:
        assert r"\dot{" + latex_name(s.name) + "}" in doc
    # symbols are typeset through latex_name, never as Python identifiers
    assert "__" not in doc


@needs_pdflatex
@pytest.mark.parametrize("path", [pytest.param(f, marks=pytest.mark.xfail(
    strict=True, reason="too wide or too long for TeX: expressions printed unsimplified"))
    if i in TOO_WIDE_FOR_TEX | TOO_LONG_FOR_TEX else f for f, i in zip(MODEL_FILES, IDS)], ids=IDS)
def test_latex_document_compiles(path, tmp_path):
    _pdflatex(render_equations(_se(path), "latex"), tmp_path, path.stem)


@needs_pdflatex
def test_latex_fragments_compile_inside_a_host_document(tmp_path):
    """Fragments need only amsmath from the host document."""
    frags = [render_equations(_compiled(p), "latex", fragment=True) for p, i in zip(MODEL_FILES, IDS)
             if not isinstance(_compiled(p), ModelError) and i not in TOO_WIDE_FOR_TEX]
    # the V8 engine's fragment (~1 MB) alone exceeds TeX's main memory in a host document;
    # its standalone document compiles (test_latex_document_compiles)
    frags = [f for f in frags if len(f) < 500_000]
    assert frags
    # several fragments per host document, as a paper would hold them; chunks of at most
    # 200 kB of LaTeX, since one document with every model exceeds TeX's main memory
    chunks, size = [[]], 0
    for f in frags:
        if chunks[-1] and size + len(f) > 200_000:
            chunks.append([])
            size = 0
        chunks[-1].append(f)
        size += len(f)
    for k, chunk in enumerate(chunks):
        tex = "\n".join([r"\documentclass{article}", r"\usepackage{amsmath}", r"\begin{document}",
                         *chunk, r"\end{document}", ""])
        _pdflatex(tex, tmp_path, f"host{k}")


# ------------------------------------------------------------ readable symbols
def test_quarter_car_symbols_are_readable():
    doc = render_equations(_se(QUARTER_CAR), "latex")
    assert "m_{s}" in doc and "k_{t}" in doc and "c_{s}" in doc
    assert r"\dot{p_{body}}" in doc and r"\dot{q_{tyre}}" in doc
    assert "p_{body}" in doc and "f_{b2}" in doc
    for raw in (r"\mathrm{ms}", r"\mathrm{kt}", "body.p", "body__p"):
        assert raw not in doc, raw


SKYHOOK = """\
bgc: 1
model: skyhook
parameters:
  m_b: {value: 300, unit: kg}
  alpha_sky: {value: 1500, unit: N*s/m, description: sky-hook damping}
inputs:
  F: {unit: N}
elements:
  push: {type: Se, effort: F}
  j_b: {type: "1"}
  body: {type: I, mass: m_b}
  sky: {type: R, resistance: alpha_sky}
bonds:
  - push -> j_b
  - j_b -> body
  - j_b -> sky
"""


def test_greek_parameter_and_dotted_state_are_typeset(tmp_path):
    path = tmp_path / "skyhook.yaml"
    path.write_text(SKYHOOK, encoding="utf-8")
    se = bgc.compile_model(path)
    doc = render_equations(se, "latex")
    assert r"\alpha_{sky}" in doc
    assert r"\dot{p_{body}}" in doc
    assert "m_{b}" in doc
    assert "alpha_sky" not in doc.replace(r"\alpha_{sky}", "")
    md = render_equations(se, "markdown")
    assert r"\alpha_{sky}" in md and "`alpha_sky`" in md      # the table keeps the model name
    if PDFLATEX:
        _pdflatex(doc, tmp_path, "skyhook")


def test_latex_name_examples_from_the_brief():
    assert latex_name("ms") == "m_{s}"
    assert latex_name("alpha_sky") == r"\alpha_{sky}"
    assert latex_name("body.p") == "p_{body}"


def test_tex_text_keeps_non_ascii_text():
    assert "?" not in tex_text("van Basshuysen & Schäfer, 20 °C, τ_c")


def test_tex_text_escapes_specials():
    assert tex_text("50% & $5 #1 a_b {x} ~ ^") == r"50\% \& \$5 \#1 a\_b \{x\} \textasciitilde{} \textasciicircum{}"
    assert tex_text("§2.2.4") == r"\S{}2.2.4"


# ------------------------------------------------------------ meaning of the state equations
DOTTED = re.compile(r"\b[A-Za-z][A-Za-z0-9_]*(?:\.[A-Za-z][A-Za-z0-9_]*)+")


def _parse(text: str, names) -> sp.Expr:
    """A bgc text-format expression → sympy, with dotted names and bgc's real symbols."""
    local = {py_name(n): sym(n) for n in names}
    return parse_expr(DOTTED.sub(lambda m: py_name(m.group(0)), text), local_dict=local,
                      transformations=standard_transformations)


def test_quarter_car_state_equations_mean_newtons_laws():
    """ẋ of the quarter car, derived by hand and compared by meaning with bgc's text output.

    States: tyre deflection q_t (compression positive), wheel momentum p_u,
    suspension deflection q_s (compression positive), body momentum p_s; road
    velocity v_road under the tyre. Wheel velocity v_u = p_u/mu, body velocity
    v_s = p_s/ms; tyre force kt·q_t pushes the wheel up, the suspension force
    F_s = ks·q_s + cs·(v_u - v_s) pushes the body up and the wheel down.
    """
    se = _se(QUARTER_CAR)
    names = [s.name for s in se.equations.states] + [s.name for s in se.equations.inputs] \
        + [s.name for s in se.equations.parameters]
    expected = {
        "tyre.q": "v_road - wheel.p/mu",
        "wheel.p": "kt*tyre.q - (ks*spring.q + cs*(wheel.p/mu - body.p/ms))",
        "spring.q": "wheel.p/mu - body.p/ms",
        "body.p": "ks*spring.q + cs*(wheel.p/mu - body.p/ms)",
    }
    out = render_equations(se, "text")
    lines = out.splitlines()
    got = {}
    for line in lines[lines.index("state equations:") + 1:]:
        m = re.fullmatch(r"  d\((.+?)\)/dt = (.+)", line)
        assert m, line
        got[m.group(1)] = _parse(m.group(2), names)
    assert list(got) == list(expected)
    for state, text in expected.items():
        diff = sp.simplify(_parse(text, names) - got[state])
        assert diff == 0, f"d({state})/dt: bgc says {got[state]}, by hand {text}; difference {diff}"
    # and the same equations as the StateEquations object holds
    for s, f in zip(se.equations.states, se.f):
        assert sp.simplify(f - got[s.name]) == 0


def test_meaning_check_catches_a_wrong_sign():
    names = ["wheel.p", "mu", "v_road"]
    assert sp.simplify(_parse("v_road - wheel.p/mu", names) - _parse("v_road + wheel.p/mu", names)) != 0
