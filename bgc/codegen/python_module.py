"""StateEquations → a standalone Python module (numpy only, importable without bgc).

The module evaluates the sorted causal assignments (aliases folded away), which
keeps generated code linear in model size and every intermediate computed once.
The Jacobians (∂rhs/∂x and ∂(audit powers)/∂x) are sparse: their CSC pattern is
fixed here (JAC_INDPTR, JAC_INDICES) and jac_values evaluates the nonzero entries
in forward mode over the same assignments (reduce.forward_jacobian), so shared
subexpressions are computed once there too; jac() scatters them into a dense array
for small systems and standalone users. scipy.sparse is left to the simulator.

Repeated structure: a large model that is linear in its states (a chain of cells)
gets rhs = A·x + g(t, u, p), one sparse product with the constant Jacobian
(_affine_rhs, from LINEAR_MIN_STATES states): bench/chain_rhs.py measures it against
hand-written `A @ x` at 100 cells. Nonlinear models keep scalar straight-line code
rather than loops over identical cells: every assignment is a named bond or element
variable that results, the audit and the controllers read, and proving cells
identical after causality and substitution would be a pass of its own; scalar code
costs about 100 ns per assignment (3× hand `A @ x` per call at 100 cells before the
matrix form), and for stiff models the sparse Jacobian, not the right-hand side,
dominates.
"""
from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass

import sympy as sp

from .. import __version__
from ..elements import REGISTRY
from ..ir import ImplicitBlock, StateEquations
from ..passes.equations import state_description
from ..passes.reduce import item_free as _free, needed_items as _needed
from ..passes.units import unit_table
from ..naming import TIME, py_name, sym
from .printer import scalar_code, vector_code
from .tables import TABLE_HELPERS, table_source
from .header import input_parameter_lines

CODEGEN_VERSION = 2


@dataclass(frozen=True)
class GeneratedModule:
    name: str
    source: str
    sha256: str
    states: tuple[str, ...]
    inputs: tuple[str, ...]
    parameters: tuple[str, ...]


LITERAL_MAX = 256   # entries of a dict written as a literal; larger ones as one JSON string


def _constant(name: str, value: dict) -> str:
    """A dict of strings as a literal, or, when large, as one JSON string: compiling a dict
    display costs CPython about 100 bytes of memory per character (39 MB for the units of
    a 1 000-cell chain), a string constant almost nothing."""
    if len(value) <= LITERAL_MAX:
        return f"{name} = {value!r}"
    return f"{name} = json.loads({json.dumps(value, ensure_ascii=False)!r})"


def _describe_state(se: StateEquations, i: int) -> str:
    return state_description(se.equations, i)


def _comment_text(text: str) -> str:
    """One physical line of comment: no line breaks or other control characters."""
    return "".join(c if c.isprintable() else " " for c in str(text))


def _block_args(b: ImplicitBlock) -> list:
    return sorted(b.free_symbols, key=lambda x: x.name)


def _lines(items, printer, indent="    ", vector=False):
    out = []
    for a in items:
        if isinstance(a, ImplicitBlock):
            names = ", ".join(py_name(v.name) for v in a.variables) + ("," if len(a.variables) == 1 else "")
            args = ", ".join(py_name(x.name) for x in _block_args(a))
            if vector:
                out.append(f"{indent}{names} = _vectorise(_block{a.index}, ({args}{',' if len(_block_args(a)) == 1 else ''}), "
                           f"{len(a.variables)})")
            else:
                out.append(f"{indent}{names} = _block{a.index}({args})")
        else:
            out.append(f"{indent}{py_name(a.target.name)} = {printer(a.expr)}")
    return out


NEWTON = '''
def _newton(residual, jacobian, guess, args, where, tol=1e-12, maxit=60):
    """Damped Newton's method for one implicit block, warm-started from its last solution."""
    v = list(guess)
    r = residual(v, *args)
    norm = max(abs(x) for x in r)
    for _ in range(maxit):
        if norm == 0.0:
            break
        J = jacobian(v, *args)
        if len(v) == 1:
            dv = [r[0] / J[0][0]]
        else:
            dv = list(numpy.linalg.solve(numpy.array(J, dtype=float), numpy.array(r, dtype=float)))
        lam = 1.0
        while True:
            trial = [a - lam * d for a, d in zip(v, dv)]
            try:
                rt = residual(trial, *args)
                nt = max(abs(x) for x in rt)
            except (ValueError, ZeroDivisionError, OverflowError):
                nt = math.inf
            if nt <= norm or nt < 1e-300:
                break
            if max(abs(lam * d) for d in dv) <= tol * (1.0 + max(abs(a) for a in v)):
                break  # at the rounding floor: the step is negligible, accept it
            lam *= 0.5
            if lam < 1e-8:
                raise ArithmeticError(f"nonlinear algebraic loop through {where}: Newton line search failed "
                                      f"(residual {norm:.3g})")
        step = max(abs(lam * d) for d in dv)
        v, r, norm = trial, rt, nt
        if step <= tol * (1.0 + max(abs(a) for a in v)):
            break
    else:
        raise ArithmeticError(f"nonlinear algebraic loop through {where} did not converge (residual {norm:.3g})")
    guess[:] = v
    return v


def _vectorise(fn, args, n_out):
    """Evaluate a scalar block solver over arrays of arguments."""
    arrays = numpy.broadcast_arrays(*[numpy.asarray(a, dtype=float) for a in args])
    shape = arrays[0].shape if arrays else ()
    out = numpy.empty((n_out,) + shape)
    for idx in numpy.ndindex(*shape):
        out[(slice(None),) + idx] = fn(*[float(a[idx]) for a in arrays])
    return tuple(out)
'''


def _hybrid(se: StateEquations, states, inputs, params, unpack) -> list[str]:
    """Sampled controllers and events: functions of (t, x, u, p) the simulator calls."""
    eqs = se.equations
    alias = se.outputs
    out = ["", ""]
    ctrl = tuple((c.name, c.period, c.offset, tuple(t for t, _ in c.updates)) for c in eqs.controllers)
    evs = tuple((e.name, e.direction, tuple(t for t, _ in e.sets)) for e in eqs.events)
    out += [f"CONTROLLERS = {ctrl!r}", f"EVENTS = {evs!r}", ""]

    def function(name, doc, exprs):
        exprs = [sp.sympify(x).xreplace(alias) for x in exprs]
        roots = set().union(*[x.free_symbols for x in exprs]) if exprs else set()
        body = _needed(se.compact, roots)
        used = roots | set().union(*[_free(a) for a in body]) if body else roots
        lines = ["", "", f"def {name}(t, x, u, p):", f'    """{doc}"""']
        lines += unpack([v if sym(v) in used else "_" for v in states], "x")
        lines += unpack([v if sym(v) in used else "_" for v in inputs], "u")
        lines += unpack([v if sym(v) in used else "_" for v in params], "p")
        lines += _lines(body, scalar_code)
        lines.append("    return (" + ", ".join(scalar_code(x) for x in exprs) + ("," if len(exprs) == 1 else "") + ")")
        return lines

    for k, c in enumerate(eqs.controllers):
        out += function(f"update_{k}", f"Controller {c.name!r}: new values of {', '.join(ctrl[k][3])}.",
                        [e for _, e in c.updates])
    if eqs.events:
        out += function("event_guards", "Zero-crossing functions of the events, in EVENTS order.",
                        [e.condition for e in eqs.events])
        for k, e in enumerate(eqs.events):
            out += function(f"event_{k}", f"Event {e.name!r}: new values of {', '.join(evs[k][2])}.",
                            [v for _, v in e.sets])
    return out


def _block_functions(b: ImplicitBlock) -> list[str]:
    args = [py_name(x.name) for x in _block_args(b)]
    sig = ", ".join(["_v"] + args)
    names = ", ".join(py_name(v.name) for v in b.variables) + ("," if len(b.variables) == 1 else "")
    k = b.index
    out = ["", "", f"_block{k}_guess = [0.0] * {len(b.variables)}", "", "",
           f"def _block{k}_residual({sig}):", f"    {names} = _v",
           "    return [" + ", ".join(scalar_code(r) for r in b.residuals) + "]", "", "",
           f"def _block{k}_jacobian({sig}):", f"    {names} = _v",
           "    return [" + ", ".join("[" + ", ".join(scalar_code(x) for x in row) + "]" for row in b.jacobian) + "]",
           "", "",
           f"def _block{k}({', '.join(args)}):",
           f'    """Nonlinear algebraic loop through {b.origin}: solved for {", ".join(v.name for v in b.variables)}."""',
           f"    return _newton(_block{k}_residual, _block{k}_jacobian, _block{k}_guess, ({', '.join(args)}"
           f"{',' if len(args) == 1 else ''}), {b.origin!r})"]
    return out


LINEAR_MIN_STATES = 64   # from this many states a model linear in its states gets the matrix form


def _linear_in(expr, xdep: set) -> bool:
    """Whether expr is linear in the symbols of xdep (structurally: sums, and products with
    exactly one factor that depends on them). Conservative: False when unsure."""
    if not (expr.free_symbols & xdep):
        return True
    if expr.is_Symbol:
        return True
    if expr.is_Add:
        return all(_linear_in(a, xdep) for a in expr.args)
    if expr.is_Mul:
        dep = [a for a in expr.args if a.free_symbols & xdep]
        return len(dep) == 1 and _linear_in(dep[0], xdep)
    return False


def _affine_rhs(se, body, states, inputs, params, unpack) -> list[str] | None:
    """dx/dt = A(p)·x + g(t, u, p) for a model linear in its states, or None.

    Straight-line scalar code costs about 100 ns per assignment; for a large linear model
    (a chain of cells) one sparse product with the constant Jacobian is several times
    cheaper (bench/chain_rhs.py). A's values come from jac_values at x = 0 (they do not
    depend on x, u or t), computed once per parameter vector; g is the rhs with the states
    set to zero, which for such models keeps only the input terms.
    """
    if not se.has_jacobian or se.blocks or not se.jacobian:
        return None
    xdep = {sym(v) for v in states}
    for a in body:
        if a.expr.free_symbols & xdep:
            if not _linear_in(a.expr, xdep):
                return None
            xdep.add(a.target)
    if not all(_linear_in(r, xdep) for r in se.rates):
        return None
    # A must not depend on the inputs, t or discrete variables: then it is A(p)
    entries = [e for _, _, e in se.jacobian]
    roots = set().union(*[e.free_symbols for e in entries])
    jbody = _needed(se.jac_items, roots)
    reads = roots | set().union(*[_free(a) for a in jbody]) if jbody else roots
    targets = {a.target for a in jbody}
    if (reads - targets) - {sym(v) for v in params}:
        return None
    zero = {sym(v): sp.Integer(0) for v in states}
    g_items = []
    for a in body:
        e = a.expr.xreplace(zero)
        if e.is_Number:
            zero[a.target] = e
        else:
            g_items.append(type(a)(a.target, e, a.origin))
    g = [(i, r.xreplace(zero)) for i, r in enumerate(se.rates)]
    g = [(i, r) for i, r in g if r != 0]
    groots = set().union(*[r.free_symbols for _, r in g]) if g else set()
    gbody = _needed(g_items, groots)
    gused = groots | set().union(*[_free(a) for a in gbody]) if gbody else groots
    n = len(states)
    out = ["_A_VALUES = {}   # parameter vector -> values of the constant Jacobian", "", "",
           "def _a_values(p):",
           '    """Values of A = ∂(dx/dt)/∂x (constant: the model is linear in its states), per parameter vector."""',
           "    key = tuple(p)",
           "    v = _A_VALUES.get(key)",
           "    if v is None:",
           "        _A_VALUES.clear()",
           f"        v = _A_VALUES[key] = jac_values(0.0, [0.0] * {n}, [0.0] * len(INPUTS + DISCRETE), key)",
           "    return v", "", "",
           "def rhs(t, x, u, p):",
           '    """State derivatives dx/dt = A·x + g(t, u, p); x, u, p are sequences of floats in the orders above.',
           "",
           "    The model is linear in its states: A is the constant Jacobian (pattern JAC_INDPTR,",
           '    JAC_INDICES), g what the rates are with all states zero."""',
           "    x = numpy.asarray(x, dtype=float)",
           f"    _dx = numpy.bincount(_JAC_ROWS, _a_values(p) * x[_JAC_COLS], {n})"]
    out += unpack([v if sym(v) in gused else "_" for v in inputs], "u")
    out += unpack([v if sym(v) in gused else "_" for v in params], "p")
    out += _lines(gbody, scalar_code)
    for i, r in g:
        out.append(f"    _dx[{i}] += {scalar_code(r)}")
    out += ["    return _dx", "", ""]
    return out


LAZY_MIN_STATES = 2000   # from this many states the grid functions are compiled on first use

LAZY = '''

def _compiled(name, source):
    """Compile one of the functions kept as text below, replacing its stub in this module."""
    exec(compile(source, f"{__name__}.{name}", "exec"), globals())
    return globals()[name]
'''


def _lazy_functions(lines: list[str], names) -> list[str]:
    """The functions `names` (evaluated over a time grid, after the integration) as source
    text compiled on their first call, for large models: compiling Python costs CPython
    about 60 bytes of memory per character of source, and these functions are half of a
    large module; kept as text, importing the module for the integration does not pay
    for them. The text is the same code a small model gets inline."""
    out, k = [], 0
    while k < len(lines):
        line = lines[k]
        name = next((f for f in names if line.startswith(f"def {f}(")), None)
        if name is None:
            out.append(line)
            k += 1
            continue
        end = k + 1
        while end < len(lines) and (not lines[end] or lines[end].startswith(" ")):
            end += 1
        body = lines[k:end]
        while body and not body[-1]:
            body.pop()
        signature = line[len("def "):].rstrip(":")
        args = signature[signature.index("(") + 1:signature.rindex(")")]
        doc = body[1] if len(body) > 1 and body[1].lstrip().startswith('"""') else ""
        out += [f"_{name.upper()}_SOURCE = {chr(10).join(body) + chr(10)!r}", "", "",
                line, doc, f"    return _compiled({name!r}, _{name.upper()}_SOURCE)({args})", "", ""]
        k = end
    i = next(j for j, x in enumerate(out) if x.startswith("def _sign("))
    return out[:i] + LAZY.split("\n")[1:] + ["", ""] + out[i:]


def _values_list(exprs, indent="    ") -> list[str]:
    """`_v = [...]` over many lines, in chunks (one huge literal line is hard to read and diff)."""
    out = [f"{indent}_v = ["]
    for k in range(0, len(exprs), 8):
        out.append(f"{indent}    " + ", ".join(scalar_code(e) for e in exprs[k:k + 8]) + ",")
    out.append(f"{indent}]")
    return out


def _sparse_jacobian(name, const, entries, shape, se, states, inputs, params, unpack, doc) -> list[str]:
    """A Jacobian as its CSC pattern (constants), a function of its values and a dense wrapper.

    The entries read the compact targets and their derivative assignments (se.jac_items),
    so the function evaluates those first, each once."""
    order = sorted(range(len(entries)), key=lambda k: (entries[k][1], entries[k][0]))
    entries = [entries[k] for k in order if entries[k][2] != 0]
    indptr = [0] * (shape[1] + 1)
    for _, j, _ in entries:
        indptr[j + 1] += 1
    for j in range(shape[1]):
        indptr[j + 1] += indptr[j]
    exprs = [e for _, _, e in entries]
    roots = set().union(*[e.free_symbols for e in exprs]) if exprs else set()
    body = _needed(se.jac_items, roots)
    used = roots | set().union(*[_free(a) for a in body]) if body else roots
    out = [f"{const}_SHAPE = {tuple(shape)!r}",
           f"{const}_INDPTR = {tuple(indptr)!r}",
           f"{const}_INDICES = {tuple(i for i, _, _ in entries)!r}",
           f"_{const}_ROWS = numpy.array({const}_INDICES, dtype=numpy.intp)",
           f"_{const}_COLS = numpy.repeat(numpy.arange({shape[1]}), numpy.diff({const}_INDPTR))",
           "", "",
           f"def {name}_values(t, x, u, p):",
           f'    """{doc}: the nonzero entries in the CSC order of {const}_INDPTR, {const}_INDICES."""']
    out += unpack([v if sym(v) in used else "_" for v in states], "x")
    out += unpack([v if sym(v) in used else "_" for v in inputs], "u")
    out += unpack([v if sym(v) in used else "_" for v in params], "p")
    out += _lines(body, scalar_code)
    out += _values_list(exprs)
    out += ["    return numpy.array(_v, dtype=float)", "", "",
            f"def {name}(t, x, u, p):",
            f'    """{doc}: dense array {shape[0]} × {shape[1]}."""',
            f"    _J = numpy.zeros({const}_SHAPE)",
            f"    _J[_{const}_ROWS, _{const}_COLS] = {name}_values(t, x, u, p)",
            "    return _J", "", ""]
    return out


def generate_module(se: StateEquations, model_sha256: str = "", source_file: str = "") -> GeneratedModule:
    eqs = se.equations
    g = eqs.causal.graph
    states = tuple(s.name for s in eqs.states)
    model_inputs = tuple(i.name for i in g.inputs)
    discrete = tuple(str(d) for d in eqs.discrete)
    inputs = model_inputs + discrete  # the u vector: exogenous inputs, then discrete variables
    params = tuple(p.name for p in g.parameters)
    n = len(states)

    def unpack(names, vec, indent="    "):
        if not names:
            return []
        ids = ", ".join(py_name(x) for x in names)
        return [f"{indent}{ids}{',' if len(names) == 1 else ''} = {vec}"]

    # what the rhs needs: assignments the rates depend on, transitively
    body = _needed(se.compact, set().union(*[r.free_symbols for r in se.rates]) if se.rates else set())
    used = set().union(*[_free(a) for a in body], *[r.free_symbols for r in se.rates]) if (body or se.rates) else set()

    def used_names(names):
        return [x if sym(x) in used else "_" for x in names]

    units = unit_table(eqs)  # UDUNITS text of every variable's unit (declared or derived)
    out: list[str] = []
    # The header is comments, not a docstring: it quotes user text (descriptions, units,
    # file names), and a comment line cannot be broken out of.
    hdr = [
        f"Generated by bgc {__version__} from model {g.name!r}" + (f" ({source_file})" if source_file else "") + ".",
        "",
        "Do not edit: regenerate with `bgc export python MODEL -o FILE.py`.",
        "",
        "    dx/dt = rhs(t, x, u, p)      state derivatives",
        "    jac(t, x, u, p)              ∂rhs/∂x (dense, n × n)",
        "    jac_values(t, x, u, p)       ∂rhs/∂x, nonzero entries in the CSC pattern JAC_INDPTR, JAC_INDICES",
        "    signals(t, X, U, p)          every effort and flow over a time grid (X: n × m)",
        "",
        "State vector x:",
    ]
    for i, s in enumerate(states):
        hdr.append(f"    x[{i}]  {s:<20} {_describe_state(se, i)}")
    hdr += input_parameter_lines(g, eqs, model_inputs, discrete)
    hdr = ["# " + _comment_text(line) if line else "#" for line in hdr]
    hdr.append('"""Standalone model module generated by bgc; see the comments above."""')
    out += hdr
    out += ["import functools", "import json", "import math", "", "import numpy", "", f"MODEL = {g.name!r}", f"MODEL_SHA256 = {model_sha256!r}",
            f"BGC_VERSION = {__version__!r}", f"CODEGEN_VERSION = {CODEGEN_VERSION}",
            f"STATES = {states!r}",
            f"STATE_DESCRIPTIONS = {tuple(_describe_state(se, i) for i in range(n))!r}",
            f"INITIAL = {tuple(eqs.initial) if eqs.initial else tuple(0.0 for _ in states)!r}", f"INPUTS = {model_inputs!r}",
            f"DISCRETE = {discrete!r}", f"DISCRETE_INITIAL = {tuple(eqs.discrete_initial)!r}",
            f"PARAMETERS = {params!r}",
            f"PARAMETER_DEFAULTS = {tuple(p.value for p in g.parameters)!r}",
            f"PARAMETER_UNITS = {tuple(units.text(p.name) for p in g.parameters)!r}",
            f"INPUT_DEFAULTS = {tuple(i.default for i in g.inputs)!r}",
            f"DISCRETE_UNITS = {tuple(units.text(n) for n in discrete)!r}",
            f"INPUT_UNITS = {tuple(units.text(i.name) for i in g.inputs)!r}",
            _constant("ELEMENT_KINDS", dict((e.name, e.kind) for e in g.elements)),
            f"BOND_NAMES = {tuple(b.name for b in g.bonds)!r}",
            _constant("UNITS", dict(sorted(units.texts().items()))),
            f"SENSORS = {dict((e.name, REGISTRY[e.kind].measures) for e in g.elements if REGISTRY[e.kind].measures)!r}",
            "", "",
            f"HAS_JACOBIAN = {se.has_jacobian!r}",
            "", "",
            "def _sign(v):",
            "    return float(v > 0) - float(v < 0)",
            ""]
    if eqs.tables:
        out += TABLE_HELPERS.split("\n")
        for k, data in enumerate(eqs.tables):
            out += [""] + table_source(k, data)
        out.append("")
    if se.blocks:
        out += NEWTON.split("\n")
        for b in se.blocks:
            out += _block_functions(b)
    out += ["", ""]
    # rhs
    affine = _affine_rhs(se, body, states, inputs, params, unpack) if n >= LINEAR_MIN_STATES else None
    out.append(f"LINEAR = {affine is not None!r}")
    out += ["", ""]
    if affine is not None:
        out += affine
    else:
        out.append("def rhs(t, x, u, p):")
        out.append('    """State derivatives dx/dt; x, u, p are sequences of floats in the orders above."""')
        out += unpack(used_names(states), "x")
        out += unpack(used_names(inputs), "u")
        out += unpack(used_names(params), "p")
        out += _lines(body, scalar_code)
        out.append("    return numpy.array([" + ", ".join(scalar_code(r) for r in se.rates) + "])")
        out += ["", ""]
    # jacobian: sparse, pattern fixed here (CSC order), values by jac_values; jac is dense
    out += _sparse_jacobian("jac", "JAC", se.jacobian, (n, n), se, states, inputs, params, unpack,
                            "∂(dx/dt)/∂x, derived symbolically" if se.has_jacobian else
                            "∂(dx/dt)/∂x (not available: implicit blocks; solvers estimate it)")
    # signals, vectorised
    all_vars = [a.target.name for a in eqs.assignments]   # Symbols: .name is str() without the printer
    out.append(f"SIGNALS = {tuple(all_vars)!r}")
    out += ["", ""]
    out.append("def signals(t, _X, _U, p):")
    out.append('    """Every bond and element variable over a time grid: dict name -> array (m,)."""')
    out.append("    t = numpy.asarray(t, dtype=float)")
    out.append("    _X = numpy.asarray(_X, dtype=float).reshape(%d, -1)" % n if n else
               "    _X = numpy.zeros((0, numpy.size(t)))")
    if inputs:
        out.append("    _U = numpy.asarray(_U, dtype=float).reshape(%d, -1)" % len(inputs))
    out += unpack(states, "_X") if states else []
    out += unpack(inputs, "_U") if inputs else []
    out += unpack(params, "p") if params else []
    out.append("    _full = numpy.ones_like(t)")
    sig_lines = _lines(se.compact, vector_code, vector=True)
    out += sig_lines
    # one tuple in SIGNALS order rather than a statement per signal: a third of the text
    values = [vector_code(se.outputs[a.target]) if a.target in se.outputs else py_name(a.target.name)
              for a in eqs.assignments]
    out.append("    _values = (")
    for k in range(0, len(values), 8):
        out.append("        " + ", ".join(values[k:k + 8]) + ",")
    out.append("    )")
    out.append("    return {_name: _full * _value for _name, _value in zip(SIGNALS, _values)}")
    out += ["", ""]
    # energy audit
    out.append(f"ENERGIES = {tuple(n for n, _ in eqs.energies)!r}")
    out.append(f"SOURCES = {tuple(n for n, _ in eqs.supplied)!r}")
    out.append(f"DISSIPATORS = {tuple(n for n, _ in eqs.dissipated)!r}")
    # audit terms other than storage, supply and dissipation (only where the model has them):
    # power leaving the true bond graph into pseudo parts, and modulated storages
    if eqs.transfers:
        out.append(f"AUDIT_TRANSFERS = {tuple(eqs.transfers)!r}")
    if eqs.pseudo_fed:
        out.append(f"AUDIT_FED = {tuple(eqs.pseudo_fed)!r}")
    if eqs.pseudo_elements:
        out.append(f"AUDIT_PSEUDO = {tuple(eqs.pseudo_elements)!r}")
    if eqs.modulated:
        out.append(f"AUDIT_MODULATED = {tuple(eqs.modulated)!r}")
    out += ["", ""]
    out.append("def energies(t, _X, _U, p):")
    out.append('    """Stored energy of each integral C and I element: dict name -> array (m,)."""')
    out.append("    t = numpy.asarray(t, dtype=float)")
    out.append("    _X = numpy.asarray(_X, dtype=float).reshape(%d, -1)" % n if n else
               "    _X = numpy.zeros((0, numpy.size(t)))")
    # a storage law may read an input (a clutch compliance following its pedal)
    e_used = set().union(*[e.free_symbols for _, e in se.energies]) if se.energies else set()
    e_inputs = [v if sym(v) in e_used else "_" for v in inputs]
    if any(v != "_" for v in e_inputs):
        out.append("    _U = numpy.asarray(_U, dtype=float).reshape(%d, -1)" % len(inputs))
    out += unpack(states, "_X") if states else []
    out += unpack(e_inputs, "_U") if any(v != "_" for v in e_inputs) else []
    out += unpack(params, "p") if params else []
    out.append("    _full = numpy.ones_like(t)")
    out.append("    return {")
    for name, e in se.energies:
        out.append(f"        {name!r}: _full * ({vector_code(e)}),")
    out.append("    }")
    out += ["", ""]
    # audit powers (scalar, for quadrature alongside the states)
    alias = se.outputs
    pw_sup = sp.Add(*[e.xreplace(alias) for _, e in eqs.supplied]) if eqs.supplied else sp.Integer(0)
    pw_dis = sp.Add(*[e.xreplace(alias) for _, e in eqs.dissipated]) if eqs.dissipated else sp.Integer(0)
    abody = _needed(se.compact, set(pw_sup.free_symbols | pw_dis.free_symbols))
    aused = set().union(pw_sup.free_symbols, pw_dis.free_symbols, *[_free(a) for a in abody])
    # per-element powers over a grid, for recording
    pw_items = [(n, e.xreplace(alias)) for n, e in list(eqs.supplied) + list(eqs.dissipated)]
    pbody = _needed(se.compact, set().union(*[e.free_symbols for _, e in pw_items]) if pw_items else set())
    out.append("def powers(t, _X, _U, p):")
    out.append('    """Power supplied by each source and lost in each dissipating element: dict name -> array (m,)."""')
    out.append("    t = numpy.asarray(t, dtype=float)")
    out.append("    _X = numpy.asarray(_X, dtype=float).reshape(%d, -1)" % n if n else
               "    _X = numpy.zeros((0, numpy.size(t)))")
    if inputs:
        out.append("    _U = numpy.asarray(_U, dtype=float).reshape(%d, -1)" % len(inputs))
    out += unpack(states, "_X") if states else []
    out += unpack(inputs, "_U") if inputs else []
    out += unpack(params, "p") if params else []
    out.append("    _full = numpy.ones_like(t)")
    out += _lines(pbody, vector_code, vector=True)
    out.append("    return {")
    for name, e in pw_items:
        out.append(f"        {name!r}: _full * ({vector_code(e)}),")
    out.append("    }")
    out += ["", ""]
    # ∂(audit powers)/∂x, so that implicit solvers see the audit integrals' true coupling
    if se.has_jacobian and not se.blocks:
        out += _sparse_jacobian("audit_jac", "AUDIT_JAC", se.audit_jacobian, (2, n), se, states, inputs, params,
                                unpack, "∂(supplied, dissipated power)/∂x")
    out.append("def audit_powers(t, x, u, p):")
    out.append('    """(total power supplied by sources, total power dissipated by R elements)."""')
    out += unpack([x if sym(x) in aused else "_" for x in states], "x")
    out += unpack([x if sym(x) in aused else "_" for x in inputs], "u")
    out += unpack([x if sym(x) in aused else "_" for x in params], "p")
    out += _lines(abody, scalar_code)
    out.append(f"    return ({scalar_code(pw_sup)}, {scalar_code(pw_dis)})")
    out.append("")
    out += _hybrid(se, states, inputs, params, unpack)
    out.append("")
    if n >= LAZY_MIN_STATES:
        out = _lazy_functions(out, ("signals", "energies", "powers"))
    source = "\n".join(out)
    digest = hashlib.sha256(source.encode()).hexdigest()
    return GeneratedModule(g.name, source, digest, states, inputs, params)
