"""`bgc simulate --backend c`: the generated C integrated by SUNDIALS CVODE, by bgc's native
driver (the whole run in C) and through scikit-sundae, against the default backend on the
same scenarios."""
from __future__ import annotations

import importlib.util
import math
import shutil
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("cffi")

from bgc.cli import main as bgc_main  # noqa: E402
from bgc.results import read_results  # noqa: E402
from bgc.simulate import prepare, run_prepared  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
MODELS = ROOT / "models"
pytestmark = pytest.mark.skipif(shutil.which("cc") is None and shutil.which("gcc") is None,
                                reason="no C compiler")


def _signals(result):
    return {s.name: s.values for s in result.signals}


def _native_available() -> str | None:
    """None, or why the native driver cannot be built here."""
    from bgc.backends.native import NoSundials, driver_library
    try:
        driver_library()
        return None
    except NoSundials as exc:
        return str(exc).split("\n")[0]


@pytest.fixture(params=["native", "scikit-sundae"])
def integrator(request, monkeypatch):
    """Each test runs with both integrators of the C backend (CLI runs through $BGC_C_INTEGRATOR)."""
    if request.param == "native":
        why = _native_available()
        if why:
            pytest.skip(f"native CVODE driver not built: {why}")
    else:
        pytest.importorskip("sksundae")
    monkeypatch.setenv("BGC_C_INTEGRATOR", request.param)
    return request.param


def _both(scenario, cache, integrator="auto"):
    from bgc.backends.sundials import run_prepared_c
    ref, o1 = run_prepared(prepare(scenario))
    got, o2 = run_prepared_c(prepare(scenario), integrator=integrator)
    assert o1.status == o2.status == "success", (o1.message, o2.message)
    assert np.array_equal(ref.time, got.time)
    return ref, got


@pytest.fixture(scope="session")
def driver_builds(tmp_path_factory):
    """Where the native driver, once built, is kept across the tests' fresh caches."""
    return tmp_path_factory.mktemp("driver")


@pytest.fixture
def cache(tmp_path, monkeypatch, driver_builds):
    """A fresh bgc cache per test (the model's C and library are built in it), with the
    native driver built once per session copied in."""
    monkeypatch.setenv("BGC_CACHE_DIR", str(tmp_path / "cache"))
    (tmp_path / "cache" / "c").mkdir(parents=True)
    for so in driver_builds.glob("bgc_cvode_*.so"):
        shutil.copy(so, tmp_path / "cache" / "c" / so.name)
    yield tmp_path / "cache"
    for so in (tmp_path / "cache" / "c").glob("bgc_cvode_*.so"):
        if not (driver_builds / so.name).exists():
            shutil.copy(so, driver_builds / so.name)


def test_quarter_car_bump_agrees_with_the_default_backend(cache, integrator):
    """Both at the scenario's rtol 1e-8 (Radau vs CVODE BDF): every state and signal to
    1e-5 of its amplitude (measured 4e-7), and the energy audit closes (relative
    residual below 1e-5; Radau reaches 2e-11, BDF 2e-7)."""
    ref, got = _both(MODELS / "quarter_car_bump.yaml", cache, integrator)
    a, b = _signals(ref), _signals(got)
    assert set(a) == set(b)
    for name in a:
        if name == "audit.residual":
            continue
        scale = max(np.max(np.abs(a[name])), 1e-300)
        assert np.max(np.abs(b[name] - a[name])) <= 1e-5 * scale, name
    assert abs(got.energy_balance["relative_residual"]) < 1e-5
    assert got.provenance["backend"] == "c" and "CVODE" in got.provenance["solver"]
    assert ("native driver" in got.provenance["solver"]) == (integrator == "native")
    # the generated C and its library are cached by content hash
    assert len(list((cache / "c").glob("quarter_car_*.json"))) == 1
    assert len(list((cache / "c").glob("quarter_car_*.so"))) == 1


def test_abs_stop_with_sampled_controller_and_event(cache, integrator):
    """The 1 ms ABS controller (a bang-bang switch, so individual samples may decide
    differently within solver error: see tests/fmu) and the stop event: the stop time to
    1e-5 and the stopping distance to 1e-4 relative."""
    ref, got = _both(MODELS / "braking" / "abs_quarter_car_stop.yaml", cache, integrator)
    a, b = _signals(ref), _signals(got)
    assert b["stopped"][-1] == 1.0
    assert abs(b["t_stop"][-1] - a["t_stop"][-1]) <= 1e-5 * a["t_stop"][-1]
    assert abs(b["x_stop"][-1] - a["x_stop"][-1]) <= 1e-4 * a["x_stop"][-1]
    assert np.count_nonzero(np.diff(b["tau_b"])) > 20


def test_cli_backend_c_writes_results_and_partial_results_on_failure(tmp_path, cache, capsys, integrator):
    """dq/dt = exp(q)/r blows up at t = r = 1 s: exit code 4, partial results marked
    failed, the computed part equal to -ln(1 - t) (to 1e-3, as for the default backend)."""
    (tmp_path / "m.yaml").write_text("""\
bgc: 1
model: exp_spring
parameters:
  r: {value: 1.0, unit: N*s/m}
elements:
  spring: {type: C, effort: -exp(q)}
  j: {type: "1"}
  damper: {type: R, resistance: r}
bonds:
  - j -> spring
  - j -> damper
""", encoding="utf-8")
    sc = tmp_path / "s.yaml"
    sc.write_text("bgc: 1\nscenario: blowup\nmodel: m.yaml\ntime: {end: 2.0, dt: 0.001}\n", encoding="utf-8")
    out = tmp_path / "r.h5"
    rc = bgc_main(["simulate", str(sc), "--backend", "c", "-o", str(out)])
    err = capsys.readouterr().err
    assert rc == 4, err
    assert "partial results" in err and "spring.q" in err
    r = read_results(out)
    prov = r.provenance
    assert prov["success"] is False and prov["status"] == "failed" and prov["backend"] == "c"
    assert math.isfinite(prov["t_failed"]) and 0.9 < prov["t_failed"] <= 1.0 + 1e-3
    ok = r.time < 0.9
    np.testing.assert_allclose(r.signal("spring.q").values[ok], -np.log1p(-r.time[ok]), rtol=1e-3, atol=1e-9)


def test_backend_c_refuses_clearly_without_a_compiler(monkeypatch, cache, capsys):
    monkeypatch.setenv("PATH", "/nonexistent")
    monkeypatch.delenv("CC", raising=False)
    rc = bgc_main(["simulate", str(MODELS / "quarter_car_bump.yaml"), "--backend", "c", "-o", "/dev/null"])
    err = capsys.readouterr().err
    assert rc == 2 and "no C compiler" in err


def test_backend_c_refuses_clearly_without_cffi(monkeypatch, cache, capsys, tmp_path):
    # a plain install (`pip install -e '.[plot]'`) has no cffi: a usage error naming the extra,
    # not an ImportError after the build
    import sys
    monkeypatch.setitem(sys.modules, "cffi", None)
    rc = bgc_main(["simulate", str(MODELS / "quarter_car_bump.yaml"), "--backend", "c",
                   "-o", str(tmp_path / "r.h5")])
    err = capsys.readouterr().err
    assert rc == 2 and "needs cffi" in err and "bgc[c]" in err and "Traceback" not in err


def test_unknown_backend_is_a_usage_error(capsys):
    rc = bgc_main(["simulate", str(MODELS / "quarter_car_bump.yaml"), "--backend", "fortran"])
    assert rc == 2 and "--backend" in capsys.readouterr().err


def test_sparse_linear_solver_on_a_chain_agrees_with_the_default_backend(tmp_path, cache, monkeypatch, integrator):
    """35 mass-spring-damper cells (70 states; SPARSE_FROM lowered so that CVODE uses
    SuperLU_MT (scikit-sundae) or KLU (native) with the generated CSC Jacobian), with the energy
    audit (its two rows in the sparse pattern): states to 1e-5 of their
    amplitude (Radau and BDF at rtol 1e-9 each; the wave that reaches the far end of the
    chain is small, so 1e-6 runs differ by 1e-4 there) and a closing energy balance."""
    import sys
    sys.path.insert(0, str(ROOT / "bench"))
    from compile_scaling import chain_model
    from bgc.backends import native, sundials
    monkeypatch.setattr(sundials, "SPARSE_FROM", 60)
    monkeypatch.setattr(native, "SPARSE_FROM", 60)
    (tmp_path / "chain.yaml").write_text(chain_model(35), encoding="utf-8")
    sc = tmp_path / "s.yaml"
    sc.write_text("bgc: 1\nscenario: chain\nmodel: chain.yaml\n"
                  "inputs:\n  force: {type: step, at: 0.5, before: 0.0, after: 10.0}\n"
                  "time: {end: 3.0, dt: 0.01}\nsolver: {method: Radau, rtol: 1.0e-9, atol: 1.0e-12}\n"
                  "record: [states, energies, powers]\n", encoding="utf-8")
    ref, got = _both(sc, cache, integrator)
    if integrator == "native":
        from bgc.backends.native import driver_library
        assert ("KLU" in got.provenance["solver"]) == driver_library()[1]
    a, b = _signals(ref), _signals(got)
    states = [n for n in a if n.endswith(".p") or n.endswith(".q")]
    assert len(states) == 70 >= sundials.SPARSE_FROM
    for name in states:
        scale = max(np.max(np.abs(a[name])), 1e-300)
        assert np.max(np.abs(b[name] - a[name])) <= 1e-5 * scale, name
    assert abs(got.energy_balance["relative_residual"]) < 1e-6


SPRING = """\
bgc: 1
model: pushed_mass
parameters:
  m: {value: 2.0, unit: kg}
  k: {value: 50.0, unit: N/m}
  c: {value: 1.5, unit: N*s/m}
inputs:
  force: {unit: N}
elements:
  push: {type: Se, effort: force}
  j: {type: "1"}
  mass: {type: I, mass: m}
  spring: {type: C, stiffness: k}
  damper: {type: R, resistance: c}
bonds:
  - push -> j
  - j -> mass
  - j -> spring
  - j -> damper
"""


def _spring_scenario(tmp_path, force: str, end: float = 4.0, name: str = "s.yaml") -> Path:
    (tmp_path / "m.yaml").write_text(SPRING, encoding="utf-8")
    sc = tmp_path / name
    sc.write_text(f"bgc: 1\nscenario: pushed\nmodel: m.yaml\ninputs:\n  force: {force}\n"
                  f"time: {{end: {end}, dt: 0.01}}\nsolver: {{method: Radau, rtol: 1.0e-9, atol: 1.0e-12}}\n"
                  "record: [states, energies, powers, inputs]\n", encoding="utf-8")
    return sc


@pytest.mark.parametrize("force", [
    "{type: step, at: 0.5, before: 1.0, after: -2.0}",
    "{type: ramp, start: 0.2, stop: 1.7, initial: 0.5, slope: 3.0}",
    "{type: sine, start: 0.3, offset: 0.1, amplitude: 2.0, frequency: 1.5, phase: 0.4}",
    "{type: pulse, start: 0.25, width: 0.3, period: 0.8, base: -0.5, amplitude: 2.0}",
    "{type: table, time: [0.0, 0.5, 1.0, 3.0], value: [0.0, 2.0, -1.0, 0.5]}",
    "{type: table, csv: road.csv, time_column: s, value_column: v}",
    "'2*sin(3*t) + t**2/10'",
    "{type: expression, expr: 'max(0, 1 - abs(t - 2)) * exp(-t/5)'}",
    "'python: 2*sin(3*t)'",
])
def test_native_inputs_agree_with_the_default_backend(tmp_path, cache, monkeypatch, force):
    """Every input kind: the driver evaluates step, ramp, sine, pulse and inline tables in C,
    expressions compiled to C (or, 'python:' here, by calling back into Python); equal to bgc's
    own signal at 500 points to 1e-13 relative (the same formulas in another order, libm's
    sin against Python's); the states agree with the default backend to 1e-6 of their
    amplitude (both at rtol 1e-9: measured 1e-8)."""
    if _native_available():
        pytest.skip(_native_available())
    from bgc.backends import native
    from bgc.backends.c_build import build_library
    from bgc.backends.c_cache import load_generated_c
    from bgc.backends.sundials import run_prepared_c
    callback = "python: " in force
    if callback:
        force = force.replace("python: ", "")
        monkeypatch.setattr(native.NativeRun, "_compile_inputs", False)
    rng = np.random.default_rng(7)
    times = np.cumsum(rng.uniform(0.005, 0.02, 400))   # 400 rows: no breakpoints (bgc's limit is 200)
    (tmp_path / "road.csv").write_text("s,v\n" + "".join(f"{a:.17g},{b:.17g}\n" for a, b in
                                                         zip(times, rng.normal(size=400))), encoding="utf-8")
    sc = _spring_scenario(tmp_path, force)
    prep = prepare(sc)
    gc = load_generated_c(prep.model_path, prep.model_sha256)
    nr = native.NativeRun(gc, build_library(gc), prep, None, False, 1e-6, 1e-9, None, prep.t_eval, ())
    expression = force.startswith("'") or "expression" in force
    kind = "callback" if callback else "compiled" if expression else force.split(",")[0].split()[-1]
    assert nr.input_kinds == [native.KINDS[kind]]
    sig = prep.inputs[0]
    for t in np.linspace(-0.5, 5.0, 500):
        a, b = nr.lib.bgc_input_value(nr.r, 0, t), sig.scalar(t)
        assert abs(a - b) <= 1e-13 * max(1.0, abs(b)), t
    ref, _ = run_prepared(prepare(sc))
    got, out = run_prepared_c(prepare(sc), integrator="native")
    assert out.status == "success", out.message
    a, b = _signals(ref), _signals(got)
    for name in ("mass.p", "spring.q"):
        assert np.max(np.abs(b[name] - a[name])) <= 1e-6 * np.max(np.abs(a[name])), name
    assert abs(got.energy_balance["relative_residual"]) < 1e-6


def test_native_timeout_keeps_the_partial_results(tmp_path, cache, capsys, integrator):
    """--timeout: the deadline is checked inside the driver; the run ends with exit code 4
    and results marked 'timeout'."""
    sc = _spring_scenario(tmp_path, "1.0", end=50.0)
    out = tmp_path / "r.h5"
    rc = bgc_main(["simulate", str(sc), "--backend", "c", "--timeout", "1e-9", "-o", str(out)])
    err = capsys.readouterr().err
    assert rc == 4, err
    assert "timeout" in err
    prov = read_results(out).provenance
    assert prov["status"] == "timeout" and prov["success"] is False


def test_native_sigint_inside_the_driver_interrupts_the_run(tmp_path, cache):
    """SIGINT while the driver has it (the test hook sends it to the process once the driver
    is set up): the driver stops at its next step, the run is marked interrupted (exit 130).
    In a child process, as a user's Ctrl-C would be."""
    import os
    import subprocess
    import sys
    if _native_available():
        pytest.skip(_native_available())
    sc = _spring_scenario(tmp_path, "1.0", end=50.0)
    out = tmp_path / "r.h5"
    env = dict(os.environ, BGC_C_INTEGRATOR="native", BGC_TEST_HOOK="native:interrupt",
               BGC_CACHE_DIR=str(cache), PYTHONPATH=str(ROOT))
    r = subprocess.run([sys.executable, "-m", "bgc", "simulate", str(sc), "--backend", "c", "-o", str(out)],
                       capture_output=True, text=True, env=env, timeout=300)
    assert r.returncode == 130, r.stderr
    assert "interrupted" in r.stderr
    prov = read_results(out).provenance
    assert prov["status"] == "interrupted" and prov["success"] is False


def test_native_progress_reports_do_not_change_the_result(tmp_path, cache):
    """With a progress callback the driver returns to Python every 1 % of the span (and
    continues CVODE where it was, no restart): the same points, to rounding."""
    if _native_available():
        pytest.skip(_native_available())
    from bgc.backends.sundials import run_prepared_c
    sc = _spring_scenario(tmp_path, "{type: step, at: 0.5, before: 1.0, after: -2.0}")
    seen = []
    quiet, o1 = run_prepared_c(prepare(sc), integrator="native")
    shown, o2 = run_prepared_c(prepare(sc), progress=seen.append, integrator="native")
    assert o1.status == o2.status == "success"
    assert len(seen) >= 50 and seen == sorted(seen) and seen[-1] == pytest.approx(4.0)
    assert o2.solvers == o1.solvers
    a, b = _signals(quiet), _signals(shown)
    for name in ("mass.p", "spring.q"):
        np.testing.assert_allclose(b[name], a[name], rtol=0, atol=1e-12 * np.max(np.abs(a[name])))


def test_without_sundials_the_c_backend_falls_back_to_scikit_sundae(tmp_path, cache, capsys, monkeypatch):
    """SUNDIALS' libraries missing (here: a library name no system has): the driver cannot be
    built; `auto` says so once on stderr and runs CVODE through scikit-sundae, `native` refuses
    with a usage error naming libsundials-dev."""
    pytest.importorskip("sksundae")
    from bgc.backends import native
    from bgc.backends.sundials import run_prepared_c
    from bgc.errors import UsageError
    monkeypatch.setattr(native, "LIBS", ("-lbgc_no_such_sundials",))
    sc = _spring_scenario(tmp_path, "1.0", end=1.0)
    got, out = run_prepared_c(prepare(sc), integrator="auto")
    assert out.status == "success" and "scikit-sundae" in got.provenance["solver"]
    assert "libsundials-dev" in capsys.readouterr().err
    with pytest.raises(UsageError, match="libsundials-dev"):
        run_prepared_c(prepare(sc), integrator="native")


SAMPLED = """\
bgc: 1
model: sampled_mass
parameters:
  m: {value: 2.0, unit: kg}
  k: {value: 50.0, unit: N/m}
  c: {value: 1.5, unit: N*s/m}
discrete:
  f_cmd: {initial: 1.0, unit: N}
controllers:
  ctl:
    period: 0.001
    update:
      f_cmd: "{law}"
elements:
  push: {type: MSe, effort: f_cmd}
  j: {type: "1"}
  mass: {type: I, mass: m}
  spring: {type: C, stiffness: k}
  damper: {type: R, resistance: c}
bonds:
  - push -> j
  - j -> mass
  - j -> spring
  - j -> damper
"""


@pytest.mark.parametrize("law, changes", [("f_cmd", False), ("1 - 20*spring.q", True)])
def test_native_controller_samples_in_c(tmp_path, cache, law, changes):
    """A 1 ms controller run in C. One that holds its value: no restart at all and far fewer
    steps than samples (the steps pass over the samples, the controller reads the
    interpolated state). One whose output changes at every sample: a restart at each of the
    2000 samples; states and commanded force agree with the default backend (both at rtol
    1e-9) to 1e-5 of their amplitude: measured 2.2e-6, CVODE's own error after restarting at
    order 1 at every sample (Radau's is 2e-13 against a run at 1e-12), and with CVODE through
    scikit-sundae, which restarts at the same samples, to 1e-9."""
    if _native_available():
        pytest.skip(_native_available())
    from bgc.backends.sundials import run_prepared_c
    (tmp_path / "m.yaml").write_text(SAMPLED.replace("{law}", law), encoding="utf-8")
    sc = tmp_path / "s.yaml"
    sc.write_text("bgc: 1\nscenario: sampled\nmodel: m.yaml\ntime: {end: 2.0, dt: 0.01}\n"
                  "solver: {method: Radau, rtol: 1.0e-9, atol: 1.0e-12}\nrecord: [states, discrete]\n",
                  encoding="utf-8")
    ref, _ = run_prepared(prepare(sc))
    got, out = run_prepared_c(prepare(sc), integrator="native")
    assert out.status == "success", out.message
    if changes:
        assert out.solvers == 1 + 2000
    else:
        assert out.solvers == 1 and out.steps < 2000 / 2
    a, b = _signals(ref), _signals(got)
    for name in ("mass.p", "spring.q", "f_cmd"):
        assert np.max(np.abs(b[name] - a[name])) <= 1e-5 * max(np.max(np.abs(a[name])), 1e-300), name
    if changes and importlib.util.find_spec("sksundae"):
        other, _ = run_prepared_c(prepare(sc), integrator="scikit-sundae")
        c = _signals(other)
        for name in ("mass.p", "spring.q", "f_cmd"):
            assert np.max(np.abs(b[name] - c[name])) <= 1e-9 * np.max(np.abs(c[name])), name


def test_native_driver_compiles_warning_free_under_strict_flags(tmp_path):
    """cvode_driver.c under -std=c99 -Wall -Wextra -Werror (with and without KLU), with each
    compiler on PATH: the flags bgc's generated C meets."""
    if _native_available():
        pytest.skip(_native_available())
    from bgc.backends import native
    from bgc.backends.c_build import STRICT, compile_shared
    sources = {"cvode_driver.c": native.SOURCE.read_text(encoding="utf-8"),
               "cvode_driver.h": native.HEADER.read_text(encoding="utf-8")}
    klu = native.driver_library()[1]
    compilers = [c for c in ("gcc", "clang") if shutil.which(c)] or [shutil.which("cc")]
    for cc in compilers:
        for with_klu in sorted({False, klu}):
            flags = (*STRICT, *native.SUNDIALS_INCLUDE) + (("-DBGC_WITH_KLU",) if with_klu else ())
            libs = native.LIBS + (native.KLU_LIBS if with_klu else ()) + ("-lm",)
            compile_shared(sources, tmp_path / f"driver_{cc}_{with_klu}.so", cc, flags, libs)
            assert (tmp_path / f"driver_{cc}_{with_klu}.so").stat().st_size > 0


def test_a_failed_driver_build_is_remembered_across_processes(tmp_path, monkeypatch):
    """SUNDIALS missing (here: a fake include path that holds no header, and a library no
    system has): the first attempt runs the compiler twice (with KLU, then without) and fails;
    a later process (here: the in-process caches cleared) reads the remembered failure without
    running the compiler; once a header appears (header presence is part of the key) the
    build is tried again."""
    from bgc.backends import c_build, native
    monkeypatch.setenv("BGC_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("CPATH", raising=False)
    monkeypatch.delenv("C_INCLUDE_PATH", raising=False)
    monkeypatch.setattr(native, "LIBS", ("-lbgc_no_such_sundials",))
    include = tmp_path / "include"
    monkeypatch.setattr(native, "INCLUDE_DIRS", (str(include),))
    runs = []
    real = c_build.compile_shared

    def counting(sources, output, *args, **kwargs):
        runs.append(output)
        return real(sources, output, *args, **kwargs)
    monkeypatch.setattr(c_build, "compile_shared", counting)

    def new_process():
        native._found.clear()
        native._driver_library.cache_clear()

    new_process()
    with pytest.raises(native.NoSundials, match="libsundials-dev"):
        native.driver_library()
    assert len(runs) == 2
    new_process()
    with pytest.raises(native.NoSundials, match="libsundials-dev") as kept:
        native.driver_library()
    assert len(runs) == 2 and "remembered" in str(kept.value)
    (include / "cvode").mkdir(parents=True)
    (include / "cvode" / "cvode.h").write_text("/* installed */\n", encoding="utf-8")
    new_process()
    with pytest.raises(native.NoSundials):
        native.driver_library()
    assert len(runs) == 4
    new_process()


def test_native_klu_keeps_its_analysis_across_restarts(tmp_path, cache, monkeypatch):
    """A chain on KLU (SPARSE_FROM lowered) pushed by a force pulse train from 0.5 s: the run
    restarts CVODE at each edge, yet KLU analyses the pattern once per run (before: once per
    restart, as CVodeReInit made SUNDIALS re-initialise the solver)."""
    if _native_available():
        pytest.skip(_native_available())
    import sys
    sys.path.insert(0, str(ROOT / "bench"))
    from compile_scaling import chain_model
    from bgc.backends import native
    from bgc.backends.sundials import run_prepared_c
    if not native.driver_library()[1]:
        pytest.skip("the driver was built without KLU (no SuiteSparse headers)")
    monkeypatch.setattr(native, "SPARSE_FROM", 10)
    (tmp_path / "chain.yaml").write_text(chain_model(10), encoding="utf-8")
    sc = tmp_path / "s.yaml"
    sc.write_text("bgc: 1\nscenario: chain\nmodel: chain.yaml\ninputs:\n  force: {type: pulse, "
                  "start: 0.5, width: 0.25, period: 0.5, base: 0.0, amplitude: 1.0}\n"
                  "time: {end: 2.0, dt: 0.01}\nsolver: {method: Radau, rtol: 1.0e-8, atol: 1.0e-10}\n"
                  "record: [states]\n", encoding="utf-8")
    run_prepared_c(prepare(sc), integrator="native")   # builds the model's library
    import cffi
    ffi = cffi.FFI()
    ffi.cdef("long long bgc_klu_analyses(void);")
    driver = ffi.dlopen(str(native.driver_library()[0]))   # the handle the runs use (same path)
    before = driver.bgc_klu_analyses()
    got, out = run_prepared_c(prepare(sc), integrator="native")
    assert out.status == "success" and "KLU" in got.provenance["solver"]
    assert out.solvers >= 4
    assert driver.bgc_klu_analyses() - before == 1
    # refactoring with the kept analysis changes nothing beyond the solver's own error: the
    # states agree with the default backend (Radau and BDF at rtol 1e-8) to 1e-5 of amplitude
    ref, _ = run_prepared(prepare(sc))
    a, b = _signals(ref), _signals(got)
    for name in a:
        assert np.max(np.abs(b[name] - a[name])) <= 1e-5 * max(np.max(np.abs(a[name])), 1e-300), name


def _captured_grid(monkeypatch):
    """The GridModule of the next native runs (bgc.backends.native_grid), as a list."""
    from bgc.backends import native
    seen, real = [], native.grid_module

    def capture(*args):
        seen.append(real(*args))
        return seen[-1]
    monkeypatch.setattr(native, "grid_module", capture)
    return seen


def test_native_recorded_variables_over_the_grid_in_c_equal_the_python_module(tmp_path, cache, monkeypatch):
    """Signals, energies and powers of a native run are evaluated by the generated C over the
    output grid; recomputed by the Python module from the run's own states and inputs they agree
    to 1e-12 of each signal's scale (the same expressions, rounded in another order)."""
    if _native_available():
        pytest.skip(_native_available())
    from bgc.backends import native_grid
    from bgc.backends.sundials import run_prepared_c
    monkeypatch.setattr(native_grid, "_verdicts", {})
    seen = _captured_grid(monkeypatch)
    prep = prepare(MODELS / "quarter_car_bump.yaml", t_end=2.0)
    got, out = run_prepared_c(prep, integrator="native")
    assert out.status == "success"
    assert seen and seen[0].used_c == {"signals": True, "energies": True, "powers": True}
    mod, T = prep.module, got.time
    sig = _signals(got)
    X = np.array([sig[s] for s in mod.STATES])
    U = np.array([s.value(T) for s in prep.inputs]).reshape(len(prep.inputs), len(T))
    want = {**mod.signals(T, X, U, prep.params),
            **{f"energy.{k}": v for k, v in mod.energies(T, X, U, prep.params).items()},
            **{f"power.{k}": v for k, v in mod.powers(T, X, U, prep.params).items()}}
    compared = 0
    for name, values in sig.items():
        if name in want and name not in mod.STATES:
            w = np.broadcast_to(np.asarray(want[name], float), T.shape)
            assert np.max(np.abs(values - w)) <= 1e-12 * max(np.max(np.abs(w)), 1e-300), name
            compared += 1
    assert compared >= 10


def test_native_grid_falls_back_to_python_where_c_disagrees(tmp_path, cache, monkeypatch):
    """Where C's values differ from Python's at the probe points (here: C's made 1 % off), the
    Python module computes that function over the grid: the results are the default backend's
    functions of the same states."""
    if _native_available():
        pytest.skip(_native_available())
    from bgc.backends import native_grid
    from bgc.backends.sundials import run_prepared_c
    monkeypatch.setattr(native_grid, "_verdicts", {})
    real = native_grid.GridModule._eval
    monkeypatch.setattr(native_grid.GridModule, "_eval", lambda self, *a: None if (v := real(self, *a)) is None
                        else v * 1.01)
    seen = _captured_grid(monkeypatch)
    sc = _spring_scenario(tmp_path, "1.0", end=1.0)
    got, out = run_prepared_c(prepare(sc), integrator="native")
    assert out.status == "success" and seen and seen[0].used_c == {}
    prep = prepare(sc)
    sig = _signals(got)
    X = np.array([sig[s] for s in prep.module.STATES])
    U = np.array([s.value(got.time) for s in prep.inputs]).reshape(len(prep.inputs), len(got.time))
    for k, v in prep.module.energies(got.time, X, U, prep.params).items():
        np.testing.assert_array_equal(sig[f"energy.{k}"], np.broadcast_to(v, got.time.shape))
