"""Pass 3: CausalGraph → EquationSet (sorted causal equations).

Every element writes its constitutive equations for the causality it received
(the `relations` function of its kind); every port adds the two equations that
tie the element's variables (X.e, X.f, nominal sign convention) to its bond's
(b.e, b.f). The assignments are then sorted by their dependencies (Tarjan's
strongly connected components, linear in the number of equations). A component
of more than one variable is an algebraic loop; a linear one is solved
symbolically here, a nonlinear one is reported.
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ..elements import REGISTRY
from ..elements.storage import Ddt
from ..errors import Diagnostic, error, warning
from ..ir import AlgebraicLoop, Assignment, CausalGraph, EquationSet, Event
from ..naming import TIME, sym


class LawError(Exception):
    pass


class _Context:
    """The LawContext one element's relations function writes into."""

    def __init__(self, causal: CausalGraph, element, out: list, states: list):
        self.c, self.el, self.out, self.states = causal, element, out, states
        self.kind = REGISTRY[element.kind]
        self.law_key = element.law.key if element.law else None
        self.law = element.law.expr if element.law else None
        self.laws = {l.key: l.expr for l in (element.laws or ((element.law,) if element.law else ()))}
        self.one_port = not self.kind.field and self.kind.ports is not None and len(self.kind.ports) == 1
        self.LawError = LawError

    def port_names(self) -> list[str]:
        return [p.name for p in self.el.ports]

    def port_var(self, port: str, var: str) -> sp.Symbol:
        return sym(f"{self.el.name}.{port}.{var}")

    def state_port(self, port: str, var: str, rate):
        s = self.port_var(port, var)
        self.states.append((s, rate, self.el.name))
        return s

    def _var(self, port: str, v: str) -> sp.Symbol:
        return sym(f"{self.el.name}.{v}" if self.one_port else f"{self.el.name}.{port}.{v}")

    def e(self, port):
        return self._var(port, "e")

    def f(self, port):
        return self._var(port, "f")

    def own(self, var):
        return sym(f"{self.el.name}.{var}")

    def sets_effort(self, port):
        return self.c.sets_effort(self.el.name, self.el.port(port).bond)

    def assign(self, target, expr):
        self.out.append(Assignment(target, sp.sympify(expr), self.el.name))

    def state(self, var, rate):
        s = self.own(var)
        self.states.append((s, rate, self.el.name))
        return s

    def invert(self, law, x, y):
        """Solve y = law(x) for x."""
        slope = sp.diff(law, x)
        if slope != 0 and x not in slope.free_symbols and not law.has(sp.Piecewise, sp.Abs, sp.sign):
            return (y - law.xreplace({x: sp.Integer(0)})) / slope  # linear: no solver needed
        try:
            sols = sp.solve(sp.Eq(y, law), x, dict=False)
        except (NotImplementedError, ValueError, TypeError):
            sols = []
        sols = [s for s in sols if not s.has(sp.I)]
        if len(sols) != 1:
            raise LawError(f"cannot invert the law {y} = {law} for {x} "
                           f"({'no' if not sols else len(sols)} closed-form solution(s)); "
                           "give the law in the form this causality needs")
        return sols[0]

    def bonds(self):
        out = []
        for p in self.el.ports:
            b = self.c.graph.bonds[p.bond]
            out.append((sym(f"{b.name}.e"), sym(f"{b.name}.f"), p.sign, self.c.sets_effort(self.el.name, p.bond)))
        return out


class _SignalContext:
    """What a signal block's relations function writes into."""

    def __init__(self, block, out: list, states: list, initial: dict, tables: list, diags: list,
                 discrete: list, events: list):
        self.b, self.out, self.states, self.initial, self.tables, self.diags = block, out, states, initial, tables, diags
        self.discrete_vars, self.events = discrete, events
        self.values = dict(block.values)

    def discrete(self, var, initial):
        d = sym(f"{self.b.name}.{var}")
        self.discrete_vars.append((d, float(initial)))
        return d

    def event(self, name, condition, direction, sets):
        self.events.append(Event(f"{self.b.name}.{name}", condition, direction,
                                 tuple((str(t), sp.sympify(v)) for t, v in sets), self.b.span))

    def __getitem__(self, key):
        return self.values[key]

    def get(self, key, default=None):
        v = self.values.get(key)
        if v is None:
            return sp.sympify(default) if isinstance(default, (int, float)) else default
        return v

    def output(self, expr):
        self.out.append(Assignment(sym(self.b.name), sp.sympify(expr), self.b.name))

    def state(self, var, initial=0):
        s = sym(f"{self.b.name}.{var}")
        self.initial[s] = float(initial)
        return s

    def rate(self, s, expr):
        self.states.append((s, sp.sympify(expr), self.b.name))

    def table(self, data) -> int:
        self.tables.append(data)
        return len(self.tables) - 1

    def fail(self, message):
        self.diags.append(error("BGC101", f"signal '{self.b.name}' ({self.b.kind}): {message}", self.b.span,
                                subject=self.b.name))


def _deps(expr: sp.Expr, targets: dict, order: dict, may_have_ddt: bool = True) -> list[sp.Symbol]:
    # A derivative-causality output d/dt(φ⁻¹(input)) is not an algebraic function of its
    # input: that edge is left out, so it closes no algebraic loop. Sorted by declaration
    # so that the result never depends on set iteration order. Only a storage element in
    # derivative causality writes Ddt (may_have_ddt): the search is skipped for the rest.
    if may_have_ddt and expr.has(Ddt):
        expr = expr.xreplace({d: sp.Integer(0) for d in expr.atoms(Ddt)})
    return sorted((s for s in expr.free_symbols if s in targets), key=order.__getitem__)


def _components(nodes: list, edges: dict) -> list[list]:
    """Tarjan's SCC, iterative; components come out dependencies first."""
    index, low, on, stack, out = {}, {}, set(), [], []
    counter = 0
    for root in nodes:
        if root in index:
            continue
        work = [(root, iter(edges[root]))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on.add(root)
        while work:
            v, it = work[-1]
            advanced = False
            for w in it:
                if w not in index:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    on.add(w)
                    work.append((w, iter(edges[w])))
                    advanced = True
                    break
                if w in on:
                    low[v] = min(low[v], index[w])
            if advanced:
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop()
                    on.discard(w)
                    comp.append(w)
                    if w == v:
                        break
                out.append(comp)
    return out


def _port_direction(kind, port: str) -> str:
    if kind.field or not kind.ports:
        return "in"
    return next((p.direction for p in kind.ports if p.name == port), "in")


def pseudo_bonds(g) -> set[int]:
    """Bonds in pseudo parts: those declared pseudo and every bond joined to them by junctions
    (a junction's bonds all carry the same kind of variables)."""
    out = {b.index for b in g.bonds if b.pseudo}
    by_bond: dict[int, list] = {}
    for el in g.elements:
        if REGISTRY[el.kind].is_junction:
            for p in el.ports:
                by_bond.setdefault(p.bond, []).append(el)
    todo = list(out)
    while todo:
        b = todo.pop()
        for j in by_bond.get(b, ()):
            for p in j.ports:
                if p.bond not in out:
                    out.add(p.bond)
                    todo.append(p.bond)
    return out


def _pseudo_fed_sources(supplied, targets, pseudo_vars) -> tuple[str, ...]:
    """Sources of the true part whose power is set by variables of a pseudo part (a modulated
    source passing the gas's heat into a true thermal network): the energy they supply comes
    from the pseudo part, and the audit counts it as a transfer from there."""
    if not pseudo_vars:
        return ()
    memo: dict = {}

    def reads_pseudo(v) -> bool:
        if v in pseudo_vars:
            return True
        if v in memo:
            return memo[v]
        memo[v] = False  # cycles (algebraic loops) do not make a variable pseudo by themselves
        a = targets.get(v)
        memo[v] = a is not None and any(reads_pseudo(w) for w in a.expr.free_symbols)
        return memo[v]

    return tuple(name for name, power in supplied if any(reads_pseudo(v) for v in power.free_symbols))


def _modulated_storages(g, energies, targets, states, discrete, derivative, diags) -> tuple[str, ...]:
    """Storages whose stored energy depends on time, an input or discrete variable, or another
    element's state (through any chain of assignments): a modulated C or I. Changing its modulus
    changes its energy with no power through a port (½ k̇ q² for a C), so the energy audit
    reports that change as its own term (audit.modulation); each gets a BGC407 warning."""
    owner = {s: o for s, _, o in states}
    moving_roots = {sym(i.name) for i in g.inputs} | {s for s, _ in discrete} | {TIME}
    memo: dict = {}

    def moving(v, own: str) -> bool:
        # a variable of parameters only is fixed; memoised per symbol (own states are the
        # element's own and do not modulate it, so they are not memoised as moving)
        if v in moving_roots:
            return True
        if v in owner:
            return owner[v] != own
        if v in memo:
            return memo[v]
        memo[v] = False  # a cycle (an algebraic loop) does not make a variable moving by itself
        a = targets.get(v)
        memo[v] = a is not None and any(moving(w, "") for w in a.expr.free_symbols)
        return memo[v]

    names = []
    for name, e in energies:
        el = g.element(name)
        if name in derivative:  # its energy reads its port variable, not a modulus
            continue
        moduli = sorted(str(v) for v in e.free_symbols if not str(v).startswith(name + ".") and moving(v, name))
        if not moduli:
            continue
        names.append(name)
        diags.append(warning(
            "BGC407", f"{el.kind} '{name}': its stored energy depends on {', '.join(moduli)} (a modulated "
            f"storage): changing the modulus changes the stored energy with no power through a port "
            f"(for a C, ½ k̇ q²); the energy audit reports that change as its own term, audit.modulation",
            el.span, subject=name))
    return tuple(names)


def derive_equations(causal: CausalGraph, tidy: bool = True) -> tuple[EquationSet | None, list[Diagnostic]]:
    g = causal.graph
    diags: list[Diagnostic] = []
    pseudo = pseudo_bonds(g)
    raw: list[Assignment] = []
    states: list = []
    energies, supplied, dissipated = [], [], []
    transfers: list[str] = []
    pseudo_elements: list[str] = []
    pseudo_vars: set = set()
    for el in g.elements:
        kind = REGISTRY[el.kind]
        ctx = _Context(causal, el, raw, states)
        if kind.law_required and el.law is None:
            continue  # reported by the build pass
        try:
            kind.relations(ctx)
        except LawError as exc:
            diags.append(error("BGC404", f"{kind.name} '{el.name}': {exc}", el.law.span if el.law else el.span,
                               subject=el.name))
            continue
        if kind.is_junction:
            continue
        if el.name in causal.derivative and kind.state and not kind.field:
            # the eliminated state is a function of the port variable, q = φ⁻¹(e) or p = φ⁻¹(f):
            # defined like any other variable, so that signals, controllers, modulated elements
            # and `record:` may read C1.q or I2.p
            d = next(a for a in raw if a.origin == el.name and a.expr.has(Ddt))
            raw.append(Assignment(ctx.own(kind.state), d.expr.args[0], el.name))
        for p in el.ports:
            b = g.bonds[p.bond]
            be, bf = sym(f"{b.name}.e"), sym(f"{b.name}.f")
            xe, xf = ctx.e(p.name), ctx.f(p.name)
            if causal.sets_effort(el.name, p.bond):
                raw.append(Assignment(be, xe, b.name))
                raw.append(Assignment(xf, p.sign * bf, b.name))
            else:
                raw.append(Assignment(xe, be, b.name))
                raw.append(Assignment(bf, p.sign * xf, b.name))
        n_pseudo = sum(1 for p in el.ports if p.bond in pseudo)
        for p in el.ports:
            if p.bond in pseudo:
                pseudo_vars.update((ctx.e(p.name), ctx.f(p.name)))
        if n_pseudo:
            if n_pseudo < len(el.ports):
                # a bridge from the true part into a pseudo part (an RS into a thermal network):
                # the power entering through its true ports leaves the true bond graph
                lost = sp.Add(*[ctx.e(p.name) * ctx.f(p.name)
                                * (1 if _port_direction(kind, p.name) == "in" else -1)
                                for p in el.ports if p.bond not in pseudo])
                dissipated.append((el.name, lost))
                if kind.role != "dissipator" and kind.name != "RS":
                    # a reversible exchange (the gas C-field's volume port): a transfer into the
                    # pseudo part; an RS heating a pseudo thermal part still dissipates
                    transfers.append(el.name)
            else:
                pseudo_elements.append(el.name)
            continue
        if kind.role == "storage" and kind.energy is not None:
            try:
                en = kind.energy(ctx)
            except LawError:
                en = None
            if en is not None and el.name in causal.derivative:
                # the element's state is a function of its port variable: q = φ⁻¹(e), p = φ⁻¹(f)
                d = next(a for a in raw if a.origin == el.name and a.expr.has(Ddt))
                (arg,) = d.expr.args
                en = en.xreplace({ctx.own(kind.state): arg})
            if en is not None:
                energies.append((el.name, en))
        if kind.role == "storage" and kind.energy is not None and en is None:
            diags.append(warning("BGC404", f"{kind.name} '{el.name}': no closed-form stored energy; the energy "
                                 f"audit leaves this {'field' if kind.field else 'element'} out", el.span,
                                 subject=el.name))
        if kind.role == "source":
            supplied.append((el.name, ctx.e("port") * ctx.f("port")))
        if kind.power_loss is not None:
            dissipated.append((el.name, kind.power_loss(ctx)))
        if kind.rate_loss is not None:
            try:
                loss = kind.rate_loss(ctx)
            except LawError:
                loss = None
            if loss is not None and loss != 0:
                dissipated.append((el.name, loss))
    for var in g.aux_states:
        name, _, v = var.rpartition(".")
        states.append((sym(var), sym(f"{name}.{'f' if v == 'q' else 'e'}"), name))
    initial: dict = {}
    tables: list = []
    discrete = [(sym(d.name), d.initial) for d in g.discrete]
    events = list(g.events)
    for block in g.signals:
        from ..elements.signals import SIGNAL_KINDS
        SIGNAL_KINDS[block.kind].relations(_SignalContext(block, raw, states, initial, tables, diags,
                                                          discrete, events))

    targets: dict = {}
    for a in raw:
        if a.target in targets:
            diags.append(error("BGC401", f"variable {a.target} is computed twice (by {targets[a.target].origin} "
                               f"and {a.origin}); the causality is inconsistent", None, subject=a.origin))
        targets[a.target] = a
    if any(d.is_error for d in diags):
        return None, diags
    modulated = _modulated_storages(g, energies, targets, states, discrete, causal.derivative, diags)
    fed = _pseudo_fed_sources(supplied, targets, pseudo_vars)
    state_syms = {s for s, _, _ in states}
    position = {t: i for i, t in enumerate(targets)}
    derivative = set(causal.derivative)
    edges = {t: _deps(a.expr, targets, position, a.origin in derivative) for t, a in targets.items()}
    order: list[Assignment] = []
    loops: list[AlgebraicLoop] = []
    for comp in _components(list(targets), edges):
        if len(comp) == 1 and comp[0] not in edges[comp[0]]:
            order.append(targets[comp[0]])
            continue
        comp = sorted(comp, key=position.__getitem__)
        eqs = [targets[v] for v in comp]
        involved = tuple(dict.fromkeys(a.origin for a in eqs))
        members = tuple(e for e in involved if e in {x.name for x in g.elements}
                        and REGISTRY[g.element(e).kind].role in {"dissipator", "storage", "source"})
        solved = None
        try:
            A, bvec = sp.linear_eq_to_matrix([a.target - a.expr for a in eqs], comp)
            if not A.has(*comp):
                solved = A.LUsolve(bvec)
        except (sp.polys.polyerrors.PolynomialError, ValueError, NotImplementedError, ZeroDivisionError):
            solved = None
        except Exception:  # sympy raises NonlinearError (a ValueError subclass) in most versions
            solved = None
        linear = solved is not None
        loop = AlgebraicLoop(tuple(str(v) for v in comp), members or involved, linear)
        loops.append(loop)
        names = ", ".join(members or involved)
        first = (members or involved)[0]
        loop_span = g.element(first).span if first in {x.name for x in g.elements} else None
        if linear:
            diags.append(warning("BGC403", f"linear algebraic loop through {names} "
                                 f"({len(comp)} variables): solved symbolically", loop_span,
                                 subject=(members or involved)[0]))
            for v, s in zip(comp, solved):
                # factor, not simplify: the same tidy quotient of polynomials for these rational
                # solutions at a quarter of the cost (simplify was most of `bgc check models/`)
                # (`tidy` off: `bgc check` shows no equations and need not pay for it)
                order.append(Assignment(v, _tidy(s) if tidy else s, "loop:" + names))
        else:
            diags.append(warning("BGC403", f"nonlinear algebraic loop through {names} ({len(comp)} variables)",
                                 loop_span, subject=(members or involved)[0],
                                 notes=("solved by a damped Newton iteration at every evaluation, warm-started "
                                        "from the previous solution",)))
            order.extend(eqs)
    rates = tuple(r for _, r, _ in states)
    used = set()
    for a in order:
        used |= a.expr.free_symbols
    params = tuple(sym(p.name) for p in g.parameters)
    inputs = tuple(sym(i.name) for i in g.inputs)
    eqset = EquationSet(causal, tuple(s for s, _, _ in states), rates, inputs, params, tuple(order),
                        tuple(loops), tuple(o for _, _, o in states), tuple(energies), tuple(supplied),
                        tuple(dissipated), causal.derivative, tuple(d for d, _ in discrete),
                        tuple(initial.get(s, 0.0) for s, _, _ in states), tuple(tables),
                        tuple(v for _, v in discrete), tuple(g.controllers), tuple(events),
                        tuple(transfers), tuple(pseudo_elements), modulated, fed)
    return eqset, diags


@lru_cache(maxsize=4096)
def _tidy(expr: sp.Expr, limit: int = 200) -> sp.Expr:
    """A linear loop's solution factored, when small (bounded by count_ops) and when that
    makes it shorter. Memoised: variants of one model (and shared submodels) repeat loops."""
    if sp.count_ops(expr) >= limit:
        return expr
    try:
        tidy = sp.factor(expr)
    except (sp.polys.polyerrors.PolynomialError, NotImplementedError):
        return expr
    return tidy if sp.count_ops(tidy) <= sp.count_ops(expr) else expr


def state_description(eqs: EquationSet, i: int) -> str:
    """One line saying what state i is, for generated code, documents and results."""
    name = str(eqs.states[i])
    origin = eqs.state_origin[i]
    var = name.rsplit(".", 1)[1]
    g = eqs.causal.graph
    blocks = {b.name: b for b in g.signals}
    if origin in blocks:
        return f"state '{var}' of {blocks[origin].kind} signal '{origin}'"
    kind = g.element(origin).kind
    what = {"q": "displacement (∫ flow)", "p": "momentum (∫ effort)"}[var]
    return f"{what} of {kind} '{origin}'"
