"""Sweeps: designs, names, one netCDF file, and the same numbers serially, on a pool and on Dask."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import bgc
from bgc import sweep as sw
from bgc.errors import UsageError

xr = pytest.importorskip("xarray")
pytest.importorskip("h5netcdf")

ROOT = Path(__file__).resolve().parents[2]
BUMP = ROOT / "models" / "quarter_car_bump.yaml"
T_END = 0.4  # long enough for the bump (0.1–0.15 s) and the first body oscillation to start


def test_grid_is_full_factorial_first_name_slowest():
    d = sw.design_from_grid({"a": [1, 2], "b": sw.Range.model_validate({"from": 0, "to": 1, "num": 3})})
    assert d == {"a": [1, 1, 1, 2, 2, 2], "b": [0.0, 0.5, 1.0] * 2}
    log = sw.Range.model_validate({"from": 1, "to": 100, "num": 3, "log": True}).values()
    assert np.allclose(log, [1, 10, 100])


def test_random_draws_are_seeded():
    r = sw.Random.model_validate({"runs": 5, "seed": 7, "draw": {"ks": {"uniform": [1, 2]},
                                                                 "cs": {"normal": [10, 1]}}})
    a, b = sw.design_from_random(r), sw.design_from_random(r)
    assert a == b and all(1 <= v <= 2 for v in a["ks"])
    other = sw.design_from_random(r.model_copy(update={"seed": 8}))
    assert other["ks"] != a["ks"]


def test_table(tmp_path):
    p = tmp_path / "runs.csv"
    p.write_text("ks,body.p\n10000,0\n20000,1.5\n\n")
    assert sw.design_from_table(p) == {"ks": [10000.0, 20000.0], "body.p": [0.0, 1.5]}
    p.write_text("ks\nabc\n")
    with pytest.raises(UsageError, match=r"runs.csv:2: column 'ks': 'abc' is not a number"):
        sw.design_from_table(p)


def test_names_resolve_to_parameters_states_inputs_and_fields():
    plan = sw.plan_sweep(BUMP, {"ks": [1.0], "body.p": [0.0], "v_road.amplitude": [0.5]}, "list", t_end=T_END)
    kinds = {n: (t.kind, t.key, t.field) for n, t in plan.targets.items()}
    assert kinds == {"ks": ("parameter", "ks", ""), "body.p": ("initial", "body.p", ""),
                     "v_road.amplitude": ("input_field", "v_road", "amplitude")}
    assert plan.targets["ks"].unit == "N/m"
    with pytest.raises(UsageError, match="did you mean 'ks'"):
        sw.plan_sweep(BUMP, {"kss": [1.0]}, "list")
    with pytest.raises(UsageError, match="no initial 'body.q'"):
        sw.plan_sweep(BUMP, {"initial:body.q": [1.0]}, "list")
    with pytest.raises(UsageError, match="takes numbers"):
        sw.plan_sweep(BUMP, {"ks": ["stiff"]}, "list")
    with pytest.raises(UsageError, match="one value per run"):
        sw.plan_sweep(BUMP, {"ks": [1.0, 2.0], "cs": [1.0]}, "list")


@pytest.fixture(scope="module")
def plan():
    # 2 stiffnesses x 2 bump heights (an input field) x 2 initial body momenta = 8 runs
    design = sw.design_from_grid({"ks": [16000.0, 32000.0], "v_road.amplitude": [0.25, 0.5],
                                  "body.p": [0.0, 2.4]})
    summary = {"acc_rms": sw.Summary.model_validate({"rms": "body.e", "divide_by": "ms"})}
    return sw.plan_sweep(BUMP, design, "grid", summary=summary, record=["body.f", "wheel.f"], t_end=T_END,
                         grid_axes=("ks", "v_road.amplitude", "body.p"))


@pytest.fixture(scope="module")
def serial(plan, tmp_path_factory):
    path, _ = sw.sweep(plan, tmp_path_factory.mktemp("s") / "serial.nc", jobs=1)
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        return ds.load()


def test_file_layout_and_one_run_matches_bgc_simulate(plan, serial):
    ds = serial
    assert ds.sizes == {"run": 8, "time": len(plan.t_eval)}
    assert ds["body.f"].dims == ("run", "time") and ds["body.f"].attrs["units"] == "m/s"
    assert list(ds["ks"].values) == [16000.0] * 4 + [32000.0] * 4
    assert ds["ks"].attrs["units"] == "N/m" and ds["body.p"].attrs["bgc_sweep"] == "initial"
    assert set(ds.data_vars) >= {"body.f", "wheel.f", "body.e", "success", "status", "message", "acc_rms"}
    assert ds.attrs["success"] == 1 and int(ds["success"].sum()) == 8
    # run 5: ks = 32000, amplitude 0.25, body.p = 2.4, the same as a single simulation
    i = 5
    assert (ds["ks"][i], ds["v_road.amplitude"][i], ds["body.p"][i]) == (32000.0, 0.25, 2.4)
    one = bgc.simulate(ROOT / "models" / "quarter_car.yaml",
                       {"inputs": {"v_road": {"type": "pulse", "amplitude": 0.25, "start": 0.1, "width": 0.05}},
                        "initial": {"body.p": 2.4}, "time": {"end": 3.0, "dt": 0.001},
                        "solver": {"method": "Radau", "rtol": 1e-8, "atol": 1e-10}}, t_end=T_END, ks=32000)
    # same prepare + run_prepared on the same inputs: identical to the last bit
    assert np.array_equal(ds["body.f"][i].values, one["body.f"])
    acc = np.sqrt(np.trapezoid(one["body.e"] ** 2, one.time) / T_END) / 240.0
    assert ds["acc_rms"][i] == pytest.approx(acc, rel=1e-12)
    assert ds["acc_rms"].attrs["units"] == "(N)/(kg)"
    # the grid unstacks into (ks, amplitude, body.p)
    cube = ds.set_index(run=["ks", "v_road.amplitude", "body.p"]).unstack("run")
    assert cube["acc_rms"].shape == (2, 2, 2)


def test_process_pool_gives_the_same_numbers(plan, serial, tmp_path):
    path, ds = sw.sweep(plan, tmp_path / "pool.nc", jobs=2)
    assert ds.attrs["executor"] == "process pool of 2"
    # the same code on the same inputs in another process: bit-identical results expected
    for name in ("body.f", "wheel.f", "acc_rms"):
        assert np.array_equal(ds[name].values, serial[name].values), name


def test_dask_cluster_gives_the_same_numbers(plan, serial, tmp_path):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False, protocol="tcp://",
                                  host="127.0.0.1", dashboard_address=None) as cluster:
        assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
        path, ds = sw.sweep(plan, tmp_path / "dask.nc", scheduler=cluster.scheduler_address)
    assert ds.attrs["executor"].startswith("dask cluster at tcp://")
    for name in ("body.f", "wheel.f", "acc_rms"):
        assert np.array_equal(ds[name].values, serial[name].values), name


def test_a_failed_run_is_marked_and_the_others_kept(tmp_path):
    # the second road velocity overflows (exp(t^4) passes 1e308 near t = 5.2 s)
    design = {"v_road": [0.1, {"type": "expression", "expr": "exp(t**4)"}, 0.2]}
    plan = sw.plan_sweep(BUMP, design, "list", record=["body.f"], t_end=8.0)
    path, ds = sw.sweep(plan, tmp_path / "f.nc", jobs=1)
    with xr.open_dataset(path, engine="h5netcdf") as back:
        assert list(back["success"].values) == [1, 0, 1]
        assert back["status"].values[1] == "failed" and back.attrs["runs_failed"] == 1
        assert 0 < back["t_failed"].values[1] < 8.0
        assert np.isnan(back["body.f"].values[1, -1]) and np.all(np.isfinite(back["body.f"].values[0]))
        assert back["v_road"].values[0] == "0.1"


def test_sweep_file(tmp_path):
    f = tmp_path / "s.yaml"
    f.write_text(f"bgc: 1\nsweep: s\nscenario: {BUMP}\nt_end: 0.2\nlist:\n  ks: [10000, 20000]\n"
                 "summary:\n  f_max: {absmax: body.f}\nrecord: [body.f]\n")
    plan = sw.plan_from_file(f)
    assert plan.runs == 2 and plan.kind == "list" and plan.record == ("body.f",)
    f.write_text(f"bgc: 1\nsweep: s\nscenario: {BUMP}\nlist: {{ks: [1]}}\ngrid: {{cs: [1]}}\n")
    with pytest.raises(bgc.errors.ModelError, match="exactly one of grid, list, table, random"):
        sw.plan_from_file(f)


def test_sweep_schema_matches_code_and_the_study_validates():
    from bgc.schema import schema_text
    committed = (ROOT / "schemas" / sw.SWEEP_SCHEMA_FILE).read_text(encoding="utf-8")
    assert committed == schema_text(sw.sweep_json_schema()), "schemas/ is stale: run `bgc schema`"
    study = sw.load_sweep(ROOT / "models" / "studies" / "quarter_car_ride_map.yaml")
    assert study.grid is not None and set(study.summary) == {"body_acc_rms", "tyre_load_rms"}


def test_ctrl_c_keeps_the_finished_runs(tmp_path, monkeypatch):
    plan = sw.plan_sweep(BUMP, {"ks": [10000.0, 20000.0, 30000.0]}, "list", record=["body.f"], t_end=0.2)
    real = sw.run_task

    def second_run_interrupted(*task):
        if task[1] == 1:
            raise KeyboardInterrupt
        return real(*task)

    monkeypatch.setattr(sw, "run_task", second_run_interrupted)
    path, ds = sw.sweep(plan, tmp_path / "i.nc", jobs=1)
    assert list(ds["status"].values) == ["success", "not run", "not run"]
    assert np.all(np.isfinite(ds["body.f"].values[0])) and np.all(np.isnan(ds["body.f"].values[1:]))
    assert ds.attrs["success"] == 0


def test_ride_rms_matches_the_frequency_domain(tmp_path):
    """Swept runs on the ISO 8608 multisine road against the steady state of the linear model:
    the road is 30 sines of amplitude A at w_k = k*pi rad/s, so the steady-state RMS of the body
    acceleration is sqrt(sum |s H(jw_k)|^2 A^2 / 2) (the sines are orthogonal over 2 s).
    The swept RMS summaries are taken over t in [6, 16] s (`after: 6`, five road periods) after the start-up
    transient has decayed (slowest mode -1.7 1/s: e^(-1.7*6) ~ 4e-5); rtol 1e-6 of the solver
    and the transient bound the difference: 1e-4 relative."""
    road = ROOT / "models" / "suspension" / "passive_quarter_car_road.yaml"
    design = {"ks": [16000.0, 24000.0], "cs": [980.0, 1600.0]}
    summary = {"acc": sw.Summary.model_validate({"rms": "body.e", "divide_by": "ms", "after": 6.0}),
               "tyre": sw.Summary.model_validate({"rms": "tyre.e", "after": 6.0})}
    plan = sw.plan_sweep(road, design, "list", summary=summary, record=["body.e", "tyre.e"], t_end=16.0)
    _, ds = sw.sweep(plan, tmp_path / "ride.nc", jobs=1)
    w, A = np.pi * np.arange(1, 31), 0.0224794
    for i, (ks, cs) in enumerate(zip(design["ks"], design["cs"])):
        lin = bgc.linearize(ROOT / "models" / "suspension" / "passive_quarter_car.yaml",
                            outputs=["body.f", "tyre.e"], ks=ks, cs=cs)
        H = lin.linear_model.frequency_response(w)
        acc = np.sqrt(np.sum((np.abs(1j * w * H[:, 0, 0]) * A) ** 2) / 2)
        tyre = np.sqrt(np.sum((np.abs(H[:, 1, 0]) * A) ** 2) / 2)
        assert float(ds["acc"][i]) == pytest.approx(acc, rel=1e-4)
        assert float(ds["tyre"][i]) == pytest.approx(tyre, rel=1e-4)
    assert ds["acc"].attrs["long_name"] == "rms of body.e / ms (t >= 6 s)"
