"""Pydantic models of scenario files: what to run a model with.

    bgc: 1
    scenario: bump
    model: quarter_car.yaml          # relative to this file
    parameters: {ks: 20000}
    inputs:
      v_road: {type: pulse, amplitude: 0.5, start: 0.5, width: 0.02}
    initial: {body.p: 0, spring.q: "-ms*g/ks", wheel.p: steady}
    time: {end: 3, dt: 0.001}
    solver: {method: Radau, rtol: 1e-8, atol: 1e-10}
    record: [states, flows, energies]
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Annotated, Literal, Union

from pydantic import Field, ValidationError, field_validator, model_validator

from .errors import Diagnostic, error
from .schema import Strict, _map_errors, schema_text  # noqa: F401
from .source import SourceDoc, load_source

SCENARIO_SCHEMA_FILE = "bgc-scenario.schema.json"


class Constant(Strict):
    type: Literal["constant"]
    value: float


class Step(Strict):
    type: Literal["step"]
    at: float = Field(0.0, description="time of the step [s]")
    before: float = 0.0
    after: float = 1.0


class Ramp(Strict):
    type: Literal["ramp"]
    start: float = Field(0.0, description="time the ramp starts [s]")
    slope: float = Field(1.0, description="rate of change after start [unit/s]")
    initial: float = 0.0
    stop: float | None = Field(None, description="time the ramp stops and holds [s]")


class Sine(Strict):
    type: Literal["sine"]
    amplitude: float = 1.0
    frequency: float = Field(description="frequency [Hz]")
    phase: float = Field(0.0, description="phase [rad]")
    offset: float = 0.0
    start: float = Field(0.0, description="the sine is offset only before this time [s]")


class Pulse(Strict):
    type: Literal["pulse"]
    amplitude: float = 1.0
    start: float = 0.0
    width: float = Field(description="pulse width [s]")
    period: float | None = Field(None, description="repeat with this period [s]; once when absent")
    base: float = 0.0


class Table(Strict):
    type: Literal["table"]
    time: list[float] | None = None
    value: list[float] | None = None
    csv: str | None = Field(None, description="CSV file (relative to the scenario) with a header row")
    time_column: str = "time"
    value_column: str = "value"
    extrapolate: Literal["hold"] = Field("hold", description="outside the table the end values are held")

    @model_validator(mode="after")
    def _source(self):
        inline = self.time is not None or self.value is not None
        if inline == (self.csv is not None):
            raise ValueError("a table needs either 'time' and 'value' lists or a 'csv' file")
        if inline:
            if self.time is None or self.value is None or len(self.time) != len(self.value) or len(self.time) < 1:
                raise ValueError("'time' and 'value' must be lists of equal, non-zero length")
            if any(b <= a for a, b in zip(self.time, self.time[1:])):
                raise ValueError("table times must increase strictly")
        return self


class Expression(Strict):
    type: Literal["expression"]
    expr: str = Field(description="expression of t, parameters and other inputs (safe parser)")


InputSignal = Annotated[Union[Constant, Step, Ramp, Sine, Pulse, Table, Expression], Field(discriminator="type")]


# Limits of a run, so that absurd settings are refused with a reason instead of running out of
# memory or for ever. 10 million output points hold 80 MB per recorded signal.
MAX_OUTPUT_POINTS = 10_000_000
MAX_OUTPUT_VALUES = 250_000_000  # points x recorded signals (2 GB of float64)
MAX_SOLVER_STEPS = 100_000_000   # steps that max_step (or an input's frequency) forces at least
STEPS_PER_CYCLE = 10             # fewest solver steps that follow one period of a periodic input


def grid_points(span: float, dt: float | None, points: int | None, default: int) -> float:
    """How many output points a grid over `span` seconds has (a float: it may be huge)."""
    if dt is not None:
        return math.floor(span / dt + 1e-9) + 2.0  # the end time is appended when dt does not divide the span
    return float(points or default)


def grid_problem(span: float, dt: float | None, points: int | None, default: int) -> str | None:
    n = grid_points(span, dt, points, default)
    if n <= MAX_OUTPUT_POINTS:
        return None
    how = f"time.dt = {dt:g} s over {span:g} s" if dt is not None else f"time.points = {points}"
    return (f"{how} asks for {n:.3g} output points, more than the limit of {MAX_OUTPUT_POINTS:,}; "
            "use a larger dt or fewer points (the solver still takes the steps it needs between them)")


class TimeSpec(Strict):
    start: float = Field(0.0, description="start time [s], finite")
    end: float = Field(gt=0, description="end time [s], finite")
    dt: float | None = Field(None, gt=0, description=f"output sampling interval [s]; at most "
                             f"{MAX_OUTPUT_POINTS:,} points in all")
    points: int | None = Field(None, ge=2, json_schema_extra={"maximum": MAX_OUTPUT_POINTS},
                               description="number of output points (instead of dt)")

    @model_validator(mode="after")
    def _grid(self):
        for name in ("start", "end", "dt"):
            v = getattr(self, name)
            if v is not None and not math.isfinite(v):
                raise ValueError(f"time.{name} must be a finite number, got {v}")
        if self.end <= self.start:
            raise ValueError("time.end must be after time.start")
        if not math.isfinite(self.end - self.start):
            raise ValueError("time.end - time.start must be a finite number of seconds")
        if self.dt is not None and self.points is not None:
            raise ValueError("give time.dt or time.points, not both")
        problem = grid_problem(self.end - self.start, self.dt, self.points, 2)
        if problem:
            raise ValueError(problem)
        return self


class SolverSpec(Strict):
    method: Literal["RK45", "DOP853", "Radau", "BDF", "LSODA"] = Field(
        "Radau", description="scipy integrator; Radau/BDF/LSODA use the generated Jacobian")
    rtol: float = Field(1e-6, gt=0)
    atol: float = Field(1e-9, gt=0)
    max_step: float | None = Field(None, gt=0)
    first_step: float | None = Field(None, gt=0)


Record = Literal["states", "efforts", "flows", "bonds", "powers", "energies", "inputs", "sensors", "discrete",
                 "signals", "all"]


class ScenarioFile(Strict):
    """A bgc scenario file (format version 1)."""

    bgc: Literal[1]
    scenario: str = Field(description="scenario name; results go to outputs/<scenario>.h5 by default")
    model: str = Field(description="model file, relative to this scenario")
    description: str | None = None
    parameters: dict[str, float] = Field(default_factory=dict, description="parameter overrides")
    inputs: dict[str, Union[float, str, InputSignal]] = Field(
        default_factory=dict, description="a number (constant), an expression string, or a signal mapping")
    initial: Union[Literal["steady"], dict[str, Union[float, str]]] = Field(
        default_factory=dict,
        description="initial state by name: a number, an expression of parameters and of other initial values "
                    "(safe parser), or 'steady' (solve for a vanishing rate); 'steady' for the whole mapping "
                    "solves every state; the entry 'steady: all' in a mapping solves every state from the "
                    "mapping's other values as the starting guess. States not listed keep the model's value "
                    "(default 0)")
    time: TimeSpec
    solver: SolverSpec = Field(default_factory=SolverSpec)
    record: list[Union[Record, str]] = Field(
        default_factory=lambda: ["states", "efforts", "flows", "powers", "energies", "inputs", "sensors",
                                 "discrete", "signals"],
        description="groups (states, efforts, flows, bonds, powers, energies, inputs, sensors, discrete, "
                    "signals, all) "
                    "or variable names such as body.f, b3.e")
    output: str | None = Field(None, description="results file (relative to the working directory)")

    @field_validator("initial", mode="before")
    @classmethod
    def _initial_shape(cls, v):
        if v is None:
            return {}
        if not isinstance(v, dict) and v != "steady":
            shown = f"'{v}'" if isinstance(v, str) else type(v).__name__
            raise ValueError(f"'initial' must be a mapping of state: value (a number, an expression or "
                             f"'steady'), or the word 'steady' for every state; got {shown}")
        return v


def scenario_json_schema() -> dict:
    schema = ScenarioFile.model_json_schema()
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["$id"] = f"https://bgc.invalid/schemas/{SCENARIO_SCHEMA_FILE}"
    schema["title"] = "bgc scenario file"
    return schema


def load_scenario(path: str | Path) -> tuple[ScenarioFile | None, SourceDoc | None, list[Diagnostic]]:
    doc, diags = load_source(path)
    if doc is None:
        return None, None, diags
    if diags:
        return None, doc, diags
    if not isinstance(doc.data, dict):
        return None, doc, [error("BGC601", "a scenario file must be a YAML mapping", doc.span(()))]
    if "scenario" not in doc.data:
        return None, doc, [error("BGC601", "not a scenario file (no 'scenario' key); "
                                 "`bgc simulate` takes a scenario, `bgc check` a model", doc.span(()))]
    try:
        return ScenarioFile.model_validate(doc.data), doc, []
    except ValidationError as exc:
        return None, doc, _map_errors(doc, exc, (), ScenarioFile)
