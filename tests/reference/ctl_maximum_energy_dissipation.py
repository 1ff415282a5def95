"""Reference of maximum energy dissipation (Jansen & Dyke 2000, J. Eng. Mech. 126(8)),
plain numpy, written from the Lyapunov function: with ``V = 1/2 z^T diag(K, M) z``
(relative energy), the damper terms of ``dV/dt`` are ``q'^T G_s[:, i] f_i``; damper
``i`` is on when its term is negative."""

from __future__ import annotations

import numpy as np


def commands(G_s, m, *, v_max):
    """Commands ``(k, n_d)`` for measurement rows ``m`` (``qd``, ``force``)."""
    G_s = np.asarray(G_s, float)
    out = np.zeros((len(m["t"]), G_s.shape[1]))
    for k in range(len(m["t"])):
        qd = np.asarray(m["qd"][k])
        for i in range(G_s.shape[1]):
            power = qd @ G_s[:, i] * m["force"][k][i]
            out[k, i] = v_max[i] if power < 0 else 0.0
    return out
