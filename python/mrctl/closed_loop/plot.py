"""Figures of closed-loop results: time histories, the damper's hysteresis loop, and
small multiples comparing several results (one panel per result or per floor), drawn
with colours that do not repeat within a figure.

All functions work with any matplotlib backend (``Agg`` included) and show nothing.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from ..exceptions import ParameterError, SettingError, ShapeError

if TYPE_CHECKING:
    from ..structures import Structure
    from .result import SimulationResult

__all__ = ["colors", "elongation", "plot_result", "hysteresis", "compare", "QUANTITIES"]

#: Quantities `compare` draws: name -> (attribute, scale to the plotted unit, label).
QUANTITIES = {
    "drift": ("drift", 100.0, "drift (cm)"),
    "q": ("q", 100.0, "displacement (cm)"),
    "qd": ("qd", 1.0, "velocity (m/s)"),
    "acc": ("acc", 1.0, "abs. acceleration (m/s2)"),
    "force": ("force_physical", 1.0, "damper force (N)"),
    "v": ("v", 1.0, "command (V)"),
}


def colors(n: int) -> list[tuple[float, float, float, float]]:
    """``n`` distinct colours (RGBA) for one figure: no colour repeats.

    Up to 10 the ``tab10`` palette; up to 20 ``tab20`` (its saturated colours first,
    then their light pairs); beyond, ``n`` evenly spaced hues of ``hsv``.

    Examples
    --------
    >>> len(set(colors(20))), colors(3) == colors(10)[:3]
    (20, True)
    """
    import matplotlib
    from matplotlib.colors import to_rgba

    if isinstance(n, bool) or int(n) != n or n < 0:
        raise ParameterError(f"argument `n` = {n!r}: must be an integer >= 0", argument="n")
    n = int(n)
    if n <= 10:
        tab10 = matplotlib.colormaps["tab10"]  # a ListedColormap: cmap(i) is its colour i
        return [to_rgba(tab10(i)) for i in range(n)]
    if n <= 20:
        tab20 = matplotlib.colormaps["tab20"]
        order = list(range(0, 20, 2)) + list(range(1, 20, 2))
        return [to_rgba(tab20(i)) for i in order[:n]]
    hsv = matplotlib.colormaps["hsv"]
    return [to_rgba(hsv(i / n)) for i in range(n)]


def elongation(r: SimulationResult, structure: Structure | None = None,
               s_l: float | None = None) -> np.ndarray:
    """The physical damper elongation (m), shape ``(N, n_d)``.

    With ``structure``: ``D_s q / S_L`` (the damper sees the elongation over the length
    scale, 4.3.4; ``s_l`` defaults to ``r.settings["s_l"]``, else 1). Without it, the
    RTHT piston displacement ``x_p`` when the run had the actuator model.

    Raises
    ------
    ParameterError
        Neither a structure nor an ``x_p`` history.
    """
    if structure is not None:
        d_s = np.asarray(structure.D_s, dtype=float)
        if d_s.shape != (r.force.shape[1], r.q.shape[1]):
            raise ShapeError(f"argument `structure` has D_s of shape {d_s.shape}; the result "
                             f"has {r.force.shape[1]} dampers and {r.q.shape[1]} floors",
                             argument="structure")
        if s_l is None:
            s_l = r.settings.get("s_l", 1.0) if isinstance(r.settings, dict) else 1.0
        return (np.asarray(r.q) @ d_s.T) / np.asarray(s_l, dtype=float)
    if "x_p" in r.extra:
        return np.asarray(r.extra["x_p"], dtype=float).reshape(r.force.shape[0], -1)
    raise ParameterError("the damper elongation needs argument `structure` (its D_s) unless "
                         "the run used actuator='rtht' (piston displacement x_p)",
                         argument="structure")


def plot_result(r: SimulationResult, ax: Any = None, hysteresis_loop: bool = False,
                structure: Structure | None = None, s_l: float | None = None) -> Any:
    """First-floor drift (cm) and damper force (N) against time; with
    ``hysteresis_loop`` a third panel, force against elongation (`hysteresis`).

    Returns the array of axes.
    """
    import matplotlib.pyplot as plt

    n_ax = 3 if hysteresis_loop else 2
    if ax is None:
        fig = plt.figure(figsize=(9, 5 if n_ax == 2 else 7.5), layout="constrained")
        top = fig.add_gridspec(n_ax, 1)
        a0 = fig.add_subplot(top[0])
        ax = np.array([a0, fig.add_subplot(top[1], sharex=a0)]
                      + ([fig.add_subplot(top[2])] if hysteresis_loop else []))
    elif len(ax) != n_ax:
        raise ShapeError(f"argument `ax` must hold {n_ax} axes", argument="ax")
    n_d = r.force.shape[1]
    cols = colors(max(n_d, 1))
    ax[0].plot(r.t, 100 * r.drift[:, 0], color=cols[0])
    ax[0].set_ylabel("1st-floor drift (cm)")
    for j in range(n_d):
        ax[1].plot(r.t, r.force_physical[:, j], color=cols[j], label=f"damper {j + 1}")
    if n_d > 1:
        ax[1].legend(fontsize=8)
    ax[1].set_ylabel("damper force (N)")
    ax[1].set_xlabel("time t (s)")
    if hysteresis_loop:
        hysteresis(r, ax=ax[2], structure=structure, s_l=s_l)
    for a in ax:
        a.grid(True, alpha=0.3)
    return ax


def hysteresis(r: SimulationResult, ax: Any = None, structure: Structure | None = None,
               s_l: float | None = None, damper: int | None = None) -> Any:
    """The hysteresis loop: physical damper force (N) against elongation (mm), one
    colour per damper (`elongation` says where the elongation comes from).

    Returns the axes.
    """
    import matplotlib.pyplot as plt

    x = elongation(r, structure, s_l)
    n_d = r.force.shape[1]
    which = range(n_d) if damper is None else [damper]
    if damper is not None and not (0 <= damper < n_d):
        raise ParameterError(f"argument `damper` = {damper!r}: the result has {n_d} dampers",
                             argument="damper")
    if ax is None:
        _, ax = plt.subplots(figsize=(5.5, 4.5), layout="constrained")
    cols = colors(n_d)
    for j in which:
        ax.plot(1e3 * x[:, j], r.force_physical[:, j], lw=0.8, color=cols[j],
                label=f"damper {j + 1}")
    if len(which) > 1:
        ax.legend(fontsize=8)
    ax.set_xlabel("damper elongation (mm)")
    ax.set_ylabel("damper force (N)")
    ax.set_title("hysteresis loop")
    ax.grid(True, alpha=0.3)
    return ax


def _named(results: Mapping[str, SimulationResult] | Sequence[SimulationResult]
           ) -> list[tuple[str, SimulationResult]]:
    if isinstance(results, Mapping):
        items = [(str(k), v) for k, v in results.items()]
    else:
        items = [(f"run {i + 1}", v) for i, v in enumerate(results)]
    if not items:
        raise ParameterError("argument `results` is empty", argument="results")
    from .result import SimulationResult

    for name, v in items:
        if not isinstance(v, SimulationResult):
            raise ParameterError(f"argument `results`[{name!r}] is not a SimulationResult",
                                 argument="results")
    return items


def compare(results: Mapping[str, SimulationResult] | Sequence[SimulationResult],
            quantity: str = "drift", by: str = "result", floor: int = 0,
            ncols: int | None = None) -> Any:
    """Small multiples of several results, instead of one crowded overlay.

    Parameters
    ----------
    results : mapping of label -> SimulationResult, or a sequence
        The runs to compare (e.g. one per controller); a sequence is labelled
        ``run 1, run 2, ...``.
    quantity : {"drift", "q", "qd", "acc", "force", "v"}
        What to draw (`QUANTITIES`; ``force`` is the physical damper force).
    by : {"result", "floor"}
        ``"result"``: one panel per result (its ``floor``, or damper, drawn alone, the
        other results in light grey behind for scale), shared axes. ``"floor"``: one
        panel per floor (or damper) with every result, each its own colour.
    floor : int
        0-based floor (or damper) drawn with ``by="result"``.
    ncols : int, optional
        Panel columns (default: up to 3).

    Returns
    -------
    matplotlib.figure.Figure
        Panels in ``fig.axes`` (unused grid cells removed).

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> from mrctl import records, structures, simulate
    >>> from mrctl.dampers import presets
    >>> rec = records.bundled("el-centro").scaled(0.4)
    >>> runs = {c: simulate(structures.presets.three_story(), [presets.rd1005()], c,
    ...                     (rec.t[:300], rec.acc[:300]), s_l=7.25, s_f=60.0, decimate=10)
    ...         for c in ("passive-off", "passive-on")}
    >>> fig = compare(runs, "drift", by="result")
    >>> [a.get_title() for a in fig.axes]
    ['passive-off', 'passive-on']
    """
    import matplotlib.pyplot as plt

    items = _named(results)
    if quantity not in QUANTITIES:
        raise SettingError(f"argument `quantity` = {quantity!r}: expected one of "
                           f"{', '.join(QUANTITIES)}", argument="quantity")
    if by not in ("result", "floor"):
        raise SettingError(f"argument `by` = {by!r}: expected 'result' or 'floor'",
                           argument="by")
    attr, scale, label = QUANTITIES[quantity]
    data = [(name, np.asarray(r.t), scale * np.asarray(getattr(r, attr))) for name, r in items]
    width = data[0][2].shape[1]
    if any(y.shape[1] != width for _, _, y in data):
        raise ShapeError("the results differ in their number of floors or dampers",
                         argument="results")
    unit_name = "damper" if attr in ("force_physical", "v") else "floor"
    if by == "result" and not (isinstance(floor, (int, np.integer)) and 0 <= floor < width):
        raise ParameterError(f"argument `floor` = {floor!r}: must be in 0..{width - 1}",
                             argument="floor")
    n_panels = len(data) if by == "result" else width
    ncols = min(3, n_panels) if ncols is None else int(ncols)
    nrows = -(-n_panels // ncols)
    fig, axes = plt.subplots(nrows, ncols, sharex=True, sharey=True, squeeze=False,
                             figsize=(4.2 * ncols, 2.4 * nrows + 0.6), layout="constrained")
    flat = axes.ravel()
    cols = colors(len(data))
    if by == "result":
        for k, (name, t, y) in enumerate(data):
            a = flat[k]
            for _, t2, y2 in data:
                a.plot(t2, y2[:, floor], color="0.85", lw=0.6)
            a.plot(t, y[:, floor], color=cols[k], lw=0.9)
            a.set_title(name)
        fig.suptitle(f"{label}, {unit_name} {floor + 1}")
    else:
        for i in range(width):
            a = flat[i]
            for k, (name, t, y) in enumerate(data):
                a.plot(t, y[:, i], color=cols[k], lw=0.8, label=name)
            a.set_title(f"{unit_name} {i + 1}")
        flat[0].legend(fontsize=7, ncols=max(1, len(data) // 8 + 1))
        fig.suptitle(label)
    for a in flat[n_panels:]:
        a.remove()
    for k, a in enumerate(flat[:n_panels]):
        a.grid(True, alpha=0.3)
        if k % ncols == 0:
            a.set_ylabel(label)
        if k >= n_panels - ncols:  # the lowest panel of its column
            a.set_xlabel("time t (s)")
            a.xaxis.set_tick_params(labelbottom=True)
    return fig
