"""Sampled controllers and zero-crossing events (bgc/simulate.py: Hybrid, integrate_ode).

* HOLD: controllers with period T sample a clock (an integrator of 1, so clock = t) into
  discrete variables: a held value changes only at the sample instants offset + k·T and
  holds the clock's value at the last sample; every update of a sample is computed from
  the values just before it (two variables swapping values each sample stay swapped, also
  when the two halves of the swap are two controllers due at the same instant).
* BALL: a bouncing ball (I: mass, Se: weight). The event on the height crossing zero while
  falling sets the momentum to −e·p. Bounce times against the closed form; direction
  semantics (rising / falling / both) by counting the crossings of a height mark.
* Errors: a `set` target that is neither a discrete variable nor a state (and a controller
  that updates a state) is BGC303 at the target's FILE:LINE:COL.
"""
from __future__ import annotations

import math
import re

import numpy as np
import pytest

import bgc.simulate
from bgc.cli import main
from bgc.errors import SimulationError
from bgc.results import read_results
from bgc.simulate import simulate


@pytest.fixture(scope="module", autouse=True)
def _cache(tmp_path_factory):
    """Generated modules go to a temporary cache, never to the user's home cache; a run
    that chatters fails after 10⁴ events instead of 10⁶ (minutes)."""
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("BGC_CACHE_DIR", str(tmp_path_factory.mktemp("bgc-cache")))
        mp.setattr(bgc.simulate, "MAX_EVENTS", 10_000)
        yield


def run(folder, name: str, model: str, scenario: str, **kw):
    (folder / f"{name}.yaml").write_text(model, encoding="utf-8")
    sc = folder / f"{name}_run.yaml"
    sc.write_text(scenario.replace("MODEL", f"{name}.yaml"), encoding="utf-8")
    _, path = simulate(sc, output=folder / f"{name}.h5", **kw)
    return read_results(path)


# ------------------------------------------------------------------ sampled controllers

T, T_LATE, OFFSET = 0.1, 0.2, 0.05

HOLD = f"""\
bgc: 1
model: sample_hold
signals:
  clock: {{type: integrator, input: 1}}
  twice: {{type: function, expr: "2*held"}}
discrete:
  held:     {{initial: -1}}
  held_2x:  {{initial: -1}}
  n:        0
  late:     {{initial: -1}}
  a:        1
  b:        2
  a2:       1
  b2:       2
controllers:
  sampler:
    period: {T}
    update: {{held: clock, held_2x: twice, n: "n + 1"}}
  delayed:
    period: {T_LATE}
    offset: {OFFSET}
    update: {{late: clock}}
  swap:
    period: {T}
    update: {{a: b, b: a}}
  half_a:
    period: {T}
    update: {{a2: b2}}
  half_b:
    period: {T}
    update: {{b2: a2}}
"""

# a grid of 3 ms: most points fall between samples, every 100th on one
HOLD_RUN = """\
bgc: 1
scenario: sample_hold_run
model: MODEL
time: {end: 1.0, dt: 0.003}
solver: {rtol: 1.0e-10, atol: 1.0e-12}
record: [discrete, signals]
"""


@pytest.fixture(scope="module")
def hold(tmp_path_factory):
    return run(tmp_path_factory.mktemp("hold"), "sample_hold", HOLD, HOLD_RUN)


def samples_up_to(t, period, offset=0.0):
    """Number of sample instants offset + k·period (k ≥ 0) at or before each time of t.

    Grid points within 1e-9 s of an instant are left out of the comparisons (`near`)."""
    k = np.floor((t - offset) / period + 1e-9) + 1
    near = np.abs((t - offset) / period - np.round((t - offset) / period)) * period < 1e-9
    return np.maximum(k, 0), near


def test_a_held_value_changes_only_at_sample_instants(hold):
    t, held = hold.time, hold.signal("held").values
    for j in np.flatnonzero(np.diff(held)) + 1:
        # some sample instant k·T lies in (t[j-1], t[j]]
        k = math.floor(t[j] / T + 1e-9)
        assert t[j - 1] < k * T <= t[j] + 1e-9, (t[j - 1], t[j])
    assert len(np.flatnonzero(np.diff(held))) == 10      # samples at 0.1 … 1.0 (0 before the grid)


def test_a_held_value_is_the_clock_at_the_last_sample(hold):
    t = hold.time
    n, near = samples_up_to(t, T)
    keep = ~near
    # the first sample is at the start, t = 0
    np.testing.assert_allclose(hold.signal("held").values[keep], (n[keep] - 1) * T, rtol=0, atol=1e-9)
    np.testing.assert_array_equal(hold.signal("n").values[keep], n[keep])
    np.testing.assert_allclose(hold.signal("clock").values, t, rtol=0, atol=1e-9)


def test_offset_delays_the_first_sample(hold):
    t, late = hold.time, hold.signal("late").values
    n, near = samples_up_to(t, T_LATE, OFFSET)
    keep = ~near
    expected = np.where(n == 0, -1.0, OFFSET + (n - 1) * T_LATE)
    np.testing.assert_allclose(late[keep], expected[keep], rtol=0, atol=1e-9)
    assert np.all(late[t < OFFSET] == -1.0)


def test_updates_use_the_values_before_the_sample(hold):
    """held_2x := twice = 2·held is computed in the same sample that changes held: it
    gets twice the previous held value, not the new one."""
    t = hold.time
    n, near = samples_up_to(t, T)
    keep = ~near
    previous = np.where(n <= 1, -1.0, (n - 2) * T)     # held before the latest sample
    np.testing.assert_allclose(hold.signal("held_2x").values[keep], 2 * previous[keep], rtol=0, atol=1e-9)


def test_two_variables_swap_every_sample(hold):
    """a := b, b := a: with sequential updates both would end up 2. After an odd number of
    samples (the one at t = 0 included) a = 2, b = 1; after an even number a = 1, b = 2.
    The same when the two halves are two controllers due at the same instants."""
    t = hold.time
    n, near = samples_up_to(t, T)
    keep = ~near
    a_exp = np.where(n % 2 == 1, 2.0, 1.0)
    for a, b in (("a", "b"), ("a2", "b2")):
        av, bv = hold.signal(a).values, hold.signal(b).values
        np.testing.assert_array_equal(av[keep], a_exp[keep])
        np.testing.assert_array_equal(av + bv, 3.0)


# ------------------------------------------------------------------ events: bouncing ball

G, E_R, H0, H_MARK, MASS = 9.81, 0.8, 1.0, 0.5, 0.5

# The mark-crossing guards carry ±1e-9 m times a discrete variable the event changes
# (a counter, or a side flag flipped by the event): each firing moves its own guard
# away from zero, which works around the re-detection bug shown by
# test_an_event_that_changes_nothing_fires_once_per_crossing below.
BALL = f"""\
bgc: 1
model: bouncing_ball
parameters:
  m:      {{value: {MASS}, unit: kg, description: mass of the ball}}
  g_n:    {{value: {G}, unit: m/s^2, description: gravitational acceleration}}
  e_r:    {{value: {E_R}, unit: "1", description: coefficient of restitution}}
  h_mark: {{value: {H_MARK}, unit: m, description: height of a mark the ball passes}}
  dlt:    {{value: 1.0e-9, unit: m, description: guard shift}}
elements:
  weight: {{type: Se, effort: -m*g_n}}
  j:      {{type: "1"}}
  ball:   {{type: I, mass: m}}
bonds: [weight -> j, j -> ball]
discrete:
  n_bounce: 0
  t_bounce: {{initial: -1, unit: s}}
  n_up:     0
  t_up:     {{initial: -1, unit: s}}
  n_down:   0
  t_down:   {{initial: -1, unit: s}}
  n_any:    0
  side:     1
events:
  bounce:
    when: ball.q
    direction: falling
    set: {{ball.p: "-e_r*ball.p", n_bounce: "n_bounce + 1", t_bounce: t}}
  up:
    when: "ball.q - h_mark + dlt*n_up"
    direction: rising
    set: {{n_up: "n_up + 1", t_up: t}}
  down:
    when: "ball.q - h_mark - dlt*n_down"
    direction: falling
    set: {{n_down: "n_down + 1", t_down: t}}
  any:
    when: "ball.q - h_mark + dlt*side"
    direction: both
    set: {{n_any: "n_any + 1", side: "-side"}}
"""

BALL_RUN = f"""\
bgc: 1
scenario: bouncing_ball_drop
model: MODEL
initial: {{ball.q: {H0}, ball.p: 0}}
time: {{end: 2.5, dt: 0.01}}
solver: {{rtol: 1.0e-10, atol: 1.0e-12}}
record: [states, discrete, flows]
"""


def bounce_times(n: int) -> list[float]:
    """Drop from H0 at rest: first impact at √(2 H0/g) with speed v1 = √(2 g H0); after
    the k-th impact the ball leaves at e^k·v1 and is back after 2 e^k v1/g."""
    v1 = math.sqrt(2 * G * H0)
    out = [v1 / G]
    for k in range(1, n):
        out.append(out[-1] + 2 * E_R ** k * v1 / G)
    return out


@pytest.fixture(scope="module")
def ball(tmp_path_factory):
    return run(tmp_path_factory.mktemp("ball"), "bouncing_ball", BALL, BALL_RUN)


def test_bounce_times_match_the_closed_form(ball):
    t = ball.time
    stamps = ball.signal("t_bounce").values
    seen = [float(v) for v in dict.fromkeys(stamps) if v >= 0]   # one value per bounce, in order
    exact = [x for x in bounce_times(10) if x <= t[-1]]
    assert len(exact) == 4
    assert len(seen) == len(exact)
    np.testing.assert_allclose(seen, exact, rtol=0, atol=1e-6)
    assert ball.signal("n_bounce").values[-1] == 4
    # measured: |error| ≈ 1e-12 s (the trajectory is a parabola, which Radau's dense output
    # reproduces exactly; the root is found by brentq on it)
    assert max(abs(a - b) for a, b in zip(seen, exact)) < 1e-9


def test_the_reset_sets_the_momentum_to_minus_e_times_p(ball):
    """Just after the k-th bounce the ball rises at e^k·v1; the height stays ≥ 0 (to rounding)."""
    t, v, q = ball.time, ball.signal("ball.f").values, ball.signal("ball.q").values
    v1 = math.sqrt(2 * G * H0)
    for k, tb in enumerate(bounce_times(4), start=1):
        j = int(np.searchsorted(t, tb))                  # first grid point after the bounce
        expected = E_R ** k * v1 - G * (t[j] - tb)
        assert v[j] == pytest.approx(expected, abs=1e-7)
    assert q.min() > -1e-9
    # the apex after the first bounce: e²·H0
    first, second = bounce_times(2)
    apex = (first + second) / 2
    assert q[np.argmin(abs(t - apex))] == pytest.approx(E_R ** 2 * H0, abs=1e-3)


def test_event_direction_semantics(ball):
    """The mark at 0.5 m is passed falling before the first bounce, then rising and falling
    after it (apex 0.64 m); the apex after the second bounce (0.41 m) stays below it."""
    u = E_R * math.sqrt(2 * G * H0)                # upward speed after the first bounce
    t1 = bounce_times(1)[0]
    disc = math.sqrt(u * u - 2 * G * H_MARK)
    t_up, t_down = t1 + (u - disc) / G, t1 + (u + disc) / G
    assert ball.signal("n_up").values[-1] == 1       # rising only
    assert ball.signal("n_down").values[-1] == 2     # falling only
    assert ball.signal("n_any").values[-1] == 3      # both
    assert ball.signal("t_up").values[-1] == pytest.approx(t_up, abs=1e-6)
    assert ball.signal("t_down").values[-1] == pytest.approx(t_down, abs=1e-6)
    first_down = math.sqrt(2 * (H0 - H_MARK) / G)
    t = ball.time
    n_down = ball.signal("n_down").values
    assert np.all(n_down[t < first_down - 0.01] == 0) and np.all(n_down[(t > first_down + 0.01) & (t < t_up)] == 1)


COUNTER = """\
bgc: 1
model: crossing_counter
signals:
  clock: {type: integrator, input: 1}
discrete:
  n_up: 0
events:
  up: {when: "sin(10*pi*t) - 0.5", direction: rising, set: {n_up: "n_up + 1"}}
"""

COUNTER_RUN = """\
bgc: 1
scenario: crossing_counter_run
model: MODEL
time: {end: 2.0, dt: 0.01}
solver: {max_step: 0.01}
record: [discrete]
"""


def test_an_event_that_changes_nothing_fires_once_per_crossing(tmp_path, monkeypatch):
    monkeypatch.setattr(bgc.simulate, "MAX_EVENTS", 100)
    r = run(tmp_path, "crossing_counter", COUNTER, COUNTER_RUN)
    assert r.signal("n_up").values[-1] == 10      # sin(10πt) rises through 0.5 ten times in 2 s


# ------------------------------------------------------------------ errors

HEADLINE = re.compile(r"^(?P<file>.+?):(?P<line>\d+):(?P<col>\d+): error\[(?P<code>BGC\d{3})\]: (?P<msg>.+)$",
                      re.M)


def where(text: str, needle: str) -> tuple[int, int]:
    k = text.index(needle)
    return text.count("\n", 0, k) + 1, k - (text.rfind("\n", 0, k) + 1) + 1


BAD_TARGETS = BALL.replace('set: {ball.p: "-e_r*ball.p", n_bounce: "n_bounce + 1", t_bounce: t}',
                           'set: {ball.f: 0, n_bounce: "n_bounce + 1", t_bounce: t}') \
                  .replace('set: {n_up: "n_up + 1", t_up: t}', 'set: {n_upp: "n_up + 1", t_up: t}') + """\
controllers:
  ecu:
    period: 0.01
    update: {ball.p: 0}
"""


def test_set_targets_that_are_neither_discrete_nor_state(tmp_path, capsys):
    path = tmp_path / "bad_targets.yaml"
    path.write_text(BAD_TARGETS, encoding="utf-8")
    rc = main(["check", str(path)])
    cap = capsys.readouterr()
    out = cap.out + cap.err
    assert rc == 1
    assert "Traceback" not in out and "internal error" not in out
    heads = {(int(m["line"]), int(m["col"])): (m["file"], m["code"], m["msg"]) for m in HEADLINE.finditer(out)}
    expected = {
        where(BAD_TARGETS, "ball.f: 0"): "event 'bounce': 'ball.f' is not a discrete variable or a state",
        where(BAD_TARGETS, "n_upp"): "event 'up': 'n_upp' is not a discrete variable or a state",
        where(BAD_TARGETS, "ball.p: 0"): "controller 'ecu': 'ball.p' is not a discrete variable",
    }
    assert set(heads) == set(expected), out
    for key, msg in expected.items():
        file, code, text = heads[key]
        assert file == str(path) and code == "BGC303" and text.startswith(msg), text
    assert "did you mean 'n_up'?" in out


def test_bad_targets_are_refused_before_a_run(tmp_path, capsys):
    (tmp_path / "bad_targets.yaml").write_text(BAD_TARGETS, encoding="utf-8")
    scenario = tmp_path / "bad_targets_run.yaml"
    scenario.write_text(BALL_RUN.replace("MODEL", "bad_targets.yaml"), encoding="utf-8")
    rc = main(["simulate", str(scenario), "-o", str(tmp_path / "x.h5"), "-q"])
    cap = capsys.readouterr()
    assert rc == 1
    assert "Traceback" not in cap.out + cap.err and "error[BGC303]" in cap.err
    assert not (tmp_path / "x.h5").exists()


def _scalar_schedule(controllers, t0, t_end):
    """The schedule as the scalar formula gives it: round(t0 + offset + j·period, 12) up to t_end."""
    samples: dict = {}
    for k, (_, period, offset, _) in enumerate(controllers):
        j = 0
        while (ts := t0 + offset + j * period) <= t_end + 1e-12 * max(1.0, abs(t_end)):
            samples.setdefault(round(ts, 12), []).append(k)
            j += 1
    return {key: tuple(ks) for key, ks in samples.items()}


@pytest.mark.parametrize("controllers, t0, t_end", [
    ([("a", 1e-3, 0.0, ())], 0.0, 10.4),
    ([("a", 0.1 / 3, 0.0, ()), ("b", 1 / 7, 0.05, ()), ("c", 2e-3, 1e-3, ())], 1.5, 4.25),
    ([("a", 1e-3, 0.0, ()), ("b", 2e-3, 0.0, ()), ("c", 5e-3, 1e-3, ())], 4600.0, 4602.0),  # t·1e12 > 2**52
    ([("a", 0.25, 3.0, ())], 0.0, 2.0),   # first sample after the end: none
])
def test_sample_schedule_equals_the_scalar_formula(controllers, t0, t_end):
    # the keys are what Hybrid.sample looks up (round(t, 12)): they must match bit for bit,
    # and controllers due together keep their order (updates of one sample are applied in it)
    got = bgc.simulate.sample_schedule(controllers, t0, t_end)
    want = _scalar_schedule(controllers, t0, t_end)
    assert list(got) == sorted(want) and got == want
