"""`bgc sweep` and `bgc sweep-map` from the command line: flags, sweep files, exit codes."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from bgc.cli import main

xr = pytest.importorskip("xarray")
pytest.importorskip("h5netcdf")

ROOT = Path(__file__).resolve().parents[2]
BUMP = ROOT / "models" / "quarter_car_bump.yaml"


def run(capsys, *args):
    rc = main([*map(str, args)])
    cap = capsys.readouterr()
    return rc, cap.out, cap.err


def test_grid_flags_and_map(tmp_path, capsys):
    out = tmp_path / "g.nc"
    rc, stdout, err = run(capsys, "sweep", BUMP, "--grid", "ks=10000:30000:3", "--grid", "cs=500,2000",
                          "--summary", "acc=rms:body.e/ms", "--record", "body.f", "--t-end", "0.3",
                          "-j", "1", "-o", out)
    assert rc == 0, err
    assert "6 runs (grid over ks, cs), serial" in stdout
    with xr.open_dataset(out, engine="h5netcdf") as ds:
        assert ds.sizes["run"] == 6 and list(ds["cs"].values[:2]) == [500.0, 2000.0]
        assert np.all(ds["acc"].values > 0) and ds.attrs["grid_axes"] == "ks cs"
    rc, stdout, err = run(capsys, "sweep-map", out, "acc", "-o", tmp_path / "m.png")
    assert rc == 0, err
    assert (tmp_path / "m.png").read_bytes().startswith(b"\x89PNG")
    rc, _, err = run(capsys, "sweep-map", out, "body.f", "-o", tmp_path / "m.png")
    assert rc == 2 and "not a per-run variable" in err


def test_random_needs_runs_and_seed(tmp_path, capsys):
    rc, _, err = run(capsys, "sweep", BUMP, "--random", "ks=uniform:1e4:3e4", "-o", tmp_path / "r.nc")
    assert rc == 2 and "--runs N and --seed S" in err
    rc, _, err = run(capsys, "sweep", BUMP, "--random", "ks=uniform:3e4:1e4", "--runs", "2", "--seed", "1",
                     "-o", tmp_path / "r.nc")
    assert rc == 2 and "low < high" in err
    rc, stdout, err = run(capsys, "sweep", BUMP, "--random", "ks=normal:2e4:1e3", "--runs", "2", "--seed", "1",
                          "--record", "body.f", "--summary", "vmax=absmax:body.f", "--t-end", "0.2", "-j", "1",
                          "-o", tmp_path / "r.nc")
    assert rc == 0, err
    with xr.open_dataset(tmp_path / "r.nc", engine="h5netcdf") as ds:
        expect = np.random.default_rng(1).normal(2e4, 1e3, size=2)
        assert np.array_equal(ds["ks"].values, expect)
    # random draws have no grid: the picture is the summary against the draw, with its histogram
    rc, stdout, err = run(capsys, "sweep-map", tmp_path / "r.nc", "vmax", "-o", tmp_path / "h.png")
    assert rc == 0, err
    assert (tmp_path / "h.png").read_bytes().startswith(b"\x89PNG")
    rc, _, err = run(capsys, "sweep-map", tmp_path / "r.nc", "vmax", "--x", "cs", "-o", tmp_path / "h.png")
    assert rc == 2 and "swept: ks" in err


def test_usage_errors(tmp_path, capsys):
    rc, _, err = run(capsys, "sweep", BUMP, "-o", tmp_path / "x.nc")
    assert rc == 2 and "give one of --grid" in err
    rc, _, err = run(capsys, "sweep", BUMP, "--grid", "kss=1,2", "-o", tmp_path / "x.nc")
    assert rc == 2 and "did you mean 'ks'" in err
    rc, _, err = run(capsys, "sweep", BUMP, "--grid", "ks=1:2", "-o", tmp_path / "x.nc")
    assert rc == 2 and "FROM:TO:NUM" in err
    rc, _, err = run(capsys, "sweep", BUMP, "--list", "ks=1,2", "--record", "body.ff", "-o", tmp_path / "x.nc")
    assert rc == 2 and "does not record 'body.ff'" in err
    sweep_file = ROOT / "models" / "studies" / "quarter_car_ride_map.yaml"
    rc, _, err = run(capsys, "sweep", sweep_file, "--grid", "ks=1,2")
    assert rc == 2 and "is a sweep file" in err


def test_a_failed_run_exits_4_and_keeps_the_others(tmp_path, capsys):
    table = tmp_path / "runs.csv"
    table.write_text("ks,mu\n16000,36\n16000,0\n")  # a massless wheel: the rhs divides by zero
    rc, stdout, err = run(capsys, "sweep", BUMP, "--table", table, "--record", "body.f", "--t-end", "0.2",
                          "-j", "1", "-o", tmp_path / "t.nc")
    assert rc == 4 and "1 of 2 runs did not succeed (runs 1)" in err
    with xr.open_dataset(tmp_path / "t.nc", engine="h5netcdf") as ds:
        assert list(ds["success"].values) == [1, 0]
        assert np.all(np.isfinite(ds["body.f"].values[0]))
