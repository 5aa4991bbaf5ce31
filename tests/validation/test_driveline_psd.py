"""Power-split device (models/lib/power_split_device.yaml; chapter §7.2, Eq. 6.90-6.94,
Fig. 6.80) on its rig models/driveline/psd_rig.yaml, against the gear kinematics written
from the tooth counts, the lossless torque ratios and the power balance, and against the
rig's equations of motion derived here by hand (Lagrange, two degrees of freedom).

Kinematics (Eq. 6.92, Willis): N_s ω_s + N_r ω_r = (N_s + N_r) ω_a, here with the tooth
counts N_s = 30, N_r = 78, independent of the form factor n the model uses; Eq. 6.94 with
n = N_s/N_p, N_p = (N_r − N_s)/2 = 24 is the same relation divided by N_p.
"""
from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import expm

NS, NR = 30.0, 78.0
NP = (NR - NS) / 2
N = NS / NP
SCENARIO = "driveline/psd_rig_drive.yaml"


@pytest.fixture(scope="module")
def run(run_scenario):
    return run_scenario(SCENARIO)


def sig(r, name):
    return r.signal(name).values


def test_tooth_counts_and_form_factor(run):
    """Eq. 6.93 gives N_p = 24 and n = 1.25; the moduli n, 2 + n, 2(1 + n) = 1.25, 3.25, 4.5."""
    assert sig(run, "psd.N_p")[0] == 24.0 and NP == 24.0
    assert sig(run, "psd.n_ff")[0] == pytest.approx(1.25, rel=1e-15)
    assert (N, 2 + N, 2 * (1 + N)) == (1.25, 3.25, 4.5)


def test_willis_relation_at_every_output_time(run):
    """N_s ω_s + N_r ω_r − (N_s + N_r) ω_a = 0 and Eq. 6.94 at every output time.

    The constraint is built into the junction structure (the ring is in derivative causality:
    its speed is computed from the other two), so it holds to rounding: 1e-12 of
    N_r·max|ω| (a wrong modulus would leave a residual of the order of the speeds, which reach
    870 rad/s; measured 1e-16 relative). The speeds really differ (the device splits).
    """
    w_s, w_r, w_a = sig(run, "sun.f"), sig(run, "ring.f"), sig(run, "carrier.f")
    scale = NR * max(np.abs(w_s).max(), np.abs(w_r).max(), np.abs(w_a).max())
    assert np.abs(NS * w_s + NR * w_r - (NS + NR) * w_a).max() < 1e-12 * scale
    assert np.abs(N * w_s + (2 + N) * w_r - 2 * (1 + N) * w_a).max() < 1e-12 * scale / NP
    # Eq. 6.92 in the chapter's ratio form, where the ring does not turn with the carrier
    k = np.abs(w_r - w_a) > 1.0
    np.testing.assert_allclose((w_s[k] - w_a[k]) / (w_r[k] - w_a[k]), -NR / NS, rtol=1e-10)
    assert np.ptp(w_s - w_a) > 50.0 and np.ptp(w_r - w_a) > 10.0


def test_lossless_torque_ratios(run):
    """Torques on the device (power-in sense) τ_s : τ_r : τ_a = n : (2 + n) : −2(1 + n), i.e.
    τ_s/τ_a = −N_s/(N_s + N_r), τ_r/τ_a = −N_r/(N_s + N_r) (from the virtual power of an ideal
    gear with Willis' constraint). Same states, rounding only: 1e-12 of the largest torque."""
    t_s, t_r, t_a = sig(run, "psd.tf_s.in.e"), sig(run, "psd.tf_r.in.e"), sig(run, "psd.tf_a.in.e")
    tol = 1e-12 * max(np.abs(t_s).max(), np.abs(t_r).max(), np.abs(t_a).max())
    assert np.abs(t_a).min() > 10.0
    np.testing.assert_allclose(t_s, -NS / (NS + NR) * t_a, rtol=0, atol=tol)
    np.testing.assert_allclose(t_r, -NR / (NS + NR) * t_a, rtol=0, atol=tol)
    # n + (2 + n) − 2(1 + n) = 0: a free planetary set passes no torque to its housing
    np.testing.assert_allclose(t_s + t_r + t_a, np.zeros_like(t_a), rtol=0, atol=tol)


def test_power_in_equals_power_out(run):
    """τ_s ω_s + τ_r ω_r + τ_a ω_a = 0: the device neither stores nor dissipates. The three
    powers reach 15 kW; the sum vanishes to rounding (1e-12 of the largest), and all sign
    the sun power changes sign (MG1 generating, then motoring)."""
    p = [sig(run, f"psd.tf_{m}.in.e") * sig(run, f"{shaft}.f")
         for m, shaft in (("s", "sun"), ("r", "ring"), ("a", "carrier"))]
    scale = max(np.abs(x).max() for x in p)
    assert scale > 1e3
    assert np.abs(p[0] + p[1] + p[2]).max() < 1e-12 * scale
    # the engine always drives, the ring always takes power out, MG1 generates and motors
    assert p[2][1:].min() > 0 and p[1][1:].max() < 0 and p[0].min() < -1e3 and p[0].max() > 1e3
    assert run.energy_balance["relative_residual"] < 1e-9


def hand_system(r):
    """Generalised speeds q = (ω_s, ω_a); ω_r = (2(1 + n) ω_a − n ω_s)/(2 + n). Lagrange:
    (Tᵀ J T) dq/dt = Tᵀ (τ_ext − b T q), T the map from q to (ω_s, ω_a, ω_r)."""
    p = {k: v for k, (v, _) in r.parameters.items()}
    T = np.array([[1.0, 0.0], [0.0, 1.0], [-N / (2 + N), 2 * (1 + N) / (2 + N)]])
    J = np.diag([p["J_s"], p["J_a"], p["J_r"]])
    b = np.diag([p["b_s"], p["b_a"], p["b_r"]])
    M = T.T @ J @ T
    return -np.linalg.solve(M, T.T @ b @ T), np.linalg.solve(M, T.T), T


def test_dynamics_match_hand_derived_system(run):
    """Speeds equal the exact solution of the linear hand system for the piecewise-constant
    torques (switches at 1 s and 2 s): x(t) = e^{AΔt} x_k + A⁻¹(e^{AΔt} − I) B u_k. Tolerance
    1e-6 of the peak speed: Radau at rtol 1e-9 on a 2-state linear system (measured ~1e-10)."""
    A, B, T = hand_system(run)
    Ainv = np.linalg.inv(A)

    def advance(x, dt, u):
        E = expm(A * dt)
        return E @ x + Ainv @ (E - np.eye(2)) @ B @ u

    pieces = [(0.0, np.array([-27.78, 100.0, 0.0])), (1.0, np.array([-27.78, 100.0, -50.0])),
              (2.0, np.array([10.0, 100.0, -50.0]))]
    starts, x = [], np.zeros(2)
    for k, (t0, u) in enumerate(pieces):
        starts.append(x)
        if k + 1 < len(pieces):
            x = advance(x, pieces[k + 1][0] - t0, u)
    exact = []
    for t in run.time:
        k = max(i for i, (t0, _) in enumerate(pieces) if t >= t0 - 1e-12)
        exact.append(T @ advance(starts[k], t - pieces[k][0], pieces[k][1]))
    exact = np.array(exact).T
    got = np.array([sig(run, "sun.f"), sig(run, "carrier.f"), sig(run, "ring.f")])
    err = np.abs(got - exact).max() / np.abs(exact).max()
    assert err < 1e-6, err
    print(f'relative error against the hand system: {err:.2e}')
