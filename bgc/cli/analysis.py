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


def _poly_terms(c) -> list[str]:
    """The terms of a polynomial in s, highest power first, each with its sign."""
    n = len(c) - 1
    terms = []
    for k, x in enumerate(c):
        if abs(x) < 1e-300:
            continue
        p = n - k
        s = "" if p == 0 else ("s" if p == 1 else f"s^{{{p}}}")
        coef = _coef_tex(abs(x)) if (abs(x) != 1 or p == 0) else ""
        terms.append(("-" if x < 0 else "+") + f" {coef}{s}")
    return terms


def _coef_tex(x: float) -> str:
    """6 significant digits; 5.2e+07 as 5.2\\cdot 10^{7}\\, (a thin space before the s)."""
    return _number_tex(x, digits=6, after_power="\\,")


def _poly_tex(c) -> str:
    text = " ".join(_poly_terms(c)).lstrip("+ ").strip()
    return text or "0"


def _poly_rows(c, room: float) -> list[str]:
    """The polynomial in rows of at most `room` points (broken between terms)."""
    from ..codegen.latex_layout import width_pt
    rows, line = [], ""
    for t in _poly_terms(c) or ["0"]:
        if line and width_pt(line + t) > room:
            rows.append(line)
            line = ""
        line = (line + " " + t) if line else (t[2:] if t.startswith("+ ") and not rows else t)
    return rows + [line]


def _tf_rows(tfs) -> list[str]:
    """One row per transfer function; one too wide for the page names its numerator N_k and
    denominator D_k and lists them below, broken over lines (a denominator shared by
    several functions is listed once)."""
    from ..codegen.latex_layout import TEXT_WIDTH_PT, align_rows, width_pt
    from ..naming import latex_name
    out, dens = [], {}
    for k, (o, i, num, den) in enumerate(tfs, start=1):
        lhs = f"\\frac{{{latex_name(o)}}}{{{latex_name(i)}}}(s)"
        whole = f"\\frac{{{_poly_tex(num)}}}{{{_poly_tex(den)}}}"
        if width_pt(lhs) + width_pt(whole) + 30 <= TEXT_WIDTH_PT:
            out.append(f"{lhs} &= {whole}")
            continue
        key = tuple(den)
        new_den = key not in dens
        d = dens.setdefault(key, len(dens) + 1)
        out.append(f"{lhs} &= \\frac{{N_{{{k}}}(s)}}{{D_{{{d}}}(s)}}")
        room = TEXT_WIDTH_PT - 90
        out.append(align_rows(f"N_{{{k}}}(s)", "=", _poly_rows(num, room)))
        if new_den:
            out.append(align_rows(f"D_{{{d}}}(s)", "=", _poly_rows(den, room)))
    return out


# columns of a matrix per printed block: 10 entries of 4 significant digits fit the text
# width, and amsmath's bmatrix takes at most 10 columns (MaxMatrixCols)
_MATRIX_COLUMNS = 10


def _number_tex(x: float, digits: int = 4, after_power: str = "") -> str:
    """`digits` significant digits; 1.6e+05 as 1.6\\cdot 10^{5}."""
    text = f"{x:.{digits}g}"
    if "e" not in text:
        return text
    mant, exp = text.split("e")
    return f"{mant} \\cdot 10^{{{int(exp)}}}{after_power}"


def _bmatrix(M, cols) -> str:
    rows = [" & ".join(_number_tex(x) for x in r[cols]) for r in M]
    return r"\begin{bmatrix}" + " \\\\ ".join(rows or ["~"]) + r"\end{bmatrix}"


def _vector(names, tex) -> str:
    return r"\begin{bmatrix}" + " \\\\ ".join(tex(n) for n in names) + r"\end{bmatrix}"


def _latex(lm, tfs) -> str:
    """The state space (x, u, y named; A, B, C, D numeric at the operating point, in blocks of
    columns), then every transfer function: align* environments for a host document."""
    import numpy as np
    from ..naming import latex_name
    lines = [r"\begin{align*}",
             r"\dot{x} &= A x + B u, & y &= C x + D u, \\",
             "x &= " + _vector(lm.states, latex_name) + ", & u &= " + _vector(lm.inputs, latex_name)
             + ", & y &= " + _vector(lm.outputs, latex_name), r"\end{align*}"]
    for name in "ABCD":
        M = np.atleast_2d(getattr(lm, name))
        n = M.shape[1]
        blocks = [slice(k, min(k + _MATRIX_COLUMNS, n)) for k in range(0, max(n, 1), _MATRIX_COLUMNS)]
        lines.append(r"\begin{align*}")
        rows = []
        for b in blocks:
            head = name if len(blocks) == 1 else f"{name}_{{:,{b.start + 1}..{b.stop}}}"
            rows.append(f"{head} &= " + (_bmatrix(M, b) if M.size else r"\text{(empty)}"))
        lines.append(" \\\\\n".join(rows))
        lines.append(r"\end{align*}")
    if not tfs:
        return "\n".join(lines)
    lines.append(r"\begin{align*}")
    lines.append(" \\\\\n".join(_tf_rows(tfs)))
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
