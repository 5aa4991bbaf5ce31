"""A storage law that reads an input (a clutch compliance following its pedal): the
stored energy is evaluated with the input's values, not a NameError at the end of a run."""
import numpy as np

import bgc

MODEL = """\
bgc: 1
model: pedal_spring
parameters:
  k: {value: 100.0, unit: N/m}
  m: {value: 1.0, unit: kg}
inputs:
  pedal: {default: 1.0}
elements:
  spring: {type: C, stiffness: k*pedal}
  mass: {type: I, mass: m}
  j: {type: "1"}
bonds: [j -> spring, j -> mass]
"""


def test_energy_of_an_input_modulated_spring(tmp_path):
    path = tmp_path / "pedal_spring.yaml"
    path.write_text(MODEL, encoding="utf-8")
    run = bgc.simulate(str(path), {"inputs": {"pedal": 2.0}, "initial": {"spring.q": 0.1},
                                   "time": {"end": 1.0, "dt": 0.01},
                                   "solver": {"method": "Radau", "rtol": 1e-9, "atol": 1e-12},
                                   "record": ["states", "energies"]})
    q, p = run["spring.q"], run["mass.p"]
    # ½·(k·pedal)·q² + p²/(2m) with pedal = 2: the input's value, at every output time
    assert np.allclose(run["energy.spring"], 0.5 * 200.0 * q ** 2, rtol=1e-12, atol=1e-15)
    total = run["energy.spring"] + run["energy.mass"]
    # a constant pedal conserves energy: to the solver's tolerance (rtol 1e-9 over 1.6 periods)
    assert np.max(np.abs(total / total[0] - 1)) < 1e-6
    assert np.allclose(run["energy.mass"], p ** 2 / 2, rtol=1e-12)
