"""State laws fed by a Kalman estimate, as a real installation runs them (issue 12).

The laws that need the structure's state ``z = [q; q']`` (`Lyapunov`, `BangBang`,
`MaximumEnergyDissipation`, `ModulatedHomogeneousFriction`, `SlidingMode`,
`Backstepping`, `AdaptiveBackstepping`) read it directly in the loop by default; a
building has no sensor of every floor's displacement and velocity. `Estimated` runs the
law on the estimate ``zhat`` of a discrete Kalman filter over the sensors it has
(floor accelerations, damper strokes, the measured damper forces; see
`mrctl.controllers.kalman`):

.. math::

    \\hat z_k = \\bar z_k + L (y_k - C_m \\bar z_k - D_m f_k), \\qquad
    \\bar z_{k+1} = \\Phi \\hat z_k + \\Gamma f_k,

and at every sample hands the inner law the measurements with ``q, q'`` replaced by
``zhat`` (every other channel, e.g. the damper forces, as measured). Run in Rust
(``control/estimated.rs``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from .. import _core
from ..exceptions import ParameterError, SettingError
from ..structures import Structure
from ._checks import positive
from ._registry import make, register
from .base import Controller
from .kalman import KalmanDesign, estimator_matrices, kalman_design

__all__ = ["Estimated", "STATE_LAWS", "DEFAULT_PERIOD"]

#: Default period (s): 1 kHz.
DEFAULT_PERIOD = 1e-3

#: The ``--controller`` names of the laws an estimator can feed.
STATE_LAWS = ("lyapunov", "bang-bang", "maximum-energy-dissipation",
              "modulated-homogeneous-friction", "sliding-mode", "backstepping",
              "adaptive-backstepping")


class Estimated(Controller):
    """The state law ``inner`` sampled on the Kalman estimate of ``q, q'``.

    Parameters
    ----------
    structure : mrctl.structures.Structure
        The building the filter models (relative coordinates).
    inner : mrctl.controllers.Controller
        A state law (see the module docstring) with ``period`` equal to ``period``.
    period : float
        Sampling period of the filter and the law (s, > 0).
    sensors, noise, S_ag, gamma
        The filter (`mrctl.controllers.kalman.kalman_design`; default every floor's
        absolute acceleration, ``S_ag / V = 25``). The damper forces are measured.

    Attributes
    ----------
    kalman : mrctl.controllers.kalman.KalmanDesign
        The filter: gain, Riccati solution, poles.
    outputs : list of (str, int)
        The loop channels the filter reads.

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> from mrctl.controllers import Lyapunov
    >>> b = presets.three_story()
    >>> c = Estimated(b, Lyapunov(b, period=1e-3), period=1e-3)
    >>> c.name, c.outputs[:2], c.requires
    ('estimated-lyapunov', [('acc', 0), ('acc', 1)], ('acc', 'force'))
    >>> bool(abs(c.kalman.poles).max() < 1)
    True
    """

    def __init__(self, structure: Structure, inner: Controller, *,
                 period: float = DEFAULT_PERIOD,
                 sensors: Sequence[tuple[str, int]] | None = None,
                 noise: float | Sequence[float] | Mapping[str, float] | None = None,
                 S_ag: float = 1.0, gamma: float = 25.0) -> None:
        if not isinstance(inner, Controller) or getattr(inner, "_law", None) is None:
            raise ParameterError("argument `inner` must be a state controller of "
                                 "mrctl.controllers", argument="inner")
        period = positive("period", period)
        if inner.period is None or abs(inner.period - period) > 1e-9 * period:
            raise SettingError(f"argument `inner` has period {inner.period!r}: the law must "
                               f"be sampled at the estimator's period {period!r}",
                               argument="period")
        self.kalman: KalmanDesign = kalman_design(structure, period, sensors=sensors,
                                                  noise=noise, S_ag=S_ag, gamma=gamma,
                                                  force="measured")
        A, B, C, D, outs = estimator_matrices(self.kalman)
        self.A, self.B, self.C, self.D = A, B, C, D
        self.outputs = outs
        self.inner = inner
        self.period = period
        self.name = f"estimated-{inner.name}"
        kinds = {k for k, _ in outs} | (set(inner.requires) - {"q", "qd"})
        self.requires = tuple(sorted(kinds))
        self._law = _core.Estimated(outs, A, B, C, D, inner._law, period=period)


@register("estimated")
def _estimated(structure: Any, dampers: Any, *, v_max: float = 5.0, period: float | None = None,
               inner: Any = "lyapunov", inner_options: Any = None, sensors: Any = None,
               noise: Any = None, S_ag: Any = 1.0, gamma: Any = 25.0) -> Estimated:
    """A state law on a Kalman estimate. Options: ``inner`` (one of
    `STATE_LAWS`, default ``"lyapunov"``), ``inner_options`` (its own options),
    ``sensors`` (default every floor's acceleration), ``noise``, ``S_ag``, ``gamma``;
    the period defaults to 1 ms."""
    if inner not in STATE_LAWS:
        raise ParameterError(f"argument `inner` = {inner!r}: expected one of "
                             f"{', '.join(STATE_LAWS)}", argument="inner")
    period = DEFAULT_PERIOD if period is None else period
    law = make(inner, structure, dampers, v_max=v_max, period=period,
               **dict(inner_options or {}))
    return Estimated(structure, law, period=period, sensors=sensors, noise=noise, S_ag=S_ag,
                     gamma=gamma)
