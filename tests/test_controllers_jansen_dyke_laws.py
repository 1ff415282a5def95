"""The laws of Jansen & Dyke's (2000) comparison that issue 12 adds (maximum energy
dissipation; modulated homogeneous friction, Inaudi 1997), the estimator-fed state law,
and the suspension's skyhook (Karnopp et al. 1974) and groundhook (Valasek et al. 1997):
each compiled law against its independent numpy reference in tests/reference/ on
random measurement sequences, the registry names, and bad input."""

from __future__ import annotations

import numpy as np
import pytest
from ctl_common import RTHT, core_commands, first_seconds, random_measurements
from reference import ctl_estimated as ref_est
from reference import ctl_hooks as ref_hooks
from reference import ctl_maximum_energy_dissipation as ref_med
from reference import ctl_modulated_homogeneous_friction as ref_mhf
from reference import suspension_rig as ref_rig

import mrctl
from mrctl import controllers, structures
from mrctl.controllers import (
    Estimated,
    Lyapunov,
    MaximumEnergyDissipation,
    ModulatedHomogeneousFriction,
)
from mrctl.controllers.modulated_homogeneous_friction import friction_gain
from mrctl.exceptions import ParameterError, SettingError, ShapeError
from mrctl.suspension import Groundhook, Skyhook, preset

V_MAX = 5.0


def buildings():
    return [structures.presets.three_story(), structures.presets.six_story()]


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_maximum_energy_dissipation_matches_reference(seed):
    for b in buildings():
        m = random_measurements(b.n_dof, b.n_dampers, seed)
        got = core_commands(MaximumEnergyDissipation(b, period=1e-3), b, m, v_max=V_MAX)
        want = ref_med.commands(b.G_s, m, v_max=[V_MAX] * b.n_dampers)
        np.testing.assert_array_equal(got, want)
        assert 0 < got.mean() < V_MAX  # both branches taken


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_modulated_homogeneous_friction_matches_reference(seed):
    for b in buildings():
        # Forces of the order of the friction level g_n |P|, so both branches are taken.
        m = random_measurements(b.n_dof, b.n_dampers, seed, k=600)
        g = friction_gain(b)
        D = np.asarray(b.D_s, float)
        level = g * np.abs(m["q"] @ D.T).max(axis=0)
        m["force"] = np.random.default_rng(seed + 10).uniform(-1, 1, m["force"].shape) * level
        c = ModulatedHomogeneousFriction(b, period=1e-3)
        got = core_commands(c, b, m, v_max=V_MAX)
        want, peaks = ref_mhf.commands(D, g, m, v_max=[V_MAX] * b.n_dampers, period=1e-3)
        assert np.count_nonzero(np.abs(np.diff(np.sign(m["qd"] @ D.T), axis=0))) > 20
        assert np.abs(peaks).max() > 0
        # Equal except where the force is within rounding of the friction level.
        margin = np.abs(g * np.abs(peaks) - np.abs(m["force"])) > 1e-9 * level
        np.testing.assert_array_equal(got[margin], want[margin])
        assert margin.mean() > 0.99
        assert 0 < got.mean() < V_MAX


def test_friction_gain_options():
    b = structures.presets.three_story()
    c = ModulatedHomogeneousFriction(b, zeta=0.2)
    np.testing.assert_allclose(c.g_n, 2 * friction_gain(b), rtol=1e-15)
    assert ModulatedHomogeneousFriction(b, g_n=1234.0).g_n.tolist() == [1234.0]
    with pytest.raises(ShapeError):
        ModulatedHomogeneousFriction(b, g_n=[1.0, 2.0])
    for bad in (0.0, -1.0, np.nan):
        with pytest.raises(ParameterError):
            ModulatedHomogeneousFriction(b, g_n=bad)
    with pytest.raises(SettingError):
        MaximumEnergyDissipation(b, period=-1.0)


@pytest.mark.parametrize("sensors", [None, [("acc", 0), ("acc", 2), ("stroke", 0)]])
def test_estimated_lyapunov_matches_reference(sensors):
    """The inner Lyapunov law sees the reference filter's estimate: its commands are
    ``V_max H(-zhat^T P B_i f_i)`` with ``zhat`` from tests/reference/ctl_estimated.py."""
    b = structures.presets.three_story()
    period = 1e-3
    noise = None if sensors is None else {"acc": 1 / 25.0, "stroke": 1e-9}
    inner = Lyapunov(b, period=period)
    c = Estimated(b, inner, period=period, sensors=sensors, noise=noise)
    m = random_measurements(b.n_dof, b.n_dampers, 7, k=400)
    got = core_commands(c, b, m, v_max=V_MAX)
    sens = c.kalman.sensors
    V = np.diag(c.kalman.R_d) * period
    des = ref_est.kalman(b.M, b.C, b.K, b.G_s, b.L_s, period, sens, V)
    np.testing.assert_allclose(des[0], c.kalman.L, rtol=1e-6, atol=1e-9 * np.abs(des[0]).max())
    # The sensor readings the filter sees: accelerations as measured, strokes D_s q.
    D = np.asarray(b.D_s, float)
    y = np.column_stack([m["acc"][:, i] if kind == "acc" else m["q"] @ D[i]
                         for kind, i in sens])
    zhat = ref_est.estimates(des, y, m["force"])
    s = zhat @ np.asarray(inner.PB, float).T
    want = np.where(-s * m["force"] > 0, V_MAX, 0.0)
    margin = np.abs(s * m["force"]) > 1e-7 * np.abs(s * m["force"]).max()
    np.testing.assert_array_equal(got[margin], want[margin])
    assert margin.mean() > 0.99 and 0 < got.mean() < V_MAX


def test_estimated_runs_in_the_loop_and_checks_its_parts():
    """In the loop (3-story RTHT building, El Centro's first 10 s): the estimator-fed
    maximum energy dissipation reduces the peak drift as the law on the measured state
    does, within the estimate's error."""
    b, d = structures.presets.three_story(), [mrctl.dampers.presets.rd1005()]
    rec = first_seconds("el-centro", 10.0)
    c = controllers.make("estimated", b, d, inner="maximum-energy-dissipation")
    assert c.name == "estimated-maximum-energy-dissipation"
    assert c.requires == ("acc", "force")
    direct = MaximumEnergyDissipation(b, period=1e-3)
    r_est = mrctl.simulate(b, d, c, rec, **RTHT)
    r_dir = mrctl.simulate(b, d, direct, rec, **RTHT)
    assert r_est.indices["J2"] < 1 and r_dir.indices["J2"] < 1
    assert r_est.indices["J2"] == pytest.approx(r_dir.indices["J2"], rel=0.2)
    with pytest.raises(SettingError):
        Estimated(b, Lyapunov(b, period=2e-3), period=1e-3)
    with pytest.raises(SettingError):
        Estimated(b, Lyapunov(b), period=1e-3)
    with pytest.raises(ParameterError):
        Estimated(b, object(), period=1e-3)
    with pytest.raises(ParameterError):
        controllers.make("estimated", b, d, inner="clipped-optimal")


@pytest.mark.parametrize("hook", ["sky", "ground"])
@pytest.mark.parametrize("c", [None, 400.0])
def test_hooks_match_reference(hook, c):
    rig = preset()
    law = (Skyhook if hook == "sky" else Groundhook)(c=c)
    rng = np.random.default_rng(3)
    p = rig.params()
    a1, a2, L_f0 = ref_rig.equilibrium(p)
    k = 400
    states = np.column_stack([a1 + rng.normal(0, 0.02, k), rng.normal(0, 0.5, k),
                              a2 + rng.normal(0, 0.05, k), rng.normal(0, 0.5, k)])
    f, i = rig.controller_samples(law, states, i_max=1.0)
    want = np.array([ref_hooks.current(p, L_f0, s, hook=hook, i_max=1.0, c=c)
                     for s in states])
    np.testing.assert_allclose(i, want, rtol=0, atol=1e-9)
    assert 0.1 < np.mean(i > 0) < 0.9
    if c is not None:  # no demand, no current
        assert np.all(i[f == 0] == 0) and np.count_nonzero(f) > np.count_nonzero(i) / 2


def test_hooks_on_the_rig():
    """On the rig at the body resonance (1.6 Hz), the skyhook lowers the body's motion
    below the damper at 0 A, and both hook laws command currents in [0, i_max]."""
    rig = preset()
    t = np.arange(0.0, 6.0, 1e-3)
    w = 2 * np.pi * 1.6
    off = rig.simulate_wheel(t, w, 0.0)
    sky = rig.simulate_wheel(t, w, controller=Skyhook())
    gnd = rig.simulate_wheel(t, w, controller=Groundhook(c=400.0))
    late = t > 3.0
    amp = lambda o: np.ptp(o["alpha_2"][late])  # noqa: E731
    assert amp(sky) < 0.8 * amp(off)
    for o in (sky, gnd):
        assert 0.0 <= o["i"].min() and o["i"].max() <= 1.0
    for bad in (0.0, -1.0, np.nan):
        with pytest.raises(ParameterError):
            Skyhook(c=bad)
    with pytest.raises(ParameterError):
        Groundhook(period=0.0)
    # The registry's names.
    c = controllers.make("skyhook", rig, None, c=300.0)
    assert isinstance(c, Skyhook) and c.c == 300.0 and c.period == 1e-3
    assert isinstance(controllers.make("groundhook", rig, None), Groundhook)
    with pytest.raises(ParameterError):
        controllers.make("skyhook", structures.presets.three_story(), None)
