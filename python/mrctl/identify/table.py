"""Table 3.1-style comparison of fitted models and their hysteresis loops.

`compare` evaluates every fitted model on training and validation tests with the
error norms E_t, E_x, E_xdot (3.3-3.7). E_x and E_xdot weight the error by |xdot| and
|xddot| without normalization, so their values depend on the length unit; by default
they are computed in the seed's cm and s (the seed's E_xdot / E_t ratio of 12-20 shows
it used them; docs/seed-readings.md #22), ``units="SI"`` gives m and s. E_t does not
depend on the units. `format_table` prints the table;
`plot_loops` draws the force-displacement and force-velocity loops of a test
against each model's prediction (the seed's Figures 3.3-3.5).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    from matplotlib.figure import Figure

from ..metrics import ErrorNorms, error_norms
from .data import DamperTest

__all__ = ["Row", "compare", "format_table", "plot_loops", "norms_in", "UNITS"]

Predictor = Callable[[DamperTest], NDArray[np.float64]]


@dataclass
class Row:
    """One model's mean norms on the training and on the validation tests."""

    model: str
    train: list[ErrorNorms]
    validation: list[ErrorNorms]
    units: str = "cm-s"

    @staticmethod
    def _mean(norms: Sequence[ErrorNorms], key: str) -> float:
        return float(np.mean([getattr(e, key) for e in norms])) if norms else float("nan")

    def mean(self, which: str, key: str) -> float:
        """Mean of ``key`` (``E_t``, ``E_x``, ``E_xdot``) over ``train`` or ``validation``."""
        return self._mean(getattr(self, which), key)

    def as_dict(self) -> dict[str, float | str]:
        out: dict[str, float | str] = {"model": self.model}
        for which in ("train", "validation"):
            for key in ("E_t", "E_x", "E_xdot"):
                out[f"{which}_{key}"] = self.mean(which, key)
        return out


#: Length units of E_x, E_xdot: the factor from m.
UNITS = {"cm-s": 100.0, "SI": 1.0}


def _length_factor(units: str) -> float:
    from ..exceptions import ParameterError

    try:
        return UNITS[units]
    except KeyError:
        raise ParameterError(f"argument `units` = {units!r}: expected 'cm-s' (the seed's) "
                             "or 'SI'", argument="units") from None


def norms_in(test: DamperTest, f_pred: NDArray[np.float64], units: str = "cm-s",
             transient: float = 0.0) -> ErrorNorms:
    """E_t, E_x, E_xdot (3.3-3.7) of a prediction on ``test`` in ``units`` ("cm-s", the
    seed's, or "SI"); E_t is the same in both."""
    k = _length_factor(units)
    m = test.t >= test.t[0] + transient
    return error_norms(test.t[m], test.f[m], np.asarray(f_pred)[m], k * test.x[m],
                       k * test.xdot[m])


def _norms(predict: Predictor, tests: Sequence[DamperTest], transient: float,
           units: str) -> list[ErrorNorms]:
    return [norms_in(d, predict(d), units, transient) for d in tests]


def compare(predictors: Mapping[str, Predictor], train: Sequence[DamperTest],
            validation: Sequence[DamperTest], transient: float = 0.0,
            units: str = "cm-s") -> list[Row]:
    """Norms of each model (name -> function of a test giving the predicted force),
    sorted by validation E_t; E_x, E_xdot in ``units`` ("cm-s", the seed's, or "SI")."""
    _length_factor(units)
    rows = [Row(name, _norms(p, train, transient, units),
                _norms(p, validation, transient, units), units)
            for name, p in predictors.items()]
    return sorted(rows, key=lambda r: (r.mean("validation", "E_t")
                                       if r.validation else r.mean("train", "E_t")))


def format_table(rows: Sequence[Row], title: str = "Table 3.1 (recomputed)") -> str:
    """The rows as a text table: mean E_t, E_x, E_xdot on training and validation."""
    head = (f"{'model':<18} {'E_t':>8} {'E_x':>8} {'E_xdot':>8}   {'E_t':>8} {'E_x':>8} "
            f"{'E_xdot':>8}")
    lines = [title, f"{'':<18} {'--- training ---':^26}   {'--- validation ---':^26}", head]
    for r in rows:
        vals = [r.mean(w, k) for w in ("train", "validation") for k in ("E_t", "E_x", "E_xdot")]
        lines.append(f"{r.model:<18} " + " ".join(f"{v:8.4f}" for v in vals[:3]) + "   "
                     + " ".join(f"{v:8.4f}" for v in vals[3:]))
    units = rows[0].units if rows else "cm-s"
    if units == "SI":
        lines.append("SI units: E_x weighs the error by |xdot| in m/s, E_xdot by |xddot| in "
                     "m/s2 (3.5-3.6)")
    else:
        lines.append("The seed's units (cm, s): E_x weighs the error by |xdot| in cm/s, "
                     "E_xdot by |xddot| in cm/s2 (3.5-3.6); E_t is unit-free")
    return "\n".join(lines)


def plot_loops(test: DamperTest, predictions: Mapping[str, NDArray[np.float64]],
               path: str | Path | None = None, transient: float = 0.0) -> Figure:
    """Force-displacement and force-velocity loops of ``test`` and of each prediction.

    Returns the matplotlib figure; saves it to ``path`` if given (Agg backend).
    """
    import matplotlib

    if path is not None:
        matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    m = test.t >= test.t[0] + transient
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    a1.plot(1e3 * test.x[m], test.f[m], "k", lw=1.5, label="data")
    a2.plot(1e3 * test.xdot[m], test.f[m], "k", lw=1.5, label="data")
    for name, f in predictions.items():
        a1.plot(1e3 * test.x[m], f[m], lw=1, label=name)
        a2.plot(1e3 * test.xdot[m], f[m], lw=1, label=name)
    a1.set_xlabel("displacement (mm)")
    a2.set_xlabel("velocity (mm/s)")
    for a in (a1, a2):
        a.set_ylabel("force (N)")
        a.grid(True, alpha=0.3)
    a2.legend(fontsize=8)
    fig.suptitle(test.name)
    fig.tight_layout()
    if path is not None:
        fig.savefig(path, dpi=120)
    return fig
