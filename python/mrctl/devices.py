"""Devices of the closed loop that are not MR dampers, usable wherever a damper is.

* `IdealActuator`: a force-commanded actuator (optional force limit and first-order
  lag), so that a semiactive result can be compared with an ideal active controller on
  the same structure (e.g. an LQR gain through `mrctl.controllers.LinearFeedback` with
  ``law="direct"``): its command is the force (N) and the loop clips it to
  ``[-f_max, f_max]`` (an MR damper's to ``[0, v_max]``).
* `ExternalForce`: an external device slot for caller-driven stepping
  (`mrctl.ClosedLoop`): its force comes from the caller each controller period (a
  physical damper in real-time hybrid testing, another simulator), and the caller
  reads what the device sees (``x_p``, ``xdot_p``) and its command (``v``).

Both use the dampers' sign convention: the force resists a positive elongation, and
the structure receives ``G_s S_F f`` (4.15).
"""

from __future__ import annotations

import math

from . import _core
from .dampers import Damper

__all__ = ["IdealActuator", "ExternalForce"]


class IdealActuator(Damper):
    r"""An ideal force actuator: the command ``v`` is the desired force (N).

    .. math::

        \dot f = (\mathrm{sat}(v) - f) / \tau \quad (\tau > 0), \qquad
        f = \mathrm{sat}(v) \quad (\tau = 0), \qquad
        \mathrm{sat}(v) = \min(\max(v, -f_{max}), f_{max})

    Parameters
    ----------
    f_max : float
        Force limit (N, > 0); infinity (default) for none.
    tau : float
        Time constant of the first-order lag (s, >= 0); 0 (default) for none.

    Examples
    --------
    >>> from mrctl.devices import IdealActuator
    >>> a = IdealActuator(f_max=1e3)
    >>> a.force([0.0], 0.0, 0.0, 2.5e3), a.command
    (1000.0, 'force')
    """

    _core_class = _core.IdealActuator
    command = "force"

    def __init__(self, f_max: float = math.inf, tau: float = 0.0) -> None:
        super().__init__(f_max=f_max, tau=tau)


class ExternalForce(Damper):
    """An external device slot: its force (N, physical scale) is given by the caller of
    `mrctl.ClosedLoop` each controller period and held over it.

    In `mrctl.simulate` (no caller) its force stays 0.

    Examples
    --------
    >>> from mrctl.devices import ExternalForce
    >>> ExternalForce().force([], 0.0, 0.0, 12.5)
    12.5
    """

    _core_class = _core.ExternalForce
    command = "external"

    def __init__(self) -> None:
        super().__init__()
