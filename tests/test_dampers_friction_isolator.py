"""The friction isolator (4.3) as a passive device of the closed loop, against an
independent reference: its force formula, and the base-isolated building on the
isolator alone in the engine (relative coordinates) against a scipy integration in
absolute coordinates (4.1-4.5)."""

from __future__ import annotations

import numpy as np
import pytest
from reference import friction_isolator as ref

import mrctl
from mrctl import records, structures
from mrctl.dampers import FrictionIsolator, presets
from mrctl.exceptions import ParameterError


@pytest.mark.parametrize("v_s", [0.0, 1e-3, 2e-2])
def test_force_matches_reference(v_s):
    rng = np.random.default_rng(3)
    xdot = np.concatenate([[0.0, 1e-9, -1e-9], rng.normal(0.0, 0.3, 200)])
    iso = presets.base_isolator(v_s=v_s)
    got = np.array([iso.force([], 0.0, s, 5.0) for s in xdot])
    want = ref.force(xdot, v_s=v_s)
    assert np.max(np.abs(got - want)) <= 1e-12 * np.max(np.abs(want))
    # simulate() gives the same (no state; the command is ignored).
    t = np.arange(xdot.size) * 1e-3
    f = iso.simulate(t, np.zeros_like(t), xdot, rng.uniform(0, 5, t.size))
    np.testing.assert_allclose(f, want, rtol=1e-12, atol=1e-12 * ref.Q)


def test_preset_is_the_structures_isolator():
    iso = structures.presets.base_isolator()
    d = presets.base_isolator(v_s=0.0)
    assert d.params == dict(mu_max=iso.mu_max, delta_mu=iso.delta_mu, nu=iso.nu, Q=iso.Q,
                            v_s=0.0)
    s = np.linspace(-1.0, 1.0, 41)
    np.testing.assert_allclose([d.force([], 0.0, x, 0.0) for x in s], -iso.force(s),
                               rtol=1e-14, atol=0.0)
    assert d.state_names == [] and d == FrictionIsolator(**d.params)


@pytest.mark.parametrize("bad", [dict(delta_mu=0.2), dict(mu_max=0.0), dict(nu=-1.0),
                                 dict(Q=0.0), dict(v_s=-1e-3), dict(Q=float("nan"))])
def test_bad_parameters(bad):
    p = dict(mu_max=0.185, delta_mu=0.09, nu=2.0, Q=1e6, v_s=0.0)
    p.update(bad)
    with pytest.raises(ParameterError):
        FrictionIsolator(**p)


def test_relative_preset_is_the_absolute_system():
    a = structures.presets.base_isolated()
    r = structures.presets.base_isolated("relative", dampers=[(0, 1), (0, 1)])
    for m in ("M", "C", "K", "L_s"):
        np.testing.assert_array_equal(getattr(a, m), getattr(r, m))
    M, C, K = ref.building()
    np.testing.assert_allclose(r.M, M, rtol=1e-14)
    np.testing.assert_allclose(r.C, C, rtol=1e-12)
    np.testing.assert_allclose(r.K, K, rtol=1e-14)
    np.testing.assert_array_equal(r.D_s[:, 0], [1.0, 1.0])
    assert r.coordinates == "relative"


def test_building_on_isolator_matches_absolute_reference():
    """Engine (relative coordinates, RK4 at 1e-4 s) against scipy DOP853 (rtol 1e-10)
    in absolute coordinates, 6 s of El Centro, v_s = 1e-2 m/s (slope at rest over the
    base mass 930 1/s, h lambda = 0.09): a smooth model, relative error <= 1e-6 (1.3e-8
    observed over 8 s)."""
    rec = records.bundled("el-centro")
    n = int(6.0 / rec.dt) + 1
    t_rec, ag = rec.t[:n] - rec.t[0], rec.acc[:n]
    s = structures.presets.base_isolated("relative")
    r = mrctl.simulate(s, [presets.base_isolator(v_s=1e-2)], "passive-off", (t_rec, ag),
                       dt=1e-4, decimate=100, with_uncontrolled=False)
    q = np.asarray(r.q)
    q_ref = ref.simulate_passive(t_rec, ag, np.asarray(r.t), v_s=1e-2)
    err = np.max(np.abs(q - q_ref)) / np.max(np.abs(q_ref))
    assert err <= 1e-6, err
    # The isolator slides: its force reaches the high-velocity friction level.
    assert r.peaks["force"][0] > 0.1 * ref.Q
