"""`Record`: a uniformly sampled ground acceleration, stored in m/s^2, with its provenance."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import float_array, real, show
from ..exceptions import NonFiniteError, ParameterError, ShapeError, TimeVectorError, UnitsError
from .baseline import GroundMotion, baseline_correct
from .resample import resample
from .units import G0, canonical_units, to_si

__all__ = ["Record", "UNIFORM_TOLERANCE"]

#: Largest deviation of a time stamp from the uniform grid, as a fraction of dt.
UNIFORM_TOLERANCE = 1e-3


def _real(name: str, value: Any, positive: bool = False) -> float:
    return real(name, value, positive=positive)


def _finite(name: str, a: NDArray[np.float64]) -> None:
    bad = np.flatnonzero(~np.isfinite(a))
    if bad.size:
        i = int(bad[0])
        raise NonFiniteError(
            f"argument `{name}` holds {bad.size} non-finite value(s), the first {a[i]} at "
            f"index {i}",
            argument=name, index=i,
        )


def _vector(name: str, a: ArrayLike) -> NDArray[np.float64]:
    arr = float_array(name, a, copy=True)
    if arr.ndim != 1 or arr.size < 2:
        raise ShapeError(f"argument `{name}` must be 1-D with at least 2 samples, got shape "
                         f"{arr.shape}", argument=name)
    _finite(name, arr)
    return arr


def _times(name: str, a: NDArray[np.float64], factor: float) -> NDArray[np.float64]:
    """``a * factor`` if finite; else a `ParameterError`: ``name`` made it overflow."""
    with np.errstate(over="ignore"):
        acc_si = a * factor
    if not np.all(np.isfinite(acc_si)):
        raise ParameterError(f"argument `{name}`: the acceleration overflows double precision "
                             "(in m/s2)", argument=name)
    return acc_si


def uniform_step(t: NDArray[np.float64]) -> tuple[float, float]:
    """``(t0, dt)`` of a strictly increasing, uniformly spaced time vector.

    Raises
    ------
    TimeVectorError
        If ``t`` does not increase strictly, or a stamp is off the uniform grid
        ``t0 + k dt`` by more than `UNIFORM_TOLERANCE` ``* dt`` (``index`` says where).
    """
    steps = np.diff(t)
    bad = np.flatnonzero(steps <= 0)
    if bad.size:
        i = int(bad[0]) + 1
        raise TimeVectorError(
            f"argument `t` must increase strictly: t[{i}] = {t[i]} after t[{i - 1}] = {t[i - 1]}",
            argument="t", index=i,
        )
    n = t.size
    dt = float(f"{(t[-1] - t[0]) / (n - 1):.12g}")  # 0.0199999999999996 -> 0.02
    dev = np.abs(t - (t[0] + dt * np.arange(n)))
    i = int(np.argmax(dev))
    if dev[i] > UNIFORM_TOLERANCE * dt:
        raise TimeVectorError(
            f"argument `t` is not uniformly sampled: t[{i}] = {t[i]} is {dev[i]:.3g} s off the "
            f"grid t0 + k dt (dt = {dt:.6g} s); resample it first",
            argument="t", index=i,
        )
    return float(t[0]), float(dt)


class Record:
    """A ground acceleration record, uniformly sampled, held in m/s^2.

    Parameters
    ----------
    acc : array_like, shape (N,)
        Acceleration samples in ``units`` (N >= 2, all finite).
    dt : float, optional
        Sampling step (s). Give ``dt`` or ``t``, not both.
    t : array_like, shape (N,), optional
        Time stamps (s): strictly increasing and uniform (to 1e-3 dt).
    units : {"g", "m/s2", "cm/s2"}
        Units of ``acc`` (aliases such as ``"gal"``, ``"m/s^2"`` accepted). Required.
    name : str, optional
        Label of the record.
    provenance : str, optional
        Where the record comes from (file, header, processing steps).

    Attributes
    ----------
    acc : ndarray
        Acceleration (m/s^2), read-only.
    dt, t0 : float
        Step and start time (s).
    units : str
        Canonical units of the source (``acc`` is always m/s^2).
    npts, duration, pga, pga_g
        Number of samples, span ``(npts - 1) dt`` (s), peak absolute acceleration in m/s^2
        and in g (g_0 = 9.80665 m/s^2).

    Raises
    ------
    UnitsError
        ``units`` missing or unknown.
    NonFiniteError, ShapeError, TimeVectorError, ParameterError
        NaN/inf samples; not 1-D; non-increasing or non-uniform ``t``; bad ``dt``.

    Examples
    --------
    >>> rec = Record([0.0, 0.1, -0.3, 0.2, 0.0], dt=0.02, units="g", name="toy")
    >>> rec.npts, rec.duration, round(rec.pga, 5), rec.pga_g
    (5, 0.08, 2.94199, 0.3)
    >>> round(rec.scaled(0.4).pga_g, 6)
    0.12
    """

    __slots__ = ("_acc", "_dt", "_t0", "_name", "_units", "_provenance")

    def __init__(
        self,
        acc: ArrayLike,
        dt: float | None = None,
        *,
        t: ArrayLike | None = None,
        units: str | None = None,
        name: str = "record",
        provenance: str = "",
    ) -> None:
        if units is None:
            raise UnitsError("argument `units` is required: 'g', 'm/s2' or 'cm/s2'",
                             argument="units")
        u = canonical_units(units)
        a = _vector("acc", acc)
        if (dt is None) == (t is None):
            raise ParameterError("give exactly one of `dt` and `t`", argument="dt")
        if t is not None:
            tv = _vector("t", t)
            if tv.size != a.size:
                raise ShapeError(f"argument `t` has {tv.size} samples, `acc` {a.size}",
                                 argument="t")
            t0, step = uniform_step(tv)
        else:
            t0, step = 0.0, _real("dt", dt, positive=True)
        self._set(_times("acc", a, to_si(u)), step, t0, str(name), u,
                  str(provenance))

    def _set(self, acc_si: NDArray[np.float64], dt: float, t0: float, name: str, units: str,
             provenance: str) -> None:
        acc_si = np.ascontiguousarray(acc_si, dtype=np.float64)
        acc_si.flags.writeable = False
        self._acc, self._dt, self._t0 = acc_si, dt, t0
        self._name, self._units, self._provenance = name, units, provenance

    def _derived(self, acc_si: NDArray[np.float64], dt: float, step: str,
                 name: str | None = None) -> Record:
        new = object.__new__(Record)
        prov = f"{self._provenance}\n{step}" if self._provenance else step
        new._set(acc_si, dt, self._t0, self._name if name is None else name, self._units, prov)
        return new

    def _relabeled(self, name: str, provenance: str) -> Record:
        new = object.__new__(Record)
        new._set(self._acc, self._dt, self._t0, name, self._units, provenance)
        return new

    # --- attributes -----------------------------------------------------------------
    @property
    def acc(self) -> NDArray[np.float64]:
        """Acceleration samples (m/s^2), read-only."""
        return self._acc

    @property
    def dt(self) -> float:
        """Sampling step (s)."""
        return self._dt

    @property
    def t0(self) -> float:
        """Time of the first sample (s)."""
        return self._t0

    @property
    def t(self) -> NDArray[np.float64]:
        """Time stamps ``t0 + k dt`` (s)."""
        return self._t0 + self._dt * np.arange(self._acc.size)

    @property
    def name(self) -> str:
        """Label of the record."""
        return self._name

    @property
    def units(self) -> str:
        """Canonical units of the source data (``acc`` itself is in m/s^2)."""
        return self._units

    @property
    def provenance(self) -> str:
        """Where the record comes from and what was done to it, one step a line."""
        return self._provenance

    @property
    def npts(self) -> int:
        """Number of samples."""
        return int(self._acc.size)

    @property
    def duration(self) -> float:
        """Span of the samples, ``(npts - 1) dt`` (s)."""
        return (self._acc.size - 1) * self._dt

    @property
    def pga(self) -> float:
        """Peak ground acceleration, ``max |acc|`` (m/s^2)."""
        return float(np.max(np.abs(self._acc)))

    @property
    def pga_g(self) -> float:
        """Peak ground acceleration in g (g_0 = 9.80665 m/s^2)."""
        return self.pga / G0

    def __len__(self) -> int:
        return self.npts

    def __repr__(self) -> str:
        return (f"Record({self._name!r}, npts={self.npts}, dt={self._dt:g}, "
                f"pga={self.pga_g:.4g} g, units={self._units!r})")

    def in_units(self, units: str) -> NDArray[np.float64]:
        """The acceleration samples in ``units`` (``"g"``, ``"m/s2"``, ``"cm/s2"``).

        Examples
        --------
        >>> Record([0.0, 9.80665], dt=0.01, units="m/s2").in_units("g")
        array([0., 1.])
        """
        factor = to_si(units)
        with np.errstate(over="ignore"):
            out = self._acc / factor
        if not np.all(np.isfinite(out)):
            raise ParameterError(f"argument `units` = {units!r}: the acceleration overflows "
                                 "double precision in these units", argument="units")
        return out

    # --- transformations ------------------------------------------------------------
    def scaled(self, factor: float) -> Record:
        """The record with its acceleration multiplied by ``factor`` (the seed's 0.4, 5.3).

        A negative factor also reverses the polarity.

        Examples
        --------
        >>> from mrctl import records
        >>> rec = records.bundled("el-centro")
        >>> round(rec.scaled(0.4).pga / rec.pga, 12)
        0.4
        """
        f = _real("factor", factor)
        return self._derived(_times("factor", self._acc, f), self._dt,
                             f"scaled by {f:g}")

    def time_scaled(self, factor: float) -> Record:
        """The record on a stretched time axis, ``t -> t0 + factor (t - t0)``, same acceleration.

        The step becomes ``factor * dt``; the acceleration values are unchanged, so the
        ground velocity scales by ``factor`` and the displacement by ``factor**2``. This is
        the time axis of a model under Froude (gravity) similitude, where accelerations
        are 1:1 and times scale as the square root of lengths (Harris & Sabnis 1999,
        *Structural Modeling and Experimental Techniques*): for a model whose lengths are
        ``1/S_L`` of the prototype's, use ``factor = 1/sqrt(S_L)``. (The seed's RTHT loop,
        4.3, runs the record in real time and scales only the damper's displacement and
        force by S_L, S_F: no time scaling there.)

        Parameters
        ----------
        factor : float
            Time-axis factor, > 0 (< 1 compresses the record).

        Examples
        --------
        >>> rec = Record([0.0, 1.0, 0.0], dt=0.02, units="m/s2")
        >>> r2 = rec.time_scaled(0.5)
        >>> r2.dt, r2.pga
        (0.01, 1.0)
        """
        f = _real("factor", factor, positive=True)
        return self._derived(self._acc.copy(), self._dt * f, f"time axis scaled by {f:g}")

    def resampled(self, dt: float, method: str = "linear") -> Record:
        """The record at another step ``dt`` over the same span.

        ``"linear"`` interpolates linearly (what the simulation engine does between samples;
        resampling to a finer step adds no content, and the peak is kept exactly when the
        old step is a multiple of ``dt``); ``"bandlimited"`` uses a polyphase FIR
        (``scipy.signal.resample_poly``) that keeps the content below the old Nyquist
        frequency and anti-aliases on a coarser step. See `mrctl.records.resample`.

        Raises
        ------
        ParameterError
            ``dt`` not a finite step > 0.
        SizeLimitError
            The new record would hold more than `mrctl.limits.max_samples` samples.
        SettingError
            Unknown ``method``, or a step ratio ``"bandlimited"`` cannot take.

        Examples
        --------
        >>> rec = Record([0.0, 1.0, 0.0], dt=0.02, units="m/s2")
        >>> rec.resampled(0.005).acc
        array([0.  , 0.25, 0.5 , 0.75, 1.  , 0.75, 0.5 , 0.25, 0.  ])
        """
        a = resample(self._acc, self._dt, dt, method)
        h = float(dt)
        return self._derived(a, h, f"resampled to dt = {h:g} s ({method})")

    def ground_motion(self, order: int = 3, rest_at_end: bool = True) -> GroundMotion:
        """Ground acceleration, velocity and displacement, baseline-corrected.

        Exact integration of the piecewise-linear samples from rest, then the least-squares
        polynomial correction on the displacement (terms ``t^2 .. t^order``, the end
        velocity and displacement constrained to zero when ``rest_at_end``); see
        `mrctl.records.baseline` (Boore 2001; Boore & Bommer 2005).

        Parameters
        ----------
        order : int, optional
            Highest power of the correction polynomial; 3 (default) removes exactly a
            constant plus linear acceleration offset and nothing else.
        rest_at_end : bool, optional
            Make the corrected ground end at rest.

        Returns
        -------
        GroundMotion
            ``(t, acceleration, velocity, displacement, coefficients)`` in s, m/s^2, m/s, m;
            the corrected acceleration is the one consistent with ``v`` and ``d``.

        Examples
        --------
        >>> from mrctl import records
        >>> t, a, v, d, _ = records.bundled("el-centro").ground_motion()
        >>> round(float(abs(v).max()), 2), round(float(abs(d).max()), 3)   # m/s, m
        (0.31, 0.087)
        >>> bool(abs(v[-1]) < 1e-12 and abs(d[-1]) < 1e-12)        # back at rest
        True
        """
        if not isinstance(rest_at_end, (bool, np.bool_)):
            raise ParameterError(f"argument `rest_at_end` = {show(rest_at_end)}: must be True "
                                 "or False", argument="rest_at_end")
        a, v, d, c = baseline_correct(self._acc, self._dt, order, bool(rest_at_end))
        return GroundMotion(self.t, a, v, d, c)

    def plot(self, ax: Any = None, units: str = "g", ground_motion: bool = False,
             **kwargs: Any) -> Any:
        """Plot the acceleration (and, with ``ground_motion``, velocity and displacement).

        Works with any matplotlib backend, ``Agg`` included; nothing is shown.

        Parameters
        ----------
        ax : matplotlib Axes, or a sequence of 3 Axes with ``ground_motion``, optional
            Where to draw; new ones on a new figure by default.
        units : str, optional
            Units of the acceleration axis.
        ground_motion : bool, optional
            Add the baseline-corrected velocity (m/s) and displacement (m) below.
        **kwargs
            Passed to ``Axes.plot``.

        Returns
        -------
        Axes, or ndarray of 3 Axes with ``ground_motion``.

        Examples
        --------
        >>> import matplotlib; matplotlib.use("Agg")
        >>> ax = Record([0.0, 0.3, 0.0], dt=0.02, units="g").plot()
        >>> ax.get_ylabel()
        'acceleration (g)'
        """
        from .plot import plot_record

        return plot_record(self, ax=ax, units=units, ground_motion=ground_motion, **kwargs)
