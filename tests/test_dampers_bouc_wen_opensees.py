"""The Bouc-Wen hysteretic variable against OpenSees' ``uniaxialMaterial BoucWen``.

OpenSees (McKenna et al. 2010; material by Haukaas) with alpha = 0, ko = 1 and no
degradation (deltaA = deltaNu = deltaEta = 0) integrates

    dz/dx = A - |z|^n (gamma + beta sgn(dx z))

by backward Euler in the strain increment (Newton on z_{i+1}), and returns
stress = z. That is our 2.4, zdot = xdot [kappa - |z|^n (beta + phi sgn(xdot z))],
with A = kappa, gamma = beta (ours), beta = phi (ours) (SPEC-NOTES). It is a fully
independent implementation, but first-order: we drive it with ever finer strain
increments and check that its z converges to mrctl's at order 1, and that its
Richardson extrapolation (which removes the O(dx) term) lands much closer still.
"""

from __future__ import annotations

import numpy as np
import pytest

ops = pytest.importorskip("openseespy.opensees")

from reference.common import random_histories, sine_histories  # noqa: E402

from mrctl.dampers import BoucWen, presets  # noqa: E402

DT = 2e-4
DURATION = 0.3  # s: 1.2 cycles of the 4 Hz sine, so z reverses both ways
MU_FINE = 0.006  # finest kappa |dx| / z_bound per OpenSees step (error ~ 0.17 mu)


def opensees_z(strain, p):
    """z of OpenSees' BoucWen material after each strain of the sequence."""
    ops.wipe()
    # tag, alpha, ko, n, gamma, beta, Ao, deltaA, deltaNu, deltaEta, tol, maxNumIter
    ops.uniaxialMaterial("BoucWen", 1, 0.0, 1.0, p["n"], p["beta"], p["phi"], p["kappa"],
                         0.0, 0.0, 0.0, 1e-13, 50)
    ops.testUniaxialMaterial(1)
    z = np.empty_like(strain)
    for i, e in enumerate(strain):
        ops.setStrain(float(e))
        z[i] = ops.getStress()
    ops.wipe()
    return z


def displacement_at(t, xd, r):
    """X = int xdot dt (xdot linear between samples, as mrctl integrates it) at r
    equal sub-steps of every sample interval; X is quadratic there."""
    h = np.diff(t)
    X = np.concatenate([[0.0], np.cumsum(0.5 * (xd[1:] + xd[:-1]) * h)])
    a, b = xd[:-1], np.diff(xd) / h
    tau = h[:, None] * (np.arange(1, r + 1) / r)
    return (X[:-1, None] + a[:, None] * tau + 0.5 * b[:, None] * tau**2).ravel(), X


def bouc_wen_cases():
    names = [k for k, make in presets.PRESETS.items() if type(make()) is BoucWen]
    return [(k, None) for k in names] + [("rd1005", 1.5)]


@pytest.mark.parametrize("kind", ["sine", "random"])
@pytest.mark.parametrize("name,n", bouc_wen_cases())
def test_z_converges_to_mrctl(name, n, kind):
    d = presets.get(name)
    if n is not None:
        d = d.with_params(n=n)
    p = d.params
    if kind == "sine":
        t, x, xd, v = sine_histories(freq=4.0, amp=0.01, duration=DURATION, dt=DT)
    else:
        t, x, xd, v = random_histories(seed=5, duration=DURATION, dt=DT, amp=0.01)
    # mrctl, resolved far below OpenSees' error (h * lambda <= 0.05)
    lam = p["n"] * p["kappa"] * np.max(np.abs(xd)) / d.z_bound()
    sub = int(np.ceil(lam * DT / 0.05))
    _, s = d.simulate(t, x, xd, v, substeps=sub, return_states=True)
    z = s[:, 0]
    zmax = np.max(np.abs(z))
    assert zmax > 0.9 * d.z_bound()  # the hysteresis is exercised

    _, X = displacement_at(t, xd, 1)
    mu0 = p["kappa"] * np.max(np.abs(np.diff(X))) / d.z_bound()
    r_fine = 2 ** int(np.ceil(np.log2(max(mu0 / MU_FINE, 8.0))))
    levels = [r_fine // 8, r_fine // 4, r_fine // 2, r_fine]
    zs, errs = [], []
    for r in levels:
        strain, _ = displacement_at(t, xd, r)
        zo = np.concatenate([[0.0], opensees_z(strain, p)[r - 1 :: r]])
        zs.append(zo)
        errs.append(np.max(np.abs(zo - z)) / zmax)
    errs = np.array(errs)
    orders = np.log2(errs[:-1] / errs[1:])
    # error shrinks at every refinement, at order ~1 (backward Euler)
    assert np.all(np.diff(errs) < 0), errs
    assert np.all((orders > 0.8) & (orders < 1.2)), orders
    # at the finest increment they agree to OpenSees' own discretization error (~1e-3)
    assert errs[-1] <= 1.5e-3, errs
    # Richardson: 2 z(r) - z(r/2) cancels OpenSees' O(dx) error; what remains is
    # an order smaller, so the difference above was OpenSees' step, not the model.
    rich = np.max(np.abs(2 * zs[-1] - zs[-2] - z)) / zmax
    assert rich <= 0.05 * errs[-1], (rich, errs[-1])
