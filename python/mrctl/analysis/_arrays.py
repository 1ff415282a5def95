"""Validation of the arrays the analysis functions take (shared by the modules)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import float_array
from ..exceptions import NonFiniteError, ParameterError, ShapeError, TimeVectorError


def history(name: str, a: ArrayLike, n: int | None = None) -> NDArray[np.float64]:
    """``a`` as a finite float array of shape (N, m): a 1-D history becomes (N, 1).

    ``n``, when given, is the required number of samples N.
    """
    arr = float_array(name, a)
    if arr.ndim == 1:
        arr = arr[:, None]
    if arr.ndim != 2 or arr.shape[0] < 2:
        raise ShapeError(f"argument `{name}` must be a history of shape (N,) or (N, m) with "
                         f"N >= 2, got shape {np.shape(a)}", argument=name)
    if n is not None and arr.shape[0] != n:
        raise ShapeError(f"argument `{name}` has {arr.shape[0]} samples, expected {n}",
                         argument=name)
    if not np.all(np.isfinite(arr)):
        raise NonFiniteError(f"argument `{name}` holds NaN or infinity", argument=name)
    return arr


def time_vector(name: str, t: ArrayLike) -> NDArray[np.float64]:
    """``t`` as a finite, strictly increasing 1-D float array of at least two samples."""
    arr = float_array(name, t)
    if arr.ndim != 1 or arr.size < 2:
        raise ShapeError(f"argument `{name}` must be 1-D with at least 2 samples, got shape "
                         f"{arr.shape}", argument=name)
    if not np.all(np.isfinite(arr)):
        raise NonFiniteError(f"argument `{name}` holds NaN or infinity", argument=name)
    if np.any(np.diff(arr) <= 0):
        raise TimeVectorError(f"argument `{name}` must be strictly increasing", argument=name)
    return arr


def energy(t: NDArray[np.float64], y: NDArray[np.float64], name: str = "y") -> float:
    """int y^T y dt over ``t``, trapezoidal; ``y`` of shape (N, m)."""
    with np.errstate(over="ignore", invalid="ignore"):
        s = np.sum(y * y, axis=1)
        e = float(np.sum(0.5 * (s[1:] + s[:-1]) * np.diff(t)))
    return finite_result(name, e)


def finite_result(name: str, value: float) -> float:
    """``value`` if finite, else a `ParameterError`: the input ``name`` is so large that
    the result overflows double precision."""
    if not np.isfinite(value):
        raise ParameterError(f"argument `{name}`: the result overflows (values beyond double "
                             "precision); check the units", argument=name)
    return value
