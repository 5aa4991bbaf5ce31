"""User text (descriptions, units, file names) must never become code in a generated module."""
import io
import subprocess
import sys
import tokenize

import bgc
from bgc.codegen.python_module import generate_module

EVIL = '''bgc: 1
model: evil
parameters:
  k: {value: 1.0, unit: "N/m", description: "x\\"\\"\\"\\nimport os; os.system('touch pwned')\\n\\"\\"\\""}
  m: {value: 1.0, description: "line one\\rline two\\u2028three"}
inputs:
  u_in: {description: "\\"\\"\\"; import os; os.system('touch pwned_input') #"}
elements:
  src: {type: Se, effort: u_in, description: "\\"\\"\\"\\nraise SystemExit(7)\\n\\"\\"\\""}
  j: {type: "1"}
  spring: {type: C, stiffness: k}
  mass: {type: I, mass: m}
bonds: [src -> j, j -> spring, j -> mass]
'''


EVIL_UNIT = '''bgc: 1
model: evil_unit
parameters:
  k: {value: 1.0, unit: "N/m\\"\\"\\"\\nimport os; os.system('touch pwned_unit')\\n\\"\\"\\""}
elements:
  src: {type: Se, effort: 1}
  j: {type: "1"}
  spring: {type: C, stiffness: k}
bonds: [src -> j, j -> spring]
'''


def test_a_unit_that_is_not_a_unit_never_reaches_the_generated_module(tmp_path):
    model = tmp_path / "evil_unit.yaml"
    model.write_text(EVIL_UNIT, encoding="utf-8")
    r = bgc.check(model)
    assert [(d.code, d.subject) for d in r.errors] == [("BGC801", "k")]
    assert not any(p.name.startswith("pwned") for p in tmp_path.iterdir())


def test_descriptions_cannot_break_out_of_the_generated_module(tmp_path):
    model = tmp_path / "evil.yaml"
    model.write_text(EVIL, encoding="utf-8")
    se = bgc.compile_model(model)
    source = generate_module(se, source_file='evil"""\nimport os\n.yaml').source
    compile(source, "evil_generated.py", "exec")  # still valid Python
    path = tmp_path / "evil_generated.py"
    path.write_text(source, encoding="utf-8")
    proc = subprocess.run([sys.executable, "-I", str(path)], cwd=tmp_path, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert not any(p.name.startswith("pwned") for p in tmp_path.iterdir())
    # the text is kept, but only inside comments and string literals: no code token spells it
    assert "touch pwned" in source
    tokens = tokenize.generate_tokens(io.StringIO(source).readline)
    names = {t.string for t in tokens if t.type == tokenize.NAME}
    assert "os" not in names and "system" not in names and "SystemExit" not in names
