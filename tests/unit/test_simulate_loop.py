"""The step loop of bgc/simulate.py across controller samples and events, and the energy
audit across event resets.

* A controller sampled every 1 ms whose update never changes its value is no
  discontinuity: one solver for the whole run, steps longer than the sample period, and
  the oscillator's closed form x(t) = x0 cos(ω t) to the solver's tolerance.
* A controller that changes its value at every sample still acts exactly at the sample
  instants (the held clock equals the sample time).
* Bouncing ball: each bounce's reset (p → −e p) throws away (1 − e²) of the kinetic energy
  at impact. The audit counts it as `audit.reset`, the residual stays at round-off, and
  /events lists every bounce with its energy jump, against the closed form.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from bgc.results import read_results
from bgc.simulate import simulate

K, M, X0 = 100.0, 1.0, 0.01
OMEGA = math.sqrt(K / M)

OSC = f"""\
bgc: 1
model: osc
parameters:
  k: {{value: {K}, unit: N/m, description: stiffness}}
  m: {{value: {M}, unit: kg, description: mass}}
elements:
  spring: {{type: C, stiffness: k}}
  j:      {{type: "1"}}
  mass:   {{type: I, mass: m}}
bonds: [j -> spring, j -> mass]
signals:
  clock: {{type: integrator, input: 1}}
discrete:
  same: 1
  held: -1
controllers:
  idle:   {{period: 0.001, update: {{same: 1}}}}
  {{SAMPLER}}
"""

OSC_RUN = f"""\
bgc: 1
scenario: osc_run
model: osc.yaml
initial: {{spring.q: {X0}, mass.p: 0}}
time: {{end: 2.0, dt: 0.01}}
solver: {{method: Radau, rtol: 1.0e-8, atol: 1.0e-12}}
record: [states, discrete]
"""


@pytest.fixture(autouse=True)
def _cache(tmp_path, monkeypatch):
    monkeypatch.setenv("BGC_CACHE_DIR", str(tmp_path / "cache"))


def run(folder, model: str, scenario: str, name: str):
    (folder / f"{name}.yaml").write_text(model, encoding="utf-8")
    sc = folder / f"{name}_run.yaml"
    sc.write_text(scenario.replace(f"model: {name.split('_')[0]}.yaml", f"model: {name}.yaml"), encoding="utf-8")
    _, path = simulate(sc, output=folder / f"{name}.h5")
    return read_results(path)


def test_samples_that_change_nothing_keep_one_solver(tmp_path):
    r = run(tmp_path, OSC.replace("{SAMPLER}", ""), OSC_RUN, "osc")
    prov = r.provenance
    assert prov["solvers"] == 1
    assert prov["steps"] < 2000 / 2   # 2000 samples of 1 ms: the solver steps over them (~600 steps)
    x = r.signal("spring.q").values
    # rtol 1e-8 on an undamped oscillator over 3 periods: global error well below 1e-6 of X0
    np.testing.assert_allclose(x, X0 * np.cos(OMEGA * r.time), rtol=0, atol=1e-6 * X0)


def test_samples_that_change_a_value_act_at_their_instants(tmp_path):
    sampler = "clocked: {period: 0.02, update: {held: clock}}"
    r = run(tmp_path, OSC.replace("{SAMPLER}", sampler), OSC_RUN, "osc_clocked")
    held, t = r.signal("held").values, r.time
    # the grid (10 ms) holds every other sample instant (20 ms): held = the last instant ≤ t,
    # computed from the dense output or a step end (clock = t to the solver's tolerance)
    last = np.floor(t / 0.02 + 1e-9) * 0.02
    np.testing.assert_allclose(held, last, rtol=0, atol=1e-8)
    x = r.signal("spring.q").values
    np.testing.assert_allclose(x, X0 * np.cos(OMEGA * t), rtol=0, atol=1e-6 * X0)


G, E_R, H0, MASS = 9.81, 0.8, 1.0, 0.5

BALL = f"""\
bgc: 1
model: ball
parameters:
  m:   {{value: {MASS}, unit: kg, description: mass}}
  g_n: {{value: {G}, unit: m/s^2, description: gravity}}
  e_r: {{value: {E_R}, unit: "1", description: restitution}}
elements:
  weight: {{type: Se, effort: -m*g_n}}
  j:      {{type: "1"}}
  ball:   {{type: I, mass: m}}
bonds: [weight -> j, j -> ball]
discrete:
  n: 0
events:
  bounce: {{when: ball.q, direction: falling, set: {{ball.p: "-e_r*ball.p", n: "n + 1"}}}}
"""

BALL_RUN = f"""\
bgc: 1
scenario: ball_drop
model: ball.yaml
initial: {{ball.q: {H0}, ball.p: 0}}
time: {{end: 2.5, dt: 0.001}}
solver: {{rtol: 1.0e-10, atol: 1.0e-12}}
record: [states, discrete, energies, powers]
"""


def test_event_resets_are_their_own_audit_term(tmp_path):
    r = run(tmp_path, BALL, BALL_RUN, "ball")
    # closed form: impacts at speed v_k = e^k √(2 g H0); the k-th reset removes ½ m v_k² (1 − e²)
    v1 = math.sqrt(2 * G * H0)
    times = [v1 / G]
    while times[-1] + 2 * E_R ** len(times) * v1 / G < 2.5:
        times.append(times[-1] + 2 * E_R ** len(times) * v1 / G)
    jumps = [-0.5 * MASS * (E_R ** k * v1) ** 2 * (1 - E_R ** 2) for k in range(len(times))]
    ev = r.events
    assert ev["name"] == ["bounce"] * len(times) and r.provenance["events_fired"] == len(times)
    np.testing.assert_allclose(ev["time"], times, rtol=1e-8)
    np.testing.assert_allclose(ev["energy_jump"], jumps, rtol=1e-7)
    reset = r.signal("audit.reset").values
    assert reset[-1] == pytest.approx(sum(jumps), rel=1e-7)
    # without the reset term the residual would be the lost energy (J); with it, round-off of
    # the audit quadrature at rtol 1e-10: below 1e-8 of the initial potential energy m g H0
    assert np.abs(r.signal("audit.residual").values).max() < 1e-8 * MASS * G * H0
    assert r.energy_balance["reset"] == pytest.approx(sum(jumps), rel=1e-7)


RELAY = """\
bgc: 1
model: relay
parameters:
  C: {value: 1.0, unit: F, description: capacitance}
  R: {value: 1.0, unit: ohm, description: resistance}
elements:
  src: {type: MSe, effort: "if_(C1.q >= 1, -2.0, 1.5)"}
  j:   {type: "1"}
  R1:  {type: R, resistance: R}
  C1:  {type: C, capacitance: C}
bonds: [src -> j, j -> R1, j -> C1]
"""

RELAY_RUN = """\
bgc: 1
scenario: relay_run
model: relay.yaml
initial: {C1.q: 0.0}
time: {end: 5.0, dt: 0.01}
record: [states]
"""


def test_a_relay_on_a_state_slides_on_its_switching_surface(tmp_path):
    """dq/dt = (e − q/C)/R with e = 1.5 V below q = 1 C and −2 V above: both sides push q
    onto q = 1, which it reaches at t = RC ln 3 (q = 1.5 (1 − e^{−t})) and on which it must
    then stay (Filippov: the mean effort is q/C = 1 V). Without sliding the solver stops at
    ln 3 ("step size less than spacing")."""
    r = run(tmp_path, RELAY, RELAY_RUN, "relay")
    assert r.provenance["success"] is True and r.time[-1] == 5.0
    assert r.provenance["sliding_time"] > 3.5 and "chattering" in r.provenance["message"]
    t, q = r.time, r.signal("C1.q").values
    before = t < math.log(3)
    np.testing.assert_allclose(q[before], 1.5 * (1 - np.exp(-t[before])), rtol=1e-5, atol=1e-8)
    # the chatter band of fixed Euler steps h_c = 5e-5 s (dt/10 is 1e-3, (t_end − t0)·1e-5 is
    # 5e-5): h_c·|f⁺ − f⁻| = 5e-5 · 3.5 = 1.75e-4 C
    assert np.abs(q[t > math.log(3) + 0.01] - 1.0).max() < 1.75e-4
