"""An ideal active controller beside the semiactive ones (issue 12): an LQR gain written
by hand on the 3-story building, commanding a force actuator (`mrctl.devices.
IdealActuator`) through `LinearFeedback` with the "direct" law, reduces J1, and equals
the exact solution of the sampled linear closed loop (tests/reference/lqr_sampled.py,
scipy's matrix exponential); the actuator's force limit and lag act as stated."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla
from reference import lqr_sampled as ref

import mrctl
from mrctl import records, structures
from mrctl.controllers import LinearFeedback
from mrctl.devices import IdealActuator
from mrctl.exceptions import ParameterError

DT = 5e-4


@pytest.fixture(scope="module")
def quake():
    rec = records.bundled("el-centro").scaled(0.4)
    n = int(round(10.0 / rec.dt)) + 1
    return records.Record(rec.acc[:n], dt=rec.dt, units="m/s2", name="el-centro-10s")


def lqr(structure, r=1e-8):
    """The continuous LQR gain on the story drifts' energy, by hand: ``Q = diag(K, 0)``,
    ``R = r``."""
    a, b, _, _, _ = ref.model(structure.M, structure.C, structure.K, structure.G_s,
                              structure.L_s)
    n = structure.n_dof
    q = sla.block_diag(structure.K, np.zeros((n, n)))
    p = sla.solve_continuous_are(a, b, q, np.array([[r]]))
    return np.linalg.solve(np.array([[r]]), b.T @ p)


def lqr_controller(gain, n):
    outputs = [("q", i) for i in range(n)] + [("qd", i) for i in range(n)]
    return LinearFeedback(outputs, [], [], [], -gain, law="direct", period=DT)


def test_lqr_with_an_ideal_actuator_equals_the_sampled_closed_loop(quake):
    b = structures.presets.three_story()
    gain = lqr(b)
    r = mrctl.simulate(b, [IdealActuator()], lqr_controller(gain, 3), quake, dt=DT)
    t, q, acc, f = ref.simulate(b.M, b.C, b.K, b.G_s, b.L_s, gain, quake.t, quake.acc, DT)
    _, _, acc_unc, _ = ref.simulate(b.M, b.C, b.K, b.G_s, b.L_s, 0.0 * gain, quake.t,
                                    quake.acc, DT)
    np.testing.assert_allclose(r.t, t, rtol=0, atol=1e-12)
    # RK4 at 5e-4 s against the exact solution: (omega dt)^4 ~ 5e-7 at the top mode.
    for got, want in ((r.q, q), (r.acc, acc), (r.force[:, 0], f[:, 0])):
        assert np.max(np.abs(got - want)) <= 1e-5 * np.max(np.abs(want))
    j1 = np.abs(acc).max() / np.abs(acc_unc).max()
    assert r.indices["J1"] == pytest.approx(j1, rel=1e-5)
    assert r.indices["J1"] < 0.8  # the active control reduces the peak acceleration
    np.testing.assert_array_equal(r.v, r.force_physical)  # the command is the force


def test_force_limit_and_lag(quake):
    b = structures.presets.three_story()
    gain = lqr(b, r=1e-9)
    free = mrctl.simulate(b, [IdealActuator()], lqr_controller(gain, 3), quake, dt=DT)
    limit = 0.3 * np.abs(free.force).max()
    r = mrctl.simulate(b, [IdealActuator(f_max=limit)], lqr_controller(gain, 3), quake,
                       dt=DT)
    assert np.abs(r.v).max() == pytest.approx(limit, rel=1e-15)
    assert np.abs(r.force).max() <= limit * (1 + 1e-15)
    _, _, _, f_ref = ref.simulate(b.M, b.C, b.K, b.G_s, b.L_s, gain, quake.t, quake.acc, DT,
                                  f_max=limit)
    assert np.max(np.abs(r.force[:, 0] - f_ref[:, 0])) <= 1e-4 * limit
    lag = mrctl.simulate(b, [IdealActuator(tau=0.02)], lqr_controller(gain, 3), quake, dt=DT)
    # The lagged force follows its command: f' = (v - f) / tau, within the sampling.
    f, v = lag.force_physical[:, 0], lag.v[:, 0]
    slope = np.gradient(f, lag.t)
    inner = slice(10, -10)
    assert np.max(np.abs(slope[inner] - (v[inner] - f[inner]) / 0.02)) <= \
        0.05 * np.max(np.abs(slope))


def test_bad_actuators():
    for kw in (dict(f_max=0.0), dict(f_max=-1.0), dict(tau=-1e-3), dict(f_max=np.nan)):
        with pytest.raises(ParameterError):
            IdealActuator(**kw)
