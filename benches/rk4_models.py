"""The damper models' equations as scalar Python, and one RK4 loop over them.

Written from the seed's equations (and the cited papers, as in each mrctl module),
not from mrctl. The same source runs interpreted (the "numpy reference": a plain
Python loop over numpy arrays) and compiled by numba's ``@njit``, so the two
timings are of exactly the same arithmetic. Inputs are linear between samples, as
in mrctl, so an RK4 step's midpoint stages see the mean of the two samples. The
Bouc-Wen z' is grouped as in mrctl (a short dependency chain), so that numba gets
the same arithmetic.

Each model is ``Model(cls, kwargs, pack, rhs, force, n_states)``: ``pack(kwargs)``
turns the mrctl constructor keywords into the float array ``p`` the functions take;
``rhs(s, x, xd, v, p, out)`` writes the state derivative; ``force(s, x, xd, v, p)``
returns the force. ``p[0]`` is the filter rate eta (4.22), 0 for no filter.
The functions are ``register_jitable``: plain Python when called from Python,
compiled inline when called from the njit-ed loop.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import NamedTuple

import numpy as np
from numba import njit
from numba.extending import register_jitable


class Model(NamedTuple):
    cls: str
    kwargs: dict
    pack: Callable
    rhs: Callable
    force: Callable
    n_states: int


def _packer(*names):
    def pack(kw):
        eta = kw.get("eta")
        return np.array([0.0 if eta is None else eta] + [kw[n] for n in names], dtype=float)
    return pack


@register_jitable
def _sgn(a):
    return 1.0 if a > 0 else (-1.0 if a < 0 else 0.0)


@register_jitable
def _vf(p, s_vf, v):
    """The command the model sees (4.22): the filter state, or v itself."""
    return s_vf if p[0] > 0 else v


@register_jitable
def _vf_dot(p, s_vf, v):
    return -p[0] * (s_vf - v) if p[0] > 0 else 0.0


@register_jitable
def _abs_pow(a, n):
    """|z|^n with the integer fast paths a careful implementation would take."""
    if n == 2.0:
        return a * a
    if n == 1.0:
        return a
    return a**n


# --- Bouc-Wen (2.3-2.4, 4.20-4.22): p = eta, alpha_a, alpha_b, c_a, c_b, k_a, k_b, x0,
#     phi, beta, kappa, n; state z, v_f
@register_jitable
def bw_rhs(s, x, xd, v, p, out):
    z = s[0]
    a = _abs_pow(abs(z), p[11])
    out[0] = (p[10] * xd - p[9] * xd * a) - p[8] * abs(xd) * math.copysign(a, z)
    out[1] = _vf_dot(p, s[1], v)


@register_jitable
def bw_force(s, x, xd, v, p):
    w = _vf(p, s[1], v)
    return ((p[3] + p[4] * w) * xd + (p[5] + p[6] * w) * (x - p[7])
            + (p[1] + p[2] * w) * s[0])


# --- Bingham (2.1, viscous term c0 xdot): p = eta, f_ca, f_cb, c_0a, c_0b, f_0; state v_f
@register_jitable
def bingham_rhs(s, x, xd, v, p, out):
    out[0] = _vf_dot(p, s[0], v)


@register_jitable
def bingham_force(s, x, xd, v, p):
    w = _vf(p, s[0], v)
    return (p[1] + p[2] * w) * _sgn(xd) + (p[3] + p[4] * w) * xd + p[5]


# --- extended Bingham (Gamota & Filisko 1991, 2.2): p = eta, f_ca, f_cb, c_0a, c_0b, k1,
#     c1, k2, f_0; state x1, x2, v_f
@register_jitable
def eb_rhs(s, x, xd, v, p, out):
    w = _vf(p, s[2], v)
    F = p[7] * (x - s[1])
    excess = abs(F) - (p[1] + p[2] * w)
    x1dot = math.copysign(excess, F) / (p[3] + p[4] * w) if excess > 0 else 0.0
    out[0] = x1dot
    out[1] = x1dot + (F - p[5] * (s[1] - s[0])) / p[6]
    out[2] = _vf_dot(p, s[2], v)


@register_jitable
def eb_force(s, x, xd, v, p):
    return p[7] * (x - s[1]) + p[8]


# --- Spencer's modified Bouc-Wen (2.5-2.7, errata item 3): p = eta, alpha_a, alpha_b,
#     c0_a, c0_b, c1_a, c1_b, k0, k1, x0, phi, beta, kappa, n; state y, z, u
@register_jitable
def _spencer_ydot(s, x, xd, v, p):
    w = _vf(p, s[2], v)
    c0 = p[3] + p[4] * w
    c1 = p[5] + p[6] * w
    return ((p[1] + p[2] * w) * s[1] + c0 * xd + p[7] * (x - s[0])) / (c0 + c1), c1


@register_jitable
def spencer_rhs(s, x, xd, v, p, out):
    ydot, _ = _spencer_ydot(s, x, xd, v, p)
    z, r = s[1], xd - ydot
    out[0] = ydot
    a = _abs_pow(abs(z), p[13])
    out[1] = (p[12] * r - p[11] * r * a) - p[10] * abs(r) * math.copysign(a, z)
    out[2] = _vf_dot(p, s[2], v)


@register_jitable
def spencer_force(s, x, xd, v, p):
    ydot, c1 = _spencer_ydot(s, x, xd, v, p)
    return c1 * ydot + p[8] * (x - p[9])


# --- Guo et al. 2006 (2.12): p = eta, a1_a, a1_b, a2_a, a2_b, a3, v0, x0; state v_f
@register_jitable
def guo_rhs(s, x, xd, v, p, out):
    out[0] = _vf_dot(p, s[0], v)


@register_jitable
def guo_force(s, x, xd, v, p):
    w = _vf(p, s[0], v)
    r = xd + p[6] / p[7] * x
    return (p[1] + p[2] * w) * math.tanh(p[5] * r) + (p[3] + p[4] * w) * r


# --- viscous + Dahl (2.13-2.14): p = eta, k_xa, k_xb, k_wa, k_wb, rho, sigma; state w, v_f
@register_jitable
def dahl_rhs(s, x, xd, v, p, out):
    out[0] = p[5] * (xd - p[6] * abs(xd) * s[0])
    out[1] = _vf_dot(p, s[1], v)


@register_jitable
def dahl_force(s, x, xd, v, p):
    w = _vf(p, s[1], v)
    return (p[1] + p[2] * w) * xd + (p[3] + p[4] * w) * s[0]


# --- LuGre (Jimenez & Alvarez-Icaza 2005): p = eta, sigma_a, sigma_0, sigma_1, sigma_2,
#     sigma_b, a_0; state z, v_f
@register_jitable
def lugre_rhs(s, x, xd, v, p, out):
    out[0] = xd - p[2] * p[6] * abs(xd) * s[0]
    out[1] = _vf_dot(p, s[1], v)


@register_jitable
def lugre_force(s, x, xd, v, p):
    w = _vf(p, s[1], v)
    zdot = xd - p[2] * p[6] * abs(xd) * s[0]
    return (p[1] + p[2] * w) * s[0] + p[3] * zdot + (p[4] + p[5] * w) * xd


# --- suspension damper (4.52-4.54): p = eta, f_c1, f_c2, c_mr1, c_mr2, mu, p; state i_f
@register_jitable
def susp_rhs(s, x, xd, v, p, out):
    out[0] = _vf_dot(p, s[0], v)


@register_jitable
def susp_force(s, x, xd, v, p):
    i = _vf(p, s[0], v)
    r = xd + p[6] * x
    return (p[1] * i + p[2]) * math.tanh(p[5] * r) + (p[3] * i + p[4]) * r


RD1005 = dict(alpha_a=33.27, alpha_b=182.65, c_a=754.41, c_b=712.73, k_a=1137.57,
              k_b=1443.50, x0=0.0, phi=4209.8, beta=4205.2, kappa=10246.0, n=2.0, eta=57.0)
BW_NAMES = ("alpha_a", "alpha_b", "c_a", "c_b", "k_a", "k_b", "x0", "phi", "beta", "kappa", "n")

MODELS = {
    "BoucWen rd1005 n=2 +filter": Model("BoucWen", RD1005, _packer(*BW_NAMES), bw_rhs,
                                        bw_force, 2),
    "BoucWen n=1.5": Model("BoucWen", dict(RD1005, n=1.5, eta=None), _packer(*BW_NAMES),
                           bw_rhs, bw_force, 2),
    "Bingham": Model("Bingham", dict(f_ca=10.0, f_cb=0.0, c_0a=20.0, c_0b=0.0, f_0=0.0,
                                     eta=57.0),
                     _packer("f_ca", "f_cb", "c_0a", "c_0b", "f_0"), bingham_rhs,
                     bingham_force, 1),
    "ExtendedBingham": Model("ExtendedBingham",
                             dict(f_ca=20.0, f_cb=40.0, c_0a=500.0, c_0b=200.0, k1=2e3,
                                  c1=1e3, k2=5e5, f_0=1.0, eta=None),
                             _packer("f_ca", "f_cb", "c_0a", "c_0b", "k1", "c1", "k2", "f_0"),
                             eb_rhs, eb_force, 3),
    "SpencerBoucWen": Model("SpencerBoucWen",
                            dict(alpha_a=14000.0, alpha_b=69500.0, c0_a=2100.0, c0_b=350.0,
                                 c1_a=28300.0, c1_b=295.0, k0=4690.0, k1=500.0, x0=0.143,
                                 phi=3.63e6, beta=3.63e6, kappa=301.0, n=2.0, eta=190.0),
                            _packer("alpha_a", "alpha_b", "c0_a", "c0_b", "c1_a", "c1_b",
                                    "k0", "k1", "x0", "phi", "beta", "kappa", "n"),
                            spencer_rhs, spencer_force, 3),
    "Guo": Model("Guo", dict(a1_a=20.0, a1_b=60.0, a2_a=300.0, a2_b=150.0, a3=40.0, v0=0.03,
                             x0=0.004, eta=None),
                 _packer("a1_a", "a1_b", "a2_a", "a2_b", "a3", "v0", "x0"), guo_rhs,
                 guo_force, 1),
    "Dahl": Model("Dahl", dict(k_xa=500.0, k_xb=300.0, k_wa=50.0, k_wb=80.0, rho=2000.0,
                               sigma=1.0, eta=None),
                  _packer("k_xa", "k_xb", "k_wa", "k_wb", "rho", "sigma"), dahl_rhs,
                  dahl_force, 2),
    "LuGre": Model("LuGre", dict(sigma_a=2e4, sigma_0=1.5e4, sigma_1=50.0, sigma_2=800.0,
                                 sigma_b=400.0, a_0=0.01, eta=None),
                   _packer("sigma_a", "sigma_0", "sigma_1", "sigma_2", "sigma_b", "a_0"),
                   lugre_rhs, lugre_force, 2),
    "SuspensionTanh": Model("SuspensionTanh", dict(f_c1=62.0, f_c2=1.5, c_mr1=48.0,
                                                   c_mr2=14.0, mu=130.0, p=1.0, eta=None),
                            _packer("f_c1", "f_c2", "c_mr1", "c_mr2", "mu", "p"), susp_rhs,
                            susp_force, 1),
}


def make_rk4(rhs, force, n_states: int, jit: bool = False):
    """An RK4 loop (one step per sample interval) over rhs/force, optionally njit-ed."""
    k = n_states

    def loop(t, x, xd, v, p):
        n = t.size
        f = np.empty(n)
        s = np.zeros(k)
        k1, k2, k3, k4, tmp = np.empty(k), np.empty(k), np.empty(k), np.empty(k), np.empty(k)
        f[0] = force(s, x[0], xd[0], v[0], p)
        for i in range(1, n):
            h = t[i] - t[i - 1]
            h2 = 0.5 * h
            xm, xdm = 0.5 * (x[i - 1] + x[i]), 0.5 * (xd[i - 1] + xd[i])
            vm = 0.5 * (v[i - 1] + v[i])
            rhs(s, x[i - 1], xd[i - 1], v[i - 1], p, k1)
            for j in range(k):
                tmp[j] = s[j] + h2 * k1[j]
            rhs(tmp, xm, xdm, vm, p, k2)
            for j in range(k):
                tmp[j] = s[j] + h2 * k2[j]
            rhs(tmp, xm, xdm, vm, p, k3)
            for j in range(k):
                tmp[j] = s[j] + h * k3[j]
            rhs(tmp, x[i], xd[i], v[i], p, k4)
            for j in range(k):
                s[j] += h / 6.0 * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j])
            f[i] = force(s, x[i], xd[i], v[i], p)
        return f

    return njit(loop) if jit else loop
