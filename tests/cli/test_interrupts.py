"""Ctrl-C, timeouts, output paths and stale temporaries of `bgc simulate`, in real processes.

SIGINT must end every run with exit 130 and a results file marked unsuccessful, wherever it
lands. `BGC_TEST_HOOK=phase:action` (bgc/interrupts.py) makes the run send SIGINT to itself
at a named phase (`interrupt`), send it and swallow the KeyboardInterrupt as a careless
callee would (`swallow`), or wait there (`pause`) for the test to send a real SIGINT.
The model is a bouncing ball (one bounce at t = 0.4515 s within the 1 s run, so one solver
restart after an event) with a controller sampling a clock every 10 ms.
"""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from bgc.cli import main
from bgc.results import read_results, write_results

ROOT = Path(__file__).resolve().parents[2]

BALL = """\
bgc: 1
model: ball
parameters:
  m:   {value: 0.5, unit: kg, description: mass}
  g_n: {value: 9.81, unit: m/s^2, description: gravity}
  e_r: {value: 0.8, unit: "1", description: restitution}
elements:
  weight: {type: Se, effort: -m*g_n}
  j:      {type: "1"}
  ball:   {type: I, mass: m}
bonds: [weight -> j, j -> ball]
signals:
  clock: {type: integrator, input: 1}
discrete:
  n: 0
  held: 0
controllers:
  sampler: {period: 0.01, update: {held: clock}}
events:
  bounce: {when: ball.q, direction: falling, set: {ball.p: "-e_r*ball.p", n: "n + 1"}}
"""

RUN = """\
bgc: 1
scenario: ball_drop
model: ball.yaml
initial: {{ball.q: {height}, ball.p: 0}}
time: {{end: {end}, {grid}}}
solver: {{max_step: {max_step}}}
record: [states, discrete, energies, powers]
"""


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    d = tmp_path_factory.mktemp("interrupts")
    (d / "ball.yaml").write_text(BALL, encoding="utf-8")
    (d / "ball_run.yaml").write_text(RUN.format(end=1.0, grid="dt: 0.001", max_step=0.1, height=1.0), encoding="utf-8")
    # does not end within a test: 1e4 s at steps of at most 1 ms (1e7 steps, no bounce from
    # 1e12 m; an output grid of 11 points)
    (d / "endless_run.yaml").write_text(RUN.format(end=1.0e4, grid="points: 11", max_step=0.001, height=1.0e12),
                                        encoding="utf-8")
    (d / "cache").mkdir()
    rc = subprocess.run([sys.executable, "-m", "bgc", "simulate", str(d / "ball_run.yaml"), "-q",
                         "-o", str(d / "warm.h5")], env=env(d), capture_output=True, text=True)
    assert rc.returncode == 0, rc.stderr  # also fills the cache: later runs skip compiling
    return d


def env(d: Path, hook: str | None = None, marker: Path | None = None) -> dict:
    e = dict(os.environ, PYTHONPATH=str(ROOT), BGC_CACHE_DIR=str(d / "cache"))
    e.pop("BGC_TEST_HOOK", None)
    if hook:
        e["BGC_TEST_HOOK"] = hook
    if marker:
        e["BGC_TEST_HOOK_FILE"] = str(marker)
    return e


def simulate(d: Path, out: Path, hook=None, scenario="ball_run.yaml", extra=()):
    return subprocess.run([sys.executable, "-m", "bgc", "simulate", str(d / scenario), "-q", "-o", str(out), *extra],
                          env=env(d, hook), capture_output=True, text=True, timeout=300)


def assert_marked_interrupted(proc, out: Path):
    assert proc.returncode == 130, proc.stderr
    assert "Traceback" not in proc.stderr
    assert "interrupted" in proc.stderr
    r = read_results(out)
    assert r.provenance["success"] is False and r.provenance["status"] == "interrupted", r.provenance
    assert "interrupted by the user" in r.provenance["message"]
    return r


@pytest.mark.parametrize("phase, complete", [
    ("startup", None),        # reading the scenario and compiling the model: an empty result
    ("schedule", False),      # scheduling the controller samples
    ("start", False),         # building the first solver
    ("step", False),          # during integration
    ("restart", False),       # building a new solver after the bounce
    ("signals", True),        # the solver had finished: a complete result, marked
    ("write", True),
])
def test_sigint_in_every_phase_keeps_a_marked_result(folder, phase, complete):
    out = folder / f"{phase}.h5"
    r = assert_marked_interrupted(simulate(folder, out, f"{phase}:interrupt"), out)
    if complete is None:
        assert len(r.time) == 0 and "start-up" in r.provenance["message"]
    elif complete:
        assert r.time[-1] == 1.0 and len(r.signals) > 0
    else:
        assert len(r.time) < 1001 and r.names()  # partial, with its signals
    if phase == "restart":
        assert r.time[-1] == pytest.approx(0.4515, abs=1e-3)  # stopped at the bounce's restart


def test_a_swallowed_keyboard_interrupt_still_ends_the_run(folder):
    """A KeyboardInterrupt caught by code the run calls (a finaliser, a broad except) is not
    lost: the handler's flag ends the run at the next step."""
    out = folder / "swallowed.h5"
    r = assert_marked_interrupted(simulate(folder, out, "step:swallow"), out)
    assert r.time[-1] < 1.0


def send_sigint_when(marker: Path, proc: subprocess.Popen) -> tuple[str, str]:
    for _ in range(6000):  # the run writes the marker when it reaches the paused phase
        if marker.exists() or proc.poll() is not None:
            break
        time.sleep(0.01)
    assert marker.exists(), proc.communicate()
    proc.send_signal(signal.SIGINT)
    return proc.communicate(timeout=120)


@pytest.mark.parametrize("phase", ["restart", "write"])
def test_a_real_sigint_from_outside(folder, phase):
    out, marker = folder / f"real_{phase}.h5", folder / f"marker_{phase}"
    proc = subprocess.Popen([sys.executable, "-m", "bgc", "simulate", str(folder / "ball_run.yaml"), "-q",
                             "-o", str(out)], env=env(folder, f"{phase}:pause", marker),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    _, err = send_sigint_when(marker, proc)
    assert proc.returncode == 130, err
    r = read_results(out)
    assert r.provenance["status"] == "interrupted"
    assert (r.time[-1] < 1.0) if phase == "restart" else (r.time[-1] == 1.0)


def test_a_timed_sigint_during_a_run(folder):
    """A SIGINT at an arbitrary moment of a run that would never end by itself. The signal is
    sent once the generated module is cached and a little later (the process has installed
    its handler by then whatever it is doing): whatever phase it hits, 130 and a marked file."""
    cache = folder / "cache_timed"
    cache.mkdir()
    out = folder / "timed.h5"
    e = env(folder)
    e["BGC_CACHE_DIR"] = str(cache)
    proc = subprocess.Popen([sys.executable, "-m", "bgc", "simulate", str(folder / "endless_run.yaml"), "-q",
                             "-o", str(out)], env=e, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    for _ in range(12000):
        if any(cache.glob("*.py")) or proc.poll() is not None:
            break
        time.sleep(0.01)
    time.sleep(0.5)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    r = read_results(out)
    assert r.provenance["success"] is False and r.provenance["status"] == "interrupted"


# ------------------------------------------------------------------ timeout


def test_timeout_ends_an_endless_run_with_a_partial_result(folder):
    out = folder / "timeout.h5"
    proc = simulate(folder, out, scenario="endless_run.yaml", extra=("--timeout", "1"))
    assert proc.returncode == 4, proc.stderr
    assert "timeout" in proc.stderr
    r = read_results(out)
    assert r.provenance["status"] == "timeout" and r.provenance["success"] is False
    assert "t = " in r.provenance["message"] and r.time[-1] < 1e4


def test_timeout_in_the_python_function(folder, monkeypatch):
    from bgc.errors import SimulationError
    from bgc.simulate import simulate as run
    monkeypatch.setenv("BGC_CACHE_DIR", str(folder / "cache"))
    with pytest.raises(SimulationError) as info:
        run(folder / "endless_run.yaml", output=folder / "timeout_py.h5", timeout=0.5)
    assert info.value.result.provenance["status"] == "timeout"
    assert read_results(folder / "timeout_py.h5").provenance["status"] == "timeout"


@pytest.mark.parametrize("bad", ["0", "-1", "nan", "inf"])
def test_timeout_must_be_positive(folder, bad, capsys):
    assert main(["simulate", str(folder / "ball_run.yaml"), "--timeout", bad, "-o", str(folder / "x.h5")]) == 2
    assert "--timeout" in capsys.readouterr().err


# ------------------------------------------------------------------ output path


def bad_outputs(folder: Path):
    f = folder / "a_file.txt"
    f.write_text("x", encoding="utf-8")
    yield "an existing folder", folder, "is a folder"
    yield "an empty name", "", "is a folder"  # the command line reads `-o ""` as the current folder
    yield "under a regular file", f / "out.h5", "is a file, not a folder"
    if Path("/proc/self").exists():
        yield "a read-only location", "/proc/bgc_results.h5", "cannot"


def test_a_bad_output_is_refused_before_simulating(folder, capsys, monkeypatch):
    """Exit 2 with the reason, and nothing simulated: the start of integration would
    interrupt the run (exit 130) if it were reached."""
    monkeypatch.setenv("BGC_CACHE_DIR", str(folder / "cache"))
    monkeypatch.setenv("BGC_TEST_HOOK", "start:interrupt")
    for what, out, reason in bad_outputs(folder):
        rc = main(["simulate", str(folder / "ball_run.yaml"), "-q", "-o", str(out)])
        err = capsys.readouterr().err
        assert rc == 2, (what, err)
        assert reason in err and "-o" in err, (what, err)
        assert "Traceback" not in err


def test_an_empty_output_name_in_the_python_function(folder, monkeypatch):
    from bgc.errors import UsageError
    from bgc.simulate import simulate as run
    monkeypatch.setenv("BGC_CACHE_DIR", str(folder / "cache"))
    monkeypatch.setenv("BGC_TEST_HOOK", "start:interrupt")
    with pytest.raises(UsageError, match="empty"):
        run(folder / "ball_run.yaml", output="")


def test_read_only_folder(folder, capsys, monkeypatch):
    if os.geteuid() == 0:
        pytest.skip("root writes into read-only folders")
    ro = folder / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        rc = main(["simulate", str(folder / "ball_run.yaml"), "-q", "-o", str(ro / "out.h5")])
        assert rc == 2 and "cannot write" in capsys.readouterr().err
    finally:
        ro.chmod(0o700)


# ------------------------------------------------------------------ stale temporaries


def test_stale_temporaries_of_dead_runs_are_removed(folder):
    """A run killed while writing leaves `.NAME.PID.XXXXXXXXXXXX.tmp`; the next write in that
    folder removes it if PID is dead, and never touches a live process's file."""
    d = folder / "tmpfiles"
    d.mkdir()
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    live = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(60)"])
    try:
        stale = d / f".out.h5.{dead.pid}.0123456789ab.tmp"
        alive = d / f".other.h5.{live.pid}.0123456789ab.tmp"
        unrelated = d / ".notes.tmp"
        for p in (stale, alive, unrelated):
            p.write_bytes(b"partial")
        r = read_results(folder / "warm.h5")
        write_results(r, d / "out.h5")
        assert not stale.exists()
        assert alive.exists() and unrelated.exists()
        assert read_results(d / "out.h5") == r
    finally:
        live.kill()
        live.wait()
