"""The ideal active LQG (issue 12): the clipped-optimal compensator commanding an ideal
force actuator (`mrctl.devices.IdealActuator`) through `LqgActive`, against an
independent simulation of the linear sampled closed loop (tests/reference/
lqg_closed_loop.py: the structure advanced exactly over each period by scipy's matrix
exponential, the filter and gain run step by step)."""

from __future__ import annotations

import numpy as np
import pytest
from reference import lqg_closed_loop as ref
from reference.ctl_clipped_optimal import model

import mrctl
from mrctl import controllers, records, structures
from mrctl.controllers import LqgActive
from mrctl.devices import IdealActuator
from mrctl.exceptions import SettingError

DT = 5e-4
PERIOD = 1e-3


@pytest.fixture(scope="module")
def quake():
    rec = records.bundled("el-centro").scaled(0.4)
    n = int(round(10.0 / rec.dt)) + 1
    return records.Record(rec.acc[:n], dt=rec.dt, units="m/s2", name="el-centro-10s")


def test_lqg_active_equals_the_sampled_closed_loop(quake):
    b = structures.presets.three_story()
    c = LqgActive(b, period=PERIOD)
    r = mrctl.simulate(b, [IdealActuator()], c, quake, dt=DT)
    A, B, E = model(b.M, b.C, b.K, b.G_s, b.L_s)
    n = b.n_dof
    Mi = np.linalg.inv(b.M)
    Cy = np.hstack([-Mi @ b.K, -Mi @ b.C])
    Dy = Mi @ b.G_s
    comp = (c.A, c.B, c.C, c.D)
    n_samples = int(round((quake.t[-1]) / PERIOD))
    out = ref.simulate(A, B, E, Cy, Dy, comp, PERIOD, quake.t, quake.acc, n_samples)
    # The loop's samples at the controller times t_k = k T.
    step = int(round(PERIOD / DT))
    q = r.q[: n_samples * step: step]
    assert q.shape == out["z"][:, :n].shape
    scale = np.abs(out["z"][:, :n]).max()
    # RK4 at 5e-4 s against the exact solution of a system forced by a piecewise
    # constant force and a piecewise linear ground acceleration: measured 3e-10.
    assert np.max(np.abs(q - out["z"][:, :n])) <= 1e-8 * scale
    f = r.v[: n_samples * step: step]
    assert np.max(np.abs(f - out["f"])) <= 1e-8 * np.abs(out["f"]).max()
    unc = mrctl.simulate(b, [IdealActuator()], "uncontrolled", quake, dt=DT)
    assert r.peaks["drift"].max() < 0.8 * unc.peaks["drift"].max()


def test_lqg_active_design_and_registry():
    b = structures.presets.three_story()
    c = controllers.make("lqg-active", b, [IdealActuator()])
    assert isinstance(c, LqgActive) and c.period == PERIOD
    assert c.law == "direct"
    # The regulator is clipped-optimal's: the same K on the same weights.
    co = controllers.make("clipped-optimal", b, [mrctl.dampers.presets.rd1005()])
    np.testing.assert_allclose(c.design.K, co.design.K, rtol=1e-12)
    with pytest.raises(SettingError):
        controllers.make("lqg-active", b, [mrctl.dampers.presets.rd1005()])
    assert np.abs(c.design.estimator_poles).max() < 1
    assert np.abs(c.design.compensator_poles).max() < 1
