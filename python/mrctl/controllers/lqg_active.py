"""The ideal active LQG controller: the nominal controller of clipped-optimal control
(`mrctl.controllers.lqg`) commanding an ideal force actuator instead of an MR damper,
the reference semiactive laws are compared with (Dyke et al. 1996; Jansen & Dyke 2000).

The command is the desired force itself, ``f_c = -K zhat`` (N, as applied to the
structure); the Kalman filter runs on the sensors (every floor's absolute acceleration
by default) with the controller's own forces as the known input
(``force="commanded"`` of `mrctl.controllers.kalman`): an ideal actuator applies what
it is told, so no force sensor is needed. The weights default to clipped-optimal's, so
the two share ``K``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from ..exceptions import SettingError
from ..structures import Structure
from ._registry import register
from .linear_feedback import LinearFeedback
from .lqg import LqgDesign, lqg_design

__all__ = ["LqgActive", "DEFAULT_PERIOD"]

#: Default controller period (s): 1 kHz, as clipped-optimal.
DEFAULT_PERIOD = 1e-3


class LqgActive(LinearFeedback):
    """``f_c = -K zhat`` commanded to an ideal actuator (law ``"direct"``).

    Parameters
    ----------
    structure : mrctl.structures.Structure
        The building (relative coordinates).
    period : float
        Controller period (s).
    sensors, noise, S_ag, gamma
        The Kalman filter (`mrctl.controllers.kalman.kalman_design`).
    q_drift, q_disp, r, Q, R, N, regulator
        The regulator (`mrctl.controllers.lqg.lqr_design`).

    Attributes
    ----------
    design : mrctl.controllers.lqg.LqgDesign
        The compensator with its gains, Riccati solutions and poles.

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> c = LqgActive(presets.three_story())
    >>> c.name, c.law, c.outputs
    ('lqg-active', 'direct', [('acc', 0), ('acc', 1), ('acc', 2)])
    """

    def __init__(self, structure: Structure, *, period: float = DEFAULT_PERIOD,
                 sensors: Sequence[tuple[str, int]] | None = None, noise: Any = None,
                 S_ag: float = 1.0, gamma: float = 25.0, q_drift: float = 1.0,
                 q_disp: float = 0.0, r: float = 1.0, Q: Any = None, R: Any = None,
                 N: Any = None, regulator: str = "continuous") -> None:
        design = lqg_design(structure, period, q_drift=q_drift, q_disp=q_disp, r=r, Q=Q,
                            R=R, N=N, regulator=regulator, sensors=sensors, noise=noise,
                            S_ag=S_ag, gamma=gamma, force="commanded")
        super().__init__(design.outputs, design.A, design.B, design.C, design.D,
                         law="direct", period=period, name="lqg-active")
        self.design: LqgDesign = design


@register("lqg-active")
def _lqg_active(structure: Any, dampers: Any, *, v_max: float = 5.0, period: float | None = None,
                sensors: Any = None, noise: Any = None, S_ag: Any = 1.0, gamma: Any = 25.0,
                q_drift: Any = 1.0, q_disp: Any = 0.0, r: Any = 1.0, Q: Any = None, R: Any = None,
                N: Any = None, regulator: Any = "continuous") -> LqgActive:
    """The ideal active LQG (for `mrctl.devices.IdealActuator` devices; the command is
    the force, N). Options as `LqgActive`; the weights default to clipped-optimal's, the
    period to 1 ms.

    Raises
    ------
    SettingError
        If a device is not an `mrctl.devices.IdealActuator` (the command is a force).
    """
    from ..devices import IdealActuator  # the devices module imports the dampers

    if dampers is not None and not all(isinstance(d, IdealActuator) for d in dampers):
        raise SettingError("controller 'lqg-active' commands forces: its devices must be "
                           "mrctl.devices.IdealActuator", argument="dampers")
    return LqgActive(structure, period=DEFAULT_PERIOD if period is None else period,
                     sensors=sensors, noise=noise, S_ag=S_ag, gamma=gamma, q_drift=q_drift,
                     q_disp=q_disp, r=r, Q=Q, R=R, N=N, regulator=regulator)
