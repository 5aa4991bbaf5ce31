"""Units of every model variable, propagated with pint through the sorted equations,
and the checks of dimensional consistency.

Every law, junction, transformer, gyrator and signal block is, after causality, an
assignment `target := expr` of the EquationSet; a state's unit is its rate's times s.
Units flow both ways until nothing changes: forward (a target takes its expression's
unit), backward (an expression with unknown symbols takes its target's: `f = p/m` gives
m the unit of p/f), and across each true bond (effort × flow is a power; a flow of
dimension 1/s is written rad/s, an effort loses its angle: N m, not N m/rad).

Then each equation is checked: sums, min/max, branches and comparisons need equal
units (same dimensions and the same size: bgc converts nothing), exp/log/trig functions
dimensionless arguments, exponents numbers, each target the unit of its expression and
each true bond a power. Angles are dimensionless throughout (`1` and `rad` agree). A bare
number takes whatever unit its sum needs (`max(v, 0.5)`).
"""
from __future__ import annotations

import weakref
from collections import deque
from dataclasses import dataclass, field
from functools import lru_cache

import sympy as sp

from .. import units as U
from ..elements import REGISTRY
from ..errors import Diagnostic, Severity, error

ANY = U.ANY
_DIMLESS_FUNCS = (sp.exp, sp.log, sp.sin, sp.cos, sp.tan, sp.sinh, sp.cosh, sp.tanh, sp.asinh, sp.acosh,
                  sp.atanh)
_ANGLE_FUNCS = (sp.asin, sp.acos, sp.atan)
_EXPRESSION_BLOCKS = ("function", "sum", "product", "saturation", "dead_zone", "table1d", "table2d")
_TWO_PORTS = ("TF", "GY", "MTF", "MGY", "RMTF", "RMGY")
MAX_REPORTS = 40          # unit diagnostics per model; the rest are counted in a note


@dataclass
class _Eq:
    target: str | None          # None: a check only (event condition)
    expr: sp.Expr
    origin: str
    what: str                   # how the equation is named in messages
    names: tuple = ()

    def __post_init__(self):
        self.names = tuple(sorted(x.name for x in self.expr.free_symbols))


@dataclass
class UnitTable:
    """Unit (pint Unit) of every variable that could be inferred, by name."""

    units: dict = field(default_factory=dict)
    declared: dict = field(default_factory=dict)

    def text(self, name: str) -> str:
        u = self.units.get(name)
        return U.format_unit(u) if u is not None else ""

    def texts(self) -> dict[str, str]:
        return {n: U.format_unit(u) for n, u in self.units.items()}


# ---------------------------------------------------------------------------------------------
# declared units

def declared_unit_problems(graph, doc=None) -> list[Diagnostic]:
    """BGC801 for every declared unit that does not parse (all of them at once)."""
    out = []
    groups = (("parameters", graph.parameters), ("inputs", graph.inputs), ("discrete", graph.discrete))
    for section, items in groups:
        for item in items:
            if item.unit is None:
                continue
            try:
                U.parse_unit(item.unit)
            except U.UnitTextError as exc:
                span = item.span
                if doc is not None and doc.has((section, item.name, "unit")):
                    span = doc.span((section, item.name, "unit"))
                out.append(error("BGC801", f"unit {str(item.unit)[:40]!r} of {section[:-1] if section != 'discrete' else 'discrete variable'} "
                                 f"'{item.name}': {exc}", span, subject=item.name, suggestion=exc.suggestion))
    return out


def _declared(graph) -> dict:
    out = {}
    for item in (*graph.parameters, *graph.inputs, *graph.discrete):
        if item.unit is not None:
            try:
                out[item.name] = U.parse_unit(item.unit)
            except U.UnitTextError:
                pass  # reported by declared_unit_problems
    return out


# ---------------------------------------------------------------------------------------------
# evaluation of an expression's unit

class _Eval:
    def __init__(self, known: dict, problems: list | None = None):
        self.known = known
        self.problems = problems      # None: inference (quiet); a list: checking

    def note(self, code: str, message: str):
        if self.problems is not None:
            self.problems.append((code, message))

    def __call__(self, e):
        if e.is_Number or isinstance(e, (sp.NumberSymbol, sp.logic.boolalg.BooleanAtom)):
            return ANY
        if e.is_Symbol:
            return U.dimensionless() if e.name == "_dimensionless_" else self.known.get(e.name)
        if isinstance(e, sp.Add):
            return self.same(self.log_group(e.args), e)
        if isinstance(e, (sp.Min, sp.Max)):
            return self.same(e.args, e)
        if isinstance(e, sp.Mul):
            out, wild = U.dimensionless(), True
            for a in e.args:
                u = self(a)
                if u is None:
                    return None
                if u is not ANY:
                    out, wild = out * u, False
            return ANY if wild else out
        if isinstance(e, sp.Pow):
            return self.power(e)
        if isinstance(e, sp.Piecewise):
            for _, c in e.args:
                self(c)
            return self.same([v for v, _ in e.args], e)
        if isinstance(e, sp.core.relational.Relational):
            self.same(e.args, e)
            return U.dimensionless()
        if isinstance(e, sp.logic.boolalg.Boolean):
            for a in e.args:
                self(a)
            return U.dimensionless()
        if isinstance(e, sp.Abs):
            return self(e.args[0])
        if isinstance(e, sp.sign):
            self(e.args[0])
            return U.dimensionless()
        if type(e).__name__ == "Ddt":   # time derivative (derivative causality)
            u = self(e.args[0])
            return u / U.unit("second") if u is not None and u is not ANY else u
        if isinstance(e, sp.atan2):
            self.same(e.args, e)
            return U.unit("radian")
        if isinstance(e, _DIMLESS_FUNCS + _ANGLE_FUNCS):
            u = self(e.args[0])
            if u is not None and u is not ANY and u.dimensionality != U.dimensionless().dimensionality:
                self.note("BGC803", f"{type(e).__name__} of {_t(u)} (needs a dimensionless argument): "
                          f"{_short(e)}")
            return U.unit("radian") if isinstance(e, _ANGLE_FUNCS) else U.dimensionless()
        return None  # table lookups and other functions: unit from where the value is used

    def log_group(self, args):
        """Σ c·log(x_i) is log(Π x_i^c): only the product need be dimensionless, so a
        difference of logarithms of two amounts (log(q_A) - log(q_tot)) is fine."""
        logs, rest = [], []
        for a in args:
            c, f = a.as_coeff_Mul()
            if isinstance(f, sp.log) and c.is_Rational:
                logs.append((c, f))
            else:
                rest.append(a)
        if not logs:
            return args
        prod, unknown = U.dimensionless(), False
        for c, f in logs:
            u = self(f.args[0])
            if u is None:
                unknown = True
            elif u is not ANY:
                prod = prod * _pow(u, c)
        if not unknown and prod.dimensionality != U.dimensionless().dimensionality:
            self.note("BGC803", f"logarithms of {_t(prod)} (need a dimensionless argument): "
                      f"{_short(sp.Add(*[c * f for c, f in logs]))}")
        return rest + [sp.Integer(0) if unknown else sp.Symbol("_dimensionless_")]

    def same(self, args, whole):
        first, wild, unknown = None, True, False
        for a in args:
            u = self(a)
            if u is None:
                unknown = True
            elif u is not ANY:
                wild = False
                if first is None:
                    first = (u, a)
                elif self.problems is not None and not U.same_unit(first[0], u):
                    kind = "compares" if isinstance(whole, sp.core.relational.Relational) else "combines"
                    self.note("BGC802", f"{kind} {_t(first[0])} with {_t(u)}: {_short(first[1])} and "
                              f"{_short(a)} in {_short(whole)}")
        if first is not None:
            return first[0]
        return None if unknown else ANY if wild else None

    def power(self, e):
        base, ex = e.args
        ub = self(base)
        if ex.is_Number:
            if ub is None or ub is ANY:
                return ub
            if ex.is_Rational or float(ex).is_integer():
                return ub ** (sp.Rational(ex) if ex.is_Rational else int(ex))
            return ub ** float(ex)
        ue = self(ex)
        if ue is not None and ue is not ANY and ue.dimensionality != U.dimensionless().dimensionality:
            self.note("BGC803", f"exponent of {_t(ue)} (needs a dimensionless one): {_short(e)}")
        if ub is not None and ub is not ANY and ub.dimensionality != U.dimensionless().dimensionality:
            self.note("BGC803", f"{_t(ub)} raised to a variable exponent: {_short(e)}")
        return U.dimensionless() if ub is not None else None


def _pow(u, ex):
    return u ** (int(ex) if float(ex).is_integer() else float(ex))


def _t(u) -> str:
    return U.format_unit(U.display_unit(u))


def _short(e, width: int = 70) -> str:
    s = str(e)
    return s if len(s) <= width else s[:width - 1] + "…"


# ---------------------------------------------------------------------------------------------
# solving for unknown symbols

def _solve(e, need, known: dict, ev: _Eval) -> dict:
    """Units of unknown symbols of e that make e's unit `need` (only when determined)."""
    if e.is_Symbol:
        return {e.name: need} if e.name not in known else {}
    if isinstance(e, (sp.Add, sp.Min, sp.Max, sp.Abs)):
        out = {}
        for a in e.args:
            if ev(a) is None:
                out.update(_solve(a, need, known, ev))
        return out
    if isinstance(e, sp.Piecewise):
        out = {}
        for v, _ in e.args:
            if ev(v) is None:
                out.update(_solve(v, need, known, ev))
        return out
    if isinstance(e, sp.Mul):
        unknown = [a for a in e.args if ev(a) is None]
        if len(unknown) != 1:
            return {}
        rest = U.dimensionless()
        for a in e.args:
            if a is not unknown[0]:
                u = ev(a)
                if u is not ANY:
                    rest = rest * u
        return _solve(unknown[0], need / rest, known, ev)
    if isinstance(e, sp.Pow) and e.args[1].is_Number and e.args[1] != 0:
        ex = e.args[1]
        inv = (1 / sp.Rational(ex)) if ex.is_Rational else 1 / float(ex)
        return _solve(e.args[0], _pow(need, inv), known, ev)
    if type(e).__name__ == "Ddt":
        return _solve(e.args[0], need * U.unit("second"), known, ev)
    if isinstance(e, _DIMLESS_FUNCS + _ANGLE_FUNCS) and ev(e.args[0]) is None:
        return _solve(e.args[0], U.dimensionless(), known, ev)
    return {}


def _dimensionless_arguments(e) -> list:
    """The exp/log/trig functions in e, whose arguments must be dimensionless whatever
    the unit of e: `_solve` cannot reach them through e's target, because such a function
    is dimensionless however little is known of its argument (T = T_r·exp(θ(V, …)) says
    nothing about V through T). A log in a sum with other logs (log(a) − log(b)) is left
    out: only the product of their arguments need be dimensionless."""
    out = []

    def visit(x):
        if isinstance(x, sp.Add):
            logs = [a for a in x.args if isinstance(a.as_coeff_Mul()[1], sp.log) and a.as_coeff_Mul()[0].is_Rational]
            grouped = set(logs) if len(logs) > 1 else set()
            for a in x.args:
                if a in grouped:
                    visit(a.as_coeff_Mul()[1].args[0])   # inside the log: its own functions
                else:
                    visit(a)
            return
        if isinstance(x, _DIMLESS_FUNCS):
            out.append(x)
        for a in x.args:
            visit(a)
    visit(e)
    return out


# ---------------------------------------------------------------------------------------------
# the pass

def _numeric_factor(e) -> bool:
    """A product with a number other than ±1 in it (a gain, a filter constant, 1/tau)."""
    return any(isinstance(m, sp.Mul) and any(a.is_Number and abs(a) != 1 for a in m.args)
               for m in sp.preorder_traversal(e))


def _equations(eqs) -> list[_Eq]:
    # Numbers given for the fields of dynamic blocks (gain: 800, tau: 0.005, kp: 50) carry no
    # unit, so an equation of such a block with a numeric factor is opaque: its units come from
    # where it is used. Numbers written inside expressions (m_c/4) are dimensionless.
    blocks = {b.name for b in eqs.causal.graph.signals if b.kind not in _EXPRESSION_BLOCKS}
    out = [_Eq(a.target.name, a.expr, a.origin, "law") for a in eqs.assignments
           if not (a.origin in blocks and _numeric_factor(a.expr))]
    t = sp.Symbol("t")
    for i, (x, r) in enumerate(zip(eqs.states, eqs.rates)):
        origin = eqs.state_origin[i] if i < len(eqs.state_origin) else str(x)
        if origin in blocks and _numeric_factor(r):
            # an opaque rate still says which terms share a unit: (e - d)/tf makes d an e
            terms = [a.as_coeff_Mul()[1] for a in sp.Add.make_args(sp.expand(r))]
            if len(terms) > 1:
                out.append(_Eq(f"_same{i}", sp.Add(*terms), origin, "block"))
            continue
        out.append(_Eq(str(x), sp.Mul(r, t, evaluate=False), origin, "state"))
    for c in eqs.controllers:
        out += [_Eq(n, e, c.name, "controller update") for n, e in c.updates]
    for ev in eqs.events:
        out += [_Eq(n, e, ev.name, "event") for n, e in ev.sets]
        out.append(_Eq(None, ev.condition, ev.name, "event condition"))
    return out


def _power_pairs(graph) -> list[tuple[str, str, str, bool]]:
    """(effort, flow, bond or element, on a true bond) of every bond and port variable pair."""
    parent = list(range(len(graph.bonds)))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for el in graph.elements:
        if REGISTRY[el.kind].is_junction and el.ports:
            r = find(el.ports[0].bond)
            for p in el.ports[1:]:
                parent[find(p.bond)] = r
    pseudo_roots = {find(b.index) for b in graph.bonds if b.pseudo or b.name in graph.pseudo}
    pseudo = {b.index for b in graph.bonds if find(b.index) in pseudo_roots}
    out = [(f"{b.name}.e", f"{b.name}.f", b.name, b.index not in pseudo) for b in graph.bonds]
    for el in graph.elements:
        if REGISTRY[el.kind].is_junction:
            continue
        for p in el.ports:
            base = el.name if len(el.ports) == 1 else f"{el.name}.{p.name}"
            out.append((f"{base}.e", f"{base}.f", el.name, p.bond not in pseudo))
    return out


@lru_cache(maxsize=4096)
@lru_cache(maxsize=4096)
def _effort_of(power_flow):
    return U.without_angles(U.unit("watt") / power_flow)


@lru_cache(maxsize=4096)
def _flow_form(u):
    """A flow's unit u as bgc writes it (through the effort it pairs with)."""
    return _flow_of(U.unit("watt") / U.without_angles(u))


@lru_cache(maxsize=4096)
def _flow_of(effort):
    f = U.without_angles(U.unit("watt") / effort)
    if f.dimensionality == (1 / U.unit("second")).dimensionality:
        f = f * U.unit("radian")   # a flow of dimension 1/s is an angular velocity
    return f


# flow of a linear one-port from its parameter, when nothing else fixes the scale (a model
# with no source of known unit): with e·f a power, I: p = L·f and e = p/s give f² = W·s/L;
# C: e = k·q, q = f·s give f² = W/(k·s); R: e = R·f gives f² = W/R.
_SEED = {"mass": lambda u, W, s: W * s / u, "inertia": lambda u, W, s: W * s / u,
         "inductance": lambda u, W, s: W * s / u, "stiffness": lambda u, W, s: W / (u * s),
         "compliance": lambda u, W, s: W * u / s, "capacitance": lambda u, W, s: W * u / s,
         "resistance": lambda u, W, s: W / u, "conductance": lambda u, W, s: W * u}


def _seed(graph, known, ev, put) -> bool:
    """Fix the flows of the linear storages and resistors not reached yet from their
    parameters (all at once: one more settling per stalled model, however many parts)."""
    W, s = U.unit("watt"), U.unit("second")
    done = False
    for el in graph.elements:
        if el.law is None or el.law.key not in _SEED or len(el.ports) != 1 or f"{el.name}.f" in known:
            continue
        u = ev(el.law.expr)
        if u is not None and u is not ANY:
            done |= put(f"{el.name}.f", _pow(_SEED[el.law.key](u, W, s), 0.5))
    return done


def _arguments(equations, args, known, ev, put) -> bool:
    """Units that only a function's argument fixes: exp/log arguments are dimensionless,
    trig arguments angles. Tried late, before the flags, so that a unit found elsewhere
    (an angle in rad reached through the bonds) is kept."""
    done = False
    for q, fargs in zip(equations, args):
        if all(n in known for n in q.names):
            continue
        for f in fargs:
            arg = f.args[0]
            if ev(arg) is None:
                need = U.unit("radian") if isinstance(f, (sp.sin, sp.cos, sp.tan)) else U.dimensionless()
                for n, v in _solve(arg, need, known, ev).items():
                    done |= put(n, v)
    return done


def _flags(equations, known, ev, put) -> bool:
    """A variable only ever given bare numbers (a flag set to 0 or 1, an if_ of numbers) is
    dimensionless; tried last, when nothing else fixes it."""
    done = False
    for q in equations:
        if q.target is not None and q.target not in known and ev(q.expr) is ANY:
            done |= put(q.target, U.dimensionless())
    return done


# The table of the equation set last inferred: `bgc compile` checks a model (table and
# diagnostics) and then generates its code (the table again) from the same EquationSet.
_LAST_TABLE: list = []


def _remember(eqs, table: UnitTable) -> UnitTable:
    _LAST_TABLE[:] = [weakref.ref(eqs), table]
    return table


def _remembered(eqs) -> UnitTable | None:
    return _LAST_TABLE[1] if _LAST_TABLE and _LAST_TABLE[0]() is eqs else None


def infer_units(eqs, strict: bool = False, diagnose: bool = True) -> tuple[UnitTable, list[Diagnostic]]:
    """Propagate units through the equations; diagnostics for every inconsistency found
    (warnings, errors when `strict`; none looked for without `diagnose`)."""
    graph = eqs.causal.graph
    declared = _declared(graph)
    declared_list = list(declared.values())
    known: dict = dict(declared)
    known["t"] = U.unit("second")
    equations = _equations(eqs)
    all_pairs = _power_pairs(graph)
    pairs = [(e, f, o) for e, f, o, true in all_pairs if true]
    ev = _Eval(known)

    efforts = {e for e, _, _, _ in all_pairs}
    flows = {f for _, f, _, _ in all_pairs}

    # worklist: an equation or a bond pair is looked at again only when one of its
    # variables got a unit, so the work grows with the size of the model
    uses: dict = {}
    for i, q in enumerate(equations):
        for n in (*q.names, q.target):
            if n is not None:
                uses.setdefault(n, []).append(("eq", i))
    for j, (e, f, _) in enumerate(pairs):
        uses.setdefault(e, []).append(("pair", j))
        uses.setdefault(f, []).append(("pair", j))
    queue: deque = deque()
    queued: set = set()
    active = [True] * len(equations)
    dimless_args = [_dimensionless_arguments(q.expr) for q in equations]

    def push(item):
        if item not in queued:
            queued.add(item)
            queue.append(item)

    display: dict = {}   # unit -> the unit written for it (most variables share a few units)

    def put(name, u) -> bool:
        if name in known or u is None or u is ANY:
            return False
        if name in efforts:
            u = U.without_angles(u)
        elif name in flows:
            u = _flow_form(u)
        shown = display.get(u)
        if shown is None:
            shown = display[u] = U.display_unit(u, declared_list)
        known[name] = shown
        for item in uses.get(name, ()):
            push(item)
        return True

    def step(item):
        kind, i = item
        if kind == "pair":
            e, f, _ = pairs[i]
            if e in known and f not in known:
                put(f, _flow_of(known[e]))
            elif f in known and e not in known:
                put(e, _effort_of(known[f]))
            return
        q = equations[i]
        if not active[i] or q.target is None:
            return
        if q.target not in known:
            put(q.target, ev(q.expr))
        elif any(n not in known for n in q.names):
            for n, v in _solve(q.expr, known[q.target], known, ev).items():
                put(n, v)

    def settle(last_resort):
        for i in range(len(equations)):
            push(("eq", i))
        for j in range(len(pairs)):
            push(("pair", j))
        while True:
            while queue:
                item = queue.popleft()
                queued.discard(item)
                step(item)
            subset = [q for q, a in zip(equations, active) if a]
            if _seed(graph, known, ev, put):
                continue
            if not (last_resort and (_arguments(equations, dimless_args, known, ev, put)
                                     or _flags(subset, known, ev, put))):
                break

    # Each side of a transformer or gyrator first takes its units from its own elements, so
    # that a modulus whose unit does not match its two bonds is reported at the two-port.
    kinds = {e.name: e.kind for e in graph.elements}
    active = [kinds.get(q.origin) not in _TWO_PORTS for q in equations]
    settle(False)
    active = [True] * len(equations)
    settle(True)
    table = _remember(eqs, UnitTable({k: v for k, v in known.items() if k != "t" and not k.startswith("_")},
                                     declared))
    return table, (_check(graph, equations, pairs, known, strict) if diagnose else [])


def _check(graph, equations, pairs, known, strict) -> list[Diagnostic]:
    spans: dict = {b.name: b.span for b in graph.bonds}
    spans.update({s.name: s.span for s in graph.signals})
    spans.update({e.name: e.span for e in graph.elements})
    spans.update({c.name: c.span for c in graph.controllers})
    spans.update({e.name: e.span for e in graph.events})
    severity = Severity.ERROR if strict else Severity.WARNING
    seen: set = set()
    out: list[Diagnostic] = []
    hidden = 0

    def report(code, origin, message):
        nonlocal hidden
        if (code, origin) in seen:
            return
        seen.add((code, origin))
        if len(out) >= MAX_REPORTS:
            hidden += 1
            return
        out.append(Diagnostic(code, severity, f"units of '{origin}': {message}", spans.get(origin),
                              subject=origin))

    for q in equations:
        problems: list = []
        u = _Eval(known, problems)(q.expr)
        for code, msg in problems:
            report(code, q.origin, msg)
        if q.target is None or u is None or u is ANY or q.target not in known:
            continue
        if not U.same_unit(known[q.target], u):
            if q.what == "state":
                msg = f"state {q.target} is {_t(known[q.target])} but its rate is {_t(u / U.unit('second'))}"
            else:
                msg = (f"{q.target} is {_t(known[q.target])} but its {q.what} gives {_t(u)}: "
                       f"{q.target} = {_short(q.expr)}")
            report("BGC804", q.origin, msg)
    watt = U.unit("watt")
    for e, f, origin in pairs:
        if e in known and f in known and (known[e] * known[f]).dimensionality != watt.dimensionality:
            report("BGC805", origin, f"effort {e} ({_t(known[e])}) times flow {f} ({_t(known[f])}) is "
                   f"{_t(known[e] * known[f])}, not a power (declare the bond `pseudo: true` if that is meant)")
    if hidden and out:
        last = out[-1]
        out[-1] = Diagnostic(last.code, last.severity, last.message, last.span,
                             notes=last.notes + (f"{hidden} more unit problems not shown",), subject=last.subject)
    return out


def unit_table(eqs) -> UnitTable:
    """The unit table alone (code generation and results), without diagnostics."""
    return _remembered(eqs) or infer_units(eqs, diagnose=False)[0]


def response_unit(table: UnitTable, output: str, input: str, derivative: int = 0) -> str:
    """Unit of a transfer function output/input (× s^derivative): '' when either is unknown."""
    o, i = table.units.get(output), table.units.get(input)
    if o is None or i is None:
        return ""
    return U.format_unit(U.display_unit(o / i / U.unit("second") ** derivative, ()))
