"""Yielding shear building reference, plain numpy + scipy, written from the equations.

    M q'' + C q' + K q + T^T (V(d) - k_i d) - T^T diag(theta) d = G f(t) - M L a_g(t)

d = T q the story drifts (T the chain from the ground), V the story springs:

* bilinear with kinematic hardening (Steel01 with no isotropic hardening): elastic
  branches of slope k0 between the surfaces b k0 d -+ (1 - b) F_y;
* Bouc-Wen: V = alpha k0 d + (1 - alpha) k0 z,
  z' = -phi |d'| z |z|^(n-1) - beta d' |z|^n + kappa d'.

a_g and f linear between samples. Integrated with scipy's DOP853 at tight tolerance,
one record interval at a time, the bilinear regime switches found by scipy's own
event location (terminal events on the switching functions, restart after each):
an algorithm independent of mrctl's (fixed-step RK4 with Illinois on trial steps).
The work on each spring, w' = V d', is integrated with the rest.

A device (``device=``: a damper in the loop at a constant command) adds its own states
and force: ``f = device(q, q', s) -> (forces, s')``, the forces added to the given ones.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

ELASTIC, UPPER, LOWER = 0, 1, -1


def bilinear(k0, fy, b):
    return {"kind": "bilinear", "k0": float(k0), "fy": float(fy), "b": float(b)}


def bouc_wen(k0, alpha, phi, beta, kappa, n):
    return {"kind": "bouc_wen", "k0": float(k0), "alpha": float(alpha), "phi": float(phi),
            "beta": float(beta), "kappa": float(kappa), "n": float(n)}


def initial_stiffness(s):
    if s is None:
        return 0.0
    if s["kind"] == "bilinear":
        return s["k0"]
    return s["k0"] * (s["alpha"] + (1 - s["alpha"]) * s["kappa"])


class _Model:
    def __init__(self, M, C, K, G, L, stories, theta):
        self.M, self.C, self.K = (np.asarray(a, float) for a in (M, C, K))
        n = self.M.shape[0]
        self.n = n
        self.G = np.asarray(G, float).reshape(n, -1)
        self.L = np.asarray(L, float)
        self.stories = list(stories)
        self.theta = np.zeros(n) if theta is None else np.asarray(theta, float)
        self.T = np.eye(n) - np.eye(n, k=-1)
        self.Minv = np.linalg.inv(self.M)
        self.k_i = np.array([initial_stiffness(s) for s in self.stories])
        self.bw = [j for j, s in enumerate(self.stories) if s and s["kind"] == "bouc_wen"]
        self.bl = [j for j, s in enumerate(self.stories) if s and s["kind"] == "bilinear"]
        # Bilinear branch data per story: regime, V_c, d_c.
        self.regime = {j: ELASTIC for j in self.bl}
        self.vc = {j: 0.0 for j in self.bl}
        self.dc = {j: 0.0 for j in self.bl}

    # State: q (n), qd (n), z per Bouc-Wen story, w per story.
    def unpack(self, y):
        n = self.n
        q, qd = y[:n], y[n:2 * n]
        z = y[2 * n:2 * n + len(self.bw)]
        return q, qd, z

    def shears(self, d, z):
        V = np.zeros(self.n)
        for j in self.bl:
            s = self.stories[j]
            if self.regime[j] == ELASTIC:
                V[j] = self.vc[j] + s["k0"] * (d[j] - self.dc[j])
            else:
                V[j] = s["b"] * s["k0"] * d[j] + self.regime[j] * (1 - s["b"]) * s["fy"]
        for i, j in enumerate(self.bw):
            s = self.stories[j]
            V[j] = s["alpha"] * s["k0"] * d[j] + (1 - s["alpha"]) * s["k0"] * z[i]
        return V

    def rhs(self, q, qd, z, ag, f):
        d, dd = self.T @ q, self.T @ qd
        V = self.shears(d, z)
        R = self.K @ q + self.T.T @ (V - self.k_i * d - self.theta * d)
        qdd = self.Minv @ (self.G @ f - self.C @ qd - R) - self.L * ag
        zd = np.empty(len(self.bw))
        for i, j in enumerate(self.bw):
            s = self.stories[j]
            a = abs(z[i]) ** s["n"]
            zd[i] = (-s["phi"] * abs(dd[j]) * np.sign(z[i]) * a - s["beta"] * dd[j] * a
                     + s["kappa"] * dd[j])
        return qdd, zd, V * dd

    def switching(self, j, y):
        q, qd, _ = self.unpack(y)
        d = q[j] - (q[j - 1] if j else 0.0)
        dd = qd[j] - (qd[j - 1] if j else 0.0)
        s = self.stories[j]
        if self.regime[j] == ELASTIC:
            v = self.vc[j] + s["k0"] * (d - self.dc[j])
            return (1 - s["b"]) * s["fy"] - abs(v - s["b"] * s["k0"] * d)
        return self.regime[j] * dd

    def switch(self, j, y):
        q, _, _ = self.unpack(y)
        d = q[j] - (q[j - 1] if j else 0.0)
        s = self.stories[j]
        if self.regime[j] == ELASTIC:
            v = self.vc[j] + s["k0"] * (d - self.dc[j])
            self.regime[j] = UPPER if v - s["b"] * s["k0"] * d > 0 else LOWER
        else:
            self.vc[j] = s["b"] * s["k0"] * d + self.regime[j] * (1 - s["b"]) * s["fy"]
            self.dc[j] = d
            self.regime[j] = ELASTIC


def respond(M, C, K, G, L, t, a_g, stories, theta=None, forces=None, rtol=1e-11,
            atol=1e-14, device=None):
    """Response at the sample times t from rest.

    ``device``: ``(n_states, s0, fn)`` with ``fn(q, qd, s) -> (forces (n_d,), s')``.
    Returns a dict with q, qd (len(t), n), shear (len(t), n), work (len(t), n), the
    device's states and forces (len(t), ...) and the number of bilinear events.
    """
    m = _Model(M, C, K, G, L, stories, theta)
    n, nb = m.n, len(m.bw)
    nds, s0, fn = device if device is not None else (0, [], None)
    t = np.asarray(t, float)
    a_g = np.asarray(a_g, float)
    F = (np.zeros((t.size, m.G.shape[1])) if forces is None
         else np.asarray(forces, float).reshape(t.size, m.G.shape[1]))
    y = np.zeros(3 * n + nb + nds)
    y[3 * n + nb:] = s0
    out = np.zeros((t.size, y.size))
    out[0] = y
    shear = np.zeros((t.size, n))
    dev_f = np.zeros((t.size, m.G.shape[1]))
    events = 0
    for i in range(t.size - 1):
        t0, t1 = t[i], t[i + 1]

        def rhs(tau, s, i=i, t0=t0, t1=t1):
            w = (tau - t0) / (t1 - t0)
            ag = a_g[i] + w * (a_g[i + 1] - a_g[i])
            f = F[i] + w * (F[i + 1] - F[i])
            q, qd, z = m.unpack(s)
            sd = []
            if fn is not None:
                fd, sd = fn(q, qd, s[3 * n + nb:])
                f = f + fd
            qdd, zd, wd = m.rhs(q, qd, z, ag, f)
            return np.concatenate([qd, qdd, zd, wd, sd])

        def make_event(j):
            def ev(tau, s):
                return m.switching(j, s)
            ev.terminal = True
            ev.direction = -1
            return ev

        ta = t0
        while True:
            evs = [make_event(j) for j in m.bl]
            sol = solve_ivp(rhs, (ta, t1), y, method="DOP853", rtol=rtol, atol=atol,
                            events=evs or None)
            if not sol.success:
                raise RuntimeError(sol.message)
            y = sol.y[:, -1]
            if sol.status != 1:
                break
            # A terminal event: switch the story (the earliest) and go on.
            hit = [k for k, te in enumerate(sol.t_events) if te.size]
            j = m.bl[hit[0]]
            m.switch(j, y)
            events += 1
            ta = sol.t[-1]
            if ta >= t1:
                break
        out[i + 1] = y
        q, qd, z = m.unpack(y)
        shear[i + 1] = m.shears(m.T @ q, z)
        if fn is not None:
            dev_f[i + 1] = fn(q, qd, y[3 * n + nb:])[0]
    return {"q": out[:, :n], "qd": out[:, n:2 * n], "shear": shear,
            "work": out[:, 2 * n + nb:3 * n + nb], "device": out[:, 3 * n + nb:],
            "device_force": dev_f, "events": events}


def dissipated_energy(work, shear, k_i):
    """Work less the elastic energy V^2 / (2 k_i) (Uang & Bertero 1990), per story."""
    k_i = np.asarray(k_i, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        e = np.where(k_i > 0, work - shear**2 / (2 * np.where(k_i > 0, k_i, 1.0)), 0.0)
    return e
