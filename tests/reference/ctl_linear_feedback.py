"""Reference of the linear-feedback controller (mrctl.controllers.LinearFeedback), plain
numpy: outputs -> discrete (A, B, C, D) -> f_c -> voltage law (clipped 5.48, modified
clipped of Yoshida & Dyke 2004, Bouc-Wen inversion 4.20 / 5.49 with the z observer 5.28
integrated by RK4 substeps of at most 1e-4 s, xdot linear between samples)."""

from __future__ import annotations

import math

import numpy as np


def read_output(name: str, i: int, m: dict, k: int) -> float:
    q, qd = m["q"][k], m["qd"][k]
    prev = lambda a: 0.0 if i == 0 else a[i - 1]  # noqa: E731
    return {
        "q": lambda: q[i], "qd": lambda: qd[i], "drift": lambda: q[i] - prev(q),
        "drift_velocity": lambda: qd[i] - prev(qd), "acc": lambda: m["acc"][k][i],
        "abs_q": lambda: q[i] + m["xg"][k], "abs_qd": lambda: qd[i] + m["vg"][k],
        "ag": lambda: m["ag"][k], "vg": lambda: m["vg"][k], "xg": lambda: m["xg"][k],
        "force": lambda: m["force"][k][i],
        "force_physical": lambda: m["force_physical"][k][i],
    }[name]()


def zdot(z, xd, p):
    n = p["n"]
    return (-p["phi"] * abs(xd) * z * abs(z) ** (n - 1) - p["beta"] * xd * abs(z) ** n
            + p["kappa"] * xd)


def observer_step(z, x0, x1, period, p):
    m = max(1, math.ceil(period / 1e-4))
    h = period / m
    for i in range(m):
        s0, s1 = i / m, (i + 1) / m
        sm = 0.5 * (s0 + s1)
        r = lambda s: x0 + (x1 - x0) * s  # noqa: E731
        k1 = zdot(z, r(s0), p)
        k2 = zdot(z + 0.5 * h * k1, r(sm), p)
        k3 = zdot(z + 0.5 * h * k2, r(sm), p)
        k4 = zdot(z + h * k3, r(s1), p)
        z = z + h / 6.0 * (k1 + 2.0 * (k2 + k3) + k4)
    return z


def commands(outputs, A, B, C, D, law, m: dict, *, v_max, period, f_max=None, models=None,
             d_s=None, s_l=None, s_f=None, eps=1e-6, alpha_a=None, alpha_b=None):
    """Commands (k, n_d) for measurement rows ``m`` (dict of arrays), before the
    engine's clipping to [0, v_max].

    ``"magnitude"``: the seed's 6.9 / 6.31 read with |U_d| (the force's sign is z_0's):
    ``|U_d| = alpha_a + alpha_b v`` solved for v, or, without alphas, on while the
    demand's magnitude exceeds the measured force's."""
    A, B, C, D = (np.atleast_2d(np.asarray(a, float)) for a in (A, B, C, D))
    n_d = D.shape[0]
    nx = 0 if A.size == 0 else A.shape[0]
    x = np.zeros(nx)
    k_rows = len(m["t"])
    out = np.zeros((k_rows, n_d))
    z = [0.0] * n_d
    xd_prev = [None] * n_d
    for k in range(k_rows):
        y = np.array([read_output(nm, i, m, k) for nm, i in outputs])
        f_c = (C @ x if nx else np.zeros(n_d)) + D @ y
        if nx:
            x = A @ x + B @ y
        for j in range(n_d):
            f = m["force"][k][j]
            on = (f_c[j] - f) * f > 0
            if law == "clipped":
                out[k, j] = v_max[j] if on else 0.0
            elif law == "modified-clipped":
                out[k, j] = v_max[j] * min(abs(f_c[j]) / f_max[j], 1.0) if on else 0.0
            elif law == "direct":
                out[k, j] = f_c[j]
            elif law == "magnitude":
                if alpha_a is None:
                    out[k, j] = v_max[j] if abs(f_c[j]) > abs(f) else 0.0
                else:
                    out[k, j] = (abs(f_c[j]) - alpha_a[j]) / alpha_b[j]
            else:
                p = models[j]
                xe = float(np.dot(d_s[j], m["q"][k])) / s_l[j] - p["x0"]
                xde = float(np.dot(d_s[j], m["qd"][k])) / s_l[j]
                if xd_prev[j] is not None:
                    zn = observer_step(z[j], xd_prev[j], xde, period, p)
                    if math.isfinite(zn):
                        z[j] = zn
                xd_prev[j] = xde
                num = (f_c[j] / s_f[j] - p["c_a"] * xde - p["k_a"] * xe
                       - p["alpha_a"] * z[j])
                den = p["c_b"] * xde + p["k_b"] * xe + p["alpha_b"] * z[j]
                out[k, j] = 0.0 if abs(den) < eps else num / den
    return out
