"""The base-isolated 10-story building in three configurations (seed 5.2.2, Figs.
5.3-5.4): peak displacement and velocity per floor, and reduction percentages.

The seed compares (1) the building "without any type of dampers" (*Unc.*: the base on
its linear spring and dashpot ``k0, c0`` alone, neither isolator nor MR damper),
(2) "with only the passive damper" (*Pas.*: the friction isolator 4.3), and (3) "the
hybrid scheme" (*Ad. BS*: isolator plus the MR damper under adaptive backstepping).
The text speaks of peak *absolute* displacement and velocity, the captions of Figs.
5.3-5.4 of the *relative* response; both are given here. The seed's figures print no
values in its text, so there are no seed numbers to compare against.

The ground motion is the record baseline-corrected (`mrctl.records.Record.
ground_motion`: it ends at rest), and the run is driven by that corrected
acceleration, so the structure's relative motion, the ground velocity and
displacement the controller measures and the absolute motion are one consistent
history (an uncorrected record's doubly integrated displacement drifts, and a law
that holds the base's absolute displacement at zero would chase the drift).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .._validate import finite_array
from ..exceptions import ParameterError, ShapeError
from ._arrays import time_vector

__all__ = ["CASES", "QUANTITIES", "BaseIsolationResult", "base_isolated_cases",
           "ground_motion_at"]

#: The three configurations of Figs. 5.3-5.4.
CASES = ("uncontrolled", "passive", "hybrid")

#: Peak quantities per floor: absolute / relative displacement (m) and velocity (m/s).
QUANTITIES = {"abs_q": "m", "abs_qd": "m/s", "q": "m", "qd": "m/s"}


def ground_motion_at(t_record: NDArray[np.float64], acc: NDArray[np.float64],
                     t: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Ground velocity and displacement at times ``t`` for an acceleration linear between
    the samples ``(t_record, acc)``, from rest (the exact integrals, cubic in each interval).

    Examples
    --------
    >>> import numpy as np
    >>> v, x = ground_motion_at(np.array([0.0, 1.0]), np.array([0.0, 6.0]), np.array([1.0]))
    >>> float(v[0]), float(x[0])      # a = 6 t: v = 3 t^2, x = t^3
    (3.0, 1.0)
    """
    tr, a = time_vector("t_record", t_record), finite_array("acc", acc)
    if a.shape != tr.shape:
        raise ShapeError(f"argument `acc` has shape {a.shape}, `t_record` {tr.shape}",
                         argument="acc")
    h = np.diff(tr)
    da = np.diff(a)
    v = np.concatenate([[0.0], np.cumsum(h * (a[:-1] + 0.5 * da))])
    x = np.concatenate([[0.0], np.cumsum(h * v[:-1] + h**2 * (a[:-1] / 2 + da / 6))])
    tt = finite_array("t", t)
    i = np.clip(np.searchsorted(tr, tt, side="right") - 1, 0, tr.size - 2)
    tau = tt - tr[i]
    slope = da[i] / h[i]
    vt = v[i] + a[i] * tau + slope * tau**2 / 2
    xt = x[i] + v[i] * tau + a[i] * tau**2 / 2 + slope * tau**3 / 6
    return vt, xt


@dataclass(frozen=True)
class BaseIsolationResult:
    """Peaks of the three cases and their reductions.

    Attributes
    ----------
    record : str
        The record's name.
    floors : tuple of str
        ``"base"``, ``"floor 1"`` ... ``"floor 10"``.
    peaks : dict
        ``peaks[case][quantity]``: per-floor peak (SI), cases `CASES`, quantities
        `QUANTITIES`.
    reduction : dict
        ``reduction[case][quantity]``: ``100 (1 - peak / peak_uncontrolled)`` (%) for
        ``"passive"`` and ``"hybrid"``.
    hybrid_vs_passive : dict
        ``100 (1 - peak_hybrid / peak_passive)`` (%) per quantity.
    peak_force : dict
        Peak isolator force (passive, hybrid) and MR damper force (hybrid), N.
    mean_command : float
        Mean MR damper command of the hybrid run (V).
    Q : float
        The isolator's normal force of the run (N).
    histories : dict
        ``histories[case]``: ``t`` (s), ``q`` (relative to the ground) and ``abs_q``
        (absolute) floor displacements (m), decimated as the run.
    stick_fraction : float
        Fraction of the passive run's samples with the base sliding slower than
        ``10 v_s`` (the isolator sticks).
    runs : dict
        The three `mrctl.closed_loop.SimulationResult` (decimated histories).
    """

    record: str
    floors: tuple[str, ...]
    peaks: dict[str, dict[str, NDArray[np.float64]]]
    reduction: dict[str, dict[str, NDArray[np.float64]]]
    hybrid_vs_passive: dict[str, NDArray[np.float64]]
    peak_force: dict[str, float]
    mean_command: float
    Q: float = float("nan")
    histories: dict[str, dict[str, NDArray[np.float64]]] = field(default_factory=dict,
                                                                  repr=False)
    stick_fraction: float = float("nan")
    runs: dict[str, Any] = field(default_factory=dict, repr=False)

    def table(self, quantity: str) -> str:
        """A markdown table of one quantity: peaks per case and reductions (%)."""
        if quantity not in QUANTITIES:
            raise ParameterError(f"argument `quantity` = {quantity!r}: expected one of "
                                 f"{', '.join(QUANTITIES)}", argument="quantity")
        unit = QUANTITIES[quantity]
        head = ["floor", f"Unc. ({unit})", f"Pas. ({unit})", f"Ad. BS ({unit})",
                "Pas. vs Unc. (%)", "Ad. BS vs Unc. (%)", "Ad. BS vs Pas. (%)"]
        lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        p, r = self.peaks, self.reduction
        for i, name in enumerate(self.floors):
            cells = [name] + [f"{p[c][quantity][i]:.4f}" for c in CASES] + [
                f"{r['passive'][quantity][i]:.1f}", f"{r['hybrid'][quantity][i]:.1f}",
                f"{self.hybrid_vs_passive[quantity][i]:.1f}"]
            lines.append("| " + " | ".join(cells) + " |")
        return "\n".join(lines)


def base_isolated_cases(record: Any, *, theorem: int = 2, dt: float = 1e-4,
                        v_max: float = 5.0, v_s: float = 1e-3, decimate: int = 10,
                        Q: float | str = "physical", uncontrolled: Any = None,
                        **options: Any) -> BaseIsolationResult:
    """Run the base-isolated building uncontrolled, passive and hybrid under ``record``.

    Parameters
    ----------
    record : mrctl.records.Record
        Ground acceleration; baseline-corrected here (see the module notes).
    theorem : {1, 2}
        The adaptive backstepping law of the hybrid case.
    dt : float
        RK4 step (s). The MR damper's ``z`` (``phi + beta = 6e4 1/m``) and the
        regularized friction need about 1e-4 s.
    v_max : float
        MR damper command bound (V); the seed does not state it for this damper.
    v_s : float
        Regularization velocity of the isolator's signum (m/s).
    decimate : int
        History decimation; the absolute peaks are taken over the kept steps.
    Q : {"physical", "printed"} or float
        The isolator's normal force (`mrctl.structures.presets.isolator_normal_force`):
        ``g sum m_i`` (default), the seed's ``sum m_i`` read as N, or N
        (docs/seed-readings.md #4).
    uncontrolled : mrctl.closed_loop.SimulationResult, optional
        The uncontrolled run of an earlier call with the same record, ``dt`` and
        ``decimate`` (``BaseIsolationResult.runs["uncontrolled"]``): it does not depend on
        the isolator or the controller, so it is reused instead of run again.
    **options
        Options of the ``adaptive-backstepping`` factory (gains, bounds, ...).

    Returns
    -------
    BaseIsolationResult
    """
    from .. import controllers
    from ..closed_loop import simulate
    from ..dampers import presets as dampers
    from ..records import Record
    from ..structures import presets

    if not isinstance(record, Record):
        raise ParameterError("argument `record` must be a mrctl.records.Record",
                             argument="record")
    g = record.ground_motion()
    corrected = Record(g.acceleration, dt=record.dt, units="m/s2",
                       name=f"{record.name} (baseline-corrected)")
    iso, mr = dampers.base_isolator(v_s=v_s, Q=Q), dampers.base_isolated_damper()
    hybrid = presets.base_isolated("relative", dampers=[(0, 1), (0, 1)])
    passive = presets.base_isolated("relative", dampers=[(0, 1)])
    law = controllers.make("adaptive-backstepping", hybrid, [iso, mr], v_max=v_max,
                           theorem=theorem, **options)
    kw: dict[str, Any] = dict(dt=dt, v_max=v_max, decimate=decimate, with_uncontrolled=False,
                              ground_motion="baseline")
    if uncontrolled is None:
        uncontrolled = simulate(hybrid, [iso, mr], "uncontrolled", corrected, **kw)
    runs = {
        "uncontrolled": uncontrolled,
        "passive": simulate(passive, [iso], "passive-off", corrected, **kw),
        "hybrid": simulate(hybrid, [iso, mr], law, corrected, **kw),
    }
    peaks: dict[str, dict[str, NDArray[np.float64]]] = {}
    histories: dict[str, dict[str, NDArray[np.float64]]] = {}
    for case, r in runs.items():
        t = np.asarray(r.t)
        vg, xg = ground_motion_at(corrected.t, corrected.acc, t)
        q, qd = np.asarray(r.q), np.asarray(r.qd)
        histories[case] = {"t": t, "q": q, "abs_q": q + xg[:, None]}
        peaks[case] = {"abs_q": np.abs(q + xg[:, None]).max(axis=0),
                       "abs_qd": np.abs(qd + vg[:, None]).max(axis=0),
                       "q": np.asarray(r.peaks["q"], float),
                       "qd": np.asarray(r.peaks["qd"], float)}

    def red(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
        return 100.0 * (1.0 - a / b)

    reduction = {c: {k: red(peaks[c][k], peaks["uncontrolled"][k]) for k in QUANTITIES}
                 for c in ("passive", "hybrid")}
    vs_passive = {k: red(peaks["hybrid"][k], peaks["passive"][k]) for k in QUANTITIES}
    force = {"isolator_passive": float(runs["passive"].peaks["force"][0]),
             "isolator_hybrid": float(runs["hybrid"].peaks["force"][0]),
             "mr_hybrid": float(runs["hybrid"].peaks["force"][1])}
    iso_qd = np.asarray(runs["passive"].qd)[:, 0]
    return BaseIsolationResult(
        record=record.name, floors=tuple(hybrid.floor_names or ()), peaks=peaks,
        reduction=reduction, hybrid_vs_passive=vs_passive, peak_force=force,
        mean_command=float(np.mean(np.asarray(runs["hybrid"].v)[:, 1])),
        Q=float(iso.params["Q"]), histories=histories, runs=runs,
        stick_fraction=float(np.mean(np.abs(iso_qd) < 10 * v_s)))
