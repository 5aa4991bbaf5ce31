"""Results files: round trip, atomic writes, netCDF-4/xarray compatibility, determinism."""
from __future__ import annotations

import math
import os
import warnings

import h5py
import numpy as np
import pytest

import bgc.results as results
from bgc.results import Signal, SimulationResult, read_results, write_results


def make_result(n: int = 101, **provenance) -> SimulationResult:
    t = np.linspace(0.0, 2.0, n)
    signals = [
        Signal("body.p", 250.0 * np.sin(3 * t), "N s", "momentum of the body mass", "state"),
        Signal("wheel.q", 0.01 * np.cos(5 * t), "m", "tyre deflection", "state"),
        Signal("b3.e", 1000.0 * np.cos(3 * t), "N", "effort on bond b3", "effort"),
        Signal("b3.f", np.sin(t), "m/s", "flow on bond b3", "flow"),
        Signal("power.damper", np.sin(t) ** 2, "W", "power dissipated in the damper", "power"),
        Signal("energy.spring", 0.5 * t ** 2, "J", "energy stored in the spring", "energy"),
        Signal("v_road", np.where(t > 1.0, 0.1, 0.0), "m/s", "road velocity", "input"),
        Signal("accel", -t, "m/s²", "body acceleration (Ω non-ASCII ok)", "sensor"),
        Signal("audit.residual", np.zeros(n), "W", "", "audit"),
    ]
    prov: dict[str, object] = {
        "bgc_version": "0.1.0",
        "model": "quarter_car",
        "model_file": "models/quarter_car.yaml",
        "model_sha256": "a" * 64,
        "scenario": "bump",
        "scenario_file": "scenarios/bump.yaml",
        "scenario_sha256": "b" * 64,
        "solver": "Radau",
        "rtol": 1e-6,
        "atol": 1e-9,
        "nfev": 321,
        "njev": 4,
        "nlu": 17,
        "success": True,
        "status": "success",
        "message": "The solver successfully reached the end of the integration interval.",
        "t_failed": math.nan,
        "wall_time": 0.125,
        "created": "2025-01-01T12:00:00+00:00",
    }
    prov.update(provenance)
    return SimulationResult(
        time=t,
        signals=signals,
        parameters={"ms": (250.0, "kg"), "ks": (16000.0, "N/m"), "cs": (1500, "N s/m"), "mu": (1.0, "")},
        inputs={"v_road": '{"kind": "step", "t0": 1.0, "value": 0.1}'},
        provenance=prov,
        energy_balance={"stored_change": 1.5, "supplied": 2.0, "dissipated": 0.5,
                        "residual": 0.0, "relative_residual": 0.0},
    )


def _listing(folder):
    return sorted(p.name for p in folder.iterdir())


# --------------------------------------------------------------------------- round trip


@pytest.mark.parametrize("n", [101, 5000])  # 5000 samples: chunked and compressed
def test_round_trip(tmp_path, n):
    r = make_result(n)
    out = write_results(r, tmp_path / "r.h5")
    assert out == tmp_path / "r.h5"
    back = read_results(out)
    assert back == r
    assert back.names() == r.names()
    np.testing.assert_array_equal(back.time, r.time)
    for a, b in zip(back.signals, r.signals):
        assert (a.name, a.unit, a.description, a.kind) == (b.name, b.unit, b.description, b.kind)
        assert a.values.dtype == np.float64
        np.testing.assert_array_equal(a.values, b.values)
    assert back.parameters == {"ms": (250.0, "kg"), "ks": (16000.0, "N/m"), "cs": (1500.0, "N s/m"),
                               "mu": (1.0, "")}
    assert back.inputs == r.inputs
    assert back.energy_balance == r.energy_balance


def test_provenance_types_survive(tmp_path):
    r = make_result(extra_none=None, options={"max_step": 0.01, "dense": [1, 2]}, flag=False)
    back = read_results(write_results(r, tmp_path / "r.h5"))
    p = back.provenance
    assert list(p) == list(r.provenance)  # order kept
    assert p["success"] is True
    assert p["flag"] is False
    assert p["extra_none"] is None
    assert p["options"] == {"max_step": 0.01, "dense": [1, 2]}
    assert type(p["nfev"]) is int and p["nfev"] == 321
    assert type(p["rtol"]) is float and p["rtol"] == 1e-6
    assert isinstance(p["t_failed"], float) and math.isnan(p["t_failed"])
    assert isinstance(p["model"], str) and p["model"] == "quarter_car"


def test_unsuccessful_result_flags_preserved(tmp_path):
    r = make_result(success=False, status="failed", message="Required step size is less than spacing",
                    t_failed=0.4375)
    path = write_results(r, tmp_path / "failed.h5")
    back = read_results(path)
    assert back.provenance["success"] is False
    assert back.provenance["status"] == "failed"
    assert back.provenance["t_failed"] == 0.4375
    assert back.provenance["message"] == "Required step size is less than spacing"
    with h5py.File(path, "r") as f:  # booleans are stored as integers 0/1
        assert f.attrs["success"] == 0
        assert np.issubdtype(f.attrs["success"].dtype, np.integer)
    interrupted = make_result(success=False, status="interrupted", t_failed=1.0)
    assert read_results(write_results(interrupted, tmp_path / "i.h5")).provenance["status"] == "interrupted"


def test_no_energy_balance_and_empty_time(tmp_path):
    r = SimulationResult(time=np.array([]), signals=[Signal("a.b", np.array([]), "m")], parameters={},
                         inputs={}, provenance={"success": False, "status": "interrupted", "message": None})
    back = read_results(write_results(r, tmp_path / "empty.h5"))
    assert back == r
    assert back.energy_balance is None
    assert back.time.shape == (0,)


def test_signal_lookup_and_close_matches():
    r = make_result()
    assert r.signal("body.p").unit == "N s"
    assert r.names()[:2] == ["body.p", "wheel.q"]
    with pytest.raises(KeyError) as exc:
        r.signal("body.q")
    assert "body.p" in exc.value.args[0]
    with pytest.raises(KeyError) as exc:
        r.signal("zzzz")
    assert "zzzz" in exc.value.args[0]


def test_write_creates_folder_and_accepts_str(tmp_path):
    out = write_results(make_result(), str(tmp_path / "deep" / "er" / "r.h5"))
    assert out.is_file()
    assert _listing(out.parent) == ["r.h5"]


# --------------------------------------------------------------------------- names


def test_dotted_names_stored_unchanged(tmp_path):
    path = write_results(make_result(), tmp_path / "r.h5")
    with h5py.File(path, "r") as f:
        assert "body.p" in f and "power.damper" in f
        assert f["body.p"].attrs["bgc_name"] == "body.p"
        assert f["body.p"].attrs["long_name"] == "momentum of the body mass"  # the description


def test_unusual_names_are_encoded_and_restored(tmp_path):
    t = np.arange(3.0)
    names = ["a/b", " lead", "bgc_x", "time", "x%y", "ü.p"]
    r = SimulationResult(t, [Signal(n, t * i) for i, n in enumerate(names)], {"k/1": (1.0, "")},
                         {"in/1": "{}"}, {})
    path = write_results(r, tmp_path / "r.h5")
    back = read_results(path)
    assert back == r
    with h5py.File(path, "r") as f:
        stored = [k for k in f if isinstance(f[k], h5py.Dataset) and k != "time"]
        assert all("/" not in k and k.isascii() and (k[0].isalnum() or k[0] == "_") for k in stored)
        assert sorted(f[k].attrs["bgc_name"] for k in stored) == sorted(names)


@pytest.mark.parametrize("bad", [
    lambda r: r.signals.append(Signal("body.p", r.time)),                 # duplicate
    lambda r: r.signals.append(Signal("short", r.time[:-1])),             # wrong length
    lambda r: r.signals.append(Signal("", r.time)),                       # empty name
    lambda r: r.provenance.update(energy_x=1.0),                          # reserved prefix
    lambda r: r.provenance.update(bgc_format="x"),                        # reserved name
    lambda r: r.provenance.update(obj=object()),                          # not storable
])
def test_invalid_results_rejected_before_writing(tmp_path, bad):
    r = make_result()
    bad(r)
    with pytest.raises(ValueError):
        write_results(r, tmp_path / "out" / "r.h5")
    assert not (tmp_path / "out").exists() or _listing(tmp_path / "out") == []


# --------------------------------------------------------------------------- atomicity


def _failing_write(monkeypatch, exc=RuntimeError("disk on fire")):
    real = results._write

    def write_half(result, f):
        real(result, f)
        f.flush()
        raise exc

    monkeypatch.setattr(results, "_write", write_half)


def test_failed_write_leaves_nothing(tmp_path, monkeypatch):
    _failing_write(monkeypatch)
    with pytest.raises(RuntimeError, match="disk on fire"):
        write_results(make_result(), tmp_path / "r.h5")
    assert _listing(tmp_path) == []


def test_failed_write_does_not_clobber_existing_file(tmp_path, monkeypatch):
    target = tmp_path / "r.h5"
    write_results(make_result(model="old"), target)
    before = target.read_bytes()
    _failing_write(monkeypatch)
    with pytest.raises(RuntimeError):
        write_results(make_result(model="new"), target)
    assert target.read_bytes() == before
    assert read_results(target).provenance["model"] == "old"
    assert _listing(tmp_path) == ["r.h5"]


def test_interrupted_write_cleans_up(tmp_path, monkeypatch):
    _failing_write(monkeypatch, KeyboardInterrupt())
    with pytest.raises(KeyboardInterrupt):
        write_results(make_result(), tmp_path / "r.h5")
    assert _listing(tmp_path) == []


def test_failed_rename_cleans_up(tmp_path, monkeypatch):
    target = tmp_path / "r.h5"
    write_results(make_result(model="old"), target)

    def no_replace(src, dst):
        raise OSError("rename refused")

    monkeypatch.setattr(results.os, "replace", no_replace)
    with pytest.raises(OSError, match="rename refused"):
        write_results(make_result(model="new"), target)
    assert _listing(tmp_path) == ["r.h5"]
    assert read_results(target).provenance["model"] == "old"


def test_overwrite_replaces_file(tmp_path):
    target = tmp_path / "r.h5"
    write_results(make_result(model="old"), target)
    write_results(make_result(model="new"), target)
    assert read_results(target).provenance["model"] == "new"
    assert _listing(tmp_path) == ["r.h5"]


# --------------------------------------------------------------------------- determinism


def _datasets(path):
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                out[name] = (obj.dtype.str, obj.shape, obj[()].tobytes())
        f.visititems(visit)
    return out


def test_deterministic_datasets(tmp_path):
    a = write_results(make_result(5000, created="2025-01-01T00:00:00", wall_time=1.0), tmp_path / "a.h5")
    b = write_results(make_result(5000, created="2025-06-30T23:59:59", wall_time=2.5), tmp_path / "b.h5")
    da, db = _datasets(a), _datasets(b)
    assert list(da) == list(db)
    assert da == db


def test_same_result_same_bytes(tmp_path):
    r = make_result()
    a = write_results(r, tmp_path / "a.h5")
    b = write_results(r, tmp_path / "b.h5")
    assert a.read_bytes() == b.read_bytes()


# --------------------------------------------------------------------------- layout and other readers


def test_hdf5_layout(tmp_path):
    path = write_results(make_result(), tmp_path / "r.h5")
    with h5py.File(path, "r") as f:
        t = f["time"]
        assert h5py.h5ds.is_scale(t.id)
        assert t.dtype == np.float64 and t.attrs["units"] == "s"
        assert "_NCProperties" in f.attrs
        for name in ("body.p", "b3.e", "v_road"):
            d = f[name]
            assert d.dtype == np.float64 and d.ndim == 1
            assert d.dims[0][0] == t
            for key in ("units", "description", "bgc_kind", "bgc_name", "long_name"):
                assert h5py.check_string_dtype(d.attrs.get_id(key).dtype).encoding == "utf-8"
        assert f["parameters/ms"].shape == () and f["parameters/ms"][()] == 250.0
        assert f["parameters/ms"].attrs["units"] == "kg"
        assert f["inputs"].attrs["v_road"].startswith("{")
        assert f.attrs["energy_residual"] == 0.0
        assert f.attrs["model"] == "quarter_car"
        assert f.attrs["bgc_format"] == "bgc-results"


def test_dimension_scale_attributes_as_hdf5_writes_them(tmp_path):
    # DIMENSION_LIST and REFERENCE_LIST are written directly (attach_scale per signal is
    # quadratic): HDF5's own H5DS functions must see every signal attached to /time, and the
    # scale's back-references must be the same (dataset, dimension) rows attach_scale writes
    r = make_result()
    path = write_results(r, tmp_path / "r.h5")
    with h5py.File(path, "r") as f:
        t = f["time"]
        for s in r.signals:
            d = f[s.name]
            assert h5py.h5ds.is_attached(d.id, t.id, 0) and h5py.h5ds.get_num_scales(d.id, 0) == 1
        table = t.attrs["REFERENCE_LIST"]
        assert sorted(f[row["dataset"]].name for row in table) == sorted("/" + s.name for s in r.signals)
        assert set(table["dimension"].tolist()) == {0}
    with h5py.File(tmp_path / "by_h5py.h5", "w") as g:
        ts = g.create_dataset("time", data=[0.0, 1.0])
        ts.make_scale("time")
        g.create_dataset("x", data=[0.0, 1.0]).dims[0].attach_scale(ts)
        with h5py.File(path, "r") as f:
            assert ts.attrs.get_id("REFERENCE_LIST").dtype == f["time"].attrs.get_id("REFERENCE_LIST").dtype
            assert (g["x"].attrs.get_id("DIMENSION_LIST").dtype
                    == f[r.signals[0].name].attrs.get_id("DIMENSION_LIST").dtype)


def test_xarray_opens_with_time_coordinate(tmp_path):
    xr = pytest.importorskip("xarray")
    pytest.importorskip("h5netcdf")
    path = write_results(make_result(), tmp_path / "r.h5")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ds = xr.open_dataset(path, engine="h5netcdf")
    with ds:
        assert "time" in ds.coords and ds["time"].dims == ("time",)
        assert ds.sizes["time"] == 101
        assert ds["time"].dtype == np.float64 and ds["time"].attrs["units"] == "s"
        assert "body.p" in ds.data_vars and "power.damper" in ds.data_vars
        assert ds["body.p"].dims == ("time",)
        attrs = ds["body.p"].attrs
        assert attrs["units"] == "N s" and isinstance(attrs["units"], str)
        assert attrs["description"] == "momentum of the body mass"
        assert attrs["bgc_kind"] == "state"
        assert ds["accel"].attrs["units"] == "m/s²"
        np.testing.assert_array_equal(ds["body.p"].values, make_result().signal("body.p").values)
        assert ds.attrs["model"] == "quarter_car" and isinstance(ds.attrs["model"], str)
        assert ds.attrs["success"] == 1
        assert ds.attrs["energy_supplied"] == 2.0
    with xr.open_dataset(path, engine="h5netcdf", group="parameters") as p:
        assert float(p["ks"]) == 16000.0 and p["ks"].attrs["units"] == "N/m"
    with xr.open_dataset(path, engine="h5netcdf", group="inputs") as i:
        assert i.attrs["v_road"] == '{"kind": "step", "t0": 1.0, "value": 0.1}'


def test_pandas_dataframe(tmp_path):
    xr = pytest.importorskip("xarray")
    pytest.importorskip("pandas")
    r = make_result()
    path = write_results(r, tmp_path / "r.h5")
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        df = ds.to_dataframe()
    assert df.index.name == "time"
    assert list(df.columns) == r.names()
    np.testing.assert_array_equal(df.index.values, r.time)
    np.testing.assert_array_equal(df["b3.e"].values, r.signal("b3.e").values)


def test_netcdf_c_reads_it(tmp_path):
    netCDF4 = pytest.importorskip("netCDF4")
    path = write_results(make_result(), tmp_path / "r.h5")
    with netCDF4.Dataset(path) as ds:
        assert ds.data_model == "NETCDF4"
        assert list(ds.dimensions) == ["time"]
        assert ds["body.p"].dimensions == ("time",) and ds["body.p"].units == "N s"
        assert ds.groups["parameters"]["ms"].units == "kg"


# --------------------------------------------------------------------------- reading errors


def test_read_errors(tmp_path):
    with pytest.raises(FileNotFoundError):
        read_results(tmp_path / "missing.h5")
    text = tmp_path / "notes.h5"
    text.write_text("not hdf5")
    with pytest.raises(ValueError, match="not an HDF5 file"):
        read_results(text)
    other = tmp_path / "other.h5"
    with h5py.File(other, "w") as f:
        f["x"] = np.arange(3.0)
    with pytest.raises(ValueError, match="not a bgc results file"):
        read_results(other)
    with pytest.raises(ValueError):
        read_results(tmp_path)


def test_no_other_bgc_module_imports_h5py():
    import pathlib

    import bgc
    root = pathlib.Path(bgc.__file__).parent
    users = [p.relative_to(root).as_posix() for p in root.rglob("*.py")
             if p.name != "results.py" and "import h5py" in p.read_text(encoding="utf-8")]
    assert users == []


def test_temp_file_is_in_target_folder(tmp_path, monkeypatch):
    seen = []
    real = results._write

    def spy(result, f):
        seen.append(os.path.dirname(os.path.abspath(f.filename)))
        real(result, f)

    monkeypatch.setattr(results, "_write", spy)
    write_results(make_result(), tmp_path / "sub" / "r.h5")
    assert seen == [str(tmp_path / "sub")]
