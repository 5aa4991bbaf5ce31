"""Bad input never crashes bgc (hypothesis).

Random YAML-ish text, and random mutations of the valid models in models/ (keys
deleted, duplicated and renamed, values of the wrong type, garbled bonds and
expressions, edits of the raw text), go through `check_model` and `bgc check`:
the API returns diagnostics and never raises; the CLI exits 0 or 1, never 3.
"""
from __future__ import annotations

import contextlib
import io
import tempfile
from pathlib import Path

import pytest
from model_subset import all_models, per_model
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from bgc.api import _looks_like_model, check_model
from bgc.cli import main
from bgc.cli.render import render_diagnostic
from bgc.errors import CODES, Severity

ROOT = Path(__file__).resolve().parents[2]

SETTINGS = settings(max_examples=150, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
CLI_SETTINGS = settings(SETTINGS, max_examples=40)
# a round trip re-checks a whole valid model per example: 40 cover the quick run's ~18 models
# in their 9 layouts about once each; --slow draws 150 over every model
ROUND_TRIP_SETTINGS = settings(SETTINGS, max_examples=150 if all_models() else 40)


def _valid_models() -> dict[str, str]:
    out = {}
    # the representative models in the quick run, every model with --slow (tests/model_subset.py)
    for p in per_model(sorted((ROOT / "models").rglob("*.yaml"))):
        if p.name.startswith("_") or not _looks_like_model(p):
            continue
        text = p.read_text(encoding="utf-8")
        if check_model(p, text=text).valid:
            out[str(p.relative_to(ROOT))] = text
    return out


MODELS = _valid_models()


def check_report(name: str, text: str):
    """check_model must not raise, and what it returns must make sense."""
    report = check_model(name, text=text)
    for d in report.diagnostics:
        assert d.code in CODES, d
        assert isinstance(d.severity, Severity)
        assert isinstance(d.message, str) and d.message and "\n" not in d.message, d
        if d.span is not None and d.span.line:
            other = getattr(report.doc, "sources", None) or {}   # submodel files a composed model reads
            assert (d.span.file == name or d.span.file in other) and d.span.line >= 1 and d.span.column >= 1, d
        rendered = render_diagnostic(d, text)
        assert rendered.startswith(d.headline())
    assert report.valid == (not report.errors)
    if report.valid and not (report.graph is not None and report.graph.interface):  # a submodel stops at build
        assert report.causal is not None and report.causal.complete
    report.to_json()
    return report


_TMP = tempfile.TemporaryDirectory(prefix="bgc-fuzz-")


def run_cli(text: str) -> tuple[int, str]:
    path = Path(_TMP.name) / "fuzz.yaml"
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(["check", str(path)])
    return rc, out.getvalue() + err.getvalue()


# ------------------------------------------------------------ random YAML-ish text

FRAGMENTS = [
    "bgc: 1\n", "bgc: 2\n", "model: m\n", "model:\n", "description: >\n  text\n",
    "parameters:\n", "  k: 1000\n", "  k: {value: 2, unit: N}\n", "  m: {unit: kg}\n", "  k: .nan\n",
    "inputs:\n", "  u_in: {}\n", "  v: 3\n",
    "elements:\n", "  a: {type: C, stiffness: k}\n", "  b: {type: '0'}\n", "  c: {type: Se, effort: u_in}\n",
    "  d: {type: TF, ratio: 2}\n", "  e: {type: Cap}\n", "  f: {type: I, mass: \"q ** 2\"}\n",
    "  g: {type: R, resistance: \"__import__('os')\"}\n", "  h: {type: MSe, effort: a.q * 10**10**10}\n",
    "bonds:\n", "  - a -> b\n", "  - c -> b\n", "  - b -> d.in\n", "  - d.out -> b\n", "  - x -> y\n",
    "  - {from: a, to: b, stroke: to}\n", "  - 5\n", "  -\n",
    "&x ", "*x ", "<<: ", "!!python/object:os.system ", "? ", "- ", ": ", "{", "}", "[", "]", ", ",
    "'", "\"", "#", "|\n", "\t", "  ", "\n", "---\n", "%YAML 1.1\n", "~", "true", "1e400", "->",
]
ALPHABET = st.characters(codec="utf-8", exclude_categories=("Cs",))
YAMLISH = st.lists(st.one_of(st.sampled_from(FRAGMENTS), st.text(ALPHABET, max_size=6)), max_size=30).map("".join)


@SETTINGS
@given(YAMLISH)
def test_random_yamlish_text_never_raises(text):
    check_report("fuzz.yaml", text)


@SETTINGS
@given(st.text(ALPHABET, max_size=300))
def test_random_text_never_raises(text):
    check_report("fuzz.yaml", text)


@CLI_SETTINGS
@given(YAMLISH)
def test_cli_on_random_text_exits_0_or_1(text):
    rc, output = run_cli(text)
    assert rc in (0, 1), output
    assert "Traceback" not in output and "internal error" not in output


# ------------------------------------------------------------ mutations of valid models

SCALARS = [None, True, False, 0, -1, 2.5, 1e300, "", "x", "kk", "1e999", ".nan", "Cap", "0", "1", "->",
           "__import__('os').system('touch pwned')", "10**10**10", "q ** 2", "a if b else c", "[1]",
           "sin(", "lambda: 0", "x.__class__", [], {}, [1, 2], {"a": 1}, {"type": "C"}, ["a -> b"]]
KEYS = ["type", "value", "unit", "stiffness", "mass", "ratio", "from", "to", "name", "stroke", "x", "",
        "elements", "bonds", "parameters", "inputs", "bgc", "model", "description", "1", "__class__"]
EXPRESSION_TOKENS = ["k", "q", "p", "t", "x", "body.p", "gear.in.f", "1", "0", "2.5", "1e308", "10",
                     "+", "-", "*", "/", "**", "(", ")", ",", " ", "sin", "min", "if_", "if", "else",
                     ">", "==", "and", "not", "__import__", "'os'", ".", "[", "]", "lambda", ":", "^"]


def _paths(data, prefix=()):
    """Every path into the data: mapping keys and list items."""
    yield prefix
    if isinstance(data, dict):
        for k, v in data.items():
            yield from _paths(v, prefix + (k,))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            yield from _paths(v, prefix + (i,))


def _parent(data, path):
    for p in path[:-1]:
        data = data[p]
    return data


@st.composite
def data_mutation(draw, data):
    paths = [p for p in _paths(data) if p]
    if not paths:
        return data
    path = draw(st.sampled_from(paths))
    parent = _parent(data, path)
    key = path[-1]
    op = draw(st.sampled_from(["delete", "retype", "rename", "duplicate", "bond", "expression", "nest", "clash"]))
    if op == "delete":
        del parent[key]
    elif op == "retype":
        parent[key] = draw(st.sampled_from(SCALARS))
    elif op == "rename" and isinstance(parent, dict):
        new = draw(st.one_of(st.sampled_from(KEYS), st.text(ALPHABET, min_size=1, max_size=8),
                             st.just(str(key)[:-1] or "k"), st.just(str(key) + "s")))
        value = parent.pop(key)
        parent[new] = value
    elif op == "duplicate" and isinstance(parent, list):
        parent.insert(key, parent[key])
    elif op == "duplicate" and isinstance(parent, dict):
        # a second element/parameter with the same body under a different name
        parent[f"{key}_2"] = parent[key]
    elif op == "bond":
        bonds = data.get("bonds") if isinstance(data, dict) else None
        if isinstance(bonds, list) and bonds:
            i = draw(st.integers(0, len(bonds) - 1))
            b = bonds[i]
            if isinstance(b, str):
                tail, _, head = b.partition("->")
                choice = draw(st.sampled_from(["swap", "arrow", "port", "self", "drop", "random", "mapping"]))
                bonds[i] = {
                    "swap": f"{head.strip()} -> {tail.strip()}",
                    "arrow": b.replace("->", draw(st.sampled_from(["=>", "<-", "-", "→", "->->", ""]))),
                    "port": f"{tail.strip()}.{draw(st.sampled_from(['in', 'out', 'port', 'x', '']))} -> {head}",
                    "self": f"{tail.strip()} -> {tail.strip()}",
                    "drop": b[:draw(st.integers(0, max(0, len(b) - 1)))],
                    "random": draw(st.text(ALPHABET, max_size=12)),
                    "mapping": {"from": tail.strip(), "to": head.strip(),
                                draw(st.sampled_from(["stroke", "prefer_stroke", "name", "too"])):
                                    draw(st.sampled_from(["from", "to", "b1", "x", 1]))},
                }[choice]
    elif op == "expression":
        tokens = draw(st.lists(st.sampled_from(EXPRESSION_TOKENS), min_size=1, max_size=12))
        parent[key] = "".join(tokens)
    elif op == "clash" and isinstance(data, dict):
        # reuse a declared name elsewhere: as a bond name, an element or a parameter
        names = [n for sec in ("parameters", "inputs", "elements") if isinstance(data.get(sec), dict)
                 for n in data[sec]]
        if names:
            name = draw(st.sampled_from(names))
            where = draw(st.sampled_from(["bonds", "elements", "parameters", "inputs"]))
            if where == "bonds" and isinstance(data.get("bonds"), list) and data["bonds"]:
                b = data["bonds"][0]
                if isinstance(b, str) and "->" in b:
                    tail, _, head = b.partition("->")
                    data["bonds"][0] = {"from": tail.strip(), "to": head.strip(), "name": name}
            elif isinstance(data.get(where), dict):
                data[where][name] = draw(st.sampled_from([1.0, {}, {"type": "R", "resistance": 1}, None]))
    elif op == "nest":
        parent[key] = {"value": parent[key]} if draw(st.booleans()) else [parent[key]]
    return data


@st.composite
def text_mutation(draw, text):
    lines = text.splitlines(keepends=True)
    op = draw(st.sampled_from(["delete_line", "duplicate_line", "swap_lines", "indent", "dedent",
                               "delete_char", "insert_char", "replace_word"]))
    if not lines:
        return text
    i = draw(st.integers(0, len(lines) - 1))
    if op == "delete_line":
        del lines[i]
    elif op == "duplicate_line":
        lines.insert(i, lines[i])
    elif op == "swap_lines":
        j = draw(st.integers(0, len(lines) - 1))
        lines[i], lines[j] = lines[j], lines[i]
    elif op == "indent":
        lines[i] = draw(st.sampled_from(["  ", "\t", " "])) + lines[i]
    elif op == "dedent":
        lines[i] = lines[i].lstrip()
    else:
        line = lines[i]
        k = draw(st.integers(0, len(line)))
        if op == "delete_char":
            lines[i] = line[:k] + line[k + 1:]
        elif op == "insert_char":
            lines[i] = line[:k] + draw(st.sampled_from(list(":{}[],-#&*!|>'\"%@`\\ \t") + ["->", "."])) + line[k:]
        else:
            words = line.split()
            if words:
                w = draw(st.sampled_from(words))
                lines[i] = line.replace(w, draw(st.sampled_from(KEYS + ["Cap", "->", "kk"])), 1)
    return "".join(lines)


@st.composite
def mutated_models(draw):
    name = draw(st.sampled_from(sorted(MODELS)))
    text = MODELS[name]
    for _ in range(draw(st.integers(1, 3))):
        if draw(st.booleans()):
            try:  # an earlier edit of the text may have left no YAML to mutate
                data = yaml.safe_load(text)
            except yaml.YAMLError:
                continue
            data = draw(data_mutation(data))
            text = yaml.safe_dump(data, sort_keys=False, allow_unicode=True)
        else:
            text = draw(text_mutation(text))
    return name, text


pytestmark = pytest.mark.skipif(not MODELS, reason="no valid models under models/")


def test_the_seed_models_are_there():
    assert "models/quarter_car.yaml" in MODELS
    for name, text in MODELS.items():
        assert check_report(name, text).valid


@SETTINGS
@given(mutated_models())
def test_mutated_models_never_raise(case):
    name, text = case
    check_report(name, text)


@ROUND_TRIP_SETTINGS
@given(st.sampled_from(sorted(MODELS)), st.data())
def test_re_dumped_models_stay_valid(name, data):
    """Round trip through PyYAML's dumper (another layout of the same data): still valid."""
    text = yaml.safe_dump(yaml.safe_load(MODELS[name]), sort_keys=False, allow_unicode=True,
                          default_flow_style=data.draw(st.sampled_from([False, None, True])),
                          width=data.draw(st.sampled_from([40, 80, 1000])))
    report = check_report(name, text)
    assert report.valid, [d.headline() for d in report.errors]


@CLI_SETTINGS
@given(mutated_models())
def test_cli_on_mutated_models_exits_0_or_1(case):
    _, text = case
    rc, output = run_cli(text)
    assert rc in (0, 1), output
    assert "Traceback" not in output and "internal error" not in output


# ------------------------------------------------------------ file names the system cannot use

ODD_PATHS = st.one_of(
    st.sampled_from(["", ".", "..", "/", "/dev/zero", "/dev/null", "/proc/self", "models", "a\0b.yaml",
                     "x" * 256 + ".yaml", "/".join(["d" * 200] * 30), "../" * 100 + "m.yaml", " ", "\t"]),
    st.builds(lambda n, c: c * n, st.integers(200, 5000), st.sampled_from(["y", "é", "/", ".", "a/"])),
    st.text(st.characters(blacklist_categories=("Cs",)), max_size=40),
)


def _quoted(path: str) -> str:
    return yaml.safe_dump(path, default_style='"', width=10**6).strip().removesuffix("...").strip()


@SETTINGS
@given(ODD_PATHS)
def test_odd_instance_model_paths_are_diagnostics(path):
    text = (f"bgc: 1\nmodel: odd\ninstances:\n  w: {{model: {_quoted(path)}}}\n"
            "elements:\n  m: {type: I, mass: 1}\n  s: {type: Se, effort: 1}\nbonds: [s -> m]\n")
    report = check_report(str(ROOT / "models" / "odd.yaml"), text)
    assert not report.valid


@CLI_SETTINGS
@given(ODD_PATHS)
def test_odd_scenario_model_paths_exit_1(path):
    scenario = Path(_TMP.name) / "odd_scenario.yaml"
    scenario.write_text(f"bgc: 1\nscenario: odd\nmodel: {_quoted(path)}\ntime: {{end: 0.01}}\n", encoding="utf-8")
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(["simulate", str(scenario), "-o", str(Path(_TMP.name) / "odd.h5")])
    text = out.getvalue() + err.getvalue()
    assert rc == 1, text
    assert "internal error" not in text and "error[BGC601]" in text, text


# ------------------------------------------------------------ latex symbols

LATEX_PIECES = st.sampled_from(["\\", "\\input", "\\write18", "\\alpha", "\\mathrm", "\\hat", "{", "}", "^", "^^",
                                "_", "$", "%", "#", "&", "'", "m", "k", "1", " ", "\\,", "\\\\", "μ", "\n", "5c"])


@SETTINGS
@given(st.lists(LATEX_PIECES, max_size=12).map("".join))
def test_latex_symbols_are_accepted_only_inside_the_subset(tex):
    import re as _re

    from bgc.naming import LATEX_COMMANDS, latex_problem
    problem = latex_problem(tex)
    if problem is None:
        assert "^^" not in tex and not any(c in tex for c in "$%#&\n") and tex.isascii()
        assert set(_re.findall(r"\\([A-Za-z]+)", tex)) <= LATEX_COMMANDS
        assert tex.count("{") == tex.count("}")
    else:
        start, end, why = problem
        assert 0 <= start < end <= max(len(tex), 1) and why
    text = (f"bgc: 1\nmodel: tex\nparameters:\n  m: {{value: 1, latex: {_quoted(tex)}}}\n"
            "elements:\n  s: {type: Se, effort: 1}\n  i: {type: I, mass: m}\nbonds: [s -> i]\n")
    report = check_report("tex.yaml", text)
    assert report.valid == (problem is None), [d.headline() for d in report.errors]
