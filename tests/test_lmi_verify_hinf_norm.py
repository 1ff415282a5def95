"""Hinf norm by Hamiltonian iteration (Bruinsma & Steinbuch 1990) against a dense
refined frequency sweep, a closed form, and python-control where it works."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from mrctl.lmi import hinf_norm, presets
from mrctl.lmi.verify import closed_loop, hamiltonian_imaginary_frequencies


def sigma_max(A, B, C, D, w):
    G = C @ np.linalg.solve(1j * w * np.eye(A.shape[0]) - A, B) + D
    return np.linalg.norm(G, 2)


def refined_sweep(A, B, C, D, n=4000):
    """Dense log sweep, then a bounded scalar maximization around every local peak."""
    poles = np.abs(np.linalg.eigvals(A))
    w = np.geomspace(poles.min() / 100, poles.max() * 100, n)
    s = np.array([sigma_max(A, B, C, D, x) for x in w])
    best, wbest = s.max(), w[s.argmax()]
    for k in np.flatnonzero((s[1:-1] >= s[:-2]) & (s[1:-1] >= s[2:])) + 1:
        res = minimize_scalar(lambda x: -sigma_max(A, B, C, D, x), bounds=(w[k - 1], w[k + 1]),
                              method="bounded", options={"xatol": 1e-12 * w[k]})
        if -res.fun > best:
            best, wbest = -res.fun, res.x
    return best, wbest, s.max()


def test_single_mode_closed_form():
    wn, zeta = 6.87, 0.003
    A = np.array([[0.0, 1.0], [-wn ** 2, -2 * zeta * wn]])
    norm, w = hinf_norm(A, [[0.0], [1.0]], [[1.0, 0.0]], [[0.0]])
    exact = 1.0 / (2 * zeta * wn ** 2 * np.sqrt(1 - zeta ** 2))
    assert abs(norm / exact - 1) < 1e-8
    assert abs(w / (wn * np.sqrt(1 - 2 * zeta ** 2)) - 1) < 1e-6


def test_three_story_open_loop_and_seed_gain():
    p = presets.three_story_problem().plant
    norm, w = hinf_norm(p.A, p.B2, p.C1, p.D12)
    ref, wref, coarse = refined_sweep(p.A, p.B2, p.C1, p.D12)
    assert abs(norm / ref - 1) < 1e-7 and abs(w / wref - 1) < 1e-5
    # docs/seed-readings.md #12: 2.048e5 at 6.87 rad/s (0.3 % damping).
    assert abs(norm / 2.048e5 - 1) < 1e-3 and abs(w - 6.87) < 0.01
    # A 200-point sweep misses the 0.3 %-damped peak by far.
    w200 = np.geomspace(0.1, 1000, 200)
    assert max(sigma_max(p.A, p.B2, p.C1, p.D12, x) for x in w200) < 0.8 * norm
    Acl, B, C, D, _ = closed_loop(p, presets.SEED_K)
    n_seed, _ = hinf_norm(Acl, B, C, D)
    assert abs(n_seed / refined_sweep(Acl, B, C, D)[0] - 1) < 1e-7
    assert abs(n_seed / norm - 1) < 1e-3  # the seed's K leaves the peak within 0.1 %


def test_hamiltonian_frequencies_cross_the_gain():
    p = presets.three_story_problem().plant
    norm, w = hinf_norm(p.A, p.B2, p.C1, p.D12)
    crossings = hamiltonian_imaginary_frequencies(p.A, p.B2, p.C1, p.D12, 0.5 * norm)
    assert crossings.size >= 2
    for x in crossings:
        assert abs(sigma_max(p.A, p.B2, p.C1, p.D12, x) / (0.5 * norm) - 1) < 1e-6
    assert hamiltonian_imaginary_frequencies(p.A, p.B2, p.C1, p.D12, 1.000001 * norm).size == 0


def test_against_python_control():
    control = pytest.importorskip("control")
    p = presets.three_story_problem().plant
    sys = control.ss(p.A, p.B2, p.C1, p.D12)
    try:
        ref = control.linfnorm(sys)[0]
    except Exception as err:  # linfnorm needs slycot (ab13dd)
        pytest.skip(f"python-control linfnorm unavailable: {err}")
    assert abs(hinf_norm(p.A, p.B2, p.C1, p.D12)[0] / ref - 1) < 1e-6
