"""bgc: a bond-graph compiler for vehicle mechatronic systems."""
__version__ = "0.1.0"

__all__ = ["__version__", "check", "check_model", "compile_model", "load_model"]


def __getattr__(name):
    # the compiler (sympy, pydantic) is imported on first use, so that `bgc --version`
    # and the standalone parts (results, generated modules) start quickly
    if name in ("check", "check_model", "compile_model", "load_model"):
        from . import api
        return getattr(api, name)
    raise AttributeError(f"module 'bgc' has no attribute {name!r}")
