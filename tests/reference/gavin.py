"""Gavin's hyperbolic-tangent damper reference (seed 2.8-2.11, 3.2), plain numpy + scipy.

Written from the equations: the plastic deformation x0 of the mass m0 obeys
m0 x0'' = k1 (x - x0) + c1 (xdot - x0') - k0 x0 - c0 x0' - f0 tanh(x0'/V_ref) and the
force is f = k1 (x - x0) + c1 (xdot - x0') (2.9); k0, k1, c1, f0 = slope v + intercept
(3.2, "_a" slope, "_b" intercept). Stiff, so solved by an implicit scipy method with
the analytic Jacobian at tight tolerance: LSODA at rtol 1e-10 by default (on the 4 Hz,
0.8 cm, 3 V test it agrees with Radau at rtol 1e-11 to 2e-9 in force, in a quarter of
the time).
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from .common import LinearInputs


def coefficients(p: dict, v):
    """k0, k1, c1, f0 at command v (3.2)."""
    return (p["k0_a"] * v + p["k0_b"], p["k1_a"] * v + p["k1_b"],
            p["c1_a"] * v + p["c1_b"], p["f0_a"] * v + p["f0_b"])


def simulate(p: dict, t, x, xdot, v, y0=(0.0, 0.0, 0.0), method="LSODA", rtol=1e-10,
             atol=1e-13):
    """Force and states [x0, x0dot, v_f] of Gavin's model at the samples."""
    u = LinearInputs(t, x, xdot, v)
    eta = p.get("eta")
    m0, c0, vr = p["m0"], p["c0"], p["v_ref"]

    def rhs(tau, y):
        x0, x0d, vf = y
        xx, xd, vv = u(tau)
        k0, k1, c1, f0 = coefficients(p, vv if eta is None else vf)
        acc = (k1 * (xx - x0) + c1 * (xd - x0d) - k0 * x0 - c0 * x0d
               - f0 * np.tanh(x0d / vr)) / m0
        return [x0d, acc, 0.0 if eta is None else -eta * (vf - vv)]

    def jac(tau, y):
        x0, x0d, vf = y
        xx, xd, vv = u(tau)
        k0, k1, c1, f0 = coefficients(p, vv if eta is None else vf)
        th = np.tanh(x0d / vr)
        j = np.zeros((3, 3))
        j[0, 1] = 1.0
        j[1, 0] = -(k0 + k1) / m0
        j[1, 1] = -(c0 + c1 + f0 * (1.0 - th * th) / vr) / m0
        if eta is not None:
            j[1, 2] = (p["k1_a"] * (xx - x0) + p["c1_a"] * (xd - x0d) - p["k0_a"] * x0
                       - p["f0_a"] * th) / m0
            j[2, 2] = -eta
        return j

    t = np.asarray(t, float)
    kw = {"jac": jac} if method in ("Radau", "BDF", "LSODA") else {}
    sol = solve_ivp(rhs, (t[0], t[-1]), np.asarray(y0, float), method=method, t_eval=t,
                    rtol=rtol, atol=atol, **kw)
    if not sol.success:
        raise RuntimeError(sol.message)
    y = sol.y.T
    _, k1, c1, _ = coefficients(p, u.v if eta is None else y[:, 2])
    f = k1 * (np.asarray(x) - y[:, 0]) + c1 * (np.asarray(xdot) - y[:, 1])
    return f, y
