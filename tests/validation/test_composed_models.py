"""Library submodels (models/lib/) reused in vehicle models written for these tests
(tests/validation/composed/) and in models/braking/abs_quarter_car_lib.yaml, checked
against closed forms and against the flat, hand-written model of the same vehicle.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from scipy.linalg import expm

from bgc.api import check
from bgc.codegen.cache import load_generated
from bgc.results import read_results
from bgc.simulate import simulate

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
COMPOSED = HERE / "composed"
LIB = ROOT / "models" / "lib"


def _run(tmp_path, model: Path, body: str):
    sc = tmp_path / f"{model.stem}_run.yaml"
    rel = Path(*([".."] * 0)) / model
    sc.write_text(f"bgc: 1\nscenario: {model.stem}_run\nmodel: {rel.as_posix()}\n{body}", encoding="utf-8")
    _, path = simulate(sc, output=tmp_path / f"{model.stem}.h5")
    return read_results(path)


def test_every_library_submodel_checks_on_its_own():
    reports = check(LIB)
    assert len(reports) >= 7
    for r in reports:
        assert r.valid, [d.headline() for d in r.errors]
        if r.graph.interface or r.graph.elements:
            # power submodels declare their ports; the signal-only controller has none
            assert r.graph.interface, r.file
            assert any(d.code == "BGC704" for d in r.diagnostics)


def test_quarter_vehicle_coast_down_matches_closed_form(tmp_path, bgc_cache):
    # m dv/dt = -c v^2  =>  v(t) = v0 / (1 + c v0 t / m)
    m, c, v0 = 40.0 + 1200.0 / 4, 0.1, 30.0
    r = _run(tmp_path, COMPOSED / "coast_down.yaml",
             f"initial: {{car.body.p: {m * v0}}}\ntime: {{end: 20, dt: 0.5}}\n"
             "solver: {method: DOP853, rtol: 1.0e-10, atol: 1.0e-10}\n")
    t, v = r.time, r.signal("car.body.f").values
    exact = v0 / (1 + c * v0 * t / m)
    # tolerance: the solver's rtol 1e-10 on a smooth 20 s run; measured ~1e-12 relative
    assert np.max(np.abs(v - exact) / exact) < 1e-8


def test_generator_charging_battery_matches_linear_circuit(tmp_path, bgc_cache):
    # series circuit: emf K w drives Ra + Ri, La into the cell (V_0 + q/C_b):
    #   La di/dt = K w - (Ra + Ri) i - (V_0 + q/C_b),  dq/dt = i
    K, Ra, La, w = 0.7, 0.05, 0.002, 500.0
    V0, Cb, Ri, Qmax, soc0 = 300.0, 780.0, 0.1, 23400.0, 0.6
    r = _run(tmp_path, COMPOSED / "generator_charging.yaml",
             "time: {end: 0.2, dt: 0.002}\nsolver: {method: Radau, rtol: 1.0e-10, atol: 1.0e-12}\n"
             "record: [states, signals, flows, efforts]\n")
    t = r.time
    A = np.array([[-(Ra + Ri) / La, -1 / (La * Cb)], [1.0, 0.0]])
    b = np.array([(K * w - V0) / La, 0.0])
    # x(t) = A^-1 (e^{At} - I) b for x(0) = 0
    xs = np.array([np.linalg.solve(A, (expm(A * tk) - np.eye(2)) @ b) for tk in t])
    i_bgc = -r.signal("gen.l_a.p").values / La  # motoring current; charging is its opposite
    q_bgc = r.signal("pack.cell.q").values
    # tolerances: rtol 1e-10 of a 333 A current and 50 C of charge
    assert np.max(np.abs(i_bgc - xs[:, 0])) < 1e-6 * 333
    assert np.max(np.abs(q_bgc - xs[:, 1])) < 1e-6 * 50
    soc = r.signal("pack.soc").values
    assert soc[0] == pytest.approx(soc0) and soc[-1] == pytest.approx(soc0 + xs[-1, 1] / Qmax, rel=1e-9)
    assert soc[-1] > soc[0]  # generating charges the battery


def test_cvt_ratio_and_limits(tmp_path, bgc_cache):
    mod, _, _ = load_generated(COMPOSED / "cvt_ratio.yaml")
    p = np.array(mod.PARAMETER_DEFAULTS, dtype=float)
    for i_cmd, applied in ((1.0, 1.0), (2.0, 2.0), (3.0, 2.47), (0.1, 0.58)):
        sig = mod.signals(0.0, np.zeros((0, 1)), np.array([[i_cmd]]), p)
        f_out = float(np.ravel(sig["load.f"])[0])
        e_in = float(np.ravel(sig["w_in.e"])[0])
        assert f_out == pytest.approx(100 * applied, rel=1e-12)
        # lossless: e_in f_in = e_out f_out with e_out = 0.2 f_out
        assert e_in * 100 == pytest.approx(0.2 * f_out ** 2, rel=1e-12)


def _flat_and_lib():
    flat, _, _ = load_generated(ROOT / "models" / "braking" / "abs_quarter_car.yaml")
    lib, _, _ = load_generated(ROOT / "models" / "braking" / "abs_quarter_car_lib.yaml")
    return flat, lib


STATE_MAP = {"body.p": "car.body.p", "wheel.p": "front.wheel.p", "body.q": "car.body.q"}
PARAM_MAP = {"m_w": "car.m_w", "m_c": "car.m_c", "g": "car.g", "c_aero": "car.c_aero", "J_w": "front.J_w",
             "r_w": "front.r_w", "C1": "front.C1", "C2": "front.C2", "C3": "front.C3", "C4": "front.C4",
             "v_eps": "front.v_eps", "w_eps": "brake.w_eps", "tau_max": "ecu.tau_max",
             "sigma_low": "ecu.sigma_low", "sigma_high": "ecu.sigma_high", "v_stop": "v_stop"}


def test_library_abs_quarter_car_has_the_flat_models_equations(bgc_cache):
    """Same state equations as the hand-written flat model at 500 random braking states."""
    flat, lib = _flat_and_lib()
    pf = dict(zip(flat.PARAMETERS, flat.PARAMETER_DEFAULTS))
    pl = dict(zip(lib.PARAMETERS, lib.PARAMETER_DEFAULTS))
    for k, v in PARAM_MAP.items():
        assert pf[k] == pl[v], k  # the two files carry the same data
    rng = np.random.default_rng(6)
    pfa = np.array(flat.PARAMETER_DEFAULTS, float)
    pla = np.array(lib.PARAMETER_DEFAULTS, float)
    m = pf["m_w"] + pf["m_c"] / 4
    worst = 0.0
    for _ in range(500):
        v = rng.uniform(0.6, 40.0)                  # above v_eps: both slips are Eq. 6.72
        w = v / pf["r_w"] * rng.uniform(0.0, 1.0)   # braking: r w <= v
        tau = rng.uniform(0, 1500)
        xs = {"body.p": m * v, "wheel.p": pf["J_w"] * w, "body.q": rng.uniform(0, 50)}
        xf = np.array([xs[s] for s in flat.STATES])
        xl = np.array([xs[k] for s in lib.STATES for k, v2 in STATE_MAP.items() if v2 == s])
        uf = np.array([{"tau_b": tau}.get(d, 0.0) for d in flat.DISCRETE])
        ul = np.array([{"ecu.tau_b": tau}.get(d, 0.0) for d in lib.DISCRETE])
        df = dict(zip(flat.STATES, flat.rhs(0.0, xf, uf, pfa)))
        dl = dict(zip(lib.STATES, lib.rhs(0.0, xl, ul, pla)))
        for s, s2 in STATE_MAP.items():
            scale = max(1.0, abs(df[s]))
            worst = max(worst, abs(df[s] - dl[s2]) / scale)
    # the same arithmetic in another order: rounding level
    assert worst < 1e-12, worst


def test_library_abs_stop_matches_flat_stop(run_scenario):
    flat = run_scenario("braking/abs_quarter_car_stop.yaml")
    lib = run_scenario("braking/abs_quarter_car_lib_stop.yaml")
    t_f, x_f = flat.signal("t_stop").values[-1], flat.signal("x_stop").values[-1]
    t_l, x_l = lib.signal("t_stop").values[-1], lib.signal("x_stop").values[-1]
    # the bang-bang controller turns rounding-level differences into a switching instant
    # one sample (1 ms) apart now and then; the stop itself agrees to 1e-4 relative
    # (measured: 4e-8 s in time, 0.5 mm in 33.75 m)
    assert t_l == pytest.approx(t_f, rel=1e-4)
    assert x_l == pytest.approx(x_f, rel=1e-4)
    assert 2.3 < t_l < 2.6 and 33 < x_l < 34.5


def test_four_wheel_car_with_equal_corners_is_four_quarter_cars(bgc_cache):
    """abs_four_wheel.yaml (13 instances, 4 definitions) with front_share = 0.5: every corner
    is the flat quarter car, so d(car.body.p) = 4 d(body.p) and each wheel = the wheel."""
    flat, _, _ = load_generated(ROOT / "models" / "braking" / "abs_quarter_car.yaml")
    four, _, _ = load_generated(ROOT / "models" / "braking" / "abs_four_wheel.yaml")
    pfa = np.array(flat.PARAMETER_DEFAULTS, float)
    p4 = np.array(four.PARAMETER_DEFAULTS, float)
    pf = dict(zip(flat.PARAMETERS, flat.PARAMETER_DEFAULTS))
    m = pf["m_w"] + pf["m_c"] / 4
    rng = np.random.default_rng(4)
    worst = 0.0
    corners = ("fl", "fr", "rl", "rr")
    for _ in range(300):
        v = rng.uniform(0.6, 40.0)
        w = v / pf["r_w"] * rng.uniform(0.0, 1.0)
        tau = rng.uniform(0, 1500)
        x4 = {"car.body.p": 4 * m * v, "car.body.q": 10.0, **{f"{c}.wheel.p": pf["J_w"] * w for c in corners}}
        xf = np.array([{"body.p": m * v, "wheel.p": pf["J_w"] * w, "body.q": 10.0}[s] for s in flat.STATES])
        uf = np.array([{"tau_b": tau}.get(d, 0.0) for d in flat.DISCRETE])
        u4 = np.array([tau if d.endswith(".tau_b") else 0.0 for d in four.DISCRETE])
        df = dict(zip(flat.STATES, flat.rhs(0.0, xf, uf, pfa)))
        d4 = dict(zip(four.STATES, four.rhs(0.0, np.array([x4[s] for s in four.STATES]), u4, p4)))
        worst = max(worst, abs(d4["car.body.p"] - 4 * df["body.p"]) / max(1.0, abs(4 * df["body.p"])))
        for c in corners:
            worst = max(worst, abs(d4[f"{c}.wheel.p"] - df["wheel.p"]) / max(1.0, abs(df["wheel.p"])))
    assert worst < 1e-12, worst


def test_four_wheel_stop_and_its_energy(run_scenario):
    r = run_scenario("braking/abs_four_wheel_stop.yaml")
    t_stop, x_stop = r.signal("t_stop").values[-1], r.signal("x_stop").values[-1]
    # the quarter car stops in 2.438 s and 33.75 m (test_abs_hysteresis.py); 1e-3: the ABS
    # switching instants may differ by a sample between the two models
    # regression values: measured in bgc's own run and pinned so that a change shows; they validate nothing (the independent checks are the other assertions)
    assert t_stop == pytest.approx(2.4382, rel=1e-3) and x_stop == pytest.approx(33.753, rel=1e-3)
    # kinetic energy at the start = dissipated in tyres, brakes and drag (+ the audit residual)
    m, J, v0 = 4 * (40 + 300), 1.2, 100 / 3.6
    ke0 = 0.5 * m * v0 ** 2 + 4 * 0.5 * J * (v0 / 0.3) ** 2
    # the audit integrates the tyre, brake and drag losses with the states; the stop event
    # takes away the kinetic energy left at v_stop = 0.1 m/s: 6.8 J in the body and at most
    # 4 * 1/2 J (v_stop/r)^2 = 0.27 J in the wheels
    dissipated = r.signal("audit.dissipated").values[-1]
    assert dissipated == pytest.approx(ke0 - 0.5 * m * 0.1 ** 2, abs=0.3)   # measured: 0.002 J
    assert {f"power.{c}.tyre" for c in ("fl", "fr", "rl", "rr")} <= set(r.names())
