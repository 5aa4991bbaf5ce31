"""bgc's unit registry: one pint UnitRegistry, the unit vocabulary models may use,
a guarded parser for unit text and a writer of UDUNITS-valid unit strings.

Conventions:
* angles (rad, degree, revolution) are dimensionless for every check (N m × rad/s is a
  power, `1` and `rad` are interchangeable), but a unit keeps its angle for display;
* `1` is dimensionless;
* only SI units (with the usual prefixes) and a few engineering units are accepted: the
  full pint registry also knows `furlong`, and reads `Nm` as a "number meter", which a
  model almost certainly did not mean.

pint parses unit text with its own tokenizer and never evaluates Python; the text is
still screened first (characters, length, size of exponents) so that nothing but a
small unit expression reaches it.
"""
from __future__ import annotations

import difflib
import re
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache

MAX_UNIT_TEXT = 100        # characters: a unit is short
MAX_EXPONENT = 12          # |n| of any written exponent (m^3, s^-2, Pa^0.5 are far inside)

# pint names of the units bgc accepts; the first group takes SI prefixes (kN, mm, MPa, kWh…)
PREFIXABLE = ("meter", "gram", "second", "ampere", "kelvin", "mole", "candela", "newton", "pascal",
              "joule", "watt", "coulomb", "volt", "farad", "ohm", "siemens", "weber", "tesla", "henry",
              "hertz", "liter", "bar", "watt_hour", "radian")
PLAIN = ("minute", "hour", "day", "degree", "turn", "revolutions_per_minute", "percent",
         "metric_ton", "dimensionless")
ANGLES = ("radian", "degree", "turn")    # pint's revolution is an alias of turn
_PREFIXES = ("", "k", "M", "G", "m", "u", "n", "c")

# symbols written for pint names where pint's own symbol is not UDUNITS text
_SYMBOLS = {"ohm": "ohm", "degree": "degree", "liter": "L", "percent": "percent", "turn": "revolution",
            "revolutions_per_minute": "rpm", "metric_ton": "t"}

_SAFE = re.compile(r"[A-Za-z0-9_ .*/^()%+\-]*")
_NUMBER = re.compile(r"(?<![A-Za-z_])[0-9]+(?:\.[0-9]+)?")
_JUXTAPOSED = re.compile(r"(?<=[A-Za-z])(-?[0-9]+)(?![0-9.])")   # UDUNITS "m2", "s-1"
# a power of a power of numbers (10**10**10) is a huge integer pint would compute: every
# exponent is small, their tower is not; a number as the base of a power is refused likewise
_POWER_TOWER = re.compile(r"(\*\*|\^)[\s(+\-]*[0-9./]+[\s)]*(\*\*|\^)")
_NUMBER_BASE = re.compile(r"(?<![A-Za-z_0-9.])[0-9.]+[\s)]*(\*\*|\^)")


class UnitTextError(ValueError):
    """Unit text bgc does not accept; `suggestion` is a did-you-mean when there is one."""

    def __init__(self, message: str, suggestion: str | None = None):
        super().__init__(message)
        self.suggestion = suggestion


@lru_cache(maxsize=1)
def registry():
    """The one UnitRegistry of bgc (created on first use: importing pint costs ~0.4 s)."""
    import pint
    ureg = None
    try:
        # pint's own cache of the parsed definitions (beside the generated modules) builds the
        # registry in ~0.02 s instead of ~0.17 s, paid by every command that checks units
        from .codegen.cache import cache_dir
        folder = cache_dir() / "pint"
        folder.mkdir(parents=True, exist_ok=True)
        ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=False, cache_folder=folder)
    except Exception:   # an unwritable or damaged cache: parse the definitions as before
        ureg = None
    if ureg is None:
        ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=False)
    ureg.define("@alias revolution = rev")  # pint knows revolution, not its short name
    return ureg


@lru_cache(maxsize=1)
def vocabulary() -> tuple[str, ...]:
    """Unit symbols and names a model may write (for did-you-mean and the docs)."""
    out = []
    for name in PREFIXABLE:
        sym = _symbol(name).replace(" h", "h")
        out += [p + sym for p in _PREFIXES] + [name]
    for name in PLAIN:
        if name != "dimensionless":
            out += [_symbol(name), name]
    out += ["rad", "deg", "rev", "1"]
    return tuple(dict.fromkeys(out))


def _symbol(name: str) -> str:
    if name in _SYMBOLS:
        return _SYMBOLS[name]
    sym = registry().get_symbol(name).replace("µ", "u").replace("Ω", "ohm")
    return sym[:-1] + " h" if sym.endswith("Wh") else sym   # UDUNITS: W h, kW h


def _accepted(name: str) -> bool:
    for prefix, base, _suffix in registry().parse_unit_name(name):
        if base in PREFIXABLE or base in PLAIN and not prefix:
            return True
    return False


def _suggest(word: str) -> str | None:
    vocab = vocabulary()
    for i in range(1, len(word)):   # "Nm" -> "N*m": two units run together
        a, b = word[:i], word[i:]
        if a in vocab and b in vocab and a != "1" and b != "1":
            return f"{a}*{b}"
    close = difflib.get_close_matches(word, vocab, n=1, cutoff=0.6)
    return close[0] if close else None


def parse_unit(text: str):
    """Unit text → pint Unit, or UnitTextError saying what is wrong."""
    if not isinstance(text, str):
        raise UnitTextError("a unit must be text such as N*m or m/s")
    s = text.strip()
    if not s:
        raise UnitTextError("empty unit: write 1 for a dimensionless quantity", "1")
    if len(s) > MAX_UNIT_TEXT:
        raise UnitTextError(f"unit text longer than {MAX_UNIT_TEXT} characters")
    if not _SAFE.fullmatch(s):
        bad = next(c for c in s if not _SAFE.fullmatch(c))
        raise UnitTextError(f"character {bad!r} cannot appear in a unit (write units such as N*m, m/s^2, "
                            "kg*m^2, J/(mol*K))")
    s = s.replace("%", "percent")
    s = _JUXTAPOSED.sub(r"**\1", s)
    if _POWER_TOWER.search(s) or _NUMBER_BASE.search(s):
        raise UnitTextError("a power of a power, or a power of a number, cannot appear in a unit "
                            "(write m^2, s^-1, kg*m^2)")
    for m in _NUMBER.finditer(s):
        try:
            big = abs(Fraction(m.group())) > MAX_EXPONENT
        except ValueError:
            big = True
        if big:
            raise UnitTextError(f"number {m.group()} in a unit: exponents are limited to ±{MAX_EXPONENT}")
    for word in re.findall(r"[A-Za-z_]+", s):
        if not _accepted_word(word):
            sug = _suggest(word)
            raise UnitTextError(f"unknown unit '{word}'" + (f" (did you mean '{sug}'?)" if sug else "")
                                + "; bgc accepts SI units with prefixes, rad, degree, rev, rpm, min, h, "
                                "bar, L, Wh, percent and 1", sug)
    try:
        u = registry().parse_units(s)
    except Exception as exc:  # pint's tokenizer/parser on malformed text: a located error, not a traceback
        raise UnitTextError(f"malformed unit: {type(exc).__name__}") from None
    for name, power in u._units.items():
        if abs(power) > 2 * MAX_EXPONENT:
            raise UnitTextError(f"exponent {power} of {name} is too large")
    return u


def _accepted_word(word: str) -> bool:
    try:
        return _accepted(word)
    except Exception:  # pint: not a unit name at all
        return False


# ---------------------------------------------------------------------------------------------
# dimensions and display

@lru_cache(maxsize=1)
def dimensionless():
    return registry().dimensionless


@lru_cache(maxsize=None)
def unit(name: str):
    """A unit of the registry by pint name (watt, second, radian), looked up once."""
    return registry().Unit(name)


def angle_power(u) -> float:
    return sum(p for n, p in u._units.items() if n in ANGLES)


# Units are values (hashable): the helpers below are memoised, as a model uses few units
# many times over.
@lru_cache(maxsize=4096)
def without_angles(u):
    ureg = registry()
    out = ureg.dimensionless
    for n, p in u._units.items():
        if n not in ANGLES:
            out = out * ureg.Unit(n) ** p
    return out


def _key(u):
    return (u.dimensionality, angle_power(u))


# How a derived unit is written: the first unit of this list with the same dimensions and
# angle power, else the first with the same dimensions and no angle, else the model's own
# declared unit of those dimensions, else SI base units.
PREFERRED = ("1", "rad", "N", "N*m", "m/s", "rad/s", "m", "N*s", "N*m*s", "kg", "kg*m^2", "N/m",
             "N*s/m", "N*m/rad", "N*m*s/rad", "m/s^2", "rad/s^2", "Pa", "m^3/s", "m^3", "Pa*s", "V", "A",
             "C", "V*s", "W", "K", "J/K", "W/K", "mol", "mol/s", "J/mol", "s", "kg/s", "ohm", "H", "F",
             "1/s", "kg/m^3", "m^2", "J/kg", "J/(kg*K)", "J/(mol*K)")


@lru_cache(maxsize=1)
def _preferred_table() -> dict:
    table: dict = {}
    for text in PREFERRED:
        u = parse_unit(text)
        table.setdefault(_key(u), u)
    return table


@lru_cache(maxsize=8192)
def factor(a, b) -> float:
    """How many b one a is (a and b of the same dimensions)."""
    return float(registry().Quantity(1, a).to(b).magnitude)


@lru_cache(maxsize=8192)
def same_unit(a, b) -> bool:
    """Same dimensions and the same size: bgc computes with numbers as given and converts
    nothing, so 1 mm + 1 m is an error even though both are lengths."""
    return a.dimensionality == b.dimensionality and abs(factor(a, b) - 1.0) < 1e-9


def display_unit(u, declared=()):
    """The unit to write for a derived unit `u`: equal to it (same dimensions and size), readable."""
    return _display(u, tuple(declared))


@lru_cache(maxsize=4096)
def _display(u, declared):
    table = _preferred_table()
    key = _key(u)
    flat = (u.dimensionality, 0)
    candidates = [table.get(key)] + [d for d in declared if _key(d) == key] + [table.get(flat) if key[1] else None]
    for c in candidates:
        if c is not None and same_unit(c, u):
            return c
    base = registry().Quantity(1, u).to_base_units()
    if abs(base.magnitude - 1.0) < 1e-9 and len(base.units._units) < len(u._units):
        return base.units     # m^2/s rather than W m/N
    return u


@lru_cache(maxsize=4096)
def format_unit(u) -> str:
    """UDUNITS text of a pint Unit: `N m`, `m/s`, `kg m^2`, `J/kg/K`, `1` (dimensionless).
    UDUNITS has no fractional powers, and reads `Pa^0.5` as 5 (Pa^0 times .5): a fractional
    exponent (an orifice coefficient kg/(s Pa^½)) is written `Pa^(1/2)`, which UDUNITS
    refuses instead of misreading, and pint reads back."""
    num, den = [], []
    for name, p in u._units.items():
        sym = _symbol(name)
        (num if p > 0 else den).append((sym, abs(p)))

    def power(sym, p):
        if p == 1:
            return sym
        p = float(p)
        return f"{sym}^{int(p)}" if p.is_integer() else f"{sym}^({Fraction(p).limit_denominator(12)})"

    top = " ".join(power(s, p) for s, p in num) or "1"
    if not den:
        return top
    return top + "".join("/" + power(s, p) for s, p in den)


def normalize_text(text: str | None) -> str:
    """A declared unit as bgc writes it (UDUNITS), or '' when there is none or it is bad."""
    if not text:
        return ""
    try:
        return format_unit(parse_unit(text))
    except UnitTextError:
        return ""


@dataclass(frozen=True)
class _Any:
    """The unit of a bare number: it takes whatever unit a sum or comparison needs."""

    def __repr__(self):
        return "ANY"


ANY = _Any()
