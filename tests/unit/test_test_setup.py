"""The test set-up itself: CI runs the README's command, and slow tests are opt-in."""
from __future__ import annotations

import importlib.util
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def _sh_blocks(text: str) -> list[str]:
    return [b.strip() for b in re.findall(r"```sh\n(.*?)```", text, flags=re.S)]


def test_ci_runs_the_readme_test_command_in_a_venv_inside_the_clone():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    setup = readme.split("## Set-up", 1)[1].split("\n## ", 1)[0]
    blocks = _sh_blocks(setup)
    assert len(blocks) >= 2
    command = blocks[1]
    assert "\n" not in command
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    assert command in ci.splitlines(), command
    assert command.startswith("python -m venv .venv && . .venv/bin/activate && ")
    assert "python -m pytest --slow" in command  # CI runs the slow validations too
    assert '"$status" -eq 5' in ci  # pytest's "no tests collected" fails CI


class _Config:
    def __init__(self, slow=False, markexpr=""):
        self.options = {"--slow": slow, "-m": markexpr}

    def getoption(self, name, default=None):
        return self.options.get(name, default)


def _conftest():
    spec = importlib.util.spec_from_file_location("bgc_tests_conftest", ROOT / "tests" / "conftest.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_slow_tests_run_only_when_asked_for():
    c = _conftest()
    assert not c.runs_slow_tests(_Config())
    assert c.runs_slow_tests(_Config(slow=True))
    assert c.runs_slow_tests(_Config(markexpr="slow"))
    assert not c.runs_slow_tests(_Config(markexpr="not slow"))


def test_the_default_run_skips_slow_items():
    c = _conftest()

    class Item:
        def __init__(self, slow):
            self.keywords = {"slow": True} if slow else {}
            self.markers = []

        def add_marker(self, m):
            self.markers.append(m)
    quick, slow = Item(False), Item(True)
    c.pytest_collection_modifyitems(_Config(), [quick, slow])
    assert quick.markers == [] and [m.name for m in slow.markers] == ["skip"]
    again = Item(True)
    c.pytest_collection_modifyitems(_Config(slow=True), [again])
    assert again.markers == []
