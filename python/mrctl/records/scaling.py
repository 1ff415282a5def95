r"""Amplitude scaling of records: to a target :math:`S_a(T_1)`, or to a target spectrum over
a period range, and the ASCE 7 design spectrum.

* `scale_to_sa`: the factor :math:`f = S_a^{target}(T_1) / S_a(T_1)` (pseudo-acceleration
  at damping :math:`\zeta`).
* `scale_to_spectrum`: one factor per record by least squares over the periods of a range,
  in logarithms (``method="log"``, default: :math:`\ln f = \overline{\ln S^t - \ln S}`,
  the geometric mean ratio, which weighs a record's shortfall and excess alike) or
  linearly (``"linear"``: :math:`f = \sum S S^t / \sum S^2`); then, for a set
  (``suite=True``), a common factor :math:`\ge 1` so that the mean spectrum of the scaled
  set is nowhere below ``fraction`` of the target in the range: ASCE 7-16 16.2.3.2
  (range 0.2 :math:`T` to 2.0 :math:`T`, ``fraction`` 0.9; ASCE 7-10 16.1.3.1 used
  0.2 :math:`T` to 1.5 :math:`T` and 1.0).
* `asce7_spectrum`: the design spectrum of ASCE 7-16 11.4.6 from :math:`S_{DS}, S_{D1},
  T_L`.
"""

from __future__ import annotations

import numbers
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._typing import FloatArray
from .._validate import show
from ..exceptions import ParameterError, ShapeError
from ._input import damping_arg, periods_arg
from .record import Record
from .spectrum import response_spectrum

__all__ = ["ScaledSet", "scale_to_sa", "scale_to_spectrum", "asce7_spectrum",
           "spectrum_periods"]


def _records(records: Any) -> list[Record]:
    items = [records] if isinstance(records, Record) else list(records)
    if not items:
        raise ShapeError("argument `records` is empty", argument="records")
    for i, r in enumerate(items):
        if not isinstance(r, Record):
            raise ParameterError(f"argument `records`[{i}] is not a mrctl.records.Record",
                                 argument="records", index=i)
    return items


def _positive(name: str, value: Any) -> float:
    x = float("nan")
    if isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_)):
        try:
            x = float(value)
        except OverflowError:  # an integer beyond the float range
            pass
    if not (np.isfinite(x) and x > 0):
        raise ParameterError(f"argument `{name}` = {value!r}: must be a finite number > 0",
                             argument=name, value=value)
    return x


@dataclass(frozen=True)
class ScaledSet:
    """Scaled records and their factors.

    Attributes
    ----------
    records : list of Record
        The scaled records, in input order.
    factors : ndarray
        The amplitude factor of each.
    periods : ndarray
        Periods (s) the factors were computed on.
    target : ndarray
        The target pseudo-acceleration at ``periods`` (m/s^2).
    mean_psa : ndarray
        Mean pseudo-acceleration of the scaled set at ``periods`` (m/s^2).
    suite_factor : float
        Common factor applied after the individual fits (1 when none).
    """

    records: list[Record]
    factors: NDArray[np.float64]
    periods: NDArray[np.float64]
    target: NDArray[np.float64]
    mean_psa: NDArray[np.float64]
    suite_factor: float = 1.0


def scale_to_sa(records: Record | Sequence[Record], period: float, target: float,
                damping: float = 0.05) -> ScaledSet:
    """Scale each record so that its pseudo-acceleration at ``period`` equals ``target``.

    Parameters
    ----------
    records : Record or sequence of Record
    period : float
        :math:`T_1` (s).
    target : float
        Target :math:`S_a(T_1)` (m/s^2).
    damping : float
        Damping ratio of the spectrum, in [0, 1).

    Returns
    -------
    ScaledSet

    Examples
    --------
    >>> from mrctl import records
    >>> s = records.scale_to_sa(records.bundled("el-centro"), 1.0, 0.5 * records.G0)
    >>> out = records.response_spectrum(s.records[0], 1.0).psa_g
    >>> round(float(out[0]), 12)
    0.5
    """
    recs = _records(records)
    p = periods_arg(period, "period")
    if p.size != 1:
        raise ShapeError("argument `period` must be one period (s)", argument="period")
    tgt = _positive("target", target)
    z = damping_arg(damping)
    sa = np.array([response_spectrum(r, p, z).psa[0] for r in recs])
    if np.any(sa <= 0):
        raise ParameterError("a record has Sa(T1) = 0 (all zeros?): it cannot be scaled",
                             argument="records", index=int(np.argmax(sa <= 0)))
    f = tgt / sa
    scaled = [r.scaled(float(k)) for r, k in zip(recs, f)]
    return ScaledSet(scaled, f, p, np.array([tgt]), np.array([np.mean(sa * f)]))


def spectrum_periods(t_lower: float, t_upper: float, n: int = 30) -> NDArray[np.float64]:
    """``n`` periods spaced evenly in log from ``t_lower`` to ``t_upper`` (s).

    Examples
    --------
    >>> spectrum_periods(0.2, 2.0, 3).round(4)
    array([0.2   , 0.6325, 2.    ])
    """
    a, b = _positive("t_lower", t_lower), _positive("t_upper", t_upper)
    if not a < b:
        raise ParameterError(f"arguments `t_lower` = {a}, `t_upper` = {b}: need t_lower < "
                             "t_upper", argument="t_lower")
    return np.geomspace(a, b, int(n))


def _target(target: Any, periods: NDArray[np.float64]) -> NDArray[np.float64]:
    if callable(target):
        values = np.asarray(target(periods), float)
    else:
        try:
            tp, ts = target
        except (TypeError, ValueError):
            raise ParameterError("argument `target` must be a callable T -> Sa (m/s^2) or a "
                                 "(periods, Sa) pair", argument="target") from None
        tp = periods_arg(tp, "target")
        ts = np.asarray(ts, float)
        if ts.shape != tp.shape or np.any(np.diff(tp) <= 0):
            raise ShapeError("argument `target`: periods must increase and match the Sa "
                             "values", argument="target")
        if periods[0] < tp[0] * (1 - 1e-12) or periods[-1] > tp[-1] * (1 + 1e-12):
            raise ParameterError(f"argument `target` covers {tp[0]:g}-{tp[-1]:g} s, the range "
                                 f"is {periods[0]:g}-{periods[-1]:g} s", argument="target")
        values = np.exp(np.interp(np.log(periods), np.log(tp), np.log(np.maximum(ts, 1e-300))))
    if values.shape != periods.shape or not np.all(np.isfinite(values) & (values > 0)):
        raise ParameterError("argument `target` must give a finite Sa > 0 at every period",
                             argument="target")
    return values


def scale_to_spectrum(records: Record | Sequence[Record],
                      target: Callable[[FloatArray], ArrayLike] | tuple[ArrayLike, ArrayLike],
                      period_range: tuple[float, float], *, damping: float = 0.05,
                      method: str = "log", n_periods: int = 30, suite: bool = True,
                      fraction: float = 0.9) -> ScaledSet:
    """Scale records to a target spectrum over a period range (least squares, ASCE 7).

    Parameters
    ----------
    records : Record or sequence of Record
    target : callable or (periods, Sa)
        Target pseudo-acceleration (m/s^2): a function of the period (s), e.g.
        `asce7_spectrum`, or tabulated (interpolated in log-log).
    period_range : (float, float)
        ``(T_lower, T_upper)`` (s): ASCE 7-16 uses 0.2 T to 2.0 T.
    damping : float
        Damping ratio of the spectra.
    method : {"log", "linear"}
        Least squares on the logarithms (default) or on the values.
    n_periods : int
        Periods in the range, log-spaced.
    suite : bool
        Then raise all factors by a common factor so that the scaled set's mean spectrum
        is >= ``fraction`` x target at every period of the range (ASCE 7-16 16.2.3.2).
    fraction : float
        0.9 (ASCE 7-16); 1.0 for ASCE 7-10 16.1.3.1.

    Returns
    -------
    ScaledSet

    Examples
    --------
    >>> from mrctl import records
    >>> recs = [records.bundled("el-centro"), records.bundled("loma-prieta")]
    >>> target = records.asce7_spectrum(sds=1.0 * records.G0, sd1=0.6 * records.G0)
    >>> s = records.scale_to_spectrum(recs, target, (0.2, 2.0))
    >>> bool(np.all(s.mean_psa >= 0.9 * s.target * (1 - 1e-12)))
    True
    """
    recs = _records(records)
    try:
        lo, hi = period_range
    except (TypeError, ValueError):
        raise ParameterError(f"argument `period_range` = {show(period_range)}: expected two "
                             "periods (lo, hi) in s", argument="period_range") from None
    p = spectrum_periods(lo, hi, n_periods)
    tgt = _target(target, p)
    z = damping_arg(damping)
    if method not in ("log", "linear"):
        raise ParameterError(f"argument `method` = {method!r}: expected 'log' or 'linear'",
                             argument="method")
    frac = _positive("fraction", fraction)
    S = np.array([response_spectrum(r, p, z).psa for r in recs])
    if np.any(S <= 0):
        raise ParameterError("a record has a zero spectrum: it cannot be scaled",
                             argument="records")
    if method == "log":
        f = np.exp(np.mean(np.log(tgt)[None, :] - np.log(S), axis=1))
    else:
        f = (S @ tgt) / np.sum(S * S, axis=1)
    mean = np.mean(S * f[:, None], axis=0)
    common = 1.0
    if suite:
        common = max(1.0, float(np.max(frac * tgt / mean)))
    f = f * common
    scaled = [r.scaled(float(k)) for r, k in zip(recs, f)]
    return ScaledSet(scaled, f, p, tgt, mean * common, common)


def asce7_spectrum(sds: float, sd1: float, tl: float = 8.0) -> Callable[[ArrayLike],
                                                                         NDArray[np.float64]]:
    """The ASCE 7-16 design spectrum (11.4.6) as a function of the period.

    ``Sa = SDS (0.4 + 0.6 T/T0)`` below ``T0 = 0.2 SD1/SDS``, ``SDS`` up to ``Ts =
    SD1/SDS``, ``SD1/T`` up to ``TL``, ``SD1 TL/T^2`` beyond (units of ``sds``, ``sd1``).

    Examples
    --------
    >>> sa = asce7_spectrum(1.0, 0.6)
    >>> sa([0.0, 0.12, 0.5, 1.0, 10.0]).round(4)
    array([0.4  , 1.   , 1.   , 0.6  , 0.048])
    """
    a, b, c = _positive("sds", sds), _positive("sd1", sd1), _positive("tl", tl)
    t0, ts = 0.2 * b / a, b / a

    def sa(periods: ArrayLike) -> NDArray[np.float64]:
        T = np.maximum(np.asarray(periods, float), 1e-12)
        return np.where(T < t0, a * (0.4 + 0.6 * T / t0),
                        np.where(T <= ts, a, np.where(T <= c, b / T, b * c / T ** 2)))

    return sa
