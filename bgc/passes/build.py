"""Pass 1: validated model file → BondGraph.

Checks names, bonds, ports and arities, and parses every law with the safe
expression parser. Collects every problem before returning; a diagnostic about
a bond points at the offending element or port name inside the bond text.

The spec may be partial (see `schema.validate_model`): names that were declared
but failed validation are known to be broken, so that references to them do
not produce a second, misleading error.
"""
from __future__ import annotations

import difflib
import keyword
import re
from dataclasses import replace

from ..elements import REGISTRY
from ..errors import Diagnostic, Span, error
from ..expr import Namespace, Unresolved, parse_expression
from ..elements.registry import PortDecl
from ..ir import Bond, BondGraph, Element, ElementPort, End, Input, Law, Parameter
from ..naming import RESERVED, TIME, sym, valid_name
from ..schema import ModelFile
from ..source import SourceDoc, one_line, value_at

# kept for callers that match bond strings themselves
BOND_RE = re.compile(r"^\s*([A-Za-z0-9_.]+)\s*->\s*([A-Za-z0-9_.]+)\s*$")
_END_RE = re.compile(r"^[A-Za-z0-9_]+(\.[A-Za-z0-9_]+)*$")
_WRONG_ARROWS = ("-->", "=>", "→", "⟶", "—>", "–>", "<-", "←", "- >", "->>")
_ELEMENT_HAS_LAWS = "laws" in getattr(Element, "__dataclass_fields__", {})
_ARTICLE = {"element": "an element", "input": "an input", "parameter": "a parameter", "bond": "a bond",
            "signal": "a signal", "discrete variable": "a discrete variable"}


def _variables_of(name: str, kind) -> list[str]:
    if kind.is_junction:
        return []
    if len(kind.ports) == 1:
        out = [f"{name}.e", f"{name}.f"]
        if kind.state:
            out.append(f"{name}.{kind.state}")
        return out
    return [f"{name}.{p.name}.{v}" for p in kind.ports for v in ("e", "f")]


class ModelNamespace(Namespace):
    """Names visible in one element's law."""

    def __init__(self, graph_names: "_Names", element: str, kind, own: tuple[str, ...], law_key: str | None = None):
        self.g, self.element, self.kind, self.own, self.law_key = graph_names, element, kind, own, law_key

    def candidates(self):
        out = list(self.g.params) + list(self.g.inputs) + list(self.own) + ["t"]
        if self.kind.modulated:
            out += list(self.g.sensors)
            for n, k in self.g.elements.items():
                out += _variables_of(n, REGISTRY[k])
        return out

    def _law(self) -> str:
        return f"the '{self.law_key}' law" if self.law_key else "this law"

    def resolve(self, parts):
        name = ".".join(parts)
        if name in self.own:  # the law's own variables, e.g. q, or in.f of a two-port
            return sym(f"{self.element}.{name}")
        parts = self.g.normalise(tuple(parts))
        if len(parts) == 1:
            n = parts[0]
            if n == "t":
                return TIME
            if n in self.own:
                return sym(f"{self.element}.{n}")
            if n in self.g.params or n in self.g.inputs or n in self.g.broken:
                return sym(n)
            if n in self.g.signals or n in self.g.discrete:
                return self._model_var(n, name)
            if n in self.g.sensors:
                var = self.g.sensors[n]
                return self._model_var(f"{n}.{var}", name)
            if n in {"q", "p", "e", "f"}:
                other = [l.key for l in self.kind.laws if n in l.own]
                hint = (f"the '{other[0]}' law of {self.kind.name} is a function of {n}" if other else None)
                own = ", ".join(self.own) if self.own else "none: a constant or an expression of parameters, " \
                    "inputs and t"
                return Unresolved(f"'{n}' is not a variable of {self._law()} of {self.kind.name} "
                                  f"'{self.element}' (its variables: {own})", "BGC306", hint)
            if n in self.g.elements:
                kind = REGISTRY[self.g.elements[n]]
                vs = _variables_of(n, kind)
                if not vs:
                    return Unresolved(f"'{n}' is a {kind.name}-junction; name a variable of a bond on it, "
                                      "e.g. 'b1.e'", "BGC303")
                return Unresolved(f"'{n}' is an element; name one of its variables ({', '.join(vs)})",
                                  "BGC303", f"did you mean '{vs[0]}'?")
            return f"unknown name '{n}'"
        var = self.g.variable(parts)
        if var is None:
            head = parts[0]
            if head in self.g.broken:
                return sym(name)
            if head in self.g.params or head in self.g.inputs:
                what = "parameter" if head in self.g.params else "input"
                return Unresolved(f"'{head}' is {'a' if what == 'parameter' else 'an'} {what}, "
                                  f"so '{name}' means nothing", "BGC303", f"write '{head}'")
            if head in self.g.elements:
                vs = _variables_of(head, REGISTRY[self.g.elements[head]])
                close = difflib.get_close_matches(name, vs, n=1)
                kind = REGISTRY[self.g.elements[head]]
                have = f"its variables: {', '.join(vs)}" if vs else "a junction has no variables of its own"
                return Unresolved(f"unknown variable '{name}' ({kind.name} '{head}': {have})", "BGC303",
                                  f"did you mean '{close[0]}'?" if close else None)
            if head in self.g.bonds:
                return Unresolved(f"unknown variable '{name}' (bond '{head}' has variables {head}.e and {head}.f)",
                                  "BGC303")
            return f"unknown variable '{name}'"
        return self._model_var(var, name)

    def _model_var(self, var, name):
        if not self.kind.modulated and var not in self.g.bound_inputs:
            # (an input of a submodel that its user drives stays an input for the submodel's laws)
            mod = "M" + self.kind.name
            hint = (f"use {mod}, the modulated {self.kind.name}, whose law may use any model variable"
                    if mod in REGISTRY else None)
            return Unresolved(f"'{name}' is a model variable; a {self.kind.name} law may use only "
                              "parameters, inputs and t", "BGC306", hint)
        self.g.used.add(var)
        return sym(var)


class _Names:
    def __init__(self, params, inputs, elements, bonds, broken=frozenset(), signals=None, discrete=()):
        self.params, self.inputs, self.elements, self.bonds = params, inputs, elements, bonds
        self.broken = frozenset(broken)
        self.signals = dict(signals or {})      # block name -> signal kind name
        self.field_ports: dict[str, tuple] = {}
        self.discrete = set(discrete)
        self.sensors = {n: REGISTRY[k].measures for n, k in elements.items() if REGISTRY[k].measures}
        self.used: set[str] = set()

    hierarchical = False  # set when the model was elaborated from instances (names with dots)
    bound_inputs: frozenset = frozenset()

    def normalise(self, parts: tuple[str, ...]) -> tuple[str, ...]:
        """('front', 'tyre', 'q') -> ('front.tyre', 'q') when 'front.tyre' is a name of the model."""
        if len(parts) < 2 or not self.hierarchical:
            return parts
        for k in range(len(parts), 1, -1):
            head = ".".join(parts[:k])
            if (head in self.params or head in self.inputs or head in self.elements or head in self.bonds
                    or head in self.signals or head in self.discrete or head in self.broken):
                return (head,) + parts[k:]
        return parts

    def variable(self, parts: tuple[str, ...]) -> str | None:
        head = parts[0]
        if head in self.signals and len(parts) == 2:
            from ..elements.signals import SIGNAL_KINDS
            return ".".join(parts) if parts[1] in SIGNAL_KINDS[self.signals[head]].states else None
        if head in self.elements:
            kind = REGISTRY[self.elements[head]]
            if kind.is_junction:
                return None
            if kind.field:
                ports = {p.name for p in self.field_ports.get(head, ())}
                if len(parts) == 3 and parts[1] in ports and parts[2] in {"e", "f", kind.state or "e"}:
                    return ".".join(parts)
                return None
            if len(parts) == 2 and parts[1] in {"e", "f", "q", "p"} and len(kind.ports) == 1:
                return ".".join(parts)
            if (len(parts) == 3 and parts[1] in {p.name for p in kind.ports}
                    and parts[2] in {"e", "f"}):
                return ".".join(parts)
            return None
        if head in self.bonds and len(parts) == 2 and parts[1] in {"e", "f"}:
            return ".".join(parts)
        return None


class _BadEnd:
    """A bond end that already produced a diagnostic (or refers to a broken element)."""

    def __init__(self, element: str | None):
        self.element = element


def _split_bond(text: str):
    """'a -> b' → (tail, tail_start, head, head_start) or (None, message, where, hint)."""
    arrows = [m.start() for m in re.finditer(re.escape("->"), text)]
    if not arrows:
        for wrong in _WRONG_ARROWS:
            k = text.find(wrong)
            if k >= 0:
                hint = ("write 'b -> a': the arrow points the way power flows" if wrong in ("<-", "←")
                        else "write '->' (a hyphen and a greater-than sign)")
                return None, f"'{wrong.strip()}' is not a bond arrow", (k, k + len(wrong)), hint
        return None, "a bond needs an arrow '->'", None, "write 'a -> b' (power flows from a to b)"
    if len(arrows) > 1 and not text.startswith("->>"):
        k = arrows[1]
        return None, "a bond has exactly one arrow '->'", (k, k + 2), "write one bond per list entry"
    k = arrows[0]
    left, right = text[:k], text[k + 2:]
    ls = len(left) - len(left.lstrip())
    rs = len(right) - len(right.lstrip())
    tail, head = left.strip(), right.strip()
    if not tail:
        return None, "the bond has no element before '->'", (k, k + 2), "write 'a -> b'"
    if not head:
        return None, "the bond has no element after '->'", (k, k + 2), "write 'a -> b'"
    return tail, ls, head, k + 2 + rs


def build_graph(spec: ModelFile, doc: SourceDoc) -> tuple[BondGraph | None, list[Diagnostic]]:
    diags: list[Diagnostic] = []
    taken: dict[str, str] = {}      # name -> what it names ("parameter", "input", "element", "bond")
    taken_at: dict[str, Span] = {}  # name -> where it was first declared
    broken = frozenset(getattr(spec, "_broken", None) or ())
    # names declared but invalid are still taken (a second declaration is still a clash)
    for section, what in (("parameters", "parameter"), ("inputs", "input"), ("elements", "element")):
        declared = doc.data.get(section) if isinstance(doc.data, dict) else None
        for name in (declared if isinstance(declared, dict) else ()):
            if name in broken and name not in taken:
                taken[name], taken_at[name] = what, doc.span((section, name), key=True)

    scoped = getattr(doc, "scoped", frozenset())

    def claim(name: str, what: str, path: tuple):
        span = doc.span(path, key=True)
        if name in scoped and all(valid_name(x) for x in name.split(".")):
            pass  # a hierarchical name made by the elaboration: its parts were checked where declared
        elif not valid_name(name):
            why = ("names may not contain '__'" if "__" in name else
                   "letters, digits and underscores, starting with a letter")
            diags.append(error("BGC101", f"{what} name '{name}' is not a valid identifier ({why})", span,
                               subject=name))
        elif name in RESERVED:
            diags.append(error("BGC202", f"{what} name '{name}' is reserved", span, subject=name,
                               notes=(f"reserved names: {', '.join(sorted(RESERVED))}",)))
        elif keyword.iskeyword(name):
            diags.append(error("BGC202", f"{what} name '{name}' is a Python keyword and cannot be used "
                               "in expressions or generated code", span, subject=name))
        if name in taken:
            diags.append(error("BGC202", f"{what} name '{name}' is already used by {_ARTICLE[taken[name]]}", span,
                               subject=name, notes=(f"first defined at {taken_at[name]}",)))
        else:
            taken[name] = what
            taken_at[name] = span

    if spec.model and not valid_name(spec.model):
        fixed = re.sub(r"[^A-Za-z0-9]+", "_", spec.model).strip("_")
        diags.append(error("BGC101", f"model name {spec.model!r} is not an identifier (letters, digits and "
                           "underscores, starting with a letter)", doc.span(("model",)), subject="model",
                           suggestion=f"write model: {fixed}" if valid_name(fixed) else None))
    params = []
    for name, p in spec.parameters.items():
        claim(name, "parameter", ("parameters", name))
        params.append(Parameter(name, float(p.value), p.unit, p.description, doc.span(("parameters", name), key=True),
                                getattr(p, "latex", None)))
    inputs = []
    for name, i in spec.inputs.items():
        claim(name, "input", ("inputs", name))
        inputs.append(Input(name, i.unit, i.description, float(i.default), doc.span(("inputs", name), key=True)))
    kinds = {}
    field_ports: dict[str, tuple] = {}  # fields declare their ports per element
    for name, el in spec.elements.items():
        claim(name, "element", ("elements", name))
        kinds[name] = el.type
        if REGISTRY[el.type].field:
            ports_decl = getattr(el, "ports", None) or []
            seen_p = set()
            for i, pn in enumerate(ports_decl):
                if not valid_name(pn) or pn in seen_p:
                    diags.append(error("BGC101", f"field '{name}': port name '{pn}' is "
                                       + ("used twice" if pn in seen_p else "not a valid identifier"),
                                       doc.span(("elements", name, "ports", i)), subject=name))
                seen_p.add(pn)
            field_ports[name] = tuple(PortDecl(pn, "in") for pn in ports_decl)

    # ------------------------------------------------------------ bonds: text → ends
    suppress: set[str] = set(getattr(doc.hierarchy, "quiet", ()) or ())  # elements whose bond count is wrong
    # only because a bond was rejected (here, or by the elaboration)
    quiet_all = False            # a bond entry could not be read at all: any bond count may be off
    raw_bonds = []  # (index in the file, tail, tail location, head, head location, options, span, text)
    for i, entry in enumerate(spec.bonds):
        path = ("bonds", i)
        span = doc.span(path)
        if entry is None:  # rejected by the schema pass: its elements' bond counts mean nothing
            raw = value_at(doc.data, path)
            if isinstance(raw, dict):
                for v in (raw.get("from"), raw.get("to")):
                    if isinstance(v, str):
                        suppress.add(v.partition(".")[0].strip())
            else:
                quiet_all = True
            continue
        if isinstance(entry, str):
            res = _split_bond(entry)
            if res[0] is None:
                _, msg, where, hint = res
                loc = doc.sub_span(path, *where) if where else span
                diags.append(error("BGC210", f"malformed bond '{entry.strip()}': {msg}", loc, suggestion=hint,
                                   subject=f"bond {i + 1}"))
                for token in re.findall(r"[A-Za-z][A-Za-z0-9_]*", entry):
                    suppress.add(token)
                continue
            tail, ts, head, hs = res
            raw_bonds.append((i, tail, (path, ts), head, (path, hs), None, span, f"{tail} -> {head}"))
        else:
            raw_bonds.append((i, entry.from_, (path + ("from",), 0), entry.to, (path + ("to",), 0), entry, span,
                              f"{entry.from_} -> {entry.to}"))
    bond_names = {}
    for n, (i, tail, _, head, _, opts, span, _) in enumerate(raw_bonds):
        name = (opts.name if opts is not None else None) or f"b{i + 1}"
        if opts is not None and opts.name:
            claim(name, "bond", ("bonds", i, "name"))
        elif name in taken:
            diags.append(error("BGC202", f"automatic bond name '{name}' clashes with {_ARTICLE[taken[name]]}; "
                               "give the bond a name", span, subject=name,
                               suggestion=f"write {{from: {tail}, to: {head}, name: ...}}"))
        bond_names[n] = name

    def locate(loc, start: int, end: int) -> Span:
        where, base = loc
        if isinstance(where[-1], str) and where[-1] in ("from", "to"):  # mapping entry: a string of its own
            return doc.sub_span(where, start, end) if doc.has(where) else doc.span(where)
        return doc.sub_span(where, base + start, base + end)

    def parse_end(text: str, loc, label: str, n: int):
        if text in kinds:
            el, port, port_at = text, None, None
        elif text in broken:
            return _BadEnd(text)
        else:
            if not _END_RE.match(text):
                diags.append(error("BGC210", f"bond {label}: '{text}' is not an element name or 'element.port'",
                                   locate(loc, 0, len(text)), subject=bond_names[n]))
                return _BadEnd(re.split(r"[^A-Za-z0-9_]", text)[0] or None)
            el, _, port = text.partition(".")
            longer = text.rpartition(".")[0]
            if el not in broken and longer in kinds:  # a hierarchical element: front.gear.in
                el, port = longer, text.rpartition(".")[2]
            elif "." in port and el not in broken:
                diags.append(error("BGC210", f"bond {label}: '{text}' is not an element name or 'element.port'",
                                   locate(loc, 0, len(text)), subject=bond_names[n]))
                return _BadEnd(el)
            port_at = len(el) + 1
        if el in broken:
            return _BadEnd(el)
        if el not in kinds:
            close = difflib.get_close_matches(el, list(kinds), n=1)
            if close:  # the element meant is probably the one suggested: its bond count is off too
                suppress.add(close[0])
            diags.append(error("BGC203", f"bond {label} refers to missing element '{el}'", locate(loc, 0, len(el)),
                               subject=bond_names[n], suggestion=f"did you mean '{close[0]}'?" if close else None))
            return _BadEnd(None)
        kind = REGISTRY[kinds[el]]
        if kind.is_junction:
            if port is not None:
                diags.append(error("BGC204", f"bond {label}: {kind.name}-junction '{el}' has no named ports",
                                   locate(loc, port_at - 1, port_at + len(port)), subject=bond_names[n],
                                   suggestion=f"write '{el}'"))
                return _BadEnd(el)
            return End(el, "")
        names = [p.name for p in field_ports.get(el, kind.ports)]
        if port is None:
            if len(names) == 1:
                return End(el, names[0])
            diags.append(error("BGC204", f"bond {label}: {kind.name} '{el}' has ports {' and '.join(names)}; "
                               f"say which one, e.g. '{el}.{names[0]}'", locate(loc, 0, len(el)),
                               subject=bond_names[n], suggestion=f"write '{el}.{names[0]}' or '{el}.{names[-1]}'"))
            return _BadEnd(el)
        if port not in names:
            close = difflib.get_close_matches(port, names, n=1)
            if len(names) == 1:
                sugg = f"write '{el}' (a one-port element needs no port name)"
            else:
                sugg = f"did you mean '{el}.{close[0]}'?" if close else None
            diags.append(error("BGC204", f"bond {label}: {kind.name} '{el}' has no port '{port}' "
                               f"(ports: {', '.join(names)})", locate(loc, port_at, port_at + len(port)),
                               subject=bond_names[n], suggestion=sugg))
            return _BadEnd(el)
        return End(el, port)

    bonds: list[Bond] = []
    used_ports: dict[tuple[str, str], tuple[str, int]] = {}
    junction_bonds: dict[str, list] = {n: [] for n, k in kinds.items() if REGISTRY[k].is_junction}
    port_bonds: dict[tuple[str, str], tuple[int, int]] = {}
    for n, (i, tail, tloc, head, hloc, opts, span, text) in enumerate(raw_bonds):
        label = f"'{bond_names[n]}' ({text})"
        t = parse_end(tail, tloc, label, n)
        h = parse_end(head, hloc, label, n)
        if isinstance(t, _BadEnd) or isinstance(h, _BadEnd):
            for end in (t, h):
                if end is not None and end.element:
                    suppress.add(end.element)
            continue
        if t.element == h.element:
            diags.append(error("BGC209", f"bond {label} connects '{t.element}' to itself", span,
                               subject=bond_names[n]))
            suppress.add(t.element)
            continue
        ok = True
        for end, text_end, loc in ((t, tail, tloc), (h, head, hloc)):
            kind = REGISTRY[kinds[end.element]]
            if kind.is_junction:
                continue
            key = (end.element, end.port)
            if key in used_ports:
                first, _ = used_ports[key]
                where = locate(loc, 0, len(text_end))
                if len(kind.ports) == 1:
                    diags.append(error("BGC207", f"{kind.name} '{end.element}' already has bond {first}; bond "
                                       f"{label} would be a second one (a one-port element takes exactly one bond)",
                                       where, subject=end.element))
                else:
                    diags.append(error("BGC205", f"port '{end.element}.{end.port}' already has bond {first}; "
                                       f"bond {label} connects to it too (a port takes exactly one bond)",
                                       where, subject=end.element))
                ok = False
        if not ok:
            for end in (t, h):
                suppress.add(end.element)
            continue
        index = len(bonds)
        for which, end in ((0, t), (1, h)):
            if REGISTRY[kinds[end.element]].is_junction:
                junction_bonds[end.element].append((index, which))
            else:
                used_ports[(end.element, end.port)] = (label, index)
                port_bonds[(end.element, end.port)] = (index, which)
        stroke = opts.stroke or opts.prefer_stroke if opts is not None else None
        bonds.append(Bond(index, bond_names[n], t, h, span,
                          stroke=stroke, stroke_fixed=bool(opts is not None and opts.stroke),
                          description=opts.description if opts is not None else None,
                          pseudo=bool(opts is not None and getattr(opts, "pseudo", False))))

    # ------------------------------------------------------------ arity, ports and laws
    elements: list[Element] = []
    names = _Names({p.name for p in params}, {i.name for i in inputs}, kinds, {b.name for b in bonds}, broken,
                   {n: sg.type for n, sg in (getattr(spec, "signals", None) or {}).items()},
                   set(getattr(spec, "discrete", None) or ()))
    names.field_ports = field_ports
    names.hierarchical = bool(scoped)
    names.bound_inputs = frozenset(getattr(doc.hierarchy, "bound_inputs", ()) or ())
    open_ports = _interface(spec, kinds, doc, diags)
    open_ends = set(open_ports.values())
    for name, el in spec.elements.items():
        kind = REGISTRY[el.type]
        span = doc.span(("elements", name), key=True)
        ports: list[ElementPort] = []
        quiet = quiet_all or name in suppress
        if kind.is_junction:
            jb = junction_bonds[name]
            if len(jb) < 2 - ((name, "") in open_ends) and not quiet:
                have = "no bonds" if not jb else "only one bond"
                diags.append(error("BGC208", f"{kind.name}-junction '{name}' has {have}; "
                                   "a junction needs at least two", span, subject=name,
                                   suggestion=("remove it and connect its bond directly" if jb else None)))
            for index, which in jb:
                # sign at a junction: +1 for a bond pointing into it (the junction is the head)
                ports.append(ElementPort("", index, +1 if which == 1 else -1))
        else:
            for pd in field_ports.get(name, kind.ports):
                key = (name, pd.name)
                if key not in port_bonds:
                    if quiet or key in open_ends:
                        continue
                    if len(kind.ports) == 1 and not kind.field:
                        diags.append(error("BGC207", f"{kind.name} '{name}' has no bond (a one-port element "
                                           "takes exactly one bond)", span, subject=name,
                                           suggestion=f"connect it, e.g. '- j -> {name}'"))
                    else:
                        diags.append(error("BGC206", f"port '{pd.name}' of {kind.name} '{name}' is left open "
                                           "(every port of a two-port takes one bond)", span, subject=name,
                                           suggestion=f"connect it, e.g. '- {name}.{pd.name} -> j'"
                                           if pd.direction == "out" else f"connect it, e.g. '- j -> {name}.{pd.name}'"))
                    continue
                index, which = port_bonds[key]
                into = which == 1
                sign = +1 if (pd.direction == "in") == into else -1
                ports.append(ElementPort(pd.name, index, sign))
        laws: list[Law] = []
        if kind.field:
            laws, d = _field_laws(name, kind, el, field_ports.get(name, ()), names, doc)
            diags += d
        for key in (() if kind.field else kind.law_keys()):
            value = getattr(el, key, None)
            if value is None:
                continue
            lpath = ("elements", name, key)
            lspan = doc.span(lpath)
            ns = ModelNamespace(names, name, kind, kind.law(key).own, key)
            expr, d = parse_expression(value, ns, lspan, doc.raw(lpath), subject=name)
            diags += [_with_subject(x, name, kind.name, key) for x in d]
            if expr is not None:
                laws.append(Law(key, expr, str(value), lspan))
        extra = {"laws": tuple(laws)} if _ELEMENT_HAS_LAWS else {}
        elements.append(Element(name, el.type, laws[0] if laws else None, tuple(ports), span, el.description,
                                **extra))

    aux = []
    for var in sorted(names.used):
        parts = var.split(".")
        if len(parts) == 2 and parts[1] in {"q", "p"}:
            kind = REGISTRY[kinds[parts[0]]]
            if kind.state != parts[1]:
                aux.append(var)
    signals, discrete, controllers, events, d = _build_hybrid(spec, doc, names, claim)
    diags += d
    for var in sorted(names.used - set(aux)):
        owner, _, last = var.rpartition(".")
        if last in {"q", "p"} and owner in kinds:
            if REGISTRY[kinds[owner]].state != last:
                aux.append(var)
    interface = tuple((p, el, port) for p, (el, port) in open_ports.items())
    for p, el, port in interface:
        if (el, port) in port_bonds:
            diags.append(error("BGC206", f"port '{p}' names '{el}" + (f".{port}" if port else "") + "', which "
                               "already has a bond inside the model; name a junction or a free port",
                               doc.span(("ports", p)), subject=p))
    graph = BondGraph(spec.model or "", doc.file, spec.description, tuple(params), tuple(inputs),
                      tuple(elements), tuple(bonds), tuple(aux), signals, discrete, controllers, events,
                      pseudo=tuple(b.name for b in bonds if b.pseudo), interface=interface)
    return graph, one_line(diags)


def _interface(spec, kinds: dict, doc: SourceDoc, diags: list) -> dict:
    """The declared ports of a submodel: port -> (element, element port or "" for a junction)."""
    out: dict = {}
    scoped = getattr(doc, "scoped", frozenset())
    for p, v in (getattr(spec, "ports", None) or {}).items():
        target = (v if isinstance(v, str) else v.to).strip()
        path = ("ports", p) if isinstance(v, str) else ("ports", p, "to")
        if not valid_name(p) and p not in scoped:  # 'hub.x': a component of a vector port
            diags.append(error("BGC101", f"port name '{p}' is not a valid identifier", doc.span(("ports", p), key=True),
                               subject=p))
            continue
        el, port = target, ""
        if target not in kinds:
            el, _, port = target.rpartition(".")
        if el not in kinds:
            close = difflib.get_close_matches(target, list(kinds), n=1)
            diags.append(error("BGC204", f"port '{p}' stands for '{target}', which is no junction, element or "
                               "element port of this model", doc.span(path), subject=p,
                               suggestion=f"did you mean '{close[0]}'?" if close else None))
            continue
        kind = REGISTRY[kinds[el]]
        names = [x.name for x in kind.ports] if not (kind.field or kind.is_junction) else None
        if kind.is_junction:
            if port:
                diags.append(error("BGC204", f"port '{p}': a junction has no named ports", doc.span(path), subject=p,
                                   suggestion=f"write '{el}'"))
                continue
        elif kind.field:
            pass  # field ports are declared per element; a wrong one is found as an unknown port later
        elif not port:
            if len(names) != 1:
                diags.append(error("BGC204", f"port '{p}': {kind.name} '{el}' has ports {' and '.join(names)}; "
                                   "say which one", doc.span(path), subject=p, suggestion=f"write '{el}.{names[0]}'"))
                continue
            port = names[0]
        elif port not in names:
            diags.append(error("BGC204", f"port '{p}': {kind.name} '{el}' has no port '{port}' "
                               f"(ports: {', '.join(names)})", doc.span(path), subject=p))
            continue
        out[p] = (el, port)
    return out


_FIELD_OWN = {"CF": ("q", "f"), "IF": ("p", "e"), "RF": ("f", "e")}


def _field_laws(name, kind, el, ports, names, doc):
    """A field's laws: one Law per port ('effort.V'), or the mass matrix as a sympy Matrix."""
    import sympy as sp
    diags: list[Diagnostic] = []
    laws: list[Law] = []
    port_names = [p.name for p in ports]
    for key in kind.law_keys():
        value = getattr(el, key, None)
        if value is None:
            continue
        lpath = ("elements", name, key)
        letters = {"effort": {"CF": ("q", "f"), "RF": ("f",)}, "flow": {"IF": ("p", "e"), "RF": ("e",)},
                   "mass_matrix": {"IF": ()}}[key].get(kind.name, ())
        own = tuple(f"{l}_{p}" for l in letters for p in port_names)
        ns = ModelNamespace(names, name, kind, own, key)
        if key == "mass_matrix":
            rows = []
            for i, row in enumerate(value):
                cells = []
                for j, cell in enumerate(row):
                    expr, d = parse_expression(cell, ns, doc.span(lpath + (i, j)), doc.raw(lpath + (i, j)),
                                               subject=name)
                    diags += [_with_subject(x, name, kind.name, key) for x in d]
                    cells.append(expr)
                rows.append(cells)
            if all(c is not None for r in rows for c in r):
                if len({len(r) for r in rows}) != 1:
                    diags.append(error("BGC101", f"field '{name}': mass_matrix rows differ in length",
                                       doc.span(lpath), subject=name))
                else:
                    laws.append(Law(key, sp.Matrix(rows), str(value), doc.span(lpath)))
            continue
        for p in value:
            if p not in port_names:
                close = difflib.get_close_matches(p, port_names, n=1)
                diags.append(error("BGC204", f"field '{name}': '{key}' names port '{p}', which is not in its "
                                   f"ports ({', '.join(port_names)})", doc.span(lpath + (p,), key=True),
                                   subject=name, suggestion=f"did you mean '{close[0]}'?" if close else None))
        missing = [p for p in port_names if p not in value]
        if missing:
            diags.append(error("BGC211", f"field '{name}': '{key}' has no expression for port(s) "
                               f"{', '.join(missing)}", doc.span(lpath, key=True), subject=name))
        for p, text in value.items():
            if p not in port_names:
                continue
            expr, d = parse_expression(text, ns, doc.span(lpath + (p,)), doc.raw(lpath + (p,)), subject=name)
            diags += [_with_subject(x, name, kind.name, f"{key}.{p}") for x in d]
            if expr is not None:
                laws.append(Law(f"{key}.{p}", expr, str(text), doc.span(lpath + (p,))))
    return laws, diags


class _Modulated:
    """Stands in for an element kind in the namespace of signals, controllers and events:
    they may read any model variable."""

    def __init__(self, name):
        self.name, self.modulated, self.laws = name, True, ()


def _build_hybrid(spec, doc, names: "_Names", claim):
    """Signal blocks, discrete variables, controllers and events → IR, every expression
    parsed with the safe parser in a namespace that sees every model variable."""
    from ..elements.signals import SIGNAL_KINDS
    from ..ir import Controller, Discrete, Event, SignalBlock
    diags: list[Diagnostic] = []
    scoped = getattr(doc, "scoped", frozenset())
    sig_specs = getattr(spec, "signals", None) or {}
    disc_specs = getattr(spec, "discrete", None) or {}
    for name in sig_specs:
        claim(name, "signal", ("signals", name))
    for name in disc_specs:
        claim(name, "discrete variable", ("discrete", name))
    names.signals.update({n: s.type for n, s in sig_specs.items()})
    names.discrete.update(disc_specs)

    def parse(value, path, subject, what):
        ns = ModelNamespace(names, subject, _Modulated(what), ())
        expr, d = parse_expression(value, ns, doc.span(path), doc.raw(path), subject=subject)
        diags.extend(replace(x, message=f"{what} '{subject}': {x.message}") for x in d)
        return expr

    signals = []
    for name, sp_ in sig_specs.items():
        kind = SIGNAL_KINDS[sp_.type]
        values = []
        for f in kind.fields:
            v = getattr(sp_, f.name, None)
            if v is None:
                continue
            path = ("signals", name, f.name)
            if f.form == "expr":
                v = parse(v, path, name, "signal")
            elif f.form == "exprs":
                v = tuple(parse(x, path + (i,), name, "signal") for i, x in enumerate(v))
                v = None if any(x is None for x in v) else v
            elif f.form in ("numbers", "matrix"):
                v = tuple(tuple(r) for r in v) if f.form == "matrix" else tuple(v)
            if v is not None:
                values.append((f.name, v))
        if len(values) == sum(1 for f in kind.fields if getattr(sp_, f.name, None) is not None):
            signals.append(SignalBlock(name, sp_.type, tuple(values), doc.span(("signals", name), key=True),
                                       sp_.description))
    discrete = [Discrete(n, float(d.initial), d.unit, d.description, doc.span(("discrete", n), key=True))
                for n, d in disc_specs.items()]
    states_ok = set()
    for n, k in names.elements.items():
        if REGISTRY[k].state:
            states_ok.add(f"{n}.{REGISTRY[k].state}")
    for n, k in names.signals.items():
        states_ok |= {f"{n}.{v}" for v in SIGNAL_KINDS[k].states}

    def targets(mapping, section, owner, allow_states):
        out = []
        for target, value in mapping.items():
            path = (section, owner, "update" if section == "controllers" else "set", target)
            if target.split(".")[0] in names.broken:
                continue  # inside an instance that already has a reported problem
            if target not in names.discrete and not (allow_states and target in states_ok):
                allowed = "a discrete variable" + (" or a state" if allow_states else "")
                close = difflib.get_close_matches(target, sorted(names.discrete | (states_ok if allow_states else set())), n=1)
                diags.append(error("BGC303", f"{section[:-1]} '{owner}': '{target}' is not {allowed}",
                                   doc.span(path, key=True), subject=owner,
                                   suggestion=f"did you mean '{close[0]}'?" if close else
                                   "declare it under 'discrete:'"))
                continue
            expr = parse(value, path, owner, section[:-1])
            if expr is not None:
                out.append((target, expr))
        return tuple(out)

    controllers = []
    for n, c in (getattr(spec, "controllers", None) or {}).items():
        if not valid_name(n) and n not in scoped:
            diags.append(error("BGC101", f"controller name '{n}' is not a valid identifier",
                               doc.span(("controllers", n), key=True), subject=n))
        controllers.append(Controller(n, float(c.period), float(c.offset), targets(c.update, "controllers", n, False),
                                      doc.span(("controllers", n), key=True)))
    events = []
    direction = {"rising": 1, "falling": -1, "both": 0}
    for n, e in (getattr(spec, "events", None) or {}).items():
        if not valid_name(n) and n not in scoped:
            diags.append(error("BGC101", f"event name '{n}' is not a valid identifier",
                               doc.span(("events", n), key=True), subject=n))
        cond = parse(e.when, ("events", n, "when"), n, "event")
        sets = targets(e.set, "events", n, True)
        if cond is not None:
            events.append(Event(n, cond, direction[e.direction], sets, doc.span(("events", n), key=True)))
    return tuple(signals), tuple(discrete), tuple(controllers), tuple(events), diags


def _with_subject(d: Diagnostic, name: str, kind: str | None = None, key: str | None = None) -> Diagnostic:
    if d.message.startswith("element"):
        return d
    where = f"element '{name}'" + (f" ({kind} {key})" if kind and key else "")
    return replace(d, message=f"{where}: {d.message}", subject=d.subject or name)
