"""The uncontrolled building against python-control's forced_response, a real peer.

mrctl.structures exports the state-space model; python-control integrates it exactly
for an input linear between samples (first-order hold), as the engine's ground
acceleration is. The engine's RK4 at 5e-4 s then differs by its truncation error,
about (omega h)^4 / 120 ~ 1e-9 at the 4.7 Hz top mode: peaks agree to 1e-6.
"""

import numpy as np
import pytest

from mrctl import records, structures
from mrctl.closed_loop import simulate
from mrctl.controllers import Uncontrolled
from mrctl.dampers import presets

control = pytest.importorskip("control")


@pytest.mark.parametrize("preset", ["three_story", "six_story"])
def test_uncontrolled_against_python_control(preset):
    building = getattr(structures.presets, preset)()
    quake = records.bundled("el-centro").scaled(0.4)
    dt = 5e-4 if preset == "three_story" else 2.5e-4
    # Uncontrolled: the damper models are carried but apply no force.
    dampers = [presets.rd1005() for _ in range(building.n_dampers)]
    r = simulate(building, dampers, Uncontrolled(), quake, dt=dt)
    A, B, C, D = building.to_state_space(outputs=["displacement", "drift", "acceleration"])
    sys = control.ss(A, B[:, :1], C, D[:, :1])  # the ground-acceleration input only
    t = np.asarray(r.t)
    ag = np.interp(t, quake.t, quake.acc)
    y = control.forced_response(sys, T=t, U=ag).outputs.T
    n = building.n_dof
    for k, ours in enumerate([r.q, r.drift, r.acc]):
        np.testing.assert_allclose(np.abs(ours).max(axis=0),
                                   np.abs(y[:, k * n:(k + 1) * n]).max(axis=0), rtol=1e-6)
