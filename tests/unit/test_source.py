"""YAML source layer: duplicate keys, spans, offsets inside scalars, hostile YAML."""
from __future__ import annotations


import pytest
import yaml

from bgc import source
from bgc.errors import Span
from bgc.source import (MAX_ALIAS_EXPANSION, MAX_NESTING, code_frame, load_source, offset_span, parse_source,
                        scalar_positions)


def parse(text):
    doc, diags = parse_source("m.yaml", text)
    return doc, diags


def only(diags):
    assert len(diags) == 1, [d.headline() for d in diags]
    return diags[0]


# ------------------------------------------------------------ duplicates


def test_duplicate_top_level_key_points_at_the_second_and_notes_the_first():
    doc, diags = parse("bgc: 1\nmodel: a\nmodel: b\n")
    d = only(diags)
    assert (d.code, d.span.line, d.span.column, d.span.length) == ("BGC003", 3, 1, 5)
    assert d.message == "duplicate key 'model'"
    assert "first defined at m.yaml:2:1" in d.notes
    assert doc.data["model"] == "a"  # the first one is kept: the file is reported, not silently changed


def test_duplicate_element_is_worded_as_a_duplicate_element():
    _, diags = parse("elements:\n  j: {type: '0'}\n  k: {type: '1'}\n  j: {type: '1'}\n")
    d = only(diags)
    assert d.code == "BGC003" and d.message == "element 'j' is defined twice" and d.span.line == 4
    assert d.subject == "j"


def test_duplicate_nested_key_names_its_place():
    _, diags = parse("parameters:\n  k: {value: 1, value: 2}\n")
    d = only(diags)
    assert d.message == "duplicate key 'value' in parameters / k" and (d.span.line, d.span.column) == (2, 17)


def test_duplicates_in_flow_and_block_style_are_both_found():
    _, diags = parse("a: {x: 1, x: 2}\nb:\n  y: 1\n  y: 2\n")
    assert [(d.code, d.span.line) for d in diags] == [("BGC003", 1), ("BGC003", 4)]


def test_keys_are_taken_as_written():
    doc, diags = parse("true: 1\n1: 2\n~: 3\n'x y': 4\n")
    assert diags == []
    assert list(doc.data) == ["true", "1", "~", "x y"]


# ------------------------------------------------------------ spans


def test_spans_of_values_and_keys():
    text = "bgc: 1\nelements:\n  tyre: {type: C, stiffness: kt}\n"
    doc, _ = parse(text)
    v = doc.span(("elements", "tyre", "stiffness"))
    k = doc.span(("elements", "tyre", "stiffness"), key=True)
    assert (v.line, v.column, v.length) == (3, 30, 2)
    assert (k.line, k.column, k.length) == (3, 19, 9)
    # a missing path falls back to its nearest existing ancestor
    assert doc.span(("elements", "tyre", "nope")) == doc.span(("elements", "tyre"))
    assert doc.span(("nothing", "here")).line == 1


def test_span_columns_count_characters_not_bytes():
    doc, _ = parse("a: 'ππ'\nb: {x: 'é', y: z}\n")
    assert doc.span(("b", "y")).column == 16


def test_raw_text_of_a_scalar_keeps_its_quotes():
    doc, _ = parse('a: {x: "k + 1", y: plain}\n')
    assert doc.raw(("a", "x")) == '"k + 1"'
    assert doc.raw(("a", "y")) == "plain"
    assert doc.raw(("a",)) is None  # not a scalar


@pytest.mark.parametrize("text, path, token, where", [
    ("b: gear.outt -> j\n", ("b",), "outt", (1, 9)),
    ("b: 'gear.outt -> j'\n", ("b",), "outt", (1, 10)),
    ("b: 'it''s kk'\n", ("b",), "kk", (1, 11)),
    ('b: "a\\tb kk"\n', ("b",), "kk", (1, 10)),
    ('b: "\\u00e9 kk"\n', ("b",), "kk", (1, 12)),
    ("b: k +\n   kk\n", ("b",), "kk", (2, 4)),
    ("b: >\n  foo +\n  kk\n", ("b",), "kk", (3, 3)),
    ("b: |\n  foo +\n    kk\n", ("b",), "kk", (3, 5)),
    ("- {x: 1, y: 'a -> kk'}\n", (0, "y"), "kk", (1, 19)),
])
def test_sub_span_points_at_a_token_inside_a_scalar(text, path, token, where):
    doc, diags = parse(text)
    assert diags == []
    value = doc.data
    for p in path:
        value = value[p]
    k = value.index(token)
    s = doc.sub_span(path, k, k + len(token))
    assert (s.line, s.column) == where
    assert doc.line(s.line)[s.column - 1:s.column - 1 + len(token)] == token


def test_scalar_positions_give_up_rather_than_guess():
    assert scalar_positions('"a\\\n b"', "ab") is None       # escaped line break
    assert scalar_positions("abc", "xyz") is None             # not this scalar
    base = Span("f", 4, 7, 3)
    assert offset_span(base, "abc", "xyz", 1, 2) == base      # falls back to the whole value


# ------------------------------------------------------------ malformed and hostile YAML


@pytest.mark.parametrize("text, line, col", [
    ("bgc: 1\nmodel: [a\n", 3, 1),
    ("a: 1\n\tb: 2\n", 2, 1),
    ("a: 'open\n", 2, 1),
    ("a: 1\n---\nb: 2\n", 2, 1),
    ("a: *nope\n", 1, 4),
    ("a: \x00\n", 1, 4),
])
def test_malformed_yaml_is_one_diagnostic_with_a_position(text, line, col):
    doc, diags = parse(text)
    d = only(diags)
    assert doc is None
    assert d.code == "BGC002" and d.message.startswith("malformed YAML")
    assert (d.span.line, d.span.column) == (line, col)
    assert "\n" not in d.message


def test_tab_indentation_gets_a_hint():
    _, diags = parse("a:\n\tb: 1\n")
    assert "spaces" in (only(diags).suggestion or "")


def test_unclosed_flow_mapping_notes_where_it_starts():
    _, diags = parse("a: {x: 1\nb: 2\n")
    d = only(diags)
    assert any("starts at m.yaml:1:4" in n for n in d.notes)


@pytest.mark.parametrize("text", [
    "a: !!python/object/apply:os.system ['touch pwned']\n",
    "a: !!python/name:os.system\n",
    "a: !!binary aGVsbG8=\n",
    "a: !custom 3\n",
    "a: !!set {x, y}\n",
])
def test_object_constructing_tags_are_refused(text, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    doc, diags = parse(text)
    d = only(diags)
    assert d.code == "BGC002" and "tag" in d.message
    assert doc.data == {"a": None} and ("a",) in doc.flagged
    assert not (tmp_path / "pwned").exists()


def test_explicit_standard_tags_are_fine():
    doc, diags = parse("a: !!str 1\nb: !!int '2'\nc: !!float 3\n")
    assert diags == [] and doc.data == {"a": "1", "b": 2, "c": 3.0}


def test_merge_keys_are_refused_but_a_lone_equals_sign_is_text():
    doc, diags = parse("base: &b {x: 1}\nderived:\n  <<: *b\n  y: 2\nsign: =\n")
    d = only(diags)
    assert d.code == "BGC002" and "merge" in d.message and d.span.line == 3
    assert doc.data["derived"] == {"y": 2} and doc.data["sign"] == "="


def test_complex_keys_are_refused():
    doc, diags = parse("? [a, b]\n: 1\nc: 2\n")
    assert only(diags).code == "BGC002"
    assert doc.data == {"c": 2}


def test_dates_stay_text():
    doc, diags = parse("a: 2024-01-31\n")
    assert diags == [] and doc.data == {"a": "2024-01-31"}


def test_an_integer_beyond_pythons_digit_limit_is_a_diagnostic():
    doc, diags = parse("a: " + "9" * 5000 + "\n")
    d = only(diags)
    assert d.code == "BGC002" and "5000 digits" in d.message
    assert doc.data == {"a": None}


def test_recursive_alias_is_refused():
    doc, diags = parse("a: &x [1, *x]\n")
    assert doc is None and "alias" in only(diags).message


def _bomb(levels: int, width: int = 9) -> str:
    lines = ["a0: &a0 [" + ", ".join(["x"] * width) + "]"]
    for i in range(1, levels + 1):
        lines.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * width) + "]")
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("levels", [9, 40])
def test_alias_bomb_is_refused_without_being_expanded(levels, monkeypatch):
    """Bounded work, not time: the count visits each node of the text once, and no value is built."""
    built = []
    real = source._Scalars.construct_object
    monkeypatch.setattr(source._Scalars, "construct_object", lambda self, node, *a: built.append(node) or
                        real(self, node, *a))
    text = _bomb(levels)
    doc, diags = parse(text)
    assert doc is None and f"more than {MAX_ALIAS_EXPANSION}" in only(diags).message
    assert built == []
    nodes_in_text = 1 + 2 * (levels + 1) + 9 * (levels + 1)  # root, keys and anchored lists, their items
    exp = source.alias_expansion(yaml.compose(text))
    assert exp.culprit is not None and exp.copied > MAX_ALIAS_EXPANSION
    assert exp.visits <= nodes_in_text  # 9**40 values are counted in a few hundred visits


def test_alias_expansion_counts_exactly_the_copied_values():
    exp = source.alias_expansion(yaml.compose("a: &d {unit: m, k: [1, 2]}\nb: *d\nc: [*d, *d]\n"))
    # {unit: m, k: [1, 2]} is 1 mapping + 2 keys + 1 value + 1 list + 2 items = 7 values, copied 3 times
    assert exp.copied == 21 and exp.culprit is None
    exp = source.alias_expansion(yaml.compose(_bomb(3)), limit=90)
    assert exp.culprit is not None  # a1 copies 9 x 10 = 90, a2 then 9 x 91 more


def test_an_expansion_just_under_the_limit_is_accepted(monkeypatch):
    monkeypatch.setattr(source, "MAX_ALIAS_EXPANSION", 10_000)
    doc, diags = parse(_bomb(3))  # copies 9*10 + 9*91 + 9*820 = 8199 values
    assert diags == [] and len(doc.data["a3"]) == 9 and doc.data["a3"][0][0][0] == ["x"] * 9


def test_ordinary_aliases_still_work():
    doc, diags = parse("a: &d {unit: m, description: shared}\nb: *d\nc: *d\n")
    assert diags == [] and doc.data["c"] == {"unit": "m", "description": "shared"}
    assert doc.span(("c", "unit")).line == 1  # an alias points at its anchor


def test_deep_nesting_is_refused():
    depth = MAX_NESTING + 50
    doc, diags = parse("[" * depth + "]" * depth)
    assert doc is None and "nested" in only(diags).message


def test_empty_and_comment_only_files_are_documents_with_no_data():
    for text in ("", "# nothing\n", "---\n"):
        doc, diags = parse(text)
        assert diags == [] and doc.data is None


def test_load_source_reports_unreadable_files(tmp_path):
    doc, diags = load_source(tmp_path / "missing.yaml")
    assert doc is None and only(diags).code == "BGC001"
    folder = tmp_path / "dir.yaml"
    folder.mkdir()
    assert only(load_source(folder)[1]).code == "BGC001"
    binary = tmp_path / "bin.yaml"
    binary.write_bytes(b"bgc: 1\nmodel: \xff\xfe\n")
    d = only(load_source(binary)[1])
    assert d.code == "BGC001" and "UTF-8" in d.message


def test_parse_source_refuses_non_text():
    assert only(parse_source("x", b"bgc: 1")[1]).code == "BGC001"


# ------------------------------------------------------------ code frames


def test_code_frame_puts_the_caret_under_the_span():
    frame = code_frame("a: 1\nb: kk + 1\n", Span("f", 2, 4, 2))
    src, caret = frame.splitlines()
    assert src.endswith("b: kk + 1")
    assert caret.index("^") == src.index("kk") and caret.count("^") == 2


def test_code_frame_keeps_tabs_so_the_caret_lines_up():
    frame = code_frame("\tkey: kk\n", Span("f", 1, 7, 2))
    src, caret = frame.splitlines()
    assert caret.split("| ", 1)[1] == "\t     ^^"


def test_code_frame_of_a_long_line_shows_a_window():
    line = "x" * 500 + "TARGET" + "y" * 500
    frame = code_frame(line + "\n", Span("f", 1, 501, 6))
    src, caret = frame.splitlines()
    assert len(src) < 130 and "TARGET" in src and src.count("…") == 2
    assert src[caret.index("^"):caret.index("^") + 6] == "TARGET"


def test_code_frame_outside_the_text_is_empty():
    assert code_frame("a: 1\n", Span("f", 9, 1)) == ""
    assert code_frame("a: 1\n", Span("f")) == ""
    # a column past the end of the line still gives one caret
    assert code_frame("ab\n", Span("f", 1, 50, 3)).splitlines()[1].endswith("^")
