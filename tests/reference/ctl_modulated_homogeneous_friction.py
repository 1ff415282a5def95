"""Reference of modulated homogeneous friction (Inaudi 1997, Earthquake Eng. Struct. Dyn.
26(3); Jansen & Dyke 2000), plain numpy: ``v_i = V_max H(g_n |P[Delta_i]| - |f_i|)``
with ``P`` the deformation at the most recent zero of ``Delta_i'``.

The sampled extreme is found independently of the core's formula: between two samples
with ``Delta'`` of opposite signs, ``Delta(t)`` is the quadratic with the measured
``Delta_{k-1}``, ``Delta'_{k-1}`` and ``Delta'_k`` (``Delta'`` linear), whose vertex is
taken by ``numpy.polyfit``/``polyder``/``roots`` on the rate samples."""

from __future__ import annotations

import numpy as np


def _vertex(x0, xd0, xd1, h):
    rate = np.polyfit([0.0, h], [xd0, xd1], 1)        # Delta'(tau), linear
    disp = np.polyint(rate, k=x0)                    # Delta(tau), Delta(0) = x0
    tau = np.roots(rate)[0].real
    return float(np.polyval(disp, tau))


def commands(D_s, g_n, m, *, v_max, period):
    """Commands ``(k, n_d)`` for measurement rows ``m`` (``q``, ``qd``, ``force``)
    sampled every ``period`` s; returns ``(commands, peaks)``."""
    D_s = np.asarray(D_s, float)
    n_d = D_s.shape[0]
    k_n = len(m["t"])
    out, peaks = np.zeros((k_n, n_d)), np.zeros((k_n, n_d))
    P = np.zeros(n_d)
    prev = [None] * n_d
    for k in range(k_n):
        x = D_s @ np.asarray(m["q"][k])
        xd = D_s @ np.asarray(m["qd"][k])
        for i in range(n_d):
            if xd[i] == 0.0:
                P[i] = x[i]
            elif prev[i] is not None and np.sign(prev[i][1]) == -np.sign(xd[i]):
                P[i] = _vertex(prev[i][0], prev[i][1], xd[i], period)
            prev[i] = (x[i], xd[i])
            out[k, i] = v_max[i] if g_n[i] * abs(P[i]) > abs(m["force"][k][i]) else 0.0
        peaks[k] = P
    return out, peaks
