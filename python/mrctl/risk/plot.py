"""Plots of an IDA: curves per controller, fragility curves with bands, damper force
against intensity. Any matplotlib backend (``Agg`` included); nothing is shown."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from .fragility import Fragility
    from .result import IdaResult

__all__ = ["plot_ida", "plot_fragility", "plot_force"]


def plot_ida(result: IdaResult, axes: Any = None, max_drift: float | None = None) -> Any:
    """One panel per controller: each record's IDA curve (peak drift ratio in %, IM up),
    the median curve in black, collapses as crosses. Returns the array of Axes.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> # result.plot_curves() on an IdaResult (see mrctl.risk.ida)
    """
    import matplotlib.pyplot as plt

    n = len(result.controllers)
    if axes is None:
        _, axes = plt.subplots(1, n, figsize=(3.2 * n, 3.4), sharey=True, squeeze=False)
        axes = axes[0]
    cap = 100 * (max_drift or 1.5 * result.collapse_drift)
    s = result.im.scale
    for ax, c in zip(np.atleast_1d(axes), result.controllers):
        levels = np.unique(result._rows(c)["level"])
        for r in result.records:
            x, d = result.curve(c, r)
            g = result._rows(c)
            coll = g[g["record"] == r].sort_values("level")["collapsed"].to_numpy(bool)
            ok = ~coll
            ax.plot(100 * d[ok], x[ok] / s, color="0.6", lw=0.7)
            if coll.any():
                ax.plot([cap], [x[coll].min() / s], "x", color="C3", ms=4)
        med = [np.median(result.drift_at(c, x)) for x in levels]
        ax.plot(100 * np.minimum(med, cap / 100), levels / s, color="k", lw=2, label="median")
        ax.set_xlim(0, cap)
        ax.set_title(c, fontsize=9)
        ax.set_xlabel("peak drift ratio (%)")
    np.atleast_1d(axes)[0].set_ylabel(result.im.label)
    return axes


def plot_fragility(frag: Fragility, controller: str | None = None, ax: Any = None,
                   x_max: float | None = None) -> Any:
    """Fragility curves of each limit state (one line style per limit) with their
    bootstrap bands: of ``controller`` on ``ax``, or one panel per controller. Returns the
    Axes (an array of them for all controllers)."""
    import matplotlib.pyplot as plt

    t = frag.table
    ctls = [controller] if controller else list(dict.fromkeys(t["controller"]))
    if ax is None:
        _, axes = plt.subplots(1, len(ctls), figsize=(3.2 * len(ctls), 3.4), sharey=True,
                               squeeze=False)
        axes = axes[0]
    else:
        axes = np.atleast_1d(ax)
    finite = t["theta"][np.isfinite(t["theta"]) & (t["theta"] > 0)]
    top = x_max or (3.0 * float(finite.max()) if len(finite) else 1.0)
    x = np.linspace(top / 400, top, 400)
    s = frag.im.scale if frag.im is not None else 1.0
    for a, c in zip(axes, ctls):
        for k, lim in enumerate(t[t["controller"] == c]["limit"]):
            p = frag.probability(c, lim, x)
            lo, hi = frag.band(c, lim, x)
            a.plot(x / s, p, color=f"C{k}", label=f"{100 * lim:g} %")
            a.fill_between(x / s, lo, hi, color=f"C{k}", alpha=0.15, lw=0)
        a.set_ylim(0, 1)
        a.set_title(c, fontsize=9)
        a.set_xlabel(frag.im.label if frag.im is not None else "IM")
        a.legend(fontsize=7, title="drift >", title_fontsize=7)
    axes[0].set_ylabel("P(drift > limit)")
    return axes[0] if (controller or ax is not None) and len(axes) == 1 else axes


def plot_force(result: IdaResult, ax: Any = None) -> Any:
    """Median peak damper force (N) against the intensity, one line per controller.
    Returns the Axes."""
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(5, 3.6))
    for c in result.controllers:
        x, f = result.median_force(c)
        ax.plot(x / result.im.scale, f, "o-", ms=3, label=c)
    ax.set_xlabel(result.im.label)
    ax.set_ylabel("median peak damper force (N)")
    ax.legend(fontsize=7)
    return ax
