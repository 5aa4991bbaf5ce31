"""One compile of each shipped model per test session, shared by the per-model test families.

compile_model is the expensive step of the code-generation and C tests; each family used
to keep its own cache, so a model was compiled once per family. The StateEquations and the
generated module are treated as read-only by the tests.
"""
from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import bgc
from bgc.codegen.cache import sha256_file
from bgc.codegen.python_module import generate_module
from bgc.errors import ModelError


@lru_cache(maxsize=None)
def compiled(path: Path):
    """The model's StateEquations, or the ModelError bgc raised."""
    try:
        return bgc.compile_model(path)
    except ModelError as exc:
        return exc


@lru_cache(maxsize=None)
def generated(path: Path):
    """(StateEquations, GeneratedModule), or the ModelError bgc raised."""
    se = compiled(path)
    if isinstance(se, ModelError):
        return se
    return se, generate_module(se, model_sha256=sha256_file(path), source_file=path.name)
