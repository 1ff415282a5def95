r"""Ground-motion intensity measures: PGA, PGV, PGD, Arias intensity, significant duration,
CAV.

The samples are read as a piecewise-linear acceleration (the interpolation of the engine,
of `mrctl.records.baseline.integrate` and of the spectra's Nigam-Jennings recurrence), and
every integral is exact for it:

* velocity and displacement from rest: `mrctl.records.baseline.integrate` (no baseline
  correction: the record as processed by its agency), PGV :math:`= \max|v|`,
  PGD :math:`= \max|d|`;
* Arias intensity (Arias 1970, "A measure of earthquake intensity", in *Seismic Design for
  Nuclear Power Plants*, MIT Press, 438-483):
  :math:`I_a = \frac{\pi}{2g}\int_0^{T} a^2\,dt`, on each step
  :math:`\frac{\Delta t}{3}(a_k^2 + a_k a_{k+1} + a_{k+1}^2)`;
* significant duration (Trifunac & Brady 1975, Bull. Seismol. Soc. Am. 65(3), 581-626):
  the time between the instants the Husid curve :math:`I_a(t)/I_a(T)` reaches the lower
  and the upper fraction (5-75 % and 5-95 %), the crossing located inside its step;
* cumulative absolute velocity (EPRI 1988, NP-5930): :math:`\int_0^T |a|\,dt`, on a step
  whose samples change sign the two triangles.

eqsig (trapezoid rule on the samples) gives the same values on a finely resampled record
(tests/test_records_spectrum.py).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..exceptions import ParameterError
from ._input import samples
from .baseline import integrate
from .units import G0

__all__ = ["pga", "pgv", "pgd", "arias_intensity", "husid", "significant_duration", "cav"]


def _finite(value: Any, what: str) -> Any:
    """``value`` if finite, else a `ParameterError`: the samples and the step are finite
    (`samples` checks them) but their integral overflowed."""
    if not np.all(np.isfinite(value)):
        raise ParameterError(f"the {what} of argument `record` overflows (non-finite): the "
                             "accelerations or the step dt are too large", argument="record")
    return value


def pga(record: Any, *, dt: float | None = None, t: ArrayLike | None = None) -> float:
    """Peak ground acceleration ``max |a|`` (m/s^2).

    Examples
    --------
    >>> from mrctl import records
    >>> round(records.pga(records.bundled("el-centro")) / records.G0, 3)
    0.281
    """
    a, _ = samples(record, dt, t)
    return float(np.max(np.abs(a)))


def pgv(record: Any, *, dt: float | None = None, t: ArrayLike | None = None) -> float:
    """Peak ground velocity (m/s), exact integral of the samples from rest.

    Examples
    --------
    >>> from mrctl import records
    >>> round(records.pgv(records.bundled("el-centro")), 3)
    0.309
    """
    a, step = samples(record, dt, t)
    return _finite(float(np.max(np.abs(integrate(a, step)[0]))), "PGV")


def pgd(record: Any, *, dt: float | None = None, t: ArrayLike | None = None) -> float:
    """Peak ground displacement (m), exact double integral of the samples from rest (no
    baseline correction).

    Examples
    --------
    >>> import numpy as np
    >>> round(pgd(np.ones(101), dt=0.01), 12)      # 1 m/s^2 for 1 s: t^2 / 2
    0.5
    """
    a, step = samples(record, dt, t)
    return _finite(float(np.max(np.abs(integrate(a, step)[1]))), "PGD")


def _arias_steps(a: NDArray[np.float64], dt: float) -> NDArray[np.float64]:
    return np.pi / (2.0 * G0) * dt / 3.0 * (a[:-1] ** 2 + a[:-1] * a[1:] + a[1:] ** 2)


def arias_intensity(record: Any, *, dt: float | None = None,
                    t: ArrayLike | None = None) -> float:
    """Arias intensity :math:`\\frac{\\pi}{2g}\\int a^2 dt` (m/s).

    Examples
    --------
    >>> import numpy as np
    >>> tt = np.arange(0, 10.0 + 1e-9, 1e-3)            # 10 cycles of 1 m/s^2 at 1 Hz
    >>> round(arias_intensity(np.sin(2 * np.pi * tt), t=tt) / (np.pi / (2 * G0) * 5.0), 4)
    1.0
    """
    a, step = samples(record, dt, t)
    return _finite(float(np.sum(_arias_steps(a, step))), "Arias intensity")


def husid(record: Any, *, dt: float | None = None, t: ArrayLike | None = None
          ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The Husid curve: time stamps (s, from 0) and the normalized cumulative Arias
    intensity :math:`I_a(t)/I_a(T)` at each sample (0 for a record of zeros).

    Examples
    --------
    >>> tt, h = husid([0.0, 1.0, 1.0], dt=0.5)
    >>> h.round(4)
    array([0.  , 0.25, 1.  ])
    """
    a, step = samples(record, dt, t)
    c = _finite(np.concatenate([[0.0], np.cumsum(_arias_steps(a, step))]), "Arias intensity")
    total = c[-1]
    return _finite(step * np.arange(a.size), "time axis"), \
        np.asarray(c / total if total > 0 else c, dtype=np.float64)


def _crossing(tt: NDArray[np.float64], h: NDArray[np.float64], level: float) -> float:
    i = int(np.searchsorted(h, level, side="left"))
    if i == 0:
        return float(tt[0])
    h0, h1 = h[i - 1], h[i]
    return float(tt[i - 1] + (tt[i] - tt[i - 1]) * (level - h0) / (h1 - h0))


def significant_duration(record: Any, lower: float = 0.05, upper: float = 0.95, *,
                         dt: float | None = None, t: ArrayLike | None = None) -> float:
    """Significant duration (s): the time for the Husid curve to go from ``lower`` to
    ``upper`` (fractions; 5-95 % by default, 5-75 % with ``upper=0.75``).

    Raises
    ------
    ParameterError
        Unless ``0 <= lower < upper <= 1``, or for a record of zeros.

    Examples
    --------
    >>> from mrctl import records
    >>> rec = records.bundled("el-centro")
    >>> round(records.significant_duration(rec), 2), round(records.significant_duration(
    ...     rec, 0.05, 0.75), 2)
    (24.19, 12.18)
    """
    ok = all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in (lower, upper))
    if not ok or not 0 <= lower < upper <= 1:
        raise ParameterError(f"arguments `lower` = {lower!r}, `upper` = {upper!r}: need "
                             "0 <= lower < upper <= 1 (fractions of the Arias intensity)",
                             argument="lower")
    tt, h = husid(record, dt=dt, t=t)
    if h[-1] == 0:
        raise ParameterError("argument `record` is all zeros: no significant duration",
                             argument="record")
    return _crossing(tt, h, upper) - _crossing(tt, h, lower)


def cav(record: Any, *, dt: float | None = None, t: ArrayLike | None = None) -> float:
    """Cumulative absolute velocity :math:`\\int |a| dt` (m/s), exact for linear steps.

    Examples
    --------
    >>> cav([1.0, -1.0], dt=1.0)     # two triangles of height 1 and base 1/2
    0.5
    """
    a, step = samples(record, dt, t)
    a0, a1 = a[:-1], a[1:]
    same = a0 * a1 >= 0
    whole = 0.5 * step * np.abs(a0 + a1)
    with np.errstate(invalid="ignore", divide="ignore"):
        split = 0.5 * step * (a0 * a0 + a1 * a1) / (np.abs(a0) + np.abs(a1))
    return _finite(float(np.sum(np.where(same, whole, split))), "CAV")
