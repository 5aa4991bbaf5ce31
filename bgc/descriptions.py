"""Human descriptions of a model's names (parameters, inputs, discrete variables, signal
blocks, elements) for the results file, read from the model files themselves.

The generated module carries names, units and kinds but not the authors' descriptions;
they are read again from the YAML (with submodels elaborated to flat names, so that an
instance's `front.slip` finds the `slip` of lib/wheel.yaml). Only the text is read: no
validation, no sympy. A model that cannot be read gives no descriptions (the simulation
itself reports its problems).
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

_SECTIONS = ("parameters", "inputs", "discrete", "signals", "elements")


@dataclass(frozen=True)
class ModelDescriptions:
    """name -> description, per section of the (flattened) model file."""

    parameters: dict = field(default_factory=dict)
    inputs: dict = field(default_factory=dict)
    discrete: dict = field(default_factory=dict)
    signals: dict = field(default_factory=dict)
    elements: dict = field(default_factory=dict)


_CACHE: dict = {}


def model_descriptions(model_path) -> ModelDescriptions:
    """Descriptions of every named thing of the model at `model_path` (cached by file and mtime)."""
    p = Path(model_path)
    try:
        key = (str(p.resolve()), os.stat(p).st_mtime_ns)
    except OSError:
        return ModelDescriptions()
    if key not in _CACHE:
        _CACHE[key] = _read(p)
    return _CACHE[key]


def _read(p: Path) -> ModelDescriptions:
    from .passes.elaborate import elaborate
    from .source import load_source
    try:
        doc, _ = load_source(p)
        if doc is None:
            return ModelDescriptions()
        doc, _ = elaborate(doc)
    except Exception:  # noqa: BLE001 - descriptions are decoration: never fail a run for them
        return ModelDescriptions()
    data = doc.data if isinstance(doc.data, dict) else {}
    out = {}
    for section in _SECTIONS:
        entries = data.get(section)
        out[section] = {str(k): v["description"].strip() for k, v in entries.items()
                        if isinstance(v, dict) and isinstance(v.get("description"), str)
                        and v["description"].strip()} if isinstance(entries, dict) else {}
    return ModelDescriptions(**out)


_VARIABLES = {"e": "effort", "f": "flow", "p": "momentum", "q": "displacement"}


def element_variable(name: str, element_kinds: dict) -> tuple[str, str, str] | None:
    """(element, port or '', variable letter) of an element variable such as `front.tyre.v.f`
    (port v of element front.tyre) or `car.body.f`; None when `name` is not one."""
    owner, _, var = name.rpartition(".")
    if var not in _VARIABLES or not owner:
        return None
    if owner in element_kinds:
        return owner, "", var
    element, _, port = owner.rpartition(".")
    if element in element_kinds:
        return element, port, var
    return None


def describe_element_variable(name: str, element_kinds: dict, d: ModelDescriptions) -> tuple[str, str] | None:
    """(description, kind) of an element variable, kind effort|flow|momentum|displacement."""
    found = element_variable(name, element_kinds)
    if found is None:
        return None
    element, port, var = found
    what = _VARIABLES[var]
    text = f"{what} of {element_kinds[element]} '{element}'" + (f" at port {port}" if port else "")
    extra = d.elements.get(element)
    return (f"{text}: {extra}" if extra else text), what
