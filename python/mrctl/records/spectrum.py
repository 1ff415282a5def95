r"""`response_spectrum`: elastic SDOF spectra by the exact piecewise-linear recurrence.

For each period :math:`T` (:math:`\omega = 2\pi/T`) and damping ratio :math:`\zeta` the
oscillator relative to the ground,

.. math::

    \ddot u + 2\zeta\omega\dot u + \omega^2 u = -a_g(t),

is solved exactly for an acceleration linear between samples (Nigam & Jennings 1969,
"Calculation of response spectra from strong-motion earthquake records", Bull. Seismol.
Soc. Am. 59(2), 909-922, eqs. 12-15):

.. math::

    \begin{bmatrix} u_{k+1} \\ \dot u_{k+1} \end{bmatrix} = A
    \begin{bmatrix} u_k \\ \dot u_k \end{bmatrix} + B
    \begin{bmatrix} a_k \\ a_{k+1} \end{bmatrix},

with :math:`A, B` closed-form in :math:`\omega, \zeta, \Delta t` (`nigam_jennings`). The
recurrence runs once over the samples, vectorized over the periods. Peaks are taken at the
samples. The spectra: :math:`S_d = \max|u|`, pseudo-velocity :math:`S_{pv} = \omega S_d`,
pseudo-acceleration :math:`S_{pa} = \omega^2 S_d` (Chopra, *Dynamics of Structures*, 6.6),
the relative velocity :math:`\max|\dot u|` and the absolute acceleration
:math:`\max|\ddot u + a_g| = \max|2\zeta\omega\dot u + \omega^2 u|`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..exceptions import ParameterError
from ._input import damping_arg, periods_arg, samples

__all__ = ["Spectrum", "response_spectrum", "nigam_jennings", "sdof_response"]


#: Least ``omega dt`` the recurrence resolves: below it its coefficients cancel in
#: float64 (SD off by 2.5 % at 6e-8, garbage below 1e-8: a period of 6e4 s at dt 0.01 s).
MIN_OMEGA_DT = 1e-6


def check_resolved(periods: NDArray[np.float64], dt: float) -> None:
    """`ParameterError` for a period too long for `nigam_jennings` at step ``dt``
    (``2 pi dt / T < MIN_OMEGA_DT``)."""
    bad = np.flatnonzero(2.0 * np.pi * dt / periods < MIN_OMEGA_DT)
    if bad.size:
        i = int(bad[0])
        raise ParameterError(
            f"argument `periods`[{i}] = {periods[i]:g} s is too long for the recurrence at "
            f"dt = {dt:g} s (at most {2.0 * np.pi * dt / MIN_OMEGA_DT:.3g} s; the spectra's "
            "periods are the structure's, seconds)", argument="periods", index=i)


def nigam_jennings(periods: NDArray[np.float64], damping: float, dt: float
                   ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    r"""The matrices :math:`A` and :math:`B` of the recurrence, shape (P, 2, 2).

    Nigam & Jennings (1969), eqs. 12-15, for :math:`\ddot u + 2\zeta\omega\dot u +
    \omega^2 u = -a_g`, :math:`0 \le \zeta < 1`. Exact for a piecewise-linear
    :math:`a_g`; the terms in :math:`1/(\omega^3\Delta t)` cancel to about
    :math:`\epsilon/(\omega\Delta t)^2` relative, ~1e-9 for :math:`T/\Delta t = 10^4`.

    Examples
    --------
    >>> A, B = nigam_jennings(np.array([1.0]), 0.05, 0.01)
    >>> A.shape, B.shape
    ((1, 2, 2), (1, 2, 2))
    """
    w = 2.0 * np.pi / np.asarray(periods, float)
    z = float(damping)
    s1 = np.sqrt(1.0 - z * z)
    wd = w * s1
    e = np.exp(-z * w * dt)
    sn, cs = np.sin(wd * dt), np.cos(wd * dt)
    A = np.empty((w.size, 2, 2))
    A[:, 0, 0] = e * (z / s1 * sn + cs)
    A[:, 0, 1] = e * sn / wd
    A[:, 1, 0] = -w / s1 * e * sn
    A[:, 1, 1] = e * (cs - z / s1 * sn)
    w2, w3 = w * w, w ** 3
    c1 = (2.0 * z * z - 1.0) / (w2 * dt)
    c2 = 2.0 * z / (w3 * dt)
    d_sin = e * sn / wd                       # e sin(wd dt) / wd
    d_cos = e * cs
    v_sin = e * (cs - z / s1 * sn)            # d/dt of e sin / wd
    v_cos = e * (wd * sn + z * w * cs)        # -(d/dt of e cos)
    B = np.empty((w.size, 2, 2))
    B[:, 0, 0] = (c1 + z / w) * d_sin + (c2 + 1.0 / w2) * d_cos - c2
    B[:, 0, 1] = -c1 * d_sin - c2 * d_cos - 1.0 / w2 + c2
    B[:, 1, 0] = (c1 + z / w) * v_sin - (c2 + 1.0 / w2) * v_cos + 1.0 / (w2 * dt)
    B[:, 1, 1] = -c1 * v_sin + c2 * v_cos - 1.0 / (w2 * dt)
    return A, B


def sdof_response(acc: NDArray[np.float64], dt: float, periods: NDArray[np.float64],
                  damping: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Relative displacement and velocity histories, shape (P, N), from rest (the
    recurrence of `nigam_jennings`).

    Examples
    --------
    >>> u, v = sdof_response(np.ones(3), 0.01, np.array([1.0]), 0.0)
    >>> u.shape, float(u[0, 0])
    ((1, 3), 0.0)
    """
    A, B = nigam_jennings(periods, damping, dt)
    a = np.asarray(acc, float)
    n, p = a.size, periods.size
    u = np.zeros((p, n))
    v = np.zeros((p, n))
    a11, a12, a21, a22 = A[:, 0, 0], A[:, 0, 1], A[:, 1, 0], A[:, 1, 1]
    b11, b12, b21, b22 = B[:, 0, 0], B[:, 0, 1], B[:, 1, 0], B[:, 1, 1]
    uk = np.zeros(p)
    vk = np.zeros(p)
    for k in range(n - 1):
        ak, ak1 = a[k], a[k + 1]
        uk, vk = (a11 * uk + a12 * vk + b11 * ak + b12 * ak1,
                  a21 * uk + a22 * vk + b21 * ak + b22 * ak1)
        u[:, k + 1] = uk
        v[:, k + 1] = vk
    return u, v


def _peaks(acc: NDArray[np.float64], dt: float, periods: NDArray[np.float64], damping: float
           ) -> tuple[NDArray[np.float64], ...]:
    """Peak |u|, |u'| and |u'' + a_g| over the samples, one pass, memory O(P)."""
    A, B = nigam_jennings(periods, damping, dt)
    a11, a12, a21, a22 = A[:, 0, 0], A[:, 0, 1], A[:, 1, 0], A[:, 1, 1]
    b11, b12, b21, b22 = B[:, 0, 0], B[:, 0, 1], B[:, 1, 0], B[:, 1, 1]
    w = 2.0 * np.pi / periods
    cw, w2 = 2.0 * damping * w, w * w
    p = periods.size
    uk, vk = np.zeros(p), np.zeros(p)
    sd, sv, sa = np.zeros(p), np.zeros(p), np.zeros(p)
    for k in range(acc.size - 1):
        ak, ak1 = acc[k], acc[k + 1]
        uk, vk = (a11 * uk + a12 * vk + b11 * ak + b12 * ak1,
                  a21 * uk + a22 * vk + b21 * ak + b22 * ak1)
        np.maximum(sd, np.abs(uk), out=sd)
        np.maximum(sv, np.abs(vk), out=sv)
        np.maximum(sa, np.abs(cw * vk + w2 * uk), out=sa)
    return sd, sv, sa


@dataclass(frozen=True)
class Spectrum:
    """Elastic response spectra of one record at one damping ratio (SI).

    Attributes
    ----------
    periods : ndarray
        Periods (s).
    damping : float
        Damping ratio.
    psa : ndarray
        Pseudo-acceleration :math:`\\omega^2 S_d` (m/s^2).
    psv : ndarray
        Pseudo-velocity :math:`\\omega S_d` (m/s).
    sd : ndarray
        Peak relative displacement (m).
    sv : ndarray
        Peak relative velocity (m/s).
    sa : ndarray
        Peak absolute acceleration (m/s^2).
    """

    periods: NDArray[np.float64]
    damping: float
    psa: NDArray[np.float64]
    psv: NDArray[np.float64]
    sd: NDArray[np.float64]
    sv: NDArray[np.float64]
    sa: NDArray[np.float64]

    @property
    def psa_g(self) -> NDArray[np.float64]:
        """Pseudo-acceleration in g (g_0 = 9.80665 m/s^2)."""
        from .units import G0

        return self.psa / G0

    def plot(self, ax: Any = None, **kwargs: Any) -> Any:
        """Plot the pseudo-acceleration (g) against the period; returns the Axes.

        Examples
        --------
        >>> import matplotlib; matplotlib.use("Agg")
        >>> from mrctl import records
        >>> s = records.response_spectrum(records.bundled("el-centro"), [0.1, 0.5, 1.0])
        >>> s.plot().get_xlabel()
        'period (s)'
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots()
        ax.plot(self.periods, self.psa_g, **kwargs)
        ax.set_xlabel("period (s)")
        ax.set_ylabel(f"pseudo-acceleration (g), {100 * self.damping:g} % damping")
        return ax


def response_spectrum(record: Any, periods: ArrayLike, damping: float = 0.05, *,
                      dt: float | None = None, t: ArrayLike | None = None) -> Spectrum:
    """Elastic response spectra of a record (Nigam & Jennings 1969 recurrence).

    Parameters
    ----------
    record : Record or array_like
        A `mrctl.records.Record`, or ground accelerations in m/s^2 with ``dt`` or ``t``.
    periods : float or array_like
        Periods (s), each > 0.
    damping : float
        Damping ratio in [0, 1); 0.05 by default.
    dt : float, optional
        Step (s) of an array ``record``.
    t : array_like, optional
        Or its uniform time stamps (s).

    Returns
    -------
    Spectrum
        ``psa`` (m/s^2), ``psv`` (m/s), ``sd`` (m), ``sv`` (m/s), ``sa`` (m/s^2).

    Raises
    ------
    ShapeError
        An empty or one-sample record.
    TimeVectorError
        Non-uniform or non-increasing ``t``.
    ParameterError
        A period that is not finite and > 0, or too long for the recurrence at the step
        (``2 pi dt / T < 1e-6``); damping outside [0, 1).

    Examples
    --------
    >>> from mrctl import records
    >>> s = records.response_spectrum(records.bundled("el-centro"), [0.2, 1.0, 2.0])
    >>> s.psa_g.round(3)
    array([0.625, 0.47 , 0.198])
    """
    acc, step = samples(record, dt, t)
    p = periods_arg(periods)
    z = damping_arg(damping)
    check_resolved(p, step)
    sd, sv, sa = _peaks(acc, step, p, z)
    w = 2.0 * np.pi / p
    with np.errstate(over="ignore", invalid="ignore"):
        psa, psv = w * w * sd, w * sd
    if not all(np.all(np.isfinite(a)) for a in (sd, sv, sa, psa, psv)):
        raise ParameterError("the response spectrum of argument `record` overflows "
                             "(non-finite): the accelerations or the step dt are too large",
                             argument="record")
    return Spectrum(periods=p, damping=z, psa=psa, psv=psv, sd=sd, sv=sv, sa=sa)
