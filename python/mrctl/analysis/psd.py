"""Power spectral density of a response history by Welch's method (Figs. 7.5-7.6).

Welch (1967), IEEE Trans. Audio Electroacoust. 15(2): the signal is cut into
overlapping segments, each detrended and windowed, and their periodograms averaged
(``scipy.signal.welch``). Defaults here: Hann window; segment length the largest
power of two not above N/4 (at least 8 samples), so about 7 segments with 50 %
overlap; constant (mean) detrending; one-sided density, so that the PSD integrated
over frequency is the signal's variance. Frequencies are in Hz; a signal in units
U gives U^2/Hz ((m/s^2)^2/Hz for an absolute acceleration). The frequency
resolution is ``1 / (nperseg * dt)``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import is_integer, real, show
from ..closed_loop import SimulationResult
from ..exceptions import ParameterError, SettingError
from ._arrays import history

__all__ = ["psd", "output_psd", "default_nperseg", "OUTPUTS"]

#: Histories of a SimulationResult that `output_psd` takes, with their units.
OUTPUTS = {"acc": "m/s^2", "q": "m", "qd": "m/s", "drift": "m", "force": "N",
           "force_physical": "N", "v": "V"}


def default_nperseg(n: int) -> int:
    """The default Welch segment length for ``n`` samples: the largest power of two
    not above ``n / 4``, at least 8 and at most ``n``.

    Examples
    --------
    >>> default_nperseg(107421)
    16384
    """
    if not is_integer(n) or n < 0:
        raise ParameterError(f"argument `n` = {n!r}: must be an integer >= 0", argument="n")
    return int(min(n, max(8, 2 ** max(int(n // 4).bit_length() - 1, 0))))


def psd(x: ArrayLike, dt: float, *, nperseg: int | None = None, window: str = "hann",
        noverlap: int | None = None, detrend: str | bool = "constant"
        ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """One-sided Welch power spectral density of ``x`` sampled at ``dt``.

    Parameters
    ----------
    x : array_like, shape (N,) or (N, m)
        Signal; columns are separate channels (e.g. floors).
    dt : float
        Sampling interval (s), > 0.
    nperseg : int, optional
        Segment length (default `default_nperseg`; capped at N).
    window : str
        Window (default ``"hann"``).
    noverlap : int, optional
        Samples shared by consecutive segments (default ``nperseg // 2``).
    detrend : str or False
        Per-segment detrending (default ``"constant"``: the mean is removed).

    Returns
    -------
    f : ndarray, shape (nperseg // 2 + 1,)
        Frequencies (Hz), from 0 to the Nyquist frequency ``1 / (2 dt)``.
    P : ndarray, shape like f (1-D input) or (len(f), m)
        Density in units of x squared per Hz.

    Examples
    --------
    A sine of amplitude 2 at 5 Hz: the peak sits at 5 Hz and the density integrates
    to the variance 2^2 / 2 = 2.

    >>> import numpy as np
    >>> dt = 1.0 / 1024                         # 65536 samples: 1/16 Hz resolution
    >>> t = np.arange(0.0, 64.0, dt)
    >>> f, P = psd(2.0 * np.sin(2 * np.pi * 5.0 * t), dt)
    >>> float(f[np.argmax(P)])
    5.0
    >>> round(float(np.trapezoid(P, f)), 3)
    2.0
    """
    arr = history("x", x)
    one_d = np.ndim(x) == 1
    step = real("dt", dt, positive=True)
    n = arr.shape[0]
    if nperseg is not None and not is_integer(nperseg):
        raise ParameterError(f"argument `nperseg` = {nperseg!r}: must be an integer >= 2",
                             argument="nperseg")
    seg = default_nperseg(n) if nperseg is None else int(nperseg)
    if seg < 2:
        raise ParameterError(f"argument `nperseg` = {nperseg!r}: must be >= 2",
                             argument="nperseg")
    seg = min(seg, n)
    if noverlap is not None and not (is_integer(noverlap) and 0 <= int(noverlap) < seg):
        raise ParameterError(f"argument `noverlap` = {noverlap!r}: must be an integer in "
                             f"[0, {seg})", argument="noverlap")
    from scipy import signal as _signal  # slow to import: on first use

    try:
        win = np.asarray(_signal.get_window(window, seg), dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise SettingError(f"argument `window` = {show(window)}: not a window scipy.signal "
                           f"knows ({exc})", argument="window", value=window) from None
    if win.shape != (seg,) or not np.all(np.isfinite(win)):
        raise SettingError(f"argument `window` = {show(window)}: not a finite window of "
                           f"{seg} samples", argument="window", value=window)
    if detrend not in ("constant", "linear", False):
        raise SettingError(f"argument `detrend` = {detrend!r}: use 'constant', 'linear' or "
                           "False", argument="detrend", value=detrend)
    with np.errstate(all="ignore"):
        f, P = _signal.welch(arr, fs=1.0 / step, window=win, nperseg=seg,
                             noverlap=noverlap, detrend=detrend, return_onesided=True,
                             scaling="density", axis=0)
    if not np.all(np.isfinite(P)) or not np.all(np.isfinite(f)):
        raise ParameterError("arguments `x`, `dt`: the PSD overflows (values or step beyond "
                             "double precision)", argument="x")
    return f, (P[:, 0] if one_d else P)


def output_psd(result: SimulationResult, output: str = "acc", index: int | None = None,
               **kw: Any) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Welch PSD of one history of a closed-loop run (Fig. 7.5: ``"acc"``, 7.6: ``"q"``).

    Parameters
    ----------
    result : SimulationResult
        A run; its output times must be uniform (any ``decimate``).
    output : str
        One of `OUTPUTS`: ``"acc"`` absolute acceleration, ``"q"`` relative
        displacement, ``"qd"``, ``"drift"``, ``"force"``, ``"force_physical"``, ``"v"``.
    index : int, optional
        Floor (or damper) index, 0-based; default all columns.
    **kw
        Passed to `psd` (``nperseg``, ``window``, ``noverlap``, ``detrend``).

    Returns
    -------
    f, P : ndarray
        As `psd`; units ``OUTPUTS[output]`` squared per Hz.

    Examples
    --------
    >>> from mrctl import records, structures
    >>> from mrctl.closed_loop import simulate
    >>> from mrctl.dampers import presets
    >>> r = simulate(structures.presets.three_story(), [presets.rd1005()],
    ...              "uncontrolled", records.bundled("el-centro").scaled(0.4))
    >>> f, P = output_psd(r, "acc", 0)          # resolution 2000 / 16384 = 0.12 Hz
    >>> round(float(f[P.argmax()]), 2)          # first mode 1.09 Hz
    1.1
    """
    if not isinstance(result, SimulationResult):
        raise ParameterError("argument `result` must be a SimulationResult", argument="result")
    if output not in OUTPUTS:
        raise ParameterError(f"argument `output` = {output!r}: expected one of "
                             f"{', '.join(OUTPUTS)}", argument="output")
    y = np.asarray(getattr(result, output), dtype=float)
    if index is not None:
        if not -y.shape[1] <= index < y.shape[1]:
            raise ParameterError(f"argument `index` = {index}: `{output}` has {y.shape[1]} "
                                 "columns", argument="index")
        y = y[:, index]
    steps = np.diff(result.t)
    dt = float(np.mean(steps))
    if np.max(np.abs(steps - dt)) > 1e-9 * max(dt, 1.0):
        raise ParameterError("argument `result` has non-uniform output times", argument="result")
    return psd(y, dt, **kw)
