"""A linear structure under sampled state feedback with a force actuator, solved
exactly between samples (plain numpy/scipy, independent of mrctl).

``M q'' + C q' + K q = G f - M L a_g`` in relative coordinates, ``z = [q; q']``:
``z' = A z + B f + E a_g``. The force ``f_k = -K_lqr z_k`` is computed at each sample
``t_k = k h`` and held over ``[t_k, t_k + h]`` (zero-order hold); the ground
acceleration is linear over each step (the record's samples interpolated, first-order
hold). With ``F1 = int_0^h e^{As} ds``, ``F2 = int_0^h e^{As} (h - s) ds`` (the blocks
of one matrix exponential, Van Loan 1978, IEEE Trans. Autom. Control 23(3)):

    z_{k+1} = e^{Ah} z_k + F1 (B f_k + E a_k) + F2 E (a_{k+1} - a_k) / h

which is exact for these inputs. The outputs: relative displacements, absolute floor
accelerations ``q'' + L a_g = -M^-1 (K q + C q') + M^-1 G f``, the forces.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla


def model(m, c, k, g, l_s):
    """``A, B, E`` of ``z' = A z + B f + E a_g`` and the absolute acceleration rows
    ``(C_y, D_y)`` (``acc = C_y z + D_y f``)."""
    n = m.shape[0]
    mi = np.linalg.inv(m)
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-mi @ k, -mi @ c]])
    b = np.vstack([np.zeros((n, g.shape[1])), mi @ g])
    e = np.concatenate([np.zeros(n), -np.asarray(l_s, float)])[:, None]
    return a, b, e, a[n:, :], b[n:, :]


def simulate(m, c, k, g, l_s, gain, t_record, ag_record, h, f_max=np.inf):
    """Run from rest over the record at step ``h`` (a divisor of the record step):
    ``(t, q, acc, f)`` at every step, ``f = clip(-gain z, -f_max, f_max)``."""
    a, b, e, cy, dy = model(m, c, k, g, l_s)
    nz = b.shape[0]
    # F1 and F2 of A alone, from the exponential of [[A, I, 0], [0, 0, I], [0, 0, 0]] h.
    ex = sla.expm(np.block([[a, np.eye(nz), np.zeros((nz, nz))],
                            [np.zeros((nz, nz)), np.zeros((nz, nz)), np.eye(nz)],
                            [np.zeros((nz, 3 * nz))]]) * h)
    phi, f1, f2 = ex[:nz, :nz], ex[:nz, nz:2 * nz], ex[:nz, 2 * nz:]
    steps = int(round((t_record[-1] - t_record[0]) / h))
    t = t_record[0] + h * np.arange(steps + 1)
    ag = np.interp(t, t_record, ag_record)
    z = np.zeros(nz)
    q, acc, force = [], [], []
    for j in range(steps + 1):
        f = np.clip(-gain @ z, -f_max, f_max)
        q.append(z[: nz // 2].copy())
        acc.append(cy @ z + dy @ f)
        force.append(f)
        if j < steps:
            z = phi @ z + f1 @ (b @ f + e[:, 0] * ag[j]) + f2 @ e[:, 0] * (ag[j + 1] - ag[j]) / h
    return t, np.array(q), np.array(acc), np.array(force)
