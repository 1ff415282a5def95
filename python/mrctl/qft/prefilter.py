r"""Prefilter synthesis for tracking specifications (seed 6.1, Fig. 6.1's ``F``).

With the loop ``L = G P`` designed, the tracking spec ``B_L <= |F L / (1 + L)| <= B_U``
over the plant set leaves, at each frequency, a band of prefilter gains
``[20 log B_L - min_i |T_i|_dB, 20 log B_U - max_i |T_i|_dB]`` (`prefilter_range`, ``T_i
= L_i / (1 + L_i)``). `synthesize_prefilter` shapes a fixed-structure ``F`` (real and
complex poles and zeros, DC-normalized as `Compensator.from_factors`, and a gain) whose
magnitude lies inside every band, maximizing the smallest margin to the band's edges in
dB, as the QFT toolbox's prefilter shaping (``pfshape``; Borghesani, Chait & Yaniv 1995)
and Houpis, Rasmussen & Garcia-Sanz (2006, ch. 3.9) do by hand. The result is validated
on the frequency grid given (`mrctl.qft.validate` with the prefilter).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._typing import FloatArray
from ..exceptions import InfeasibleDesign, ParameterError, SettingError
from .controller import Compensator
from .plants import UncertainPlant, _check_omegas
from .specs import Tracking, _weight

__all__ = ["PrefilterResult", "prefilter_band", "synthesize_prefilter"]


def prefilter_band(controller: Compensator, plant: UncertainPlant, spec: Tracking,
                   omegas: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The allowed prefilter magnitude ``(lower_db, upper_db)`` at each frequency.

    ``lower_db > upper_db`` at a frequency means the loop's spread there exceeds the
    tracking band: no prefilter meets the spec (the loop must be reshaped).
    """
    if not isinstance(spec, Tracking):
        raise ParameterError("argument `spec` must be a mrctl.qft.Tracking", argument="spec")
    w = _check_omegas(omegas)
    P = plant.freqresp(w)
    L = controller.freqresp(w)[None, :] * P
    t = 20 * np.log10(np.abs(L / (1 + L)))
    bu = np.array([_weight(spec.upper, x, "upper") for x in w])
    bl = np.array([_weight(spec.lower, x, "lower") for x in w])
    return 20 * np.log10(bl) - t.min(axis=0), 20 * np.log10(bu) - t.max(axis=0)


@dataclass(frozen=True)
class PrefilterResult:
    """Result of `synthesize_prefilter`.

    Attributes
    ----------
    prefilter : Compensator
        ``F(s)``.
    omega : ndarray
        Frequencies checked (rad/s).
    lower_db, upper_db : ndarray
        The allowed band of ``|F|`` (dB) per frequency (`prefilter_band`).
    gain_db : ndarray
        ``|F(j omega)|`` in dB.
    margin_db : ndarray
        ``min(gain - lower, upper - gain)``: >= 0 inside the band.
    """

    prefilter: Compensator
    omega: NDArray[np.float64]
    lower_db: NDArray[np.float64]
    upper_db: NDArray[np.float64]
    gain_db: NDArray[np.float64]
    margin_db: NDArray[np.float64]

    @property
    def ok(self) -> bool:
        """Whether ``|F|`` lies in the band at every frequency."""
        return bool(np.all(self.margin_db >= -1e-9))


def _shape(x: FloatArray, nz: int, npl: int, ncz: int, ncp: int) -> Compensator:
    i = 0
    rz = -10.0 ** x[i:i + nz]
    i += nz
    rp = -10.0 ** x[i:i + npl]
    i += npl
    cz = [(10.0 ** x[i + 2 * j], x[i + 2 * j + 1]) for j in range(ncz)]
    i += 2 * ncz
    cp = [(10.0 ** x[i + 2 * j], x[i + 2 * j + 1]) for j in range(ncp)]
    i += 2 * ncp
    return Compensator.from_factors(10.0 ** (x[i] / 20.0), rz, rp, cz, cp, name="F")


def synthesize_prefilter(controller: Compensator, plant: UncertainPlant, spec: Tracking,
                         omegas: ArrayLike, *, real_zeros: int = 0, real_poles: int = 1,
                         complex_zeros: int = 0, complex_poles: int = 0,
                         dc_gain_db: float | None = None,
                         omega_range: tuple[float, float] | None = None, maxiter: int = 200,
                         popsize: int = 15, seed: int = 0) -> PrefilterResult:
    """A fixed-structure prefilter ``F`` with ``|F|`` inside the tracking band.

    Parameters
    ----------
    controller : Compensator
        The loop's ``G`` (already shaped).
    plant : UncertainPlant
    spec : Tracking
        ``B_L``, ``B_U`` as magnitudes (functions of omega or constants).
    omegas : array_like
        Frequencies (rad/s) where the band is imposed (the design frequencies, or a dense
        grid over the tracking bandwidth).
    real_zeros, real_poles, complex_zeros, complex_poles : int
        The structure (strictly proper or biproper; stable, minimum-phase roots; complex
        damping in [0.05, 1.5]).
    dc_gain_db : float, optional
        Fix ``|F(0)|`` (e.g. 0 dB for zero steady-state error); default free.
    omega_range : (float, float), optional
        Search range of root magnitudes (default: frequencies / 100 to x 100).
    maxiter, popsize, seed : int
        `scipy.optimize.differential_evolution` settings; the search stops once the
        smallest margin reaches 40 % of the narrowest half-band (at most 0.5 dB).

    Returns
    -------
    PrefilterResult
        ``ok`` is True.

    Raises
    ------
    InfeasibleDesign
        If the band is empty at some frequency (``status="band"``: the loop's spread
        exceeds the spec there), or no prefilter of the structure fits (``"shape"``).
    SettingError
        Improper structure or bad settings.

    Examples
    --------
    >>> import numpy as np
    >>> from mrctl import qft
    >>> plant = qft.UncertainPlant(lambda k: ([k], [1.0, 1.0, 0.0]),
    ...                            {"k": qft.interval(1.0, 4.0)}, {"k": 2.0})
    >>> G = qft.Compensator([20.0, 20.0], [0.02, 1.0])
    >>> spec = qft.Tracking(upper=lambda w: 1.2 / abs(1j * w / 8 + 1),
    ...                     lower=lambda w: 0.8 / abs(1j * w / 2 + 1) ** 2)
    >>> r = synthesize_prefilter(G, plant, spec, np.logspace(-1, 1, 15), real_poles=1)
    >>> r.ok
    True
    """
    counts = (real_zeros, real_poles, complex_zeros, complex_poles)
    if any(int(c) != c or c < 0 for c in counts):
        raise SettingError("root counts must be non-negative integers", argument="real_zeros")
    if real_zeros + 2 * complex_zeros > real_poles + 2 * complex_poles:
        raise SettingError("the prefilter is not proper (more zeros than poles)",
                           argument="real_zeros")
    w = _check_omegas(omegas)
    lo_db, hi_db = prefilter_band(controller, plant, spec, w)
    empty = lo_db > hi_db
    if np.any(empty):
        bad = ", ".join(f"{x:.3g}" for x in w[empty])
        raise InfeasibleDesign(f"the loop's spread of |T| exceeds the tracking band at "
                               f"{bad} rad/s: no prefilter meets the spec there (reshape "
                               "L)", status="band")
    lo_w, hi_w = (w.min() / 100, w.max() * 100) if omega_range is None else omega_range
    if not (0 < lo_w < hi_w):
        raise SettingError("argument `omega_range` must satisfy 0 < lo < hi",
                           argument="omega_range")
    b_lo, b_hi = np.log10(lo_w), np.log10(hi_w)
    box = ([(b_lo, b_hi)] * (real_zeros + real_poles)
           + [(b_lo, b_hi), (0.05, 1.5)] * (complex_zeros + complex_poles))
    mid = 0.5 * (lo_db + hi_db)
    k_box = (float(np.min(lo_db)) - 20.0, float(np.max(hi_db)) + 20.0)
    fixed_k = dc_gain_db is not None
    if not fixed_k:
        box = box + [k_box]

    def build(x: FloatArray) -> Compensator:
        return _shape(np.r_[x, dc_gain_db] if fixed_k else x, *counts)

    def margin(x: FloatArray) -> FloatArray:
        g = 20 * np.log10(np.abs(build(x).freqresp(w)))
        return np.minimum(g - lo_db, hi_db - g)

    def cost(x: FloatArray) -> float:
        m = margin(x)
        # Maximize the smallest margin; break ties towards the band's centre.
        return -float(m.min()) + 1e-3 * float(np.mean(np.abs(
            20 * np.log10(np.abs(build(x).freqresp(w))) - mid)))

    # Enough margin to stop early: 40 % of the narrowest half-band, at most 0.5 dB.
    target = min(0.5, 0.4 * float(np.min(hi_db - lo_db)) / 2.0)

    def done(xk: FloatArray, convergence: float | None = None) -> bool:
        return bool(margin(xk).min() >= target)

    if box:
        import scipy.optimize  # slow to import: on first use

        res = scipy.optimize.differential_evolution(cost, box, maxiter=maxiter,
                                                    popsize=popsize, seed=seed, tol=1e-10,
                                                    polish=False, callback=done)
        x = res.x
    else:
        x = np.zeros(0)
    F = build(x)
    g = 20 * np.log10(np.abs(F.freqresp(w)))
    m = np.minimum(g - lo_db, hi_db - g)
    out = PrefilterResult(F, w, lo_db, hi_db, g, m)
    if not out.ok:
        raise InfeasibleDesign(f"no prefilter of this structure lies in the tracking band: "
                               f"worst margin {m.min():.3g} dB (add poles or zeros)",
                               status="shape")
    return out
