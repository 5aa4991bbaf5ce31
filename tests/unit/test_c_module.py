"""The generated C (bgc.codegen.c_module): strict compilation and agreement with the
Python module.

Every model under models/ that compiles is exported to C, built into a shared library
with `gcc -std=c99 -Wall -Wextra -Werror -O2` (and checked by clang with the same flags
when clang is installed), and its functions are compared with the generated Python
module's at random points: rhs, the CSC Jacobian, signals, energies, per-element and
total audit powers, the audit Jacobian, event guards, event and controller updates.
"""
from __future__ import annotations

import shutil
import subprocess
from concurrent.futures import ThreadPoolExecutor
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest
from compiled_models import generated
from model_subset import per_model

import bgc
from bgc.api import model_files
from bgc.codegen.cache import import_source
from bgc.codegen.c_module import generate_c
from bgc.codegen.python_module import generate_module
from bgc.errors import ModelError

cffi = pytest.importorskip("cffi")
from bgc.backends.c_build import STRICT, CModel, build_library, find_compiler  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
MODELS = ROOT / "models"
ALL_MODEL_FILES = model_files([MODELS], submodels=False) if MODELS.is_dir() else []
MODEL_FILES = per_model(ALL_MODEL_FILES)   # every model with --slow (tests/model_subset.py)
IDS = [f.relative_to(MODELS).as_posix() for f in MODEL_FILES]
# Models whose audit Jacobian entries are small differences of large terms: in the SOFC the
# gross enthalpy flows of the reservoirs (μ ṁ with formation enthalpies, ~1e3 W) cancel to
# entries ~10, and the C and Python evaluation orders (cse regroups sums) round them apart
# by ~2e-12 of the vector's largest entry; the audit Jacobian is now compared to 1e-10 (see below),
# so none is listed today.
CANCELLING_AUDIT_TERMS: set[str] = set()
GCC = shutil.which("gcc")
CLANG = shutil.which("clang")

pytestmark = pytest.mark.skipif(GCC is None, reason="gcc is not installed")


@lru_cache(maxsize=None)
def _compiled(path: Path):
    got = generated(path)   # the session's one compile of the model (tests/compiled_models.py)
    if isinstance(got, ModelError):
        return got
    se, gm = got
    return se, gm, generate_c(se, source_file=path.name)


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """path -> (StateEquations, Python module, CModel), every library built up front in
    parallel (two compilers at a time) with the strict flags."""
    folder = tmp_path_factory.mktemp("clib")
    ok = [(p, _compiled(p)) for p in MODEL_FILES if not isinstance(_compiled(p), ModelError)]

    def build(item):
        path, (se, gm, gc) = item
        lib = build_library(gc, cc=GCC, flags=STRICT, use_cache=False, folder=folder)
        f = folder / f"py_{path.stem}.py"
        f.write_text(gm.source, encoding="utf-8")
        return path, (se, import_source(f, f"cgen_py_{path.stem}"), CModel(gc, lib))

    with ThreadPoolExecutor(max_workers=2) as pool:
        return dict(pool.map(build, ok))


def _get(built, path):
    got = _compiled(path)
    if isinstance(got, ModelError):
        pytest.skip(f"{path.name} does not compile: {str(got).splitlines()[0]}")
    return built[path]


def _point(mod, rng):
    """States and inputs in [-1, 1]; parameters their defaults times [0.5, 1.5] (signs and
    orders of magnitude kept); as the Python module's own tests choose them."""
    x = rng.uniform(-1.0, 1.0, len(mod.STATES))
    u = rng.uniform(-1.0, 1.0, len(mod.INPUTS) + len(mod.DISCRETE))
    p = np.array(mod.PARAMETER_DEFAULTS, dtype=float) * rng.uniform(0.5, 1.5, len(mod.PARAMETERS))
    return float(rng.uniform(0.0, 2.0)), x, u, p


def _close(got, want, what, blocks: bool, rel: float | None = None, atol: float = 1e-12):
    """Equal to rounding. The C and Python evaluate the same sorted assignments, but
    sympy.cse regroups products and sums, so results differ by a few ulps of the largest
    term: 1e-12 relative to the vector's largest entry (plus 1e-12 absolute) is ~5000 ulps.
    With implicit blocks both Newton iterations stop at a step below 1e-12·(1 + |v|)
    from different warm starts, so the roots agree to about that: 1e-9 there."""
    got, want = np.asarray(got, dtype=float), np.asarray(want, dtype=float)
    assert got.shape == want.shape, (what, got.shape, want.shape)
    got, want = got.ravel(), want.ravel()   # a matrix (audit_jac) is compared entry by entry
    if not got.size:
        return
    same_nan = np.isnan(got) == np.isnan(want)
    assert same_nan.all(), (what, got, want)
    finite = np.isfinite(want)
    scale = np.max(np.abs(want[finite])) if finite.any() else 0.0
    rel = rel if rel is not None else (1e-9 if blocks else 1e-12)
    tol = rel * (np.abs(want) + scale) + atol
    bad = finite & ~(np.abs(got - want) <= tol)
    assert not bad.any(), f"{what}: " + "; ".join(f"[{i}] C {got[i]!r} vs Python {want[i]!r}"
                                                   for i in np.flatnonzero(bad)[:5])


def _python(fn, *args):
    try:
        with np.errstate(all="ignore"):
            return fn(*args)
    except (ValueError, ZeroDivisionError, OverflowError, ArithmeticError):
        return None  # outside a law's domain at this random point (e.g. sqrt of a negative)


@pytest.mark.parametrize("path", [pytest.param(f, marks=pytest.mark.xfail(
    strict=True, reason="audit Jacobian rounds apart: entries are differences of ~100x larger terms"))
    if i in CANCELLING_AUDIT_TERMS else f for f, i in zip(MODEL_FILES, IDS)], ids=IDS)
def test_c_agrees_with_python_module(path, built):
    se, mod, cm = _get(built, path)
    blocks = bool(se.blocks)
    rng = np.random.default_rng(20261217)
    compared = 0
    for _ in range(5):
        t, x, u, p = _point(mod, rng)
        X, U, P = x.tolist(), u.tolist(), p.tolist()
        want = _python(mod.rhs, t, X, U, P)
        if want is None:
            continue
        compared += 1
        _close(cm.rhs(t, x, u, p), want, "rhs", blocks)
        if mod.HAS_JACOBIAN:
            _close(cm.jac(t, x, u, p), mod.jac(t, X, U, P), "jac", blocks)
        with np.errstate(all="ignore"):  # NaN outside a law's domain is compared as NaN
            sig = mod.signals(t, x, u, P)
        _close(cm.signals(t, x, u, p), [float(np.ravel(sig[k])[0]) for k in mod.SIGNALS], "signals", blocks)
        en = mod.energies(t, x, u, P)
        _close(cm.energies(t, x, u, p), [float(np.ravel(en[k])[0]) for k in mod.ENERGIES], "energies", blocks)
        pw = mod.powers(t, x, u, P)
        # an R-field's power is the sum of its port powers, which cancel when it conserves power
        # (gas convection: μ·ṁ terms of ~1e3 W at the random states leave ~1e-11 W of rounding)
        _close(cm.powers(t, x, u, p), [float(np.ravel(pw[k])[0]) for k in pw], "powers", blocks, atol=1e-10)
        _close(cm.audit_powers(t, x, u, p), mod.audit_powers(t, X, U, P), "audit_powers", blocks, atol=1e-10)
        if hasattr(mod, "audit_jac"):
            # the dissipated row sums port powers of energy-conserving fields (heat conduction,
            # Ṡ_a T_a + Ṡ_b T_b = 0) whose terms cancel: its rounding is that of terms up to
            # 1e4 times the row's largest entry, hence 1e-10 (still far below any real error)
            # (gas convection: derivatives of μ·ṁ port powers of ~1e3 W that cancel leave ~1e-10
            # absolute, hence the floor of 1e-9)
            _close(cm.audit_jac(t, x, u, p), mod.audit_jac(t, X, U, P), "audit_jac", blocks,
                   rel=max(1e-10, 1e-9 if blocks else 0.0), atol=1e-9)
        if mod.EVENTS:
            _close(cm.event_guards(t, x, u, p), mod.event_guards(t, X, U, P), "event_guards", blocks)
            for k, (_, _, targets) in enumerate(mod.EVENTS):
                _close(cm.event(k, len(targets), t, x, u, p), getattr(mod, f"event_{k}")(t, X, U, P),
                       f"event_{k}", blocks)
        for k, (_, _, _, targets) in enumerate(mod.CONTROLLERS):
            _close(cm.update(k, len(targets), t, x, u, p), getattr(mod, f"update_{k}")(t, X, U, P),
                   f"update_{k}", blocks)
    assert compared, "no random point inside the model's domain"


@pytest.mark.parametrize("path", MODEL_FILES, ids=IDS)
def test_c_pattern_and_tables_match_the_python_module(path, built):
    se, mod, cm = _get(built, path)
    gc = cm.gc
    assert gc.states == mod.STATES and gc.parameters == mod.PARAMETERS
    assert gc.inputs == tuple(mod.INPUTS) + tuple(mod.DISCRETE)
    # the CSC pattern holds exactly the structurally nonzero entries of the Python Jacobian
    colptr, rowind = cm.jac_pattern
    n = len(mod.STATES)
    assert len(colptr) == n + 1 and colptr[0] == 0 and colptr[-1] == len(rowind) == len(se.jacobian)
    assert {(int(rowind[k]), j) for j in range(n) for k in range(colptr[j], colptr[j + 1])} == \
        {(i, j) for i, j, _ in se.jacobian}
    for j in range(n):
        assert list(rowind[colptr[j]:colptr[j + 1]]) == sorted(rowind[colptr[j]:colptr[j + 1]])
    for name in ("STATE_NAMES", "PARAMETER_NAMES", "SIGNAL_NAMES"):
        assert f"{gc.name}_{name}[]" in gc.source


@pytest.mark.skipif(CLANG is None, reason="clang is not installed")
def test_c_compiles_warning_free_with_clang(tmp_path):
    """Every model's C passes clang's checks with the strict flags (gcc's run in `built`)."""
    def check(path):
        got = _compiled(path)
        if isinstance(got, ModelError):
            return None
        gc = got[2]
        d = tmp_path / path.stem
        d.mkdir()
        (d / f"{gc.name}.c").write_text(gc.source)
        (d / f"{gc.name}.h").write_text(gc.header)
        r = subprocess.run([CLANG, "-std=c99", *STRICT, "-O2", "-fsyntax-only", str(d / f"{gc.name}.c")],
                           capture_output=True, text=True)
        return None if r.returncode == 0 else f"{path.name}: {r.stderr[:2000]}"

    with ThreadPoolExecutor(max_workers=2) as pool:
        errors = [e for e in pool.map(check, MODEL_FILES) if e]
    assert not errors, "\n".join(errors)


def test_names_that_are_c_keywords_or_libm_functions_are_renamed():
    from bgc.codegen.c_printer import c_name
    assert c_name("exp") == "exp_" and c_name("double") == "double_" and c_name("body.p") == "body__p"
    assert c_name("bgc_sign") == "bgc_sign_"


def test_find_compiler_refuses_clearly(monkeypatch):
    from bgc.backends.c_build import NoCompiler
    monkeypatch.setenv("PATH", "/nonexistent")
    monkeypatch.delenv("CC", raising=False)
    with pytest.raises(NoCompiler, match="no C compiler"):
        find_compiler()


def test_bgc_export_c_writes_a_source_and_header_that_compile(tmp_path, capsys):
    from bgc.cli import main as bgc_main
    assert bgc_main(["export", "c", str(MODELS / "quarter_car.yaml"), "-o", str(tmp_path)]) == 0
    assert "wrote" in capsys.readouterr().out
    src, hdr = tmp_path / "quarter_car.c", tmp_path / "quarter_car.h"
    assert "x[3]  body.p" in hdr.read_text() and "#include <math.h>" in src.read_text()
    main = tmp_path / "main.c"
    main.write_text('#include <stdio.h>\n#include "quarter_car.h"\n'
                    "int main(void) { double x[4] = {0.01, 0, 0, 0}, u[1] = {0}, dx[4], ws[quarter_car_N_WORK];\n"
                    "  quarter_car_init_work(ws);\n"
                    "  if (quarter_car_rhs(0.0, x, u, quarter_car_PARAMETER_DEFAULTS, ws, dx)) return 1;\n"
                    '  printf("%.17g\\n", dx[1]); return 0; }\n')
    exe = tmp_path / "qc"
    subprocess.run([GCC, "-std=c99", *STRICT, "-O2", str(src), str(main), "-o", str(exe), "-lm"], check=True)
    out = subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout
    assert float(out) == pytest.approx(160000.0 * 0.01, rel=1e-15)  # wheel: dp/dt = kt·q_tyre at rest
