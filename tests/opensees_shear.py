"""A shear building in OpenSees (openseespy), for the cross-checks of tests/test_opensees_*.py.

1-D model (``ndm = ndf = 1``): node 0 fixed (the ground), node ``i`` floor ``i`` with
its mass; story ``j`` a ``zeroLength`` element from node ``j - 1`` to node ``j``
(direction 1) with the story's material: ``Steel01`` (Fy, E0 = k0, b; no isotropic
hardening), ``BoucWen`` (alpha, ko, n, gamma, beta, Ao; no degradation) or
``Elastic``; a linear frame left in parallel is a ``Parallel`` with an ``Elastic``.
P-Delta is a negative ``Elastic`` spring per story (its linearized geometric
stiffness) in a zeroLength of its own, left out of the Rayleigh damping. Rayleigh
damping ``alpha M + beta K_init`` on the story elements (``-doRayleigh 1``). The
ground acceleration is a ``UniformExcitation`` of a ``Path`` series (relative
displacements, ``-M 1 a_g``); damper forces are nodal loads of ``Path`` series with
``G_s`` as their pattern. Newmark average acceleration, Newton, displacement-increment
test at 1e-10 m (1e-8 of the drifts; 1e-12 hits the rounding floor with P-Delta).

Nothing here imports mrctl: story models are given as dicts (tests/reference).
"""

from __future__ import annotations

import numpy as np


def _material(ops, tag, s, k_story):
    """The story's material with tag ``tag`` (+ helpers at tag + 1000, + 2000)."""
    if s is None:
        ops.uniaxialMaterial("Elastic", tag, float(k_story))
        return
    if s["kind"] == "bilinear":
        ops.uniaxialMaterial("Steel01", tag + 1000, s["fy"], s["k0"], s["b"])
        k_i = s["k0"]
    else:
        # tag, alpha, ko, n, gamma (= our beta), beta (= our phi), Ao (= kappa),
        # deltaA, deltaNu, deltaEta, tol, maxNumIter
        ops.uniaxialMaterial("BoucWen", tag + 1000, s["alpha"], s["k0"], s["n"], s["beta"],
                             s["phi"], s["kappa"], 0.0, 0.0, 0.0, 1e-12, 50)
        k_i = s["k0"] * (s["alpha"] + (1 - s["alpha"]) * s["kappa"])
    rest = float(k_story) - k_i
    if abs(rest) <= 1e-12 * k_i:
        ops.uniaxialMaterial("Parallel", tag, tag + 1000)
    else:
        ops.uniaxialMaterial("Elastic", tag + 2000, rest)
        ops.uniaxialMaterial("Parallel", tag, tag + 1000, tag + 2000)


def run(masses, story_k, stories, t, a_g, dt, *, rayleigh=(0.0, 0.0), theta=None,
        dampers=(), forces=None):
    """Story drifts ``(len(steps) + 1, n)`` of the OpenSees model at every step ``dt``.

    ``story_k``: the story stiffnesses of the linear frame (the chain of K);
    ``stories``: per story a dict of tests/reference/yielding_shear_building or None;
    ``rayleigh``: ``(alpha, beta)`` of ``alpha M + beta K_init``; ``theta``: P-Delta
    ``P / h`` per story; ``dampers``: floor pairs ``(a, b)`` with ``forces``
    ``(len(t), n_d)`` the dampers' resisting forces at the record's samples.
    """
    import openseespy.opensees as ops

    n = len(masses)
    ops.wipe()
    ops.model("basic", "-ndm", 1, "-ndf", 1)
    ops.node(0, 0.0)
    ops.fix(0, 1)
    for i in range(1, n + 1):
        ops.node(i, 0.0)
        ops.mass(i, float(masses[i - 1]))
    for j in range(1, n + 1):
        _material(ops, j, stories[j - 1], story_k[j - 1])
        ops.element("zeroLength", j, j - 1, j, "-mat", j, "-dir", 1, "-doRayleigh", 1)
        if theta is not None and theta[j - 1] != 0.0:
            ops.uniaxialMaterial("Elastic", 5000 + j, -float(theta[j - 1]))
            ops.element("zeroLength", 5000 + j, j - 1, j, "-mat", 5000 + j, "-dir", 1)
    t = np.asarray(t, float)
    rec_dt = float(t[1] - t[0])
    ops.timeSeries("Path", 1, "-dt", rec_dt, "-values", *np.asarray(a_g, float).tolist())
    ops.pattern("UniformExcitation", 1, 1, "-accel", 1)
    if forces is not None:
        F = np.asarray(forces, float).reshape(t.size, len(dampers))
        for k, (a, b) in enumerate(dampers):
            ops.timeSeries("Path", 10 + k, "-dt", rec_dt, "-values", *F[:, k].tolist())
            ops.pattern("Plain", 10 + k, 10 + k)
            # G_s = -D_s^T: the resisting force pulls floor b back, floor a forward.
            ops.load(b, -1.0)
            if a > 0:
                ops.load(a, 1.0)
    alpha, beta = rayleigh
    ops.rayleigh(float(alpha), 0.0, float(beta), 0.0)
    ops.constraints("Plain")
    ops.numberer("Plain")
    ops.system("FullGeneral")
    ops.test("NormDispIncr", 1e-10, 100)
    ops.algorithm("Newton")
    ops.integrator("Newmark", 0.5, 0.25)
    ops.analysis("Transient")
    steps = int(round((t[-1] - t[0]) / dt))
    u = np.zeros((steps + 1, n))
    for k in range(steps):
        if ops.analyze(1, float(dt)) != 0:
            raise RuntimeError(f"OpenSees failed at step {k + 1} (t = {(k + 1) * dt} s)")
        u[k + 1] = [ops.nodeDisp(i, 1) for i in range(1, n + 1)]
    ops.wipe()
    return np.diff(np.hstack([np.zeros((steps + 1, 1)), u]), axis=1)


def material_stress(s, strain):
    """Story shear of the OpenSees material of ``s`` after each drift of ``strain``."""
    import openseespy.opensees as ops

    ops.wipe()
    ops.model("basic", "-ndm", 1, "-ndf", 1)
    _material(ops, 1, s, 0.0)  # the spring alone (tag 1001)
    ops.testUniaxialMaterial(1001)
    out = np.empty(len(strain))
    for i, e in enumerate(strain):
        ops.setStrain(float(e))
        out[i] = ops.getStress()
    ops.wipe()
    return out
