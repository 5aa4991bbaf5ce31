"""Frozen values handed from pass to pass.

BondGraph (from `passes.build`) → CausalGraph (from `passes.causality`) →
EquationSet (from `passes.equations`) → StateEquations (from `passes.reduce`).
Order is declaration order everywhere; every user-visible object keeps its span.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from .errors import Span


@dataclass(frozen=True)
class Parameter:
    name: str
    value: float
    unit: str | None = None
    description: str | None = None
    span: Span | None = None
    latex: str | None = None


@dataclass(frozen=True)
class Input:
    name: str
    unit: str | None = None
    description: str | None = None
    default: float = 0.0
    span: Span | None = None


@dataclass(frozen=True)
class Law:
    key: str
    expr: sp.Expr
    text: str
    span: Span | None = None


@dataclass(frozen=True)
class End:
    element: str
    port: str


@dataclass(frozen=True)
class ElementPort:
    name: str
    bond: int        # index into BondGraph.bonds
    sign: int        # +1 when the bond follows the port's nominal power direction


@dataclass(frozen=True)
class Element:
    name: str
    kind: str
    law: Law | None                  # the (first) law; kinds with several laws use `laws`
    ports: tuple[ElementPort, ...]
    span: Span | None = None
    description: str | None = None
    laws: tuple[Law, ...] = ()

    def port(self, name: str) -> ElementPort:
        return next(p for p in self.ports if p.name == name)


@dataclass(frozen=True)
class Bond:
    index: int
    name: str
    tail: End        # power flows from tail ...
    head: End        # ... to head
    span: Span | None = None
    stroke: str | None = None        # "from" | "to": end that receives effort
    stroke_fixed: bool = False
    description: str | None = None
    pseudo: bool = False

    def end(self, which: int) -> End:
        return self.tail if which == 0 else self.head


@dataclass(frozen=True)
class SignalBlock:
    """A signal block: `values` maps each given field to a sympy expression, a tuple of
    expressions, a tuple of numbers or a tuple of tuples (2-D table data)."""

    name: str
    kind: str
    values: tuple[tuple[str, object], ...]
    span: Span | None = None
    description: str | None = None


@dataclass(frozen=True)
class Discrete:
    """A discrete variable: piecewise constant, changed only by controllers and events."""

    name: str
    initial: float
    unit: str | None = None
    description: str | None = None
    span: Span | None = None


@dataclass(frozen=True)
class Controller:
    """A sampled-data controller: every `period` s (from `offset`), the `updates` are
    evaluated with the values just before the sample and assigned together."""

    name: str
    period: float
    offset: float
    updates: tuple[tuple[str, sp.Expr], ...]
    span: Span | None = None


@dataclass(frozen=True)
class Event:
    """When `condition` crosses zero in `direction` (+1 rising, -1 falling, 0 both), the
    `sets` are applied (to discrete variables or states) and integration restarts."""

    name: str
    condition: sp.Expr
    direction: int
    sets: tuple[tuple[str, sp.Expr], ...]
    span: Span | None = None


@dataclass(frozen=True)
class BondGraph:
    name: str
    file: str
    description: str | None
    parameters: tuple[Parameter, ...]
    inputs: tuple[Input, ...]
    elements: tuple[Element, ...]
    bonds: tuple[Bond, ...]
    aux_states: tuple[str, ...] = ()   # e.g. "flywheel.q": ∫ flow of a non-C element, used by a modulus
    signals: tuple[SignalBlock, ...] = ()
    discrete: tuple[Discrete, ...] = ()
    controllers: tuple[Controller, ...] = ()
    events: tuple[Event, ...] = ()
    pseudo: tuple[str, ...] = ()       # bonds declared pseudo (effort·flow is not power)
    interface: tuple = ()              # (port, element, element port or "") of a submodel left open

    def element(self, name: str) -> Element:
        return self._by_name[name]

    @property
    def _by_name(self) -> dict:
        d = self.__dict__.get("_cache")
        if d is None:
            d = {e.name: e for e in self.elements}
            object.__setattr__(self, "_cache", d)
        return d


@dataclass(frozen=True)
class BondCausality:
    bond: int
    effort_end: int          # 0: the tail imposes effort, 1: the head imposes effort
    reason: str              # "fixed", "integral", "derivative", "preferred", "arbitrary", "propagated"
    origin: str | None       # element or bond whose choice led here
    parent: int | None       # the bond whose causality implied this one (None for a choice)

    @property
    def stroke(self) -> str:
        # the stroke sits at the end that receives effort
        return "to" if self.effort_end == 0 else "from"


@dataclass(frozen=True)
class CausalGraph:
    graph: BondGraph
    bonds: tuple[BondCausality, ...]                  # one per bond, same order
    preference: str                                   # "integral" | "derivative"
    integral: tuple[str, ...]                         # storage elements in integral causality
    derivative: tuple[str, ...]                       # storage elements in derivative causality
    states: tuple[str, ...]                           # state names, stable order
    choices: tuple[str, ...] = ()                     # log of SCAP's choices, for explanations
    complete: bool = True

    def sets_effort(self, element: str, bond: int) -> bool:
        b = self.graph.bonds[bond]
        c = self.bonds[bond]
        which = 0 if b.tail.element == element else 1
        return c.effort_end == which


@dataclass(frozen=True)
class Assignment:
    """target := expr, written by `origin` (an element or a bond)."""

    target: sp.Symbol
    expr: sp.Expr
    origin: str


@dataclass(frozen=True)
class ImplicitBlock:
    """A nonlinear algebraic loop kept implicit: 0 = residuals(variables, ...),
    solved by Newton's method at every evaluation (jacobian = ∂residuals/∂variables)."""

    variables: tuple[sp.Symbol, ...]
    residuals: tuple[sp.Expr, ...]
    jacobian: tuple[tuple[sp.Expr, ...], ...]
    origin: str
    index: int = 0

    @property
    def free_symbols(self) -> set:
        out = set()
        for r in self.residuals:
            out |= r.free_symbols
        return out - set(self.variables)


@dataclass(frozen=True)
class AlgebraicLoop:
    variables: tuple[str, ...]
    elements: tuple[str, ...]
    linear: bool


@dataclass(frozen=True)
class EquationSet:
    """Sorted causal equations: evaluating `assignments` in order computes every
    bond and element variable from states x, inputs u, parameters p and time t;
    then ẋ_i = rates[i]."""

    causal: CausalGraph
    states: tuple[sp.Symbol, ...]
    rates: tuple[sp.Expr, ...]                       # in terms of assigned variables
    inputs: tuple[sp.Symbol, ...]
    parameters: tuple[sp.Symbol, ...]
    assignments: tuple[Assignment, ...]             # sorted: each uses only earlier targets
    loops: tuple[AlgebraicLoop, ...] = ()
    state_origin: tuple[str, ...] = ()              # element owning each state
    energies: tuple[tuple[str, sp.Expr], ...] = ()   # stored energy of each integral C/I
    supplied: tuple[tuple[str, sp.Expr], ...] = ()   # power delivered by each source
    dissipated: tuple[tuple[str, sp.Expr], ...] = () # power absorbed by each R
    derivative: tuple[str, ...] = ()                 # storage elements in derivative causality
    discrete: tuple[sp.Symbol, ...] = ()             # appended to the inputs in generated code
    initial: tuple[float, ...] = ()                  # default initial value of each state
    tables: tuple = ()                               # lookup-table data, indexed by Interp1/Interp2
    discrete_initial: tuple[float, ...] = ()
    controllers: tuple[Controller, ...] = ()
    events: tuple[Event, ...] = ()                   # the model's events and those of relay blocks
    transfers: tuple[str, ...] = ()                  # entries of `dissipated` that bridge into a pseudo part
    pseudo_elements: tuple[str, ...] = ()            # elements wholly in pseudo parts (left out of the audit)
    modulated: tuple[str, ...] = ()                  # storages whose energy depends on t, inputs or other states
    pseudo_fed: tuple[str, ...] = ()                 # sources of the true part driven by pseudo-part variables


@dataclass(frozen=True)
class StateEquations:
    """ẋ = f(x, u, p, t) with f reduced to states, inputs, parameters and t;
    jacobian: (i, j, ∂f_i/∂x_j) for the nonzero entries, over the compact targets and the
    derivative assignments of jac_items (not substituted down to the states)."""

    equations: EquationSet
    f: tuple[sp.Expr, ...]
    jacobian: tuple[tuple[int, int, sp.Expr], ...]
    compact: tuple                                  # Assignment | ImplicitBlock, aliases removed, for code
    outputs: dict = field(default_factory=dict)     # alias target -> expr over compact targets/states
    rates: tuple[sp.Expr, ...] = ()                 # ẋ in terms of compact targets (for code)
    energies: tuple[tuple[str, sp.Expr], ...] = ()  # stored energies in terms of states and parameters
    has_jacobian: bool = True                       # False when implicit blocks make ∂f/∂x numeric
    jac_items: tuple = ()                           # assignments the Jacobian entries read (forward mode)
    audit_jacobian: tuple[tuple[int, int, sp.Expr], ...] = ()  # ∂(supplied, dissipated power)/∂x

    @property
    def blocks(self) -> tuple:
        return tuple(a for a in self.compact if isinstance(a, ImplicitBlock))
