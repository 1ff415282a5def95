"""`structures.from_opensees` on a 2D moment frame built in openseespy: its modal periods
against OpenSees' eigen analysis, and a linear time history against OpenSees'."""

from __future__ import annotations

import numpy as np
import pytest

ops = pytest.importorskip("openseespy.opensees")

from mrctl import records  # noqa: E402
from mrctl.exceptions import ParameterError, ShapeError  # noqa: E402
from mrctl.structures import ModalDamping, Rayleigh, from_opensees  # noqa: E402

STORIES, BAYS = 4, 2
H, L = 3.2, 6.0  # m
E = 2.0e11  # Pa, steel
COLUMN = (1.5e-2, 2.5e-4)  # A (m^2), I (m^4)
BEAM = (1.2e-2, 3.5e-4)
FLOOR_MASS = 3.0e4  # kg per floor


def tag(i, j):
    """Node at floor i (0 the ground), column line j."""
    return 100 * i + j + 1


def build_frame(rigid=True, vertical_mass=False, rayleigh=None):
    """A 4-story, 2-bay elastic moment frame: fixed bases, beams and columns of
    elasticBeamColumn, floor masses in x; with ``rigid`` the floor nodes are tied in x
    (equalDOF, a rigid diaphragm) and the mass sits on the first column line."""
    ops.wipe()
    ops.model("basic", "-ndm", 2, "-ndf", 3)
    for i in range(STORIES + 1):
        for j in range(BAYS + 1):
            ops.node(tag(i, j), j * L, i * H)
    for j in range(BAYS + 1):
        ops.fix(tag(0, j), 1, 1, 1)
    for i in range(1, STORIES + 1):
        # The top floor a little lighter: a less regular frame.
        m = FLOOR_MASS * (0.8 if i == STORIES else 1.0)
        for j in range(BAYS + 1):
            mx = (m if j == 0 else 0.0) if rigid else m / (BAYS + 1)
            ops.mass(tag(i, j), mx, mx if vertical_mass else 0.0, 0.0)
        if rigid:
            for j in range(1, BAYS + 1):
                ops.equalDOF(tag(i, 0), tag(i, j), 1)
    ops.geomTransf("Linear", 1)
    e = 1
    for i in range(STORIES):
        for j in range(BAYS + 1):
            ops.element("elasticBeamColumn", e, tag(i, j), tag(i + 1, j), COLUMN[0], E,
                        COLUMN[1], 1)
            e += 1
    for i in range(1, STORIES + 1):
        for j in range(BAYS):
            ops.element("elasticBeamColumn", e, tag(i, j), tag(i, j + 1), BEAM[0], E, BEAM[1], 1)
            e += 1
    if rayleigh is not None:
        ops.rayleigh(rayleigh[0], 0.0, 0.0, rayleigh[1])
    return [tag(i, 0) for i in range(1, STORIES + 1)]


def opensees_periods(k):
    return 2 * np.pi / np.sqrt(np.array(ops.eigen("-fullGenLapack", k)))


@pytest.mark.parametrize("rigid", [True, False])
def test_periods_equal_eigen(rigid):
    """Condensed modal periods equal OpenSees' eigen analysis of the whole frame."""
    floors = build_frame(rigid=rigid)
    if not rigid:
        # Without a diaphragm every floor node has a mass of its own: one DOF per node.
        floors = [tag(i, j) for i in range(1, STORIES + 1) for j in range(BAYS + 1)]
    s = from_opensees(floors, dof=1, damping=None)
    mine = s.modes().periods
    theirs = opensees_periods(len(floors))
    ops.wipe()
    assert s.n_dof == len(floors)
    assert np.allclose(mine, theirs, rtol=1e-6, atol=0), (mine, theirs)
    assert mine[0] > 0.3  # a flexible frame, not a rigid one


def test_linear_time_history_equals_opensees():
    """A record through the extracted structure (mrctl, RK4 at 5e-4 s) against OpenSees'
    transient analysis of the full frame (Newmark average acceleration at 1e-3 and
    5e-4 s, Richardson-extrapolated at order 2), mass-proportional Rayleigh damping."""
    floors = build_frame()
    w1 = 2 * np.pi / opensees_periods(1)[0]
    alpha = 2 * 0.03 * w1  # 3 % in the first mode
    ops.rayleigh(alpha, 0.0, 0.0, 0.0)
    s = from_opensees(floors, damping="opensees")
    assert np.allclose(s.C, alpha * s.M, rtol=1e-12, atol=1e-9 * alpha * s.M.max())
    rec = records.bundled("el-centro")
    t, ag = np.asarray(rec.t), np.asarray(rec.acc)
    keep = t <= 8.0 + 1e-9
    t, ag = t[keep], ag[keep]
    out = []
    for dt in (1e-3, 5e-4):
        ops.wipeAnalysis()
        ops.setTime(0.0)
        for node in ops.getNodeTags():
            for d in range(1, 4):
                ops.setNodeDisp(node, d, 0.0, "-commit")
                ops.setNodeVel(node, d, 0.0, "-commit")
                ops.setNodeAccel(node, d, 0.0, "-commit")
        ops.timeSeries("Path", int(1e6 * dt), "-dt", float(t[1] - t[0]), "-values", *ag.tolist())
        ops.pattern("UniformExcitation", int(1e6 * dt), 1, "-accel", int(1e6 * dt))
        ops.constraints("Transformation")
        ops.numberer("Plain")
        ops.system("FullGeneral")
        ops.test("NormDispIncr", 1e-12, 10)
        ops.algorithm("Linear")
        ops.integrator("Newmark", 0.5, 0.25)
        ops.analysis("Transient")
        steps = int(round(8.0 / dt))
        u = np.zeros((steps + 1, STORIES))
        for k in range(steps):
            assert ops.analyze(1, dt) == 0
            u[k + 1] = [ops.nodeDisp(n, 1) for n in floors]
        ops.remove("loadPattern", int(1e6 * dt))
        out.append(u[::int(round((t[1] - t[0]) / dt))])
    ops.wipe()
    rich = (4 * out[1] - out[0]) / 3
    r = s.respond((t, ag), dt=5e-4, decimate=int(round((t[1] - t[0]) / 5e-4)))
    scale = np.max(np.abs(r.q))
    errs = [np.max(np.abs(o - r.q)) / scale for o in out]
    assert 3.5 < errs[0] / errs[1] < 4.5, errs  # OpenSees converges to mrctl at order 2
    assert np.max(np.abs(rich - r.q)) / scale < 1e-5, errs


def test_damping_and_dampers():
    """Rayleigh damping of OpenSees condenses to the Rayleigh damping of the condensed
    model; mrctl specifications apply to the condensed M, K; dampers map node pairs
    (supports are the ground; a node tied to a floor is that floor)."""
    floors = build_frame(rayleigh=(0.4, 2e-3))
    s = from_opensees(floors, dampers=[(tag(0, 1), tag(1, 2)), (tag(1, 0), tag(2, 1))])
    assert s.dampers == ((0, 1), (1, 2))
    assert np.allclose(s.C, 0.4 * s.M + 2e-3 * s.K, rtol=1e-9, atol=1e-9 * np.abs(s.C).max())
    m = from_opensees(floors, damping=ModalDamping(0.05))
    assert np.allclose(m.modes().damping_ratios, 0.05)
    r = from_opensees(floors, damping=Rayleigh(ratios=0.02, modes=(1, 3)))
    assert np.allclose(r.modes().damping_ratios[[0, 2]], 0.02)
    ops.wipe()


def test_bad_input():
    floors = build_frame()
    with pytest.raises(ShapeError, match="floor_nodes"):
        from_opensees([])
    with pytest.raises(ParameterError, match="not a node"):
        from_opensees([999])
    with pytest.raises(ParameterError, match="fixed"):
        from_opensees([tag(0, 0)] + floors)
    with pytest.raises(ParameterError, match="share"):
        from_opensees([tag(1, 0), tag(1, 1)] + floors[1:])
    with pytest.raises(ParameterError, match="carry mass"):
        from_opensees(floors[:-1])  # the top floor's mass is left out
    with pytest.raises(ParameterError, match="not a node"):
        from_opensees(floors, dampers=[(tag(0, 0), 999)])
    with pytest.raises(ParameterError, match="node pair"):
        from_opensees(floors, dampers=[(tag(0, 0),)])
    with pytest.raises(ParameterError, match="dof"):
        from_opensees(floors, dof=0)
    with pytest.raises(ParameterError, match="damping"):
        from_opensees(floors, damping="modal")
    build_frame(vertical_mass=True)
    with pytest.raises(ParameterError, match="DOF 2"):
        from_opensees(floors)
    build_frame(rigid=False)  # each floor node free in x: tag(1, 1) is not a floor
    with pytest.raises(ParameterError, match="neither a floor"):
        from_opensees(floors, dampers=[(tag(0, 0), tag(1, 1))])
    ops.wipe()
