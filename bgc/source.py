"""YAML text → plain data plus a map from each node path to file:line:column.

PyYAML silently keeps the last of two equal keys; we compose the node tree
ourselves so that duplicates are errors and every value keeps its position.

Bad input never raises here: unreadable files, malformed YAML, tags that would
construct objects, merge keys, recursive or exponentially expanding aliases and
absurdly deep nesting all come back as diagnostics.
"""
from __future__ import annotations

import os
import stat
from dataclasses import dataclass, field
from pathlib import Path

import yaml
from yaml.constructor import SafeConstructor

from .errors import Diagnostic, Span, error

PathKey = tuple  # tuple of str | int, e.g. ("elements", "tyre", "stiffness")

MAX_NESTING = 100           # mappings/sequences inside each other
MAX_ALIAS_EXPANSION = 100_000  # nodes copied by aliases (guards "billion laughs")
MAX_FILE_BYTES = 16 * 1024 * 1024  # a model, scenario or table file larger than this is refused

# the only tags a model file may carry (implicit, or written as !!str etc.)
_YAML = "tag:yaml.org,2002:"
ALLOWED_TAGS = frozenset(_YAML + t for t in ("str", "int", "float", "bool", "null", "map", "seq", "timestamp"))


@dataclass(frozen=True)
class SourceDoc:
    file: str
    text: str
    data: object
    spans: dict = field(default_factory=dict)  # PathKey -> (Span of value, Span of key or None)
    extents: dict = field(default_factory=dict)  # PathKey of a scalar -> (start, end) character index in text
    flagged: frozenset = frozenset()  # paths whose value already has a diagnostic (it reads as None)
    # set by the elaboration of submodels (passes/elaborate.py):
    sources: dict = field(default_factory=dict)  # file -> text, for spans that point into other files
    scoped: frozenset = frozenset()  # hierarchical names the elaboration made (may contain dots)
    hierarchy: object = None         # passes.elaborate.Hierarchy of a model with instances

    def text_of(self, file: str) -> str | None:
        """The text of `file` when a span of this document points there."""
        return self.text if file == self.file else self.sources.get(file)

    def span(self, path: PathKey, key: bool = False) -> Span:
        """The span of the node at `path`, or of its nearest existing ancestor."""
        path = tuple(path)
        while path not in self.spans and path:
            path = path[:-1]
        value_span, key_span = self.spans.get(path, (Span(self.file, 1, 1), None))
        if key and key_span is not None:
            return key_span
        return value_span

    def has(self, path: PathKey) -> bool:
        return tuple(path) in self.spans

    def line(self, n: int) -> str:
        lines = self.__dict__.get("_lines")
        if lines is None:  # split once: build asks for many lines of big files
            lines = self.text.splitlines()
            object.__setattr__(self, "_lines", lines)
        return lines[n - 1] if 0 < n <= len(lines) else ""

    def raw(self, path: PathKey) -> str | None:
        """The source text of the scalar at `path` (quotes and escapes included)."""
        ext = self.extents.get(tuple(path))
        return self.text[ext[0]:ext[1]] if ext else None

    def sub_span(self, path: PathKey, start: int, end: int | None = None) -> Span:
        """The span of characters start:end of the string value at `path`.

        Maps through quotes, escapes and line folding; when the mapping is not
        certain, returns the span of the whole value.
        """
        base = self.span(path)
        value = value_at(self.data, path)
        raw = self.raw(path)
        if not isinstance(value, str) or raw is None:
            return base
        return offset_span(base, raw, value, start, start + 1 if end is None else end)


def value_at(data, path):
    """The plain-data value at `path`, or None."""
    for p in path:
        try:
            data = data[p]
        except (KeyError, IndexError, TypeError):
            return None
    return data


# ------------------------------------------------------------ scalar offsets


def scalar_positions(raw: str, value: str) -> list[tuple[int, int]] | None:
    """Where each character of a scalar's value sits in its source text.

    `raw` is the source text from the first character of the scalar on (it may
    run past the scalar's end); `value` is the string YAML made of it. Returns,
    for value indices 0..len(value) (the last one is the end), (line, column)
    pairs relative to the start of `raw`, with columns 0-based within their line
    (for line 0: counted from the start of `raw`). None when the value cannot be
    matched to the text (unusual escapes, folding): callers then point at the
    whole scalar.
    """
    if not raw:
        return [(0, 0)] * (len(value) + 1) if not value else None
    style = raw[0] if raw[0] in "'\"|>" else ""
    i = 0
    if style in ("'", '"'):
        i = 1
    elif style in ("|", ">"):
        nl = raw.find("\n")
        if nl < 0:
            return None
        i = nl + 1
        while i < len(raw) and raw[i] in " \t":
            i += 1
    line = raw.count("\n", 0, i)
    line_start = raw.rfind("\n", 0, i) + 1 if line else 0
    out: list[tuple[int, int]] = []
    j, n, size = 0, len(value), len(raw)
    while j < n:
        if i >= size:
            return None
        c = raw[i]
        if c in " \t\r\n":
            k = i
            while k < size and raw[k] in " \t\r\n":
                k += 1
            nl = raw.find("\n", i, k)
            if nl < 0:  # plain white space: matched character by character
                for m in range(i, k):
                    if j >= n:
                        break
                    if value[j] != raw[m]:
                        return None
                    out.append((line, m - line_start))
                    j += 1
                i = k
                continue
            # a line break: the value holds folded white space (a space or newlines) here
            here = (line, i - line_start)
            m = j
            while m < n and value[m] in " \t\n":
                out.append(here)
                m += 1
            if m == j and style not in ("|", ">"):
                return None
            line += raw.count("\n", i, k)
            line_start = raw.rfind("\n", i, k) + 1
            i, j = k, m
            continue
        if style == "'" and c == "'":
            if raw[i:i + 2] == "''" and value[j] == "'":
                out.append((line, i - line_start))
                i += 2
                j += 1
                continue
            return None
        if style == '"' and c == "\\":
            esc = raw[i + 1:i + 2]
            if not esc or esc in "\r\n":
                return None
            out.append((line, i - line_start))
            i += {"x": 4, "u": 6, "U": 10}.get(esc, 2)
            j += 1
            continue
        if (style == '"' and c == '"') or c != value[j]:
            return None
        out.append((line, i - line_start))
        i += 1
        j += 1
    out.append((line, i - line_start))
    return out


def offset_span(base: Span, raw: str | None, value: str, start: int, end: int) -> Span:
    """Span of value[start:end] given the span and source text of the whole scalar."""
    if raw is None or not base.line:
        return base
    positions = scalar_positions(raw, value)
    if positions is None:
        return base
    start = max(0, min(start, len(value)))
    end = max(start + 1, min(end, len(value)))
    (l0, c0), (l1, c1) = positions[start], positions[min(end, len(value))]
    col = (base.column + c0) if l0 == 0 else (c0 + 1)
    length = (c1 - c0) if l1 == l0 else 1
    return Span(base.file, base.line + l0, col, max(1, length))


# ------------------------------------------------------------ parsing


class _Scalars(SafeConstructor):
    pass


def _mark_span(file: str, node) -> Span:
    m, e = node.start_mark, node.end_mark
    length = e.column - m.column if e.line == m.line else 1
    return Span(file, m.line + 1, m.column + 1, max(length, 1))


def _one_line(msg: str) -> str:
    return " ".join(str(msg).split())


_CONTROL = {c: repr(chr(c))[1:-1] for c in list(range(32)) + [127]}


def printable(text: str) -> str:
    """`text` with line breaks and other control characters shown escaped."""
    return text if text.isprintable() else text.translate(_CONTROL)


def one_line(diags: list[Diagnostic]) -> list[Diagnostic]:
    """Diagnostics whose message and suggestion are single lines: user text quoted in a
    message may hold line breaks or other control characters; they are shown escaped."""
    from dataclasses import replace

    def clean(text):
        if text is None or text.isprintable():
            return text
        return text.translate(_CONTROL)
    out = []
    for d in diags:
        m, s = clean(d.message), clean(d.suggestion)
        out.append(d if (m is d.message and s is d.suggestion) else replace(d, message=m, suggestion=s))
    return out


def file_problem(path: str | Path) -> str | None:
    """Why `path` cannot be read as a text file of bgc's, or None when it can.

    Only regular files are read: a folder, a device such as /dev/zero (which reads
    for ever) or a FIFO is refused, and so is a file over MAX_FILE_BYTES. Names the
    system cannot use (too long, NUL bytes, empty) are reasons too, not exceptions.
    """
    if str(path) == "":
        return "the file name is empty"
    try:
        st = os.stat(path)
    except ValueError as exc:  # e.g. an embedded NUL byte
        return f"unusable file name ({exc})"
    except OSError as exc:
        return exc.strerror or str(exc)
    if stat.S_ISDIR(st.st_mode):
        return "it is a folder, not a file"
    if not stat.S_ISREG(st.st_mode):
        return "it is not a regular file (a device, pipe or socket)"
    if st.st_size > MAX_FILE_BYTES:
        return f"it is larger than {MAX_FILE_BYTES // (1024 * 1024)} MB ({st.st_size} bytes)"
    return None


def read_text_file(path: str | Path) -> tuple[str | None, str | None]:
    """(text, None) of a regular UTF-8 file of at most MAX_FILE_BYTES, or (None, reason)."""
    problem = file_problem(path)
    if problem is not None:
        return None, problem
    try:
        with open(path, "rb") as fh:
            data = fh.read(MAX_FILE_BYTES + 1)  # bounded even if the file grows meanwhile
    except (OSError, ValueError) as exc:
        return None, (exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc))
    if len(data) > MAX_FILE_BYTES:
        return None, f"it is larger than {MAX_FILE_BYTES // (1024 * 1024)} MB"
    try:
        return data.decode("utf-8"), None
    except UnicodeDecodeError as exc:
        return None, f"it is not UTF-8 text ({exc.reason} at byte {exc.start})"


def load_source(path: str | Path, text: str | None = None) -> tuple[SourceDoc | None, list[Diagnostic]]:
    file = str(path)
    if text is None:
        text, problem = read_text_file(path)
        if text is None:
            return None, [error("BGC001", f"cannot read file: {problem}", Span(file))]
    return parse_source(file, text)


class _Stop(Exception):
    def __init__(self, diag: Diagnostic):
        self.diag = diag


def _reader_span(file: str, text: str, position: int | None) -> Span:
    if position is None or position < 0:
        return Span(file)
    line = text.count("\n", 0, position) + 1
    col = position - (text.rfind("\n", 0, position) + 1) + 1
    return Span(file, line, col)


def parse_source(file: str, text: str) -> tuple[SourceDoc | None, list[Diagnostic]]:
    if not isinstance(text, str):
        return None, [error("BGC001", f"cannot read file: expected text, got {type(text).__name__}", Span(file))]
    try:
        # libyaml's composer is ~10x faster and gives the same marks
        root = yaml.compose(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        span = Span(file, mark.line + 1, mark.column + 1) if mark else Span(file)
        msg = _one_line(exc.problem or exc.context or "cannot parse")
        if exc.context and exc.problem:
            msg = f"{_one_line(exc.context)}: {msg}"
        at = ""
        if mark is not None:
            lines = text.splitlines()
            if mark.line < len(lines) and mark.column < len(lines[mark.line]):
                at = lines[mark.line][mark.column]
        if at == "\t" and "tab" not in msg:
            msg += " (a tab)"
        hint = "indent with spaces; YAML does not allow tabs for indentation" if "tab" in msg else None
        notes = ()
        ctx = exc.context_mark
        if exc.context and ctx is not None and mark is not None and (ctx.line, ctx.column) != (mark.line, mark.column):
            notes = (f"{_one_line(exc.context).removeprefix('while ')} that starts at "
                     f"{file}:{ctx.line + 1}:{ctx.column + 1}",)
        return None, [error("BGC002", f"malformed YAML: {msg}", span, suggestion=hint, notes=notes)]
    except yaml.reader.ReaderError as exc:
        what = f"character {exc.character!r} is not allowed" if isinstance(exc.character, str) else _one_line(exc.reason)
        if isinstance(exc.character, str) and exc.reason:
            what = f"{_one_line(exc.reason)} ({exc.character!r})"
        return None, [error("BGC002", f"malformed YAML: {what}", _reader_span(file, text, exc.position))]
    except yaml.YAMLError as exc:
        return None, [error("BGC002", f"malformed YAML: {_one_line(exc)}", Span(file))]
    except (RecursionError, MemoryError):
        return None, [error("BGC002", "malformed YAML: the document is nested too deeply", Span(file))]
    except Exception as exc:  # noqa: BLE001 - a YAML library bug must not become a crash
        return None, [error("BGC002", f"malformed YAML: {type(exc).__name__}: {_one_line(exc)}", Span(file))]

    if root is not None:
        stop = _alias_expansion_problem(file, root)
        if stop is not None:  # refused before a single value is built: the work is linear in the text
            return None, [stop]

    diags: list[Diagnostic] = []
    spans: dict = {}
    extents: dict = {}
    constructor = _Scalars()
    line_starts = [0]
    for k, ch in enumerate(text):
        if ch == "\n":
            line_starts.append(k + 1)
    sizes: dict[int, int] = {}      # id(node) -> number of nodes below it (for aliases)
    active: set[int] = set()        # nodes being converted (cycle detection)
    budget = {"alias": 0, "inside": False}
    flagged: set = set()

    def index(mark) -> int:
        ln = min(mark.line, len(line_starts) - 1)
        return min(line_starts[ln] + mark.column, len(text))

    def scalar_value(node, path):
        before = len(diags)
        value = _scalar_value(node)
        if len(diags) > before:
            flagged.add(path)
        return value

    def _scalar_value(node):
        tag = node.tag
        if tag in (_YAML + "value", _YAML + "merge"):
            return node.value  # a lone '=' or '<<' as a value is just text
        if tag not in ALLOWED_TAGS:
            diags.append(error("BGC002", f"YAML tag '{_short_tag(tag)}' is not allowed in a model file "
                               "(only plain values, lists and mappings)", _mark_span(file, node)))
            return None
        if tag == _YAML + "timestamp":
            return node.value  # a date such as 2024-01-31 stays text
        try:
            return constructor.construct_object(node)
        except yaml.YAMLError as exc:
            diags.append(error("BGC002", f"malformed value: {_one_line(getattr(exc, 'problem', None) or exc)}",
                               _mark_span(file, node)))
        except Exception as exc:  # noqa: BLE001 - e.g. ints longer than Python's digit limit
            what = (f"a number with {len(node.value)} digits is too long" if tag == _YAML + "int"
                    else _one_line(exc)[:120])
            diags.append(error("BGC002", f"malformed value '{node.value[:20]}…': {what}"
                               if len(node.value) > 20 else f"malformed value '{node.value}': {what}",
                               _mark_span(file, node)))
        return None

    def convert(node, path, key_span, depth):
        nid = id(node)
        if nid in active:
            raise _Stop(error("BGC002", "malformed YAML: an alias refers to the node that contains it",
                              _mark_span(file, node)))
        if depth > MAX_NESTING:
            raise _Stop(error("BGC002", f"malformed YAML: lists and mappings nested more than {MAX_NESTING} deep",
                              _mark_span(file, node)))
        revisit = nid in sizes and not budget["inside"]  # an alias (nested ones are counted by the outer)
        if revisit:
            budget["alias"] += sizes[nid]
            if budget["alias"] > MAX_ALIAS_EXPANSION:
                raise _Stop(error("BGC002", f"malformed YAML: aliases of the node anchored here expand the "
                                  f"document to more than {MAX_ALIAS_EXPANSION} values", _mark_span(file, node)))
            budget["inside"] = True
        try:
            return _convert(node, path, key_span, depth)
        finally:
            if revisit:
                budget["inside"] = False

    def _convert(node, path, key_span, depth):
        nid = id(node)
        spans[path] = (_mark_span(file, node), key_span)
        if isinstance(node, yaml.ScalarNode):
            sizes[nid] = 1
            extents[path] = (index(node.start_mark), index(node.end_mark))
            return scalar_value(node, path)
        active.add(nid)
        count = 1
        try:
            if node.tag not in ALLOWED_TAGS:
                diags.append(error("BGC002", f"YAML tag '{_short_tag(node.tag)}' is not allowed in a model file",
                                   _mark_span(file, node)))
                flagged.add(path)
                return None
            if isinstance(node, yaml.MappingNode):
                out: dict = {}
                for knode, vnode in node.value:
                    kspan = _mark_span(file, knode)
                    if not isinstance(knode, yaml.ScalarNode):
                        diags.append(error("BGC002", "a mapping key must be a plain name, not a list or mapping",
                                           kspan))
                        continue
                    if knode.tag == _YAML + "merge":
                        diags.append(error("BGC002", "YAML merge keys ('<<') are not supported; "
                                           "write the keys out", kspan))
                        continue
                    if knode.tag not in ALLOWED_TAGS:
                        diags.append(error("BGC002", f"YAML tag '{_short_tag(knode.tag)}' is not allowed "
                                           "in a model file", kspan))
                        continue
                    key = knode.value  # the key as written: 'true' stays 'true', '1' stays '1'
                    if key in out:
                        first = spans[path + (key,)][1]
                        diags.append(error(
                            "BGC003", _duplicate_message(path, key), kspan,
                            notes=((f"first defined at {first}",) if first else ())
                            + ("YAML would silently keep only the last one",),
                            subject=key,
                        ))
                        continue
                    out[key] = convert(vnode, path + (key,), kspan, depth + 1)
                    count += sizes.get(id(vnode), 1)
                return out
            if isinstance(node, yaml.SequenceNode):
                items = []
                for i, v in enumerate(node.value):
                    items.append(convert(v, path + (i,), None, depth + 1))
                    count += sizes.get(id(v), 1)
                return items
            return None  # pragma: no cover - composer yields only the three node kinds
        finally:
            active.discard(nid)
            sizes[nid] = count

    try:
        data = convert(root, (), None, 0) if root is not None else None
    except _Stop as stop:
        return None, one_line(diags + [stop.diag])
    except RecursionError:
        return None, one_line(diags + [error("BGC002", "malformed YAML: the document is nested too deeply",
                                             Span(file))])
    return SourceDoc(file, text, data, spans, extents, frozenset(flagged)), one_line(diags)


@dataclass
class Expansion:
    """What aliases do to a composed document (see alias_expansion)."""
    copied: int = 0          # values copied by aliases (outermost uses), up to just past the limit
    visits: int = 0          # nodes the count looked at: the work done, linear in the text
    culprit: object = None   # the aliased node whose use went past MAX_ALIAS_EXPANSION


def alias_expansion(root, limit: int | None = None) -> Expansion:
    """Count the values aliases copy into the document, stopping past `limit`.

    The composed node graph shares each anchored node among its aliases, so sizes are
    counted once per distinct node (memoised): the walk visits each node of the text
    once at most, however large the expansion; an alias bomb is measured, not expanded.
    Cycles and nesting beyond MAX_NESTING end the count; the conversion reports them.
    """
    limit = MAX_ALIAS_EXPANSION if limit is None else limit
    out = Expansion()
    sizes: dict[int, int] = {}   # id(node) -> values in its expansion
    active: set[int] = set()
    stack = [(root, 0, False)]

    def children(node):
        return [v for pair in node.value for v in pair] if isinstance(node, yaml.MappingNode) else node.value

    while stack:                 # iterative post-order walk: no recursion limit to hit
        node, depth, done = stack.pop()
        nid = id(node)
        if done:
            active.discard(nid)
            sizes[nid] = 1 + sum(sizes.get(id(c), 0) for c in children(node))
            continue
        out.visits += 1
        if nid in sizes:         # a second use of a node: an alias
            out.copied += sizes[nid]
            if out.copied > limit:
                out.culprit = node
                return out
            continue
        if nid in active or depth > MAX_NESTING:
            return out
        if isinstance(node, yaml.ScalarNode):
            sizes[nid] = 1
            continue
        active.add(nid)
        stack.append((node, depth, True))
        stack.extend((c, depth + 1, False) for c in reversed(children(node)))
    return out


def _alias_expansion_problem(file: str, root) -> Diagnostic | None:
    culprit = alias_expansion(root).culprit
    if culprit is None:
        return None
    return error("BGC002", f"malformed YAML: aliases of the node anchored here expand the document to more "
                 f"than {MAX_ALIAS_EXPANSION} values", _mark_span(file, culprit))


def _short_tag(tag: str) -> str:
    return "!!" + tag[len(_YAML):] if tag.startswith(_YAML) else tag


_SECTION = {"elements": "element", "parameters": "parameter", "inputs": "input"}


def _duplicate_message(path: tuple, key: str) -> str:
    if len(path) == 1 and path[0] in _SECTION:
        return f"{_SECTION[path[0]]} '{key}' is defined twice"
    where = "" if not path else f" in {' / '.join(str(p) for p in path)}"
    return f"duplicate key '{key}'{where}"


# ------------------------------------------------------------ code frames

FRAME_WIDTH = 100  # characters of a long source line shown around the caret


def code_frame(doc_text: str, span: Span) -> str:
    """Two lines that show where a diagnostic points, gcc style."""
    lines = doc_text.splitlines()
    if not span.line or span.line > len(lines):
        return ""
    src = lines[span.line - 1]
    col = max(1, span.column)
    if col > len(src) + 1:
        col = len(src) + 1
    length = max(1, min(span.length, max(1, len(src) - col + 1)))
    # long lines: show a window around the caret
    if len(src) > FRAME_WIDTH:
        lo = max(0, min(col - 1 - FRAME_WIDTH // 3, len(src) - FRAME_WIDTH))
        hi = min(len(src), lo + FRAME_WIDTH)
        left, right = ("…" if lo else ""), ("…" if hi < len(src) else "")
        src_shown = left + src[lo:hi] + right
        prefix_src = left + src[lo:col - 1]
        length = min(length, max(1, hi - (col - 1)))
    else:
        src_shown, prefix_src = src, src[:col - 1]
    gutter = f"{span.line:>5} | "
    # keep tabs in the caret line so the caret stays under its character
    pad = "".join("\t" if ch == "\t" else " " for ch in prefix_src)
    caret = " " * (len(gutter) - 2) + "| " + pad + "^" * max(1, length)
    return f"{gutter}{src_shown}\n{caret}"
