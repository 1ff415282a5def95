"""Clipped-optimal control (Dyke, Spencer, Sain & Carlson 1996, Smart Mater. Struct.
5: 565-575; seed 2.3.1 and 5.48) and its modified form (Yoshida & Dyke 2004, J. Eng.
Mech. 130(4): 386-392).

An H2/LQG nominal controller (`mrctl.controllers.lqg`: Kalman filter on the measured
absolute floor accelerations and damper forces, LQR gain on the story drifts) gives
the desired forces ``f_c``; each damper's command is

- clipped-optimal: ``v = V_max H((f_c - f) f)`` (5.48);
- modified clipped-optimal: ``v = V_max min(|f_c| / f_max, 1) H((f_c - f) f)``, the
  command proportional to the demand in the active region, ``f_max`` the damper's
  force capacity (`mrctl.controllers.capacity.bouc_wen_capacity` by default).

Both run in Rust as a `LinearFeedback` (the compensator discretized at the controller
period).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from ..exceptions import ParameterError
from ..structures import Structure
from ._registry import register
from .capacity import XDOT_REF, bouc_wen_capacity
from .linear_feedback import LinearFeedback
from .lqg import LqgDesign, lqg_design

__all__ = ["ClippedOptimal", "DEFAULT_PERIOD"]

#: Default controller period (s): 1 kHz sampling.
DEFAULT_PERIOD = 1e-3


class ClippedOptimal(LinearFeedback):
    """Clipped-optimal (or modified clipped-optimal) control of ``structure``.

    Parameters
    ----------
    structure : mrctl.structures.Structure
        The building the LQG compensator is designed for (relative coordinates).
    period : float
        Controller period (s); the compensator is discretized at it.
    modified : bool
        Use the modified clipped law (Yoshida & Dyke 2004) with ``f_max``.
    f_max : float or sequence, optional
        Force capacity per damper (N, as applied to the structure); required when
        ``modified``.
    q_drift, q_disp, r, Q, R, gamma
        LQG weights, see `mrctl.controllers.lqg.lqg_design` (defaults: ``q_drift = 1``
        on the squared story shears, ``r = 1`` on the squared damper forces,
        ``gamma = 25``).

    Attributes
    ----------
    design : mrctl.controllers.lqg.LqgDesign
        The compensator and its gains.

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> c = ClippedOptimal(presets.three_story())
    >>> c.name, c.requires, c.design.K.shape
    ('clipped-optimal', ('acc', 'force'), (1, 6))
    """

    def __init__(self, structure: Structure, *, period: float = DEFAULT_PERIOD,
                 modified: bool = False, f_max: float | Sequence[float] | None = None,
                 q_drift: float = 1.0, q_disp: float = 0.0, r: float = 1.0,
                 Q: Any = None, R: Any = None, gamma: float = 25.0) -> None:
        design = lqg_design(structure, period, q_drift=q_drift, q_disp=q_disp, r=r, Q=Q,
                            R=R, gamma=gamma)
        super().__init__(design.outputs, design.A, design.B, design.C, design.D,
                         law="modified-clipped" if modified else "clipped", period=period,
                         f_max=f_max,
                         name="modified-clipped-optimal" if modified else "clipped-optimal")
        self.design: LqgDesign = design


def _f_max(dampers: Sequence[Any], v_max: float, f_max: Any, s_f: float,
           xdot_ref: float) -> Any:
    if f_max is not None:
        return f_max
    try:
        return [bouc_wen_capacity(d, v_max, xdot_ref=xdot_ref, s_f=s_f) for d in dampers]
    except ParameterError as e:
        raise ParameterError(f"modified-clipped-optimal: {e}", argument="f_max") from None


@register("clipped-optimal")
def _clipped_optimal(structure: Any, dampers: Any, *, v_max: float = 5.0,
                     period: float | None = None, q_drift: Any = 1.0, q_disp: Any = 0.0,
                     r: Any = 1.0, Q: Any = None, R: Any = None,
                     gamma: Any = 25.0) -> ClippedOptimal:
    """Clipped-optimal control: LQG (`lqg_design`) + ``v = V_max H((f_c - f) f)``.

    Options: ``q_drift`` (1), ``q_disp`` (0), ``r`` (1), ``Q``, ``R``, ``gamma`` (25);
    ``period`` defaults to 1 ms.
    """
    return ClippedOptimal(structure, period=DEFAULT_PERIOD if period is None else period,
                          q_drift=q_drift, q_disp=q_disp, r=r, Q=Q, R=R, gamma=gamma)


@register("modified-clipped-optimal")
def _modified_clipped_optimal(structure: Any, dampers: Any, *, v_max: float = 5.0,
                              period: float | None = None, f_max: Any = None, s_f: Any = 1.0,
                              xdot_ref: Any = XDOT_REF, q_drift: Any = 1.0, q_disp: Any = 0.0,
                              r: Any = 1.0, Q: Any = None, R: Any = None,
                              gamma: Any = 25.0) -> ClippedOptimal:
    """Modified clipped-optimal control (Yoshida & Dyke 2004).

    Options as ``clipped-optimal``, plus ``f_max`` (N, applied; default the Bouc-Wen
    capacity at ``v_max`` and ``xdot_ref`` = 5 cm/s times ``s_f``, the RTHT force
    scale, default 1).
    """
    return ClippedOptimal(structure, period=DEFAULT_PERIOD if period is None else period,
                          modified=True,
                          f_max=_f_max(dampers, v_max, f_max, s_f, xdot_ref),
                          q_drift=q_drift, q_disp=q_disp, r=r, Q=Q, R=R, gamma=gamma)

