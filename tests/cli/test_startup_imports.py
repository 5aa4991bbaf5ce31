"""`bgc --version` and `bgc --help` stay quick: they import none of the heavy libraries.

Checked by what the interpreter imports (`python -X importtime`), not by a clock: the
compiler's sympy alone takes about half a second to import, scipy and h5py a tenth each.
"""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
HEAVY = {"sympy", "scipy", "h5py", "matplotlib", "xarray", "pandas"}


def imported_modules(*args: str) -> set[str]:
    env = {**os.environ, "PYTHONPATH": str(ROOT), "NO_COLOR": "1"}
    proc = subprocess.run([sys.executable, "-X", "importtime", "-m", "bgc", *args], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    names = set()
    for line in proc.stderr.splitlines():
        if line.startswith("import time:") and line.count("|") == 2:
            name = line.rsplit("|", 1)[1].strip()
            names.add(name.split(".")[0])
    assert "bgc" in names, "importtime output not understood"
    return names


@pytest.mark.parametrize("args", [("--version",), ("--help",)])
def test_version_and_help_import_no_heavy_library(args):
    heavy = imported_modules(*args) & HEAVY
    assert not heavy, f"bgc {' '.join(args)} imports {sorted(heavy)}"


@pytest.mark.parametrize("command", ["check", "simulate", "sweep", "plot"])
def test_command_help_imports_no_sympy(command):
    assert not imported_modules(command, "--help") & {"sympy", "scipy", "h5py"}
