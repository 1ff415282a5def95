r"""The H2 cost of a run, as Table 7.2 reports it: the performance measure 7.4,

.. math:: J_{H_2} = \int_0^\tau (x^T S_1 x + u^T S_2 u)\,dt,

over the record (trapezoidal rule on the output times), with the state of 7.30,
:math:`x = [x_r^T\;\dot x_r^T]^T` (m, m/s), and the control force applied to the
structure :math:`u` (N, the :math:`F_{2\infty}` of 7.29, after the force scale
:math:`S_F`); the seed's :math:`S_1 = S_2 = I` by default. The seed defines 7.4 with
w = 0 but reports it under the earthquakes; this integrates what the run gives.
With these units the force term dominates and the values are of the seed's order
(Table 7.2: 2.7e8-7.3e8): 3-story building, RD-1005, S_F = 60, El Centro x 0.4:
2.06e8 passive-off, 3.32e10 passive-on.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .._validate import float_array
from ..closed_loop import SimulationResult
from ..exceptions import ParameterError, ShapeError
from ._arrays import finite_result, history, time_vector

__all__ = ["h2_cost"]


def _weight(name: str, S: ArrayLike | None, m: int) -> np.ndarray:
    if S is None:
        return np.eye(m)
    W = float_array(name, S)
    if W.ndim == 1:
        W = np.diag(W)
    if W.shape != (m, m):
        raise ShapeError(f"argument `{name}` has shape {W.shape}, expected ({m}, {m}) or ({m},)",
                         argument=name)
    if not np.all(np.isfinite(W)):
        raise ParameterError(f"argument `{name}` holds NaN or infinity", argument=name)
    return W


def h2_cost(x: SimulationResult | ArrayLike, u: ArrayLike | None = None,
            t: ArrayLike | None = None, *, S1: ArrayLike | None = None,
            S2: ArrayLike | None = None) -> float:
    r"""The H2 cost 7.4, :math:`\int (x^T S_1 x + u^T S_2 u)\,dt`, of a run.

    Parameters
    ----------
    x : SimulationResult or array_like, shape (N, n_x)
        A run (then ``x = [q, qd]``, ``u = result.force``, ``t = result.t``), or the
        state history.
    u : array_like, shape (N,) or (N, n_u), optional
        Control history (N); required with an array ``x``.
    t : array_like, shape (N,), optional
        Times (s); required with an array ``x``.
    S1, S2 : array_like, optional
        State and control weights, square or as diagonals (default identity, 7.30).

    Returns
    -------
    float
        The trapezoidal integral over ``t`` (units of the weighted squares times s).

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0.0, 2.0, 2001)
    >>> h2_cost(np.ones((t.size, 2)), np.zeros(t.size), t)   # int 2 dt over 2 s
    4.0
    """
    if isinstance(x, SimulationResult):
        if u is not None or t is not None:
            raise ParameterError("with a SimulationResult, `u` and `t` come from the run",
                                 argument="u" if u is not None else "t")
        t_: ArrayLike = x.t
        xs: ArrayLike = np.hstack([x.q, x.qd])
        us: ArrayLike = x.force
    else:
        if u is None or t is None:
            raise ParameterError("with an array `x`, `u` and `t` are required",
                                 argument="u" if u is None else "t")
        t_, xs, us = t, x, u
    t_ = time_vector("t", t_)
    xs = history("x", xs, t_.size)
    us = history("u", us, t_.size)
    W1 = _weight("S1", S1, xs.shape[1])
    W2 = _weight("S2", S2, us.shape[1])
    with np.errstate(over="ignore", invalid="ignore"):
        s = np.einsum("ij,jk,ik->i", xs, W1, xs) + np.einsum("ij,jk,ik->i", us, W2, us)
        J = float(np.sum(0.5 * (s[1:] + s[:-1]) * np.diff(t_)))
    return finite_result("x", J)
