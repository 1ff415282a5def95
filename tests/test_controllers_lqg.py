"""LQG design as users write it (issue 12): the cross weight N, the sampled-data
regulator, the Kalman filter over chosen sensors with per-channel noise, and the
design's matrices, against python-control's lqr/dlqr/dlqe, scipy's Riccati solvers and
plain-numpy recursions."""

from __future__ import annotations

import control
import numpy as np
import pytest
import scipy.integrate
import scipy.linalg as sla

from mrctl import structures
from mrctl.controllers.kalman import estimator_matrices, kalman_design
from mrctl.controllers.lqg import lqg_design, lqr_design, structure_model
from mrctl.exceptions import (
    InfeasibleDesign,
    NonFiniteError,
    ParameterError,
    SettingError,
    ShapeError,
)

T = 1e-3


def same_poles(a, b, rtol=1e-7):
    """Every pole of ``a`` near one of ``b`` and back (sorting complex pairs is fragile)."""
    a, b = np.asarray(a), np.asarray(b)
    d = np.abs(a[:, None] - b[None, :])
    scale = np.maximum(np.abs(a)[:, None], 1e-12)
    return a.size == b.size and bool(np.all((d / scale).min(axis=1) < rtol)
                                     and np.all((d / scale).min(axis=0) < rtol))


def cross_weight(s, c=0.3):
    """An admissible N = c sqrt(R) Q e_0 / sqrt(Q_00) per damper (c < 1): by
    Cauchy-Schwarz z'Qz >= (e_0'Qz)^2 / Q_00, so Q - N R^-1 N' stays semidefinite; it
    couples each damper force with the first-story shear."""
    d = lqr_design(s)
    col = d.Q[:, 0] / np.sqrt(d.Q[0, 0])
    return c * np.sqrt(d.R[0, 0]) * np.repeat(col[:, None], s.n_dampers, axis=1) \
        / np.sqrt(s.n_dampers)


@pytest.mark.parametrize("preset", ["three_story", "six_story"])
def test_lqr_with_cross_weight_is_python_controls(preset):
    s = getattr(structures.presets, preset)()
    m = structure_model(s)
    N = cross_weight(s)
    d = lqr_design(s, N=N)
    K, S, E = control.lqr(m.A, m.B, d.Q, d.R, N)
    assert np.allclose(d.K, K, rtol=1e-7, atol=1e-9 * np.abs(K).max())
    assert np.allclose(d.P, S, rtol=1e-7, atol=1e-9 * np.abs(S).max())
    assert same_poles(d.poles, E)
    # The Riccati equation with N, and K = R^-1 (B'P + N').
    res = (m.A.T @ d.P + d.P @ m.A
           - (d.P @ m.B + N) @ np.linalg.solve(d.R, m.B.T @ d.P + N.T) + d.Q)
    assert np.max(np.abs(res)) <= 1e-8 * np.max(np.abs(d.Q))
    # N changes the gain; N = 0 is no cross weight.
    d0 = lqr_design(s)
    assert np.max(np.abs(d.K - d0.K)) > 1e-3 * np.max(np.abs(d0.K))
    assert np.allclose(lqr_design(s, N=np.zeros_like(N)).K, d0.K, rtol=1e-9, atol=0)


def test_sampled_data_regulator_is_dlqr_of_the_integrated_cost():
    s = structures.presets.three_story()
    N = cross_weight(s)
    d = lqr_design(s, N=N, regulator="discrete", period=T)
    K, S, E = control.dlqr(d.Phi, d.Gamma, d.Q_d, d.R_d, d.N_d)
    assert np.allclose(d.K, K, rtol=1e-7, atol=1e-9 * np.abs(K).max())
    assert np.allclose(d.P, S, rtol=1e-7, atol=1e-9 * np.abs(S).max())
    assert same_poles(d.poles, E)
    # The integrated cost, by quadrature: W_d = int_0^T e^{F't} W e^{Ft} dt.
    m = structure_model(s)
    nz, nd = m.B.shape
    F = np.zeros((nz + nd, nz + nd))
    F[:nz, :nz], F[:nz, nz:] = m.A, m.B
    W = np.block([[d.Q, N], [N.T, d.R]])
    Wd, _ = scipy.integrate.quad_vec(lambda t: sla.expm(F.T * t) @ W @ sla.expm(F * t), 0, T,
                                     epsabs=0, epsrel=1e-12)
    got = np.block([[d.Q_d, d.N_d], [d.N_d.T, d.R_d]])
    assert np.allclose(got, Wd, rtol=1e-9, atol=1e-12 * np.abs(Wd).max())
    assert np.allclose(d.Phi, sla.expm(m.A * T), rtol=1e-12, atol=1e-14)
    # It tends to the continuous regulator as the period shrinks, at first order (the
    # held force lags the state by half a period on average).
    Kc = lqr_design(s, N=N).K
    errs = [np.max(np.abs(lqr_design(s, N=N, regulator="discrete", period=h).K - Kc))
            / np.max(np.abs(Kc)) for h in (4e-3, 1e-3, 2.5e-4)]
    assert 3.5 < errs[0] / errs[1] < 4.5 and 3.5 < errs[1] / errs[2] < 4.5, errs
    assert errs[2] < 0.01, errs


@pytest.mark.parametrize("sensors,noise", [
    (None, None),
    ([("acc", 0), ("acc", 2)], 0.02),
    ([("acc", 0), ("stroke", 0), ("drift", 1)], {"acc": 0.04, "stroke": 1e-8, "drift": 4e-8}),
    ([("stroke", 0), ("stroke_velocity", 0)], [1e-8, 1e-6]),
])
def test_kalman_filter_is_python_controls_dlqe(sensors, noise):
    s = structures.presets.three_story()
    kf = kalman_design(s, T, sensors=sensors, noise=noise)
    nz = 2 * s.n_dof
    L_pred, P, E = control.dlqe(kf.Phi, np.eye(nz), kf.C_m, kf.Q_d, kf.R_d)
    # python-control's L is the predictor gain, Phi times the current-estimate gain.
    assert np.allclose(kf.Phi @ kf.L, L_pred, rtol=1e-6, atol=1e-9 * np.abs(L_pred).max())
    assert np.allclose(kf.P, P, rtol=1e-6, atol=1e-9 * np.abs(P).max())
    assert same_poles(kf.poles, E)
    assert np.abs(kf.poles).max() < 1
    # The measurement noise: intensities over the period.
    V = np.diag(kf.R_d) * T
    if noise is None:
        assert np.allclose(V, 1 / 25)
    elif isinstance(noise, dict):
        assert np.allclose(V, [noise[k] for k, _ in kf.sensors])
    else:
        assert np.allclose(V, np.broadcast_to(noise, V.shape))
    # Process noise: a unit white a_g through E over one period (quadrature).
    m = structure_model(s)
    Qd, _ = scipy.integrate.quad_vec(lambda t: sla.expm(m.A * t) @ m.E @ m.E.T
                                     @ sla.expm(m.A.T * t), 0, T, epsabs=0, epsrel=1e-12)
    assert np.allclose(kf.Q_d, Qd, rtol=1e-8, atol=1e-12 * np.abs(Qd).max())


def test_the_sensors_read_what_they_say():
    # Dampers (0, 2) and (1, 2) on a three-floor chain: strokes q_2 and q_2 - q_1.
    b = structures.presets.six_story()
    s = structures.Structure(M=b.M[:3, :3], C=b.C[:3, :3], K=b.K[:3, :3],
                             dampers=[(0, 2), (1, 2)])
    kf = kalman_design(s, T, sensors=[("stroke", 1), ("acc", 2), ("stroke_velocity", 0)],
                       noise=1e-6)
    assert kf.channels == [("q", 0), ("q", 1), ("acc", 2), ("qd", 1)]
    rng = np.random.default_rng(1)
    z, f = rng.normal(size=6), rng.normal(size=2)
    loop = {("q", i): z[i] for i in range(3)} | {("qd", i): z[3 + i] for i in range(3)}
    m = structure_model(s)
    loop |= {("acc", i): (m.C_y @ z + m.D_y @ f)[i] for i in range(3)}
    y_loop = np.array([loop[c] for c in kf.channels])
    want = np.array([z[1] - z[0], (m.C_y @ z + m.D_y @ f)[2], z[4]])
    assert np.allclose(kf.S @ y_loop, want, rtol=1e-14)
    assert np.allclose(kf.C_m @ z + kf.D_m @ f, want, rtol=1e-12)


def test_estimate_converges_with_exact_measurements():
    """Noise-free sensors, the exact sampled model, random forces: the filter (run as
    the discrete system the loop will run) recovers the state."""
    s = structures.presets.three_story()
    kf = kalman_design(s, T, sensors=[("acc", 0), ("stroke", 0)],
                       noise={"acc": 0.04, "stroke": 1e-6})
    tau = -T / np.log(np.abs(kf.poles).max())  # slowest error mode: 0.88 s
    assert 0.5 < tau < 1.5
    A, B, C, D, outs = estimator_matrices(kf)
    assert outs == [("acc", 0), ("q", 0), ("force", 0)]
    m = structure_model(s)
    rng = np.random.default_rng(4)
    z, x = rng.normal(size=6) * 1e-2, np.zeros(6)
    for k in range(int(25 * tau / T)):
        f = rng.normal(size=1) * 50.0
        y = np.concatenate([(m.C_y @ z + m.D_y @ f)[:1], z[:1], f])
        zhat = C @ x + D @ y
        x = A @ x + B @ y
        err = np.max(np.abs(zhat - z)) / np.max(np.abs(z))
        if k == 0:
            err0 = err
        z = kf.Phi @ z + kf.Gamma @ f
    assert err < 1e-8 and err0 > 0.1, (err, err0)


def test_lqg_compensator_and_separation():
    """The commanded-force LQG on the sampled plant, whose sensors at t_k see the force
    held since t_{k-1}: the closed-loop poles are the regulator's, the estimator's and
    the held force's (at 0): the separation principle."""
    s = structures.presets.three_story()
    d = lqg_design(s, T, regulator="discrete", force="commanded",
                   sensors=[("acc", 0), ("acc", 1), ("acc", 2)])
    assert d.outputs == [("acc", 0), ("acc", 1), ("acc", 2)]
    kf = d.kalman
    Cy, Dy = kf.C_m, kf.D_m
    nz, nd, nx = 6, 1, d.A.shape[0]
    assert nx == nz + nd
    # y = Cy z + Dy fp;  f = C x + D y;  z' = Phi z + Gamma f;  fp' = f;  x' = A x + B y.
    Y = np.hstack([Cy, Dy, np.zeros((3, nx))])
    Sx = np.hstack([np.zeros((nx, nz + nd)), np.eye(nx)])
    F = d.C @ Sx + d.D @ Y
    Z = np.hstack([kf.Phi, np.zeros((nz, nd + nx))]) + kf.Gamma @ F
    X = d.A @ Sx + d.B @ Y
    closed = np.linalg.eigvals(np.vstack([Z, F, X]))
    # Two memories of the held force (the plant's and the controller's): poles at 0.
    want = np.concatenate([d.regulator_poles, d.estimator_poles, np.zeros(2 * nd)])
    assert closed.size == want.size
    dist = np.abs(closed[:, None] - want[None, :]).min(axis=1)
    assert dist.max() < 1e-6, dist
    assert np.abs(closed).max() < 1


def test_measured_force_lqg_matches_the_explicit_recursion():
    s = structures.presets.six_story()
    N = cross_weight(s, 0.2)
    d = lqg_design(s, T, N=N, sensors=[("acc", 0), ("acc", 5), ("stroke", 1)],
                   noise={"acc": 0.05, "stroke": 1e-8})
    kf = d.kalman
    rng = np.random.default_rng(2)
    x, zbar = np.zeros(12), np.zeros(12)
    for _ in range(50):
        y_ch = rng.normal(size=len(kf.channels))
        f = rng.normal(size=2)
        y = kf.S @ y_ch
        zhat = zbar + kf.L @ (y - kf.C_m @ zbar - kf.D_m @ f)
        want = -d.K @ zhat
        u = np.concatenate([y_ch, f])
        got = d.C @ x + d.D @ u
        x = d.A @ x + d.B @ u
        zbar = kf.Phi @ zhat + kf.Gamma @ f
        assert np.allclose(got, want, rtol=1e-9, atol=1e-9 * np.abs(want).max())
    assert np.array_equal(d.N, N) and d.P.shape == (12, 12)


def test_bad_designs_are_named():
    s = structures.presets.three_story()
    N = cross_weight(s)
    for kw, err, arg in [({"N": np.ones((5, 1))}, ShapeError, "N"),
                         ({"N": N * np.nan}, NonFiniteError, "N"),
                         ({"N": N * 1e3}, ParameterError, "N"),
                         ({"regulator": "h2"}, SettingError, "regulator"),
                         ({"regulator": "discrete"}, SettingError, "period")]:
        with pytest.raises(err) as e:
            lqr_design(s, **kw)
        assert e.value.argument == arg, kw
    for kw, err, arg in [({"sensors": [("acc", 3)]}, SettingError, "sensors"),
                         ({"sensors": [("velocity", 0)]}, SettingError, "sensors"),
                         ({"sensors": []}, SettingError, "sensors"),
                         ({"sensors": [("acc", 0), ("acc", 0)]}, SettingError, "sensors"),
                         ({"sensors": [("stroke", 0)]}, ParameterError, "noise"),
                         ({"sensors": [("acc", 0)], "noise": [1.0, 2.0]}, ParameterError,
                          "noise"),
                         ({"sensors": [("acc", 0), ("q", 0)], "noise": {"acc": 1.0}},
                          ParameterError, "noise"),
                         ({"noise": 0.0}, ParameterError, "noise"),
                         ({"noise": np.nan}, NonFiniteError, "noise"),
                         ({"force": "guessed"}, SettingError, "force"),
                         ({"S_ag": -1.0}, ParameterError, "S_ag")]:
        with pytest.raises(err) as e:
            kalman_design(s, T, **kw)
        assert e.value.argument == arg, kw
    with pytest.raises(ParameterError) as e:
        estimator_matrices(kalman_design(s, T, force="commanded"))
    assert e.value.argument == "K"
    # A sensor that cannot see an undamped mode: two uncoupled floors, one measured.
    b = structures.Structure(M=np.eye(2), C=np.zeros((2, 2)), K=np.diag([2.0, 1.0]),
                             dampers=[(0, 1)])
    with pytest.raises(InfeasibleDesign) as e:
        kalman_design(b, T, sensors=[("q", 0)], noise=1e-6)
    assert e.value.argument == "sensors"
