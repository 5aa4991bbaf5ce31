"""StateEquations → one self-contained C99 source and header (libm only).

The C mirrors the generated Python module (bgc.codegen.python_module): the same
vectors in the same order, the same sorted causal assignments, and the same damped
Newton iteration for implicit blocks. Every function has the signature

    int NAME_fn(double t, const double *x, const double *u, const double *p,
                double *ws, double *out);

and returns 0, or 1 when an implicit block's Newton iteration failed. `ws` is the
caller's workspace (NAME_N_WORK doubles, zeroed by NAME_init_work): the warm-start
guesses of the implicit blocks, so that the code is reentrant (several FMU
instances, several threads). Common subexpressions are shared with sympy.cse.
"""
from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass

import sympy as sp

from .. import __version__
from ..ir import Assignment, ImplicitBlock, StateEquations
from ..naming import TIME, sym
from ..passes.equations import state_description
from ..passes.reduce import item_free as _free, needed_items as _needed
from ..passes.units import unit_table
from .c_printer import c_code, c_name
from .header import input_parameter_lines

C_CODEGEN_VERSION = 1


@dataclass(frozen=True)
class GeneratedC:
    name: str            # C prefix of every symbol (the model name as an identifier)
    source: str          # NAME.c
    header: str          # NAME.h
    sha256: str          # of header + source
    states: tuple[str, ...]
    inputs: tuple[str, ...]      # the u vector: model inputs, then discrete variables
    parameters: tuple[str, ...]
    declarations: str = ""       # the function prototypes (for cffi's cdef)
    counts: tuple = ()           # (name, value) of the header's NAME_<name> counts
    jac_colptr: tuple[int, ...] = ()
    jac_rowind: tuple[int, ...] = ()
    ctrl_targets: tuple = ()     # per controller: indices into [x; u] of its targets
    event_targets: tuple = ()    # per event: indices into [x; u] of its targets


def c_prefix(model_name: str) -> str:
    ident = re.sub(r"[^A-Za-z0-9_]", "_", model_name)
    if not ident or not ident[0].isalpha():
        ident = "m_" + ident
    return ident


def _comment(text) -> str:
    """Text safe inside a C block comment: printable, no comment terminator."""
    s = "".join(c if c.isprintable() else " " for c in str(text))
    return s.replace("*/", "* /").replace("/*", "/ *")


def _cstr(text) -> str:
    """A C string literal (ASCII; other characters as octal escapes of their UTF-8 bytes)."""
    out = []
    for b in str(text).encode("utf-8"):
        c = chr(b)
        if c in '"\\':
            out.append("\\" + c)
        elif 32 <= b < 127 and c != "?":  # '?' escaped: no trigraphs
            out.append(c)
        else:
            out.append(f"\\{b:03o}")
    return '"' + "".join(out) + '"'


def _num(v: float) -> str:
    v = float(v)
    if v != v:
        return "NAN"
    if v in (float("inf"), float("-inf")):
        return "INFINITY" if v > 0 else "-INFINITY"
    return repr(v)


def _array(ctype: str, name: str, values, fmt=str) -> str:
    vals = [fmt(v) for v in values]
    # C99 has no empty arrays: pad with one unused element (the counts give the true size)
    body = ", ".join(vals) if vals else "0"
    return f"const {ctype} {name}[] = {{{body}}};"


# ------------------------------------------------------------------ emission with CSE
class _Emitter:
    """Prints a sequence of compact items and final outputs as C statements, with
    common subexpressions (sympy.cse) defined just before their first use."""

    def __init__(self, prefix: str, blocks_offset: dict):
        self.prefix = prefix
        self.offset = blocks_offset

    def lines(self, items, outputs, indent="    ") -> list[str]:
        assigns = [a for a in items if isinstance(a, Assignment)]
        exprs = [a.expr for a in assigns] + [e for _, e in outputs]
        try:
            repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("_cse"), order="none")
        except Exception:  # cse cannot always rewrite piecewise conditions: print as is
            repl, reduced = [], exprs
        pending = dict(repl)
        order = {s: k for k, (s, _) in enumerate(repl)}
        done: set = set()
        out: list[str] = []

        def need(expr):
            for s in sorted(expr.free_symbols & pending.keys(), key=order.__getitem__):
                if s in done:
                    continue
                need(pending[s])
                done.add(s)
                out.append(f"{indent}const double {s.name} = {c_code(pending[s])};")

        k = 0
        for a in items:
            if isinstance(a, ImplicitBlock):
                out += self.block_call(a, indent)
                continue
            e = reduced[k]
            k += 1
            need(e)
            out.append(f"{indent}const double {c_name(a.target.name)} = {c_code(e)};")
        for (lhs, _), e in zip(outputs, reduced[k:]):
            need(e)
            out.append(f"{indent}{lhs} = {c_code(e)};")
        return out

    def block_call(self, b: ImplicitBlock, indent) -> list[str]:
        args = _block_args(b)
        k = b.index
        out = [f"{indent}double _b{k}[{len(b.variables)}];",
               f"{indent}const double _a{k}[] = {{{', '.join(c_name(a.name) for a in args) or '0.0'}}};",
               f"{indent}if (bgc_newton({len(b.variables)}, {self.prefix}_block{k}_residual, "
               f"{self.prefix}_block{k}_jacobian, _ws + {self.offset[k]}, _a{k}, _b{k})) return 1;"]
        out += [f"{indent}const double {c_name(v.name)} = _b{k}[{i}]; (void){c_name(v.name)};"
                for i, v in enumerate(b.variables)]
        return out


def _block_args(b: ImplicitBlock) -> list:
    return sorted(b.free_symbols, key=lambda x: x.name)


NEWTON_C = r"""
typedef void (*bgc_block_fn)(const double *v, const double *a, double *out);

static double bgc_maxabs(int m, const double *v)
{
    double s = 0.0;
    for (int i = 0; i < m; ++i) {
        double a = fabs(v[i]);
        if (!(a <= s)) s = a;   /* NaN propagates */
    }
    return s;
}

/* Solve A z = b (A row-major m x m, overwritten) by Gaussian elimination with
   partial pivoting; z overwrites b. Returns 1 when A is singular. */
static int bgc_solve(int m, double *A, double *b)
{
    for (int c = 0; c < m; ++c) {
        int piv = c;
        for (int r = c + 1; r < m; ++r)
            if (fabs(A[r * m + c]) > fabs(A[piv * m + c])) piv = r;
        if (A[piv * m + c] == 0.0) return 1;
        if (piv != c) {
            for (int j = 0; j < m; ++j) {
                double s = A[c * m + j]; A[c * m + j] = A[piv * m + j]; A[piv * m + j] = s;
            }
            double s = b[c]; b[c] = b[piv]; b[piv] = s;
        }
        for (int r = c + 1; r < m; ++r) {
            double f = A[r * m + c] / A[c * m + c];
            if (f == 0.0) continue;
            for (int j = c; j < m; ++j) A[r * m + j] -= f * A[c * m + j];
            b[r] -= f * b[c];
        }
    }
    for (int c = m - 1; c >= 0; --c) {
        double s = b[c];
        for (int j = c + 1; j < m; ++j) s -= A[c * m + j] * b[j];
        b[c] = s / A[c * m + c];
    }
    return 0;
}

/* Damped Newton's method for one implicit block, warm-started from guess (updated on
   success), as in the Python module: tolerance 1e-12 on the step, at most 60 steps,
   step halving while the residual grows. Returns 0, or 1 on failure. */
static int bgc_newton(int m, bgc_block_fn residual, bgc_block_fn jacobian, double *guess,
                      const double *a, double *v)
{
    const double tol = 1e-12;
    double r[m], rt[m], dv[m], trial[m], J[m * m];
    for (int i = 0; i < m; ++i) v[i] = guess[i];
    residual(v, a, r);
    double norm = bgc_maxabs(m, r);
    if (!isfinite(norm)) return 1;
    int converged = 0;
    for (int it = 0; it < 60; ++it) {
        if (norm == 0.0) { converged = 1; break; }
        jacobian(v, a, J);
        for (int i = 0; i < m; ++i) dv[i] = r[i];
        if (m == 1) dv[0] = r[0] / J[0];
        else if (bgc_solve(m, J, dv)) return 1;
        double lam = 1.0, nt;
        for (;;) {
            for (int i = 0; i < m; ++i) trial[i] = v[i] - lam * dv[i];
            residual(trial, a, rt);
            nt = bgc_maxabs(m, rt);
            if (!isfinite(nt)) nt = INFINITY;
            if (nt <= norm || nt < 1e-300) break;
            double st = 0.0;
            for (int i = 0; i < m; ++i) st = fmax(st, fabs(lam * dv[i]));
            if (st <= tol * (1.0 + bgc_maxabs(m, v))) break;  /* at the rounding floor */
            lam *= 0.5;
            if (lam < 1e-8) return 1;
        }
        double step = 0.0;
        for (int i = 0; i < m; ++i) step = fmax(step, fabs(lam * dv[i]));
        for (int i = 0; i < m; ++i) { v[i] = trial[i]; r[i] = rt[i]; }
        norm = nt;
        if (step <= tol * (1.0 + bgc_maxabs(m, v))) { converged = 1; break; }
    }
    if (!converged) return 1;
    for (int i = 0; i < m; ++i) guess[i] = v[i];
    return 0;
}
"""

HELPERS_C = r"""
static double bgc_sign(double v) { return (double)(v > 0) - (double)(v < 0); }

static double bgc_heaviside(double v, double h0) { return v > 0 ? 1.0 : (v < 0 ? 0.0 : h0); }
"""

TABLE_ROUTINES_C = {
    "bgc_seg": r"""
/* Index i with xs[i] <= x < xs[i+1], clamped to the table (n points). */
static int bgc_seg(const double *xs, int n, double x)
{
    int lo = 0, hi = n - 2;
    while (lo < hi) {
        int mid = (lo + hi + 1) / 2;
        if (xs[mid] <= x) lo = mid; else hi = mid - 1;
    }
    return lo;
}""",
    "bgc_interp1": r"""
static double bgc_interp1(const double *xs, const double *ys, int n, double x)
{
    if (x <= xs[0]) return ys[0];
    if (x >= xs[n - 1]) return ys[n - 1];
    int i = bgc_seg(xs, n, x);
    return ys[i] + (ys[i + 1] - ys[i]) * (x - xs[i]) / (xs[i + 1] - xs[i]);
}""",
    "bgc_slope1": r"""
static double bgc_slope1(const double *xs, const double *ys, int n, double x)
{
    if (x < xs[0] || x > xs[n - 1]) return 0.0;
    int i = bgc_seg(xs, n, fmin(x, xs[n - 1]));
    return (ys[i + 1] - ys[i]) / (xs[i + 1] - xs[i]);
}""",
    "bgc_interp2": r"""
/* Bilinear interpolation of z (nx x ny, row-major) at (x, y), clamped; d = 1 or 2 gives
   the derivative by x or y. */
static double bgc_interp2(const double *xs, int nx, const double *ys, int ny, const double *z,
                          double x, double y, int d)
{
    double cx = fmin(fmax(x, xs[0]), xs[nx - 1]), cy = fmin(fmax(y, ys[0]), ys[ny - 1]);
    int i = bgc_seg(xs, nx, cx), j = bgc_seg(ys, ny, cy);
    double hx = xs[i + 1] - xs[i], hy = ys[j + 1] - ys[j];
    double a = (cx - xs[i]) / hx, b = (cy - ys[j]) / hy;
    double z00 = z[i * ny + j], z01 = z[i * ny + j + 1], z10 = z[(i + 1) * ny + j], z11 = z[(i + 1) * ny + j + 1];
    if (d == 1) return cx != x ? 0.0 : ((z10 - z00) * (1 - b) + (z11 - z01) * b) / hx;
    if (d == 2) return cy != y ? 0.0 : ((z01 - z00) * (1 - a) + (z11 - z10) * a) / hy;
    return z00 * (1 - a) * (1 - b) + z10 * a * (1 - b) + z01 * (1 - a) * b + z11 * a * b;
}""",
}


def _table_c(k: int, data) -> list[str]:
    kind = data[0]
    if kind == "1d":
        _, xs, ys = data
        n = len(xs)
        return [f"static const double bgc_T{k}x[] = {{{', '.join(_num(v) for v in xs)}}};",
                f"static const double bgc_T{k}y[] = {{{', '.join(_num(v) for v in ys)}}};",
                f"static double bgc_table{k}(double x) {{ return bgc_interp1(bgc_T{k}x, bgc_T{k}y, {n}, x); }}",
                f"static double bgc_dtable{k}(double x) {{ return bgc_slope1(bgc_T{k}x, bgc_T{k}y, {n}, x); }}"]
    _, xs, ys, z = data
    flat = [v for row in z for v in row]
    return [f"static const double bgc_T{k}x[] = {{{', '.join(_num(v) for v in xs)}}};",
            f"static const double bgc_T{k}y[] = {{{', '.join(_num(v) for v in ys)}}};",
            f"static const double bgc_T{k}z[] = {{{', '.join(_num(v) for v in flat)}}};",
            f"static double bgc_table{k}(double x, double y, int d) "
            f"{{ return bgc_interp2(bgc_T{k}x, {len(xs)}, bgc_T{k}y, {len(ys)}, bgc_T{k}z, x, y, d); }}"]


def _used_tables(text: str) -> tuple[set, set]:
    return ({int(m) for m in re.findall(r"\bbgc_table(\d+)\(", text)},
            {int(m) for m in re.findall(r"\bbgc_dtable(\d+)\(", text)})


# ------------------------------------------------------------------ the generator
def audit_jacobian_rows(se: StateEquations, states) -> list[list[tuple[int, sp.Expr]]]:
    """∂(supplied power)/∂x and ∂(dissipated power)/∂x as sparse rows, as the Python
    module computes them (only what the power terms use is substituted)."""
    from ..passes.reduce import fast_diff
    eqs = se.equations
    alias = se.outputs
    roots = set().union(*[e.xreplace(alias).free_symbols for _, e in list(eqs.supplied) + list(eqs.dissipated)])
    full: dict = {}
    for a in _needed(se.compact, roots):
        full[a.target] = a.expr.xreplace(full) if full else a.expr
    index = {sym(x): j for j, x in enumerate(states)}
    rows = []
    for terms in (eqs.supplied, eqs.dissipated):
        acc: dict = {}
        for _, e in terms:
            pf = e.xreplace(alias).xreplace(full)
            for x in pf.free_symbols & index.keys():
                acc[index[x]] = acc.get(index[x], 0) + fast_diff(pf, x)
        rows.append(sorted(acc.items()))
    return rows


def _jac_body(se: StateEquations, exprs) -> list:
    """The assignments Jacobian entries read: compact targets and their derivative
    temporaries (se.jac_items, forward mode), in order; none when the entries are closed."""
    roots = set().union(*[sp.sympify(e).free_symbols for e in exprs]) if exprs else set()
    return _needed(se.jac_items, roots) if se.jac_items else []


def generate_c(se: StateEquations, model_sha256: str = "", source_file: str = "") -> GeneratedC:
    eqs = se.equations
    g = eqs.causal.graph
    P = c_prefix(g.name)
    states = tuple(str(s) for s in eqs.states)
    model_inputs = tuple(i.name for i in g.inputs)
    discrete = tuple(str(d) for d in eqs.discrete)
    inputs = model_inputs + discrete
    params = tuple(p.name for p in g.parameters)
    n, nu, npar = len(states), len(inputs), len(params)
    alias = se.outputs
    units = unit_table(eqs).texts()
    index_xu = {s: i for i, s in enumerate(states)} | {s: n + i for i, s in enumerate(inputs)}

    offsets, nwork = {}, 0
    for b in se.blocks:
        offsets[b.index] = nwork
        nwork += len(b.variables)
    em = _Emitter(P, offsets)

    def function(name: str, doc: str, exprs, out="_out", use_alias=False, items=None) -> list[str]:
        exprs = [sp.sympify(e) for e in exprs]
        if use_alias:
            exprs = [e.xreplace(alias) for e in exprs]
        roots = set().union(*[e.free_symbols for e in exprs]) if exprs else set()
        body = _needed(se.compact, roots) if items is None else items
        used = roots | (set().union(*[_free(a) for a in body]) if body else set())
        lines = ["", f"/* {_comment(doc)} */",
                 f"int {P}_{name}(double t, const double *x, const double *u, const double *p, double *_ws, double *{out})",
                 "{", "    (void)t; (void)x; (void)u; (void)p; (void)_ws;"]
        for vec, names in (("x", states), ("u", inputs), ("p", params)):
            for i, v in enumerate(names):
                if sym(v) in used:
                    lines.append(f"    const double {c_name(v)} = {vec}[{i}];")
        lines += em.lines(body, [(f"{out}[{i}]", e) for i, e in enumerate(exprs)])
        if not exprs:
            lines.append(f"    (void){out};")
        lines += ["    return 0;", "}"]
        return lines

    # ---------------------------------------------------------------- functions
    funcs: list[str] = []
    rates_roots = set().union(*[r.free_symbols for r in se.rates]) if se.rates else set()
    funcs += function("rhs", "State derivatives dx/dt (out: n).", se.rates, out="_dx",
                      items=_needed(se.compact, rates_roots))
    # Jacobian in compressed sparse column form: entries sorted by column, then row
    jac = sorted(se.jacobian, key=lambda e: (e[1], e[0]))
    colptr = [0] * (n + 1)
    for _, j, _ in jac:
        colptr[j + 1] += 1
    for j in range(n):
        colptr[j + 1] += colptr[j]
    rowind = [i for i, _, _ in jac]
    funcs += function("jac", "Jacobian d(dx/dt)/dx: the nonzero values in CSC order (out: JAC_NNZ); "
                             "pattern in JAC_COLPTR and JAC_ROWIND"
                      + ("." if se.has_jacobian else " (not available: implicit blocks; estimate it numerically)."),
                      [e for _, _, e in jac], out="_jv", items=_jac_body(se, [e for _, _, e in jac]))
    signal_names = [str(a.target) for a in eqs.assignments]
    signal_exprs = [alias.get(a.target, a.target) for a in eqs.assignments]
    funcs += function("signals", "Every bond and element variable, in SIGNAL_NAMES order (out: N_SIGNALS).",
                      signal_exprs)
    funcs += function("energies", "Stored energy of each integral C and I element (out: N_ENERGIES).",
                      [e for _, e in se.energies])
    pw_items = [(nm, e) for nm, e in list(eqs.supplied) + list(eqs.dissipated)]
    funcs += function("powers", "Power supplied by each source, then lost in each dissipator "
                                "(out: N_SOURCES + N_DISSIPATORS).", [e for _, e in pw_items], use_alias=True)
    pw_sup = sp.Add(*[e for _, e in eqs.supplied]) if eqs.supplied else sp.Integer(0)
    pw_dis = sp.Add(*[e for _, e in eqs.dissipated]) if eqs.dissipated else sp.Integer(0)
    funcs += function("audit_powers", "(total power supplied by sources, total power dissipated) (out: 2).",
                      [pw_sup, pw_dis], use_alias=True)
    has_audit_jac = not se.blocks
    if has_audit_jac:
        dense = [sp.Integer(0)] * (2 * n)
        if se.has_jacobian:  # forward mode over the sorted assignments, as for the state Jacobian
            for i, j, e in se.audit_jacobian:
                dense[i * n + j] = e
        else:
            for i, r in enumerate(audit_jacobian_rows(se, states)):
                for j, e in r:
                    dense[i * n + j] = e
        funcs += function("audit_jac", "d(supplied, dissipated power)/dx, row-major (out: 2 n).", dense,
                          items=_jac_body(se, dense))
    ctrl_targets = []
    for k, c in enumerate(eqs.controllers):
        ctrl_targets.append([index_xu[t] for t, _ in c.updates])
        funcs += function(f"update_{k}", f"Controller {c.name!r}: new values of "
                                         f"{', '.join(t for t, _ in c.updates)}.", [e for _, e in c.updates],
                          use_alias=True)
    ev_targets = []
    funcs += function("event_guards", "Zero-crossing functions of the events (out: N_EVENTS).",
                      [e.condition for e in eqs.events], use_alias=True)
    for k, e in enumerate(eqs.events):
        ev_targets.append([index_xu[t] for t, _ in e.sets])
        funcs += function(f"event_{k}", f"Event {e.name!r}: new values of {', '.join(t for t, _ in e.sets)}.",
                          [v for _, v in e.sets], use_alias=True)

    # dispatchers, so that a caller (FMU wrapper, solver binding) needs no per-model names
    disp = ["", "/* Controller k's new values (out: CTRL_COUNT[k], for the targets CTRL_TARGETS[CTRL_START[k]...]). */",
            f"int {P}_update(int k, double t, const double *x, const double *u, const double *p, double *_ws, double *_out)",
            "{", "    switch (k) {"]
    disp += [f"    case {k}: return {P}_update_{k}(t, x, u, p, _ws, _out);" for k in range(len(eqs.controllers))]
    disp += ["    default: (void)t; (void)x; (void)u; (void)p; (void)_ws; (void)_out; return 1;", "    }", "}",
             "", "/* Event k's new values (out: EVENT_COUNT[k], for the targets EVENT_TARGETS[EVENT_START[k]...]). */",
             f"int {P}_event(int k, double t, const double *x, const double *u, const double *p, double *_ws, double *_out)",
             "{", "    switch (k) {"]
    disp += [f"    case {k}: return {P}_event_{k}(t, x, u, p, _ws, _out);" for k in range(len(eqs.events))]
    disp += ["    default: (void)t; (void)x; (void)u; (void)p; (void)_ws; (void)_out; return 1;", "    }", "}",
             "", "/* Zero the workspace (the implicit blocks' Newton guesses). */",
             f"void {P}_init_work(double *ws)", "{",
             f"    for (int i = 0; i < {max(nwork, 1)}; ++i) ws[i] = 0.0;", "}"]
    funcs += disp

    # ---------------------------------------------------------------- block routines
    blocks: list[str] = []
    for b in se.blocks:
        args = _block_args(b)
        for kind, exprs in (("residual", list(b.residuals)), ("jacobian", [e for row in b.jacobian for e in row])):
            used = set().union(*[sp.sympify(e).free_symbols for e in exprs]) if exprs else set()
            blocks += ["", f"static void {P}_block{b.index}_{kind}(const double *_v, const double *_a, double *_r)",
                       "{", "    (void)_v; (void)_a;"]
            blocks += [f"    const double {c_name(v.name)} = _v[{i}];" for i, v in enumerate(b.variables) if v in used]
            blocks += [f"    const double {c_name(a.name)} = _a[{i}];" for i, a in enumerate(args) if a in used]
            blocks += [f"    _r[{i}] = {c_code(sp.sympify(e))};" for i, e in enumerate(exprs)]
            blocks.append("}")

    body_text = "\n".join(funcs + blocks)
    used1, usedd = _used_tables(body_text)
    tables: list[str] = []
    for k, data in enumerate(eqs.tables):
        lines = _table_c(k, data)
        keep = [ln for ln in lines if "static double" not in ln
                or (f"bgc_table{k}(" in ln and k in used1) or (f"bgc_dtable{k}(" in ln and k in usedd)]
        if len(keep) > len(lines) - (2 if data[0] == "1d" else 1):
            tables += [""] + keep
    table_text = "\n".join(tables)
    routines = [name for name in ("bgc_interp1", "bgc_slope1", "bgc_interp2") if name + "(" in table_text]
    if routines:
        routines.insert(0, "bgc_seg")
    tables = [ln for r in routines for ln in TABLE_ROUTINES_C[r].split("\n")] + tables
    helpers = []
    if "bgc_sign(" in body_text:
        helpers.append(HELPERS_C.strip("\n").split("\n")[0])
    if "bgc_heaviside(" in body_text:
        helpers.append(HELPERS_C.strip("\n").split("\n")[-1])

    # ---------------------------------------------------------------- data tables
    describe = [state_description(eqs, i) for i in range(n)]
    initial = tuple(eqs.initial) if eqs.initial else tuple(0.0 for _ in states)
    disc_units = [units.get(nm, "") for nm in discrete]
    disc_desc = [(next((d.description for d in g.discrete if d.name == nm), None) or "discrete variable")
                 for nm in discrete]
    data = [
        _array("char *const", f"{P}_STATE_NAMES", states, _cstr),
        _array("char *const", f"{P}_STATE_UNITS", [units.get(s, "") or "" for s in states], _cstr),
        _array("char *const", f"{P}_STATE_DESCRIPTIONS", describe, _cstr),
        _array("double", f"{P}_INITIAL", initial, _num),
        _array("char *const", f"{P}_INPUT_NAMES", inputs, _cstr),
        _array("char *const", f"{P}_INPUT_UNITS", [units.get(i.name, "") for i in g.inputs] + disc_units, _cstr),
        _array("char *const", f"{P}_INPUT_DESCRIPTIONS", [i.description or "" for i in g.inputs] + disc_desc, _cstr),
        _array("double", f"{P}_INPUT_DEFAULTS", [i.default for i in g.inputs] + list(eqs.discrete_initial), _num),
        _array("char *const", f"{P}_PARAMETER_NAMES", params, _cstr),
        _array("char *const", f"{P}_PARAMETER_UNITS", [units.get(p.name, "") for p in g.parameters], _cstr),
        _array("char *const", f"{P}_PARAMETER_DESCRIPTIONS", [p.description or "" for p in g.parameters], _cstr),
        _array("double", f"{P}_PARAMETER_DEFAULTS", [p.value for p in g.parameters], _num),
        _array("char *const", f"{P}_SIGNAL_NAMES", signal_names, _cstr),
        _array("char *const", f"{P}_SIGNAL_UNITS", [units.get(s, "") or "" for s in signal_names], _cstr),
        _array("char *const", f"{P}_ENERGY_NAMES", [nm for nm, _ in se.energies], _cstr),
        _array("char *const", f"{P}_SOURCE_NAMES", [nm for nm, _ in eqs.supplied], _cstr),
        _array("char *const", f"{P}_DISSIPATOR_NAMES", [nm for nm, _ in eqs.dissipated], _cstr),
        _array("int", f"{P}_JAC_COLPTR", colptr),
        _array("int", f"{P}_JAC_ROWIND", rowind),
        _array("char *const", f"{P}_CONTROLLER_NAMES", [c.name for c in eqs.controllers], _cstr),
        _array("double", f"{P}_CTRL_PERIOD", [c.period for c in eqs.controllers], _num),
        _array("double", f"{P}_CTRL_OFFSET", [c.offset for c in eqs.controllers], _num),
        _array("int", f"{P}_CTRL_COUNT", [len(t) for t in ctrl_targets]),
        _array("int", f"{P}_CTRL_START", [sum(len(t) for t in ctrl_targets[:k]) for k in range(len(ctrl_targets))]),
        _array("int", f"{P}_CTRL_TARGETS", [i for t in ctrl_targets for i in t]),
        _array("char *const", f"{P}_EVENT_NAMES", [e.name for e in eqs.events], _cstr),
        _array("int", f"{P}_EVENT_DIRECTION", [e.direction for e in eqs.events]),
        _array("int", f"{P}_EVENT_COUNT", [len(t) for t in ev_targets]),
        _array("int", f"{P}_EVENT_START", [sum(len(t) for t in ev_targets[:k]) for k in range(len(ev_targets))]),
        _array("int", f"{P}_EVENT_TARGETS", [i for t in ev_targets for i in t]),
    ]

    # ---------------------------------------------------------------- header
    hdr = [f"Generated by bgc {__version__} from model {g.name!r}" + (f" ({source_file})" if source_file else "") + ".",
           "Do not edit: regenerate with `bgc export c MODEL -o DIR`." + (f" Model SHA-256 {model_sha256}." if model_sha256 else ""),
           "",
           f"Every function: int {P}_fn(double t, const double *x, const double *u, const double *p, double *ws, double *out)",
           "returns 0, or 1 when the Newton iteration of an implicit block failed.",
           f"ws: {max(nwork, 1)} doubles of workspace per caller ({P}_N_WORK), zeroed by {P}_init_work.",
           "",
           f"    {P}_rhs            dx/dt (n)",
           f"    {P}_jac            d(dx/dt)/dx, nonzeros in CSC order ({P}_JAC_NNZ; pattern {P}_JAC_COLPTR/ROWIND)",
           f"    {P}_signals        every effort and flow ({P}_N_SIGNALS, names {P}_SIGNAL_NAMES)",
           f"    {P}_energies       stored energies; {P}_powers per-element powers; {P}_audit_powers totals (2)",
           f"    {P}_event_guards   zero-crossing functions; {P}_event(k, ...) and {P}_update(k, ...) new values",
           "",
           "State vector x:"]
    for i, s in enumerate(states):
        hdr.append(f"    x[{i}]  {s:<20} [{units.get(s, '') or '-'}] {describe[i]}")
    hdr += input_parameter_lines(g, eqs, model_inputs, discrete)
    comment = ["/*"] + [(" * " + _comment(h)).rstrip() for h in hdr] + [" */"]
    guard = f"BGC_{P.upper()}_H"
    sig = "(double t, const double *x, const double *u, const double *p, double *ws, double *out)"
    protos = [f"int {P}_{f}{sig};" for f in ("rhs", "jac", "signals", "energies", "powers", "audit_powers",
                                              "event_guards")]
    if has_audit_jac:
        protos.append(f"int {P}_audit_jac{sig};")
    protos += [f"int {P}_update(int k, double t, const double *x, const double *u, const double *p, double *ws, double *out);",
               f"int {P}_event(int k, double t, const double *x, const double *u, const double *p, double *ws, double *out);",
               f"void {P}_init_work(double *ws);"]
    defines = [("N_STATES", n), ("N_INPUTS", nu), ("N_MODEL_INPUTS", len(model_inputs)),
               ("N_DISCRETE", len(discrete)), ("N_PARAMETERS", npar), ("N_SIGNALS", len(signal_names)),
               ("N_ENERGIES", len(se.energies)), ("N_SOURCES", len(eqs.supplied)),
               ("N_DISSIPATORS", len(eqs.dissipated)), ("JAC_NNZ", len(jac)),
               ("HAS_JACOBIAN", int(se.has_jacobian)), ("HAS_AUDIT_JAC", int(has_audit_jac)),
               ("N_CONTROLLERS", len(eqs.controllers)), ("N_EVENTS", len(eqs.events)),
               ("N_WORK", max(nwork, 1))]
    header = "\n".join(comment + ["", f"#ifndef {guard}", f"#define {guard}", "",
                                  f'#define {P}_MODEL {_cstr(g.name)}',
                                  f'#define {P}_MODEL_SHA256 {_cstr(model_sha256)}',
                                  f'#define {P}_BGC_VERSION {_cstr(__version__)}', ""]
                       + [f"#define {P}_{k} {v}" for k, v in defines] + [""]
                       + ["extern " + d.split(" = ")[0] + ";" for d in data] + [""] + protos
                       + ["", f"#endif /* {guard} */", ""])
    source = "\n".join(comment + ["", "#include <math.h>", f'#include "{P}.h"', ""] + data + [""]
                       + helpers + tables + (NEWTON_C.strip("\n").split("\n") if se.blocks else [])
                       + blocks + funcs + [""])
    digest = hashlib.sha256((header + "\0" + source).encode()).hexdigest()
    return GeneratedC(P, source, header, digest, states, inputs, params, "\n".join(protos), tuple(defines),
                      tuple(colptr), tuple(rowind), tuple(map(tuple, ctrl_targets)), tuple(map(tuple, ev_targets)))


def csc_pattern(gc: GeneratedC):
    """(colptr, rowind) of the generated Jacobian, as numpy integer arrays."""
    import numpy as np
    return np.array(gc.jac_colptr, dtype=np.intp), np.array(gc.jac_rowind, dtype=np.intp)


def write_c(gc: GeneratedC, folder) -> list:
    """Write NAME.c and NAME.h into `folder` (created if missing), each atomically."""
    import os
    import tempfile
    from pathlib import Path
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    out = []
    for name, text in ((f"{gc.name}.h", gc.header), (f"{gc.name}.c", gc.source)):
        target = folder / name
        fd, tmp = tempfile.mkstemp(dir=folder, suffix=".tmp")
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.replace(tmp, target)
        out.append(target)
    return out
