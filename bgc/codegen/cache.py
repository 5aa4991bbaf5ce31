"""Generated modules cached by content hash, so a repeated run does not re-derive.

Key: SHA-256 of the model file's bytes, the bgc version, the code-generator
version and a fingerprint of bgc's own sources. Location: $BGC_CACHE_DIR, else $XDG_CACHE_HOME/bgc, else ~/.cache/bgc.

Beside each cached module its compiled code object is kept (`<module>.<python tag>.code`,
marshal), keyed by the SHA-256 of the module's source and the interpreter's bytecode
magic: with PYTHONDONTWRITEBYTECODE set, Python itself keeps no .pyc, and compiling a
large generated module costs tens of milliseconds at every run.
"""
from __future__ import annotations

import hashlib
import importlib.util
import marshal
import os
import sys
import tempfile
from pathlib import Path

from .. import __version__
from .python_module import CODEGEN_VERSION, generate_module


def cache_dir() -> Path:
    if os.environ.get("BGC_CACHE_DIR"):
        return Path(os.environ["BGC_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "bgc"


_COMPILER_HASH: list[str] = []


def compiler_fingerprint() -> str:
    """Hash of bgc's own sources, so that any change to the compiler invalidates the cache
    (a version number alone would miss changes between releases)."""
    if not _COMPILER_HASH:
        h = hashlib.sha256()
        root = Path(__file__).resolve().parents[1]
        for f in sorted(root.rglob("*.py")):
            h.update(f.relative_to(root).as_posix().encode())
            h.update(f.read_bytes())
        _COMPILER_HASH.append(h.hexdigest())
    return _COMPILER_HASH[0]


def sha256_file(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _code_path(path: Path) -> Path:
    return path.with_name(f"{path.name}.{sys.implementation.cache_tag}.code")


def _code_header(source: bytes) -> bytes:
    """Bytecode magic (changes with the interpreter's bytecode) + SHA-256 of the source."""
    return importlib.util.MAGIC_NUMBER + hashlib.sha256(source).digest()


def _write_atomic(path: Path, data: bytes) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def compiled_code(path: Path, source: bytes | None = None):
    """The code object of the Python file at `path`, from its cached marshal file when that
    was made from the same source by the same bytecode version, else compiled (and cached;
    a cache that cannot be written is skipped)."""
    path = Path(path)
    if source is None:
        source = path.read_bytes()
    header = _code_header(source)
    cpath = _code_path(path)
    try:
        data = cpath.read_bytes()
        if data[:len(header)] == header:
            return marshal.loads(data[len(header):])
    except (OSError, ValueError, EOFError, TypeError):  # missing or damaged: compile again
        pass
    code = compile(source, str(path), "exec", dont_inherit=True)
    try:
        _write_atomic(cpath, header + marshal.dumps(code))
    except OSError:
        pass
    return code


def import_source(path: Path, name: str, cache_code: bool = False):
    """Import the Python file at `path` as module `name` (not entered in sys.modules);
    with cache_code, its compiled code object is kept beside it (see `compiled_code`)."""
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    if cache_code:
        exec(compiled_code(path), mod.__dict__)  # our own generated code, written from sympy trees
    else:
        spec.loader.exec_module(mod)  # our own generated code, written from sympy trees
    return mod


def load_generated(model_path: str | Path, use_cache: bool = True):
    """Return (module, model_sha256, cache_hit) for a model file."""
    from ..api import compile_model
    model_path = Path(model_path)
    data = model_path.read_bytes()
    from ..passes.elaborate import definition_files
    deps = definition_files(model_path) if b"instances:" in data else []
    # a model made of submodels is identified by its own bytes and those of every file it uses
    whole = data + b"".join(b"\0" + d.read_bytes() for d in deps)
    model_sha = hashlib.sha256(whole).hexdigest()
    key = hashlib.sha256(whole + f"|{__version__}|{CODEGEN_VERSION}|{compiler_fingerprint()}".encode()).hexdigest()[:20]
    target = cache_dir() / f"{model_path.stem}_{key}.py"
    modname = f"bgc_generated_{model_path.stem}_{key}"
    if use_cache and target.exists():
        try:
            return import_source(target, modname, cache_code=True), model_sha, True
        except Exception:  # a damaged cache entry is regenerated
            pass
    se = compile_model(model_path, text=data.decode("utf-8"))
    gm = generate_module(se, model_sha256=model_sha, source_file=model_path.name)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=target.parent, suffix=".tmp")
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(gm.source)
        os.replace(tmp, target)
        return import_source(target, modname, cache_code=True), model_sha, False
    except OSError:  # read-only cache: generate into a temporary folder
        with tempfile.TemporaryDirectory() as d:
            p = Path(d) / f"{modname}.py"
            p.write_text(gm.source, encoding="utf-8")
            mod = import_source(p, modname)
            sys.modules.pop(modname, None)
            return mod, model_sha, False
