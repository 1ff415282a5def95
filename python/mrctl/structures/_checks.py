"""Validation of the arrays that define a structure (shapes, finiteness, definiteness)."""

from __future__ import annotations

import numbers
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import float_array
from ..exceptions import NonFiniteError, ParameterError, ShapeError

__all__ = ["as_matrix", "as_vector", "symmetric", "positive_definite",
           "positive_semidefinite", "is_integer"]

#: Relative tolerance of the symmetry checks, ``max|A - A^T| <= SYM_RTOL max|A|``.
SYM_RTOL = 1e-12


def is_integer(value: Any) -> bool:
    """True for an integer that is not a bool."""
    return isinstance(value, numbers.Integral) and not isinstance(value, (bool, np.bool_))


def _as_float(name: str, a: ArrayLike) -> NDArray[np.float64]:
    return float_array(name, a, copy=True)


def _finite(name: str, arr: NDArray[np.float64]) -> None:
    if not np.all(np.isfinite(arr)):
        bad = tuple(int(i) for i in np.argwhere(~np.isfinite(arr))[0])
        raise NonFiniteError(f"argument `{name}` holds a non-finite value at index {bad}",
                             argument=name)


def as_matrix(name: str, a: ArrayLike, rows: int | None = None,
              cols: int | None = None) -> NDArray[np.float64]:
    """``a`` as a finite 2-D float array of shape ``(rows, cols)`` (square if both None)."""
    arr = _as_float(name, a)
    if arr.ndim != 2:
        raise ShapeError(f"argument `{name}` must be a 2-D array, got shape {arr.shape}",
                         argument=name)
    if rows is None and cols is None and arr.shape[0] != arr.shape[1]:
        raise ShapeError(f"argument `{name}` must be square, got shape {arr.shape}",
                         argument=name)
    want = (arr.shape[0] if rows is None else rows, arr.shape[1] if cols is None else cols)
    if arr.shape != want:
        raise ShapeError(f"argument `{name}` must have shape {want}, got {arr.shape}",
                         argument=name)
    if arr.size == 0:
        raise ShapeError(f"argument `{name}` is empty", argument=name)
    _finite(name, arr)
    return arr


def as_vector(name: str, a: ArrayLike, n: int | None = None) -> NDArray[np.float64]:
    """``a`` as a finite 1-D float array (of length ``n`` if given)."""
    arr = _as_float(name, a)
    if arr.ndim != 1 or (n is not None and arr.size != n) or arr.size == 0:
        want = f"length {n}" if n is not None else "a non-empty 1-D array"
        raise ShapeError(f"argument `{name}` must be {want}, got shape {arr.shape}",
                         argument=name)
    _finite(name, arr)
    return arr


def symmetric(name: str, a: NDArray[np.float64]) -> NDArray[np.float64]:
    """``(a + a^T) / 2`` after checking that ``a`` is symmetric to rounding."""
    scale = float(np.max(np.abs(a)))
    asym = float(np.max(np.abs(a - a.T)))
    if asym > SYM_RTOL * scale:
        raise ParameterError(
            f"argument `{name}` must be symmetric: max|{name} - {name}^T| = {asym:.3g} "
            f"against max|{name}| = {scale:.3g}", argument=name)
    return 0.5 * (a + a.T)


def positive_definite(name: str, a: NDArray[np.float64]) -> None:
    """Check by Cholesky that the symmetric ``a`` is positive-definite (numpy's: the
    check runs in every `Structure` and scipy.linalg is slow to import)."""
    try:
        np.linalg.cholesky(a)
    except np.linalg.LinAlgError:
        raise ParameterError(
            f"argument `{name}` must be positive-definite (its Cholesky factorization fails)",
            argument=name) from None


def positive_semidefinite(name: str, a: NDArray[np.float64]) -> None:
    """Check that the symmetric ``a`` has no eigenvalue below ``-1e-10 max|eig|``."""
    eig = np.linalg.eigvalsh(a)
    scale = float(np.max(np.abs(eig)))
    if eig[0] < -1e-10 * scale:
        raise ParameterError(
            f"argument `{name}` must be positive semidefinite: smallest eigenvalue "
            f"{eig[0]:.6g}", argument=name)
