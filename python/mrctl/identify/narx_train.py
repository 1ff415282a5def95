"""Training of the NARX damper network of the seed's 3.2.4 and of its inverse.

The forward network (Fig. 3.6) takes ``x, xdot, v`` through a delay line of taps
0-3 and its own force through taps 1-4 (10-4-1 neurons, tanh, tanh, linear; inputs
and output normalized as MATLAB's ``mapminmax``). As in the seed it is trained in two
steps: series-parallel (Fig. 3.6a: the measured force is fed back, a static
regression trained by Levenberg-Marquardt with the analytic Jacobian and a small
weight decay), then tested parallel (Fig. 3.6b: its own output
fed back, closed loop), optionally refining the weights on the parallel-mode error
("test the network ... until a desired performance is achieved"). Inference runs in
Rust (`mrctl.dampers.NARX`), so a trained network can sit in the closed loop.

The inverse model gives the command for a desired force: a network of the same kind
with channels ``(x, xdot, f)`` (taps 0-3) and output ``v``, without output feedback
(a fed-back measured command would let it copy the previous command), its output
clipped to the commands it was trained on. It also runs in Rust (the ``v`` channel of
`NARX` carries the desired force).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._typing import FloatArray
from ..dampers import NARX
from ..exceptions import ParameterError, TimeVectorError
from ..metrics import ErrorNorms, error_norms
from .data import DamperTest

__all__ = ["NarxFit", "InverseNarx", "Tracking", "train_narx", "train_inverse",
           "simulate_parallel", "evaluate_parallel", "track"]


def _common_dt(tests: Sequence[DamperTest]) -> float:
    dt = tests[0].dt
    for d in tests:
        if not d.is_uniform or abs(d.dt - dt) > 1e-6 * dt:
            raise TimeVectorError(f"test {d.name!r}: the NARX needs uniform sampling at one "
                                  f"period for every test ({dt:g} s); decimate first",
                                  argument="tests")
    return dt


def _minmax(a: NDArray[np.float64]) -> tuple[float, float]:
    lo, hi = float(np.min(a)), float(np.max(a))
    if hi - lo <= 1e-12 * max(1.0, abs(hi)):
        return 1.0, lo - 1.0  # a constant channel maps to 0
    return 2.0 / (hi - lo), lo


def _regressors(chans: Sequence[NDArray[np.float64]], y: NDArray[np.float64],
                in_delays: Sequence[int], fb_delays: Sequence[int]
                ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Rows ``[u_{k-d} (channels in order) for d in in_delays] + [y_{k-d} for d in fb]``."""
    m = max([*in_delays, *fb_delays, 0])
    n = y.size
    cols = []
    for d in in_delays:
        for c in chans:
            cols.append(c[m - d:n - d])
    for d in fb_delays:
        cols.append(y[m - d:n - d])
    return np.column_stack(cols), y[m:]


def _normalized(a: FloatArray, gm: tuple[float, float]) -> FloatArray:
    """``a`` mapped by the min-max map ``gm = (gain, offset)`` (`_minmax`) to [-1, 1]."""
    return gm[0] * (a - gm[1]) - 1.0


class _Mlp:
    """Weights of the 2-hidden-layer tanh network packed in one vector."""

    def __init__(self, n_in: int, h: tuple[int, int]) -> None:
        self.n_in, self.h = n_in, h
        h1, h2 = h
        self.shapes = [(h1, n_in), (h1,), (h2, h1), (h2,), (1, h2), (1,)]
        self.sizes = [int(np.prod(s)) for s in self.shapes]

    def unpack(self, w: NDArray[np.float64]) -> list[NDArray[np.float64]]:
        out, k = [], 0
        for s, n in zip(self.shapes, self.sizes):
            out.append(w[k:k + n].reshape(s))
            k += n
        return out

    def init(self, rng: np.random.Generator) -> NDArray[np.float64]:
        parts = []
        for s in self.shapes:
            fan = s[1] if len(s) == 2 else 1
            parts.append(rng.normal(scale=1.0 / np.sqrt(fan), size=s).ravel()
                         if len(s) == 2 else np.zeros(s))
        return np.concatenate(parts)

    def forward(self, w: FloatArray, X: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        W1, b1, W2, b2, W3, b3 = self.unpack(w)
        a1 = np.tanh(X @ W1.T + b1)
        a2 = np.tanh(a1 @ W2.T + b2)
        return (a2 @ W3.T)[:, 0] + b3[0], a1, a2

    def jac(self, w: NDArray[np.float64], X: NDArray[np.float64]) -> NDArray[np.float64]:
        W1, b1, W2, b2, W3, b3 = self.unpack(w)
        _, a1, a2 = self.forward(w, X)
        d2 = W3[0][None, :] * (1.0 - a2 ** 2)  # (N, h2)
        d1 = (d2 @ W2) * (1.0 - a1 ** 2)  # (N, h1)
        n = X.shape[0]
        return np.hstack([(d1[:, :, None] * X[:, None, :]).reshape(n, -1), d1,
                          (d2[:, :, None] * a1[:, None, :]).reshape(n, -1), d2, a2,
                          np.ones((n, 1))])


def _levenberg_marquardt(fun: Callable[[FloatArray], FloatArray],
                         jac: Callable[[FloatArray], FloatArray], w: FloatArray, max_iter: int,
                         ftol: float = 1e-10) -> tuple[FloatArray, float, int]:
    """Levenberg-Marquardt on the normal equations, as MATLAB's ``trainlm`` (Hagan &
    Menhaj 1994, IEEE Trans. Neural Netw. 5(6):989-993): ``(J^T J + mu diag) dw =
    -J^T r``, ``mu`` divided by 3 on success and multiplied by 4 on failure. Returns
    ``(w, cost, status)`` with status 1 when the relative cost change fell below
    ``ftol``, 0 when ``max_iter`` was reached, -1 when ``mu`` blew up."""
    r = fun(w)
    cost = 0.5 * float(r @ r)
    mu = 1e-3
    for _ in range(max_iter):
        J = jac(w)
        g = J.T @ r
        H = J.T @ J
        d = np.diag(H).copy() + 1e-12
        while True:
            try:
                step = np.linalg.solve(H + mu * np.diag(d), -g)
            except np.linalg.LinAlgError:
                step = None
            if step is not None:
                w_new = w + step
                r_new = fun(w_new)
                c_new = 0.5 * float(r_new @ r_new)
                if np.isfinite(c_new) and c_new < cost:
                    break
            mu *= 4.0
            if mu > 1e10:
                return w, cost, -1
        rel = (cost - c_new) / max(cost, 1e-300)
        w, r, cost, mu = w_new, r_new, c_new, max(mu / 3.0, 1e-12)
        if rel < ftol:
            return w, cost, 1
    return w, cost, 0


def _train_static(X: FloatArray, y: FloatArray, hidden: Sequence[int], seed: int, max_nfev: int,
                  ridge: float, max_rows: int,
                  restarts: int = 2) -> tuple[_Mlp, tuple[FloatArray, float, int]]:
    h1, h2 = hidden
    mlp = _Mlp(X.shape[1], (h1, h2))
    rng = np.random.default_rng(seed)
    if X.shape[0] > max_rows:  # a seeded subsample of the regression rows
        keep = np.sort(rng.choice(X.shape[0], size=max_rows, replace=False))
        X, y = X[keep], y[keep]
    lam = np.sqrt(ridge)

    def fun(w: FloatArray) -> FloatArray:
        return np.concatenate([mlp.forward(w, X)[0] - y, lam * w])

    def jac(w: FloatArray) -> FloatArray:
        return np.vstack([mlp.jac(w, X), lam * np.eye(w.size)])

    best: tuple[FloatArray, float, int] | None = None
    for _ in range(restarts):
        w, cost, status = _levenberg_marquardt(fun, jac, mlp.init(rng), max_nfev)
        if best is None or cost < best[1]:
            best = (w, cost, status)
    assert best is not None  # restarts >= 1
    return mlp, best


def _to_net(mlp: _Mlp, w: ArrayLike, in_delays: Sequence[int], fb_delays: Sequence[int],
            in_map: Sequence[tuple[float, float]], out_map: tuple[float, float],
            dt: float) -> NARX:
    W1, b1, W2, b2, W3, b3 = mlp.unpack(np.asarray(w, dtype=float))
    return NARX(W1, b1, W2, b2, W3, b3, input_delays=list(in_delays),
                feedback_delays=list(fb_delays), hidden_sizes=list(mlp.h),
                input_gain=[g for g, _ in in_map], input_offset=[o for _, o in in_map],
                output_gain=out_map[0], output_offset=out_map[1], sample_period=dt)


@dataclass
class NarxFit:
    """A trained forward NARX and its errors (E_t of 3.3, per training test)."""

    net: NARX
    series_parallel_E_t: float
    parallel: list[ErrorNorms]
    memory: int
    status: int
    refined: bool

    @property
    def parallel_E_t(self) -> float:
        return float(np.mean([e.E_t for e in self.parallel]))


def simulate_parallel(net: NARX, test: DamperTest, memory: int) -> NDArray[np.float64]:
    """Parallel-mode (closed-loop) force of ``net`` on ``test``: the first ``memory``
    samples are the measured ones (they fill the delay lines), then the network runs
    on its own fed-back output (Rust)."""
    m = memory
    p = net.params
    mi, mf = max(p["input_delays"]), max(p["feedback_delays"], default=0)
    up = np.column_stack([test.x[m - mi:m], test.xdot[m - mi:m], test.v[m - mi:m]])
    f = net.simulate(test.t[m:], test.x[m:], test.xdot[m:], test.v[m:],
                     u_past=up if mi else None, f_past=test.f[m - mf:m] if mf else None)
    return np.concatenate([test.f[:m], f])


def evaluate_parallel(net: NARX, tests: Sequence[DamperTest], memory: int) -> list[ErrorNorms]:
    """Parallel-mode error norms (3.3-3.7) of ``net`` on each test."""
    out = []
    for d in tests:
        f = simulate_parallel(net, d, memory)
        out.append(error_norms(d.t[memory:], d.f[memory:], f[memory:], d.x[memory:],
                               d.xdot[memory:]))
    return out


def train_narx(tests: Sequence[DamperTest], *, hidden: tuple[int, int] = (10, 4),
               input_delays: Sequence[int] = (0, 1, 2, 3),
               feedback_delays: Sequence[int] = (1, 2, 3, 4), seed: int = 0,
               max_nfev: int = 200, ridge: float = 1e-4, refine_nfev: int = 0,
               max_rows: int = 4000, feedback_noise: float = 0.0,
               refine_window: int = 200) -> NarxFit:
    """Train the forward NARX (3.2.4): series-parallel, then tested (and optionally
    refined) in parallel mode.

    Parameters
    ----------
    tests : sequence of DamperTest
        Training tests, uniformly sampled at one period (the network's).
    hidden : (int, int)
        Hidden layer sizes (the seed's 10, 4).
    input_delays, feedback_delays : sequence of int
        Taps of the ``(x, xdot, v)`` and force delay lines (the seed's 4-tap lines).
    seed : int
        Seed of the initial weights.
    max_nfev : int
        Levenberg-Marquardt iterations of the series-parallel training.
    ridge : float
        Weight decay (on normalized weights).
    refine_nfev : int
        Evaluations of the parallel-mode refinement (0: none); finite-difference
        Jacobian through Rust simulations.
    max_rows : int
        The series-parallel regression uses at most this many samples (a seeded
        random subset), which keeps the Jacobian small.
    feedback_noise : float
        Standard deviation (in normalized units, the force range is [-1, 1]) of noise
        added to a copy of the fed-back force rows; it makes the network rely less on
        the fed-back force, which helps the parallel mode.
    refine_window : int
        Samples of each test (from its start) in the parallel-mode refinement.

    Returns
    -------
    NarxFit
    """
    from scipy.optimize import least_squares

    tests = list(tests)
    if not tests:
        raise ParameterError("argument `tests` is empty", argument="tests")
    dt = _common_dt(tests)
    allc = {k: np.concatenate([getattr(d, k) for d in tests]) for k in ("x", "xdot", "v", "f")}
    in_map = [_minmax(allc[k]) for k in ("x", "xdot", "v")]
    out_map = _minmax(allc["f"])
    nrm = _normalized
    Xs, ys = [], []
    for d in tests:
        X, y = _regressors([nrm(d.x, in_map[0]), nrm(d.xdot, in_map[1]), nrm(d.v, in_map[2])],
                           nrm(d.f, out_map), input_delays, feedback_delays)
        Xs.append(X)
        ys.append(y)
    X, y = np.vstack(Xs), np.concatenate(ys)
    if feedback_noise > 0:  # noisy copies of the fed-back force (closed-loop robustness)
        rng = np.random.default_rng(seed + 1)
        Xn = X.copy()
        nf = len(feedback_delays)
        if nf:
            Xn[:, -nf:] += feedback_noise * rng.normal(size=(X.shape[0], nf))
        X, y = np.vstack([X, Xn]), np.concatenate([y, y])
    mlp, r = _train_static(X, y, hidden, seed, max_nfev, ridge, max_rows)
    if feedback_noise > 0:
        X, y = X[:X.shape[0] // 2], y[:y.size // 2]
    memory = max([*input_delays, *feedback_delays])
    sp = float(np.sqrt(np.mean((mlp.forward(r[0], X)[0] - y) ** 2)) / np.std(y))
    w, status, refined = r[0], int(r[2]), False
    if refine_nfev > 0:
        short = [d.window(None, d.t[min(d.n - 1, refine_window + memory)]) for d in tests]

        def resid(wv: FloatArray) -> FloatArray:
            net = _to_net(mlp, wv, input_delays, feedback_delays, in_map, out_map, dt)
            out = []
            for d in short:
                f = simulate_parallel(net, d, memory)[memory:]
                e = (f - d.f[memory:]) / (np.std(d.f) * np.sqrt(d.n * len(tests)))
                out.append(np.nan_to_num(e, nan=10.0, posinf=10.0, neginf=-10.0))
            return np.concatenate(out)
        rr = least_squares(resid, w, method="trf", max_nfev=refine_nfev, diff_step=1e-5)
        if rr.cost < 0.5 * float(resid(w) @ resid(w)):
            w, status, refined = rr.x, int(rr.status), True
    net = _to_net(mlp, w, input_delays, feedback_delays, in_map, out_map, dt)
    return NarxFit(net, sp, evaluate_parallel(net, tests, memory), memory, status, refined)


@dataclass
class InverseNarx:
    """Inverse model: the command for a desired force (Rust inference, clipped)."""

    net: NARX
    v_min: float
    v_max: float
    memory: int

    def command(self, t: NDArray[np.float64], x: NDArray[np.float64],
                xdot: NDArray[np.float64], f_desired: NDArray[np.float64]) -> NDArray[np.float64]:
        """Command history (V or A) for the desired force along ``(x, xdot)``."""
        v = self.net.simulate(t, x, xdot, f_desired)
        return np.clip(v, self.v_min, self.v_max)


def train_inverse(tests: Sequence[DamperTest], *, hidden: tuple[int, int] = (10, 4),
                  input_delays: Sequence[int] = (0, 1, 2, 3), seed: int = 0,
                  max_nfev: int = 200, ridge: float = 1e-4,
                  max_rows: int = 4000) -> InverseNarx:
    """Train the inverse network ``(x, xdot, f) -> v`` (see the module docstring)."""
    tests = list(tests)
    if not tests:
        raise ParameterError("argument `tests` is empty", argument="tests")
    dt = _common_dt(tests)
    allc = {k: np.concatenate([getattr(d, k) for d in tests]) for k in ("x", "xdot", "v", "f")}
    if np.ptp(allc["v"]) <= 0:
        raise ParameterError("the inverse model needs tests at more than one command",
                             argument="tests")
    in_map = [_minmax(allc[k]) for k in ("x", "xdot", "f")]
    out_map = _minmax(allc["v"])
    nrm = _normalized
    Xs, ys = [], []
    for d in tests:
        X, y = _regressors([nrm(d.x, in_map[0]), nrm(d.xdot, in_map[1]), nrm(d.f, in_map[2])],
                           nrm(d.v, out_map), input_delays, ())
        Xs.append(X)
        ys.append(y)
    mlp, r = _train_static(np.vstack(Xs), np.concatenate(ys), hidden, seed, max_nfev, ridge,
                           max_rows)
    net = _to_net(mlp, r[0], input_delays, (), in_map, out_map, dt)
    return InverseNarx(net, float(allc["v"].min()), float(allc["v"].max()),
                       max(input_delays))


@dataclass
class Tracking:
    """Force tracking of an inverse model driving a damper model."""

    v: NDArray[np.float64]
    f: NDArray[np.float64]
    norms: ErrorNorms


def track(inverse: InverseNarx, damper: Any, t: NDArray[np.float64], x: NDArray[np.float64],
          xdot: NDArray[np.float64], f_desired: NDArray[np.float64],
          state0: Any = None, **sim: Any) -> Tracking:
    """Drive ``damper`` with the inverse model's command for ``f_desired``; the norms
    (3.3-3.7) compare the achieved force with the desired one."""
    v = inverse.command(t, x, xdot, f_desired)
    f = damper.simulate(t, x, xdot, v, state0=state0, **sim)
    return Tracking(v, f, error_norms(t, f_desired, f, x, xdot))
