"""The linear-feedback controller and its voltage laws (mrctl.controllers.LinearFeedback)
against the numpy reference on random measurement sequences, the ground velocity and
displacement the engine gives controllers, and the checks before a run."""

from __future__ import annotations

import numpy as np
import pytest
from reference import ctl_linear_feedback as ref
from scipy.integrate import solve_ivp

import mrctl
from mrctl import _core, records, structures
from mrctl.controllers import LinearFeedback
from mrctl.dampers import presets
from mrctl.exceptions import ParameterError, SettingError, ShapeError

N, ND, K = 3, 2, 400
D_S = np.array([[1.0, 0.0, 0.0], [-1.0, 1.0, 0.0]])


def random_measurements(seed: int, k: int = K) -> dict:
    rng = np.random.default_rng(seed)
    t = np.arange(k) * 1e-3
    # Smooth-ish random motion so the z observer sees realistic velocities.
    base = np.cumsum(rng.normal(size=(k, N)), axis=0) * 1e-4
    return {"t": t, "q": base, "qd": np.gradient(base, t, axis=0),
            "acc": rng.normal(size=(k, N)), "ag": rng.normal(size=k),
            "vg": rng.normal(size=k) * 0.1, "xg": rng.normal(size=k) * 0.01,
            "force": rng.normal(size=(k, ND)) * 500.0,
            "force_physical": rng.normal(size=(k, ND)) * 10.0}


def run_core(c: LinearFeedback, m: dict, v_max=(5.0, 5.0), s_l=(7.25, 7.25), s_f=(60.0, 60.0)):
    return _core.controller_samples(c, n=N, n_d=ND, dt=c.period, v_max=list(v_max),
                                    s_l=list(s_l), s_f=list(s_f), d_s=D_S, l_s=[1.0] * N, **m)


OUTPUTS = [("drift", 1), ("drift_velocity", 0), ("acc", 2), ("abs_q", 0), ("abs_qd", 1),
           ("force", 1), ("ag", 0), ("vg", 0), ("xg", 0)]


def system(seed: int, nx: int):
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(nx, nx))
    A *= 0.9 / max(1e-12, np.max(np.abs(np.linalg.eigvals(A)))) if nx else 1.0
    return (A, rng.normal(size=(nx, len(OUTPUTS))), rng.normal(size=(ND, nx)) * 100,
            rng.normal(size=(ND, len(OUTPUTS))) * 100)


@pytest.mark.parametrize("law", ["direct", "clipped", "modified-clipped"])
@pytest.mark.parametrize("nx", [0, 4])
def test_laws_match_the_reference(law, nx):
    A, B, C, D = system(nx + 10, nx)
    if nx == 0:
        A, B, C = np.zeros((0, 0)), np.zeros((0, len(OUTPUTS))), np.zeros((ND, 0))
    c = LinearFeedback(OUTPUTS, A, B, C, D, law=law, period=1e-3, f_max=[300.0, 400.0])
    m = random_measurements(nx)
    got = run_core(c, m)
    want = ref.commands(OUTPUTS, A, B, C, D, law, m, v_max=[5.0, 5.0], period=1e-3,
                        f_max=[300.0, 400.0])
    scale = max(1.0, np.max(np.abs(want)))
    assert np.max(np.abs(got - want)) <= 1e-9 * scale
    if law != "direct":  # the clipped laws are active part of the time, idle the rest
        assert 0.05 < np.mean(got > 0) < 0.95


def test_bouc_wen_inversion_matches_the_reference():
    damper = presets.rd1005()
    p = damper.params
    A, B, C, D = system(3, 2)
    c = LinearFeedback(OUTPUTS, A, B, C, D, law="bouc-wen-inverse", period=1e-3,
                       models=[damper, damper], eps=1e-6)
    m = random_measurements(7)
    got = run_core(c, m)
    want = ref.commands(OUTPUTS, A, B, C, D, "bouc-wen-inverse", m, v_max=[5.0, 5.0],
                        period=1e-3, models=[p, p], d_s=D_S, s_l=[7.25, 7.25],
                        s_f=[60.0, 60.0])
    assert np.max(np.abs(got - want)) <= 1e-9 * max(1.0, np.max(np.abs(want)))


@pytest.mark.parametrize("alphas", [None, ([8.66, 33.27], [8.66, 182.65])])
@pytest.mark.parametrize("nx", [0, 4])
def test_magnitude_law_matches_the_reference(alphas, nx):
    """6.9 / 6.31 read with |U_d| (docs/seed-readings.md): the reference solves
    |U_d| = alpha_a + alpha_b v per sample; without alphas, on while |f_c| > |f|."""
    A, B, C, D = system(nx + 20, nx)
    if nx == 0:
        A, B, C = np.zeros((0, 0)), np.zeros((0, len(OUTPUTS))), np.zeros((ND, 0))
    if alphas is None:  # a demand of the order of the measured force: the law switches
        C, D = C / 100, D / 100
    kw = {} if alphas is None else dict(alpha_a=alphas[0], alpha_b=alphas[1])
    c = LinearFeedback(OUTPUTS, A, B, C, D, law="magnitude", period=1e-3, **kw)
    m = random_measurements(nx + 3)
    got = run_core(c, m)
    want = ref.commands(OUTPUTS, A, B, C, D, "magnitude", m, v_max=[5.0, 5.0], period=1e-3,
                        **kw)
    assert np.max(np.abs(got - want)) <= 1e-9 * max(1.0, np.max(np.abs(want)))
    if alphas is None:
        assert c.requires[-1] == "force" or "force" in c.requires
        assert 0.05 < np.mean(got > 0) < 0.95
    else:  # the sign of the demand does not matter: -f_c gives the same command
        neg = LinearFeedback(OUTPUTS, A, B, -C, -D, law="magnitude", period=1e-3, **kw)
        assert np.array_equal(run_core(neg, m), got)


def test_magnitude_law_bad_input():
    with pytest.raises(ParameterError, match="alpha_b"):
        LinearFeedback([("qd", 0)], [], [], [], [[1.0]], law="magnitude", period=1e-3,
                       alpha_a=1.0)
    with pytest.raises(ParameterError, match="alpha_b"):
        LinearFeedback([("qd", 0)], [], [], [], [[1.0]], law="magnitude", period=1e-3,
                       alpha_a=1.0, alpha_b=0.0)
    with pytest.raises(ParameterError, match="alpha_a"):
        LinearFeedback([("qd", 0)], [], [], [], [[1.0]], law="magnitude", period=1e-3,
                       alpha_a=-1.0, alpha_b=1.0)
    with pytest.raises(ParameterError, match="magnitude"):
        LinearFeedback([("qd", 0)], [], [], [], [[1.0]], law="clipped", period=1e-3,
                       alpha_a=1.0, alpha_b=1.0)


def test_observer_tracks_the_exact_z():
    """With the desired force set to reproduce the model, the inversion returns the
    voltage back; here, the observer's z against a tight solve_ivp of 2.4 with the same
    piecewise-linear velocity (RK4 substeps of 1e-4 s: agreement to 1e-6 of the bound)."""
    p = presets.rd1005().params
    t = np.arange(2001) * 1e-3
    xd = 0.05 * np.sin(2 * np.pi * 2.0 * t)
    zs = [0.0]
    for k in range(1, t.size):
        zs.append(ref.observer_step(zs[-1], xd[k - 1], xd[k], 1e-3, p))
    sol = solve_ivp(lambda s, z: [ref.zdot(z[0], np.interp(s, t, xd), p)], (0, t[-1]), [0.0],
                    t_eval=t, rtol=1e-11, atol=1e-13, max_step=5e-4)
    bound = (p["kappa"] / (p["phi"] + p["beta"])) ** (1 / p["n"])
    assert np.max(np.abs(np.array(zs) - sol.y[0])) < 1e-6 * bound


def test_zero_gain_is_passive_off_bitwise():
    s, d = structures.presets.three_story(), [presets.rd1005()]
    rec = records.bundled("el-centro").scaled(0.4)
    kw = dict(s_l=7.25, s_f=60.0, with_uncontrolled=False)
    off = mrctl.simulate(s, d, "passive-off", rec, **kw)
    c = LinearFeedback([("qd", 0)], [], [], [], [[0.0]], law="direct", period=5e-4)
    zero = mrctl.simulate(s, d, c, rec, **kw)
    assert np.array_equal(off.q, zero.q)


def test_dissipative_feedback_reduces_drift():
    """f_c = c x_dot of the damper (positive resists): clipped and inverted laws cut the
    passive-off drift by more than half on El Centro x 0.4."""
    s, d = structures.presets.three_story(), [presets.rd1005()]
    rec = records.bundled("el-centro").scaled(0.4)
    kw = dict(s_l=7.25, s_f=60.0, with_uncontrolled=False)
    off = mrctl.simulate(s, d, "passive-off", rec, **kw).indices["J3"]
    for law in ("clipped", "modified-clipped", "bouc-wen-inverse"):
        c = LinearFeedback([("drift_velocity", 0)], [], [], [], [[2e5]], law=law, period=1e-3,
                           f_max=1500 * 60.0, models=d)
        r = mrctl.simulate(s, d, c, rec, **kw)
        assert r.indices["J3"] < 0.5 * off, law


def test_ground_motion_is_the_exact_integral():
    """The vg, xg controllers see: for a_g = a0 + a1 t (exactly linear between samples)
    the integrals from rest are closed form, at every step (a direct law copies them into
    the command history)."""
    t = np.arange(201) * 0.01
    ag = 0.3 + 0.7 * t
    s, d = structures.presets.three_story(), [presets.rd1005()]
    for name, exact in (("vg", lambda x: 0.3 * x + 0.35 * x ** 2),
                        ("xg", lambda x: 0.15 * x ** 2 + 0.7 / 6 * x ** 3)):
        c = LinearFeedback([(name, 0)], [], [], [], [[1.0]], law="direct", period=5e-4)
        r = mrctl.simulate(s, d, c, (t, ag), with_uncontrolled=False, v_max=1e3)
        assert np.max(np.abs(r.v[:, 0] - exact(r.t))) < 1e-12, name


def test_baseline_ground_motion_is_passed():
    s, d = structures.presets.three_story(), [presets.rd1005()]
    rec = records.bundled("el-centro").scaled(0.4)
    c = LinearFeedback([("xg", 0)], [], [], [], [[1.0]], law="direct", period=0.01)
    r = mrctl.simulate(s, d, c, rec, with_uncontrolled=False, v_max=1e3, ground_motion="baseline")
    g = rec.ground_motion()
    k = np.searchsorted(r.t, 10.0)
    assert abs(r.v[k, 0] - np.interp(r.t[k], g.t, g.displacement)) < 1e-12
    assert abs(r.v[-1, 0]) < 1e-9  # the corrected ground ends at rest


def test_bad_input():
    with pytest.raises(SettingError, match="law"):
        LinearFeedback([("qd", 0)], [], [], [], [[1.0]], law="bang", period=1e-3)
    with pytest.raises(ShapeError, match="D"):
        LinearFeedback([("qd", 0), ("q", 0)], [], [], [], [[1.0]], law="clipped", period=1e-3)
    with pytest.raises(SettingError, match="outputs"):
        LinearFeedback([("speed", 0)], [], [], [], [[1.0]], law="clipped", period=1e-3)
    with pytest.raises(ParameterError, match="f_max"):
        LinearFeedback([("qd", 0)], [], [], [], [[1.0]], law="modified-clipped", period=1e-3)
    with pytest.raises(ParameterError, match="models"):
        LinearFeedback([("qd", 0)], [], [], [], [[1.0]], law="bouc-wen-inverse", period=1e-3,
                       models=[presets.bingham_prototype_3v()]
                       if hasattr(presets, "bingham_prototype_3v") else [object()])
    with pytest.raises(SettingError, match="period"):
        LinearFeedback([("qd", 0)], [], [], [], [[1.0]], law="clipped", period=0.0)
    s, d = structures.presets.three_story(), [presets.rd1005()]
    rec = records.bundled("el-centro")
    far = LinearFeedback([("qd", 7)], [], [], [], [[1.0]], law="clipped", period=1e-3)
    with pytest.raises(SettingError, match="floor"):
        mrctl.simulate(s, d, far, rec, with_uncontrolled=False)
    c = LinearFeedback([("acc", 0)], [], [], [], [[1.0]], law="clipped", period=1e-3)
    with pytest.raises(SettingError, match="needs acc, force"):
        mrctl.simulate(s, d, c, rec, measured=("q", "qd"))
    with pytest.raises(SettingError, match="period"):
        mrctl.simulate(s, d, LinearFeedback([("acc", 0)], [], [], [], [[1.0]], law="clipped",
                                            period=7.7e-4), rec)
