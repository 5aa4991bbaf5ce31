"""Static characteristics of models/fuelcell/sofc_cell.yaml (chapter §9.5.4, Figs. 6.99–6.100).

    python models/fuelcell/sofc_static_curves.py [-o outputs]

Both curves are evaluated from the model's own generated equations at prescribed states
(no time integration): the anode and cathode C-field states are set from a temperature,
a pressure and mole fractions, and the recorded signals V_r, V_cell and eta_* are read.

1. Nernst voltage V_r against fuel utilisation FU at 1, 2, 5 and 10 bar, 1073.15 K: the
   lumped anode holds the outlet composition of a 97 % H2 / 3 % H2O feed,
   x_H2 = 0.97 (1 − FU), x_H2O = 1 − x_H2; the cathode holds air at OU = 0.125.
2. Polarisation curve at 1073.15 K, 1 bar, undepleted air (x_O2 = 0.21) and FU = 0.03,
   with each loss (anode and cathode activation, ohmic, concentration) and the power
   density.

Writes sofc_nernst_fu.csv/.png and sofc_polarisation.csv/.png to the output folder.
"""
from __future__ import annotations

import argparse
import csv
import math
from pathlib import Path

import numpy as np

from bgc.codegen.cache import load_generated

MODEL = Path(__file__).resolve().with_name("sofc_cell.yaml")
RG = 8.314462618
T_CELL = 1073.15


def species(mod, params):
    """Species data the model uses (signals of its gas_species instance, constant in x)."""
    x = np.ones(len(mod.STATES))
    sig = evaluate(mod, params, x, {})
    data = {k: sig[k] for k in mod.SIGNALS if k.startswith("sp.")}
    data.update({k: v for k, v in zip(mod.PARAMETERS, params) if k.startswith("sp.")})
    return data


def evaluate(mod, params, x, inputs):
    u = [inputs.get(n, d) for n, d in zip(mod.INPUTS, mod.INPUT_DEFAULTS)]
    values = mod.signals(np.array([0.0]), np.asarray(x, float)[:, None], np.array(u, float)[:, None], params)
    return {n: float(np.asarray(v).ravel()[0]) for n, v in values.items()}


def gas_state(sp, V, T, parts):
    """[V, S, m1, m2] of a gas C-field: parts = ((species, partial pressure), ×2)."""
    m, S = [], 0.0
    for name, p in parts:
        R, cp = sp[f"sp.R_{name}"], sp[f"sp.cp_{name}"]
        mi = p * V / (R * T)
        s = sp[f"sp.s_{name}"] + cp * math.log(T / sp["sp.T_ref"]) - R * math.log(p / sp["sp.p_ref"])
        m.append(mi)
        S += mi * s
    return [V, S, m[0], m[1]]


def state(mod, params, sp, T, p, x_H, x_O):
    names = mod.STATES
    pv = dict(zip(mod.PARAMETERS, params))
    x = np.zeros(len(names))
    an = gas_state(sp, pv["V_an"], T, (("H2", p * x_H), ("H2O", p * (1 - x_H))))
    ca = gas_state(sp, pv["V_ca"], T, (("O2", p * x_O), ("N2", p * (1 - x_O))))
    for side, vals in (("an", an), ("ca", ca)):
        for port, v in zip(("V", "S", "m1", "m2"), vals):
            x[names.index(f"{side}.gas.{port}.q")] = v
    for solid, (m, c) in {"C_M": ("m_M", "c_M"), "C_I1": ("m_I", "c_I"), "C_I2": ("m_I", "c_I")}.items():
        x[names.index(f"{solid}.mass.q")] = pv[m] * pv[c] * math.log(T / pv["T_0"])
    return x


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--out", default="outputs", help="output folder (default: outputs)")
    args = ap.parse_args(argv)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    mod, _, _ = load_generated(MODEL)
    params = tuple(mod.PARAMETER_DEFAULTS)
    sp = species(mod, params)

    fus = np.linspace(0.05, 0.95, 19)
    pressures = (1.0e5, 2.0e5, 5.0e5, 10.0e5)
    x_O_ou = 0.21 * (1 - 0.125) / (1 - 0.21 * 0.125)   # O2 left at OU = 0.125 (per mole of air)
    rows = []
    for p in pressures:
        for fu in fus:
            sig = evaluate(mod, params, state(mod, params, sp, T_CELL, p, 0.97 * (1 - fu), x_O_ou), {"i_load": 0.0})
            rows.append((p, fu, sig["V_r"]))
    with open(out / "sofc_nernst_fu.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["p_Pa", "FU", "V_r_V"])
        w.writerows(rows)

    currents = np.linspace(0.0, 140.0, 141)           # A on 100 cm²: 0 … 1.4 A/cm²
    x0 = state(mod, params, sp, T_CELL, 1.0e5, 0.97 * (1 - 0.03), 0.21)
    keys = ("j_cell", "V_r", "V_cell", "eta_act_an", "eta_act_ca", "eta_ohm", "eta_conc")
    pol = []
    for i in currents:
        sig = evaluate(mod, params, x0, {"i_load": float(i)})
        pol.append([sig[k] for k in keys] + [sig["V_cell"] * sig["j_cell"]])
    pol = np.array(pol)
    with open(out / "sofc_polarisation.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["j_A_per_cm2", "V_r_V", "V_cell_V", "eta_act_an_V", "eta_act_ca_V", "eta_ohm_V",
                    "eta_conc_V", "power_density_W_per_cm2"])
        w.writerows(pol.tolist())
    print(f"Nernst voltage at FU 0.05/0.8/0.95, 1 bar: "
          + ", ".join(f"{r[2]:.4f} V" for r in rows if r[0] == 1e5 and round(r[1], 2) in (0.05, 0.8, 0.95)))
    k0 = int(np.argmax(pol[:, 2] <= 0)) if np.any(pol[:, 2] <= 0) else None
    print(f"open-circuit voltage {pol[0, 2]:.4f} V; peak power {pol[:, 7].max():.3f} W/cm² at "
          f"{pol[np.argmax(pol[:, 7]), 0]:.2f} A/cm²" + (f"; V = 0 near {pol[k0, 0]:.2f} A/cm²" if k0 else ""))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not installed: CSV files only")
        return 0
    fig, ax = plt.subplots(figsize=(6, 4))
    for p in pressures:
        sel = [r for r in rows if r[0] == p]
        ax.plot([r[1] for r in sel], [r[2] for r in sel], label=f"{p / 1e5:g} bar")
    ax.set_xlabel("fuel utilisation FU")
    ax.set_ylabel("Nernst voltage V_r [V]")
    ax.set_title("SOFC Nernst voltage at 1073 K (cf. Fig. 6.99)")
    ax.legend()
    ax.grid(True)
    fig.tight_layout()
    fig.savefig(out / "sofc_nernst_fu.png", dpi=120)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(pol[:, 0], pol[:, 2], "k", label="cell voltage")
    ax.plot(pol[:, 0], pol[:, 1], "k--", label="Nernst voltage")
    for col, name in ((3, "activation, anode"), (4, "activation, cathode"), (5, "ohmic"), (6, "concentration")):
        ax.plot(pol[:, 0], pol[:, col], label=name)
    ax2 = ax.twinx()
    ax2.plot(pol[:, 0], pol[:, 7], "r:", label="power density")
    ax2.set_ylabel("power density [W/cm²]", color="r")
    ax2.set_ylim(bottom=0)
    ax.set_xlabel("current density [A/cm²]")
    ax.set_ylabel("voltage [V]")
    ax.set_ylim(bottom=0)
    ax.set_title("Polarisation at 1073 K, 1 bar, FU 0.03 (cf. Fig. 6.100)")
    ax.legend(fontsize=8, loc="center right")
    ax.grid(True)
    fig.tight_layout()
    fig.savefig(out / "sofc_polarisation.png", dpi=120)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
