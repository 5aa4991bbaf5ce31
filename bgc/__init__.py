"""bgc: a bond-graph compiler for vehicle mechatronic systems."""
__version__ = "0.1.0"

import sys as _sys  # noqa: E402
import types as _types  # noqa: E402

__all__ = ["__version__", "check", "check_model", "compile_model", "load_model",
           "load", "simulate", "linearize"]

# The notebook API (bgc.load, bgc.check, bgc.simulate, bgc.linearize) is imported on first use (PEP 562).
_NOTEBOOK = frozenset({"load", "check", "simulate", "linearize", "Model", "Results", "Linearization"})
_API = frozenset({"check_model", "compile_model", "load_model"})


def __getattr__(name):
    if name == "simulate":  # the submodule, made callable below
        import importlib
        return importlib.import_module(".simulate", __name__)
    if name in _NOTEBOOK:
        from . import notebook
        return getattr(notebook, name)
    if name in _API:
        # the compiler (sympy, pydantic) is imported on first use, so that `bgc --version`
        # and the standalone parts (results, generated modules) start quickly
        from . import api
        return getattr(api, name)
    raise AttributeError(f"module 'bgc' has no attribute {name!r}")


class _SimulateModule(_types.ModuleType):
    """bgc.simulate is the simulation module and, called, the notebook function bgc.notebook.simulate."""

    def __call__(self, *args, **kwargs):
        from .notebook import simulate
        return simulate(*args, **kwargs)


class _Package(_types.ModuleType):
    def __setattr__(self, name, value):
        # importing the submodule bgc.simulate binds it here: keep `bgc.simulate(...)` callable
        if name == "simulate" and type(value) is _types.ModuleType:
            value.__class__ = _SimulateModule
        super().__setattr__(name, value)


_sys.modules[__name__].__class__ = _Package
