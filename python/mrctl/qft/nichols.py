"""Nichols chart of QFT bounds and the nominal loop ``L_0 = G P_0`` (matplotlib, Agg).

Each bound is drawn as the edges of its forbidden set (one colour per frequency,
repeated every 360 deg over the chart's phase range); the legend names only the bounds
drawn, and says which frequencies have no bound or a bound off the chart. The nominal
loop is drawn with its phase unwrapped (a continuous curve, the chart widened to hold
it), over a log grid refined around the lightly damped poles and zeros of ``G`` and
``P_0`` so that resonances are curves, not polylines across them; a marker at each
bound frequency, as in Fig. 6.4-6.5 and 6.10-6.11 of the seed.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .bounds import Bound

if TYPE_CHECKING:
    from matplotlib.axes import Axes
from .controller import Compensator
from .plants import UncertainPlant
from .templates import nichols_coordinates

__all__ = ["nichols_plot", "loop_frequencies"]


def loop_frequencies(controller: Compensator, plant: UncertainPlant, omega_min: float,
                     omega_max: float, n: int = 1500, per_resonance: int = 201
                     ) -> NDArray[np.float64]:
    """A log grid over ``[omega_min, omega_max]`` refined around every pole and zero of
    ``G`` and of the nominal plant with damping below 0.3 (``per_resonance`` points over
    ``omega_n (1 +- 30 zeta)``), sorted and unique (rad/s)."""
    w = [np.logspace(np.log10(omega_min), np.log10(omega_max), n)]
    num, den = plant.tf(dict(plant.nominal))
    roots = np.concatenate([np.roots(controller.num), np.roots(controller.den),
                            np.roots(num), np.roots(den)])
    for r in roots:
        wn = float(abs(r))
        if wn <= 0 or not (omega_min <= wn <= omega_max):
            continue
        zeta = float(-r.real / wn)
        if abs(zeta) < 0.3:
            span = max(30.0 * abs(zeta), 1e-3)
            w.append(wn * (1.0 + span * np.linspace(-1.0, 1.0, per_resonance)))
    out = np.unique(np.concatenate(w))
    return out[(out > 0) & (out >= omega_min) & (out <= omega_max)]


def nichols_plot(bound_list: Sequence[Bound], controller: Compensator | None = None,
                 plant: UncertainPlant | None = None, omega: ArrayLike | None = None,
                 ax: Axes | None = None, gain_limits_db: tuple[float, float] = (-60.0, 60.0),
                 path: str | os.PathLike[str] | None = None) -> Axes:
    """Draw the bounds (and ``L_0`` if ``controller`` and ``plant`` are given).

    Parameters
    ----------
    bound_list : sequence of Bound
    controller : Compensator, optional
    plant : UncertainPlant, optional
        Its nominal plant gives ``P_0``.
    omega : array_like, optional
        Frequencies of the ``L_0`` curve (default: `loop_frequencies` from 1/10 to 10 x
        the bounds').
    ax : matplotlib Axes, optional
    gain_limits_db : (float, float)
        Plot range of the gain; unbounded edges are clipped to it.
    path : str or Path, optional
        Save the figure there.

    Returns
    -------
    matplotlib.axes.Axes
    """
    import matplotlib
    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(7, 5))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    lo_lim, hi_lim = gain_limits_db
    ph_lo, ph_hi = -360.0, 0.0
    curve = None
    if controller is not None and plant is not None:
        wb = np.array([b.omega for b in bound_list])
        w = loop_frequencies(controller, plant, wb.min() / 10, wb.max() * 10) \
            if omega is None else np.asarray(omega, float)
        L = controller.freqresp(w) * plant.nominal_freqresp(w)
        ph, g = nichols_coordinates(L, unwrap=True)  # continuous, starting in (-360, 0]
        Lb = controller.freqresp(wb) * plant.nominal_freqresp(wb)
        near = np.interp(np.log(wb), np.log(w), ph)  # the curve's branch at each marker
        ang = np.degrees(np.angle(Lb))
        phb = ang + 360.0 * np.round((near - ang) / 360.0)
        curve = (ph, g, phb, 20 * np.log10(np.abs(Lb)))
        ph_lo = min(ph_lo, 360.0 * np.floor(np.nanmin(ph) / 360.0))
        ph_hi = max(ph_hi, 360.0 * np.ceil(np.nanmax(ph) / 360.0))
    shifts = np.arange(ph_lo + 360.0, ph_hi + 360.0 + 1e-9, 360.0) - 360.0
    absent = []
    k_color = 0
    for b in bound_list:
        finite = np.isfinite(b.intervals)
        visible = finite & (b.intervals >= lo_lim) & (b.intervals <= hi_lim)
        if not np.any(visible):
            why = "no bound" if not np.any(finite | np.isinf(b.intervals)) else "off chart"
            absent.append(f"{b.omega:.3g} ({why})")
            continue
        c = colors[k_color % len(colors)]
        style = ("-", "--", "-.", ":")[k_color % 4]  # bounds that coincide stay visible
        k_color += 1
        iv = np.clip(b.intervals, lo_lim, hi_lim)
        first = True
        for shift in shifts:
            for m in range(iv.shape[1]):
                for e in (0, 1):
                    edge = np.where(np.isfinite(b.intervals[:, m, e]), iv[:, m, e], np.nan)
                    if not np.any(np.isfinite(edge)):
                        continue
                    ax.plot(b.phases + shift, edge, color=c, lw=1.2, ls=style,
                            label=f"{b.omega:.3g} rad/s" if first else None)
                    first = False
    if curve is not None:
        ph, g, phb, gb = curve
        ax.plot(ph, g, "k-", lw=1.5, label="L0")
        ax.plot(phb, gb, "ko", ms=4)
    if absent:
        ax.plot([], [], " ", label="no line: " + ", ".join(absent) + " rad/s")
    ax.set_xlim(ph_lo, ph_hi)
    ax.set_ylim(lo_lim, hi_lim)
    ax.set_xlabel("open-loop phase (deg)")
    ax.set_ylabel("open-loop gain (dB)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    if path is not None:
        from matplotlib.figure import Figure

        fig = ax.figure if isinstance(ax.figure, Figure) else ax.figure.figure  # a subfigure's root
        fig.savefig(path, dpi=120)
    return ax
