"""Ground velocity and displacement by integration, with a polynomial baseline correction.

The acceleration samples are integrated exactly as a piecewise-linear function (the
interpolation the simulation engine applies between samples), from rest:

.. math::

    v_{k+1} = v_k + \\tfrac{\\Delta t}{2}(a_k + a_{k+1}),\\qquad
    d_{k+1} = d_k + \\Delta t\\, v_k + \\tfrac{\\Delta t^2}{6}(2a_k + a_{k+1}).

Baseline correction (the classic least-squares polynomial correction, reviewed by
Boore 2001, Bull. Seismol. Soc. Am. 91(5), 1199-1211, and Boore & Bommer 2005, Soil Dyn.
Earthq. Eng. 25, 93-115): a polynomial :math:`P(\\tau) = \\sum_{k=2}^{p} c_k (\\tau/T)^k`
(:math:`\\tau = t - t_0`, :math:`T` the record's span, no constant or linear term so that
the ground still starts at rest) is fitted by least squares to the raw displacement, subject
to :math:`P(T) = d(T)` and :math:`P'(T) = v(T)` (the ground returns to rest) when
``rest_at_end``; then :math:`a - P''`, :math:`v - P'`, :math:`d - P` are returned.
With the default order ``p = 3`` the two end conditions fix both coefficients: it removes
exactly a constant plus linear offset of the acceleration baseline and leaves a record that
already ends at rest untouched. Higher orders also remove slow drift inside the record, and
with it some genuine long-period displacement (a polynomial fit acts as a crude high-pass
filter). Not for records with a permanent (fling) displacement.
"""

from __future__ import annotations

import numbers
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..exceptions import ParameterError

__all__ = ["GroundMotion", "integrate", "baseline_correct"]

MAX_ORDER = 10


class GroundMotion(NamedTuple):
    """Ground acceleration (m/s^2), velocity (m/s), displacement (m) at times ``t`` (s).

    Unpacks as ``t, a, v, d = record.ground_motion()``. ``coefficients`` holds the
    correction polynomial's :math:`c_2 \\ldots c_p` (m), on the normalized time
    :math:`(t - t_0)/T`.
    """

    t: NDArray[np.float64]
    acceleration: NDArray[np.float64]
    velocity: NDArray[np.float64]
    displacement: NDArray[np.float64]
    coefficients: NDArray[np.float64]


def integrate(acc: NDArray[np.float64], dt: float
              ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Velocity and displacement of a piecewise-linear acceleration, from rest (exact).

    Examples
    --------
    >>> import numpy as np
    >>> v, d = integrate(np.ones(11), 0.1)     # a = 1: v = t, d = t^2/2
    >>> round(float(v[-1]), 12), round(float(d[-1]), 12)
    (1.0, 0.5)
    """
    a = np.asarray(acc, dtype=np.float64)
    v = np.empty_like(a)
    d = np.empty_like(a)
    v[0] = d[0] = 0.0
    np.cumsum(0.5 * dt * (a[1:] + a[:-1]), out=v[1:])
    inc = dt * v[:-1] + dt * dt / 6.0 * (2.0 * a[:-1] + a[1:])
    np.cumsum(inc, out=d[1:])
    return v, d


def _check_order(order: object, rest_at_end: bool) -> int:
    low = 3 if rest_at_end else 2
    if (
        isinstance(order, numbers.Integral) and not isinstance(order, bool)
        and low <= int(order) <= MAX_ORDER
    ):
        return int(order)
    raise ParameterError(
        f"argument `order` = {order!r}: must be an integer in [{low}, {MAX_ORDER}]"
        + (" (two coefficients go to the end conditions)" if rest_at_end else ""),
        argument="order", value=order,
    )


def baseline_correct(
    acc: NDArray[np.float64], dt: float, order: int = 3, rest_at_end: bool = True
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Baseline-corrected acceleration, velocity, displacement and the coefficients.

    See the module docstring for the method.

    Parameters
    ----------
    acc : ndarray, shape (N,)
        Acceleration samples (m/s^2) at step ``dt``.
    dt : float
        Sampling step (s).
    order : int, optional
        Highest power ``p`` of the correction polynomial (3 to 10; 2 to 10 without
        ``rest_at_end``).
    rest_at_end : bool, optional
        Constrain the corrected velocity and displacement to vanish at the last sample.

    Returns
    -------
    a, v, d, coefficients : ndarray

    Raises
    ------
    ParameterError
        If ``order`` is out of range or the record is too short for it.

    Examples
    --------
    >>> import numpy as np
    >>> a = np.full(1001, 0.01)                   # a pure baseline offset of 0.01 m/s^2
    >>> a_c, v, d, c = baseline_correct(a, 0.01)
    >>> bool(np.abs(a_c).max() < 1e-12 and np.abs(d).max() < 1e-12)
    True
    """
    p = _check_order(order, rest_at_end)
    a = np.asarray(acc, dtype=np.float64)
    n = a.size
    if n < p + 1:
        raise ParameterError(
            f"argument `order` = {p}: a record of {n} samples is too short for it",
            argument="order", value=p,
        )
    v, d = integrate(a, dt)
    T = (n - 1) * dt
    s = np.arange(n) / (n - 1)
    k = np.arange(2, p + 1, dtype=np.float64)
    basis = s[:, None] ** k                                  # P / c
    dbasis = k * s[:, None] ** (k - 1) / T                   # P' / c
    ddbasis = k * (k - 1) * s[:, None] ** (k - 2) / T**2     # P'' / c
    if rest_at_end:
        C = np.vstack([basis[-1], dbasis[-1]])
        e = np.array([d[-1], v[-1]])
        c_p = np.linalg.lstsq(C, e, rcond=None)[0]
        from scipy.linalg import null_space  # deferred: scipy.linalg costs ~0.2 s to import

        N = null_space(C)
        if N.shape[1]:
            z = np.linalg.lstsq(basis @ N, d - basis @ c_p, rcond=None)[0]
            c = c_p + N @ z
        else:
            c = c_p
    else:
        c = np.linalg.lstsq(basis, d, rcond=None)[0]
    return a - ddbasis @ c, v - dbasis @ c, d - basis @ c, c
