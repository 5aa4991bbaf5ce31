"""The safe expression language: whitelist, conditions, functions, dotted names,
positions of diagnostics, and guards against expressions that would never finish."""
from __future__ import annotations

import sys

import pytest
import sympy as sp

from bgc.errors import Span
from bgc.expr import (BIG_EXACT_BITS, CONSTANTS, FUNCTIONS, MAX_DEPTH, MAX_INT_BITS, MAX_EXPONENT, MAX_LENGTH, DictNamespace, Namespace,
                      Unresolved, parse_expression)

x, y, k = (sp.Symbol(n, real=True) for n in ("x", "y", "k"))
t = sp.Symbol("t", real=True)
NS = DictNamespace({"x": x, "y": y, "k": k, "t": t,
                    "body.p": sp.Symbol("body.p", real=True),
                    "gear.in.f": sp.Symbol("gear.in.f", real=True),
                    "gear.out.e": sp.Symbol("gear.out.e", real=True),
                    "in.f": sp.Symbol("in.f", real=True)})


def ok(text, ns=NS):
    expr, diags = parse_expression(text, ns)
    assert diags == [], [d.message for d in diags]
    return expr


def bad(text, ns=NS, span=None, raw=None):
    expr, diags = parse_expression(text, ns, span, raw)
    assert expr is None and diags, f"{text!r} was accepted"
    return diags


def one(text, **kw):
    diags = bad(text, **kw)
    assert len(diags) == 1, [d.message for d in diags]
    return diags[0]


# ------------------------------------------------------------ what is accepted


@pytest.mark.parametrize("text, expected", [
    ("1", sp.Integer(1)),
    ("2.5", sp.Float(2.5)),
    ("x + 2*y - k/3", x + 2 * y - k / 3),
    ("-x**2", -x ** 2),
    ("+x", x),
    ("x**0.5", x ** 0.5),
    ("(x + 1)**3", (x + 1) ** 3),
    ("pi * x", sp.pi * x),
    ("exp(-t / k)", sp.exp(-t / k)),
    ("atan2(y, x)", sp.atan2(y, x)),
    ("abs(x) * sign(x)", sp.Abs(x) * sp.sign(x)),
    ("sqrt(x**2 + y**2)", sp.sqrt(x ** 2 + y ** 2)),
    ("min(x, y)", sp.Min(x, y)),
    ("max(x, y, 0)", sp.Max(x, y, 0)),
    ("min(x, 1, 2, 3, 4, 5)", sp.Min(x, 1)),
])
def test_arithmetic_and_functions(text, expected):
    assert sp.simplify(ok(text) - expected) == 0


def test_conditional_expression_becomes_piecewise():
    e = ok("x if x > 0 else -x")
    assert e == sp.Piecewise((x, x > 0), (-x, True))
    assert ok("if_(x > 0, 1, 2)") == sp.Piecewise((1, x > 0), (2, True))


def test_conditions_combine():
    e = ok("if_(x > 0 and not y <= 1 or x == y, 1, 0)")
    assert isinstance(e, sp.Piecewise)
    cond = e.args[0][1]
    assert cond == sp.Or(sp.And(x > 0, sp.Not(y <= 1)), sp.Eq(x, y))
    assert ok("1 if 0 < x < 1 else 0") == sp.Piecewise((1, sp.And(x > 0, x < 1)), (0, True))
    assert ok("1 if x != y else 0") == sp.Piecewise((1, sp.Ne(x, y)), (0, True))


def test_nested_conditionals():
    e = ok("x if x > 1 else (y if y > 0 else 0)")
    assert e.subs({x: 2, y: 5}) == 2 and e.subs({x: 0, y: 5}) == 5 and e.subs({x: 0, y: -1}) == 0


def test_dotted_names_including_the_in_port():
    assert ok("body.p") == sp.Symbol("body.p", real=True)
    assert ok("2 * gear.in.f + gear.out.e") == 2 * sp.Symbol("gear.in.f", real=True) + sp.Symbol("gear.out.e", real=True)
    assert ok("gear . in . f") == sp.Symbol("gear.in.f", real=True)
    assert ok("in.f * 3") == 3 * sp.Symbol("in.f", real=True)  # a two-port's own variable


def test_numbers_pass_through():
    assert parse_expression(3, NS) == (sp.Integer(3), [])
    assert parse_expression(0.25, NS) == (sp.Float(0.25), [])


def test_redundant_parentheses_change_nothing():
    assert ok("(sin)(x)") == sp.sin(x)
    assert ok("((x))") == x


def test_whitespace_and_line_breaks_are_ignored():
    assert ok("  x +\n y  ") == x + y


def test_a_long_sum_is_not_too_deep():
    n = 900  # 900 levels of BinOp in the AST, far beyond MAX_DEPTH
    assert ok(" + ".join(["x"] * n)) == n * x
    assert ok(" * ".join(["x"] * 300)) == x ** 300


def test_the_tables_are_consistent():
    assert set(FUNCTIONS) >= {"sin", "cos", "exp", "log", "sqrt", "abs", "min", "max", "if_", "atan2"}
    assert all(arity and all(a > 0 for a in arity) for _, arity in FUNCTIONS.values())
    assert set(CONSTANTS) == {"pi"}


# ------------------------------------------------------------ the whitelist


@pytest.mark.parametrize("text, words", [
    ("__import__('os').system('touch pwned')", "'__import__'"),
    ("x.__class__", "'__class__'"),
    ("_hidden + 1", "'_hidden'"),
    ("a__b", "'a__b'"),
    ("(x + 1).real", "attribute access"),
    ("x.conjugate()", "method calls"),
    ("x[0]", "subscripts"),
    ("(lambda z: z)(1)", "lambdas"),
    ("lambda: 0", "lambdas"),
    ("[x, y]", "lists"),
    ("(x, y)", "tuples"),
    ("{x: 1}", "dicts"),
    ("{x}", "sets"),
    ("[z for z in x]", "comprehensions"),
    ("(y := 1)", "assignments"),
    ("f'{x}'", "f-strings"),
    ("'text'", "strings"),
    ("b'x'", "byte strings"),
    ("1j", "complex numbers"),
    ("True", "'True' is not a number"),
    ("None", "'None' is not allowed"),
    ("...", "'Ellipsis' is not allowed"),
    ("x % 2", "operator '%'"),
    ("x // 2", "operator '//'"),
    ("x @ y", "operator '@'"),
    ("x << 1", "operator '<<'"),
    ("x | y", "operator '|'"),
    ("x & y", "operator '&'"),
    ("~x", "operator '~'"),
    ("x ^ 2", "'^' is not a power operator"),
    ("x in y", "comparison 'in'"),
    ("x is y", "comparison 'is'"),
    ("max(*x)", "starred"),
    ("abs(x=1)", "keyword arguments"),
    ("sin(x)(y)", "only named functions"),
])
def test_forbidden_constructs(text, words, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    diags = bad(text)
    assert all(d.code in ("BGC302", "BGC301", "BGC304") for d in diags), [d.code for d in diags]
    if words:
        assert any(words in d.message for d in diags), [d.message for d in diags]
    assert not (tmp_path / "pwned").exists()


def test_power_operator_hint():
    d = one("x ^ 2")
    assert d.suggestion == "write '**' for a power"


def test_dunder_check_comes_first_and_reports_every_dunder():
    diags = bad("__import__('os').__dict__")
    assert [d.code for d in diags] == ["BGC302", "BGC302"]
    assert "'__dict__'" in diags[0].message or "'__dict__'" in diags[1].message


def test_nothing_is_evaluated(monkeypatch):
    """Calls are recorded, not only refused: parse_expression turns what sympy raises into
    diagnostics, so a refusing stand-in alone could be swallowed and the test stay green."""
    import builtins
    import sympy.parsing.sympy_parser as parser

    calls = []

    def recorder(name):
        def record(*a, **k):
            calls.append((name, a[:1]))
            raise AssertionError(f"{name} was called")
        return record
    real_eval, real_exec = builtins.eval, builtins.exec
    for text, valid in (("__import__('os').system('echo hi')", False), ("x + 1", True),
                        ("if_(x > 0, sin(x), log(y))", True), ("2**100 + sqrt(2**2000 + 1)", True)):
        with monkeypatch.context() as m:
            m.setattr(builtins, "eval", recorder("eval"))
            m.setattr(builtins, "exec", recorder("exec"))
            m.setattr(sp, "sympify", recorder("sympify"))
            m.setattr(parser, "parse_expr", recorder("parse_expr"))
            expr, diags = parse_expression(text, NS)
        assert builtins.eval is real_eval and builtins.exec is real_exec
        assert calls == [], (text, calls)
        assert (expr is not None) == valid, diags


def test_the_recorder_sees_a_sympify_inside_the_builder(monkeypatch):
    """The check above can fail: a sympify slipped into the builder is recorded."""
    import bgc.expr as expr_module
    calls = []
    monkeypatch.setattr(sp, "sympify", lambda *a, **k: calls.append(a) or (_ for _ in ()).throw(
        AssertionError("sympify was called")))
    real = expr_module._Builder.number

    def sneaky(self, node, d):
        sp.sympify("1")
        return real(self, node, d)
    monkeypatch.setattr(expr_module._Builder, "number", sneaky)
    with pytest.raises(AssertionError):  # a bug of bgc's is not turned into a diagnostic
        parse_expression("x + 1", NS)
    assert calls == [("1",)]


def test_bugs_of_bgc_are_not_reported_as_invalid_expressions(monkeypatch):
    import bgc.expr as expr_module

    def broken(self, node, d):
        raise AttributeError("'NoneType' object has no attribute 'args'")
    monkeypatch.setattr(expr_module._Builder, "build", broken)
    with pytest.raises(AttributeError):
        parse_expression("x + 1", NS)


@pytest.mark.parametrize("text, words", [
    ("atan2(10**4000 ** 1e308, 1)", "OverflowError"),  # sympy: too many digits in integer
    ("sqrt(-1) > 0", "cannot compare"),
])
def test_what_sympy_refuses_in_user_text_is_a_diagnostic(text, words):
    expr, diags = parse_expression(text, NS)
    assert expr is None and diags and diags[0].code in ("BGC301", "BGC302")
    assert any(words in d.message for d in diags), [d.message for d in diags]


# ------------------------------------------------------------ names, functions, arity


def test_unknown_names_are_all_reported_with_suggestions():
    diags = bad("kk + yy * zz")
    assert [d.code for d in diags] == ["BGC303"] * 3
    assert diags[0].suggestion == "did you mean 'k'?"
    assert diags[1].suggestion == "did you mean 'y'?"


def test_unknown_function_with_hints():
    d = one("ln(x)")
    assert d.code == "BGC304" and d.message.startswith("unknown function 'ln'") and d.suggestion == "did you mean 'log'?"
    assert one("sinn(x)").suggestion == "did you mean 'sin'?"
    assert one("heaviside(x)").suggestion == "write if_(x > 0, 1, 0)"
    assert one("pow(x, 2)").suggestion == "write x**y"
    d = one("k(2)")
    assert d.code == "BGC304" and "'k' is not a function" in d.message


def test_problems_inside_an_unknown_function_are_reported_too():
    codes = sorted(d.code for d in bad("foo(kk)"))
    assert codes == ["BGC303", "BGC304"]


@pytest.mark.parametrize("text, message", [
    ("sin(x, y)", "sin() takes 1 argument, got 2"),
    ("atan2(x)", "atan2() takes 2 arguments, got 1"),
    ("min(x)", "min() takes 2 to 6 arguments, got 1"),
    ("if_(x > 0, 1)", "if_() takes 3 arguments, got 2"),
])
def test_wrong_number_of_arguments(text, message):
    d = one(text)
    assert d.code == "BGC305" and message in d.message


def test_a_bare_function_name_is_not_a_value():
    d = one("2 * sin")
    assert d.code == "BGC302" and "is a function" in d.message


def test_namespace_symbols_shadow_function_names():
    ns = DictNamespace({"sign": sp.Symbol("sign")})
    assert ok("2 * sign", ns) == 2 * sp.Symbol("sign")


def test_unresolved_carries_its_code_and_suggestion():
    class NS2(Namespace):
        def resolve(self, parts):
            return Unresolved(f"'{'.'.join(parts)}' is not allowed here", "BGC306", "use MSe")
    d = one("x", ns=NS2())
    assert (d.code, d.suggestion) == ("BGC306", "use MSe")
    assert isinstance(Unresolved("m"), str)


def test_plain_string_messages_still_work():
    class Legacy(Namespace):
        def resolve(self, parts):
            return "variable not allowed in this law"
    assert one("x", ns=Legacy()).code == "BGC306"


# ------------------------------------------------------------ conditions and numbers


@pytest.mark.parametrize("text", ["x > 0", "x > 0 and y > 0", "not x > 1"])
def test_a_law_is_a_number_not_a_condition(text):
    d = one(text)
    assert d.code == "BGC302" and "condition" in d.message and "if_" in d.suggestion


@pytest.mark.parametrize("text", ["sin(x > 0)", "(x > 0) + 1", "-(x < 1)", "min(x > 0, 1)",
                                  "if_(1, 2, x > 0)"])
def test_a_condition_where_a_number_belongs(text):
    assert one(text).code == "BGC302"


@pytest.mark.parametrize("text", ["not x", "x and y", "1 if x else 2", "if_(x, 1, 2)"])
def test_a_number_where_a_condition_belongs(text):
    d = one(text)
    assert d.code == "BGC302" and "not a condition" in d.message


@pytest.mark.parametrize("text, code", [
    ("1/0", "BGC301"), ("x/0", "BGC301"), ("log(0)", "BGC301"), ("0**-1", "BGC301"),
    ("sqrt(-1)", "BGC301"), ("1e400", "BGC302"), ("x * 1e999", "BGC302"),
])
def test_undefined_or_infinite_values(text, code):
    assert one(text).code == code


@pytest.mark.parametrize("value", [float("inf"), float("-inf"), float("nan"), 2 ** 5000, True])
def test_non_finite_or_huge_numbers_and_booleans(value):
    assert one(value).code == "BGC302"


def test_other_types_are_refused():
    assert one([1, 2]).code == "BGC101"
    assert one(None).code == "BGC101"


# ------------------------------------------------------------ syntax


@pytest.mark.parametrize("text", ["x +", "(x", "x y", "x = 1", "2 **", ")"])
def test_syntax_errors(text):
    d = one(text)
    assert d.code == "BGC301" and "syntax error" in d.message


def test_assignment_gets_a_hint():
    assert "==" in one("x = 1").suggestion


def test_empty_expression():
    for text in ("", "   ", "\n"):
        assert one(text).code == "BGC301"


# ------------------------------------------------------------ guards against denial of service


@pytest.mark.parametrize("text", [
    "10**10**10", "3**3**3**3", "2**5000", "(1/3)**5000", "9**9**9", "(-7)**100000",
    "x**100000", "(x + 1)**10**6", "x**-5000", "(x + 1)**(10**10)", "10**(10**10) * x",
])
def calls_made(fn, *args):
    """(result, number of Python and C function calls made by fn(*args)): a measure of work
    that does not depend on the machine or its load (sympy's cache is cleared first)."""
    from sympy.core.cache import clear_cache
    clear_cache()
    count = 0

    def profile(frame, event, arg):
        nonlocal count
        if event in ("call", "c_call"):
            count += 1
    sys.setprofile(profile)
    try:
        result = fn(*args)
    finally:
        sys.setprofile(None)
    return result, count


def within_limits(base, ex) -> bool:
    if ex.is_Integer and base.is_Rational:
        return abs(int(ex)) * exact_bits(base) <= MAX_INT_BITS or base in (0, 1, -1)
    if ex.is_Integer and not base.is_Number:
        return abs(int(ex)) <= MAX_EXPONENT
    return True


@pytest.fixture
def powers(monkeypatch):
    """Every power the builder computes, as (base, exponent); one beyond the limits is
    stopped before it is computed (an AssertionError, which parse_expression lets through)."""
    import bgc.expr as expr_module
    seen = []
    real = expr_module._power

    def watched(base, ex):
        seen.append((base, ex))
        assert within_limits(base, ex), f"{base}**{ex} computed"
        return real(base, ex)
    monkeypatch.setattr(expr_module, "_power", watched)
    return seen


def exact_bits(n) -> int:
    return max(int(n.p).bit_length(), int(n.q).bit_length()) if isinstance(n, sp.Rational) else 0


# measured: at most 1400 calls each (sympy 1.12-1.13); the bound leaves room for other versions
HUGE_POWER_CALLS = 20_000


@pytest.mark.parametrize("text", [
    "10**10**10", "3**3**3**3", "2**5000", "(1/3)**5000", "9**9**9", "(-7)**100000",
    "x**100000", "(x + 1)**10**6", "x**-5000", "(x + 1)**(10**10)", "10**(10**10) * x",
])
def test_huge_powers_are_refused_before_they_are_computed(text, powers):
    (expr, diags), calls = calls_made(parse_expression, text, NS)
    d, = diags
    assert d.code == "BGC302" and ("too large" in d.message)
    assert calls < HUGE_POWER_CALLS
    assert all(within_limits(b, e) for b, e in powers)


def test_the_power_watch_can_fail(powers):
    with pytest.raises(AssertionError):
        import bgc.expr as expr_module
        expr_module._power(sp.Integer(10), sp.Integer(10**10))
    assert powers == [(10, 10**10)]


def test_powers_within_limits_are_fine():
    assert ok("2**100") == sp.Integer(2) ** 100
    assert ok(f"x**{MAX_EXPONENT}") == x ** MAX_EXPONENT
    assert ok("2**0.5") == sp.Float(2) ** 0.5 or ok("2**0.5") == sp.Integer(2) ** sp.Float(0.5)
    assert ok("1**(10**100)") == 1
    assert ok("(-1)**(10**100)") == 1


def test_long_input_is_refused():
    d = one("x + " * (MAX_LENGTH // 4 + 1) + "x")
    assert d.code == "BGC302" and str(MAX_LENGTH) in d.message


# Calls per character of text: measured at most 25 (a chain of 1500 unary minus signs);
# the bound keeps the work linear in the length of the text, which MAX_LENGTH bounds.
CALLS_PER_CHARACTER = 60


@pytest.mark.parametrize("text, parses", [
    ("(" * 150 + "x" + ")" * 150, True),   # redundant parentheses nest nothing
    ("-" * 1500 + "x", False),
    ("-" * 3000 + "x", False),
    ("sin(" * (MAX_DEPTH + 5) + "x" + ")" * (MAX_DEPTH + 5), False),
    ("x if x > 0 else " * 100 + "x", False),
    ("(x**" * 80 + "2" + ")" * 80, False),
])
def test_deep_nesting_takes_work_linear_in_the_text(text, parses):
    (expr, diags), calls = calls_made(parse_expression, text, NS)
    assert (expr is not None) == parses, diags
    if not parses:
        assert diags and all(d.code in ("BGC301", "BGC302") for d in diags)
        assert any("nested" in d.message or "deep" in d.message for d in diags), [d.message for d in diags]
    assert calls <= CALLS_PER_CHARACTER * len(text), calls


def _terms(n: int) -> str:
    return " + ".join(f"{i} * x**{i % 7}" for i in range(n))


def test_many_terms_take_work_linear_in_their_number():
    # one flat sympy Add: doubling the terms should about double the work (ratio 2);
    # quadratic work would give 4. Measured ratio: 1.97.
    assert len(_terms(300)) < MAX_LENGTH
    (small, _), w_small = calls_made(parse_expression, _terms(150), NS)
    (large, _), w_large = calls_made(parse_expression, _terms(300), NS)
    assert small is not None and large is not None and len(large.args) == 7  # x**0 .. x**6 collected
    assert w_large / w_small < 2.6, (w_small, w_large)
    assert w_large < 1_000 * 300  # measured 640 calls per term


# ------------------------------------------------------------ where diagnostics point


def span_of(text, raw, column=10):
    (d,) = bad(text, span=Span("m.yaml", 3, column, len(raw)), raw=raw)
    return d.span


def test_columns_point_at_the_token_in_a_plain_scalar():
    s = span_of("2 * kk + 1", "2 * kk + 1")
    assert (s.line, s.column, s.length) == (3, 14, 2)


def test_columns_skip_the_opening_quote():
    s = span_of("2 * kk", '"2 * kk"')
    assert (s.column, s.length) == (15, 2)
    s = span_of("it''s", "'it''''s'")  # a syntax error inside a single-quoted scalar
    assert s.line == 3


def test_columns_count_characters_not_bytes():
    # both names are unknown here: the second one sits after a two-byte character
    (d1, d2) = bad("μ + kk", span=Span("m.yaml", 1, 5, 8), raw="'μ + kk'")
    assert (d1.span.column, d2.span.column) == (6, 10)


def test_columns_after_leading_white_space():
    s = span_of("   kk", '"   kk"')
    assert s.column == 14


def test_columns_follow_a_folded_scalar_onto_its_next_line():
    (d,) = bad("k +\n kk", span=Span("m.yaml", 3, 10), raw="k +\n   kk")
    assert (d.span.line, d.span.column) == (4, 4)


def test_columns_behind_a_rewritten_in_port():
    (d,) = bad("gear.in.f + kk", span=Span("m.yaml", 1, 1), raw="gear.in.f + kk")
    assert d.span.column == 13


def test_syntax_error_column():
    (d,) = bad("x + * 2", span=Span("m.yaml", 1, 1), raw="x + * 2")
    assert d.span.column == 5


def test_without_raw_text_the_expression_is_taken_as_written():
    (d,) = bad("2 * kk", span=Span("m.yaml", 2, 5))
    assert d.span.column == 9


def test_the_subject_is_attached():
    (d,) = parse_expression("kk", NS, Span("m.yaml", 1, 1), subject="spring")[1]
    assert d.subject == "spring"


def test_long_expressions_are_shortened_in_messages():
    text = "kk + " + " + ".join(["x"] * 100)
    d = bad(text)[0]
    assert len(d.message) < 150 and "…" in d.message


def test_roots_and_functions_of_huge_exact_numbers_are_taken_in_floating_point(monkeypatch):
    """No function or root sees an exact number beyond BIG_EXACT_BITS (sympy would search for
    perfect powers and factors), and the work grows linearly with the number of terms."""
    import bgc.expr as expr_module
    seen = []
    for name in ("sqrt", "log", "exp", "sin"):
        fn, arity = expr_module.FUNCTIONS[name]
        monkeypatch.setitem(expr_module.FUNCTIONS, name,
                            ((lambda *a, fn=fn: seen.extend(a) or fn(*a)), arity))

    def text(n):
        return " + ".join(f"{f}(2**2000 + {i})" for i, f in zip(range(1, n + 1), ["sqrt", "log"] * n))
    assert len(text(80)) < MAX_LENGTH
    _, w40 = calls_made(ok, text(40))
    expr, w80 = calls_made(ok, text(80))
    assert expr.is_Float  # computed in floating point, not by an exact perfect-power search
    assert seen and all(exact_bits(a) <= BIG_EXACT_BITS for a in seen)
    assert w80 / w40 < 2.6, (w40, w80)  # linear: measured 2.0
    root, w = calls_made(ok, "(2**2000 + 1)**(1/3)")
    assert root.is_Float and w < 20_000
    assert ok("sqrt(8)") == 2 * sp.sqrt(2) and ok("27**(1/3)") == 3  # small numbers stay exact