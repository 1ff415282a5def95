r"""Kanai-Tajimi stochastic ground motion (Kanai 1957, Bull. Earthq. Res. Inst. 35, 309-325;
Tajimi 1960, Proc. 2nd World Conf. Earthq. Eng., Tokyo, 781-798).

White noise :math:`w` of two-sided PSD :math:`S_0` filtered by the soil layer
:math:`\ddot x_f + 2\zeta_g\omega_g\dot x_f + \omega_g^2 x_f = -w`; the ground acceleration
is the layer's absolute acceleration :math:`\ddot x_g = -(2\zeta_g\omega_g\dot x_f +
\omega_g^2 x_f)`, of PSD

.. math::

    S(\omega) = S_0\,\frac{\omega_g^4 + 4\zeta_g^2\omega_g^2\omega^2}
        {(\omega_g^2 - \omega^2)^2 + 4\zeta_g^2\omega_g^2\omega^2}.

Convention: two-sided in :math:`\omega` (rad/s), :math:`\sigma^2 = \int_{-\infty}^{\infty}
S\,d\omega`; :math:`S_0` in (m/s^2)^2 s/rad. Welch's one-sided PSD in Hz is
:math:`G(f) = 4\pi S(2\pi f)`. Values near :math:`\omega_g = 15.6` rad/s,
:math:`\zeta_g = 0.6` are often used for firm ground.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import float_array
from .._validate import seed as _seed
from ..exceptions import ParameterError, ShapeError
from .record import Record, _finite, _real
from .synthetic import n_samples

__all__ = ["kanai_tajimi_psd", "kanai_tajimi_transfer", "kanai_tajimi"]


def kanai_tajimi_transfer(omega: ArrayLike, omega_g: float, zeta_g: float
                          ) -> NDArray[np.complex128]:
    """Frequency response from the white noise to the ground acceleration, ``|H|^2 = S/S0``."""
    w = np.asarray(omega, dtype=np.float64)
    wg, zg = np.float64(omega_g), np.float64(zeta_g)  # overflow gives inf, not OverflowError
    num = wg**2 + 2j * zg * wg * w
    return num / (wg**2 - w**2 + 2j * zg * wg * w)


def kanai_tajimi_psd(omega: ArrayLike, S0: float, omega_g: float, zeta_g: float
                     ) -> NDArray[np.float64]:
    """The Kanai-Tajimi PSD (two-sided, per rad/s) at ``omega`` (rad/s).

    Examples
    --------
    >>> float(kanai_tajimi_psd(0.0, S0=0.01, omega_g=15.6, zeta_g=0.6))
    0.01
    >>> round(float(kanai_tajimi_psd(15.6, S0=1.0, omega_g=15.6, zeta_g=0.5)), 12)  # 1 + 1/(4 z^2)
    2.0
    """
    # numpy scalars: an overflow gives inf (refused below), not OverflowError
    s0 = np.float64(_real("S0", S0, positive=True))
    wg = np.float64(_real("omega_g", omega_g, positive=True))
    zg = np.float64(_real("zeta_g", zeta_g, positive=True))
    w = float_array("omega", omega)
    _finite("omega", np.atleast_1d(w))
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        c = 4 * zg**2 * wg**2 * w**2
        low = s0 * (wg**4 + c) / ((wg**2 - w**2) ** 2 + c)
        # above omega_g, the same ratio divided through by omega^2 (no inf/inf at large omega)
        k = 4 * zg**2 * wg**2
        wa = np.where(np.abs(w) > wg, w, 1.0)
        high = s0 * (wg**4 / wa**2 + k) / ((wg**2 / wa - wa) ** 2 + k)
        out = np.where(np.abs(w) > wg, high, low)
    if not np.all(np.isfinite(out)):
        raise ParameterError(f"arguments `S0` = {S0!r}, `omega_g` = {omega_g!r}, `zeta_g` = "
                             f"{zeta_g!r}: the PSD overflows double precision", argument="S0",
                             value=S0)
    return out


def kanai_tajimi(
    duration: float,
    dt: float,
    *,
    S0: float,
    omega_g: float,
    zeta_g: float,
    seed: int,
    envelope: Callable[[NDArray[np.float64]], ArrayLike] | ArrayLike | None = None,
) -> Record:
    """A realization of the Kanai-Tajimi ground acceleration, optionally modulated.

    Gaussian white noise of variance ``2 pi S0 / dt`` (two-sided PSD ``S0`` below the Nyquist
    frequency; ``numpy.random.default_rng(seed)``) is filtered through the Kanai-Tajimi
    filter by its exact frequency response (FFT, circular): the samples are those of a
    stationary process of PSD `kanai_tajimi_psd` band-limited at the Nyquist frequency, with
    no start-up transient. An envelope (e.g. `mrctl.records.envelopes.jennings`) then
    multiplies it. Same seed, same bits (with the same numpy).

    Parameters
    ----------
    duration, dt : float
        Span and step (s).
    S0 : float
        Intensity of the white noise, (m/s^2)^2 s/rad, two-sided.
    omega_g, zeta_g : float
        Ground frequency (rad/s) and damping ratio.
    seed : int
        Seed of the generator (required).
    envelope : callable or array_like, optional
        ``envelope(t)`` or its samples (length N); None for the stationary process.

    Returns
    -------
    Record

    Examples
    --------
    >>> from mrctl.records import envelopes
    >>> env = lambda t: envelopes.jennings(t, t1=2.0, t2=10.0, c=0.3)
    >>> rec = kanai_tajimi(20.0, 0.01, S0=0.01, omega_g=15.6, zeta_g=0.6, seed=7, envelope=env)
    >>> rec.npts, rec.dt
    (2001, 0.01)
    >>> bool((rec.acc == kanai_tajimi(20.0, 0.01, S0=0.01, omega_g=15.6, zeta_g=0.6, seed=7,
    ...                               envelope=env).acc).all())
    True
    """
    n = n_samples(duration, dt, "kanai_tajimi")
    dt = _real("dt", dt, positive=True)  # a float: an int 2**63 overflows numpy
    s0 = _real("S0", S0, positive=True)
    wg = _real("omega_g", omega_g, positive=True)
    zg = _real("zeta_g", zeta_g, positive=True)
    seed = _seed("seed", seed)
    rng = np.random.default_rng(seed)
    with np.errstate(all="ignore"):  # an overflow is refused below, naming S0
        w = rng.standard_normal(n) * np.sqrt(2 * np.pi * np.float64(s0) / dt)
        omega = 2 * np.pi * np.fft.rfftfreq(n, dt)
        a = np.fft.irfft(kanai_tajimi_transfer(omega, wg, zg) * np.fft.rfft(w), n)
    env_text = "none"
    if envelope is not None:
        t = (np.arange(n) * dt).astype(np.float64)
        e = float_array("envelope", envelope(t) if callable(envelope) else envelope)
        if e.shape != (n,):
            raise ShapeError(f"argument `envelope` gives shape {e.shape}, need ({n},)",
                             argument="envelope")
        _finite("envelope", e)
        a = a * e
        env_text = getattr(envelope, "__name__", "samples")
    if not np.all(np.isfinite(a)):
        raise ParameterError(f"argument `S0` = {S0!r}: the realization overflows (non-finite "
                             "samples); use a smaller S0 or a larger dt", argument="S0", value=S0)
    return Record(a, dt=dt, units="m/s2", name=f"Kanai-Tajimi seed {seed}",
                  provenance=f"synthetic Kanai-Tajimi: S0 = {s0:g} (m/s2)^2 s/rad, omega_g = "
                             f"{wg:g} rad/s, zeta_g = {zg:g}, seed {seed}, envelope {env_text}")
