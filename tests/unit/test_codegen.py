"""The generated Python module (bgc.codegen.python_module) and its cache.

Every model under models/ that compiles is exported; models that bgc rejects
(ModelError, e.g. causality it cannot simulate yet) are skipped.
"""
from __future__ import annotations

import inspect
import json
import os
import re
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
from compiled_models import generated
from model_subset import per_model
import sympy as sp

import bgc
from bgc.api import model_files
from bgc.cli import main as bgc_main
from bgc.codegen import cache
from bgc.codegen.cache import import_source, load_generated, sha256_file
from bgc.codegen.python_module import generate_module
from bgc.errors import ModelError
from bgc.naming import TIME

ROOT = Path(__file__).resolve().parents[2]
MODELS = ROOT / "models"
ALL_MODEL_FILES = model_files([MODELS], submodels=False) if MODELS.is_dir() else []
MODEL_FILES = per_model(ALL_MODEL_FILES)   # every model with --slow (tests/model_subset.py)
IDS = [f.relative_to(MODELS).as_posix() for f in MODEL_FILES]
# Models whose rates are ill-conditioned at the random points (states in [-1, 1]): the SOFC's
# convection fields compute partial pressures as exp((μ − μ°(T))/(R T)) from chemical
# potentials of ~1e7 J/kg, and at a random state T is far below any gas temperature, so the
# rounding of μ − μ° is amplified without bound; double and 30-digit results then differ
# by more than the rounding tolerance. Such a model is listed here as a strict xfail; since
# the species entropies are written on ln(T/1 K) the SOFC passes at this file's random points.
ILL_CONDITIONED_AT_RANDOM_STATES: set[str] = set()
# the same amplification in the recorded signals of the SOFC's convection fields (the
# entropy flows carried with the upstream state): 30-digit and double differ by ~1e-8
SIGNALS_ILL_CONDITIONED_AT_RANDOM_STATES = {"fuelcell/sofc_cell.yaml"}
QUARTER_CAR = MODELS / "quarter_car.yaml"


def _compiled(path: Path):
    """(StateEquations, GeneratedModule), or the ModelError bgc raised (shared per session)."""
    return generated(path)


def _require(path: Path):
    got = _compiled(path)
    if isinstance(got, ModelError):
        pytest.skip(f"{path.name} does not compile: {str(got).splitlines()[0]}")
    return got


@pytest.fixture(scope="module")
def modules(tmp_path_factory):
    """path -> (StateEquations, GeneratedModule, imported module), one import per model."""
    folder = tmp_path_factory.mktemp("generated")
    loaded = {}

    def get(path: Path):
        if path not in loaded:
            se, gm = _require(path)
            f = folder / f"gen_{path.stem}.py"
            f.write_text(gm.source, encoding="utf-8")
            loaded[path] = (se, gm, import_source(f, f"gen_{path.stem}"))
        return loaded[path]
    return get


def _point(se, mod, rng):
    """A random state, input, parameter vector and time.

    States and inputs in [-1, 1]; parameters their defaults scaled by a factor
    in [0.5, 1.5] (sign and order of magnitude kept, so that e.g. masses stay
    positive and a crank stays shorter than its rod).
    """
    x = rng.uniform(-1.0, 1.0, len(mod.STATES))
    u = rng.uniform(-1.0, 1.0, len(mod.INPUTS) + len(mod.DISCRETE))  # u: inputs, then discrete variables
    p = np.array(mod.PARAMETER_DEFAULTS, dtype=float) * rng.uniform(0.5, 1.5, len(mod.PARAMETERS))
    t = float(rng.uniform(0.0, 2.0))
    return t, x, u, p


def _subs(se, mod, t, x, u, p) -> dict:
    eqs = se.equations
    assert [str(s) for s in eqs.states] == list(mod.STATES)
    assert [str(s) for s in eqs.inputs] == list(mod.INPUTS)
    assert [str(s) for s in eqs.parameters] == list(mod.PARAMETERS)
    vals = {TIME: sp.Float(t, 30)}
    for group, values in ((eqs.states, x), (tuple(eqs.inputs) + tuple(eqs.discrete), u), (eqs.parameters, p)):
        vals.update({s: sp.Float(float(v), 30) for s, v in zip(group, values)})
    return vals


def _symbolic(expr, vals, tables=()) -> float:
    """expr evaluated in 30-digit arithmetic: a reference free of the generated code's rounding.
    1-D lookup tables (Interp1) are interpolated here with numpy (linear, clamped: np.interp)."""
    expr = expr.xreplace(vals)
    if tables:
        from bgc.elements.signals import Interp1
        while True:
            ready = [a for a in expr.atoms(Interp1) if a.args[0].is_number]
            if not ready:
                break
            expr = expr.xreplace({a: sp.Float(float(np.interp(float(a.args[0]), *tables[int(a.args[1])][1:3])), 30)
                                  for a in ready})
    return float(sp.N(expr, 30))


# ------------------------------------------------------------ standalone module
def _shows_repository_source(entry: str, repo: str) -> bool:
    """True when sys.path `entry` makes the repository's own bgc package importable:
    the checkout itself, or a folder holding a link to its bgc/ (a virtual environment
    inside the checkout, with numpy in its site-packages, is not such an entry)."""
    from pathlib import Path as _P
    if not entry:
        return True  # the working directory
    root, here = _P(repo).resolve(), _P(entry).resolve()
    return here == root or (here / "bgc").resolve() == root / "bgc"


def test_the_isolation_keeps_a_virtual_environment_inside_the_checkout(tmp_path):
    repo = tmp_path / "clone"
    (repo / "bgc").mkdir(parents=True)
    site = repo / ".venv" / "lib" / "python3.11" / "site-packages"
    (site / "numpy").mkdir(parents=True)
    linked = tmp_path / "linked"
    linked.mkdir()
    (linked / "bgc").symlink_to(repo / "bgc")
    assert _shows_repository_source(str(repo), str(repo))
    assert _shows_repository_source(str(repo / "." ), str(repo))
    assert _shows_repository_source(str(linked), str(repo))
    assert not _shows_repository_source(str(site), str(repo))
    assert not _shows_repository_source(str(repo / "tests"), str(repo))


def test_generated_module_runs_without_bgc(tmp_path, modules):
    """Each generated module imports and evaluates in an isolated interpreter
    (-I: no PYTHONPATH, no user site, no script folder) where bgc, sympy and
    scipy cannot be imported and no sys.path entry shows the repository's own bgc
    source (a virtual environment inside the checkout stays usable): numpy only."""
    cases = {}
    for path in MODEL_FILES:
        if isinstance(_compiled(path), ModelError):
            continue
        se, gm, mod = modules(path)
        f = tmp_path / f"standalone_{path.stem}.py"
        f.write_text(gm.source, encoding="utf-8")
        t, x, u, p = _point(se, mod, np.random.default_rng(7))
        cases[path.stem] = {"file": str(f), "t": t, "x": x.tolist(), "u": u.tolist(), "p": p.tolist(),
                            "rhs": mod.rhs(t, x.tolist(), u.tolist(), p.tolist()).tolist()}
    assert cases, "no model under models/ compiles"
    script = textwrap.dedent(inspect.getsource(_shows_repository_source)) + textwrap.dedent("""
        import importlib.abc, importlib.util, json, os, sys
        from pathlib import Path

        BLOCKED = {"bgc", "sympy", "scipy"}

        class Block(importlib.abc.MetaPathFinder):
            def find_spec(self, name, path=None, target=None):
                if name.partition(".")[0] in BLOCKED:
                    raise ImportError(f"generated code imported {name}")
                return None

        sys.meta_path.insert(0, Block())
        try:
            import bgc  # noqa: F401
            blocked = False
        except ImportError:
            blocked = True
        sys.path[:] = [p for p in sys.path if not _shows_repository_source(p, sys.argv[1])]
        cases = json.load(sys.stdin)
        out = {}
        for stem, c in cases.items():
            spec = importlib.util.spec_from_file_location("standalone_" + stem, c["file"])
            mod = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(mod)
            m = 3
            X = [[v] * m for v in c["x"]]
            U = [[v] * m for v in c["u"]]
            out[stem] = {
                "rhs": mod.rhs(c["t"], c["x"], c["u"], c["p"]).tolist(),
                "jac_shape": list(mod.jac(c["t"], c["x"], c["u"], c["p"]).shape),
                "signals": sorted(mod.signals([c["t"]] * m, X, U, c["p"])),
                "energies": sorted(mod.energies([c["t"]] * m, X, U, c["p"])),
                "powers": list(mod.audit_powers(c["t"], c["x"], c["u"], c["p"])),
            }
        leaked = sorted(n for n in sys.modules if n.partition(".")[0] in BLOCKED)
        print(json.dumps({"out": out, "leaked": leaked, "numpy": "numpy" in sys.modules, "blocked": blocked}))
    """)
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON")}
    proc = subprocess.run([sys.executable, "-I", "-c", script, str(ROOT)], input=json.dumps(cases),
                          capture_output=True, text=True, cwd=tmp_path, env=env, timeout=120)
    assert proc.returncode == 0, proc.stderr
    res = json.loads(proc.stdout)
    assert res["blocked"], "the import blocker did not stop `import bgc`"
    assert res["leaked"] == [] and res["numpy"]
    for stem, c in cases.items():
        got = res["out"][stem]
        mod = modules(next(f for f in MODEL_FILES if f.stem == stem))[2]
        assert got["rhs"] == c["rhs"], stem               # same code, same floats: bit-identical
        assert got["jac_shape"] == [len(mod.STATES)] * 2
        assert got["signals"] == sorted(mod.SIGNALS)
        assert got["energies"] == sorted(mod.ENERGIES)
        assert len(got["powers"]) == 2


# ------------------------------------------------------------ numerical content
def _solve_blocks(se, mod, vals) -> dict:
    """Values of the implicit blocks' variables at `vals`, solved here in 30-digit arithmetic
    (sympy's nsolve on the block residuals, from the generated code's last solution as the
    starting guess), with the explicit assignments they read evaluated on the way."""
    from bgc.ir import ImplicitBlock
    from bgc.passes.reduce import needed_items
    blocks = [b for b in se.compact if isinstance(b, ImplicitBlock)]
    roots = set().union(*[b.free_symbols for b in blocks]) | {v for b in blocks for v in b.variables}
    vals = dict(vals)
    for item in needed_items(se.compact, roots):
        if isinstance(item, ImplicitBlock):
            guess = [float(g) for g in getattr(mod, f"_block{item.index}_guess")]
            res = [r.xreplace(vals) for r in item.residuals]
            sol = sp.nsolve(res, item.variables, guess, prec=30)
            vals.update({v: sp.Float(sol[i], 30) for i, v in enumerate(item.variables)})
        elif item.target not in vals:
            vals[item.target] = sp.Float(_symbolic(item.expr, vals), 30)
    return vals


def _tree_size(expr) -> int:
    """Nodes of expr as a tree, counted over its shared graph (each distinct node once)."""
    size: dict = {}
    stack = [(expr, False)]
    while stack:
        e, done = stack.pop()
        if e in size:
            continue
        if done:
            size[e] = 1 + sum(size[a] for a in e.args)
        else:
            stack.append((e, True))
            stack.extend((a, False) for a in e.args if a not in size)
    return size[expr]


def _sequential(se, vals, tables) -> dict:
    """Every compact assignment the rates read, evaluated in order in 30-digit arithmetic."""
    from bgc.passes.reduce import needed_items
    vals = dict(vals)
    roots = set().union(*[r.free_symbols for r in se.rates]) if se.rates else set()
    for a in needed_items(se.compact, roots):
        vals[a.target] = sp.Float(_symbolic(a.expr, vals, tables), 30)
    return vals


def _terms(f):
    """The terms whose size sets the rounding scale of f: those of its expansion, or of
    f as written where expanding would explode (products of long sums, the engine's
    cylinders)."""
    return sp.Add.make_args(sp.expand(f) if sp.count_ops(f) < 2000 else f)


@pytest.mark.parametrize("path", [pytest.param(f, marks=pytest.mark.xfail(
    strict=True, reason="rates ill-conditioned at the random states")) if i in ILL_CONDITIONED_AT_RANDOM_STATES
    else f for f, i in zip(MODEL_FILES, IDS)], ids=IDS)
def test_rhs_equals_reduced_symbolic_f(path, modules):
    """rhs(t, x, u, p) equals the reduced state equations se.f at random points.

    The reference is se.f evaluated in 30-digit arithmetic; the generated code
    evaluates the sorted assignments in double precision, so the two differ by
    rounding only: a few ulps of the largest intermediate term. A tolerance of
    1e-9 relative to the size of the terms is far above that and far below any
    real error (a wrong sign or coefficient is an O(1) relative change).

    Hybrid models: their discrete variables are inputs of f (u holds them after the
    exogenous inputs), drawn at random like the inputs. Models with nonlinear algebraic
    loops: f reads the loop variables, which are solved here (_solve_blocks) for the
    reference; the generated Newton iteration stops at 1e-12 relative, hence for them the
    tolerance 1e-8 relative to the terms.
    """
    from bgc.ir import ImplicitBlock
    se, _, mod = modules(path)
    eqs = se.equations
    known = set(eqs.states) | set(eqs.inputs) | set(eqs.discrete) | set(eqs.parameters) | {TIME}
    blocks = [b for b in se.compact if isinstance(b, ImplicitBlock)]
    loop_vars = {v for b in blocks for v in b.variables}
    extra = set().union(*[f.free_symbols for f in se.f]) - known - loop_vars if se.f else set()
    assert not extra, f"se.f depends on {sorted(map(str, extra))}"
    tol = 1e-8 if blocks else 1e-9
    # se.f is the fully substituted form: as a tree (sympy's xreplace, expand and evalf walk trees,
    # not the shared graph) an engine cylinder's is too large to evaluate; then the reference
    # is the sorted assignments evaluated one by one in 30 digits
    substituted = blocks or sum(_tree_size(f) for f in se.f) < 6000
    rng = np.random.default_rng(20240601)
    for _ in range(5):
        t, x, u, p = _point(se, mod, rng)
        got = mod.rhs(t, x.tolist(), u.tolist(), p.tolist())
        vals = _subs(se, mod, t, x, u, p)
        if blocks:
            vals = _solve_blocks(se, mod, vals)
        tables = [tb for tb in eqs.tables if tb[0] == "1d"]
        assert len(tables) == len(eqs.tables), "2-D tables: add them to _symbolic"
        assert isinstance(got, np.ndarray) and got.shape == (len(mod.STATES),)
        if substituted:
            expected = np.array([_symbolic(f, vals, eqs.tables) for f in se.f])
            scale = np.array([max(1.0, *(abs(_symbolic(a, vals, eqs.tables)) for a in _terms(f))) for f in se.f])
        else:  # the sorted assignments in 30 digits, then the rates: the printer is what is checked
            vals = _sequential(se, vals, eqs.tables)
            expected = np.array([_symbolic(r, vals, eqs.tables) for r in se.rates])
            scale = np.full(len(expected), max([1.0] + [abs(float(v)) for v in vals.values()]))
        assert np.all(np.abs(got - expected) <= tol * scale), (path.name, got, expected)


@pytest.mark.parametrize("path", MODEL_FILES, ids=IDS)
def test_jac_equals_finite_differences(path, modules):
    """jac(t, x, u, p) equals a central finite-difference Jacobian of rhs.

    Central differences with step h_j = eps^(1/3)·max(1, |x_j|) ≈ 6e-6 have a
    truncation error h²/6·|∂³f| (zero for the linear models, ~1e-11 relative
    for the trigonometric slider crank at unit-size states) and a round-off
    error ≈ eps·max|f|/h_j ≈ 4e-11·max|f|. The tolerance
    1e-6·(1 + |J_ij|) + 1e-8·max|f|/h_j is 100–1000× above both, and
    still catches a wrong entry (an O(|J_ij|) error).
    """
    se, _, mod = modules(path)
    if not getattr(mod, "HAS_JACOBIAN", True):
        pytest.skip("no symbolic Jacobian (implicit blocks): the solver estimates it")
    rng = np.random.default_rng(99)
    n = len(mod.STATES)
    for _ in range(3):
        t, x, u, p = _point(se, mod, rng)
        U, P = u.tolist(), p.tolist()
        J = mod.jac(t, x.tolist(), U, P)
        assert J.shape == (n, n)
        f0 = mod.rhs(t, x.tolist(), U, P)
        fd = np.zeros((n, n))
        tol = np.zeros((n, n))
        for j in range(n):
            h = np.finfo(float).eps ** (1 / 3) * max(1.0, abs(x[j]))
            xp, xm = x.copy(), x.copy()
            xp[j] += h
            xm[j] -= h
            fp, fm = mod.rhs(t, xp.tolist(), U, P), mod.rhs(t, xm.tolist(), U, P)
            fd[:, j] = (fp - fm) / (2 * h)
            fmax = max(np.max(np.abs(f0)), np.max(np.abs(fp)), np.max(np.abs(fm)))
            tol[:, j] = 1e-6 * (1 + np.abs(J[:, j])) + 1e-8 * fmax / h
        bad = np.argwhere(np.abs(J - fd) > tol)
        assert bad.size == 0, "; ".join(f"J[{i},{j}] ({mod.STATES[i]} by {mod.STATES[j]}) = {J[i, j]!r}, "
                                        f"finite difference {fd[i, j]!r}" for i, j in bad)


@pytest.mark.parametrize("path", MODEL_FILES, ids=IDS)
def test_sparse_jacobian_pattern_holds_every_nonzero(path, modules):
    """JAC_INDPTR/JAC_INDICES and jac_values rebuild jac exactly (same numbers, CSC order:
    row indices increasing within each column), and the pattern covers every entry
    where a finite-difference Jacobian is far from zero: a pattern missing an entry would
    make the sparse matrix the solver gets wrong. The pattern is checked against the
    symbolic dependency (f_i reads x_j), which is what it is computed from."""
    from scipy.sparse import csc_matrix
    se, _, mod = modules(path)
    if not getattr(mod, "HAS_JACOBIAN", True):
        pytest.skip("no symbolic Jacobian (implicit blocks)")
    n = len(mod.STATES)
    indptr, indices = np.asarray(mod.JAC_INDPTR), np.asarray(mod.JAC_INDICES)
    assert len(indptr) == n + 1 and indptr[0] == 0 and indptr[-1] == len(indices)
    for j in range(n):
        col = indices[indptr[j]:indptr[j + 1]]
        assert np.all(np.diff(col) > 0), f"column {j}: row indices not increasing"
    t, x, u, p = _point(se, mod, np.random.default_rng(5))
    args = (t, x.tolist(), u.tolist(), p.tolist())
    v = mod.jac_values(*args)
    assert v.shape == indices.shape
    assert np.array_equal(csc_matrix((v, indices, indptr), shape=(n, n)).toarray(), mod.jac(*args))
    index = {s: j for j, s in enumerate(se.equations.states)}
    reads = {(i, index[s]) for i, f in enumerate(se.f) for s in f.free_symbols & index.keys()}
    pattern = {(int(i), j) for j in range(n) for i in indices[indptr[j]:indptr[j + 1]]}
    assert pattern <= reads, sorted(pattern - reads)
    if hasattr(mod, "audit_jac_values"):
        av = mod.audit_jac_values(*args)
        A = csc_matrix((av, mod.AUDIT_JAC_INDICES, mod.AUDIT_JAC_INDPTR), shape=(2, n)).toarray()
        assert np.array_equal(A, mod.audit_jac(*args))


def test_long_sums_compile(tmp_path):
    """A sum of 5 000 terms (the total dissipated power of 5 000 R elements) prints as
    nested partial sums: CPython's compiler cannot nest 5 000 `+` of one flat chain
    (RecursionError), and the value is the same sum."""
    from bgc.codegen.printer import CHUNK, scalar_code, vector_code
    from bgc.naming import sym
    xs = [sym(f"x{i}") for i in range(5000)]
    expr = sp.Add(*[(i % 7 - 3) * x for i, x in enumerate(xs)])
    vals = {str(x): float(i) for i, x in enumerate(xs)}
    want = float(sum((i % 7 - 3) * i for i in range(5000)))
    import ast

    def depth(node) -> int:
        kids = [depth(c) for c in ast.iter_child_nodes(node)]
        return (isinstance(node, ast.BinOp)) + max(kids, default=0)

    for code in (scalar_code(expr), vector_code(expr)):
        assert depth(ast.parse(code, mode="eval")) <= 3 * CHUNK  # a flat chain would be 5 000 deep
        assert eval(compile(code, "sum", "eval"), {}, vals) == want


def test_large_linear_model_gets_the_matrix_form(tmp_path):
    """A chain of 40 cells (80 states) is linear in its states: rhs is A·x + g(t, u, p)
    and equals the reduced equations se.f at a random point (tolerance as in
    test_rhs_equals_reduced_symbolic_f: 1e-12 relative to the largest rate, the sums are
    short); the same chain with a Coulomb term (sign of a velocity, slope zero) is not
    linear and keeps the scalar form."""
    from bgc.codegen.python_module import LINEAR_MIN_STATES
    sys.path.insert(0, str(ROOT / "bench"))
    try:
        from compile_scaling import chain_model
    finally:
        sys.path.pop(0)
    for coulomb in (False, True):
        text = chain_model(40)
        if coulomb:
            text = text.replace("c1: {type: R, resistance: c}", "c1: {type: R, effort: 'c*f + sign(f)'}")
        path = tmp_path / f"chain40_{coulomb}.yaml"
        path.write_text(text, encoding="utf-8")
        se = bgc.compile_model(path)
        assert len(se.equations.states) >= LINEAR_MIN_STATES
        f = tmp_path / f"gen_chain40_{coulomb}.py"
        f.write_text(generate_module(se).source, encoding="utf-8")
        mod = import_source(f, f"gen_chain40_{coulomb}")
        assert mod.LINEAR is (not coulomb)
        rng = np.random.default_rng(7)
        t, x, u, p = _point(se, mod, rng)
        vals = _subs(se, mod, t, x, u, p)
        want = np.array([_symbolic(e, vals) for e in se.f])
        got = mod.rhs(t, x.tolist(), u.tolist(), p.tolist())
        assert np.all(np.abs(got - want) <= 1e-12 * np.max(np.abs(want))), np.max(np.abs(got - want))
        p2 = p * 1.5   # a new parameter vector: A is recomputed, not reused
        want2 = np.array([_symbolic(e, _subs(se, mod, t, x, u, p2)) for e in se.f])
        got2 = mod.rhs(t, x, u, p2)
        assert np.all(np.abs(got2 - want2) <= 1e-12 * np.max(np.abs(want2)))


def test_large_module_compiles_grid_functions_on_first_use(monkeypatch):
    """From LAZY_MIN_STATES states signals, energies and powers are kept as source text and
    compiled on their first call; they return exactly what the inline functions return."""
    import bgc.codegen.python_module as pm
    sys.path.insert(0, str(ROOT / "bench"))
    try:
        from chain_module import chain_module
    finally:
        sys.path.pop(0)
    monkeypatch.setattr(pm, "LAZY_MIN_STATES", 10)
    lazy, p = chain_module(6)
    monkeypatch.setattr(pm, "LAZY_MIN_STATES", 10 ** 9)
    inline, _ = chain_module(6)
    assert isinstance(lazy._SIGNALS_SOURCE, str) and not hasattr(inline, "_SIGNALS_SOURCE")
    rng = np.random.default_rng(2)
    t, X, U = np.linspace(0.0, 1.0, 4), rng.uniform(-1, 1, (12, 4)), rng.uniform(-1, 1, (1, 4))
    for name in ("signals", "energies", "powers", "signals"):   # twice: the compiled function stays
        got, want = getattr(lazy, name)(t, X, U, p), getattr(inline, name)(t, X, U, p)
        assert got.keys() == want.keys() and all(np.array_equal(got[k], want[k]) for k in want)


def test_make_functions_sparse_above_threshold_dense_for_lsoda(tmp_path):
    """Radau and BDF get a CSC matrix from SPARSE_MIN_STATES[method] states on, LSODA always a dense
    array; the two carry the same numbers, with and without the audit rows (n + 2)."""
    import scipy.sparse
    from bgc.simulate import SPARSE_MIN_STATES, make_functions
    sys.path.insert(0, str(ROOT / "bench"))
    try:
        from chain_module import ConstantInput, chain_module
    finally:
        sys.path.pop(0)
    cells = max(SPARSE_MIN_STATES.values()) // 2 + 1
    mod, p = chain_module(cells)
    n = len(mod.STATES)
    y = np.random.default_rng(3).uniform(-1, 1, n + 2)
    inputs = [ConstantInput(0.7)]
    for audit in (False, True):
        yy = y if audit else y[:n]
        _, sparse = make_functions(mod, p, inputs, audit, method="Radau")
        _, bdf = make_functions(mod, p, inputs, audit, method="BDF")
        _, dense = make_functions(mod, p, inputs, audit, method="LSODA")
        _, forced = make_functions(mod, p, inputs, audit, method="Radau", sparse=False)
        S, D = sparse(0.2, yy), dense(0.2, yy)
        assert scipy.sparse.issparse(S) and scipy.sparse.issparse(bdf(0.2, yy))
        assert isinstance(D, np.ndarray) and isinstance(forced(0.2, yy), np.ndarray)
        assert S.shape == D.shape == (len(yy), len(yy))
        assert np.array_equal(S.toarray(), D)
        if audit:
            assert np.any(D[n:, :n] != 0)  # the dissipated power depends on the velocities
    small, _ = chain_module(2)
    _, J = make_functions(small, tuple(small.PARAMETER_DEFAULTS), inputs, False, method="Radau")
    assert isinstance(J(0.0, np.zeros(4)), np.ndarray)


@pytest.mark.parametrize("path", MODEL_FILES, ids=IDS)
def test_signals_vectorised_equals_scalar(path, modules):
    """signals() over a time grid equals signals() called at each grid point alone."""
    se, _, mod = modules(path)
    rng = np.random.default_rng(5)
    m = 6
    T = np.linspace(0.0, 1.0, m)
    X = rng.uniform(-1, 1, (len(mod.STATES), m))
    U = rng.uniform(-1, 1, (len(mod.INPUTS) + len(mod.DISCRETE), m))
    p = list(mod.PARAMETER_DEFAULTS)
    vec = mod.signals(T, X, U, p)
    assert list(vec) == list(mod.SIGNALS)
    for k in range(m):
        one = mod.signals(T[k], X[:, k], U[:, k], p)
        assert list(one) == list(mod.SIGNALS)
        for name in mod.SIGNALS:
            assert vec[name].shape == (m,), name
            v = np.ravel(one[name])
            assert v.shape == (1,), (name, one[name])
            assert vec[name][k] == pytest.approx(v[0], rel=1e-12, abs=1e-300, nan_ok=True), (name, k)


@pytest.mark.parametrize("path", [pytest.param(f, marks=pytest.mark.xfail(
    strict=True, reason="signals ill-conditioned at the random states"))
    if i in SIGNALS_ILL_CONDITIONED_AT_RANDOM_STATES else f for f, i in zip(MODEL_FILES, IDS)], ids=IDS)
def test_signals_follow_the_sorted_causal_equations(path, modules):
    """Each recorded signal equals its sorted causal equation evaluated step by step
    (each assignment uses only earlier targets), in 30-digit arithmetic."""
    se, _, mod = modules(path)
    if se.blocks:
        pytest.skip("implicit blocks: assignments are not explicit")
    if se.equations.derivative:
        pytest.skip(f"derivative causality ({', '.join(se.equations.derivative)}): "
                    "assignments contain d/dt, eliminated only in the reduced equations")
    if se.equations.tables:
        pytest.skip("lookup tables are evaluated by generated routines only")
    t, x, u, p = _point(se, mod, np.random.default_rng(11))
    vals = _subs(se, mod, t, x, u, p)
    expected = {}
    for a in se.equations.assignments:
        vals[a.target] = sp.N(a.expr.xreplace(vals), 30)
        if not vals[a.target].is_real:
            pytest.skip(f"{a.target} is outside its law's real domain at the random point")
        expected[str(a.target)] = float(vals[a.target])
    got = mod.signals(t, x, u, p.tolist())
    for name, v in expected.items():
        assert float(np.ravel(got[name])[0]) == pytest.approx(v, rel=1e-9, abs=1e-9), name


# ------------------------------------------------------------ names and order
@pytest.mark.parametrize("path", MODEL_FILES, ids=IDS)
def test_states_order_is_bgc_check_order(path, modules, capsys):
    se, _, mod = modules(path)
    assert bgc_main(["check", "--format", "json", str(path)]) == 0
    doc = json.loads(capsys.readouterr().out)
    doc = doc[0] if isinstance(doc, list) else doc
    assert tuple(doc["states"]) == mod.STATES
    assert tuple(str(s) for s in se.equations.states) == mod.STATES


def test_parameter_defaults_come_from_the_model_file(modules):
    _, _, mod = modules(QUARTER_CAR)
    assert dict(zip(mod.PARAMETERS, mod.PARAMETER_DEFAULTS)) == {
        "ms": 240.0, "mu": 36.0, "ks": 16000.0, "cs": 980.0, "kt": 160000.0}
    assert mod.INPUTS == ("v_road",)
    assert mod.MODEL == "quarter_car"
    assert mod.MODEL_SHA256 == sha256_file(QUARTER_CAR)


NAME_CLASH = """\
bgc: 1
model: name_clash
parameters:
  {name}: {{value: 2.0}}
  b: {{value: 0.5}}
inputs:
  tau: {{}}
elements:
  drive: {{type: Se, effort: tau}}
  fly: {{type: I, mass: {name}}}
  j: {{type: "1"}}
  fr: {{type: R, resistance: b}}
bonds:
  - drive -> j
  - j -> fly
  - j -> fr
"""


@pytest.mark.parametrize("name", ["J", "numpy", "full"])
@pytest.mark.filterwarnings("ignore::RuntimeWarning")
def test_parameter_names_do_not_clash_with_generated_locals(name, tmp_path):
    """A parameter may be called J (an inertia) and the module must still be right;
    rejecting such a name as reserved would be acceptable too."""
    path = tmp_path / "name_clash.yaml"
    path.write_text(NAME_CLASH.format(name=name), encoding="utf-8")
    try:
        se = bgc.compile_model(path)
    except ModelError:
        return  # rejected as reserved: fine
    f = tmp_path / "gen_name_clash.py"
    f.write_text(generate_module(se).source, encoding="utf-8")
    mod = import_source(f, "gen_name_clash")
    # ṗ = tau - b·p/m, so ∂ṗ/∂p = -b/m = -0.25 with m = 2, b = 0.5
    assert mod.rhs(0.0, [1.0], [0.0], [2.0, 0.5]).tolist() == [-0.25]
    assert mod.jac(0.0, [1.0], [0.0], [2.0, 0.5]).tolist() == [[-0.25]]
    sig = mod.signals([0.0, 1.0], [[1.0, 1.0]], [[0.0, 0.0]], [2.0, 0.5])
    assert sig["fly.f"].tolist() == [0.5, 0.5]
    assert mod.energies([0.0], [[1.0]], [[0.0]], [2.0, 0.5])["fly"].tolist() == [0.25]


def test_model_without_inputs(tmp_path):
    path = tmp_path / "free.yaml"
    path.write_text(NAME_CLASH.format(name="m").replace("inputs:\n  tau: {}\n", "")
                    .replace("  drive: {type: Se, effort: tau}\n", "").replace("  - drive -> j\n", ""),
                    encoding="utf-8")
    se = bgc.compile_model(path)
    f = tmp_path / "gen_free.py"
    f.write_text(generate_module(se).source, encoding="utf-8")
    mod = import_source(f, "gen_free")
    assert mod.INPUTS == ()
    assert mod.rhs(0.0, [1.0], (), [2.0, 0.5]).tolist() == [-0.25]
    sig = mod.signals(np.array([0.0, 1.0]), np.ones((1, 2)), np.zeros((0, 2)), [2.0, 0.5])
    assert sig["fly.f"].tolist() == [0.5, 0.5]


# ------------------------------------------------------------ determinism and cache
# ISO dates and clock times (what datetime/time.strftime would leave in the source)
TIMESTAMP = re.compile(r"\b\d{4}-\d{2}-\d{2}\b|\b\d{1,2}:\d{2}:\d{2}\b")


@pytest.mark.parametrize("path", MODEL_FILES, ids=IDS)
def test_generation_is_reproducible(path):
    """Two generations from two compilations are byte-identical and carry no timestamp."""
    _, gm = _require(path)
    again = generate_module(bgc.compile_model(path), model_sha256=sha256_file(path), source_file=path.name)
    assert again.source == gm.source
    assert again.sha256 == gm.sha256
    stamps = [(i + 1, line) for i, line in enumerate(gm.source.splitlines())
              if TIMESTAMP.search(re.sub(r"[0-9a-f]{64}", "", line))]
    assert not stamps, stamps


_SEED_SCRIPT = """
import hashlib, json, sys
import bgc
from bgc.codegen.equations_doc import render_equations
from bgc.codegen.python_module import generate_module
out = {}
for path in sys.argv[1:]:
    se = bgc.compile_model(path)
    out[path] = [hashlib.sha256(generate_module(se).source.encode()).hexdigest(),
                 hashlib.sha256(render_equations(se, "text").encode()).hexdigest()]
print(json.dumps(out))
"""


@pytest.mark.slow  # ~30 s: compiles the library in subprocesses under several hash seeds; CI runs it (--slow)
def test_generation_does_not_depend_on_hash_seed():
    paths = [str(f) for f in MODEL_FILES if not isinstance(_compiled(f), ModelError)]
    procs = []
    for seed in ("1", "2", "3", "4"):
        env = dict(os.environ, PYTHONHASHSEED=seed)
        procs.append(subprocess.Popen([sys.executable, "-c", _SEED_SCRIPT, *paths], stdout=subprocess.PIPE,
                                      stderr=subprocess.PIPE, text=True, env=env, cwd=ROOT))
    runs = []
    for proc in procs:
        out, err = proc.communicate(timeout=120)
        assert proc.returncode == 0, err
        runs.append(json.loads(out))
    differ = sorted(Path(p).name for p in paths if len({json.dumps(r[p]) for r in runs}) > 1)
    assert not differ, f"output depends on PYTHONHASHSEED for {', '.join(differ)}"


def test_cache_hit_and_miss(tmp_path, monkeypatch):
    monkeypatch.setenv("BGC_CACHE_DIR", str(tmp_path / "cache"))
    model = tmp_path / "qc.yaml"
    model.write_bytes(QUARTER_CAR.read_bytes())
    m1, sha1, hit1 = load_generated(model)
    m2, sha2, hit2 = load_generated(model)
    assert (hit1, hit2) == (False, True)
    assert sha1 == sha2 == sha256_file(model)
    assert m2.STATES == m1.STATES and m2.PARAMETER_DEFAULTS == m1.PARAMETER_DEFAULTS
    entries = sorted((tmp_path / "cache").glob("*.py"))
    assert len(entries) == 1
    # the cached file is the generated source, unchanged
    assert entries[0].read_text(encoding="utf-8") == generate_module(
        bgc.compile_model(model), model_sha256=sha1, source_file=model.name).source

    # a changed model file misses and yields the new values
    model.write_text(model.read_text(encoding="utf-8").replace("value: 16000", "value: 20000"), encoding="utf-8")
    m3, sha3, hit3 = load_generated(model)
    assert hit3 is False and sha3 != sha1
    assert dict(zip(m3.PARAMETERS, m3.PARAMETER_DEFAULTS))["ks"] == 20000.0
    assert load_generated(model)[2] is True
    # use_cache=False always regenerates
    assert load_generated(model, use_cache=False)[2] is False


def test_cache_regenerates_a_damaged_entry(tmp_path, monkeypatch):
    monkeypatch.setenv("BGC_CACHE_DIR", str(tmp_path / "cache"))
    model = tmp_path / "qc.yaml"
    model.write_bytes(QUARTER_CAR.read_bytes())
    load_generated(model)
    (entry,) = (tmp_path / "cache").glob("*.py")
    entry.write_text("raise RuntimeError('damaged')\n", encoding="utf-8")
    mod, _, hit = load_generated(model)
    assert hit is False and mod.MODEL == "quarter_car"
    assert load_generated(model)[2] is True


def test_cache_keeps_the_code_object_beside_the_module(tmp_path, monkeypatch):
    # the interpreter writes no .pyc when PYTHONDONTWRITEBYTECODE is set: bgc keeps its own
    monkeypatch.setenv("BGC_CACHE_DIR", str(tmp_path / "cache"))
    model = tmp_path / "qc.yaml"
    model.write_bytes(QUARTER_CAR.read_bytes())
    load_generated(model)
    (entry,) = (tmp_path / "cache").glob("*.py")
    (code_file,) = (tmp_path / "cache").glob("*.code")
    assert code_file.name == f"{entry.name}.{sys.implementation.cache_tag}.code"

    def no_compile(*args, **kwargs):
        raise AssertionError("compiled although the cached code object matches")

    monkeypatch.setattr(cache, "compile", no_compile, raising=False)
    mod, _, hit = load_generated(model)
    assert hit and mod.MODEL == "quarter_car" and mod.__file__ == str(entry)
    monkeypatch.undo()
    monkeypatch.setenv("BGC_CACHE_DIR", str(tmp_path / "cache"))
    # a code object made from other source is not used (keyed by the source's hash) ...
    entry.write_text(entry.read_text(encoding="utf-8").replace("MODEL = 'quarter_car'", "MODEL = 'edited'"),
                     encoding="utf-8")
    assert load_generated(model)[0].MODEL == "edited"
    # ... and a damaged one is compiled again and replaced
    code_file.write_bytes(code_file.read_bytes()[:40] + b"garbage")
    assert load_generated(model)[0].MODEL == "edited"
    assert cache.compiled_code(entry) is not None and b"garbage" not in code_file.read_bytes()


def test_cache_dir_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("BGC_CACHE_DIR", str(tmp_path / "a"))
    assert cache.cache_dir() == tmp_path / "a"
    monkeypatch.delenv("BGC_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert cache.cache_dir() == tmp_path / "xdg" / "bgc"


def test_vector_code_of_or_and_broadcasts_a_scalar_against_an_array():
    # a law `c*f if (b <= 0 or abs(x) > b) else 0`: b is a parameter (a float), x a signal over
    # the time grid; numpy.logical_or.reduce((scalar, array)) raised "inhomogeneous shape"
    from bgc.codegen.printer import vector_code
    b, x, c, f = sp.symbols("b x c f", real=True)
    law = sp.Piecewise((c * f, (b <= 0) | ((sp.Abs(x) > b) & (x < 2))), (0, True))
    text = vector_code(law)
    got = eval(text, {"numpy": np, "b": 0.5, "c": 2.0, "x": np.array([0.1, 1.0, 3.0]), "f": np.ones(3)})
    assert list(got) == [0.0, 2.0, 0.0]
