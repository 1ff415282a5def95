"""The report's figures (matplotlib, Agg): time histories (Figs. 5.8, 6.18, 7.1),
damper hysteresis loops (5.9, 6.19, 7.2), peak response per floor (5.3-5.4, for the
building runs and for the base-isolated building's three configurations), power
spectral densities of acceleration and displacement per floor (7.5, 7.6), Nichols
charts with QFT bounds (6.4-6.6, 6.15-6.17) and the suspension rig's upper-lever
responses (5.12-5.14).

Each function takes runs labelled by case (``{"passive-on": result, ...}``) and
returns the matplotlib Figure; `save` writes it as PNG and closes it. One colour per run
within a figure, none repeated (`mrctl.closed_loop.plot.colors`, up to 20 distinct).
"""

from __future__ import annotations

import os
from collections.abc import Mapping

import numpy as np

from ..analysis import output_psd
from ..closed_loop import SimulationResult
from ..closed_loop.plot import colors

__all__ = ["time_history", "hysteresis", "peak_per_floor", "isolated_peaks", "psd_figure",
           "nichols", "suspension_response", "save"]

Runs = Mapping[str, SimulationResult]


def _plt():
    import matplotlib

    if matplotlib.get_backend().lower() != "agg":
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save(fig, path: str | os.PathLike[str], dpi: int = 100) -> str:
    """Write ``fig`` to ``path`` (PNG) and close it; returns the path."""
    fig.savefig(path, dpi=dpi)
    _plt().close(fig)
    return str(path)


def time_history(runs: Runs, title: str = ""):
    """First-floor drift (cm), first-floor absolute acceleration (m/s^2) and physical
    damper force (N) against time, one line per run."""
    plt = _plt()
    fig, ax = plt.subplots(3, 1, sharex=True, figsize=(9, 7))
    for (label, r), c in zip(runs.items(), colors(len(runs))):
        ax[0].plot(r.t, 100 * r.drift[:, 0], lw=0.8, label=label, color=c)
        ax[1].plot(r.t, r.acc[:, 0], lw=0.8, label=label, color=c)
        if r.force_physical.shape[1]:
            ax[2].plot(r.t, r.force_physical[:, 0], lw=0.8, label=label, color=c)
    ax[0].set_ylabel("1st-floor drift (cm)")
    ax[1].set_ylabel("1st-floor abs. acc. (m/s2)")
    ax[2].set_ylabel("damper force (N)")
    ax[2].set_xlabel("time t (s)")
    for a in ax:
        a.grid(True, alpha=0.3)
    # A fixed corner: matplotlib's "best" placement scans every point of every line.
    ax[0].legend(fontsize=8, loc="upper right")
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def hysteresis(runs: Runs, s_l: float = 1.0, title: str = ""):
    """Physical damper force (N) against the damper's displacement and velocity (mm,
    mm/s: the first damper's elongation over ``s_l``), one loop per run."""
    plt = _plt()
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for (label, r), c in zip(runs.items(), colors(len(runs))):
        if not r.force_physical.shape[1]:
            continue
        x = r.drift[:, 0] / s_l
        xd = np.gradient(x, r.t)
        ax[0].plot(1e3 * x, r.force_physical[:, 0], lw=0.6, label=label, color=c)
        ax[1].plot(1e3 * xd, r.force_physical[:, 0], lw=0.6, label=label, color=c)
    ax[0].set_xlabel("damper displacement (mm)")
    ax[1].set_xlabel("damper velocity (mm/s)")
    for a in ax:
        a.set_ylabel("damper force (N)")
        a.grid(True, alpha=0.3)
    ax[1].legend(fontsize=8, loc="upper left")
    fig.suptitle(title)
    fig.tight_layout()
    return fig


_PEAK_LABELS = {"drift": ("peak interstory drift (cm)", 100.0),
                "q": ("peak relative displacement (cm)", 100.0),
                "qd": ("peak relative velocity (cm/s)", 100.0),
                "acc": ("peak absolute acceleration (m/s2)", 1.0)}


def peak_per_floor(runs: Runs, title: str = ""):
    """Per-floor peaks (drift, relative displacement and velocity, absolute
    acceleration), one bar group per run, the reduction against the first run (%)
    written beside the last run's bars (as Figs. 5.3-5.4)."""
    plt = _plt()
    fig, ax = plt.subplots(1, 4, figsize=(14, 4), sharey=True)
    labels = list(runs)
    n = runs[labels[0]].q.shape[1]
    y = np.arange(1, n + 1)
    h = 0.8 / len(labels)
    for a, (q, (xlabel, k)) in zip(ax, _PEAK_LABELS.items()):
        ref = np.abs(np.asarray(runs[labels[0]].peaks[q], float))
        for j, (label, c) in enumerate(zip(labels, colors(len(labels)))):
            p = k * np.abs(np.asarray(runs[label].peaks[q], float))
            a.barh(y + (j - (len(labels) - 1) / 2) * h, p, height=h, label=label, color=c)
            if j == len(labels) - 1 and len(labels) > 1:
                for yi, pi, ri in zip(y, p, k * ref):
                    a.text(pi, yi + (j - (len(labels) - 1) / 2) * h,
                           f" {100 * (1 - pi / ri):.0f}%", va="center", fontsize=7)
        a.set_xlabel(xlabel)
        a.grid(True, axis="x", alpha=0.3)
    ax[0].set_ylabel("floor")
    ax[0].set_yticks(y)
    ax[-1].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    return fig


_PSD_LABELS = {"acc": ("PSD of abs. acc. ((m/s2)^2/Hz)", 1.0),
               "q": ("PSD of rel. disp. (cm^2/Hz)", 1e4)}


def psd_figure(runs: Runs, output: str = "acc", title: str = "", f_max: float = 10.0):
    """Welch PSD (`mrctl.analysis.output_psd`) of every floor's absolute acceleration
    (``"acc"``, Fig. 7.5) or relative displacement (``"q"``, Fig. 7.6), log scale."""
    plt = _plt()
    ylabel, k = _PSD_LABELS[output]
    first = next(iter(runs.values()))
    n = first.q.shape[1]
    fig, ax = plt.subplots(n, 1, sharex=True, figsize=(8, 2.2 * n + 1))
    ax = np.atleast_1d(ax)
    for (label, r), c in zip(runs.items(), colors(len(runs))):
        f, P = output_psd(r, output)
        keep = f <= f_max
        for i in range(n):
            ax[i].semilogy(f[keep], k * P[keep, i], lw=0.8, label=label, color=c)
    for i, a in enumerate(ax):
        a.set_ylabel(f"floor {i + 1}\n{ylabel}", fontsize=8)
        a.grid(True, which="both", alpha=0.3)
    ax[-1].set_xlabel("frequency (Hz)")
    ax[0].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    return fig


_ISOLATED_LABELS = {"q": ("peak relative displacement (cm)", 100.0),
                    "qd": ("peak relative velocity (cm/s)", 100.0),
                    "abs_q": ("peak absolute displacement (cm)", 100.0),
                    "abs_qd": ("peak absolute velocity (cm/s)", 100.0)}


def isolated_peaks(result, title: str = ""):
    """Peak displacement and velocity per floor of the base-isolated building
    (`mrctl.analysis.base_isolation.BaseIsolationResult`), one bar per configuration
    (uncontrolled, passive isolator, hybrid), as Figs. 5.3-5.4: relative to the ground
    (the figures' captions) in the top row, absolute (the seed's text) below."""
    from ..analysis.base_isolation import CASES

    plt = _plt()
    fig, axes = plt.subplots(2, 2, figsize=(11, 9), sharey=True)
    floors = list(result.floors)
    y = np.arange(len(floors))
    h = 0.8 / len(CASES)
    names = {"uncontrolled": "uncontrolled", "passive": "passive isolator",
             "hybrid": "hybrid (adaptive BS)"}
    for a, (q, (xlabel, k)) in zip(axes.ravel(), _ISOLATED_LABELS.items()):
        for j, c in enumerate(CASES):
            a.barh(y + (j - (len(CASES) - 1) / 2) * h, k * result.peaks[c][q], height=h,
                   label=names[c])
        a.set_xlabel(xlabel)
        a.grid(True, axis="x", alpha=0.3)
    for a in axes[:, 0]:
        a.set_ylabel("floor")
        a.set_yticks(y)
        a.set_yticklabels(floors, fontsize=8)
    axes[0, -1].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def nichols(bound_list, controller, plant, title: str = "",
            gain_limits_db: tuple[float, float] = (-60.0, 80.0)):
    """Nichols chart of QFT bounds and the nominal loop ``L0 = G P0``
    (`mrctl.qft.nichols_plot` on a new figure)."""
    from ..qft import nichols_plot

    plt = _plt()
    fig, ax = plt.subplots(figsize=(8, 5.5))
    nichols_plot(bound_list, controller, plant, ax=ax, gain_limits_db=gain_limits_db)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    return fig


def suspension_response(runs: Mapping[str, Mapping[str, Mapping[str, np.ndarray]]],
                        alpha_eq: float, title: str = ""):
    """Upper-lever angle from equilibrium (deg) against time, one panel per test
    (``runs[test][label]`` a `mrctl.suspension.SuspensionRig.simulate` result), and
    the damper current (A) of each test below it (Figs. 5.12-5.14)."""
    plt = _plt()
    tests = list(runs)
    fig, ax = plt.subplots(2, len(tests), figsize=(4.5 * len(tests), 6), sharex="col",
                           squeeze=False, gridspec_kw={"height_ratios": [2, 1]})
    for j, test in enumerate(tests):
        for (label, r), c in zip(runs[test].items(), colors(len(runs[test]))):
            ax[0, j].plot(r["t"], np.degrees(r["alpha_2"] - alpha_eq), lw=0.7, label=label,
                          color=c)
            ax[1, j].plot(r["t"], r["i"], lw=0.7, label=label, color=c)
        ax[0, j].set_title(test, fontsize=10)
        ax[0, j].set_ylabel("upper lever alpha_2 - alpha_2eq (deg)")
        ax[1, j].set_ylabel("damper current (A)")
        ax[1, j].set_xlabel("time t (s)")
        for a in ax[:, j]:
            a.grid(True, alpha=0.3)
    ax[0, 0].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    return fig
