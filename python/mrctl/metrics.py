"""Error norms between measured and predicted damper forces (seed 3.3-3.7).

The norms are those of Spencer et al. (1997), as the seed prints them: the time,
displacement and velocity error norms normalized by the force's standard deviation.
``E_x`` and ``E_xdot`` weight the squared error by ``|dx/dt|`` and ``|dxdot/dt|``
and so carry the units of those rates (the seed's Table 3.1 is in cm and s; in SI
the same data give different ``E_x``, ``E_xdot``; ``E_t`` is dimensionless).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ._validate import finite_array
from .dampers._base import as_history
from .exceptions import ParameterError, ShapeError, TimeVectorError

__all__ = ["ErrorNorms", "error_norms"]


@dataclass(frozen=True)
class ErrorNorms:
    """The three error norms of 3.3: ``E_t``, ``E_x``, ``E_xdot``."""

    E_t: float
    E_x: float
    E_xdot: float

    def as_dict(self) -> dict[str, float]:
        """The norms keyed ``E_t``, ``E_x``, ``E_xdot``."""
        return {"E_t": self.E_t, "E_x": self.E_x, "E_xdot": self.E_xdot}


def _mean_integral(t: np.ndarray, y: np.ndarray) -> float:
    """(1/T) * integral of y over t, trapezoidal."""
    T = t[-1] - t[0]
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(t)) / T)


def error_norms(
    t: ArrayLike,
    f_exp: ArrayLike,
    f_pre: ArrayLike,
    x: ArrayLike,
    xdot: ArrayLike,
) -> ErrorNorms:
    r"""Error norms of a predicted force against a measured one (3.3-3.7).

    .. math::

        E_t = \varepsilon_t/\sigma_F,\quad E_x = \varepsilon_x/\sigma_F,\quad
        E_{\dot x} = \varepsilon_{\dot x}/\sigma_F

    with :math:`\varepsilon_t^2 = \frac1T\int (F_{exp}-F_{pre})^2 dt`,
    :math:`\varepsilon_x^2 = \frac1T\int (F_{exp}-F_{pre})^2 |dx/dt| dt`,
    :math:`\varepsilon_{\dot x}^2 = \frac1T\int (F_{exp}-F_{pre})^2 |d\dot x/dt| dt`,
    :math:`\sigma_F^2 = \frac1T\int (F_{exp}-\mu_F)^2 dt` (trapezoidal rule; the rates
    ``|dx/dt|`` and ``|dxdot/dt|`` are the given ``|xdot|`` and ``|gradient(xdot, t)|``).

    Parameters
    ----------
    t : array_like, shape (N,)
        Strictly increasing times (s).
    f_exp, f_pre : array_like, shape (N,)
        Measured and predicted force (N).
    x, xdot : array_like, shape (N,)
        Displacement (m) and velocity (m/s); ``x`` is checked for shape only.

    Returns
    -------
    ErrorNorms

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0, 1, 101); f = np.sin(2 * np.pi * t)
    >>> round(error_norms(t, f, 0.9 * f, np.cos(t), -np.sin(t)).E_t, 6)
    0.1
    """
    tt = as_history("t", t)
    n = tt.size
    arrays = {k: as_history(k, a) for k, a in
              {"f_exp": f_exp, "f_pre": f_pre, "x": x, "xdot": xdot}.items()}
    for k, a in arrays.items():
        if a.size != n:
            raise ShapeError(f"argument `{k}` has length {a.size}, expected {n}", argument=k)
        finite_array(k, a)
    if n < 3:
        raise ShapeError(f"argument `t` needs at least 3 samples, got {n}", argument="t")
    if not np.all(np.isfinite(tt)) or np.any(np.diff(tt) <= 0):
        raise TimeVectorError("argument `t` must be finite and strictly increasing", argument="t")
    fe, fp, xd = arrays["f_exp"], arrays["f_pre"], arrays["xdot"]
    with np.errstate(all="ignore"):  # overflow is refused below
        e2 = (fe - fp) ** 2
        sigma_f = np.sqrt(_mean_integral(tt, (fe - _mean_integral(tt, fe)) ** 2))
        if not sigma_f > 0:
            raise ShapeError("argument `f_exp` is constant: the norms are undefined",
                             argument="f_exp")
        acc = np.gradient(xd, tt)
        norms = ErrorNorms(
            E_t=float(np.sqrt(_mean_integral(tt, e2)) / sigma_f),
            E_x=float(np.sqrt(_mean_integral(tt, e2 * np.abs(xd))) / sigma_f),
            E_xdot=float(np.sqrt(_mean_integral(tt, e2 * np.abs(acc))) / sigma_f),
        )
    if not all(np.isfinite(v) for v in norms.as_dict().values()):
        raise ParameterError("arguments `f_exp`, `f_pre`, `xdot`: the norms overflow (values or "
                             "rates beyond double precision); check the units",
                             argument="f_exp")
    return norms
