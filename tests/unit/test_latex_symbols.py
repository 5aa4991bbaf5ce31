"""A parameter's `latex:` symbol goes verbatim into LaTeX and Markdown: only a safe subset passes."""
from __future__ import annotations

import pytest

from bgc.api import check_model
from bgc.naming import LATEX_COMMANDS, latex_problem

SAFE = [r"m_{u}", r"p^{\circ}", r"\hat{k}_{t}", r"\mathrm{C}_{d}", r"\alpha'", r"\omega_{\mathrm{w}}",
        r"\ddot{x}", r"\vec{F}", r"\bar{v}^{2}", r"\operatorname{sgn}", r"\mathcal{L}", r"k\,m", "T_0", r"\Delta p"]

UNSAFE = [
    (r"\input{/etc/passwd}", 0, "\\input"),
    (r"k_{\write18{touch x}}", 3, "\\write"),
    (r"\immediate", 0, "\\immediate"),
    (r"\def\x{y}", 0, "\\def"),
    (r"\catcode", 0, "\\catcode"),
    (r"\csname input\endcsname", 0, "\\csname"),
    (r"\mathrm{\openout}", 8, "\\openout"),
    ("^^5cinput{x}", 0, "^^"),
    ("a$b", 1, "$"),
    ("a%b", 1, "%"),
    ("#1", 0, "#"),
    ("a&b", 1, "&"),
    ("a}", 1, "closes no"),
    ("{a", 0, "never closed"),
    ("m_", 1, "needs"),
    ("μ", 0, "Greek"),
    ("a\nb", 1, "\\n"),
    ("\\\\", 0, "not allowed"),
    ("<script>", 0, "'<'"),
    ("", 0, "empty"),
    ("x" * 300, 200, "longer"),
    ("{" * 11 + "}" * 11, 10, "nested"),
]


@pytest.mark.parametrize("tex", SAFE)
def test_symbols_of_the_safe_subset_pass(tex):
    assert latex_problem(tex) is None


@pytest.mark.parametrize("tex, at, words", UNSAFE, ids=[repr(t[0])[:30] for t in UNSAFE])
def test_everything_else_is_refused_where_it_starts(tex, at, words):
    problem = latex_problem(tex)
    assert problem is not None
    start, end, why = problem
    assert start == at and end > start and words in why


def test_no_command_of_the_subset_can_read_write_or_define():
    dangerous = {"input", "include", "write", "immediate", "openout", "openin", "read", "def", "edef", "gdef",
                 "let", "catcode", "csname", "newcommand", "renewcommand", "usepackage", "special", "url", "href",
                 "text", "verb", "string", "expandafter", "jobname", "endinput", "makeatletter"}
    assert not (dangerous & LATEX_COMMANDS)


def test_check_reports_the_symbol_where_the_command_starts(tmp_path):
    model = tmp_path / "m.yaml"
    model.write_text('bgc: 1\nmodel: m\nparameters:\n  m: {value: 1, latex: "x \\\\input{a}"}\n'
                     "elements:\n  s: {type: Se, effort: 1}\n  i: {type: I, mass: m}\nbonds: [s -> i]\n",
                     encoding="utf-8")
    report = check_model(model)
    d, = report.errors
    assert d.code == "BGC103" and (d.span.line, d.span.column) == (4, 27) and "'\\input'" in d.message
