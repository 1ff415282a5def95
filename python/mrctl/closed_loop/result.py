"""The result of a closed-loop run: histories, peaks and the indices of Table 5.1."""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    import pandas as pd
    import xarray as xr

    from ..structures import Structure

__all__ = ["SimulationResult"]


@dataclass(frozen=True)
class SimulationResult:
    """Histories (SI) and indices of one run.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Output times (s).
    q, qd, acc, drift : ndarray, shape (N, n)
        Relative displacement (m), relative velocity (m/s), absolute acceleration
        (m/s^2) and interstory drift (m) per floor.
    force, force_physical : ndarray, shape (N, n_d)
        Damper force applied to the structure (N, after the force scale S_F) and the
        physical damper force (N).
    v : ndarray, shape (N, n_d)
        Command per damper (V, or A for current-driven dampers), after saturation.
    indices : dict
        ``J1`` .. ``J6`` of Table 5.1 (J1, J2 only when an uncontrolled run was made):
        J3 peak first-floor drift (m), J4 peak first-floor absolute acceleration
        (m/s^2), J5 peak applied damper force over the weight, J6 RMS physical force (N).
    peaks : dict
        Per-floor peaks ``drift``, ``q``, ``qd``, ``acc`` and per-damper ``force``,
        ``force_physical``. A yielding structure (`Structure.with_stories`) adds per
        story ``ductility`` (peak drift over yield drift; NaN for a linear story) and
        ``energy`` (dissipated hysteretic energy at the end, J), how far the run went
        into the nonlinear range.
    steps : int
        RK4 steps taken.
    wall_s : float
        Wall-clock time of the simulation (s).
    extra : dict
        Further histories (the RTHT actuator's ``x_d, x_c, x_p``; a yielding
        structure's story shears ``shear`` (N), shape (N, n), and the bilinear
        ``events`` located) and the uncontrolled run's peaks (with its ``ductility``
        and ``energy`` for a yielding structure).
    settings : dict
        The run's settings (`mrctl.Settings.to_dict`: every field by name, kept by
        `save`); empty for a result built by hand.
    """

    t: NDArray[np.float64]
    q: NDArray[np.float64]
    qd: NDArray[np.float64]
    acc: NDArray[np.float64]
    drift: NDArray[np.float64]
    force: NDArray[np.float64]
    force_physical: NDArray[np.float64]
    v: NDArray[np.float64]
    indices: dict[str, float]
    peaks: dict[str, NDArray[np.float64]]
    steps: int
    wall_s: float
    extra: dict[str, Any] = field(default_factory=dict)
    settings: dict[str, Any] = field(default_factory=dict)

    def summary(self) -> dict[str, Any]:
        """Indices, per-floor peaks, steps and wall time as plain Python values (JSON-able)."""
        return {
            **{k: float(v) for k, v in self.indices.items()},
            # A yielding structure's energy is the dissipated total at the end, not a peak;
            # a linear story's ductility (NaN) is None.
            **{"hysteretic_energy" if k == "energy" else f"peak_{k}":
               [None if k == "ductility" and x != x else x for x in np.asarray(v).tolist()]
               for k, v in self.peaks.items()},
            "steps": int(self.steps),
            "wall_s": float(self.wall_s),
        }

    def to_dataframe(self) -> pd.DataFrame:
        """The histories as a pandas DataFrame indexed by time ``t`` (s).

        Columns ``q_i``, ``qd_i``, ``acc_i``, ``drift_i`` per floor (m, m/s, m/s^2, m)
        and ``force_j``, ``force_physical_j`` (N), ``v_j`` (V or A) per damper, 1-based;
        the units are in ``df.attrs["units"]``.

        Examples
        --------
        >>> from mrctl import records, structures
        >>> from mrctl.closed_loop import simulate
        >>> from mrctl.dampers import presets
        >>> r = simulate(structures.presets.three_story(), [presets.rd1005()], "passive-on",
        ...              records.bundled("el-centro").scaled(0.4), s_l=7.25, s_f=60.0,
        ...              decimate=20)
        >>> df = r.to_dataframe()
        >>> list(df.columns[:3]), df.index.name
        (['q_1', 'q_2', 'q_3'], 't')
        """
        import pandas as pd

        units = {"q": "m", "qd": "m/s", "acc": "m/s2", "drift": "m", "force": "N",
                 "force_physical": "N", "v": "V"}
        cols: dict[str, NDArray[np.float64]] = {}
        for name in units:
            arr = np.asarray(getattr(self, name), dtype=float)
            for i in range(arr.shape[1]):
                cols[f"{name}_{i + 1}"] = arr[:, i]
        df = pd.DataFrame(cols, index=pd.Index(np.asarray(self.t, dtype=float), name="t"))
        df.attrs["units"] = {"t": "s", **units}
        return df

    def to_xarray(self) -> xr.Dataset:
        """The result as an `xarray.Dataset`: histories over ``(t, floor)`` and
        ``(t, damper)``, indices, peaks, units in each variable's ``attrs``
        (layout in `mrctl.io.result_file`)."""
        from ..io import result_to_xarray

        return result_to_xarray(self)

    def save(self, path: str | os.PathLike[str]) -> None:
        """Save to ``path`` (netCDF-4 with units, settings and the mrctl version);
        `mrctl.load` reads it back, arrays bit for bit (`mrctl.io`)."""
        from ..io import save

        save(self, path)

    def plot(self, ax: Any = None, hysteresis: bool = False, structure: Structure | None = None,
             s_l: float | None = None) -> Any:
        """First-floor drift (cm) and damper force (N) against time; with
        ``hysteresis`` also the loop of force against damper elongation (from
        ``structure``'s D_s, or the RTHT piston). Returns the axes
        (`mrctl.closed_loop.plot`; `~mrctl.closed_loop.plot.compare` draws several
        results as small multiples)."""
        from .plot import plot_result

        return plot_result(self, ax=ax, hysteresis_loop=hysteresis, structure=structure,
                           s_l=s_l)
