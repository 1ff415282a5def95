"""Amplitude envelopes of stochastic ground motions (peak 1): Jennings and Saragoni-Hart."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import finite_array
from ..exceptions import ParameterError
from .record import _real

__all__ = ["jennings", "saragoni_hart"]


def jennings(t: ArrayLike, t1: float, t2: float, c: float) -> NDArray[np.float64]:
    """Trapezoidal envelope of Jennings, Housner & Tsai (1968), *Simulated earthquake motions*,
    EERL report, Caltech: ``(t/t1)^2`` up to ``t1``, 1 up to ``t2``, ``exp(-c (t - t2))`` after.

    Examples
    --------
    >>> jennings([0.0, 1.0, 2.0, 5.0, 6.0], t1=2.0, t2=5.0, c=np.log(2))
    array([0.  , 0.25, 1.  , 1.  , 0.5 ])
    """
    a = _real("t1", t1, positive=True)
    b = _real("t2", t2)
    k = _real("c", c, positive=True)
    if b < a:
        raise ParameterError(f"argument `t2` = {t2!r} must be >= t1 = {t1!r}", argument="t2")
    tt = finite_array("t", t)
    return np.where(tt < a, (np.maximum(tt, 0.0) / a) ** 2,
                    np.where(tt <= b, 1.0, np.exp(-k * (tt - b))))


def saragoni_hart(t: ArrayLike, t_eta: float, eps: float = 0.2, eta: float = 0.05
                  ) -> NDArray[np.float64]:
    r"""Envelope of Saragoni & Hart (1974), Earthq. Eng. Struct. Dyn. 2, 249-264, in the form
    of Boore (2003), Pure Appl. Geophys. 160, 635-676:

    .. math:: w(t) = a\,(t/t_\eta)^b\, e^{-c\,t/t_\eta},\quad
        b = \frac{-\varepsilon\ln\eta}{1 + \varepsilon(\ln\varepsilon - 1)},\quad
        c = b/\varepsilon,\quad a = (e/\varepsilon)^b,

    peak 1 at :math:`t = \varepsilon t_\eta`, value :math:`\eta` at :math:`t_\eta`.

    Examples
    --------
    >>> w = saragoni_hart([2.0, 10.0], t_eta=10.0, eps=0.2, eta=0.05)
    >>> [round(float(x), 12) for x in w]
    [1.0, 0.05]
    """
    te = _real("t_eta", t_eta, positive=True)
    e = _real("eps", eps, positive=True)
    h = _real("eta", eta, positive=True)
    if not (e < 1.0 and h < 1.0):
        raise ParameterError("arguments `eps` and `eta` must lie in (0, 1)", argument="eps")
    b = -e * math.log(h) / (1.0 + e * (math.log(e) - 1.0))
    c = b / e
    log_a = b * (1.0 - math.log(e))  # a = (e / eps)^b, in logs (a overflows for tiny eta)
    x = np.maximum(finite_array("t", t), 0.0) / te
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        w = np.exp(log_a + b * np.log(x) - c * x)  # log 0 = -inf: exp gives 0, as x^b does
    if not np.all(np.isfinite(w)):
        raise ParameterError("arguments `eps`, `eta`: the envelope overflows (an exponent "
                             f"b = {b:.4g} too large for double precision)", argument="eta")
    return w
