"""Pydantic models of the model file: the only module that knows its field names.

Validation runs in two steps so that messages stay in the user's terms: the file
as a whole, then each element against the model of its kind (generated from the
element registry, so that schema and registry cannot drift).
"""
from __future__ import annotations

import difflib
import json
from typing import Annotated, Any, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, PrivateAttr, ValidationError, WithJsonSchema, create_model, field_validator, model_validator

from .elements import REGISTRY
from .elements.signals import SIGNAL_KINDS
from .errors import Diagnostic, error
from .passes.multibond import MAX_DIM, VECTOR_KINDS
from .naming import latex_problem
from .source import SourceDoc, one_line

FORMAT_VERSION = 1
SCHEMA_DIR_NAME = "schemas"
MODEL_SCHEMA_FILE = "bgc-model.schema.json"

Number = Union[int, float]
Expression = Annotated[Union[int, float, str], Field(description="a number or a safe expression")]


# a vector element's law: one entry per component or an n×n matrix (a compact schema:
# pydantic would spell the expression type out at every level of every law key)
_SCALAR_JSON = {"type": ["number", "string"]}
VectorLaw = Annotated[Union[list[Expression], list[list[Expression]]], WithJsonSchema({
    "type": "array", "description": "a list of n (one value per component) or an n×n matrix",
    "items": {"anyOf": [_SCALAR_JSON, {"type": "array", "items": _SCALAR_JSON}]}})]


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", populate_by_name=True)


def _no_bool(v):
    if isinstance(v, bool):
        raise ValueError(f"must be a number, not the boolean {'true' if v else 'false'}")
    return v


class ParameterSpec(Strict):
    value: float = Field(description="numerical value (SI units recommended)", allow_inf_nan=False)
    unit: str | None = None
    description: str | None = None
    source: str | None = Field(None, description="where the value comes from (book equation, paper, datasheet)")
    latex: str | None = Field(None, description="LaTeX symbol for equation export, e.g. 'm_{u}'; a safe subset "
                              "only (letters, digits, _ ^ { } ', Greek letters, accents, \\mathrm and friends: "
                              "see docs/language.md)")

    _value_not_bool = field_validator("value", mode="before")(classmethod(lambda cls, v: _no_bool(v)))


class InputSpec(Strict):
    unit: str | None = None
    description: str | None = None
    default: float = Field(0.0, description="value used when a scenario does not drive this input",
                           allow_inf_nan=False)

    _default_not_bool = field_validator("default", mode="before")(classmethod(lambda cls, v: _no_bool(v)))


class BondSpec(Strict):
    from_: str = Field(alias="from", description="tail of the half-arrow: 'element' or 'element.port'")
    to: str = Field(description="head of the half-arrow: 'element' or 'element.port'")
    name: str | None = Field(None, description="bond name (default b1, b2, … in declaration order)")
    stroke: Literal["from", "to"] | None = Field(
        None, description="fixed causality: the end that carries the causal stroke (receives effort)")
    pseudo: bool = Field(False, description="a pseudo bond: effort·flow is not power (e.g. T and Ḣ); the "
                         "energy audit leaves out the part of the model it belongs to")
    prefer_stroke: Literal["from", "to"] | None = Field(
        None, description="preferred causality, used when the procedure has a free choice")
    dim: int | None = Field(None, ge=1, description="dimension of a multibond (checked against its ends)")
    description: str | None = None

    @model_validator(mode="after")
    def _one_causality(self):
        if self.stroke and self.prefer_stroke:
            raise ValueError("give either 'stroke' (fixed) or 'prefer_stroke', not both")
        return self


BondEntry = Annotated[Union[str, BondSpec], Field(
    description="'a -> b' (power from a to b; ports as 'gear.out') or a mapping with options")]


def _law_problem(kind, given: list[str]) -> str | None:
    """Why this set of law keys is not acceptable for the kind (its `law_mode`), or None."""
    if hasattr(kind, "law_problem"):
        return kind.law_problem(given)
    keys = kind.law_keys()
    if kind.law_required and not given:
        return f"{kind.name} needs one of: {', '.join(keys)}"
    if len(given) > 1:
        return f"give only one of {', '.join(given)}"
    return None


def _element_model(kind) -> type[BaseModel]:
    fields: dict[str, Any] = {
        "type": (Literal[kind.name], Field(description=kind.description)),
        "description": (str | None, None),
    }
    if kind.field:
        fields["ports"] = (list[str], Field(description="the field's port names, in order"))
    vector = kind.name in VECTOR_KINDS
    if vector:  # multibonds (passes/multibond.py expands them before this schema is applied)
        fields["dim"] = (int | None, Field(None, ge=1, le=MAX_DIM, description="dimension of a vector "
                         "(multibond) element: components x, y, z (c1 … cn above 3)"))
        fields["components"] = (list[str] | None, Field(None, description="component names of a vector "
                                "element, e.g. [u, v, w] (sets its dimension)"))
    for law in kind.laws:
        if kind.field:
            t = list[list[Expression]] if law.key == "mass_matrix" else dict[str, Expression]
            fields[law.key] = (t | None, Field(None, description=law.meaning))
        elif vector:
            t = Union[Expression, VectorLaw]
            fields[law.key] = (t | None, Field(None, description=law.meaning + " (a vector element: one value "
                               "for every component, a list of n for the diagonal, or an n×n matrix)"))
        else:
            fields[law.key] = (Expression | None, Field(None, description=law.meaning))
    keys = kind.law_keys()

    def one_law(self):
        given = [k for k in keys if getattr(self, k) is not None]
        problem = _law_problem(kind, given)
        if problem:
            raise ValueError(problem)
        return self

    validators = {"one_law": model_validator(mode="after")(one_law)}
    name = "Element_" + {"0": "Zero", "1": "One"}.get(kind.name, kind.name)
    return create_model(name, __config__=ConfigDict(extra="forbid"), __validators__=validators, **fields)


ELEMENT_MODELS: dict[str, type[BaseModel]] = {name: _element_model(k) for name, k in REGISTRY.items()}
ElementSpec = Annotated[Union[tuple(ELEMENT_MODELS.values())], Field(discriminator="type")]


def _signal_model(kind) -> type[BaseModel]:
    forms = {"expr": Expression, "exprs": list[Expression], "numbers": list[float],
             "matrix": list[list[float]], "number": float}
    fields: dict[str, Any] = {
        "type": (Literal[kind.name], Field(description=kind.description)),
        "description": (str | None, None),
    }
    for f in kind.fields:
        t = forms[f.form]
        fields[f.name] = (t, Field(description=f.doc or f.name)) if f.required else (t | None, Field(None))
    return create_model("Signal_" + kind.name, __config__=ConfigDict(extra="forbid"), **fields)


SIGNAL_MODELS: dict[str, type[BaseModel]] = {name: _signal_model(k) for name, k in SIGNAL_KINDS.items()}
SignalSpec = Annotated[Union[tuple(SIGNAL_MODELS.values())], Field(discriminator="type")]


class DiscreteSpec(Strict):
    initial: float = Field(0.0, description="value at the start of a run", allow_inf_nan=False)
    unit: str | None = None
    description: str | None = None


class ControllerSpec(Strict):
    period: float = Field(gt=0, description="sample period [s]", allow_inf_nan=False)
    offset: float = Field(0.0, ge=0, description="time of the first sample after the start [s]", allow_inf_nan=False)
    update: dict[str, Expression] = Field(description="discrete variable: new value; all computed from the "
                                          "values just before the sample")
    description: str | None = None


class EventSpec(Strict):
    when: Expression = Field(description="the event fires when this expression crosses zero")
    direction: Literal["rising", "falling", "both"] = "both"
    set: dict[str, Expression] = Field(description="discrete variable or state: new value")
    description: str | None = None


class PortSpec(Strict):
    to: str = Field(description="what the port stands for: a junction, 'element', 'element.port' "
                    "or a port of an instance ('wheel.hub')")
    description: str | None = None


class InstanceSpec(Strict):
    model: str = Field(description="the submodel: a model file (path relative to this file) or the name "
                       "of a definition under 'submodels:'")
    parameters: dict[str, Expression] = Field(
        default_factory=dict, description="parameter overrides: a number, or an expression of this model's "
        "parameters (the submodel's parameter is then replaced by it)")
    inputs: dict[str, Expression] = Field(default_factory=dict, description="the submodel's inputs driven "
                                          "from this model: input name: expression of this model's names")
    description: str | None = None


class ModelFile(Strict):
    """A bgc model file (format version 1)."""

    bgc: Literal[1] = Field(description="format version of the file")
    model: str = Field(description="model name (an identifier)")
    description: str | None = None
    parameters: dict[str, ParameterSpec] = Field(default_factory=dict)
    inputs: dict[str, InputSpec] = Field(default_factory=dict)
    elements: dict[str, ElementSpec] = Field(default_factory=dict)
    bonds: list[BondEntry] = Field(default_factory=list)
    signals: dict[str, SignalSpec] = Field(default_factory=dict, description="signal blocks (no power)")
    discrete: dict[str, DiscreteSpec] = Field(default_factory=dict,
                                              description="discrete variables, changed by controllers and events")
    controllers: dict[str, ControllerSpec] = Field(default_factory=dict, description="sampled-data controllers")
    events: dict[str, EventSpec] = Field(default_factory=dict, description="zero-crossing events")
    ports: dict[str, Union[str, PortSpec]] = Field(
        default_factory=dict, description="the model's interface when it is used as a submodel: port name: "
        "junction, element or element.port inside it")
    instances: dict[str, InstanceSpec] = Field(
        default_factory=dict, description="submodels used by this model; their names become prefixes "
        "(front_wheel.tyre.q)")
    submodels: dict[str, dict] = Field(
        default_factory=dict, description="submodel definitions in this file (each like a model file "
        "without 'bgc' and 'model')")
    # names declared in the file but invalid (set by validate_model on a partial spec)
    _broken: frozenset = PrivateAttr(default_factory=frozenset)

    @field_validator("parameters", mode="before")
    @classmethod
    def _bare_numbers(cls, v):
        if isinstance(v, dict):
            return {k: ({"value": x} if isinstance(x, (int, float)) and not isinstance(x, bool) else x)
                    for k, x in v.items()}
        return v

    @field_validator("inputs", mode="before")
    @classmethod
    def _bare_inputs(cls, v):
        if isinstance(v, dict):
            return {k: ({} if x is None else x) for k, x in v.items()}
        return v


# ---------------------------------------------------------------- diagnostics


def _pretty(err: dict, fields: list[str]) -> tuple[str, str | None]:
    t, loc, msg = err["type"], err["loc"], err["msg"]
    last = str(loc[-1]) if loc else ""
    if t == "missing":
        return f"missing required key '{last}'", None
    if t == "extra_forbidden":
        close = difflib.get_close_matches(last, fields, n=1)
        return f"unknown key '{last}'", (f"did you mean '{close[0]}'?" if close else None)
    if t == "literal_error" and last == "bgc":
        return f"unsupported format version {err.get('input')!r}; this bgc reads version {FORMAT_VERSION}", None
    if t in {"float_parsing", "float_type", "int_type", "int_parsing"}:
        return f"'{last}' must be a number, got {err.get('input')!r}", None
    if t in {"string_type"}:
        return f"'{last}' must be a string, got {err.get('input')!r}", None
    if t in {"dict_type", "model_type", "model_attributes_type"}:
        return f"'{last}' must be a mapping, got {type(err.get('input')).__name__}", None
    if t == "list_type":
        return f"'{last}' must be a list, got {type(err.get('input')).__name__}", None
    if t == "value_error":
        return msg.removeprefix("Value error, "), None
    return msg, None


def _fields_of(model: type[BaseModel]) -> list[str]:
    out = []
    for name, f in model.model_fields.items():
        out.append(f.alias or name)
    return out


def _map_errors(doc: SourceDoc, exc: ValidationError, prefix: tuple, model) -> list[Diagnostic]:
    """Pydantic errors of a whole-file model → diagnostics (used for scenario files)."""
    diags = []
    seen = set()
    for err in exc.errors():
        loc = tuple(x for x in err["loc"] if not (isinstance(x, str) and (x.startswith("function-") or x in {"str", "BondSpec", "int", "float"})))
        # union branches of a bond entry report twice; keep the mapping branch's message
        key = (loc, err["type"])
        if key in seen:
            continue
        seen.add(key)
        path = prefix + loc
        target_model = model
        if len(loc) >= 2 and loc[0] == "parameters":
            target_model = ParameterSpec
        elif len(loc) >= 2 and loc[0] == "inputs":
            target_model = InputSpec
        elif len(loc) >= 2 and loc[0] == "bonds":
            target_model = BondSpec
        msg, sugg = _pretty(err, _fields_of(target_model))
        on_key = err["type"] == "extra_forbidden"
        where = " / ".join(str(p) for p in path[:-1]) if on_key else " / ".join(str(p) for p in path)
        subject = str(path[1]) if len(path) > 1 else None
        diags.append(error("BGC102" if "format version" in msg else "BGC101",
                           f"{msg}" + (f" (in {where})" if where else ""),
                           doc.span(path, key=on_key), suggestion=sugg, subject=subject))
    return diags


def _what(v) -> str:
    """A value described in YAML terms, for messages."""
    if v is None:
        return "nothing (an empty value)"
    if isinstance(v, bool):
        return f"the boolean {'true' if v else 'false'}"
    if isinstance(v, (int, float)):
        return f"the number {v!r}"
    if isinstance(v, str):
        return f"'{v if len(v) <= 40 else v[:39] + '…'}'"
    if isinstance(v, dict):
        return "a mapping"
    if isinstance(v, list):
        return "a list"
    return type(v).__name__


_MAPPING_EXAMPLE = {
    "parameter": "a number or a mapping such as {value: 1.5, unit: kg}",
    "input": "a mapping such as {unit: N, description: ...} (or nothing)",
    "element": "a mapping such as {type: C, stiffness: k}",
}


class _Checker:
    """Validates one model file piece by piece, so that one bad element does not
    hide the problems of the others, and words every message in file terms."""

    def __init__(self, doc: SourceDoc):
        self.doc = doc
        self.diags: list[Diagnostic] = []
        self.broken: set[str] = set()

    def add(self, code, message, path, key=False, **kw):
        if tuple(path) in self.doc.flagged:  # the source pass already reported this value
            return
        self.diags.append(error(code, message, self.doc.span(path, key=key), **kw))

    def quote_hint(self, path, field: str, value) -> str | None:
        raw = self.doc.raw(path)
        if raw is not None and not isinstance(value, str) and raw[:1] not in "'\"":
            return f'quote it: {field}: "{raw}"'
        return None

    def pydantic(self, exc: ValidationError, prefix: tuple, model, context: str, skip_value_errors=False,
                 subject: str | None = None):
        fields = _fields_of(model)
        seen = set()
        for err in exc.errors():
            t = err["type"]
            if skip_value_errors and t == "value_error":
                continue
            loc = tuple(x for x in err["loc"] if not (isinstance(x, str) and x.startswith("function-")))
            if (loc, t) in seen:
                continue
            seen.add((loc, t))
            path = prefix + loc
            last = str(loc[-1]) if loc else ""
            value = err.get("input")
            sugg = None
            on_key = False
            if t == "missing":
                msg = f"missing required key '{last}'"
                path, on_key = prefix, True
            elif t == "extra_forbidden":
                close = difflib.get_close_matches(last, fields, n=1)
                msg, on_key = f"unknown key '{last}'", True
                sugg = f"did you mean '{close[0]}'?" if close else None
                if sugg is None:
                    sugg = f"{context} takes: {', '.join(fields)}"
            elif t in {"float_parsing", "float_type", "int_type", "int_parsing"}:
                msg = f"'{last}' must be a number, got {_what(value)}"
            elif t == "finite_number":
                msg = f"'{last}' must be a finite number, got {_what(value)}"
            elif t == "string_type":
                msg = f"'{last}' must be text, got {_what(value)}"
                sugg = self.quote_hint(path, last, value)
            elif t == "literal_error":
                expected = err.get("ctx", {}).get("expected", "")
                msg = f"'{last}' must be {expected}, got {_what(value)}"
            elif t in {"dict_type", "model_type", "model_attributes_type"}:
                msg = f"'{last}' must be a mapping, got {_what(value)}"
            elif t == "value_error":
                msg = err["msg"].removeprefix("Value error, ")
            else:
                msg = err["msg"]
            self.add("BGC101", f"{context}: {msg}", path, key=on_key, suggestion=sugg, subject=subject)

    def text(self, data: dict, key: str, required: bool, context: str = ""):
        if key not in data or data[key] is None:
            if required:
                self.add("BGC101", f"missing required key '{key}'", ())
            return None
        v = data[key]
        if not isinstance(v, str):
            self.add("BGC101", f"{context}'{key}' must be text, got {_what(v)}", (key,),
                     suggestion=self.quote_hint((key,), key, v))
            return None
        return v

    def section(self, data: dict, key: str, kind: type) -> object:
        v = data.get(key)
        if v is None:
            return kind()
        if not isinstance(v, kind):
            want = "a mapping (name: ...)" if kind is dict else "a list (one '- a -> b' per line)"
            self.add("BGC101", f"'{key}' must be {want}, got {_what(v)}", (key,))
            return None
        return v

    # ------------------------------------------------------------ sections

    def parameters(self, raw: dict) -> dict:
        out = {}
        for name, v in raw.items():
            path = ("parameters", name)
            if (isinstance(v, (int, float)) and not isinstance(v, bool)) or _numeric_text(v):
                v = {"value": v}  # YAML 1.1 reads 1.5e3 as text: it is still the number meant
            if not isinstance(v, dict):
                self.add("BGC101", f"parameter '{name}' must be {_MAPPING_EXAMPLE['parameter']}, got {_what(v)}",
                         path, subject=name)
                self.broken.add(name)
                continue
            try:
                out[name] = ParameterSpec.model_validate(v)
            except ValidationError as exc:
                self.pydantic(exc, path, ParameterSpec, f"parameter '{name}'", subject=name)
                self.broken.add(name)
                continue
            tex = out[name].latex
            problem = latex_problem(tex) if tex is not None else None
            if problem is not None:  # the symbol goes into LaTeX and Markdown files verbatim
                start, end, why = problem
                span = self.doc.sub_span(path + ("latex",), start, end)
                self.diags.append(error("BGC103", f"parameter '{name}': latex symbol: {why}", span, subject=name,
                                        suggestion="write a symbol such as 'm_{u}', '\\hat{k}' or "
                                        "'\\mathrm{C}_{d}'"))
        return out

    def inputs(self, raw: dict) -> dict:
        out = {}
        for name, v in raw.items():
            path = ("inputs", name)
            if v is None:
                v = {}
            if not isinstance(v, dict):
                self.add("BGC101", f"input '{name}' must be {_MAPPING_EXAMPLE['input']}, got {_what(v)}",
                         path, subject=name)
                self.broken.add(name)
                continue
            try:
                out[name] = InputSpec.model_validate(v)
            except ValidationError as exc:
                self.pydantic(exc, path, InputSpec, f"input '{name}'", subject=name)
                self.broken.add(name)
        return out

    def element(self, name: str, raw) -> BaseModel | None:
        path = ("elements", name)
        if not isinstance(raw, dict):
            self.add("BGC101", f"element '{name}' must be {_MAPPING_EXAMPLE['element']}, got {_what(raw)}",
                     path, subject=name)
            return None
        if raw.get("type") is None:
            self.add("BGC101", f"element '{name}' has no 'type'", path, key=True, subject=name,
                     notes=(f"known types: {', '.join(ELEMENT_MODELS)}",))
            return None
        kind = raw["type"]
        if isinstance(kind, bool) or not isinstance(kind, (str, int)):
            self.add("BGC201", f"element '{name}': 'type' must be an element type such as C or \"0\", "
                     f"got {_what(kind)}", path + ("type",), subject=name,
                     notes=(f"known types: {', '.join(ELEMENT_MODELS)}",))
            return None
        kind_s = str(kind)
        if kind_s not in ELEMENT_MODELS:
            self.add("BGC201", f"unknown element type '{kind_s}' for element '{name}'", path + ("type",),
                     subject=name, suggestion=_type_guess(kind_s),
                     notes=(f"known types: {', '.join(ELEMENT_MODELS)}",))
            return None
        kdef = REGISTRY[kind_s]
        model = ELEMENT_MODELS[kind_s]
        context = f"element '{name}' ({kind_s})"
        ok = True
        clean = {**raw, "type": kind_s}
        laws = kdef.law_keys()
        given = []
        for key in laws:
            if key not in raw:
                continue
            v = raw[key]
            lpath = path + (key,)
            if v is None:
                self.add("BGC101", f"{context}: '{key}' is empty; give a number or an expression", lpath,
                         key=True, subject=name)
                ok = False
            elif kdef.field and isinstance(v, (dict, list)):
                pass  # a field's law: a mapping port -> expression (or a matrix); pydantic checks it
            elif isinstance(v, bool) or not isinstance(v, (int, float, str)):
                self.add("BGC101", f"{context}: '{key}' must be a number or an expression, got {_what(v)}",
                         lpath, subject=name,
                         suggestion=("write the expression in quotes" if isinstance(v, (dict, list)) else None))
                ok = False
            given.append(key)
            clean.pop(key, None)
        mode = getattr(kdef, "law_mode", "one")
        unknown_keys = any(k not in ("type", "description") and k not in model.model_fields for k in raw)
        if mode != "one":
            problem = _law_problem(kdef, given)
            if problem and not (unknown_keys and not given):
                self.add("BGC211", f"{kind_s} '{name}': {problem}", path, key=True, subject=name)
                ok = False
        elif len(given) > 1:
            second = given[1]
            self.add("BGC211", f"{context}: give one law, not {len(given)}: "
                     f"{' and '.join(repr(g) for g in given)} are all given" if len(given) > 2 else
                     f"{context}: give one law, not two: '{given[0]}' and '{second}' are both given",
                     path + (second,), key=True, subject=name, suggestion=f"remove '{second}' or '{given[0]}'")
            ok = False
        elif not given and kdef.law_required and not unknown_keys:
            # (an unknown key is most likely the misspelt law: that error says enough)
            self.add("BGC211", f"{kind_s} '{name}' has no law: give one of {', '.join(laws)}", path, key=True,
                     subject=name, suggestion=f"e.g. {{type: {kind_s}, {laws[0]}: ...}}")
            ok = False
        # unknown keys and the remaining fields, without the (already checked) laws
        for key in list(clean):
            if key not in ("type", "description", "ports") and key not in model.model_fields:
                owners = [k for k, d in REGISTRY.items() if key in d.law_keys()]
                close = difflib.get_close_matches(key, list(laws) + ["description"], n=1)
                sugg = (f"did you mean '{close[0]}'?" if close else
                        f"'{key}' is a law of {', '.join(owners)}, not of {kind_s}" if owners else
                        f"{kind_s} takes: {', '.join(list(laws) + ['description']) }")
                self.add("BGC101", f"{context}: unknown key '{key}'", path + (key,), key=True, subject=name,
                         suggestion=sugg)
                clean.pop(key)
                ok = False
        try:
            validated = model.model_validate({**clean, **{k: raw[k] for k in given if ok}})
        except ValidationError as exc:
            self.pydantic(exc, path, model, context, skip_value_errors=True, subject=name)
            return None
        return validated if ok else None

    def signal(self, name: str, raw) -> BaseModel | None:
        path = ("signals", name)
        if not isinstance(raw, dict) or raw.get("type") is None:
            self.add("BGC101", f"signal '{name}' must be a mapping with a 'type' such as {{type: gain, input: x, "
                     "gain: k}", path, subject=name, notes=(f"signal types: {', '.join(SIGNAL_MODELS)}",))
            return None
        kind_s = str(raw["type"])
        if kind_s not in SIGNAL_MODELS:
            close = difflib.get_close_matches(kind_s, list(SIGNAL_MODELS), n=1, cutoff=0.5)
            self.add("BGC201", f"unknown signal type '{kind_s}' for signal '{name}'", path + ("type",),
                     subject=name, suggestion=f"did you mean '{close[0]}'?" if close else None,
                     notes=(f"signal types: {', '.join(SIGNAL_MODELS)}",))
            return None
        model = SIGNAL_MODELS[kind_s]
        try:
            return model.model_validate(raw)
        except ValidationError as exc:
            self.pydantic(exc, path, model, f"signal '{name}' ({kind_s})", subject=name)
            return None

    def simple(self, section: str, name: str, raw, model, what: str):
        path = (section, name)
        if raw is None and model is DiscreteSpec:
            raw = {}
        if isinstance(raw, (int, float)) and not isinstance(raw, bool) and model is DiscreteSpec:
            raw = {"initial": raw}
        if not isinstance(raw, dict):
            self.add("BGC101", f"{what} '{name}' must be a mapping, got {_what(raw)}", path, subject=name)
            return None
        try:
            return model.model_validate(raw)
        except ValidationError as exc:
            self.pydantic(exc, path, model, f"{what} '{name}'", subject=name)
            return None

    def bond(self, i: int, raw):
        path = ("bonds", i)
        if isinstance(raw, str):
            return raw
        if isinstance(raw, dict):
            try:
                return BondSpec.model_validate(raw)
            except ValidationError as exc:
                self.pydantic(exc, path, BondSpec, f"bond {i + 1}", subject=f"bond {i + 1}")
                return None
        self.add("BGC101", f"bond {i + 1} must be 'a -> b' or a mapping such as {{from: a, to: b}}, "
                 f"got {_what(raw)}", path, subject=f"bond {i + 1}")
        return None


def _numeric_text(v) -> bool:
    if not isinstance(v, str):
        return False
    try:
        float(v)
    except ValueError:
        return False
    return v.strip().lower() not in {"nan", "inf", "-inf", "+inf", "infinity", "-infinity", "+infinity"}


def _type_guess(kind_s: str) -> str | None:
    low = kind_s.lower()
    guess = {"cap": "C", "capacitor": "C", "spring": "C", "compliance": "C", "mass": "I", "inertia": "I",
             "inductor": "I", "damper": "R", "resistor": "R", "friction": "R", "transformer": "TF", "gear": "TF",
             "gyrator": "GY", "effort_source": "Se", "flow_source": "Sf", "source": "Se or Sf",
             "junction": "0 or 1"}.get(low)
    if guess is None:
        guess = {k.lower(): k for k in ELEMENT_MODELS}.get(low)
    if guess is None:
        close = difflib.get_close_matches(kind_s, list(ELEMENT_MODELS), n=1, cutoff=0.5)
        guess = close[0] if close else None
    return f"did you mean '{guess}'?" if guess else None


def validate_model(doc: SourceDoc) -> tuple[ModelFile | None, list[Diagnostic]]:
    """Plain data → ModelFile, with every schema problem mapped to file:line:col.

    Returns None only when the file is not a model at all (not a mapping, a
    scenario, or an unsupported format version). Otherwise the returned spec
    holds every part that is valid, even when there are errors: the build pass
    then reports the problems of the valid parts too. Names declared but
    invalid are in `spec._broken`, so that later passes stay quiet about them.
    """
    data = doc.data
    if not isinstance(data, dict):
        what = "empty" if data is None else f"{_what(data)}, not a mapping"
        return None, one_line([error("BGC101", f"the file is {what}; a model file is a YAML mapping with keys "
                            "bgc, model, elements and bonds", doc.span(()))])
    c = _Checker(doc)
    if "bgc" not in data:
        c.add("BGC101", "missing required key 'bgc' (the format version; a model file starts with 'bgc: 1')", ())
    else:
        v = data["bgc"]
        if ("bgc",) in doc.flagged:
            return None, []
        if isinstance(v, bool) or not isinstance(v, int) or v != FORMAT_VERSION:
            what = f"{v}" if isinstance(v, int) and not isinstance(v, bool) else _what(v)
            return None, one_line([error("BGC102", f"unsupported format version {what}; this bgc reads version "
                                         f"{FORMAT_VERSION} (write 'bgc: {FORMAT_VERSION}')", doc.span(("bgc",)))])
    if "scenario" in data:
        return None, [error("BGC101", "this is a scenario file, not a model: `bgc check` takes a model file "
                            "(run a scenario with `bgc simulate`)", doc.span(("scenario",), key=True))]
    fields = _fields_of(ModelFile)
    for key in data:
        if key not in fields:
            close = difflib.get_close_matches(key, fields, n=1)
            c.add("BGC101", f"unknown key '{key}'", (key,), key=True,
                  suggestion=f"did you mean '{close[0]}'?" if close else f"a model file has keys {', '.join(fields)}")
    model = c.text(data, "model", required=True)
    description = c.text(data, "description", required=False)
    params = c.section(data, "parameters", dict)
    inputs = c.section(data, "inputs", dict)
    elements = c.section(data, "elements", dict)
    bonds = c.section(data, "bonds", list)
    parameters = c.parameters(params) if params is not None else {}
    input_specs = c.inputs(inputs) if inputs is not None else {}
    validated = {}
    for name, raw in (elements or {}).items():
        el = c.element(name, raw)
        if el is None:
            c.broken.add(name)
        else:
            validated[name] = el
    # one entry per list item (None where an item is invalid), so indices match the file
    bond_specs = [c.bond(i, raw) for i, raw in enumerate(bonds or [])]
    extra = {}
    for section, spec_model, what in (("signals", None, "signal"), ("discrete", DiscreteSpec, "discrete variable"),
                                      ("controllers", ControllerSpec, "controller"), ("events", EventSpec, "event")):
        raw_section = c.section(data, section, dict) or {}
        out = {}
        for name, raw in raw_section.items():
            v = c.signal(name, raw) if spec_model is None else c.simple(section, name, raw, spec_model, what)
            if v is None:
                c.broken.add(name)
            else:
                out[name] = v
        extra[section] = out
    raw_ports = c.section(data, "ports", dict) or {}
    ports = {}
    for name, raw in raw_ports.items():
        if isinstance(raw, str):
            ports[name] = raw
        else:
            v = c.simple("ports", name, raw, PortSpec, "port")
            if v is not None:
                ports[name] = v
    extra["ports"] = ports
    if elements is None or bonds is None:
        # without a usable elements or bonds section, checking the rest only adds noise
        return None, one_line(c.diags)
    spec = ModelFile.model_construct(bgc=FORMAT_VERSION, model=model or "", description=description,
                                     parameters=parameters, inputs=input_specs, elements=validated,
                                     bonds=bond_specs, **extra)
    spec._broken = frozenset(c.broken) | frozenset(getattr(doc.hierarchy, "broken", ()))
    return spec, one_line(c.diags)


def model_json_schema() -> dict:
    schema = ModelFile.model_json_schema()
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["$id"] = f"https://bgc.invalid/schemas/{MODEL_SCHEMA_FILE}"
    schema["title"] = "bgc model file"
    return schema


def schema_text(schema: dict) -> str:
    return json.dumps(schema, indent=2, sort_keys=True, ensure_ascii=False) + "\n"
