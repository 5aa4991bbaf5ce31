"""The cell ladder of compile_scaling.py as an imported generated module (shared by the benchmarks)."""
from __future__ import annotations

import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from compile_scaling import chain_model  # noqa: E402

from bgc.api import compile_model  # noqa: E402
from bgc.codegen.cache import import_source  # noqa: E402
from bgc.codegen.python_module import generate_module  # noqa: E402


class ConstantInput:
    """An input as the simulator consumes it (only .scalar is used)."""

    def __init__(self, value: float):
        self.value = value
        self.scalar = lambda t: value


def chain_module(n: int, **params):
    """(module, parameter tuple) of a chain of n cells (2 n states)."""
    text = chain_model(n, **params)
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / f"chain_{n}.yaml"
        path.write_text(text)
        gm = generate_module(compile_model(path, text=text))
        src = Path(d) / f"chain_{n}_mod.py"
        src.write_text(gm.source)
        mod = import_source(src, f"chain_{n}_mod")
    return mod, tuple(mod.PARAMETER_DEFAULTS)
