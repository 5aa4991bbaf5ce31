"""Every shell command of README.md runs as written, in a copy of the checkout.

The commands are taken from the README's ```sh and ```bash blocks; a block preceded by a
`<!-- readme-test: set-up ... -->` comment is skipped (installation, a Dask cluster,
benchmarks). `bgc` is the console script; here it runs this checkout's `python -m bgc`.
Each command must exit 0 and print no traceback. The quick subset runs by default; the
whole tour (sweeps of dozens of runs, the bicycle turn) is marked slow.
"""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"
BLOCK = re.compile(r"(<!-- readme-test: set-up[^>]*-->\s*\n)?```(?:sh|bash)\n(.*?)```", re.S)

# Commands cheap enough for every test run (seconds each); they must be in the README as
# written, so that this test notices when the README changes them.
QUICK = (
    "bgc elements",
    "bgc check models/quarter_car.yaml -v",
    "bgc export equations - --format text < models/quarter_car.yaml",
    "bgc simulate models/quarter_car_bump.yaml --set ks=20000 --t-end 2 -o outputs/stiff.h5",
)


def readme_commands() -> list[str]:
    """Logical command lines of the README's shell blocks that are not marked set-up."""
    out = []
    for m in BLOCK.finditer(README.read_text(encoding="utf-8")):
        if m.group(1):
            continue
        logical = ""
        for line in m.group(2).splitlines():
            if line.rstrip().endswith("\\"):
                logical += line.rstrip()[:-1] + " "
                continue
            logical += line
            if logical.strip() and not logical.lstrip().startswith("#"):
                out.append(re.sub(r"\s+#\s.*$", "", logical).strip())   # the trailing comment
            logical = ""
    return out


def _strip(cmd: str) -> str:
    return re.sub(r"\s+", " ", cmd)


@pytest.fixture(scope="module")
def checkout(tmp_path_factory):
    """A copy of the checkout as a fresh clone has it (no outputs/, no caches), with a `bgc`
    on PATH that runs this copy."""
    root = tmp_path_factory.mktemp("clone")
    ignore = shutil.ignore_patterns("outputs", "__pycache__", ".git", "*.egg-info", ".venv", "build")
    for name in ("README.md", "pyproject.toml", "bgc", "models", "schemas", "docs"):
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, root / name, ignore=ignore)
        elif src.exists():
            shutil.copy2(src, root / name)
    bindir = root / ".bin"
    bindir.mkdir()
    (bindir / "bgc").write_text(f'#!/bin/sh\nexec "{sys.executable}" -m bgc "$@"\n')
    (bindir / "bgc").chmod(0o755)
    env = {**os.environ, "PATH": f"{bindir}{os.pathsep}{os.environ.get('PATH', '')}", "PYTHONPATH": str(root),
           "BGC_CACHE_DIR": str(tmp_path_factory.mktemp("cache")), "NO_COLOR": "1", "MPLBACKEND": "Agg"}
    return root, env


def run_in(checkout, cmd: str) -> subprocess.CompletedProcess:
    root, env = checkout
    return subprocess.run(["bash", "-e", "-o", "pipefail", "-c", cmd], cwd=root, env=env,
                          capture_output=True, text=True, timeout=1800)


def _assert_ran(proc, cmd):
    text = proc.stdout + proc.stderr
    assert proc.returncode == 0, f"{cmd}\nexit {proc.returncode}\n{text[-3000:]}"
    assert "Traceback" not in text and "internal error" not in text, f"{cmd}\n{text[-3000:]}"


def test_the_quick_commands_are_in_the_readme():
    found = {_strip(c) for c in readme_commands()}
    missing = [c for c in QUICK if _strip(c) not in found]
    assert not missing, f"README.md no longer has: {missing}"


def test_set_up_blocks_are_left_out():
    cmds = readme_commands()
    assert not any(c.startswith(("pip ", "python -m venv", "python bench/")) for c in cmds)
    assert not any("--scheduler" in c for c in cmds)
    assert any(c.startswith("bgc sweep ") for c in cmds)


def test_quick_readme_commands_run(checkout):
    for cmd in QUICK:
        _assert_ran(run_in(checkout, cmd), cmd)
    root, _ = checkout
    assert (root / "outputs" / "stiff.h5").is_file()


@pytest.mark.slow
def test_every_readme_command_runs(checkout):
    """In README order, as a new user would type them (later commands read earlier results)."""
    for cmd in readme_commands():
        _assert_ran(run_in(checkout, cmd), cmd)
