"""Multibonds: vector bonds, junctions and elements → scalar ones with component names.

Runs on the parsed YAML after the elaboration of instances and before the schema
pass, so that every later pass (causality, equations, code, results, LaTeX,
diagnostics) sees an ordinary scalar model. An element with `dim: n` (components
x, y, z for n ≤ 3, c1 … cn above) or `components: [u, v, w]` becomes:

- a junction `v`: one junction per component, `v.x`, `v.y`, `v.z`;
- a one-port `J` with a scalar or diagonal law: one element per component, `J.x` …;
  with a full matrix law: a field `J` with ports x, y, z (IF, CF or RF), so that its
  variables are named `J.x.p` either way;
- a two-port `T` with a scalar or diagonal modulus: `T.x`, `T.y`, `T.z` (ports
  `T.x.in` …); with a full matrix M: a junction structure, 1-junctions `T.in.x` on
  the input side, `T.out.x` (0-junctions for TF/MTF, 1-junctions for GY/MGY) on the
  output side and one scalar two-port `T.x_y` per entry that is not a literal zero,
  so that f_out = M f_in, e_in = Mᵀ e_out (TF) or e_in = M f_out, e_out = Mᵀ f_in (GY).

A bond between two ends of dimension n becomes n bonds `b3.x` …; a bond end may
select one component (`v.x`, `T.in.x`, or `hub.x` of an instance port). Ends of
different dimensions are an error at the bond naming both dimensions. Models
without `dim` or `components` anywhere are returned unchanged.
"""
from __future__ import annotations

from dataclasses import dataclass

from ..errors import Diagnostic, Span, error
from ..naming import valid_name
from ..source import SourceDoc

MAX_DIM = 64
ONE_PORTS = frozenset({"C", "I", "R", "MR", "Se", "Sf", "MSe", "MSf", "De", "Df"})
TWO_PORTS = frozenset({"TF", "MTF", "GY", "MGY"})
JUNCTIONS = frozenset({"0", "1"})
VECTOR_KINDS = ONE_PORTS | TWO_PORTS | JUNCTIONS
LAW_KEYS = ("stiffness", "compliance", "capacitance", "effort", "mass", "inertia", "inductance", "flow",
            "resistance", "conductance", "ratio", "modulus")
BOND_OPTIONS = ("stroke", "prefer_stroke", "pseudo", "description")


def default_components(n: int) -> tuple[str, ...]:
    return ("x", "y", "z")[:n] if n <= 3 else tuple(f"c{k + 1}" for k in range(n))


@dataclass
class Vector:
    """One vector element as declared."""

    name: str
    kind: str
    comps: tuple[str, ...]
    matrix: bool = False      # expanded as a field (one-port) or a junction structure (two-port)

    @property
    def what(self) -> str:
        return f"{self.dim}-vector " + (f"{self.kind}-junction" if self.kind in JUNCTIONS else self.kind)

    @property
    def dim(self) -> int:
        return len(self.comps)

    def scalar(self, port: str, k: int) -> str:
        """The scalar bond end of component k at `port` ('' for junctions and one-ports)."""
        c = self.comps[k]
        if self.kind in TWO_PORTS:
            return f"{self.name}.{port}.{c}" if self.matrix else f"{self.name}.{c}.{port}"
        return f"{self.name}.{c}"


def _is_zero(v) -> bool:
    if isinstance(v, bool):
        return False
    if isinstance(v, (int, float)):
        return v == 0
    return isinstance(v, str) and v.strip() in ("0", "0.0", "-0", "+0")


def _scalar_law(v) -> bool:
    return isinstance(v, (int, float, str)) and not isinstance(v, bool)


class _Expander:
    def __init__(self, doc: SourceDoc):
        self.doc = doc
        self.diags: list[Diagnostic] = []
        self.elements: dict = {}
        self.spans = dict(doc.spans)
        self.extents = dict(doc.extents)
        self.flagged = set(doc.flagged)
        self.scoped = set(doc.scoped)
        self.vectors: dict[str, Vector] = {}
        self.failed: set[str] = set()  # vector elements with a reported problem: their bonds stay quiet
        self.new_bonds: list = []      # appended after the file's own bonds (explicit names)
        self._by_entry: dict | None = None  # spans grouped by (section, name)

    # ------------------------------------------------------------ helpers
    def err(self, code, message, path, key=False, **kw):
        self.diags.append(error(code, message, self.doc.span(path, key=key), **kw))

    def copy_spans(self, old: tuple, new: tuple):
        """Spans (and extents) of `old` (a path of two parts) and its sub-paths → `new`."""
        if self._by_entry is None:  # index once: copying stays linear in the model's size
            self._by_entry = {}
            for p, s in self.doc.spans.items():
                self._by_entry.setdefault(p[:2], []).append((p, s))
        for p, s in self._by_entry.get(old, ()):
            if p[:len(old)] == old:
                q = new + p[len(old):]
                self.spans.setdefault(q, s)
                if p in self.doc.extents:
                    self.extents.setdefault(q, self.doc.extents[p])
                if p in self.doc.flagged:
                    self.flagged.add(q)

    def law_item(self, name: str, key: str, new: str, index: tuple):
        """Point the law `key` of scalar element `new` at item `index` of the vector law."""
        src = ("elements", name, key) + index
        dst = ("elements", new, key)
        self.spans[dst] = self.doc.spans.get(src, self.doc.spans.get(("elements", name, key),
                                                                     (self.doc.span(src), None)))
        if src in self.doc.extents:
            self.extents[dst] = self.doc.extents[src]
        else:
            self.extents.pop(dst, None)
        if src in self.doc.flagged:
            self.flagged.add(dst)

    def add_element(self, vec_name: str, new: str, entry: dict):
        self.elements[new] = entry
        self.scoped.add(new)
        self.copy_spans(("elements", vec_name), ("elements", new))
        for key in LAW_KEYS:  # a law given per component points at its own item (set later)
            self.spans.pop(("elements", new, key), None)
            self.extents.pop(("elements", new, key), None)

    # ------------------------------------------------------------ elements
    def dimension(self, name: str, raw: dict) -> tuple[str, ...] | None:
        path = ("elements", name)
        dim, comps = raw.get("dim"), raw.get("components")
        if comps is not None:
            if (not isinstance(comps, list) or not comps or not all(isinstance(c, str) and valid_name(c)
                                                                    for c in comps)):
                self.err("BGC213", f"element '{name}': 'components' must be a list of component names "
                         "(identifiers) such as [x, y, z]", path + ("components",), subject=name)
                return None
            if len(set(comps)) != len(comps):
                self.err("BGC213", f"element '{name}': a component name is given twice in 'components'",
                         path + ("components",), subject=name)
                return None
            if dim is not None and dim != len(comps):
                self.err("BGC212", f"element '{name}': dim {dim!r} but {len(comps)} components are named",
                         path + ("dim",), subject=name)
                return None
            return tuple(comps)
        if isinstance(dim, bool) or not isinstance(dim, int) or not 1 <= dim <= MAX_DIM:
            self.err("BGC213", f"element '{name}': 'dim' must be a whole number from 1 to {MAX_DIM}, got "
                     f"{dim!r}", path + ("dim",), subject=name)
            return None
        return default_components(dim)

    def element(self, name: str, raw: dict):
        kind = str(raw.get("type"))
        path = ("elements", name)
        comps = self.dimension(name, raw)
        if comps is None:
            return
        if kind not in VECTOR_KINDS:
            self.err("BGC213", f"element '{name}': {kind} elements cannot carry a vector ('dim'); vector elements are "
                     f"{', '.join(sorted(VECTOR_KINDS))}", path + (("dim",) if "dim" in raw else ("components",)),
                     key=True, subject=name)
            return
        base = {k: v for k, v in raw.items() if k not in ("dim", "components") and k not in LAW_KEYS}
        laws = {k: raw[k] for k in LAW_KEYS if k in raw}
        n = len(comps)
        vec = Vector(name, kind, comps)
        # keys the scalar checks will refuse go to the first component only: one message, not n
        plain = {k: v for k, v in base.items() if k in ("type", "description")}
        if kind in JUNCTIONS:
            for k, c in enumerate(comps):
                self.add_element(name, f"{name}.{c}", dict(base if k == 0 else plain))
            self.vectors[name] = vec
            return
        from ..elements import REGISTRY
        if not laws and REGISTRY[kind].law_required:
            import difflib
            keys = REGISTRY[kind].law_keys()
            typo = [k for k in base if k not in ("type", "description")]
            close = difflib.get_close_matches(typo[0], keys, n=1) if typo else []
            self.err("BGC211", f"{kind} '{name}' has no law: give one of {', '.join(keys)}"
                     + (f" ('{typo[0]}' is not one)" if typo else ""), path, key=True, subject=name,
                     suggestion=f"did you mean '{close[0]}'?" if close else None)
            return
        shaped = {}
        for key, v in laws.items():
            form = self.law_form(name, key, v, n)
            if form is None:
                return
            shaped[key] = form
        matrix = [k for k, (f, _) in shaped.items() if f == "matrix"]
        if matrix:
            vec.matrix = True
            ok = self.matrix_one_port(vec, base, shaped) if kind in ONE_PORTS else \
                self.matrix_two_port(vec, base, shaped)
            if ok:
                self.vectors[name] = vec
            return
        for k, c in enumerate(comps):
            new = f"{name}.{c}"
            entry = dict(base if k == 0 else plain)
            self.add_element(name, new, entry)
            for key, (form, value) in shaped.items():
                entry[key] = value if form == "scalar" else value[k]
                self.law_item(name, key, new, () if form == "scalar" else (k,) if form == "list" else (k, k))
        self.vectors[name] = vec

    def law_form(self, name: str, key: str, v, n: int):
        """('scalar', v) | ('list', [n]) | ('matrix', [[n]]) — a matrix with zero off-diagonal is a list."""
        path = ("elements", name, key)
        if _scalar_law(v):
            return "scalar", v
        if isinstance(v, list) and len(v) == n and all(_scalar_law(x) for x in v):
            return "list", v
        if (isinstance(v, list) and len(v) == n and all(isinstance(r, list) and len(r) == n for r in v)
                and all(_scalar_law(x) for r in v for x in r)):
            if all(_is_zero(v[i][j]) for i in range(n) for j in range(n) if i != j):
                return "diagonal", [v[i][i] for i in range(n)]
            return "matrix", v
        shape = (f"a list of {len(v)}" if isinstance(v, list) and all(_scalar_law(x) for x in v)
                 else "a matrix that is not " + f"{n}×{n}" if isinstance(v, list) else f"{type(v).__name__}")
        self.err("BGC212", f"element '{name}' has dim {n} but its '{key}' is {shape}: give one value (the same "
                 f"for every component), a list of {n} (the diagonal) or a {n}×{n} matrix", path, subject=name)
        return None

    def matrix_one_port(self, vec: Vector, base: dict, shaped: dict) -> bool:
        name, comps, n = vec.name, vec.comps, vec.dim
        key = next(iter(shaped))
        M = shaped[key][1]
        field = {("I", "mass"): "IF", ("I", "inertia"): "IF", ("C", "stiffness"): "CF",
                 ("R", "resistance"): "RF", ("R", "conductance"): "RF"}.get((vec.kind, key))
        if field is None or len(shaped) != 1:
            self.err("BGC213", f"element '{name}': a full matrix law of a {vec.kind} must be one of: I mass or "
                     "inertia, C stiffness, R resistance or conductance (or give its diagonal)",
                     ("elements", name, key), subject=name)
            return False
        entry = {k: v for k, v in base.items() if k != "type"}
        entry = {"type": field, "ports": list(comps), **entry}
        if field == "IF":
            entry["mass_matrix"] = M
        else:
            var = {"CF": "q", "RF": "e" if key == "conductance" else "f"}[field]
            law = "flow" if key == "conductance" else "effort"
            entry[law] = {comps[i]: " + ".join(f"({M[i][j]})*{var}_{comps[j]}" for j in range(n)
                                               if not _is_zero(M[i][j])) or "0" for i in range(n)}
        self.elements[name] = entry
        self.scoped.add(name)
        return True

    def matrix_two_port(self, vec: Vector, base: dict, shaped: dict) -> bool:
        name, comps, n, kind = vec.name, vec.comps, vec.dim, vec.kind
        key = "ratio" if kind in ("TF", "MTF") else "modulus"
        if key not in shaped:
            return False
        M = shaped[key][1]
        for i in range(n):
            if all(_is_zero(M[i][j]) for j in range(n)) or all(_is_zero(M[j][i]) for j in range(n)):
                self.err("BGC213", f"element '{name}': row or column {comps[i]} of its '{key}' matrix is zero, so "
                         "that component would be connected to nothing", ("elements", name, key), subject=name)
                return False
        out_kind = "0" if kind in ("TF", "MTF") else "1"
        desc = {"description": base["description"]} if "description" in base else {}
        for c in comps:
            self.add_element(name, f"{name}.in.{c}", {"type": "1", **desc})
            self.add_element(name, f"{name}.out.{c}", {"type": out_kind, **desc})
        for i in range(n):
            for j in range(n):
                if _is_zero(M[i][j]):
                    continue
                new = f"{name}.{comps[i]}_{comps[j]}"
                self.add_element(name, new, {**base, key: M[i][j]})
                self.law_item(name, key, new, (i, j))
                # TF: f_out_i = Σ_j M_ij f_in_j; GY: e_in_i = Σ_j M_ij f_out_j
                src, dst = (comps[j], comps[i]) if kind in ("TF", "MTF") else (comps[i], comps[j])
                for suffix, a, b in (("b_in", f"{name}.in.{src}", f"{new}.in"),
                                     ("b_out", f"{new}.out", f"{name}.out.{dst}")):
                    bname = f"{new}.{suffix}"
                    self.new_bonds.append(({"from": a, "to": b, "name": bname}, ("elements", name, key)))
                    self.scoped.add(bname)
        return True

    # ------------------------------------------------------------ bond ends
    def resolve(self, text: str):
        """(dim, vector, port, component index) of a bond end; dim 1 and vector None for scalars."""
        parts = text.split(".")
        for k in range(len(parts), 0, -1):
            head = ".".join(parts[:k])
            vec = self.vectors.get(head)
            if vec is None:
                continue
            rest = parts[k:]
            port = ""
            if vec.kind in TWO_PORTS:
                if not rest or rest[0] not in ("in", "out"):
                    return None
                port, rest = rest[0], rest[1:]
            elif rest and rest[0] == "port" and vec.kind in ONE_PORTS:
                rest = rest[1:]
            if not rest:
                return vec.dim, vec, port, None
            if len(rest) == 1 and rest[0] in vec.comps:
                return 1, vec, port, vec.comps.index(rest[0])
            return None
        return 1, None, "", None

    def end_text(self, r, k: int | None, text: str) -> str:
        dim, vec, port, comp = r
        if vec is None:
            return text
        return vec.scalar(port, comp if comp is not None else k)

    # ------------------------------------------------------------ bonds and ports
    def bonds(self, bonds: list) -> list:
        from .elaborate import _bond_ends
        out = list(bonds)
        for i, entry in enumerate(bonds):
            ends = _bond_ends(entry)
            if ends is None:
                continue
            tail, head, ts, hs = ends
            if any(t == f or t.startswith(f + ".") for t in (tail, head) for f in self.failed):
                continue  # its element's problem is reported
            bname = entry.get("name") if isinstance(entry, dict) and isinstance(entry.get("name"), str) \
                else f"b{i + 1}"
            rs = [self.resolve(tail), self.resolve(head)]
            locs = []
            for which, (text, off) in enumerate(((tail, ts), (head, hs))):
                locs.append(self.doc.sub_span(("bonds", i), off, off + len(text)) if off is not None
                            else self.doc.span(("bonds", i, "from" if which == 0 else "to")))
            bad = False
            for r, text, loc in zip(rs, (tail, head), locs):
                if r is None:
                    vec = self.vectors[max((v for v in self.vectors if text.startswith(v + ".")), key=len)]
                    have = (f"its ports are {vec.name}.in and {vec.name}.out, each with components "
                            if vec.kind in TWO_PORTS else "its components are ")
                    self.diags.append(error("BGC204", f"bond {bname}: '{text}' names no part of the {vec.what} "
                                            f"'{vec.name}' ({have}{', '.join(vec.comps)})", loc,
                                            subject=bname))
                    bad = True
            if bad:
                continue
            dims = [r[0] for r in rs]
            shown = [self.written(t, loc) for t, loc in zip((tail, head), locs)]
            declared = entry.get("dim") if isinstance(entry, dict) else None
            if declared is not None and (isinstance(declared, bool) or not isinstance(declared, int)):
                self.err("BGC213", f"bond {bname}: 'dim' must be a whole number, got {declared!r}",
                         ("bonds", i, "dim"), subject=bname)
                continue
            if dims[0] != dims[1] or (declared is not None and declared != dims[0]):
                what = [f"'{t}' has dimension {d}" for t, d in zip(shown, dims)]
                if declared is not None:
                    what.append(f"the bond says dim {declared}")
                vecs = [r[1] for r in rs if r[1] is not None and r[3] is None]
                whole = [t for r, t in zip(rs, shown) if r[1] is not None and r[3] is None]
                self.diags.append(error(
                    "BGC212", f"bond {bname}: dimension mismatch: {' but '.join(what[:2])}"
                    + (f", and {what[2]}" if len(what) > 2 else ""),
                    self.doc.span(("bonds", i)), subject=bname,
                    notes=tuple(f"'{v.name}' ({v.what}) is declared at "
                                f"{self.doc.span(('elements', v.name), key=True)}" for v in vecs),
                    suggestion=(f"connect one component (e.g. '{whole[0]}.{vecs[0].comps[0]}') or make both "
                                "ends the same dimension") if vecs else None))
                continue
            if all(r[1] is None for r in rs):
                if isinstance(entry, dict) and "dim" in entry:
                    out[i] = {k: v for k, v in entry.items() if k != "dim"}
                continue
            opts = {k: entry[k] for k in BOND_OPTIONS if isinstance(entry, dict) and k in entry}
            if dims[0] == 1:  # a component selection on a scalar bond
                new = {"from": self.end_text(rs[0], 0, tail), "to": self.end_text(rs[1], 0, head), **opts}
                if isinstance(entry, dict) and "name" in entry:
                    new["name"] = entry["name"]
                out[i] = new
                self.end_spans(i, locs)
                continue
            vec = next(r[1] for r in rs if r[1] is not None and r[3] is None)
            for k, c in enumerate(vec.comps):
                new = {"from": self.end_text(rs[0], k, tail), "to": self.end_text(rs[1], k, head),
                       "name": f"{bname}.{c}", **opts}
                self.scoped.add(new["name"])
                if k == 0:
                    out[i] = new
                    self.end_spans(i, locs)
                else:
                    self.new_bonds.append((new, ("bonds", i), locs))
        return out

    def written(self, text: str, loc) -> str:
        """A bond end as the user wrote it: an instance port ('susp.body') rather than the
        junction it was redirected to ('susp.vb')."""
        if not isinstance(loc, Span) or loc.length <= 1 or not self.doc.scoped:
            return text
        source = self.doc.text_of(loc.file)
        lines = source.splitlines() if source else []
        if not 0 < loc.line <= len(lines):
            return text
        raw = lines[loc.line - 1][loc.column - 1:loc.column - 1 + loc.length].strip().strip("'\"")
        return raw if raw and "->" not in raw and ":" not in raw and " " not in raw else text

    def end_spans(self, i: int, locs):
        bspan = self.doc.span(("bonds", i))
        self.spans[("bonds", i)] = (bspan, self.doc.spans.get(("bonds", i), (None, None))[1])
        for k, loc in zip(("from", "to"), locs):
            self.spans[("bonds", i, k)] = (loc if isinstance(loc, Span) else bspan, None)
            self.extents.pop(("bonds", i, k), None)
        self.spans.setdefault(("bonds", i, "name"), (bspan, None))

    def ports(self, ports: dict) -> dict:
        out = {}
        for p, v in ports.items():
            target = v.get("to") if isinstance(v, dict) else v
            r = self.resolve(target.strip()) if isinstance(target, str) else (1, None, "", None)
            if r is None or r[1] is None:
                out[p] = v
                continue
            dim, vec, port, comp = r
            if comp is not None:
                out[p] = vec.scalar(port, comp)
                continue
            for k, c in enumerate(vec.comps):
                name = f"{p}.{c}"
                out[name] = vec.scalar(port, k) if not isinstance(v, dict) else {**v, "to": vec.scalar(port, k)}
                self.scoped.add(name)
                self.copy_spans(("ports", p), ("ports", name))
        return out

    # ------------------------------------------------------------ the pass
    def run(self) -> tuple[SourceDoc, list[Diagnostic]]:
        data = self.doc.data
        for name, raw in data["elements"].items():
            if isinstance(raw, dict) and ("dim" in raw or "components" in raw) and not (
                    raw.get("dim") == 1 and "components" not in raw):
                self.element(name, raw)
                if name not in self.vectors:
                    self.failed.add(name)
            elif isinstance(raw, dict) and "dim" in raw:
                self.elements[name] = {k: v for k, v in raw.items() if k != "dim"}
            else:
                self.elements[name] = raw
        bonds = self.bonds(list(data.get("bonds") or []))
        for entry, where, *locs in self.new_bonds:
            j = len(bonds)
            bonds.append(entry)
            span = self.doc.span(where)
            self.spans[("bonds", j)] = (span, None)
            for k, loc in zip(("from", "to"), locs[0] if locs else (span, span)):
                self.spans[("bonds", j, k)] = (loc if isinstance(loc, Span) else span, None)
            self.spans[("bonds", j, "name")] = (span, None)
        out = dict(data)
        out["elements"] = self.elements
        out["bonds"] = bonds
        if isinstance(data.get("ports"), dict):
            out["ports"] = self.ports(data["ports"])
        doc = SourceDoc(self.doc.file, self.doc.text, out, self.spans, self.extents, frozenset(self.flagged),
                        self.doc.sources, frozenset(self.scoped), self.doc.hierarchy)
        return doc, self.diags


def has_vectors(doc: SourceDoc) -> bool:
    data = doc.data
    if not isinstance(data, dict) or not isinstance(data.get("elements"), dict):
        return False
    return (any(isinstance(v, dict) and ("dim" in v or "components" in v) for v in data["elements"].values())
            or any(isinstance(b, dict) and "dim" in b for b in (data.get("bonds") or ()) if isinstance(
                data.get("bonds"), list)))


def expand_multibonds(doc: SourceDoc) -> tuple[SourceDoc, list[Diagnostic]]:
    """`doc` with every vector bond, junction and element expanded into scalar ones."""
    if not has_vectors(doc):
        return doc, []
    if not isinstance(doc.data.get("bonds", []), list):
        return doc, []  # the schema pass reports it
    return _Expander(doc).run()
