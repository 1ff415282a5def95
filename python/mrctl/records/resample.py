"""Resampling a record to another step: linear interpolation or band-limited (polyphase).

``"linear"`` evaluates the piecewise-linear interpolant of the samples, which is what the
simulation engine integrates between samples anyway: resampling to a finer step adds no
content and changes no response; the peak is kept exactly when the old step is an integer
multiple of the new one. Its spectrum below the old Nyquist frequency is the old one times
:math:`D(f) = [\\sin(\\pi f \\Delta t)/(r \\sin(\\pi f \\Delta t / r))]^2` (``r`` the
ratio of steps; about 0.87 at 10 Hz for 0.02 s) plus images above it.

``"bandlimited"`` treats the samples as a band-limited signal (``scipy.signal.resample_poly``,
Kaiser-windowed FIR, linear-trend padding at the ends): the content below the old Nyquist
frequency is kept up to the filter's ripple, nothing is added above it, and on a coarser step
it low-passes before decimating (no aliasing). It needs the ratio of steps to be a ratio of
integers up to 1000, and the peak may change slightly (the band-limited signal peaks between
samples).
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
from numpy.typing import NDArray

from .. import limits
from .._validate import real
from ..exceptions import SettingError

__all__ = ["METHODS", "resample", "resampled_length"]

METHODS = ("linear", "bandlimited")


def _check_dt(dt: object) -> float:
    return real("dt", dt, positive=True)


def resampled_length(n: int, dt: float, dt_new: float) -> int:
    """Number of samples at ``dt_new`` within the span ``(n - 1) dt`` of ``n`` samples.

    Raises
    ------
    SizeLimitError
        More than `mrctl.limits.max_samples`.
    """
    x = (n - 1) * dt / dt_new * (1.0 + 1e-12)
    m = math.floor(x) + 1 if math.isfinite(x) else math.inf
    return limits.check_samples(
        m, f"resampling {n} samples at dt = {dt:g} s to dt = {dt_new:g} s",
        "use a larger dt (resample only as finely as the integration step needs)")


def resample(acc: NDArray[np.float64], dt: float, dt_new: float,
             method: str = "linear") -> NDArray[np.float64]:
    """Samples of ``acc`` (step ``dt``) at step ``dt_new`` over the same span.

    Parameters
    ----------
    acc : ndarray, shape (N,)
        Samples at ``dt``, the first at the record's start time.
    dt, dt_new : float
        Old and new steps (s).
    method : {"linear", "bandlimited"}
        See the module docstring.

    Returns
    -------
    ndarray, shape (M,)
        ``M = floor((N - 1) dt / dt_new) + 1`` samples, the first at the start time.

    Raises
    ------
    ParameterError
        If ``dt_new`` is not a positive finite step.
    SizeLimitError
        If the result would hold more than `mrctl.limits.max_samples` samples.
    SettingError
        If ``method`` is unknown, or ``"bandlimited"`` meets a ratio of steps that is not
        a ratio of integers up to 1000.

    Examples
    --------
    >>> import numpy as np
    >>> resample(np.array([0.0, 1.0, 0.0]), 0.02, 0.01)
    array([0. , 0.5, 1. , 0.5, 0. ])
    """
    dt_new = _check_dt(dt_new)
    if not isinstance(method, str) or method not in METHODS:
        raise SettingError(f"argument `method` = {method!r}: must be one of {METHODS}",
                           argument="method", value=method)
    a = np.asarray(acc, dtype=np.float64)
    n_new = resampled_length(a.size, dt, dt_new)
    if method == "linear":
        t_old = np.arange(a.size) * dt
        t_new = np.minimum(np.arange(n_new) * dt_new, t_old[-1])
        return np.interp(t_new, t_old, a)
    if method == "bandlimited":
        ratio = dt / dt_new
        frac = Fraction(ratio).limit_denominator(1000)
        if frac.numerator == 0 or abs(frac.numerator / frac.denominator - ratio) > 1e-9 * ratio:
            raise SettingError(
                f"argument `method` = 'bandlimited': the ratio of steps {dt:g}/{dt_new:g} "
                "is not a ratio of integers up to 1000; use method='linear'",
                argument="method", value=method,
            )
        if frac.denominator == 1 and frac.numerator == 1:
            return a.copy()
        from scipy.signal import resample_poly  # slow to import: on first use

        y = resample_poly(a, frac.numerator, frac.denominator, padtype="line")
        return np.ascontiguousarray(y[:n_new])
    raise SettingError(f"argument `method` = {method!r}: must be one of {METHODS}",
                       argument="method", value=method)
