"""`bgc linearize` and `bgc freqresp` through `bgc.cli.main`: the three output formats,
the options, usage errors (exit 2 with a message naming the bad item), and the HDF5
and PNG files freqresp writes.

Models: the suspension library's passive quarter car (linear, transfer function known
by hand: see tests/validation/test_suspension_passive.py) and its semi-active variant
(piecewise-linear damper law, to see that --at moves the operating point).
"""
from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

from bgc.cli import main

ROOT = Path(__file__).resolve().parents[2]
SUSP = ROOT / "models" / "suspension"
PASSIVE = SUSP / "passive_quarter_car.yaml"
SEMI = SUSP / "semi_active_skyhook.yaml"
MS, MU, KS, CS, KT = 240.0, 36.0, 16000.0, 980.0, 160000.0
DEN = [1.0, CS / MS + CS / MU, KS / MS + KS / MU + KT / MU, CS * KT / (MS * MU), KS * KT / (MS * MU)]
NUM = [CS * KT / (MS * MU), KS * KT / (MS * MU)]
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module", autouse=True)
def bgc_cache(tmp_path_factory):
    """Generated modules go to a temporary cache, never to the user's home cache."""
    mp = pytest.MonkeyPatch()
    mp.setenv("BGC_CACHE_DIR", str(tmp_path_factory.mktemp("bgc-cache")))
    yield
    mp.undo()


def bgc(capsys, *args):
    rc = main([str(a) for a in args])
    out = capsys.readouterr()
    assert "Traceback" not in out.out + out.err
    return rc, out.out, out.err


def _floats(line: str) -> list[float]:
    return [float(x) for x in line.split(":", 1)[1].split()]


# ------------------------------------------------------------------ linearize: formats

def test_linearize_text(capsys):
    rc, out, err = bgc(capsys, "linearize", PASSIVE, "--outputs", "body.f,spring.e")
    assert rc == 0, err
    assert "states:  tyre.q, wheel.p, spring.q, body.p" in out
    assert "inputs:  v_road" in out and "outputs: body.f, spring.e" in out
    for name in ("A =", "B =", "C =", "D =", "eigenvalues:", "transfer functions"):
        assert name in out
    # four eigenvalues, each with ωn and ζ: the two modes at 1.25 Hz and 11.0 Hz
    modes = re.findall(r"ωn = ([\d.]+) rad/s \(([\d.]+) Hz\)\s+ζ = ([\d.]+)", out)
    assert len(modes) == 4
    assert sorted({round(float(hz), 2) for _, hz, _ in modes}) == [1.25, 11.02]
    lines = out.splitlines()
    i = lines.index("  body.f / v_road:")
    np.testing.assert_allclose(_floats(lines[i + 1]), NUM, rtol=1e-9)
    np.testing.assert_allclose(_floats(lines[i + 2]), DEN, rtol=1e-9)
    assert "  spring.e / v_road:" in lines


def test_linearize_json(capsys):
    rc, out, err = bgc(capsys, "linearize", PASSIVE, "--outputs", "body.f", "--format", "json")
    assert rc == 0, err
    doc = json.loads(out)
    assert set(doc) >= {"model", "states", "inputs", "outputs", "point", "parameters", "A", "B", "C", "D",
                        "eigenvalues", "transfer_functions"}
    assert np.array(doc["A"]).shape == (4, 4) and np.array(doc["B"]).shape == (4, 1)
    assert np.array(doc["C"]).shape == (1, 4) and np.array(doc["D"]).shape == (1, 1)
    assert doc["parameters"] == {"ms": MS, "mu": MU, "ks": KS, "cs": CS, "kt": KT}
    assert doc["point"] == {"tyre.q": 0.0, "wheel.p": 0.0, "spring.q": 0.0, "body.p": 0.0, "v_road": 0.0}
    assert all(set(m) == {"re", "im", "wn_rad_s", "fn_hz", "zeta"} for m in doc["eigenvalues"])
    (tf,) = doc["transfer_functions"]
    np.testing.assert_allclose(tf["den"], DEN, rtol=1e-9)
    np.testing.assert_allclose(tf["num"], NUM, rtol=1e-9)


def test_linearize_latex(capsys):
    rc, out, err = bgc(capsys, "linearize", PASSIVE, "--outputs", "body.f", "--format", "latex")
    assert rc == 0, err
    lines = out.strip().splitlines()
    assert lines[0] == r"\begin{align*}" and lines[-1] == r"\end{align*}"
    assert r"\frac{" in out and "s^{4}" in out and "&=" in out
    # the denominator printed with 6 significant digits, highest power first
    assert "s^{4} + 31.3056s^{3} + 4955.56s^{2} + 18148.1s + 296296" in out
    assert "18148.1s + 296296}" in out


@pytest.mark.skipif(shutil.which("pdflatex") is None, reason="pdflatex is not installed")
@pytest.mark.parametrize("model", [PASSIVE, ROOT / "models" / "steering" / "epas_rig.yaml"],
                         ids=["passive_quarter_car", "epas_rig"])
def test_linearize_latex_matrices_compile(capsys, tmp_path, model):
    """A, B, C, D as bmatrix with x, u, y named; a model of more than 10 states has its
    matrices in blocks of 10 columns (bmatrix's limit); the fragment compiles in a host
    document with no line more than 5 pt past the text width."""
    rc, out, err = bgc(capsys, "linearize", model, "--format", "latex")
    assert rc == 0, err
    for name in "ABCD":
        assert re.search(rf"^{name}(_{{[^}}]*}})? &= \\begin{{bmatrix}}", out, re.M), name
    assert r"x &= \begin{bmatrix}" in out
    assert max(len(row.split("&")) for row in re.findall(r"\\begin\{bmatrix\}(.*?)\\end", out)
               for row in row.split(r"\\")) <= 10
    doc = "\n".join([r"\documentclass[10pt]{article}", r"\usepackage[margin=2cm]{geometry}",
                     r"\usepackage{amsmath}", r"\allowdisplaybreaks", r"\begin{document}", out,
                     r"\end{document}", ""])
    (tmp_path / "lin.tex").write_text(doc, encoding="utf-8")
    proc = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape",
                           "lin.tex"], cwd=tmp_path, capture_output=True, text=True, timeout=120)
    log = (tmp_path / "lin.log").read_text(encoding="utf-8", errors="replace")
    assert proc.returncode == 0, [ln for ln in log.splitlines() if ln.startswith("!")]
    widths = [float(w) for w in re.findall(r"Overfull \\hbox \(([0-9.]+)pt too wide\)", log)]
    assert max(widths, default=0.0) <= 5.0, widths


def test_set_changes_a_parameter(capsys):
    """--set cs=0: the undamped car, denominator s⁴ + 4955.6 s² + 296296 (no odd powers)."""
    rc, out, err = bgc(capsys, "linearize", PASSIVE, "--outputs", "body.f", "--set", "cs=0", "--format", "json")
    assert rc == 0, err
    doc = json.loads(out)
    assert doc["parameters"]["cs"] == 0.0
    np.testing.assert_allclose(doc["transfer_functions"][0]["den"], [1.0, 0.0, DEN[2], 0.0, DEN[4]], atol=1e-9)


def test_at_moves_the_operating_point_of_a_nonlinear_model(capsys):
    """Semi-active damper: at v_body = −0.1 m/s, v_wheel = 0 (compression rate 0.1 m/s) the
    sky-hook command 200 N is inside the dissipative range, so locally the damper is the
    pure sky-hook −c_sky·v_body and the s³ coefficient is c_sky/ms = 8.333; at
    v_body = 0.1 m/s, v_wheel = 0.2 m/s the command would feed power in, the damper gives
    c_min·f and the coefficient is c_min/ms + c_min/mu = 6.389 (1e-9)."""
    rc, out, err = bgc(capsys, "linearize", SEMI, "--outputs", "body.f", "--at", "body.p=-24", "--at", "wheel.p=0",
                       "--format", "json")
    assert rc == 0, err
    doc = json.loads(out)
    assert doc["point"]["body.p"] == -24.0
    assert doc["transfer_functions"][0]["den"][1] == pytest.approx(2000 / MS, rel=1e-9)
    rc, out, err = bgc(capsys, "linearize", SEMI, "--outputs", "body.f", "--at", "body.p=24", "--at", "wheel.p=7.2",
                       "--format", "json")
    assert rc == 0, err
    assert json.loads(out)["transfer_functions"][0]["den"][1] == pytest.approx(200 / MS + 200 / MU, rel=1e-9)


def test_scenario_gives_parameters_and_operating_point(capsys):
    rc, out, err = bgc(capsys, "linearize", PASSIVE, "--scenario", SUSP / "passive_quarter_car_road.yaml",
                       "--outputs", "body.f", "--format", "json")
    assert rc == 0, err
    doc = json.loads(out)
    assert set(doc["point"]) == {"tyre.q", "wheel.p", "spring.q", "body.p", "v_road"}
    np.testing.assert_allclose(doc["transfer_functions"][0]["den"], DEN, rtol=1e-9)


# ------------------------------------------------------------------ usage errors: exit 2

@pytest.mark.parametrize("args,expected", [
    (["--at", "nosuch=1"], r"--at nosuch: not a state, input or discrete variable \(states: tyre\.q, wheel\.p, "
                           r"spring\.q, body\.p; inputs: v_road\)"),
    (["--at", "body.p=abc"], r"--at body\.p: 'abc' is not a number"),
    (["--at", "body.p"], r"--at expects NAME=VALUE, got 'body\.p'"),
    (["--outputs", "body.x"], r"unknown variable 'body\.x'; did you mean 'body\.p'\?"),
    (["--outputs", "body.f,nosuch"], r"unknown variable 'nosuch'"),
    (["--inputs", "v_rod"], r"unknown input 'v_rod' \(inputs: v_road\)"),
    (["--set", "nosuch=1"], r"unknown parameter 'nosuch'"),
])
def test_linearize_usage_errors_exit_2(capsys, args, expected):
    rc, out, err = bgc(capsys, "linearize", PASSIVE, *args)
    assert rc == 2
    assert out == ""
    assert re.search(expected, err), err
    assert err.startswith("bgc: usage error: ")


@pytest.mark.parametrize("args,expected", [
    (["--outputs", "nosuch"], r"unknown variable 'nosuch'"),
    (["--at", "wheel.q=1"], r"--at wheel\.q: not a state, input or discrete variable"),
    (["--fmin", "10", "--fmax", "1"], r"need 0 < --fmin < --fmax"),
])
def test_freqresp_usage_errors_exit_2(capsys, tmp_path, args, expected):
    out_file = tmp_path / "x.h5"
    rc, out, err = bgc(capsys, "freqresp", PASSIVE, *args, "-o", out_file)
    assert rc == 2
    assert re.search(expected, err), err
    assert not out_file.exists()


def test_sensor_name_alone_is_an_output(capsys):
    rc, out, err = bgc(capsys, "linearize", PASSIVE, "--outputs", "v_body", "--format", "json")
    assert rc == 0, err


# ------------------------------------------------------------------ freqresp files

def test_freqresp_hdf5_opens_in_xarray_with_frequency_coordinate(capsys, tmp_path):
    out_file = tmp_path / "passive.h5"
    rc, out, err = bgc(capsys, "freqresp", PASSIVE, "--inputs", "v_road", "--outputs", "body.f,spring.e",
                       "--fmin", "0.1", "--fmax", "30", "--points", "120", "-o", out_file)
    assert rc == 0, err
    assert str(out_file) in out and "120 frequencies" in out
    with xr.open_dataset(out_file, engine="h5netcdf") as ds:
        assert "frequency" in ds.coords
        f = ds["frequency"].values
        assert ds.sizes["frequency"] == 120 and f[0] == pytest.approx(0.1) and f[-1] == pytest.approx(30.0)
        np.testing.assert_allclose(np.diff(np.log10(f)), np.log10(300) / 119, rtol=1e-9)     # log-spaced
        expected = {f"{o}:v_road.{q}" for o in ("body.f", "spring.e")
                    for q in ("magnitude", "magnitude_db", "phase", "real", "imag")}
        assert set(ds.data_vars) == expected
        assert all(v.dims == ("frequency",) for v in ds.data_vars.values())
        assert ds["body.f:v_road.phase"].attrs["units"] == "degree"      # UDUNITS, not "deg"
        assert ds["body.f:v_road.magnitude"].attrs["units"] == "1"        # (m/s)/(m/s)
        assert ds["spring.e:v_road.magnitude"].attrs["units"] == "N s/m"  # N/(m/s)
        s = 2j * np.pi * f
        H = np.polyval(NUM, s) / np.polyval(DEN, s)
        np.testing.assert_allclose(ds["body.f:v_road.magnitude"].values, np.abs(H), rtol=1e-9)
        np.testing.assert_allclose(ds["body.f:v_road.real"].values + 1j * ds["body.f:v_road.imag"].values, H,
                                   rtol=1e-9)


def test_freqresp_derivative_and_rad_per_s(capsys, tmp_path):
    """--derivative 2 inserts `.s2` into the names and multiplies by (jω)²; --unit rad/s
    takes the grid in rad/s."""
    out_file = tmp_path / "acc.h5"
    rc, out, err = bgc(capsys, "freqresp", PASSIVE, "--outputs", "body.f", "--inputs", "v_road", "--unit", "rad/s",
                       "--fmin", "1", "--fmax", "100", "--points", "50", "--derivative", "2", "-o", out_file)
    assert rc == 0, err
    with xr.open_dataset(out_file, engine="h5netcdf") as ds:
        w = ds["frequency"].values
        assert w[0] == pytest.approx(1.0) and w[-1] == pytest.approx(100.0)
        H = np.polyval(NUM, 1j * w) / np.polyval(DEN, 1j * w)
        np.testing.assert_allclose(ds["body.f:v_road.s2.magnitude"].values, w ** 2 * np.abs(H), rtol=1e-9)
        assert not any(name.startswith("body.f:v_road.magnitude") for name in ds.data_vars)


def test_freqresp_plot_writes_a_png(capsys, tmp_path):
    pytest.importorskip("matplotlib")
    out_file, png = tmp_path / "bode.h5", tmp_path / "bode.png"
    rc, out, err = bgc(capsys, "freqresp", PASSIVE, "--outputs", "body.f", "--points", "60", "-o", out_file,
                       "--plot", png)
    assert rc == 0, err
    assert f"wrote {png}" in out
    data = png.read_bytes()
    assert data[:8] == PNG_MAGIC and len(data) > 5000
    assert out_file.exists()
