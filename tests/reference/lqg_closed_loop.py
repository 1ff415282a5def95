"""Reference of a linear structure under a discrete controller driving an ideal force
actuator (the active LQG of issue 12), plain numpy/scipy: the continuous model
``z' = A z + B f + E a_g`` advanced exactly over each controller period by the matrix
exponential of the augmented system ``[z; f; a_g; a_g']`` (the force held, the ground
acceleration linear between record samples), the controller sampled at ``t_k`` on the
absolute accelerations ``C_y z + D_y f`` computed with the force held before the
sample, its output held until ``t_{k+1}``."""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla


def propagator(A, B, E, h):
    """``e^{M h}`` of ``w = [z; f; a; s]``: ``z' = A z + B f + E a``, ``f' = 0``,
    ``a' = s``, ``s' = 0``."""
    nz, nd = B.shape
    m = nz + nd + 2
    M = np.zeros((m, m))
    M[:nz, :nz], M[:nz, nz:nz + nd], M[:nz, nz + nd] = A, B, E[:, 0]
    M[nz + nd, nz + nd + 1] = 1.0
    return sla.expm(M * h)


def simulate(A, B, E, Cy, Dy, comp, period, t_rec, ag_rec, n_samples, substeps=1):
    """Histories at the ``n_samples`` controller samples: ``z``, ``f`` (held from each
    sample), ``acc`` (absolute, as measured at the sample), and ``z_fine``, the state
    at ``substeps`` points per period. ``comp = (Ac, Bc, Cc, Dc)`` maps the
    accelerations to the forces. The record's step must be a multiple of the period
    (the ground acceleration is then linear over each period)."""
    Ac, Bc, Cc, Dc = comp
    nz, nd = B.shape
    dt_rec = t_rec[1] - t_rec[0]
    per = int(round(dt_rec / period))
    assert abs(per * period - dt_rec) < 1e-9 * dt_rec
    U = propagator(A, B, E, period / substeps)
    z, f, x = np.zeros(nz), np.zeros(nd), np.zeros(Ac.shape[0])
    out = {"z": np.zeros((n_samples, nz)), "f": np.zeros((n_samples, nd)),
           "acc": np.zeros((n_samples, Cy.shape[0])),
           "z_fine": np.zeros((n_samples * substeps, nz))}
    for k in range(n_samples):
        acc = Cy @ z + Dy @ f
        f = Cc @ x + Dc @ acc
        x = Ac @ x + Bc @ acc
        out["z"][k], out["f"][k], out["acc"][k] = z, f, acc
        i = min(k // per, len(ag_rec) - 2)
        slope = (ag_rec[i + 1] - ag_rec[i]) / dt_rec
        a = ag_rec[i] + slope * (k * period - i * dt_rec)
        w = np.concatenate([z, f, [a, slope]])
        for j in range(substeps):
            out["z_fine"][k * substeps + j] = w[:nz]
            w = U @ w
        z = w[:nz]
    return out
