"""Golden equations and generated code of every model under models/.

For each model file that compiles, the plain-text equations
(`render_equations(se, "text")`, as `bgc export equations --format text` prints
them) and the generated Python module (`bgc export python`) are compared
exactly with

    tests/golden/equations/<model file stem>.txt
    tests/golden/code/<model file stem>.py

Each golden file starts with a short `#` header that records the sympy version
it was written with. With another sympy installed, the printed form of an
expression may change without its meaning changing, so the comparison falls
back to meaning: the text equations are parsed with sympy and compared by
simplification, the generated modules are imported and evaluated at random
points.

The outputs are produced in a child process with a fixed PYTHONHASHSEED, so that
a regression of the hash-seed independence (tests/unit/test_codegen.py::
test_generation_does_not_depend_on_hash_seed) shows there and not as a flipping
golden comparison.

After an intended change, refresh the golden files with

    python -m pytest tests/golden --update-golden

and review the diff before committing it.
"""
from __future__ import annotations

import difflib
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from model_subset import per_model
import sympy as sp
from sympy.parsing.sympy_parser import parse_expr, standard_transformations

from bgc.api import model_files
from bgc.codegen.cache import import_source
from bgc.naming import py_name, sym

ROOT = Path(__file__).resolve().parents[2]
MODELS = ROOT / "models"
HERE = Path(__file__).resolve().parent
GOLDEN = {"text": HERE / "equations", "code": HERE / "code"}
SUFFIX = {"text": ".txt", "code": ".py"}
WHAT = {"text": "render_equations(se, 'text')", "code": "generate_module(se).source"}
REFRESH = "python -m pytest tests/golden --update-golden"
END = "# end of header"

ALL_MODEL_FILES = model_files([MODELS], submodels=False) if MODELS.is_dir() else []
MODEL_FILES = per_model(ALL_MODEL_FILES)   # every model with --slow (tests/model_subset.py)
IDS = [f.relative_to(MODELS).as_posix() for f in MODEL_FILES]


def _rel(p: Path) -> str:
    return p.relative_to(ROOT).as_posix()


_CHILD = r"""
import json, sys
import sympy
import bgc
from bgc.codegen.cache import sha256_file
from bgc.codegen.equations_doc import render_equations
from bgc.codegen.python_module import generate_module
from bgc.errors import ModelError
from pathlib import Path
out = {"sympy": sympy.__version__, "models": {}}
for path in map(Path, sys.argv[1:]):
    try:
        se = bgc.compile_model(path)
    except ModelError as exc:
        out["models"][str(path)] = {"error": str(exc).splitlines()[0]}
        continue
    gm = generate_module(se, model_sha256=sha256_file(path), source_file=path.name)
    out["models"][str(path)] = {"text": render_equations(se, "text"), "code": gm.source}
print(json.dumps(out))
"""


@pytest.fixture(scope="module")
def outputs() -> dict:
    """{"sympy": version, "models": {path: {"text", "code"} | {"error"}}} from one child process."""
    env = dict(os.environ, PYTHONHASHSEED="0")
    proc = subprocess.run([sys.executable, "-c", _CHILD, *map(str, MODEL_FILES)], capture_output=True,
                          text=True, env=env, cwd=ROOT, timeout=300)
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


def header(model: Path, kind: str, sympy_version: str) -> str:
    return "\n".join([
        f"# golden {kind} of {_rel(model)}: {WHAT[kind]}; do not edit by hand",
        f"# sympy {sympy_version}",
        f"# refresh: {REFRESH}",
        END, ""])


def split_golden(text: str) -> tuple[dict, str]:
    """(header fields, content) of a golden file."""
    head, sep, body = text.partition(END + "\n")
    if not sep:
        raise ValueError(f"no '{END}' line")
    fields = {}
    for line in head.splitlines():
        m = re.fullmatch(r"# (sympy) (\S+)", line)
        if m:
            fields[m.group(1)] = m.group(2)
    return fields, body


def golden_path(model: Path, kind: str) -> Path:
    return GOLDEN[kind] / f"{model.stem}{SUFFIX[kind]}"


# ------------------------------------------------------------ comparison by meaning
DOTTED = re.compile(r"\b[A-Za-z][A-Za-z0-9_]*(?:\.[A-Za-z][A-Za-z0-9_]*)+")
IDENT = re.compile(r"\b[A-Za-z_][A-Za-z0-9_]*(?:\.[A-Za-z][A-Za-z0-9_]*)*")


def _expr(text: str) -> sp.Expr:
    names = set(IDENT.findall(text))
    local = {py_name(n): sym(n) for n in names}
    for fn in ("sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sqrt", "exp", "log", "Abs", "sign",
               "Piecewise", "Min", "Max", "tanh", "sinh", "cosh", "pi", "E", "Derivative", "Ddt"):
        local.pop(fn, None)
    return parse_expr(DOTTED.sub(lambda m: py_name(m.group(0)), text), local_dict=local,
                      transformations=standard_transformations)


def _text_items(text: str) -> tuple[list[str], dict]:
    """(non-equation lines, {equation key: right-hand side}) of the text format."""
    plain, eqs = [], {}
    section = ""
    for line in text.splitlines():
        if not line.startswith(" "):
            section = line
            plain.append(line)
            continue
        m = (re.fullmatch(r"  (\[.+?\] \S+) = (.+)", line) if section == "constitutive laws:" else
             re.fullmatch(r"  (\S+) := (.+)", line) if section == "sorted causal equations:" else
             re.fullmatch(r"  (d\(.+?\)/dt) = (.+)", line) if section == "state equations:" else None)
        if m:
            eqs[(section, m.group(1))] = m.group(2)
        else:
            plain.append(line)
    return plain, eqs


def text_meaning_differences(golden: str, actual: str) -> list[str]:
    """Differences of meaning between two text renderings (empty: same meaning)."""
    gp, ge = _text_items(golden)
    ap, ae = _text_items(actual)
    out = []
    if gp != ap:
        out.append("non-equation lines differ:\n" + "".join(difflib.unified_diff(
            [x + "\n" for x in gp], [x + "\n" for x in ap], "golden", "actual")))
    if set(ge) != set(ae):
        out.append(f"equations only in golden: {sorted(set(ge) - set(ae))}; only now: {sorted(set(ae) - set(ge))}")
    for key in sorted(set(ge) & set(ae)):
        if ge[key] != ae[key]:
            try:
                same = sp.simplify(_expr(ge[key]) - _expr(ae[key])) == 0
            except (SyntaxError, TypeError, sp.SympifyError) as exc:
                same = False
                out.append(f"{key[1]}: cannot parse ({exc})")
            if not same:
                out.append(f"{key[1]}: golden {ge[key]}, now {ae[key]}")
    return out


_CONSTANTS = ("MODEL", "STATES", "INPUTS", "PARAMETERS", "PARAMETER_DEFAULTS", "INPUT_DEFAULTS", "SIGNALS",
              "ENERGIES", "SOURCES", "DISSIPATORS")


def code_meaning_differences(golden_file: Path, actual_file: Path) -> list[str]:
    """Differences between two generated modules: constants, and every function at random points."""
    g = import_source(golden_file, "golden_" + golden_file.stem)
    a = import_source(actual_file, "actual_" + actual_file.stem)
    out = [f"{c}: golden {getattr(g, c, None)!r}, now {getattr(a, c, None)!r}"
           for c in _CONSTANTS if getattr(g, c, None) != getattr(a, c, None)]
    if out:
        return out
    rng = np.random.default_rng(3)
    n, k, m = len(a.STATES), len(a.INPUTS) + len(getattr(a, "DISCRETE", ())), 4
    for _ in range(3):
        t = float(rng.uniform(0, 2))
        x, u = rng.uniform(-1, 1, n).tolist(), rng.uniform(-1, 1, k).tolist()
        p = (np.array(a.PARAMETER_DEFAULTS) * rng.uniform(0.5, 1.5, len(a.PARAMETERS))).tolist()
        T, X, U = np.linspace(0, 1, m), rng.uniform(-1, 1, (n, m)), rng.uniform(-1, 1, (k, m))
        pairs = [("rhs", g.rhs(t, x, u, p), a.rhs(t, x, u, p)),
                 ("audit_powers", np.array(g.audit_powers(t, x, u, p)), np.array(a.audit_powers(t, x, u, p)))]
        if getattr(a, "HAS_JACOBIAN", True) and getattr(g, "HAS_JACOBIAN", True):
            pairs.append(("jac", g.jac(t, x, u, p), a.jac(t, x, u, p)))
        gs, as_ = g.signals(T, X, U, p), a.signals(T, X, U, p)
        pairs += [(f"signals[{s!r}]", gs[s], as_[s]) for s in a.SIGNALS]
        ge, ae = g.energies(T, X, U, p), a.energies(T, X, U, p)
        pairs += [(f"energies[{s!r}]", ge[s], ae[s]) for s in a.ENERGIES]
        for name, gv, av in pairs:
            if not np.allclose(gv, av, rtol=1e-9, atol=1e-12):
                out.append(f"{name}: golden {gv!r}, now {av!r}")
    return out


# ------------------------------------------------------------ the tests
@pytest.mark.parametrize("kind", ["text", "code"])
@pytest.mark.parametrize("model", MODEL_FILES, ids=IDS)
def test_matches_golden(model: Path, kind: str, outputs: dict, update_golden: bool, tmp_path: Path):
    res = outputs["models"][str(model)]
    golden = golden_path(model, kind)
    if "error" in res:
        if update_golden and golden.exists():
            golden.unlink()
            return
        if golden.exists():
            pytest.fail(f"{_rel(model)} has the golden file {_rel(golden)} but no longer compiles: "
                        f"{res['error']}\nIf that is intended, remove the file with:  {REFRESH}", pytrace=False)
        pytest.skip(f"{_rel(model)} does not compile: {res['error']}")
    actual = res[kind]
    if update_golden:
        content = header(model, kind, outputs["sympy"]) + actual
        golden.parent.mkdir(parents=True, exist_ok=True)
        if not golden.exists() or golden.read_text(encoding="utf-8") != content:
            golden.write_text(content, encoding="utf-8")
        return
    if not golden.exists():
        pytest.fail(f"{_rel(model)} has no golden file {_rel(golden)}.\nCreate it with:  {REFRESH}\n"
                    "then review the new file before committing it.", pytrace=False)
    try:
        fields, expected = split_golden(golden.read_text(encoding="utf-8"))
    except ValueError as exc:
        pytest.fail(f"{_rel(golden)} is not a golden file ({exc}); rewrite it with:  {REFRESH}", pytrace=False)
    recorded = fields.get("sympy")
    if recorded != outputs["sympy"]:
        # another sympy may print the same expression differently: compare what it means
        if expected == actual:
            return
        if kind == "text":
            problems = text_meaning_differences(expected, actual)
        else:
            now = tmp_path / f"actual_{model.stem}.py"
            now.write_text(actual, encoding="utf-8")
            problems = code_meaning_differences(golden, now)
        if problems:
            pytest.fail(f"{_rel(model)}: {kind} differs in meaning from {_rel(golden)} (golden written with "
                        f"sympy {recorded}, sympy {outputs['sympy']} installed):\n" + "\n".join(problems)
                        + f"\nIf the change is intended, refresh the golden files with:  {REFRESH}", pytrace=False)
        pytest.skip(f"{_rel(golden)} was written with sympy {recorded}, sympy {outputs['sympy']} is installed: "
                    f"the {kind} differs in form only (same meaning); refresh with:  {REFRESH}")
    if expected != actual:
        diff = "".join(difflib.unified_diff(expected.splitlines(keepends=True), actual.splitlines(keepends=True),
                                            fromfile=f"{_rel(golden)} (golden)",
                                            tofile=f"{_rel(model)} ({WHAT[kind]})"))
        pytest.fail(f"{kind} of {_rel(model)} differs from {_rel(golden)}:\n{diff}\n"
                    f"If the change is intended, refresh the golden files with:  {REFRESH}", pytrace=False)


def test_no_stale_golden_files(outputs: dict, update_golden: bool):
    """Every golden file belongs to a model under models/ that compiles."""
    # the quick run compiles a subset (tests/model_subset.py): models outside it count as compiling
    failing = {Path(p).stem for p, r in outputs["models"].items() if "error" in r}
    compiling = {f.stem for f in ALL_MODEL_FILES} - failing
    stale = sorted(p for kind, folder in GOLDEN.items() for p in folder.glob(f"*{SUFFIX[kind]}")
                   if p.stem not in compiling)
    if update_golden:
        for p in stale:
            p.unlink()
        return
    assert not stale, (f"golden files without a compiling model under models/: "
                       f"{', '.join(_rel(p) for p in stale)}; delete them, or run:  {REFRESH}")


# ------------------------------------------------------------ the fallback itself
def _some_model(outputs):
    for p, r in outputs["models"].items():
        if "error" not in r and golden_path(Path(p), "code").exists():
            return Path(p), r
    pytest.skip("no golden files yet")


def test_meaning_comparison_of_text(outputs):
    model, res = _some_model(outputs)
    text = res["text"]
    assert text_meaning_differences(text, text) == []
    # the same equation written differently means the same
    lines = text.splitlines()
    i = next(j for j, ln in enumerate(lines) if ln.startswith("  d("))
    lhs, rhs = lines[i].split(" = ", 1)
    lines[i] = f"{lhs} = 2*({rhs})/2"
    assert text_meaning_differences(text, "\n".join(lines) + "\n") == []
    # a changed equation is reported
    lines[i] = f"{lhs} = ({rhs}) + 1"
    assert text_meaning_differences(text, "\n".join(lines) + "\n")


def test_meaning_comparison_of_code(outputs, tmp_path):
    model, res = _some_model(outputs)
    same = tmp_path / "same.py"
    same.write_text(res["code"], encoding="utf-8")
    assert code_meaning_differences(golden_path(model, "code"), same) == []
    src = res["code"]
    m = re.search(r"^    return numpy\.array\(\[(.+?)\]\)$", src, re.M)
    wrong = tmp_path / "wrong.py"
    wrong.write_text(src[:m.start(1)] + "1.0 + " + src[m.start(1):], encoding="utf-8")
    assert any(d.startswith("rhs") for d in code_meaning_differences(golden_path(model, "code"), wrong))
