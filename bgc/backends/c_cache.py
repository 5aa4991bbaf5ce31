"""Generated C cached by content hash, like the Python module (bgc.codegen.cache).

Key: the model's SHA-256 (with every file it uses), the bgc version, the C generator's
version and the fingerprint of bgc's sources. Entry: <cache dir>/c/<stem>_<key>.json
holding the GeneratedC (source, header and tables); its library is keyed by the C's hash.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import tempfile
from pathlib import Path

from .. import __version__
from ..codegen.c_module import C_CODEGEN_VERSION, GeneratedC, generate_c
from .c_build import c_cache_dir


def _to_json(gc: GeneratedC) -> str:
    return json.dumps(dataclasses.asdict(gc))


def _from_json(text: str) -> GeneratedC:
    d = json.loads(text)

    def tup(v):
        return tuple(tup(x) for x in v) if isinstance(v, list) else v
    return GeneratedC(**{k: tup(v) for k, v in d.items()})


def load_generated_c(model_path, model_sha256: str, use_cache: bool = True) -> GeneratedC:
    """The GeneratedC of a model file, from the cache when its key matches."""
    from ..api import compile_model
    from ..codegen.cache import compiler_fingerprint
    model_path = Path(model_path)
    key = hashlib.sha256(f"{model_sha256}|{__version__}|{C_CODEGEN_VERSION}|{compiler_fingerprint()}"
                         .encode()).hexdigest()[:20]
    target = c_cache_dir() / f"{model_path.stem}_{key}.json"
    if use_cache and target.exists():
        try:
            return _from_json(target.read_text(encoding="utf-8"))
        except (ValueError, TypeError, KeyError):  # a damaged entry is regenerated
            pass
    gc = generate_c(compile_model(model_path), model_sha256=model_sha256, source_file=model_path.name)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=target.parent, suffix=".tmp")
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(_to_json(gc))
        os.replace(tmp, target)
    except OSError:  # read-only cache: use it uncached
        pass
    return gc
