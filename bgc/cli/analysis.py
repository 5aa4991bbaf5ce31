"""`bgc linearize` and `bgc freqresp`: linear analysis at an operating point."""
from __future__ import annotations

import json
import sys
from enum import Enum
from pathlib import Path
from typing import List, Optional

import typer


class LinFormat(str, Enum):
    text = "text"
    json = "json"
    latex = "latex"


class FreqUnit(str, Enum):
    hz = "Hz"
    rad = "rad/s"


def _names(items):
    out = []
    for item in items or ():
        out += [x.strip() for x in item.split(",") if x.strip()]
    return out or None


def _fmt_poly(c) -> str:
    return " ".join(f"{x:.10g}" for x in c)


def linearize(
    model: Path = typer.Argument(..., metavar="MODEL", help="model file"),
    scenario: Optional[Path] = typer.Option(None, "--scenario", metavar="SCENARIO", help="take parameters, initial state and inputs "
                                            "at the start time from this scenario"),
    at: Optional[List[str]] = typer.Option(None, "--at", metavar="NAME=VALUE", help="operating point NAME=VALUE (states, inputs)"),
    set_: Optional[List[str]] = typer.Option(None, "--set", metavar="NAME=VALUE", help="parameter override NAME=VALUE"),
    inputs: Optional[List[str]] = typer.Option(None, "--inputs", metavar="NAME[,NAME...]", help="inputs (comma-separated; default: all)"),
    outputs: Optional[List[str]] = typer.Option(None, "--outputs", metavar="NAME[,NAME...]", help="outputs, model variables such as body.f "
                                                "(comma-separated; default: the states)"),
    fmt: LinFormat = typer.Option(LinFormat.text, "--format", help="text, json or latex"),
) -> None:
    """A, B, C, D at an operating point, eigenvalues with natural frequencies and damping
    ratios, and every input→output transfer function."""
    from .. import api  # here, not at import: `bgc --help` does not pay for sympy or scipy
    import numpy as np
    lm = api.linearize(model, scenario=scenario, at=at, overrides=set_, inputs=_names(inputs),
                       outputs=_names(outputs))
    tfs = [(o, i, *lm.transfer_function(o, i)) for o in lm.outputs for i in lm.inputs]
    if fmt is LinFormat.json:
        doc = {"model": str(model), "states": list(lm.states), "inputs": list(lm.inputs),
               "outputs": list(lm.outputs), "point": lm.point, "parameters": lm.parameters,
               "A": lm.A.tolist(), "B": lm.B.tolist(), "C": lm.C.tolist(), "D": lm.D.tolist(),
               "eigenvalues": [{"re": m["eigenvalue"].real, "im": m["eigenvalue"].imag, "wn_rad_s": m["wn_rad_s"],
                                "fn_hz": m["fn_hz"], "zeta": m["zeta"]} for m in lm.modes()],
               "transfer_functions": [{"output": o, "input": i, "num": num.tolist(), "den": den.tolist()}
                                      for o, i, num, den in tfs]}
        print(json.dumps(doc, indent=2))
        return
    if fmt is LinFormat.latex:
        print(_latex(lm, tfs))
        return
    np.set_printoptions(linewidth=140, precision=6, suppress=False)
    print(f"model {model}: linearised at " + ", ".join(f"{k} = {v:g}" for k, v in lm.point.items()))
    print("states:  " + ", ".join(lm.states))
    print("inputs:  " + ", ".join(lm.inputs))
    print("outputs: " + ", ".join(lm.outputs))
    for name in "ABCD":
        print(f"{name} =\n{getattr(lm, name)}")
    print("eigenvalues:")
    for m in lm.modes():
        lam = m["eigenvalue"]
        print(f"  {lam.real:+.6g} {lam.imag:+.6g}j   ωn = {m['wn_rad_s']:.6g} rad/s ({m['fn_hz']:.6g} Hz)   "
              f"ζ = {m['zeta'] + 0.0:.4g}")
    print("transfer functions (coefficients of s, highest power first; denominator monic):")
    for o, i, num, den in tfs:
        print(f"  {o} / {i}:\n    num: {_fmt_poly(num)}\n    den: {_fmt_poly(den)}")


def _poly_tex(c) -> str:
    n = len(c) - 1
    terms = []
    for k, x in enumerate(c):
        if abs(x) < 1e-300:
            continue
        p = n - k
        s = "" if p == 0 else ("s" if p == 1 else f"s^{{{p}}}")
        coef = f"{abs(x):.6g}" if (abs(x) != 1 or p == 0) else ""
        terms.append(("-" if x < 0 else "+") + f" {coef}{s}")
    text = " ".join(terms).lstrip("+ ").strip()
    return text or "0"


def _latex(lm, tfs) -> str:
    from ..naming import latex_name
    lines = [r"\begin{align*}"]
    rows = [f"\\frac{{{latex_name(o)}}}{{{latex_name(i)}}}(s) &= \\frac{{{_poly_tex(num)}}}{{{_poly_tex(den)}}}"
            for o, i, num, den in tfs]
    lines.append(" \\\\\n".join(rows))
    lines.append(r"\end{align*}")
    return "\n".join(lines)


def freqresp(
    model: Path = typer.Argument(..., metavar="MODEL", help="model file"),
    scenario: Optional[Path] = typer.Option(None, "--scenario", metavar="SCENARIO", help="operating point and parameters from this scenario"),
    at: Optional[List[str]] = typer.Option(None, "--at", metavar="NAME=VALUE", help="operating point NAME=VALUE"),
    set_: Optional[List[str]] = typer.Option(None, "--set", metavar="NAME=VALUE", help="parameter override NAME=VALUE"),
    inputs: Optional[List[str]] = typer.Option(None, "--inputs", metavar="NAME[,NAME...]", help="inputs (comma-separated; default: all)"),
    outputs: Optional[List[str]] = typer.Option(None, "--outputs", metavar="NAME[,NAME...]", help="outputs (comma-separated; default: states)"),
    fmin: float = typer.Option(0.1, "--fmin", metavar="FREQUENCY", help="lowest frequency"),
    fmax: float = typer.Option(100.0, "--fmax", metavar="FREQUENCY", help="highest frequency"),
    points: int = typer.Option(400, "--points", min=2, metavar="N", help="number of frequencies (log-spaced)"),
    unit: FreqUnit = typer.Option(FreqUnit.hz, "--unit", help="Hz or rad/s"),
    derivative: int = typer.Option(0, "--derivative", metavar="N", min=0, max=4,
                                   help="multiply by s this many times (e.g. 1: acceleration from a velocity)"),
    output: Path = typer.Option(..., "-o", "--output", metavar="FILE.h5", help="results file (.h5)"),
    plot: Optional[Path] = typer.Option(None, "--plot", metavar="FILE", help="also draw a Bode plot to this file"),
) -> None:
    """Magnitude and phase over a log-spaced frequency grid, written to HDF5 (frequency as the
    coordinate), optionally with a Bode plot."""
    if not (0 < fmin < fmax):
        raise typer.BadParameter("need 0 < --fmin < --fmax")
    from .. import api
    path, result = api.freqresp(model, output, scenario=scenario, at=at, overrides=set_, inputs=_names(inputs),
                                outputs=_names(outputs), fmin=fmin, fmax=fmax, points=points, unit=unit.value,
                                derivative=derivative)
    print(f"{path}: {len(result.time)} frequencies, {len(result.signals)} signals")
    if plot:
        _bode(result, plot, unit.value)
        print(f"wrote {plot}")


def _bode(result, path: Path, unit: str) -> None:
    try:
        from matplotlib.figure import Figure
    except ImportError:
        print("bgc: the Bode plot needs matplotlib: pip install 'bgc[plot]'", file=sys.stderr)
        raise typer.Exit(2)
    fig = Figure(figsize=(8, 6))
    ax_m, ax_p = fig.add_subplot(2, 1, 1), fig.add_subplot(2, 1, 2, sharex=None)
    for s in result.signals:
        if s.name.endswith(".magnitude_db"):
            ax_m.semilogx(result.time, s.values, label=s.name.removesuffix(".magnitude_db"))
        elif s.name.endswith(".phase"):
            ax_p.semilogx(result.time, s.values, label=s.name.removesuffix(".phase"))
    ax_m.set_ylabel("magnitude [dB]")
    ax_p.set_ylabel("phase [degree]")
    ax_p.set_xlabel(f"frequency [{unit}]")
    for ax in (ax_m, ax_p):
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(str(result.provenance.get("model", "")))
    fig.tight_layout()
    fig.savefig(path, dpi=150)
