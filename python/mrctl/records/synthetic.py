"""Deterministic and random test inputs: sine, linear chirp, stepped sine, band-limited noise.

The suspension tests of the seed (5.4.2, Figs. 5.12-5.14) use a chirp from 0.75 Hz to 2 Hz, a
sine at the 1.6 Hz resonance and a step from 1.6 Hz to 0.1 Hz; the rig's characterization
(4.4, Fig. 4.16) sweeps linearly from 1 Hz (2 pi rad/s) during 20 s. The seed gives neither
the durations of 5.4.2 nor the amplitudes: the defaults below (20 s, amplitude 1) are
choices. Each function returns a `Record` (``units="m/s2"``; the values are whatever
quantity the model takes as its excitation, in SI).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np

from .. import limits
from .._validate import seed as _seed
from ..exceptions import ParameterError, ShapeError
from .record import Record, _real

__all__ = ["n_samples", "sine", "chirp", "stepped_sine", "white_noise"]


def n_samples(duration: float, dt: float, what: str = "signal") -> int:
    """Samples on ``[0, duration]`` at step ``dt``: ``floor(duration / dt) + 1``.

    Raises
    ------
    ParameterError
        ``duration`` or ``dt`` not finite and > 0, or shorter than one step.
    SizeLimitError
        More than `mrctl.limits.max_samples` samples.
    """
    d = _real("duration", duration, positive=True)
    h = _real("dt", dt, positive=True)
    x = d / h * (1.0 + 1e-12)
    n = limits.check_samples(math.floor(x) + 1 if math.isfinite(x) else math.inf,
                             f"{what}: duration {d:g} s at dt = {h:g} s",
                             "use a larger dt or a shorter duration")
    if n < 2:
        raise ParameterError(f"argument `duration` = {duration!r} is shorter than one step "
                             f"dt = {dt!r}", argument="duration", value=duration)
    return n


def _record(acc: np.ndarray, dt: float, name: str, prov: str,
            culprit: str = "amplitude") -> Record:
    if not np.all(np.isfinite(acc)):
        raise ParameterError(f"argument `{culprit}`: the {name} overflows (non-finite "
                             "samples); use smaller values", argument=culprit)
    return Record(acc, dt=dt, units="m/s2", name=name, provenance=prov)


def sine(frequency: float = 1.6, amplitude: float = 1.0, duration: float = 20.0,
         dt: float = 1e-3, phase: float = 0.0) -> Record:
    """``amplitude * sin(2 pi f t + phase)``; default 1.6 Hz, the rig's resonance (5.4.2).

    Parameters
    ----------
    frequency : float
        Frequency f (Hz), > 0.
    amplitude : float
        Amplitude (SI units of the excitation).
    duration, dt : float
        Span and step (s).
    phase : float
        Phase at t = 0 (rad).

    Examples
    --------
    >>> rec = sine(frequency=2.0, amplitude=0.5, duration=1.0, dt=0.125)
    >>> rec.npts, round(rec.pga, 12)
    (9, 0.5)
    """
    f = _real("frequency", frequency, positive=True)
    A = _real("amplitude", amplitude)
    ph = _real("phase", phase)
    n = n_samples(duration, dt, "sine")
    dt = _real("dt", dt, positive=True)  # a float: an int 2**63 overflows numpy
    t = np.arange(n) * dt
    return _record(A * np.sin(2 * np.pi * f * t + ph), dt, f"sine {f:g} Hz",
                   f"synthetic sine: f = {f:g} Hz, amplitude {A:g}, phase {ph:g} rad",
                   culprit="frequency")


def chirp(f0: float = 0.75, f1: float = 2.0, duration: float = 20.0, dt: float = 1e-3,
          amplitude: float = 1.0) -> Record:
    r"""Linear chirp from ``f0`` to ``f1`` over ``duration`` (the sweep of 5.4.2, Fig. 5.12).

    .. math:: a(t) = A \sin\left(2\pi\left(f_0 t + \frac{f_1 - f_0}{2T} t^2\right)\right),

    instantaneous frequency :math:`f_0 + (f_1 - f_0) t / T`.

    Examples
    --------
    >>> rec = chirp(duration=10.0, dt=0.01)
    >>> rec.npts, rec.duration, round(rec.pga, 3)
    (1001, 10.0, 1.0)
    """
    a0 = _real("f0", f0, positive=True)
    a1 = _real("f1", f1, positive=True)
    A = _real("amplitude", amplitude)
    n = n_samples(duration, dt, "chirp")
    dt = _real("dt", dt, positive=True)  # a float: an int 2**63 overflows numpy
    t = np.arange(n) * dt
    T = float(duration)
    phi = 2 * np.pi * (a0 * t + (a1 - a0) / (2 * T) * t**2)
    return _record(A * np.sin(phi), dt, f"chirp {a0:g}-{a1:g} Hz",
                   f"synthetic linear chirp: {a0:g} Hz to {a1:g} Hz over {T:g} s, amplitude {A:g}",
                   culprit="f1")


def stepped_sine(frequencies: Sequence[float] = (1.6, 0.1),
                 durations: float | Sequence[float] = 10.0, dt: float = 1e-3,
                 amplitude: float = 1.0) -> Record:
    r"""A sine whose frequency steps through ``frequencies``, the phase continuous (Fig. 5.14).

    :math:`a(t) = A \sin\phi(t)`, :math:`\dot\phi = 2\pi f_i` while in step ``i``, so the
    signal and its level stay continuous at each step. Default: 1.6 Hz then 0.1 Hz, 10 s each.

    Parameters
    ----------
    frequencies : sequence of float
        Frequencies of the steps (Hz), each > 0.
    durations : float or sequence of float
        Duration of every step, or of each (s).
    dt : float
        Step (s).
    amplitude : float
        Amplitude.

    Examples
    --------
    >>> rec = stepped_sine([1.0, 2.0], durations=1.0, dt=0.125)
    >>> rec.npts, rec.duration
    (17, 2.0)
    """
    if isinstance(frequencies, (str, bytes)) or not isinstance(frequencies, Iterable):
        raise ShapeError("argument `frequencies` must be a sequence of numbers",
                         argument="frequencies")
    fs = [_real("frequencies", f, positive=True) for f in frequencies]
    if not fs:
        raise ShapeError("argument `frequencies` is empty", argument="frequencies")
    if isinstance(durations, (str, bytes)) or not isinstance(durations, Iterable):
        given: list[Any] = [durations] * len(fs)
    else:
        given = list(durations)
    if len(given) != len(fs):
        raise ShapeError(f"argument `durations` has {len(given)} entries for {len(fs)} frequencies",
                         argument="durations")
    ds = [_real("durations", d, positive=True) for d in given]
    A = _real("amplitude", amplitude)
    total = float(sum(ds))
    n = n_samples(total, dt, "stepped_sine")
    dt = _real("dt", dt, positive=True)  # a float: an int 2**63 overflows numpy
    t = np.arange(n) * dt
    edges = np.concatenate([[0.0], np.cumsum(ds)])
    phase_at_edge = np.concatenate([[0.0], np.cumsum(2 * np.pi * np.array(fs) * np.array(ds))])
    i = np.clip(np.searchsorted(edges, t, side="right") - 1, 0, len(fs) - 1)
    phi = phase_at_edge[i] + 2 * np.pi * np.array(fs)[i] * (t - edges[i])
    steps = ", ".join(f"{f:g} Hz for {d:g} s" for f, d in zip(fs, ds))
    return _record(A * np.sin(phi), dt, "stepped sine " + "/".join(f"{f:g}" for f in fs) + " Hz",
                   f"synthetic stepped sine (continuous phase): {steps}; amplitude {A:g}",
                   culprit="frequencies")


def white_noise(duration: float, dt: float, *, seed: int, band: tuple[float, float | None] =
                (0.0, None), rms: float = 1.0) -> Record:
    """Band-limited Gaussian white noise: flat spectrum in ``band``, zero outside, given RMS.

    A standard-normal sequence (``numpy.random.default_rng(seed)``) is transformed by FFT,
    the bins outside ``band`` set to zero, transformed back and scaled to the exact sample
    RMS ``rms``. Same seed, same bits (with the same numpy).

    Parameters
    ----------
    duration, dt : float
        Span and step (s).
    seed : int
        Seed of the generator (required: runs are reproducible).
    band : (float, float or None)
        Pass band (Hz); None for the upper edge means the Nyquist frequency.
    rms : float
        RMS of the result, > 0.

    Examples
    --------
    >>> a = white_noise(10.0, 0.01, seed=1, band=(0.5, 20.0), rms=0.3)
    >>> b = white_noise(10.0, 0.01, seed=1, band=(0.5, 20.0), rms=0.3)
    >>> bool((a.acc == b.acc).all()), round(float(np.sqrt(np.mean(a.acc**2))), 12)
    (True, 0.3)
    """
    n = n_samples(duration, dt, "white_noise")
    dt = _real("dt", dt, positive=True)  # a float: an int 2**63 overflows numpy
    seed = _seed("seed", seed)
    if isinstance(band, (str, bytes)) or not isinstance(band, Sequence) or len(band) != 2:
        raise ParameterError(f"argument `band` = {band!r}: must be a pair (low, high) in Hz, "
                             "high None for the Nyquist frequency", argument="band", value=band)
    lo = _real("band", band[0])
    nyq = 0.5 / float(dt)
    hi = nyq if band[1] is None else _real("band", band[1], positive=True)
    if not 0.0 <= lo < hi <= nyq * (1 + 1e-12):
        raise ParameterError(f"argument `band` = {band!r}: need 0 <= low < high <= Nyquist "
                             f"({nyq:g} Hz)", argument="band", value=band)
    r = _real("rms", rms, positive=True)
    rng = np.random.default_rng(seed)
    w = rng.standard_normal(n)
    W = np.fft.rfft(w)
    f = np.fft.rfftfreq(n, dt)
    W[(f < lo) | (f > hi)] = 0.0
    x = np.fft.irfft(W, n)
    s = float(np.sqrt(np.mean(x**2)))
    if s == 0.0:
        raise ParameterError(f"argument `band` = {band!r} holds no frequency bin of a "
                             f"{n}-sample record", argument="band", value=band)
    return _record(x * (r / s), dt, f"white noise {lo:g}-{hi:g} Hz",
                   f"synthetic band-limited white noise: {lo:g}-{hi:g} Hz, rms {r:g}, seed {seed}",
                   culprit="rms")
