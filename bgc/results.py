"""Simulation results: the in-memory form and the HDF5 (netCDF-4 compatible) file.

This is the only module of bgc that imports h5py. The file layout is described
in docs/results.md; in short:

* ``/time``: 1-D float64 dataset, a dimension scale named ``time`` (the coordinate);
* one 1-D float64 dataset per signal at the root, attached to ``/time``, with the
  attributes ``units``, ``description``, ``long_name``, ``bgc_name`` and ``bgc_kind``;
* ``/parameters``: one scalar float64 dataset per parameter, with ``units``;
* ``/inputs``: one string attribute per input, holding JSON text;
* root attributes: the provenance, ``energy_*`` (energy balance) and a few
  ``bgc_*`` bookkeeping attributes.

Dotted names (``body.p``) are valid netCDF-4 names and are stored as they are;
only names that netCDF would reject are encoded (see `_encode_name`).
"""
from __future__ import annotations

import difflib
import json
import math
import os
import re
import uuid
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import quote, unquote

import h5py
import numpy as np

__all__ = ["Signal", "SimulationResult", "write_results", "read_results", "check_output_path",
           "remove_stale_temporaries"]

_FORMAT_NAME = "bgc-results"
_FORMAT_VERSION = 1

# Root attributes that belong to the layout itself, not to the provenance.
_RESERVED_ROOT = frozenset({"title", "Conventions", "bgc_format", "bgc_format_version", "bgc_provenance_types"})
# The netCDF `Conventions` attribute names the conventions a file follows. Not CF: CF 1.10
# (section 2.3) asks for names of letters, digits and underscores (ours are dotted), and
# for units that UDUNITS parses on every variable (ours may be ""). The layout is bgc's own,
# documented in docs/results.md, and versioned with the format.
CONVENTIONS = f"{_FORMAT_NAME}-{_FORMAT_VERSION}"
# An input's description is an attribute of /inputs beside the input itself: "description:"
# cannot begin an input name (not an identifier) nor an encoded one (":" is percent-encoded).
_INPUT_DESCRIPTION = "description:"
_ENERGY_PREFIX = "energy_"
_ENCODED_PREFIX = "bgc_"
# Root names taken by the layout: a signal called like this is stored encoded.
_TAKEN_NAMES = frozenset({"time", "frequency", "parameters", "inputs"})

# Datasets with at least this many samples are stored chunked and compressed.
_COMPRESS_FROM = 4096
_CHUNK = 65536


# --------------------------------------------------------------------------- in memory


def _value_equal(a, b) -> bool:
    """Equality of plain values that treats NaN as equal to NaN."""
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    if isinstance(a, bool) or isinstance(b, bool):  # True == 1, but a flag is not a count
        return type(a) is type(b) and a == b
    return bool(a == b)


def _dict_equal(a, b) -> bool:
    if a is None or b is None:
        return a is None and b is None
    if a.keys() != b.keys():
        return False
    return all(_value_equal(a[k], b[k]) for k in a)


@dataclass(eq=False)
class Signal:
    """One time series: ``values[i]`` is the value at ``SimulationResult.time[i]``.

    Equality compares the values with NaN equal to NaN (a failed run may hold NaN).
    """

    name: str
    values: np.ndarray
    unit: str = ""
    description: str = ""
    kind: str = ""  # state | effort | flow | power | energy | input | sensor | audit

    def __post_init__(self) -> None:
        self.values = np.asarray(self.values, dtype=np.float64)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Signal):
            return NotImplemented
        return (self.name == other.name and self.unit == other.unit
                and self.description == other.description and self.kind == other.kind
                and self.values.shape == other.values.shape
                and bool(np.array_equal(self.values, other.values, equal_nan=True)))

    __hash__ = None  # type: ignore[assignment]


@dataclass(eq=False)
class SimulationResult:
    """Everything a simulation run produces, ready to be written with `write_results`.

    Equality compares arrays element-wise and float values with NaN equal to NaN,
    so that ``read_results(write_results(r, p)) == r``.
    """

    time: np.ndarray
    signals: list[Signal]
    parameters: dict[str, tuple[float, str]]
    inputs: dict[str, str]
    provenance: dict[str, object]
    energy_balance: dict[str, float] | None = None
    coordinate: str = "time"       # the dimension: "time" for simulations, "frequency" for responses
    coordinate_unit: str = "s"
    # events that fired, in order: {"time": [...], "name": [...], "energy_jump": [...]} (see
    # docs/results.md); None for a model without events
    events: dict[str, list] | None = None
    # the model's descriptions of its parameters and inputs (name -> text), where it gives them
    descriptions: dict[str, str] | None = None

    def __post_init__(self) -> None:
        self.time = np.asarray(self.time, dtype=np.float64)

    def signal(self, name: str) -> Signal:
        """The signal called `name`; KeyError (listing close matches) if there is none."""
        for s in self.signals:
            if s.name == name:
                return s
        raise KeyError(_unknown_signal_message(name, self.names()))

    def names(self) -> list[str]:
        """Signal names, in file order (``time`` is the coordinate, not a signal)."""
        return [s.name for s in self.signals]

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, SimulationResult):
            return NotImplemented
        return (self.time.shape == other.time.shape
                and bool(np.array_equal(self.time, other.time, equal_nan=True))
                and self.signals == other.signals
                and _dict_equal({k: (float(v), u) for k, (v, u) in self.parameters.items()},
                                {k: (float(v), u) for k, (v, u) in other.parameters.items()})
                and self.inputs == other.inputs
                and _dict_equal(self.provenance, other.provenance)
                and _dict_equal(self.energy_balance, other.energy_balance)
                and _events_equal(self.events, other.events))

    __hash__ = None  # type: ignore[assignment]


def _events_equal(a, b) -> bool:
    if a is None or b is None:
        return a is None and b is None
    return (list(a.get("name", [])) == list(b.get("name", []))
            and all(np.array_equal(np.asarray(a.get(k, []), float), np.asarray(b.get(k, []), float), equal_nan=True)
                    for k in ("time", "energy_jump")))


def _close_matches(name: str, names: list[str], n: int = 5) -> list[str]:
    """Names in `names` that look like `name` (case-insensitive matches first)."""
    folded = [m for m in names if m.lower() == name.lower()]
    fuzzy = difflib.get_close_matches(name, names, n=n, cutoff=0.6)
    tail = [m for m in names if name and (m.startswith(name + ".") or m.endswith("." + name))]
    out: list[str] = []
    for m in folded + fuzzy + tail:
        if m not in out and m != name:
            out.append(m)
    return out[:n]


def _unknown_signal_message(name: str, names: list[str]) -> str:
    matches = _close_matches(name, names)
    if matches:
        return f"no signal {name!r}; close matches: {', '.join(matches)}"
    if not names:
        return f"no signal {name!r}; the result has no signals"
    shown = ", ".join(names[:12]) + (", ..." if len(names) > 12 else "")
    return f"no signal {name!r}; available: {shown}"


# --------------------------------------------------------------------------- names


def _netcdf_name_ok(name: str) -> bool:
    """netCDF-4 object name rules (NC_check_name), minus the names bgc keeps for itself."""
    if not name or name.startswith(_ENCODED_PREFIX) or name in _TAKEN_NAMES:
        return False
    first = name[0]
    if not (first.isascii() and (first.isalnum() or first == "_")):
        return False
    if name != name.rstrip():
        return False
    return all(c.isascii() and c.isprintable() and c != "/" for c in name)


def _encode_name(name: str) -> str:
    """The HDF5 name of a signal, parameter or input called `name`.

    Names that are valid netCDF names (letters, digits, ``_ . - + @`` and the like,
    starting with a letter, digit or underscore; ``body.p`` is fine) are stored
    unchanged. Anything else, any name starting with ``bgc_`` and the names the
    layout itself uses (``time``, ``parameters``, ``inputs``) are stored as
    ``bgc_`` + the percent-encoded UTF-8 of the name, which `_decode_name` inverts.
    """
    if _netcdf_name_ok(name):
        return name
    return _ENCODED_PREFIX + quote(name, safe="")


def _decode_name(h5name: str) -> str:
    if h5name.startswith(_ENCODED_PREFIX):
        return unquote(h5name[len(_ENCODED_PREFIX):])
    return h5name


# --------------------------------------------------------------------------- attributes


def _set_str(attrs, key: str, value: str) -> None:
    """A variable-length UTF-8 string attribute (read back as str by h5py, h5netcdf, xarray)."""
    attrs.create(key, value, dtype=h5py.string_dtype("utf-8"))


def _set_ascii(attrs, key: str, value: str) -> None:
    """A fixed-length ASCII string attribute (the form netCDF-C writes `_NCProperties` in)."""
    data = value.encode("ascii")
    attrs.create(key, np.bytes_(data), dtype=h5py.string_dtype("ascii", len(data)))


def _provenance_attr(key: str, value: object) -> tuple[str, object]:
    """(type tag, storable value) of one provenance entry; the tag is "" when the
    HDF5 type alone gives the Python type back."""
    if value is None:
        return "none", ""
    if isinstance(value, (bool, np.bool_)):
        return "bool", np.int8(1 if value else 0)
    if isinstance(value, (int, np.integer)):
        return "", np.int64(value)
    if isinstance(value, (float, np.floating)):
        return "", np.float64(value)
    if isinstance(value, str):
        return "", value
    if isinstance(value, os.PathLike):
        return "", os.fspath(value)
    if hasattr(value, "isoformat"):  # datetime, date
        return "", value.isoformat()
    try:
        return "json", json.dumps(value, sort_keys=True)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"provenance {key!r}: cannot store a {type(value).__name__}") from exc


def _plain(value):
    """An attribute value as read by h5py, turned into a plain Python value."""
    if isinstance(value, bytes):
        return value.decode("utf-8", "surrogateescape")
    if isinstance(value, np.ndarray):
        if value.size == 1:
            return _plain(value.reshape(()).item())
        return [_plain(v) for v in value.tolist()]
    if isinstance(value, np.generic):
        return _plain(value.item())
    return value


# --------------------------------------------------------------------------- writing


def _check(result: SimulationResult) -> None:
    """Reject what cannot be written, before any file is touched."""
    time = np.asarray(result.time)
    if time.ndim != 1:
        raise ValueError(f"time must be 1-D, got shape {time.shape}")
    seen: dict[str, str] = {}
    for s in result.signals:
        if not isinstance(s.name, str) or not s.name:
            raise ValueError(f"signal name must be a non-empty string, got {s.name!r}")
        values = np.asarray(s.values)
        if values.shape != time.shape:
            raise ValueError(f"signal {s.name!r}: shape {values.shape} does not match time {time.shape}")
        h5name = _encode_name(s.name)
        if h5name in seen:
            raise ValueError(f"signal {s.name!r}: name used twice (as {seen[h5name]!r})")
        seen[h5name] = s.name
    names: set[str] = set()
    for name in result.parameters:
        if not name:
            raise ValueError("parameter names must be non-empty")
        if _encode_name(name) in names:
            raise ValueError(f"parameter {name!r}: name used twice")
        names.add(_encode_name(name))
    for name in result.inputs:
        if not name:
            raise ValueError("input names must be non-empty")
    for key in result.provenance:
        if key in _RESERVED_ROOT or key.startswith(_ENERGY_PREFIX) or key.startswith("_") or not key:
            raise ValueError(f"provenance key {key!r} is reserved by the results layout")
        _provenance_attr(key, result.provenance[key])


def _dataset_options(n: int) -> dict:
    opts: dict = {"dtype": "<f8", "track_times": False, "track_order": True}
    if n >= _COMPRESS_FROM:
        opts.update(chunks=(min(n, _CHUNK),), compression="gzip", compression_opts=4, shuffle=True)
    return opts


def _title(prov: dict) -> str:
    model, scenario = prov.get("model"), prov.get("scenario")
    parts = [p for p in (f"model {model}" if model else "", f"scenario {scenario}" if scenario else "") if p]
    return "bgc results" + (": " + ", ".join(parts) if parts else "")


# Dimension scales written as HDF5's H5DS API writes them (the netCDF-4 layout of a variable
# along a dimension): each variable's DIMENSION_LIST holds a reference to the scale, and the
# scale's REFERENCE_LIST names every attached variable. h5py's attach_scale rewrites the
# whole REFERENCE_LIST at every call, which is quadratic in the number of signals (minutes
# for 10^5 signals); written once here, the cost is linear.
_DIMENSION_LIST_DTYPE = h5py.vlen_dtype(h5py.ref_dtype)
_REFERENCE_LIST_DTYPE = np.dtype({"names": ["dataset", "dimension"], "formats": [h5py.ref_dtype, "<u4"],
                                  "offsets": [0, 8], "itemsize": 16})   # H5DS's own (padded) struct


def _dimension_list(scale: h5py.Dataset) -> np.ndarray:
    """DIMENSION_LIST of a 1-D variable along `scale`: one variable-length list of references."""
    out = np.empty(1, dtype=object)
    out[0] = np.array([scale.ref], dtype=h5py.ref_dtype)
    return out


def _write_reference_list(scale: h5py.Dataset, refs: list) -> None:
    """REFERENCE_LIST of `scale`: (variable, dimension 0) for every variable attached to it."""
    if not refs:
        return
    table = np.empty(len(refs), dtype=_REFERENCE_LIST_DTYPE)
    table["dataset"] = refs
    table["dimension"] = 0
    scale.attrs.create("REFERENCE_LIST", table)


def _write(result: SimulationResult, f: h5py.File) -> None:
    from . import __version__

    time = np.asarray(result.time, dtype=np.float64)
    n = time.shape[0]

    # the netCDF-4 marker: tells netCDF-C the file follows netCDF-4 conventions
    _set_ascii(f.attrs, "_NCProperties",
               f"version=2,bgc={__version__},hdf5={h5py.version.hdf5_version},h5py={h5py.__version__}")

    coord = result.coordinate
    t = f.create_dataset(coord, data=time, **_dataset_options(n))
    t.make_scale(coord)
    t.attrs.create("_Netcdf4Dimid", np.int32(0))
    _set_str(t.attrs, "units", result.coordinate_unit)
    _set_str(t.attrs, "long_name", coord)
    _set_str(t.attrs, "description", "simulation time" if coord == "time" else coord)

    dimension_list = _dimension_list(t)
    attached = []
    for s in result.signals:
        d = f.create_dataset(_encode_name(s.name), data=np.asarray(s.values, dtype=np.float64),
                             **_dataset_options(n))
        d.attrs.create("DIMENSION_LIST", dimension_list, dtype=_DIMENSION_LIST_DTYPE)
        attached.append(d.ref)
        _set_str(d.attrs, "units", s.unit or "")
        _set_str(d.attrs, "description", s.description or "")
        _set_str(d.attrs, "long_name", s.description or s.name)  # what plot labels show
        _set_str(d.attrs, "bgc_name", s.name)
        _set_str(d.attrs, "bgc_kind", s.kind or "")

    _write_reference_list(t, attached)

    descriptions = result.descriptions or {}
    g = f.create_group("parameters", track_order=True)
    for name, (value, unit) in result.parameters.items():
        d = g.create_dataset(_encode_name(name), data=np.float64(value), dtype="<f8",
                             track_times=False, track_order=True)
        _set_str(d.attrs, "units", unit or "")
        _set_str(d.attrs, "bgc_name", name)
        if descriptions.get(name):
            _set_str(d.attrs, "description", descriptions[name])
            _set_str(d.attrs, "long_name", descriptions[name])

    g = f.create_group("inputs", track_order=True)
    for name, text in result.inputs.items():
        if not isinstance(text, str):
            text = json.dumps(text, sort_keys=True)
        _set_str(g.attrs, _encode_name(name), text)
        if descriptions.get(name):
            _set_str(g.attrs, _INPUT_DESCRIPTION + name, descriptions[name])

    _set_str(f.attrs, "title", _title(result.provenance))
    _set_str(f.attrs, "Conventions", CONVENTIONS)
    _set_str(f.attrs, "bgc_format", _FORMAT_NAME)
    f.attrs.create("bgc_format_version", np.int32(_FORMAT_VERSION))
    types: dict[str, str] = {}
    for key, value in result.provenance.items():
        tag, stored = _provenance_attr(key, value)
        if tag:
            types[key] = tag
        if isinstance(stored, str):
            _set_str(f.attrs, key, stored)
        else:
            f.attrs.create(key, stored)
    _set_str(f.attrs, "bgc_provenance_types", json.dumps(types, sort_keys=True))

    for key, value in (result.energy_balance or {}).items():
        f.attrs.create(_ENERGY_PREFIX + key, np.float64(value))

    if result.events is not None:
        _write_events(result.events, f)


def _write_events(events: dict, f: h5py.File) -> None:
    """/events: one entry per event that fired, along its own dimension `event`."""
    names = [str(n) for n in events.get("name", [])]
    g = f.create_group("events", track_order=True)
    g.attrs.create("count", np.int64(len(names)))
    for name in dict.fromkeys(names):
        g.attrs.create(f"count_{name}", np.int64(names.count(name)))
    t = g.create_dataset("time", data=np.asarray(events.get("time", []), dtype=np.float64), dtype="<f8",
                         track_times=False)
    _set_str(t.attrs, "units", "s")
    _set_str(t.attrs, "description", "time at which the event fired")
    d = g.create_dataset("name", data=np.array(names, dtype=object), dtype=h5py.string_dtype("utf-8"),
                         track_times=False)
    _set_str(d.attrs, "description", "name of the event")
    e = g.create_dataset("energy_jump", data=np.asarray(events.get("energy_jump", [math.nan] * len(names)),
                                                         dtype=np.float64), dtype="<f8", track_times=False)
    _set_str(e.attrs, "units", "J")
    _set_str(e.attrs, "description", "stored energy after the event's reset minus before (NaN: no audit)")


_TMP_NAME = re.compile(r"^\..+\.(\d+)\.[0-9a-f]{12}\.tmp$")


def _pid_alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError, OSError):
        return True  # someone else's process (or cannot tell): leave its file alone
    return True


def remove_stale_temporaries(folder) -> list[Path]:
    """Delete the temporary files (`.NAME.PID.XXXXXXXXXXXX.tmp`) that runs killed while
    writing left in `folder`: only those whose process no longer exists. Returns them."""
    removed = []
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return removed
    for entry in entries:
        m = _TMP_NAME.match(entry.name)
        if not m or not entry.is_file(follow_symlinks=False) or _pid_alive(int(m.group(1))):
            continue
        try:
            os.unlink(entry.path)
            removed.append(Path(entry.path))
        except OSError:
            pass
    return removed


def check_output_path(path) -> Path:
    """The results file `path`, once it is known that one can be written there; ValueError
    (saying why) otherwise. Creates missing folders, as `write_results` would. Meant to
    run before a simulation, so that a bad `-o` does not cost a whole run."""
    text = os.fspath(path) if path is not None else ""
    if not str(text).strip():
        raise ValueError("the output file name is empty")
    target = Path(text)
    if target.is_dir():
        raise ValueError(f"{target}: is a folder; give a file name, e.g. {target / 'results.h5'}")
    folder = target.parent
    for up in (folder, *folder.parents):
        if up.exists():
            if not up.is_dir():
                raise ValueError(f"{target}: cannot create it: {up} is a file, not a folder")
            break
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ValueError(f"{target}: cannot create the folder {folder}: {exc.strerror or exc}") from None
    probe = folder / f".{target.name}.{os.getpid()}.{uuid.uuid4().hex[:12]}.tmp"
    try:
        with open(probe, "xb"):
            pass
        probe.unlink()
    except OSError as exc:
        raise ValueError(f"{target}: cannot write in {folder}: {exc.strerror or exc}") from None
    if target.exists() and not os.access(target, os.W_OK) and not os.access(folder, os.W_OK):
        raise ValueError(f"{target}: cannot replace the existing file")
    return target


def write_results(result: SimulationResult, path) -> Path:
    """Write `result` to `path` (HDF5, netCDF-4 compatible) and return the path.

    The file is written under a temporary name in the target folder (created if
    needed) and renamed into place, so readers see the old file or the new one,
    never half a file; if anything fails, the temporary file is removed and an
    existing file at `path` is left as it was.
    """
    target = Path(path)
    _check(result)
    folder = target.parent
    folder.mkdir(parents=True, exist_ok=True)
    remove_stale_temporaries(folder)
    tmp = folder / f".{target.name}.{os.getpid()}.{uuid.uuid4().hex[:12]}.tmp"
    try:
        with h5py.File(tmp, "x", track_order=True) as f:  # "x": fail if the name exists
            _write(result, f)
        with open(tmp, "rb+") as fh:
            os.fsync(fh.fileno())
        os.replace(tmp, target)
    except BaseException:
        try:
            tmp.unlink()
        except FileNotFoundError:
            pass
        raise
    return target


# --------------------------------------------------------------------------- reading


def _attached_to_time(d: h5py.Dataset, coord: str = "time") -> bool:
    try:
        return d.ndim == 1 and len(d.dims[0]) > 0 and d.dims[0][0].name == "/" + coord
    except Exception:  # noqa: BLE001 - a broken dimension list is "not attached"
        return False


def _text(attrs, key: str, default: str = "") -> str:
    value = attrs.get(key, default)
    return str(_plain(value)) if value is not None else default


def read_results(path) -> SimulationResult:
    """Read a results file written by `write_results`.

    FileNotFoundError if it does not exist, ValueError if it is not a results file.
    """
    p = Path(path)
    if not p.exists():
        raise FileNotFoundError(f"{p}: no such file")
    if p.is_dir():
        raise ValueError(f"{p}: is a folder, not a results file")
    if not h5py.is_hdf5(p):
        raise ValueError(f"{p}: not an HDF5 file")
    with h5py.File(p, "r") as f:
        coord = "time" if "time" in f else ("frequency" if "frequency" in f else "time")
        if coord not in f or not isinstance(f[coord], h5py.Dataset) or f[coord].ndim != 1:
            raise ValueError(f"{p}: not a bgc results file (no 1-D /time dataset)")
        time = np.asarray(f[coord][()], dtype=np.float64)
        coord_unit = _text(f[coord].attrs, "units")

        signals = []
        for h5name, obj in f.items():
            if h5name == coord or not isinstance(obj, h5py.Dataset):
                continue
            if obj.ndim != 1 or obj.shape != time.shape or not _attached_to_time(obj, coord):
                continue
            a = obj.attrs
            signals.append(Signal(
                name=_text(a, "bgc_name", _decode_name(h5name)),
                values=np.asarray(obj[()], dtype=np.float64),
                unit=_text(a, "units"),
                description=_text(a, "description"),
                kind=_text(a, "bgc_kind"),
            ))

        parameters: dict[str, tuple[float, str]] = {}
        descriptions: dict[str, str] = {}
        if isinstance(f.get("parameters"), h5py.Group):
            for h5name, obj in f["parameters"].items():
                if isinstance(obj, h5py.Dataset) and obj.size == 1:
                    name = _text(obj.attrs, "bgc_name", _decode_name(h5name))
                    parameters[name] = (float(np.asarray(obj[()]).reshape(())), _text(obj.attrs, "units"))
                    if _text(obj.attrs, "description"):
                        descriptions[name] = _text(obj.attrs, "description")

        inputs: dict[str, str] = {}
        if isinstance(f.get("inputs"), h5py.Group):
            for h5name, value in f["inputs"].attrs.items():
                if h5name.startswith(_INPUT_DESCRIPTION):
                    descriptions[h5name[len(_INPUT_DESCRIPTION):]] = str(_plain(value))
                else:
                    inputs[_decode_name(h5name)] = str(_plain(value))

        events = None
        if isinstance(f.get("events"), h5py.Group) and "time" in f["events"]:
            g = f["events"]
            events = {"time": [float(v) for v in np.asarray(g["time"][()], float)],
                      "name": [_plain(v) for v in g["name"][()]] if "name" in g else [],
                      "energy_jump": [float(v) for v in np.asarray(g["energy_jump"][()], float)]
                      if "energy_jump" in g else []}

        root = f.attrs
        try:
            types = json.loads(_text(root, "bgc_provenance_types", "{}"))
        except ValueError:
            types = {}
        provenance: dict[str, object] = {}
        energy: dict[str, float] = {}
        for key in root.keys():
            if key.startswith("_") or key in _RESERVED_ROOT:
                continue
            value = _plain(root[key])
            if key.startswith(_ENERGY_PREFIX):
                energy[key[len(_ENERGY_PREFIX):]] = float(value)
                continue
            tag = types.get(key, "")
            if tag == "bool":
                value = bool(value)
            elif tag == "none":
                value = None
            elif tag == "json":
                value = json.loads(value)
            provenance[key] = value

    return SimulationResult(time=time, signals=signals, parameters=parameters, inputs=inputs,
                            provenance=provenance, energy_balance=energy or None, events=events,
                            descriptions=descriptions or None, coordinate=coord,
                            coordinate_unit=coord_unit or ("s" if coord == "time" else ""))
