"""Pass 4: EquationSet → StateEquations.

Aliases (x := y, x := -y, x := constant) are folded away in one forward sweep;
the remaining assignments stay sorted and are what generated code evaluates.
The reduced f(x, u, p, t), used for the Jacobian and for printing, is built by
substituting each kept assignment once into its successors (memoised, so the
work is linear in the number of assignments for local structures such as chains).
"""
from __future__ import annotations

import sympy as sp

from ..errors import Diagnostic, error
from ..elements.storage import Ddt
from ..ir import Assignment, EquationSet, ImplicitBlock, StateEquations
from ..naming import TIME, sym


def _is_alias(expr: sp.Expr) -> bool:
    if expr.is_Symbol or expr.is_Number:
        return True
    if expr.is_Mul and len(expr.args) == 2 and expr.args[0].is_Number and expr.args[1].is_Symbol:
        return expr.args[0] in (sp.Integer(-1), sp.Integer(1))
    return False


def fold_aliases(assignments) -> tuple[list[Assignment], dict]:
    """Drop alias assignments; return the kept ones and the full alias map."""
    alias: dict = {}
    kept: list[Assignment] = []
    for a in assignments:
        expr = a.expr.xreplace(alias) if alias and a.expr.free_symbols else a.expr
        if _is_alias(expr):
            alias[a.target] = expr
        else:
            kept.append(Assignment(a.target, expr, a.origin))
    return kept, alias


def _resolve(expr: sp.Expr, alias: dict) -> sp.Expr:
    """Substitute aliases until stable: inside a loop an alias may name a later alias."""
    for _ in range(len(alias) + 1):
        new = expr.xreplace(alias)
        if new == expr:
            return new
        expr = new
    return expr


def fast_diff(expr: sp.Expr, s: sp.Symbol) -> sp.Expr:
    """∂expr/∂s with the sum, single-factor product, power, abs/sign and min/max rules
    done by hand.

    sympy's diff is general but slow per call; on the sums of products that
    junction structures produce this is several times faster and gives the same
    result. Anything else goes to sympy, and back to hand rules (_chain_rule) when
    sympy's answer has Heaviside steps, re/im or unevaluated derivatives.
    """
    if expr == s:
        return sp.Integer(1)
    if s not in expr.free_symbols:
        return sp.Integer(0)
    if expr.is_Add:
        return sp.Add(*[fast_diff(a, s) for a in expr.args if s in a.free_symbols])
    if expr.is_Mul:
        with_s = [a for a in expr.args if s in a.free_symbols]
        if len(with_s) == 1:
            rest = [a for a in expr.args if a is not with_s[0]]
            return sp.Mul(*rest) * fast_diff(with_s[0], s)
    if isinstance(expr, (sp.sign, sp.Heaviside)):  # piecewise constant: zero almost everywhere
        return sp.Integer(0)
    if isinstance(expr, sp.Abs):
        return sp.sign(expr.args[0]) * fast_diff(expr.args[0], s)
    if isinstance(expr, (sp.Max, sp.Min)):
        # d max(a, b) = da where a wins, db elsewhere; as a Piecewise, which sympy's own
        # Heaviside form of the derivative (with Piecewise conditions) cannot always print
        first, rest = expr.args[0], expr.func(*expr.args[1:])
        wins = first >= rest if isinstance(expr, sp.Max) else first <= rest
        return sp.Piecewise((fast_diff(first, s), wins), (fast_diff(rest, s), True))
    if expr.is_Pow and s not in expr.exp.free_symbols:  # chain rule: d(b^n) = n b^(n-1) db
        b, n = expr.base, expr.exp
        return _root_slope(b, n, n * b ** (n - 1) * fast_diff(b, s))
    d = sp.diff(expr, s)
    if d.has(sp.Derivative, sp.Subs, sp.re, sp.im, sp.Heaviside, sp.DiracDelta):
        # sympy could not finish (sign, or arguments it cannot prove real), or wrote min/max
        # slopes as Heaviside steps that cannot always be printed: by hand
        return _chain_rule(expr, s)
    return _finite_roots(d)


def _root_slope(base: sp.Expr, n: sp.Expr, slope: sp.Expr) -> sp.Expr:
    """The slope of base**n, finite where the law is finite.

    For 0 < n < 1 (sqrt(abs(e)), an orifice law) b**n is finite at b = 0 but its slope
    n b**(n-1) is not: evaluated there it divides by zero (or, for a base that rounding
    makes slightly negative, turns complex). The Jacobian takes 0 at that one point:
    an implicit solver uses the Jacobian only in its Newton iteration, which converges
    with any finite approximation (or retries with a smaller step, where the slope is
    finite again), while the right-hand side itself stays exact.
    """
    if n.is_number and n.is_real and 0 < n < 1 and not base.is_positive:
        return sp.Piecewise((slope, sp.Ne(base, 0)), (sp.Integer(0), True))
    return slope


def _power_of(base: sp.Expr, a: sp.Expr) -> sp.Expr:
    """exp(a·log(b)) as a power of b, real wherever the log was.

    Equal to b**a for b > 0, where log(b) is defined. For an integer a or a base that
    cannot be negative, b**a is real everywhere and extends the law continuously to
    b = 0 (a species that starts at zero: (k q)**a = 0). Otherwise (a fractional or
    symbolic exponent of a base that may turn negative, where log(b) is undefined and
    b**a would be complex) the base is clipped at zero.
    """
    if a.is_integer or base.is_nonnegative:
        return base ** a
    return sp.Max(base, 0) ** a


def _exp_of_logs(arg: sp.Expr) -> sp.Expr | None:
    """exp(Σ a_i log(b_i) + c) as Π b_i**a_i · exp(c), or None if the argument is not of
    that form (a log inside a nonlinear function, or no log at all)."""
    arg = sp.expand(arg, deep=False, mul=True, multinomial=False, power_exp=False, power_base=False,
                    log=False)
    powers, rest = [], []
    for term in sp.Add.make_args(arg):
        if not term.has(sp.log):
            rest.append(term)
            continue
        coeff, logs = term.as_independent(sp.log, as_Add=False)
        if not isinstance(logs, sp.log):
            return None
        powers.append(_power_of(logs.args[0], coeff))
    if not powers:
        return None
    return sp.Mul(*powers) * sp.exp(sp.Add(*rest))


def simplify_exp_log(kept: list[Assignment], loop_vars: set, max_ops: int = 400) -> list[Assignment]:
    """Rewrite exp(…) of logarithms as powers in the sorted assignments.

    A species whose potential is μ = R T log(k q) enters every mass-action rate as
    exp(μ/(R T)) = k q: evaluated as written, a species that starts at q = 0 stops the
    run with log(0) although the rate is 0 there. Into each exp argument that depends on
    a log, the definitions that carry that log are inlined (memoised, only those, and
    not the variables of nonlinear loops); if the expanded argument is a sum of
    a·log(b) terms and log-free terms, exp becomes Π b**a · exp(rest) (see _power_of
    for the signs). Anything else is left as it was. The potentials themselves still
    exist (signals, the energy audit) but no rate needs them any more.
    """
    carries: dict = {}   # target -> its definition with the log-carrying symbols inlined
    out = []
    for a in kept:
        expr = a.expr
        if expr.has(sp.exp):
            swap = {}
            for e in expr.atoms(sp.exp):
                (arg,) = e.args
                inline = {x: carries[x] for x in arg.free_symbols if x in carries}
                full = arg.xreplace(inline) if inline else arg
                if not full.has(sp.log) or sp.count_ops(full) > max_ops:
                    continue
                new = _exp_of_logs(full)
                if new is not None:
                    swap[e] = new
            if swap:
                expr = expr.xreplace(swap)
                a = Assignment(a.target, expr, a.origin)
        out.append(a)
        if a.target not in loop_vars:
            inline = {x: carries[x] for x in expr.free_symbols if x in carries}
            if inline or expr.has(sp.log):
                carried = expr.xreplace(inline) if inline else expr
                if sp.count_ops(carried) <= max_ops:  # beyond that no exp argument would take it
                    carries[a.target] = carried
    return out


def _finite_roots(d: sp.Expr) -> sp.Expr:
    """sympy's derivative with the slopes of roots of non-smooth bases made finite where the
    base vanishes: b**m with -1 < m < 0 (from d(b**n), 0 < n < 1) and abs in b takes 0 at
    b = 0, as in _root_slope (x*sqrt(abs(x)) has the slope sqrt|x| + x sign(x)/(2 sqrt|x|),
    0/0 at x = 0). Smooth bases (v**2 + eps**2, a regularised speed) are left as they are."""
    swap = {p: sp.Piecewise((p, sp.Ne(p.base, 0)), (sp.Integer(0), True)) for p in d.atoms(sp.Pow)
            if p.exp.is_number and p.exp.is_real and -1 < p.exp < 0 and p.base.has(sp.Abs)
            and not p.base.is_positive}
    return d.xreplace(swap) if swap else d


def item_targets(item) -> tuple:
    """What an assignment or implicit block defines."""
    return item.variables if isinstance(item, ImplicitBlock) else (item.target,)


def item_free(item) -> set:
    """What an assignment or implicit block reads."""
    return item.free_symbols if isinstance(item, ImplicitBlock) else item.expr.free_symbols


def needed_items(items, roots: set) -> list:
    """The items (sorted assignments, implicit blocks) that `roots` depend on, transitively,
    in their order; one backward sweep, so linear in the number of items."""
    needed = set(roots)
    body = []
    for a in reversed(items):
        if any(t in needed for t in item_targets(a)):
            body.append(a)
            needed |= item_free(a)
    body.reverse()
    return body


def _chain_rule(expr: sp.Expr, s: sp.Symbol) -> sp.Expr:
    """Product, piecewise and one-argument chain rules, recursing through fast_diff."""
    if expr.is_Mul:
        return sp.Add(*[sp.Mul(*expr.args[:i], fast_diff(a, s), *expr.args[i + 1:])
                        for i, a in enumerate(expr.args) if s in a.free_symbols])
    if expr.is_Pow:
        b, n = expr.base, expr.exp
        return expr * (fast_diff(n, s) * sp.log(b) + n * fast_diff(b, s) / b)
    if isinstance(expr, sp.Piecewise):  # piece by piece (the conditions hold on open sets)
        return sp.Piecewise(*[(fast_diff(e, s), c) for e, c in expr.args])
    if isinstance(expr, sp.Function) and len(expr.args) == 1:
        outer = expr.fdiff(1)
        if not outer.has(sp.Derivative, sp.Subs):
            return outer * fast_diff(expr.args[0], s)
    return sp.diff(expr, s)


def _implicit_blocks(kept: list[Assignment], alias: dict, loops) -> list:
    """Replace the kept assignments of each nonlinear loop by one ImplicitBlock.

    Why Newton in the generated code rather than a DAE solver (SUNDIALS IDA through
    scikit-sundae): the loops bond graphs produce are small (a few variables at a
    junction), the block keeps ẋ = f explicit so every scipy integrator, the energy
    audit and the events work unchanged, and installation stays pip-only with no
    compiled solver to match; the symbolic block Jacobian makes each solve a few
    iterations from the previous step's solution.

    Alias folding ran in sorted order, which inside a cycle can leave a folded
    alias in an earlier member: substitute the alias map again until stable.
    """
    members = [{sym(v) for v in loop.variables} for loop in loops]
    out, done = [], set()
    for a in kept:
        k = next((i for i, m in enumerate(members) if a.target in m), None)
        if k is None:
            out.append(a)
            continue
        if k in done:
            continue
        done.add(k)
        group = [b for b in kept if b.target in members[k]]
        exprs = [_resolve(b.expr, alias) for b in group]
        vs = tuple(b.target for b in group)
        res = tuple(v - e for v, e in zip(vs, exprs))
        jac = tuple(tuple(fast_diff(r, v) for v in vs) for r in res)
        out.append(ImplicitBlock(vs, res, jac, ", ".join(loops[k].elements), k))
    return out


def eliminate_derivative_causality(eqs: EquationSet, kept: list[Assignment], rates: list,
                                   diags: list, alias: dict | None = None) -> list[Assignment] | None:
    """Storage elements in derivative causality, eliminated.

    Each such element D writes z_D := d/dt s_D, where s_D (its q or p) is a
    function of its port variable, which the integral states fix: s_D = S(x, t).
    Then z = ∂S/∂x · f(x, u, z) + ∂S/∂t, which is linear in z for the junction
    structures bond graphs produce; solving it reflects D's mass or compliance
    onto the independent states (two rigidly coupled inertias become one
    inertia J1 + n²J2). Why elimination rather than a DAE solver: the result
    is an ordinary ẋ = f that every scipy integrator, the Jacobian and the
    linearisation handle unchanged, and the states stay the independent ones.
    Returns the assignments with z_D := solution first, or None on failure.
    """
    alias = alias or {}
    ddt = [a for a in kept if a.expr.has(Ddt)]
    rest = [a for a in kept if not a.expr.has(Ddt)]
    z = [a.target for a in ddt]
    full: dict = {}
    for a in rest:
        full[a.target] = a.expr.xreplace(full) if full else a.expr
    f = [r.xreplace(full) for r in rates]
    states = set(eqs.states)
    inputs = set(eqs.inputs)
    eqns = []
    for a in ddt:
        (arg,) = a.expr.args
        # the argument may name variables sorted after it (the Ddt edge does not order):
        # resolve aliases until stable, then substitute the kept assignments
        S = _resolve(arg, alias).xreplace(full)
        bad = S.free_symbols & (set(z) | inputs)
        if bad:
            what = "its own rate" if bad & set(z) else "input(s) " + ", ".join(sorted(map(str, bad & inputs)))
            diags.append(error("BGC501", f"{a.origin} is in derivative causality and its state depends on "
                               f"{what}; the time derivative of an input is not available yet", None,
                               subject=a.origin))
            return None
        rate = sp.Add(*[fast_diff(S, x) * fi for x, fi in zip(eqs.states, f) if x in S.free_symbols])
        rate += fast_diff(S, TIME)
        eqns.append(a.target - rate)
    try:
        A, b = sp.linear_eq_to_matrix([sp.expand(e) for e in eqns], z)
        if A.free_symbols & set(z):
            raise ValueError("nonlinear")
        sol = A.LUsolve(b)
    except (ValueError, ZeroDivisionError, NotImplementedError) as exc:
        diags.append(error("BGC501", "derivative causality of " + ", ".join(a.origin for a in ddt)
                           + f" could not be eliminated ({exc})", None, subject=ddt[0].origin))
        return None
    front = [Assignment(zi, sp.cancel(si) if sp.count_ops(si) < 400 else si, a.origin)
             for zi, si, a in zip(z, sol, ddt)]
    del states
    return front + rest


def _explicit_assignments(eqs: EquationSet, diags: list):
    """Aliases folded, exp∘log simplified, nonlinear loops as implicit blocks, derivative
    causality eliminated: (kept, alias, rates, nonlinear loops), or None (BGC501 in diags)."""
    nonlinear = [loop for loop in eqs.loops if not loop.linear]
    if nonlinear and eqs.derivative:
        diags.append(error("BGC501", "a model with both derivative causality and a nonlinear algebraic loop "
                           "is not simulated yet", None, subject=eqs.derivative[0]))
        return None
    kept, alias = fold_aliases(eqs.assignments)
    rates = [_resolve(r, alias) for r in eqs.rates]
    loop_vars = {sym(v) for loop in eqs.loops for v in loop.variables}
    kept = simplify_exp_log(kept, loop_vars)
    if nonlinear:
        kept = _implicit_blocks(kept, alias, nonlinear)
    if eqs.derivative:
        kept = eliminate_derivative_causality(eqs, kept, rates, diags, alias)
        if kept is None:
            return None
    return kept, alias, rates, nonlinear


def derivative_causality_problems(eqs: EquationSet) -> list[Diagnostic]:
    """Why `bgc simulate` would refuse the model (BGC501), for `bgc check`: only a model
    with derivative causality can be refused, and only then is the elimination tried
    (the rest of the reduction, f and the Jacobian, is not built)."""
    diags: list[Diagnostic] = []
    if eqs.derivative:
        _explicit_assignments(eqs, diags)
    return diags


def reduce_equations(eqs: EquationSet, jacobian: bool = True) -> tuple[StateEquations | None, list[Diagnostic]]:
    diags: list[Diagnostic] = []
    got = _explicit_assignments(eqs, diags)
    if got is None:
        return None, diags
    kept, alias, rates, nonlinear = got
    # substitute only what the state rates and stored energies use: a signal read only by
    # a controller or an output stays a sorted assignment (fully substituting a chain of
    # clamps grows exponentially with its depth)
    energies_raw = [(n, _resolve(e, alias)) for n, e in eqs.energies]
    roots = set().union(*[r.free_symbols for r in rates], *[e.free_symbols for _, e in energies_raw])
    full: dict = {}
    for a in needed_items(kept, roots):
        if isinstance(a, ImplicitBlock):  # its variables stay symbols: f is implicit there
            continue
        full[a.target] = a.expr.xreplace(full) if full else a.expr
    f = tuple(r.xreplace(full) for r in rates)
    has_jac = jacobian and not nonlinear
    jac, audit_jac, jac_items = (), (), ()
    if has_jac:
        # the audit powers' rows too: implicit solvers then see the audit integrals' coupling
        audit = [sp.Add(*[_resolve(e, alias) for _, e in terms]) for terms in (eqs.supplied, eqs.dissipated)]
        jac_items, rows = forward_jacobian(kept, list(rates) + audit, eqs.states)
        jac = tuple((i, j, d) for i, row in enumerate(rows[:len(rates)]) for j, d in row)
        audit_jac = tuple((i, j, d) for i, row in enumerate(rows[len(rates):]) for j, d in row)
    energies = tuple((n, e.xreplace(full)) for n, e in energies_raw)
    outputs = {k: _resolve(v, alias) for k, v in alias.items()}  # inside a loop an alias may name another
    return StateEquations(eqs, f, jac, tuple(kept), outputs, tuple(rates), energies, has_jac,
                          jac_items, audit_jac), diags


def derivative_symbol(target: sp.Symbol, j: int) -> sp.Symbol:
    """The symbol of ∂target/∂x_j in generated code (a leading underscore: no model name has one)."""
    return sym(f"_d{j}_{target.name}")


def _accumulate(expr: sp.Expr, deriv: dict, index: dict) -> dict:
    """{j: ∂expr/∂x_j} by the chain rule through the symbols expr reads: states (∂ = 1) and
    compact targets whose own derivatives are known. A sum is taken term by term, so a
    long sum (the total dissipated power) costs linear time."""
    acc: dict = {}
    for term in (expr.args if expr.is_Add else (expr,)):
        for d in term.free_symbols:
            if d in index:
                dd = {index[d]: sp.Integer(1)}
            else:
                dd = deriv.get(d)
                if not dd:
                    continue
            pd = fast_diff(term, d)
            if pd == 0:
                continue
            for j, v in dd.items():
                acc.setdefault(j, []).append(pd if v == 1 else pd * v)
    out = {}
    for j in sorted(acc):
        v = sp.Add(*acc[j])
        if v != 0:
            out[j] = v
    return out


def forward_jacobian(items, exprs, states) -> tuple[tuple, list]:
    """∂exprs/∂states in forward mode over the sorted assignments.

    Each compact target v := e(w...) gets ∂v/∂x_j = Σ_w ∂e/∂w · ∂w/∂x_j for the states x_j
    it depends on; a derivative that is not a number or a symbol becomes an assignment of
    its own (derivative_symbol), so that every intermediate and every partial derivative
    is computed once, as in the rates themselves. Returns (items, rows): the assignments
    to evaluate, in order (the targets the derivatives read, each followed by its
    derivatives), and for each expr the sorted [(j, ∂expr/∂x_j)] over its nonzero entries.
    The pattern of the rows is the Jacobian's sparsity, known at compile time.
    """
    index = {s: j for j, s in enumerate(states)}
    roots = set().union(*[e.free_symbols for e in exprs]) if exprs else set()
    deriv: dict = {}
    out: list = []
    seen: dict = {}   # derivative expression -> the symbol that already holds it (value numbering)
    for a in needed_items(items, roots):
        if isinstance(a, ImplicitBlock):
            raise ValueError("forward_jacobian: implicit blocks have no symbolic Jacobian")
        out.append(a)
        dv = _accumulate(a.expr, deriv, index)
        for j, v in dv.items():
            if _is_alias(v):          # a number or ±symbol: used in place
                continue
            if v in seen:             # the same slope elsewhere (1/m of every mass): computed once
                dv[j] = seen[v]
                continue
            s = derivative_symbol(a.target, j)
            out.append(Assignment(s, v, a.origin))
            seen[v] = dv[j] = s
        deriv[a.target] = dv
    rows = [sorted(_accumulate(e, deriv, index).items()) for e in exprs]
    return tuple(out), rows
