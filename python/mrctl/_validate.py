"""The type checks every public entry shares: real numbers and real float arrays.

numpy casts quietly: ``np.asarray([1 + 2j], float)`` drops the imaginary part with only
a ``ComplexWarning``, ``np.asarray(["1.5"], float)`` parses strings, ``True`` is 1.0 and
``math.isfinite(10**400)`` raises ``OverflowError``. These helpers refuse each of those
with an ``mrctl.exceptions`` error naming the argument, so that a model never runs on
numbers the caller did not mean.
"""

from __future__ import annotations

import math
import numbers
from typing import Any, cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .exceptions import MrctlError, NonFiniteError, ParameterError, ShapeError

__all__ = ["real", "float_array", "finite_array", "seed", "is_bool", "is_complex", "is_integer"]


def is_bool(value: Any) -> bool:
    """True for ``bool`` and numpy booleans."""
    return isinstance(value, (bool, np.bool_))


def is_complex(value: Any) -> bool:
    """True for a complex scalar (Python or numpy) that is not a real number."""
    return isinstance(value, (complex, np.complexfloating)) and not isinstance(
        value, numbers.Real)


def show(value: Any, width: int = 40) -> str:
    """``repr(value)`` cut to ``width`` characters (a 400-digit integer stays readable)."""
    r = repr(value)
    return r if len(r) <= width else r[: width - 3] + "..."


def _describe(value: Any) -> str:
    if is_bool(value):
        return "a boolean"
    if is_complex(value):
        return "complex"
    return f"a {type(value).__name__}"


def real(name: str, value: Any, *, positive: bool = False, nonnegative: bool = False,
         finite: bool = True, error: type[MrctlError] = ParameterError) -> float:
    """``value`` as a float if it is a real number (not a bool, not complex, not a string).

    ``finite`` refuses NaN and infinity (and integers too large for a float);
    ``positive`` requires ``> 0``, ``nonnegative`` ``>= 0``. ``error`` is the class
    raised (`ParameterError` by default), with ``argument=name`` and ``value``.

    Examples
    --------
    >>> real("dt", 0.01, positive=True)
    0.01
    >>> real("dt", True)
    Traceback (most recent call last):
    ...
    mrctl.exceptions.ParameterError: argument `dt` = True: must be a real number, not a boolean
    """
    v = value
    if isinstance(v, np.ndarray) and v.ndim == 0 and v.dtype.kind in "iuf":
        v = v.item()
    if is_bool(v) or not isinstance(v, numbers.Real):
        raise error(f"argument `{name}` = {show(value)}: must be a real number, not "
                    f"{_describe(v)}", argument=name, value=value)
    try:
        x = float(v)
    except OverflowError:
        x = math.inf if cast(int, v) > 0 else -math.inf  # an int beyond the float range
    if finite and not math.isfinite(x):
        raise error(f"argument `{name}` = {show(value)}: must be finite", argument=name,
                    value=value)
    if positive and not x > 0:
        raise error(f"argument `{name}` = {show(value)}: must be > 0", argument=name, value=value)
    if nonnegative and not x >= 0:
        raise error(f"argument `{name}` = {show(value)}: must be >= 0", argument=name,
                    value=value)
    return x


def _holds_bool(a: Any) -> bool:
    """True if a (nested) list or tuple holds a boolean, which numpy would take as 0/1
    among numbers (``np.asarray([True, 0.5])`` is ``[1.0, 0.5]``)."""
    if isinstance(a, (list, tuple)):
        return any(_holds_bool(v) for v in a)
    return is_bool(a)


def float_array(name: str, a: ArrayLike, *, copy: bool = False) -> NDArray[np.float64]:
    """``a`` as a float64 array, refusing what numpy would cast silently.

    Refused with a `ShapeError` naming ``name``: complex values (even with a zero
    imaginary part: take ``.real`` first), booleans, strings, dates, objects that are
    not real numbers, ragged nesting. Integers and floats of any width are accepted.
    Finiteness is not checked (see `finite_array`).

    Examples
    --------
    >>> float_array("x", [1, 2.5])
    array([1. , 2.5])
    >>> float_array("x", np.array([1 + 0j]))
    Traceback (most recent call last):
    ...
    mrctl.exceptions.ShapeError: argument `x` is complex (dtype complex128): give real values ...
    """
    try:
        arr = np.asarray(a)
    except (TypeError, ValueError, OverflowError) as exc:
        raise ShapeError(f"argument `{name}` is not a numeric array: {exc}",
                         argument=name) from None
    kind = arr.dtype.kind
    if kind == "c":
        raise ShapeError(f"argument `{name}` is complex (dtype {arr.dtype}): give real "
                         "values (np.real(...) if the imaginary part is a rounding residue)",
                         argument=name)
    if kind == "b" or (kind in "iuf" and _holds_bool(a)):
        raise ShapeError(f"argument `{name}` holds booleans, not numbers", argument=name)
    if kind == "O":
        bad = next((v for v in arr.flat if is_bool(v) or not isinstance(v, numbers.Real)),
                   None)
        if bad is not None:
            raise ShapeError(f"argument `{name}` is not a numeric array: it holds "
                             f"{_describe(bad)}", argument=name)
    elif kind not in "iuf":
        raise ShapeError(f"argument `{name}` is not a numeric array (dtype {arr.dtype})",
                         argument=name)
    try:
        out = arr.astype(np.float64, copy=copy)
    except (TypeError, ValueError, OverflowError) as exc:
        raise ShapeError(f"argument `{name}` is not a numeric array: {exc}",
                         argument=name) from None
    return out


def finite_array(name: str, a: ArrayLike) -> NDArray[np.float64]:
    """`float_array` that also refuses NaN and infinity (`NonFiniteError` with ``index``,
    the flat index of the first one)."""
    arr = float_array(name, a)
    bad = np.flatnonzero(~np.isfinite(arr))
    if bad.size:
        i = int(bad[0])
        raise NonFiniteError(f"argument `{name}` holds {bad.size} non-finite value(s), the "
                             f"first {arr.flat[i]} at (flat) index {i}", argument=name, index=i)
    return arr


def seed(name: str, value: Any) -> int:
    """``value`` as a seed of ``numpy.random.default_rng``: an integer >= 0, not a bool.

    Raises
    ------
    ParameterError
        Anything else (a float, a string, a negative integer), naming ``name``.
    """
    if isinstance(value, numbers.Integral) and not is_bool(value) and int(value) >= 0:
        return int(value)
    raise ParameterError(f"argument `{name}` = {value!r}: must be an integer >= 0",
                         argument=name, value=value)


def is_integer(value: Any) -> bool:
    """True for an integer (Python or numpy) that is not a bool."""
    return isinstance(value, numbers.Integral) and not is_bool(value)
