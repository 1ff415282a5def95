"""The record argument of the intensity measures: a `Record`, or samples with ``dt``/``t``."""

from __future__ import annotations

import numbers
from typing import Any, cast

import numpy as np
from numpy.typing import NDArray

from .._validate import float_array, real
from ..exceptions import NonFiniteError, ParameterError, ShapeError
from .record import Record, uniform_step

__all__ = ["samples", "periods_arg", "damping_arg"]


def samples(record: Any, dt: float | None = None, t: Any = None
            ) -> tuple[NDArray[np.float64], float]:
    """``(acc in m/s^2, dt)`` of ``record``: a `Record`, or an array of m/s^2 with ``dt``
    or uniform ``t``.

    Raises
    ------
    ShapeError
        Empty, one sample, or not 1-D (``record``).
    TimeVectorError
        ``t`` not increasing or not uniform.
    NonFiniteError, ParameterError
        NaN/inf samples; ``dt`` not a finite number > 0.
    """
    if isinstance(record, Record):
        if dt is not None or t is not None:
            raise ParameterError("a Record carries its own step: give no `dt` or `t`",
                                 argument="dt")
        return np.asarray(record.acc, float), record.dt
    a = float_array("record", record)  # refuses complex, booleans, ints beyond float
    if a.ndim != 1 or a.size < 2:
        raise ShapeError(f"argument `record` must be 1-D with at least 2 samples, got shape "
                         f"{a.shape}", argument="record")
    bad = np.flatnonzero(~np.isfinite(a))
    if bad.size:
        raise NonFiniteError(f"argument `record` holds {bad.size} non-finite value(s), the "
                             f"first at index {int(bad[0])}", argument="record",
                             index=int(bad[0]))
    if (dt is None) == (t is None):
        raise ParameterError("with an array `record` give exactly one of `dt` and `t`",
                             argument="dt")
    if t is not None:
        tv = np.asarray(t, dtype=np.float64)
        if tv.shape != a.shape:
            raise ShapeError(f"argument `t` has shape {tv.shape}, `record` {a.shape}",
                             argument="t")
        return a, uniform_step(tv)[1]
    return a, real("dt", dt, positive=True)  # an int beyond the float range: not finite


def periods_arg(periods: Any, name: str = "periods") -> NDArray[np.float64]:
    """Periods (s) as a 1-D array, each finite and > 0."""
    try:
        p = np.atleast_1d(float_array(name, periods))
    except ShapeError:
        raise ParameterError(f"argument `{name}` must be a number or a sequence of numbers "
                             "(s)", argument=name) from None
    if p.ndim != 1 or p.size == 0:
        raise ShapeError(f"argument `{name}` must be a scalar or a non-empty 1-D sequence, "
                         f"got shape {p.shape}", argument=name)
    bad = np.flatnonzero(~(np.isfinite(p) & (p > 0)))
    if bad.size:
        i = int(bad[0])
        raise ParameterError(f"argument `{name}`[{i}] = {p[i]!r}: a period must be finite "
                             "and > 0 (s)", argument=name, index=i, value=float(p[i]))
    return p


def damping_arg(damping: Any) -> float:
    """A damping ratio in [0, 1)."""
    ok = isinstance(damping, numbers.Real) and not isinstance(damping, bool) \
        and 0 <= cast(float, damping) < 1  # no float(): an int beyond floats is >= 1 anyway
    if not ok:
        raise ParameterError(f"argument `damping` = {damping!r}: the damping ratio must be "
                             "in [0, 1) (0.05 is 5 %)", argument="damping", value=damping)
    return float(damping)
