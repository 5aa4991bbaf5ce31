"""Diagnostics and the exception hierarchy.

A `Diagnostic` is a value: code, severity, message, and where it points (`Span`).
Passes return diagnostics instead of raising, so that every problem in a file is
reported at once; `ModelError` carries a batch of them to the CLI.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum


class Severity(str, Enum):
    ERROR = "error"
    WARNING = "warning"
    NOTE = "note"


@dataclass(frozen=True)
class Span:
    """A place in a source file; line and column are 1-based."""

    file: str
    line: int = 0
    column: int = 0
    length: int = 1

    def __str__(self) -> str:
        if self.line:
            return f"{self.file}:{self.line}:{self.column}"
        return self.file


@dataclass(frozen=True)
class Diagnostic:
    code: str
    severity: Severity
    message: str
    span: Span | None = None
    notes: tuple[str, ...] = ()
    suggestion: str | None = None
    subject: str | None = None  # the element or bond the message is about

    @property
    def is_error(self) -> bool:
        return self.severity is Severity.ERROR

    def headline(self) -> str:
        where = f"{self.span}: " if self.span else ""
        return f"{where}{self.severity.value}[{self.code}]: {self.message}"

    def to_json(self) -> dict:
        d = {
            "code": self.code,
            "severity": self.severity.value,
            "message": self.message,
            "file": self.span.file if self.span else None,
            "line": self.span.line if self.span else None,
            "column": self.span.column if self.span else None,
            "subject": self.subject,
            "notes": list(self.notes),
        }
        if self.suggestion:
            d["suggestion"] = self.suggestion
        return d


def error(code: str, message: str, span: Span | None = None, **kw) -> Diagnostic:
    return Diagnostic(code, Severity.ERROR, message, span, **kw)


def warning(code: str, message: str, span: Span | None = None, **kw) -> Diagnostic:
    return Diagnostic(code, Severity.WARNING, message, span, **kw)


def has_errors(diags) -> bool:
    return any(d.is_error for d in diags)


class BgcError(Exception):
    """Base of every error bgc raises on purpose."""

    exit_code = 1


@dataclass
class ModelError(BgcError):
    """The user's model or scenario is wrong; carries every diagnostic found."""

    diagnostics: list[Diagnostic] = field(default_factory=list)
    doc: object = None  # the SourceDoc the diagnostics point into, for code frames

    def __str__(self) -> str:
        return "\n".join(d.headline() for d in self.diagnostics if d.is_error)


class UsageError(BgcError, ValueError):
    """Wrong command-line use or API call."""

    exit_code = 2


class SimulationError(BgcError, RuntimeError):
    """The solver failed; the partial result is attached when there is one."""

    def __init__(self, message: str, result=None):
        super().__init__(message)
        self.result = result


class InternalError(BgcError, RuntimeError):
    """A bug in bgc, not in the user's input."""

    exit_code = 3


# The table of error codes. Kept here so that documentation and tests can list them.
CODES: dict[str, str] = {
    "BGC001": "file cannot be read",
    "BGC002": "malformed YAML",
    "BGC003": "duplicate key in a YAML mapping",
    "BGC101": "schema violation (missing, unknown or wrong-typed field)",
    "BGC102": "unsupported format version",
    "BGC103": "LaTeX symbol outside the safe subset",
    "BGC201": "unknown element type",
    "BGC202": "duplicate name",
    "BGC203": "bond refers to a missing element",
    "BGC204": "unknown port",
    "BGC205": "port used by more than one bond",
    "BGC206": "port left open",
    "BGC207": "wrong number of bonds on an element",
    "BGC208": "junction with fewer than two bonds",
    "BGC209": "bond connects an element to itself",
    "BGC210": "malformed bond",
    "BGC211": "element law missing or given twice",
    "BGC212": "multibond dimension mismatch",
    "BGC213": "malformed vector (multibond) element or bond",
    "BGC301": "expression syntax error",
    "BGC302": "forbidden construct in an expression",
    "BGC303": "unknown symbol in an expression",
    "BGC304": "unknown function in an expression",
    "BGC305": "wrong number of arguments",
    "BGC306": "variable not allowed in this law",
    "BGC401": "causal conflict",
    "BGC402": "storage element in derivative causality",
    "BGC403": "algebraic loop",
    "BGC404": "law cannot be inverted for the assigned causality",
    "BGC405": "structural controllability",
    "BGC406": "structural observability",
    "BGC407": "modulated storage: its stored energy changes with its modulus (own energy-audit term)",
    "BGC501": "model not supported by the equation pass yet",
    "BGC701": "submodel not found",
    "BGC702": "submodel contains itself (or instances nested too deeply)",
    "BGC704": "submodel checked on its own (causality is assigned where it is used)",
    "BGC801": "unknown or malformed unit",
    "BGC802": "sum, min/max, branches or comparison of different units",
    "BGC803": "function argument or exponent not dimensionless",
    "BGC804": "variable's unit differs from the unit its law, junction or two-port gives",
    "BGC805": "effort times flow of a bond is not a power",
    "BGC601": "scenario error",
    "BGC602": "solver failure",
}
