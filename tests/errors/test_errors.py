"""One deliberately broken model per error class.

Each `*.yaml` file here ends with comment lines

    # expect: LINE:COL: CODE

one per error diagnostic the file must produce (all problems at once, no more,
no fewer). Every file is checked through the API and through the CLI; while
checking, `eval`, `exec`, `sympy.sympify` and `sympy.parsing.sympy_parser.parse_expr`
raise, and the working directory is a fresh temporary folder in which nothing
may appear (several files try to run `touch pwned`).
"""
from __future__ import annotations

import builtins
import re
import sys
from pathlib import Path

import pytest
import sympy
import sympy.parsing.sympy_parser

from bgc.api import check_model
from bgc.cli import main
from bgc.errors import CODES

HERE = Path(__file__).resolve().parent
CASES = sorted(HERE.glob("*.yaml"))
EXPECT = re.compile(r"^#\s*expect:\s*(\d+):(\d+):\s*(BGC\d{3})\s*$")


def expectations(path: Path) -> list[tuple[int, int, str]]:
    out = []
    for line in path.read_text(encoding="utf-8").splitlines():
        m = EXPECT.match(line.strip())
        if m:
            out.append((int(m.group(1)), int(m.group(2)), m.group(3)))
    return sorted(out)


# Library code that legitimately evaluates its own strings: typing/inspect resolve string
# annotations (typer asks them to), namedtuple builds its class, sympy reads SYMPY_DEBUG.
_FRAMEWORK = {"typing", "inspect", "collections", "dataclasses",
              ("sympy", "__sympy_debug"), ("sympy.external.importtools", "__sympy_debug")}


class _Guard:
    """Stand-ins for eval/exec/sympify/parse_expr that refuse text and remember every attempt.

    Python's import machinery runs module code through `exec` (a code object compiled
    from a .py file), and the library callers in _FRAMEWORK evaluate strings of their
    own; those are let through, so that sympy's lazy imports and the CLI keep working.
    """

    def __init__(self, real_exec, real_eval):
        self.calls: list[str] = []
        self.real = {"exec": real_exec, "eval": real_eval}

    def builtin(self, name):
        def guarded(source, *args, **kwargs):
            code = getattr(source, "co_filename", None)
            frame = sys._getframe(1)
            caller = (frame.f_globals.get("__name__"), frame.f_code.co_name)
            if (code is not None and code.endswith(".py")) or caller[0] in _FRAMEWORK or caller in _FRAMEWORK:
                return self.real[name](source, *args, **kwargs)
            self.calls.append(f"{name}({source!r:.80})")
            raise AssertionError(f"{name} was called while checking a model")
        return guarded

    def refuse(self, name):
        def refused(*args, **kwargs):
            self.calls.append(f"{name}{args!r:.80}")
            raise AssertionError(f"{name} was called while checking a model")
        return refused


@pytest.fixture
def sealed(monkeypatch, tmp_path):
    """No evaluation of text, and a clean working directory that must stay clean."""
    guard = _Guard(builtins.exec, builtins.eval)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(builtins, "eval", guard.builtin("eval"))
    monkeypatch.setattr(builtins, "exec", guard.builtin("exec"))
    monkeypatch.setattr(sympy, "sympify", guard.refuse("sympy.sympify"))
    monkeypatch.setattr(sympy.parsing.sympy_parser, "parse_expr", guard.refuse("parse_expr"))
    yield tmp_path
    assert guard.calls == [], guard.calls
    leftovers = sorted(p.name for p in tmp_path.iterdir())
    assert leftovers == [], f"checking a model created files: {leftovers}"


# sympy imports some modules on first use; do that before the guards go up
check_model(HERE.parents[1] / "models" / "quarter_car.yaml")


def test_every_file_declares_its_expectations():
    assert len(CASES) >= 25
    for path in CASES:
        exp = expectations(path)
        assert exp, f"{path.name} has no '# expect:' lines"
        for _, _, code in exp:
            assert code in CODES, f"{path.name}: unknown code {code}"


def test_the_error_classes_are_all_covered():
    codes = {c for p in CASES for _, _, c in expectations(p)}
    wanted = {"BGC002", "BGC003", "BGC101", "BGC102", "BGC103", "BGC201", "BGC202", "BGC203", "BGC204", "BGC205",
              "BGC206", "BGC207", "BGC208", "BGC209", "BGC210", "BGC211", "BGC302", "BGC303", "BGC304",
              "BGC306", "BGC401"}
    assert wanted <= codes, sorted(wanted - codes)


@pytest.mark.parametrize("path", CASES, ids=[p.stem for p in CASES])
def test_api_reports_exactly_the_expected_errors(path, sealed):
    report = check_model(path)
    got = sorted((d.span.line, d.span.column, d.code) for d in report.errors if d.span)
    assert got == expectations(path), "\n".join(d.headline() for d in report.diagnostics)
    assert all(d.span is not None and d.span.line for d in report.errors)
    assert not report.valid


@pytest.mark.parametrize("path", CASES, ids=[p.stem for p in CASES])
def test_cli_prints_gcc_style_lines(path, sealed, capsys):
    rc = main(["check", str(path)])
    cap = capsys.readouterr()
    text = cap.out + cap.err
    assert rc == 1, text
    assert "Traceback" not in text and "internal error" not in text
    for line, col, code in expectations(path):
        assert f"{path}:{line}:{col}: error[{code}]" in text, text
    # every error line has a code frame with a caret under it
    assert text.count("error[") == len(expectations(path))
    assert "^" in text


@pytest.mark.parametrize("path", CASES, ids=[p.stem for p in CASES])
def test_cli_json_lists_the_same_errors(path, sealed, capsys):
    import json
    rc = main(["check", "--format", "json", str(path)])
    [doc] = json.loads(capsys.readouterr().out)
    assert rc == 1
    assert doc["valid"] is False
    got = sorted((e["line"], e["column"], e["code"]) for e in doc["errors"])
    assert got == expectations(path)


def test_messages_are_in_user_terms():
    """Spot checks: messages name the element or bond, and suggest a fix where one fits."""
    def only(name):
        (d,) = check_model(HERE / name).errors
        return d

    d = only("unknown_port.yaml")
    assert "'gear'" in d.message and "'outt'" in d.message and d.suggestion == "did you mean 'gear.out'?"
    d = only("unknown_element_type.yaml")
    assert "'spring'" in d.message and d.suggestion == "did you mean 'C'?"
    d = only("bond_to_missing_element.yaml")
    assert "'sprng'" in d.message and "'b2'" in d.message and d.suggestion == "did you mean 'spring'?"
    d = only("port_used_twice.yaml")
    assert "'gear.in'" in d.message and "'b2'" in d.message and "'b3'" in d.message
    d = only("port_left_open.yaml")
    assert "'out'" in d.message and "TF 'gear'" in d.message
    d = only("junction_one_bond.yaml")
    assert "'j_body'" in d.message
    d = only("modulated_variable.yaml")
    assert "'body.p'" in d.message and "MSe" in (d.suggestion or "")
    d = only("injection_import.yaml")
    assert "'__import__'" in d.message and d.subject == "push"
    d = only("law_given_twice.yaml")
    assert "'stiffness'" in d.message and "'compliance'" in d.message
    unknown = {x.message.split("unknown key ")[1].split()[0]: x.suggestion
               for x in check_model(HERE / "unknown_key.yaml").errors}
    assert unknown == {"'paramters'": "did you mean 'parameters'?", "'stifness'": "did you mean 'stiffness'?"}
    fn = {x.suggestion for x in check_model(HERE / "unknown_function.yaml").errors}
    assert fn == {"did you mean 'log'?", "did you mean 'sin'?"}


def test_the_guard_refuses_text_but_not_imports():
    guard = _Guard(builtins.exec, builtins.eval)
    with pytest.raises(AssertionError):
        guard.builtin("eval")("1 + 1")
    with pytest.raises(AssertionError):
        guard.builtin("exec")(compile("x = 1", "<string>", "exec"), {})
    with pytest.raises(AssertionError):
        guard.refuse("sympy.sympify")("x")
    assert len(guard.calls) == 3
    ns: dict = {}
    guard.builtin("exec")(compile("x = 1", __file__, "exec"), ns)  # module code, as importlib runs it
    assert ns["x"] == 1
