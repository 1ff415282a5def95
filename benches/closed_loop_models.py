"""The 3-story RTHT loop with the RD-1005 damper as one numba ``@njit`` RK4 loop.

The same equations as the plain-Python reference tests/reference/closed_loop.py
(seed 4.15-4.22; K in kN/m, SPEC-NOTES erratum 1), written from the seed, not from
mrctl: structure ``M x'' + C x' + K x = G_s f - M L_s a_g`` with ``G_s = [-1, 0, 0]^T``,
``L_s = [1, 1, 1]^T``; Bouc-Wen damper with n = 2 and the first-order command filter
(4.22) at piston displacement ``x_1 / S_L``, applying ``S_F f*`` (ideal actuator).
The ground acceleration is linear between record samples; RK4 from rest with the
command ``v`` constant. Every step's outputs (absolute accelerations, force) come
from the step's first stage, as in the reference.

``simulate(ag, dt_record, dt, v, with_damper, p, keep)``: ``p`` from `pack`; with
``keep`` the histories ``t, x (n, 3), x' (n, 3), acc (n, 3), f* (n,)`` are stored
(as the reference and mrctl's default do), else only the peaks are tracked.
Returns ``(peak drift (3,), peak |acc| (3,), peak |f*|, histories...)``. Compiled
with ``nogil=True``, so that threads run it in parallel (the batch baseline).

``simulate_backstepping(ag, dt_record, dt, v_max, h1, h2, p, keep)``: the same loop
under the clipped backstepping controller (5.36-5.42, 5.48), sampled every step: the
first floor in absolute coordinates ``y_1 = x_1 + x_g``, ``y_2 = x_1' + x_g'`` (5.40),
the coupling ``f_c = sum_{j>=2} (c_1j x_aj' + k_1j x_aj)`` (5.38), the ground force
``f_g = (sum_j c_1j) x_g' + (sum_j k_1j) x_g`` (5.39), the force law 5.42 and the
voltage ``v = V_max H((f_mr - f) f)`` (5.48) with ``f`` the applied force ``S_F f*``
measured at the sample (the command held before it). The ground velocity and
displacement are the exact integrals of the linear-between-samples acceleration.
Returns the same tuple plus the command history ``v (n,)``.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

M = 20253.0  # kg, every floor (4.16)
C = np.array([[7243.2, -2070.0, 0.0], [-2070.0, 4138.2, -2070.0],
              [0.0, -2070.0, 2070.0]])  # N s/m (4.17)
K = 1000.0 * np.array([[9932.0, -5661.0, 0.0], [-5661.0, 11338.0, -5661.0],
                       [0.0, -5661.0, 5661.0]])  # kN/m (4.18; SPEC-NOTES 1)
S_L, S_F = 7.25, 60.0
# RD-1005 (4.20-4.22), SI in the seed.
RD1005 = dict(alpha_a=33.27, alpha_b=182.65, c_a=754.41, c_b=712.73, k_a=1137.57,
              k_b=1443.50, phi=4209.8, beta=4205.2, kappa=10246.0, eta=57.0)
_ORDER = ("c_a", "c_b", "k_a", "k_b", "alpha_a", "alpha_b", "phi", "beta", "kappa", "eta")


def pack(params=RD1005):
    """The float array ``p`` of `simulate`: damper parameters, S_L, S_F, C, K, M."""
    return np.concatenate([[params[k] for k in _ORDER], [S_L, S_F], C.ravel(), K.ravel(),
                           [M]]).astype(np.float64)


@njit(inline="always", cache=False)
def _rhs(t, x1, x2, x3, v1, v2, v3, z, vf, ag, dt_record, last, v, with_damper, p):
    """State derivative (4.15, 4.21-4.22), the damper force f* and a_g(t)."""
    ca, cb, ka, kb, aa, ab, phi, beta, kappa, eta = p[0], p[1], p[2], p[3], p[4], p[5], \
        p[6], p[7], p[8], p[9]
    s_l, s_f = p[10], p[11]
    c11, c12, c21, c22, c23, c32, c33 = p[12], p[13], p[15], p[16], p[17], p[19], p[20]
    k11, k12, k21, k22, k23, k32, k33 = p[21], p[22], p[24], p[25], p[26], p[28], p[29]
    m = p[30]
    if with_damper:
        xp, xpd = x1 / s_l, v1 / s_l
        fs = (ca + cb * vf) * xpd + (ka + kb * vf) * xp + (aa + ab * vf) * z
        dz = -phi * abs(xpd) * z * abs(z) - beta * xpd * z * z + kappa * xpd  # n = 2
        dvf = -eta * (vf - v)
    else:
        fs = dz = dvf = 0.0
    s = t / dt_record
    i = min(int(s), last - 1)
    a = s - i
    g = ag[i] + a * (ag[i + 1] - ag[i])
    a1 = (-(c11 * v1 + c12 * v2) - (k11 * x1 + k12 * x2) - s_f * fs) / m - g
    a2 = (-(c21 * v1 + c22 * v2 + c23 * v3) - (k21 * x1 + k22 * x2 + k23 * x3)) / m - g
    a3 = (-(c32 * v2 + c33 * v3) - (k32 * x2 + k33 * x3)) / m - g
    return a1, a2, a3, dz, dvf, fs, g


@njit(cache=False, nogil=True)
def simulate(ag, dt_record, dt, v, with_damper, p, keep):
    last = ag.size - 1
    n_steps = int(math.floor(last * dt_record / dt * (1 + 1e-12)))
    n_kept = n_steps + 1 if keep else 1
    ts = np.zeros(n_kept)
    xs = np.zeros((n_kept, 3))
    vs = np.zeros((n_kept, 3))
    accs = np.zeros((n_kept, 3))
    fss = np.zeros(n_kept)
    pd = np.zeros(3)
    pa = np.zeros(3)
    pf = 0.0
    x1 = x2 = x3 = v1 = v2 = v3 = z = vf = 0.0
    h2 = 0.5 * dt
    h6 = dt / 6.0
    for k in range(n_steps + 1):
        t = k * dt
        a1, a2, a3, dz1, dvf1, fs, g = _rhs(t, x1, x2, x3, v1, v2, v3, z, vf, ag, dt_record,
                                            last, v, with_damper, p)
        d1, d2, d3 = abs(x1), abs(x2 - x1), abs(x3 - x2)
        pd[0], pd[1], pd[2] = max(pd[0], d1), max(pd[1], d2), max(pd[2], d3)
        b1, b2, b3 = a1 + g, a2 + g, a3 + g
        pa[0], pa[1], pa[2] = max(pa[0], abs(b1)), max(pa[1], abs(b2)), max(pa[2], abs(b3))
        pf = max(pf, abs(fs))
        if keep:
            ts[k] = t
            xs[k, 0], xs[k, 1], xs[k, 2] = x1, x2, x3
            vs[k, 0], vs[k, 1], vs[k, 2] = v1, v2, v3
            accs[k, 0], accs[k, 1], accs[k, 2] = b1, b2, b3
            fss[k] = fs
        if k == n_steps:
            break
        # k1 = (v1, v2, v3, a1, a2, a3, dz1, dvf1)
        q1, q2, q3 = x1 + h2 * v1, x2 + h2 * v2, x3 + h2 * v3
        w1, w2, w3 = v1 + h2 * a1, v2 + h2 * a2, v3 + h2 * a3
        zz, ff = z + h2 * dz1, vf + h2 * dvf1
        e1, e2, e3, dz2, dvf2, _, _ = _rhs(t + h2, q1, q2, q3, w1, w2, w3, zz, ff, ag,
                                           dt_record, last, v, with_damper, p)
        u1, u2, u3 = w1, w2, w3  # k2's displacement rates
        q1, q2, q3 = x1 + h2 * u1, x2 + h2 * u2, x3 + h2 * u3
        w1, w2, w3 = v1 + h2 * e1, v2 + h2 * e2, v3 + h2 * e3
        zz, ff = z + h2 * dz2, vf + h2 * dvf2
        f1, f2, f3, dz3, dvf3, _, _ = _rhs(t + h2, q1, q2, q3, w1, w2, w3, zz, ff, ag,
                                           dt_record, last, v, with_damper, p)
        r1, r2, r3 = w1, w2, w3  # k3's displacement rates
        q1, q2, q3 = x1 + dt * r1, x2 + dt * r2, x3 + dt * r3
        w1, w2, w3 = v1 + dt * f1, v2 + dt * f2, v3 + dt * f3
        zz, ff = z + dt * dz3, vf + dt * dvf3
        g1, g2, g3, dz4, dvf4, _, _ = _rhs(t + dt, q1, q2, q3, w1, w2, w3, zz, ff, ag,
                                           dt_record, last, v, with_damper, p)
        # k4's displacement rates are w1..w3
        x1 += h6 * (v1 + 2.0 * (u1 + r1) + w1)
        x2 += h6 * (v2 + 2.0 * (u2 + r2) + w2)
        x3 += h6 * (v3 + 2.0 * (u3 + r3) + w3)
        v1 += h6 * (a1 + 2.0 * (e1 + f1) + g1)
        v2 += h6 * (a2 + 2.0 * (e2 + f2) + g2)
        v3 += h6 * (a3 + 2.0 * (e3 + f3) + g3)
        z += h6 * (dz1 + 2.0 * (dz2 + dz3) + dz4)
        vf += h6 * (dvf1 + 2.0 * (dvf2 + dvf3) + dvf4)
    return pd, pa, pf, ts, xs, vs, accs, fss


@njit(cache=False)
def ground_motion(ag, dt_record):
    """Ground velocity and displacement at the record samples: exact integrals of the
    acceleration taken linear between samples, from rest."""
    vg = np.zeros(ag.size)
    xg = np.zeros(ag.size)
    for k in range(ag.size - 1):
        a0, a1 = ag[k], ag[k + 1]
        vg[k + 1] = vg[k] + 0.5 * dt_record * (a0 + a1)
        xg[k + 1] = xg[k] + dt_record * vg[k] + dt_record * dt_record * (a0 / 3.0 + a1 / 6.0)
    return vg, xg


@njit(cache=False, nogil=True)
def simulate_backstepping(ag, dt_record, dt, v_max, h1, h2, p, keep):
    last = ag.size - 1
    vgs, xgs = ground_motion(ag, dt_record)
    n_steps = int(math.floor(last * dt_record / dt * (1 + 1e-12)))
    n_kept = n_steps + 1 if keep else 1
    ts = np.zeros(n_kept)
    xs = np.zeros((n_kept, 3))
    vs = np.zeros((n_kept, 3))
    accs = np.zeros((n_kept, 3))
    fss = np.zeros(n_kept)
    cmd = np.zeros(n_kept)
    pd = np.zeros(3)
    pa = np.zeros(3)
    pf = 0.0
    s_f, m1 = p[11], p[30]
    c11, c12, c13, k11, k12, k13 = p[12], p[13], p[14], p[21], p[22], p[23]
    x1 = x2 = x3 = v1 = v2 = v3 = z = vf = 0.0
    v = 0.0
    h_2 = 0.5 * dt
    h6 = dt / 6.0
    for k in range(n_steps + 1):
        t = k * dt
        a1, a2, a3, dz1, dvf1, fs, g = _rhs(t, x1, x2, x3, v1, v2, v3, z, vf, ag, dt_record,
                                            last, v, True, p)
        # the sample: measurements with the held command, then the new command (5.48)
        s = t / dt_record
        i = min(int(s), last - 1)
        tau = t - i * dt_record
        da = (ag[i + 1] - ag[i]) / dt_record
        vg = vgs[i] + tau * (ag[i] + 0.5 * tau * da)
        xg = xgs[i] + tau * vgs[i] + tau * tau * (0.5 * ag[i] + tau * da / 6.0)
        y1, y2 = x1 + xg, v1 + vg
        f_c = c12 * (v2 + vg) + k12 * (x2 + xg) + c13 * (v3 + vg) + k13 * (x3 + xg)
        f_g = (c11 + c12 + c13) * vg + (k11 + k12 + k13) * xg
        f_mr = ((m1 - k11 + h1 * h2 * m1) * y1 + (h1 * m1 - c11 + h2 * m1) * y2
                - f_c + f_g)
        f = s_f * fs
        v = v_max if (f_mr - f) * f > 0.0 else 0.0
        dvf1 = -p[9] * (vf - v)  # the first stage with the new command (4.22)
        d1, d2, d3 = abs(x1), abs(x2 - x1), abs(x3 - x2)
        pd[0], pd[1], pd[2] = max(pd[0], d1), max(pd[1], d2), max(pd[2], d3)
        b1, b2, b3 = a1 + g, a2 + g, a3 + g
        pa[0], pa[1], pa[2] = max(pa[0], abs(b1)), max(pa[1], abs(b2)), max(pa[2], abs(b3))
        pf = max(pf, abs(fs))
        if keep:
            ts[k] = t
            xs[k, 0], xs[k, 1], xs[k, 2] = x1, x2, x3
            vs[k, 0], vs[k, 1], vs[k, 2] = v1, v2, v3
            accs[k, 0], accs[k, 1], accs[k, 2] = b1, b2, b3
            fss[k] = fs
            cmd[k] = v
        if k == n_steps:
            break
        q1, q2, q3 = x1 + h_2 * v1, x2 + h_2 * v2, x3 + h_2 * v3
        w1, w2, w3 = v1 + h_2 * a1, v2 + h_2 * a2, v3 + h_2 * a3
        zz, ff = z + h_2 * dz1, vf + h_2 * dvf1
        e1, e2, e3, dz2, dvf2, _, _ = _rhs(t + h_2, q1, q2, q3, w1, w2, w3, zz, ff, ag,
                                           dt_record, last, v, True, p)
        u1, u2, u3 = w1, w2, w3
        q1, q2, q3 = x1 + h_2 * u1, x2 + h_2 * u2, x3 + h_2 * u3
        w1, w2, w3 = v1 + h_2 * e1, v2 + h_2 * e2, v3 + h_2 * e3
        zz, ff = z + h_2 * dz2, vf + h_2 * dvf2
        f1, f2, f3, dz3, dvf3, _, _ = _rhs(t + h_2, q1, q2, q3, w1, w2, w3, zz, ff, ag,
                                           dt_record, last, v, True, p)
        r1, r2, r3 = w1, w2, w3
        q1, q2, q3 = x1 + dt * r1, x2 + dt * r2, x3 + dt * r3
        w1, w2, w3 = v1 + dt * f1, v2 + dt * f2, v3 + dt * f3
        zz, ff = z + dt * dz3, vf + dt * dvf3
        g1, g2, g3, dz4, dvf4, _, _ = _rhs(t + dt, q1, q2, q3, w1, w2, w3, zz, ff, ag,
                                           dt_record, last, v, True, p)
        x1 += h6 * (v1 + 2.0 * (u1 + r1) + w1)
        x2 += h6 * (v2 + 2.0 * (u2 + r2) + w2)
        x3 += h6 * (v3 + 2.0 * (u3 + r3) + w3)
        v1 += h6 * (a1 + 2.0 * (e1 + f1) + g1)
        v2 += h6 * (a2 + 2.0 * (e2 + f2) + g2)
        v3 += h6 * (a3 + 2.0 * (e3 + f3) + g3)
        z += h6 * (dz1 + 2.0 * (dz2 + dz3) + dz4)
        vf += h6 * (dvf1 + 2.0 * (dvf2 + dvf3) + dvf4)
    return pd, pa, pf, ts, xs, vs, accs, fss, cmd


@njit(cache=False, nogil=True)
def simulate_general(ag, dt_record, dt, v, p, minv_k, minv_c, minv_g, d_s, s_l, s_f):
    """A shear building of any size ``n`` with ``nd`` RD-1005 dampers (passive command
    ``v``), peaks only: the same equations as `simulate` written for matrices,
    ``q'' = -M^-1 C q' - M^-1 K q + M^-1 G_s S_F f* - a_g`` (4.15, ``L_s = 1``) with
    damper ``j`` at the piston displacement ``(D_s q)_j / S_L`` (4.20-4.22).
    Returns the peak drifts ``(n,)``."""
    ca, cb, ka, kb, aa, ab, phi, beta, kappa, eta = p[0], p[1], p[2], p[3], p[4], p[5], \
        p[6], p[7], p[8], p[9]
    n, nd = minv_k.shape[0], d_s.shape[0]
    m = 2 * n + 2 * nd
    last = ag.size - 1
    n_steps = int(math.floor(last * dt_record / dt * (1 + 1e-12)))
    y = np.zeros(m)
    for j in range(nd):
        y[2 * n + nd + j] = 0.0
    k1, k2, k3, k4, tmp = np.zeros(m), np.zeros(m), np.zeros(m), np.zeros(m), np.zeros(m)
    fs = np.zeros(nd)
    pd = np.zeros(n)

    def rhs(t, y, out):
        s = t / dt_record
        i = min(int(s), last - 1)
        a = s - i
        g = ag[i] + a * (ag[i + 1] - ag[i])
        for j in range(nd):
            xp = 0.0
            xpd = 0.0
            for c in range(n):
                xp += d_s[j, c] * y[c]
                xpd += d_s[j, c] * y[n + c]
            xp /= s_l
            xpd /= s_l
            z = y[2 * n + j]
            vf = y[2 * n + nd + j]
            fs[j] = (ca + cb * vf) * xpd + (ka + kb * vf) * xp + (aa + ab * vf) * z
            out[2 * n + j] = -phi * abs(xpd) * z * abs(z) - beta * xpd * z * z + kappa * xpd
            out[2 * n + nd + j] = -eta * (vf - v)
        for r in range(n):
            out[r] = y[n + r]
            acc = -g
            for c in range(n):
                acc -= minv_c[r, c] * y[n + c] + minv_k[r, c] * y[c]
            for j in range(nd):
                acc += minv_g[r, j] * s_f * fs[j]
            out[n + r] = acc

    h2 = 0.5 * dt
    for k in range(n_steps + 1):
        t = k * dt
        prev = 0.0
        for r in range(n):
            d = abs(y[r] - prev)
            prev = y[r]
            if d > pd[r]:
                pd[r] = d
        if k == n_steps:
            break
        rhs(t, y, k1)
        for r in range(m):
            tmp[r] = y[r] + h2 * k1[r]
        rhs(t + h2, tmp, k2)
        for r in range(m):
            tmp[r] = y[r] + h2 * k2[r]
        rhs(t + h2, tmp, k3)
        for r in range(m):
            tmp[r] = y[r] + dt * k3[r]
        rhs(t + dt, tmp, k4)
        for r in range(m):
            y[r] += dt / 6.0 * (k1[r] + 2.0 * (k2[r] + k3[r]) + k4[r])
    return pd


@njit(cache=False, nogil=True)
def simulate_isolated(ag, dt_record, dt, minv_k, minv_c, minv_g, d_s, l_s, mu_max, delta_mu,
                      nu, q_normal, v_s):
    """A building on sliding friction isolators (seed 4.1-4.8 in relative coordinates),
    peaks only: ``q'' = -M^-1 C q' - M^-1 K q + M^-1 G_s f - L_s a_g`` with the isolator
    ``j``'s resisting force of 4.3, regularized as mrctl's device,
    ``f = tanh(u / v_s) [mu_max - delta_mu exp(-nu |u|)] Q`` at the sliding velocity
    ``u = (D_s q')_j``; no device state. Written from 4.3 (not from mrctl). Returns the
    peak drifts ``(n,)`` (the first is the base's sliding displacement)."""
    n, nd = minv_k.shape[0], d_s.shape[0]
    m = 2 * n
    last = ag.size - 1
    n_steps = int(math.floor(last * dt_record / dt * (1 + 1e-12)))
    y = np.zeros(m)
    k1, k2, k3, k4, tmp = np.zeros(m), np.zeros(m), np.zeros(m), np.zeros(m), np.zeros(m)
    fs = np.zeros(nd)
    pd = np.zeros(n)

    def rhs(t, y, out):
        s = t / dt_record
        i = min(int(s), last - 1)
        a = s - i
        g = ag[i] + a * (ag[i + 1] - ag[i])
        for j in range(nd):
            u = 0.0
            for c in range(n):
                u += d_s[j, c] * y[n + c]
            sgn = math.tanh(u / v_s) if v_s > 0.0 else (1.0 if u > 0.0 else
                                                           (-1.0 if u < 0.0 else 0.0))
            fs[j] = sgn * (mu_max - delta_mu * math.exp(-nu * abs(u))) * q_normal
        for r in range(n):
            out[r] = y[n + r]
            acc = -l_s[r] * g
            for c in range(n):
                acc -= minv_c[r, c] * y[n + c] + minv_k[r, c] * y[c]
            for j in range(nd):
                acc += minv_g[r, j] * fs[j]
            out[n + r] = acc

    h2 = 0.5 * dt
    for k in range(n_steps + 1):
        t = k * dt
        prev = 0.0
        for r in range(n):
            d = abs(y[r] - prev)
            prev = y[r]
            if d > pd[r]:
                pd[r] = d
        if k == n_steps:
            break
        rhs(t, y, k1)
        for r in range(m):
            tmp[r] = y[r] + h2 * k1[r]
        rhs(t + h2, tmp, k2)
        for r in range(m):
            tmp[r] = y[r] + h2 * k2[r]
        rhs(t + h2, tmp, k3)
        for r in range(m):
            tmp[r] = y[r] + dt * k3[r]
        rhs(t + dt, tmp, k4)
        for r in range(m):
            y[r] += dt / 6.0 * (k1[r] + 2.0 * (k2[r] + k3[r]) + k4[r])
    return pd


@njit(cache=False, nogil=True)
def simulate_rtht(ag, dt_record, dt, v, p, a_f, b_f, c_f, d_f, a_a, b_a, c_a, k_t, tau_t):
    """The 3-story RTHT loop of `simulate` with the hydraulic actuator, the bumpless
    transfer and the feed-forward compensator between the building and the damper
    (seed 4.23-4.35, transfer functions as SPEC-NOTES 5 reads them; the same equations
    as tests/reference/rtht.py, there solved by scipy), command ``v`` constant, peaks
    only. The two compensator blocks ``G_ff,V0``, ``G_ff,Vmax`` are one state space
    ``(a_f, b_f, c_f, d_f)`` of input ``x_d = x_1 / S_L`` and outputs ``y_0, y_1``; the
    two actuator blocks ``G_V0``, ``G_Vmax`` one ``(a_a, b_a, c_a)`` of input
    ``x_c = y_0 + (y_1 - y_0) v_t`` and outputs ``p_0, p_1``; the piston follows
    ``x_p = p_0 + (p_1 - p_0) v_t`` (its velocity by the chain rule, the blocks being
    strictly proper), ``v_t' = (k_t v - v_t) / tau_t`` (4.28-4.29). Returns the peak
    drifts ``(3,)``."""
    ca, cb, ka, kb, aa, ab, phi, beta, kappa, eta = p[0], p[1], p[2], p[3], p[4], p[5], \
        p[6], p[7], p[8], p[9]
    s_l, s_f = p[10], p[11]
    cm = p[12:21].reshape(3, 3)
    km = p[21:30].reshape(3, 3)
    mass = p[30]
    nf, na = a_f.shape[0], a_a.shape[0]
    m = 9 + nf + na  # x (3), x' (3), z, v_f, v_t, compensator, actuator
    last = ag.size - 1
    n_steps = int(math.floor(last * dt_record / dt * (1 + 1e-12)))
    y = np.zeros(m)
    k1, k2, k3, k4, tmp = np.zeros(m), np.zeros(m), np.zeros(m), np.zeros(m), np.zeros(m)
    pd = np.zeros(3)

    def rhs(t, y, out):
        s = t / dt_record
        i = min(int(s), last - 1)
        a = s - i
        g = ag[i] + a * (ag[i + 1] - ag[i])
        z, vf, vt = y[6], y[7], y[8]
        dvt = (k_t * v - vt) / tau_t
        x_d = y[0] / s_l
        y0 = d_f[0] * x_d
        y1 = d_f[1] * x_d
        for r in range(nf):
            acc = b_f[r] * x_d
            for c in range(nf):
                acc += a_f[r, c] * y[9 + c]
            out[9 + r] = acc
            y0 += c_f[0, r] * y[9 + r]
            y1 += c_f[1, r] * y[9 + r]
        x_c = y0 + (y1 - y0) * vt
        p0 = p1 = r0 = r1 = 0.0
        for r in range(na):
            acc = b_a[r] * x_c
            for c in range(na):
                acc += a_a[r, c] * y[9 + nf + c]
            out[9 + nf + r] = acc
            p0 += c_a[0, r] * y[9 + nf + r]
            p1 += c_a[1, r] * y[9 + nf + r]
        for r in range(na):
            r0 += c_a[0, r] * out[9 + nf + r]
            r1 += c_a[1, r] * out[9 + nf + r]
        x_p = p0 + (p1 - p0) * vt
        xdot_p = r0 + (r1 - r0) * vt + (p1 - p0) * dvt
        fs = (ca + cb * vf) * xdot_p + (ka + kb * vf) * x_p + (aa + ab * vf) * z
        out[6] = -phi * abs(xdot_p) * z * abs(z) - beta * xdot_p * z * z + kappa * xdot_p
        out[7] = -eta * (vf - v)
        out[8] = dvt
        for r in range(3):
            out[r] = y[3 + r]
            f = -s_f * fs if r == 0 else 0.0  # G_s = [-1, 0, 0]
            for c in range(3):
                f -= cm[r, c] * y[3 + c] + km[r, c] * y[c]
            out[3 + r] = f / mass - g

    h2 = 0.5 * dt
    for k in range(n_steps + 1):
        t = k * dt
        prev = 0.0
        for r in range(3):
            d = abs(y[r] - prev)
            prev = y[r]
            if d > pd[r]:
                pd[r] = d
        if k == n_steps:
            break
        rhs(t, y, k1)
        for r in range(m):
            tmp[r] = y[r] + h2 * k1[r]
        rhs(t + h2, tmp, k2)
        for r in range(m):
            tmp[r] = y[r] + h2 * k2[r]
        rhs(t + h2, tmp, k3)
        for r in range(m):
            tmp[r] = y[r] + dt * k3[r]
        rhs(t + dt, tmp, k4)
        for r in range(m):
            y[r] += dt / 6.0 * (k1[r] + 2.0 * (k2[r] + k3[r]) + k4[r])
    return pd


# The RTHT blocks (seed 4.23, 4.24, 4.30, 4.31 as SPEC-NOTES item 5 reads them): actuator
# denominators at 0 V and V_max, compensator G_ff = G^-1 times a fast pole triple.
RTHT_TAU_T, RTHT_K_T = 0.0048, 0.2  # s (4.29); 1/V = 1/V_max (SPEC-NOTES 6)
_DEN_V0 = np.polymul([0.0062, 1.0], [2.639e-5, 0.0059, 1.0])
_DEN_VMAX = np.polymul([0.0094, 1.0], [2.618e-5, 0.0058, 1.0])
_DEN_FF_V0 = np.polymul([4.129e-4, 1.0], [1.173e-7, 3.909e-4, 1.0])
_DEN_FF_VMAX = np.polymul([6.289e-4, 1.0], [1.164e-7, 3.857e-4, 1.0])


def rtht_blocks():
    """``(a_f, b_f, c_f, d_f, a_a, b_a, c_a)`` of `simulate_rtht`: the compensator pair
    ``G_ff,V0 = den_V0 / den_ff,V0``, ``G_ff,Vmax`` and the actuator pair ``G_V0 =
    1 / den_V0``, ``G_Vmax``, each realized by ``scipy.signal.tf2ss`` and stacked."""
    from scipy import signal
    from scipy.linalg import block_diag

    f0 = signal.tf2ss(_DEN_V0, _DEN_FF_V0)
    f1 = signal.tf2ss(_DEN_VMAX, _DEN_FF_VMAX)
    g0 = signal.tf2ss([1.0], _DEN_V0)
    g1 = signal.tf2ss([1.0], _DEN_VMAX)
    return (block_diag(f0[0], f1[0]), np.concatenate([f0[1][:, 0], f1[1][:, 0]]),
            block_diag(f0[2], f1[2]), np.array([f0[3][0, 0], f1[3][0, 0]]),
            block_diag(g0[0], g1[0]), np.concatenate([g0[1][:, 0], g1[1][:, 0]]),
            block_diag(g0[2], g1[2]))
