"""Elaboration: a model built from submodel instances → one flat model.

Runs on the parsed YAML, before the schema pass. Each definition (a model file,
or an entry under `submodels:`) is checked on its own first, once however many
instances use it; its problems point into its own file and name the instances.
Then every instance is copied into the parent with its names prefixed by the
instance path (`front.tyre`, `front.k`, `front.b3`), parameter overrides and
input bindings applied, and the parent's bonds to instance ports (`front.hub`)
redirected to what the port stands for. The result is an ordinary model whose
spans still point into the files each part came from, so every later pass works
on it unchanged.

Expressions are renamed, not evaluated: the names at the root of each dotted
chain that the definition declares get the prefix (`k*q` → `front.k*q`); the text
is re-parsed by the safe parser like any other.
"""
from __future__ import annotations

import ast
import difflib
import os
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import Diagnostic, Span, error, has_errors
from ..naming import RESERVED, valid_name
from ..source import SourceDoc, file_problem, load_source, printable

MAX_DEPTH = 16  # instances inside instances
SECTIONS = ("parameters", "inputs", "elements", "bonds", "signals", "discrete", "controllers", "events")
_DROP = ("instances", "submodels")


@dataclass
class Instance:
    """One use of a submodel, as `bgc check` reports it."""

    path: str                    # hierarchical name: 'front' or 'car.front'
    definition: str              # what `model:` said
    file: str                    # the file the definition is in
    span: Span                   # where it is instantiated
    ports: dict = field(default_factory=dict)       # port -> flat target ('front.j_hub', 'front.gear.in')
    port_bonds: dict = field(default_factory=dict)  # port -> names of the bonds that connect it
    parameters: dict = field(default_factory=dict)  # overrides

    def to_json(self) -> dict:
        return {"path": self.path, "definition": self.definition, "file": self.file,
                "line": self.span.line, "ports": dict(self.ports), "port_bonds": dict(self.port_bonds),
                "parameters": dict(self.parameters)}


@dataclass
class Hierarchy:
    instances: list = field(default_factory=list)
    broken: set = field(default_factory=set)  # instances with a reported problem: later passes stay quiet
    bound_inputs: set = field(default_factory=set)  # submodel inputs driven by the parent (now signals)
    quiet: set = field(default_factory=set)  # elements whose bond count is off because of a reported bond

    def owner(self, name: str) -> Instance | None:
        """The innermost instance a hierarchical name belongs to."""
        best = None
        for inst in self.instances:
            if name.startswith(inst.path + ".") and (best is None or len(inst.path) > len(best.path)):
                best = inst
        return best


def elaborate(doc: SourceDoc) -> tuple[SourceDoc, list[Diagnostic]]:
    """Flatten `doc` when it has instances; otherwise return it as it is."""
    if not isinstance(doc.data, dict) or not any(doc.data.get(k) for k in _DROP):
        return doc, []
    return _Elaborator().run(doc, ())


def definition_files(path: str | Path) -> list[Path]:
    """Every model file `path` depends on through instances (for cache keys)."""
    out: list[Path] = []
    todo = [Path(path)]
    while todo:
        p = todo.pop()
        doc, _ = load_source(p)
        if doc is None or not isinstance(doc.data, dict):
            continue
        subs = doc.data.get("submodels") if isinstance(doc.data.get("submodels"), dict) else {}
        uses = []
        for owner in [doc.data] + [d for d in subs.values() if isinstance(d, dict)]:
            inst = owner.get("instances")
            uses += list(inst.values()) if isinstance(inst, dict) else []
        for raw in uses:
            m = raw.get("model") if isinstance(raw, dict) else None
            if isinstance(m, str) and m not in subs:
                f = p.parent / m
                if m.strip() and file_problem(f) is None and (f := f.resolve()) not in out and len(out) < 1000:
                    out.append(f)
                    todo.append(f)
    return out


# ---------------------------------------------------------------- renaming


def prefix_expression(text, prefix: str, heads: set, replace: dict | None = None) -> object:
    """`text` with `prefix` put before every name chain whose root is in `heads`, and
    the plain names in `replace` replaced by their (parenthesised) text."""
    if not isinstance(text, str):
        return text
    from ..expr import _Source
    src = _Source(text)
    try:
        tree = ast.parse(src.src, mode="eval")
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return text  # the definition's own check has reported it
    called = {id(n.func) for n in ast.walk(tree) if isinstance(n, ast.Call)}
    dotted = {id(n.value) for n in ast.walk(tree) if isinstance(n, ast.Attribute)}
    replace = replace or {}
    edits = {}
    for n in ast.walk(tree):
        if not isinstance(n, ast.Name) or id(n) in called:
            continue
        k = src.text_offset(src.char(n.col_offset))
        if n.id in replace and id(n) not in dotted:
            edits[k] = (len(n.id), f"({replace[n.id]})")
        elif n.id in heads:
            edits[k] = (0, prefix)
    for k in sorted(edits, reverse=True):
        cut, new = edits[k]
        text = text[:k] + new + text[k + cut:]
    return text


def _rewrite(value, fn, skip=("type", "description", "ports", "unit", "source", "latex")):
    """Every string inside an element or signal entry, laws and lists included, through fn."""
    if isinstance(value, str):
        return fn(value)
    if isinstance(value, list):
        return [_rewrite(v, fn, ()) for v in value]
    if isinstance(value, dict):
        return {k: (v if k in skip else _rewrite(v, fn, ())) for k, v in value.items()}
    return value


def _split_end(text: str) -> tuple[str, str]:
    head, _, rest = text.partition(".")
    return head, rest


def _bond_ends(entry):
    """(tail, head, tail offset, head offset) of a bond entry, or None when unreadable."""
    from .build import _split_bond
    if isinstance(entry, str):
        res = _split_bond(entry)
        if res[0] is None:
            return None
        tail, ts, head, hs = res
        return tail, head, ts, hs
    if isinstance(entry, dict) and isinstance(entry.get("from"), str) and isinstance(entry.get("to"), str):
        return entry["from"].strip(), entry["to"].strip(), None, None
    return None


def _names_of(data: dict) -> set:
    """Every name a flat model declares (bond default names included)."""
    out = set()
    for sec in ("parameters", "inputs", "elements", "signals", "discrete"):
        v = data.get(sec)
        if isinstance(v, dict):
            out |= set(v)
    for i, b in enumerate(data.get("bonds") or ()):
        name = b.get("name") if isinstance(b, dict) else None
        out.add(name if isinstance(name, str) else f"b{i + 1}")
    return out


# ---------------------------------------------------------------- the pass


class _Elaborator:
    def __init__(self):
        self.loaded: dict = {}       # resolved path -> (SourceDoc | None, diagnostics)
        self.checked: dict = {}      # definition key -> (flat doc, ok)
        self.reported: set = set()

    def load(self, path: Path):
        key = str(path)
        if key not in self.loaded:
            self.loaded[key] = load_source(path)
        return self.loaded[key]

    def subdoc(self, doc: SourceDoc, name: str) -> SourceDoc:
        """A definition under `submodels:` as a document of its own (same file, same text)."""
        prefix = ("submodels", name)
        n = len(prefix)
        raw = doc.data["submodels"][name]
        data = {"bgc": 1, "model": name, **raw}
        key_span = doc.span(prefix, key=True)
        spans = {(): doc.spans.get(prefix, (key_span, None)), ("bgc",): (key_span, None),
                 ("model",): (key_span, None)}
        spans.update({p[n:]: s for p, s in doc.spans.items() if p[:n] == prefix and len(p) > n})
        if not isinstance(raw.get("submodels"), dict) and isinstance(doc.data.get("submodels"), dict):
            # definitions in one file see each other (a cycle among them is found by the stack)
            data["submodels"] = doc.data["submodels"]
            spans.update({p: s for p, s in doc.spans.items() if p[:1] == ("submodels",) and p[:n] != prefix})
        extents = {p[n:]: e for p, e in doc.extents.items() if p[:n] == prefix and len(p) > n}
        flagged = frozenset(p[n:] for p in doc.flagged if p[:n] == prefix)
        return SourceDoc(doc.file, doc.text, data, spans, extents, flagged, dict(doc.sources))

    def definition(self, key, def_doc: SourceDoc, stack):
        """Check a definition on its own (once); returns (flat doc, ok, diagnostics)."""
        if key in self.checked:
            return self.checked[key] + ([],)
        from ..schema import validate_model
        from .build import build_graph
        flat, diags = self.run(def_doc, stack) if isinstance(def_doc.data, dict) and any(
            def_doc.data.get(k) for k in _DROP) else (def_doc, [])
        if not has_errors(diags):
            # checked with its vector parts expanded; merged unexpanded, so that the user's
            # vector bonds to its ports are expanded together with it
            from .multibond import expand_multibonds
            scalar, d = expand_multibonds(flat)
            diags += d
            expanded = not has_errors(d)
            spec, d = validate_model(scalar)
            diags += d
            if spec is not None and expanded and not has_errors(d):
                _, d = build_graph(spec, scalar)
                diags += d
        ok = not has_errors(diags)
        self.checked[key] = (flat, ok)
        return flat, ok, diags

    def run(self, doc: SourceDoc, stack) -> tuple[SourceDoc, list[Diagnostic]]:
        data = doc.data
        diags: list[Diagnostic] = []
        out = {k: v for k, v in data.items() if k not in _DROP}
        for sec in SECTIONS:
            v = out.get(sec)
            out[sec] = (list(v) if sec == "bonds" else dict(v)) if isinstance(v, (list, dict)) else (
                [] if sec == "bonds" else {})
        spans = {p: s for p, s in doc.spans.items() if not p or p[0] not in _DROP}
        extents = {p: e for p, e in doc.extents.items() if p and p[0] not in _DROP}
        flagged = set(p for p in doc.flagged if p and p[0] not in _DROP)
        sources = dict(doc.sources)
        scoped = set(doc.scoped)
        hierarchy = Hierarchy()
        subs = data.get("submodels") or {}
        if not isinstance(subs, dict):
            diags.append(error("BGC101", "'submodels' must be a mapping of name: definition",
                               doc.span(("submodels",))))
            subs = {}
        for name, raw in subs.items():
            if not isinstance(raw, dict):
                diags.append(error("BGC101", f"submodel '{name}' must be a mapping (a model without 'bgc' "
                                   "and 'model')", doc.span(("submodels", name)), subject=name))
            elif "bgc" in raw or "model" in raw:
                k = "bgc" if "bgc" in raw else "model"
                diags.append(error("BGC101", f"submodel '{name}': '{k}' belongs to a model file, not to a "
                                   "definition inside one", doc.span(("submodels", name, k), key=True), subject=name))
        instances = data.get("instances") or {}
        if not isinstance(instances, dict):
            diags.append(error("BGC101", "'instances' must be a mapping of name: {model: ...}",
                               doc.span(("instances",))))
            instances = {}
        if len(stack) > MAX_DEPTH:
            return doc, [error("BGC702", f"instances nested more than {MAX_DEPTH} deep", doc.span(("instances",)))]
        own = _names_of(out)
        n_own = len(out["bonds"])
        ports_of: dict[str, dict] = {}
        broken: set = set()
        from pydantic import ValidationError
        from ..schema import InstanceSpec, _map_errors
        for iname, raw in instances.items():
            ipath = ("instances", iname)
            ispan = doc.span(ipath, key=True)
            if not valid_name(iname) or iname in RESERVED:
                diags.append(error("BGC101", f"instance name '{iname}' is not a valid identifier", ispan,
                                   subject=iname))
                broken.add(iname)
                continue
            if iname in own:
                diags.append(error("BGC202", f"instance name '{iname}' is already used in this model", ispan,
                                   subject=iname))
                broken.add(iname)
                continue
            try:
                spec = InstanceSpec.model_validate(raw)
            except ValidationError as exc:
                diags += _map_errors(doc, exc, ipath, InstanceSpec)
                broken.add(iname)
                continue
            m = spec.model.strip()
            if m in subs and isinstance(subs[m], dict):
                key = (doc.file, m)
                def_doc = None if key in self.checked else self.subdoc(doc, m)  # built once per definition
                shown = f"submodel '{m}'"
            else:
                f = Path(os.path.normpath(Path(doc.file).parent / m))
                problem = file_problem(f) if m else "the name is empty"
                if problem is not None:
                    close = difflib.get_close_matches(m, list(subs), n=1)
                    shown_m = printable(m if len(m) <= 60 else m[:57] + "...")
                    missing = problem in ("No such file or directory", "the name is empty")
                    diags.append(error("BGC701", f"instance '{iname}': no submodel '{shown_m}' (neither a "
                                       "definition under 'submodels:' nor a file next to this one"
                                       + ("" if missing else f": {problem}") + ")",
                                       doc.span(ipath + ("model",)), subject=iname,
                                       suggestion=f"did you mean '{close[0]}'?" if close else None))
                    broken.add(iname)
                    continue
                key = str(f.resolve())
                def_doc, d = self.load(f)
                if key not in self.reported:
                    diags += d
                if def_doc is None:
                    self.reported.add(key)
                    broken.add(iname)
                    continue
                sources[def_doc.file] = def_doc.text
                sources.update(def_doc.sources)
                shown = f"'{m}'"
            chain = list(stack) + [key]
            if key in stack:
                names = " → ".join((k[1] if isinstance(k, tuple) else Path(k).name) for k in chain)
                diags.append(error("BGC702", f"instance '{iname}': {shown} contains itself ({names})",
                                   doc.span(ipath + ("model",)), subject=iname))
                broken.add(iname)
                continue
            flat, ok, d = self.definition(key, def_doc, tuple(chain))
            where = f"{doc.span(ipath, key=True)}"
            if key not in self.reported:
                self.reported.add(key)
                note = f"in {shown}, instantiated as '{iname}' at {where}"
                diags += [x if not x.is_error else _noted(x, note) for x in d]
            sources.update(flat.sources)
            if not ok:
                broken.add(iname)
                continue
            ports_of[iname] = self.merge(doc, flat, iname, spec, out, spans, extents, flagged, scoped,
                                         hierarchy, diags, m)
        used = {(raw.get("model") or "").strip() for raw in instances.values() if isinstance(raw, dict)
                and isinstance(raw.get("model"), str)}
        for name, raw in subs.items():  # definitions nobody instantiates are still checked
            key = (doc.file, name)
            if name in used or key in self.checked or key in stack or not isinstance(raw, dict) \
                    or "bgc" in raw or "model" in raw:
                continue
            _, _, d = self.definition(key, self.subdoc(doc, name), tuple(stack) + (key,))
            if key not in self.reported:
                self.reported.add(key)
                diags += [x if not x.is_error else _noted(x, f"in submodel '{name}' (not instantiated)")
                          for x in d]
        # the parent's bonds: instance ports -> what they stand for
        by_path = {x.path: x for x in hierarchy.instances}
        for i, entry in enumerate(list(out["bonds"][:n_own])):
            ends = _bond_ends(entry)
            if ends is None:
                continue
            tail, head, ts, hs = ends
            new = []
            changed = False
            for which, (text, off) in enumerate(((tail, ts), (head, hs))):
                inst, port = _split_end(text)
                if inst not in instances:
                    new.append((text, off))
                    continue
                changed = True
                loc = (doc.sub_span(("bonds", i), off, off + len(text)) if off is not None
                       else doc.span(("bonds", i, "from" if which == 0 else "to")))
                if inst in broken:
                    new.append((None, loc))
                    hierarchy.broken.add(inst)
                    continue
                ports = ports_of.get(inst, {})
                port, dot, comp = port.partition(".")  # 'hub.x': one component of a vector port
                if port not in ports:
                    close = difflib.get_close_matches(port, list(ports), n=1)
                    have = ", ".join(ports) or "none"
                    msg = (f"bond end '{text}': name a port of instance '{inst}' ({have})" if not port else
                           f"bond end '{text}': instance '{inst}' has no port '{port}' (its ports: {have})")
                    diags.append(error("BGC204", msg, loc, subject=inst,
                                       suggestion=f"did you mean '{inst}.{close[0]}'?" if close else None))
                    new.append((None, loc))
                    hierarchy.broken.add(text)  # this end only: the rest of the instance is sound
                    # whichever port was meant now misses its bond: no second message about that
                    hierarchy.quiet |= {t.rpartition(".")[0] if t.rpartition(".")[0] not in ("", inst) else t
                                        for t in ports.values()} | set(ports.values())
                    continue
                new.append((ports[port] + dot + comp, loc))
                owner = by_path[inst]
                bname = entry.get("name") if isinstance(entry, dict) and isinstance(entry.get("name"), str) \
                    else f"b{i + 1}"
                owner.port_bonds.setdefault(port, []).append(bname)
            if not changed:
                continue
            if any(t is None for t, _ in new):
                continue  # reported; the end names a broken instance, so build stays quiet about it
            base = dict(entry) if isinstance(entry, dict) else {}
            base["from"], base["to"] = new[0][0], new[1][0]
            out["bonds"][i] = base
            bspan = doc.span(("bonds", i))
            spans[("bonds", i)] = (bspan, None)
            for k, (_, loc) in zip(("from", "to"), new):
                spans[("bonds", i, k)] = (loc if isinstance(loc, Span) else bspan, None)
                extents.pop(("bonds", i, k), None)
        # this model's own ports may name ports of its instances
        raw_ports = out.get("ports")
        if isinstance(raw_ports, dict):
            fixed = {}
            for p, v in raw_ports.items():
                target = v.get("to") if isinstance(v, dict) else v
                if isinstance(target, str):
                    inst, port = _split_end(target.strip())
                    port, dot, comp = port.partition(".")  # 'body.hub.x': a component of a vector port
                    if inst in ports_of and port in ports_of[inst]:
                        target = ports_of[inst][port] + dot + comp
                    elif inst in instances and inst not in broken:
                        diags.append(error("BGC204", f"port '{p}': instance '{inst}' has no port '{port}'",
                                           doc.span(("ports", p)), subject=p))
                fixed[p] = target
            out["ports"] = fixed
        hierarchy.broken |= broken
        for sec in SECTIONS:  # keep the file tidy: no empty sections the author did not write
            if not out[sec] and sec not in data:
                del out[sec]
        flat = SourceDoc(doc.file, doc.text, out, spans, extents, frozenset(flagged), sources,
                         frozenset(scoped), hierarchy)
        return flat, diags

    def merge(self, doc, flat: SourceDoc, iname: str, spec, out, spans, extents, flagged, scoped,
              hierarchy: Hierarchy, diags, definition: str) -> dict:
        """Copy definition `flat` into `out` under prefix `iname.`; returns its ports (flat targets)."""
        P = iname + "."
        d = flat.data
        local = _names_of(d)
        heads = {n.split(".")[0] for n in local}

        # an override that is an expression (of the user's parameters) replaces the parameter
        swap = {k: v.strip() for k, v in spec.parameters.items() if isinstance(v, str) and k in (d.get("parameters") or {})}

        def ren(text):
            return prefix_expression(text, P, heads, swap)

        def name_of(n: str) -> str:
            return P + n

        inputs = d.get("inputs") or {}
        params = d.get("parameters") or {}
        ipath = ("instances", iname)
        for k in spec.parameters:
            if k not in params:
                close = difflib.get_close_matches(k, list(params), n=1)
                diags.append(error("BGC303", f"instance '{iname}': '{definition}' has no parameter '{k}'",
                                   doc.span(ipath + ("parameters", k), key=True), subject=iname,
                                   suggestion=f"did you mean '{close[0]}'?" if close else None))
        for k in spec.inputs:
            if k not in inputs:
                close = difflib.get_close_matches(k, list(inputs), n=1)
                diags.append(error("BGC303", f"instance '{iname}': '{definition}' has no input '{k}'",
                                   doc.span(ipath + ("inputs", k), key=True), subject=iname,
                                   suggestion=f"did you mean '{close[0]}'?" if close else None))
        offset = len(out["bonds"])
        same_file = flat.file == doc.file
        bound = {k for k in spec.inputs if k in inputs}

        def new_path(p: tuple):
            if not p:
                return None
            sec = p[0]
            if sec in ("parameters", "elements", "signals", "discrete") and len(p) >= 2:
                return (sec, name_of(p[1])) + p[2:]
            if sec == "inputs" and len(p) >= 2:
                if p[1] in bound:
                    return None  # becomes a signal; its spans are set below
                return ("inputs", name_of(p[1])) + p[2:]
            if sec == "bonds" and len(p) >= 2 and isinstance(p[1], int):
                return ("bonds", offset + p[1]) + p[2:]
            if sec == "controllers" and len(p) >= 2:
                rest = p[2:]
                if len(rest) >= 2 and rest[0] == "update":
                    rest = ("update", name_of(rest[1])) + rest[2:]
                return ("controllers", name_of(p[1])) + rest
            if sec == "events" and len(p) >= 2:
                rest = p[2:]
                if len(rest) >= 2 and rest[0] == "set" and isinstance(rest[1], str):
                    rest = ("set", ren(rest[1])) + rest[2:]
                return ("events", name_of(p[1])) + rest
            return None

        for p, s in flat.spans.items():
            q = new_path(p)
            if q is not None and q not in spans:
                spans[q] = s
                if same_file and p in flat.extents:
                    extents[q] = flat.extents[p]
                if p in flat.flagged:
                    flagged.add(q)
        # sections
        for k, v in params.items():
            if k in swap:
                continue
            entry = dict(v) if isinstance(v, dict) else {"value": v}
            if k in spec.parameters:
                entry["value"] = spec.parameters[k]
                spans[("parameters", name_of(k), "value")] = (doc.span(ipath + ("parameters", k)), None)
                extents.pop(("parameters", name_of(k), "value"), None)
            out["parameters"][name_of(k)] = entry
            scoped.add(name_of(k))
        for k, v in inputs.items():
            if k in bound:
                desc = v.get("description") if isinstance(v, dict) else None
                hierarchy.bound_inputs.add(name_of(k))
                out["signals"][name_of(k)] = {"type": "function", "expr": spec.inputs[k],
                                              **({"description": desc} if desc else {})}
                key_span = flat.span(("inputs", k), key=True)
                spans[("signals", name_of(k))] = (flat.span(("inputs", k)), key_span)
                spans[("signals", name_of(k), "expr")] = (doc.span(ipath + ("inputs", k)), None)
                if ipath + ("inputs", k) in doc.extents:
                    extents[("signals", name_of(k), "expr")] = doc.extents[ipath + ("inputs", k)]
                spans.pop(("signals", name_of(k), "type"), None)
            else:
                out["inputs"][name_of(k)] = v
            scoped.add(name_of(k))
        for sec in ("elements", "signals"):
            for k, v in (d.get(sec) or {}).items():
                out[sec][name_of(k)] = _rewrite(v, ren)
                scoped.add(name_of(k))
        for k, v in (d.get("discrete") or {}).items():
            out["discrete"][name_of(k)] = v
            scoped.add(name_of(k))
        for k, v in (d.get("controllers") or {}).items():
            if isinstance(v, dict):
                v = dict(v)
                if isinstance(v.get("update"), dict):
                    v["update"] = {name_of(t): ren(e) for t, e in v["update"].items()}
            out["controllers"][name_of(k)] = v
            scoped.add(name_of(k))
        for k, v in (d.get("events") or {}).items():
            if isinstance(v, dict):
                v = dict(v)
                if "when" in v:
                    v["when"] = ren(v["when"])
                if isinstance(v.get("set"), dict):
                    v["set"] = {ren(t): ren(e) for t, e in v["set"].items()}
            out["events"][name_of(k)] = v
            scoped.add(name_of(k))
        for i, entry in enumerate(d.get("bonds") or ()):
            ends = _bond_ends(entry)
            bname = (entry.get("name") if isinstance(entry, dict) and isinstance(entry.get("name"), str)
                     else f"b{i + 1}")
            new = dict(entry) if isinstance(entry, dict) else {}
            if ends is not None:
                new["from"], new["to"] = P + ends[0], P + ends[1]
            new["name"] = name_of(bname)
            out["bonds"].append(new)
            scoped.add(name_of(bname))
            q = ("bonds", offset + i)
            bspan = flat.span(("bonds", i))
            for k in ("from", "to", "name"):
                spans.setdefault(q + (k,), (bspan, None))
            for k in ("from", "to", "name"):
                extents.pop(q + (k,), None)
        ports = {}
        raw_ports = d.get("ports") or {}
        for p, v in raw_ports.items():
            target = v.get("to") if isinstance(v, dict) else v
            ports[p] = P + target.strip()
        inst = Instance(iname, definition, flat.file, doc.span(ipath, key=True), ports, {},
                        dict(spec.parameters))
        hierarchy.instances.append(inst)
        if flat.hierarchy is not None:
            hierarchy.bound_inputs |= {P + n for n in flat.hierarchy.bound_inputs}
            for sub in flat.hierarchy.instances:
                hierarchy.instances.append(Instance(
                    P + sub.path, sub.definition, sub.file, sub.span,
                    {k: P + v for k, v in sub.ports.items()}, {k: [P + b for b in v] for k, v in sub.port_bonds.items()},
                    dict(sub.parameters)))
        return ports


def _noted(d: Diagnostic, note: str) -> Diagnostic:
    from dataclasses import replace
    return replace(d, notes=tuple(d.notes) + (note,))
