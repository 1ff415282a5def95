r"""Skyhook (Karnopp, Crosby & Harwood 1974, "Vibration control using semi-active force
generators", J. Eng. Industry 96(2): 619-626) and groundhook (Valasek, Novak, Sika &
Vaculin 1997, "Extended ground-hook - new concept of semi-active control of truck's
suspension", Vehicle System Dynamics 27(5-6): 289-303) control of the suspension rig,
run in Rust (``crates/mr_core/src/suspension/skyhook.rs``, ``groundhook.rs``).

A hook damper joins one mass to the inertial frame: the body to "the sky" (skyhook,
for ride comfort) or the wheel to the ground (groundhook, for road holding). The
semiactive damper between body and wheel gives that force only while it dissipates,
i.e. while the hooked lever's velocity along the damper line :math:`v` and the damper's
elongation rate :math:`\dot x_p` have the same sign:

.. math::

    \text{on-off: } i = i_{max} H(v \dot x_p), \qquad
    \text{continuous: } f_d = c\, v\, H(v \dot x_p),\ i = \text{the damper's inverse at } f_d

(the classic :math:`\dot z_s(\dot z_s - \dot z_u) > 0` and
:math:`-\dot z_u(\dot z_s - \dot z_u) > 0`). On the rig the body is the upper lever,
:math:`v_b = \partial_{\alpha_2} L_f\,\omega_2`, the wheel the lower one,
:math:`v_w = \partial_{\alpha_1} L_f\,\omega_1`; the continuous current inverts
4.52-4.54 and is clipped to :math:`[0, i_{max}]`.

The gains are mrctl's choice (the seed has no hook law): `C_SKY`, `C_GROUND`.
"""

from __future__ import annotations

from .. import _core
from ..controllers._checks import positive as _positive
from ..controllers.base import Controller

__all__ = ["Skyhook", "Groundhook", "C_SKY", "C_GROUND", "PERIOD"]

#: Default continuous hook gains (N s/m), a design choice of mrctl (the seed has no hook
#: law): about ten times the preset damper's viscous coefficient at 0.5 A
#: (``c_mr1 0.5 + c_mr2``).
C_SKY = 400.0
C_GROUND = 400.0
#: Default sampling period (s).
PERIOD = 1e-3


class _Hook(Controller):
    requires = ("alpha_1", "omega_1", "alpha_2", "omega_2")
    _core_class: type

    def __init__(self, *, c: float | None = None, period: float = PERIOD) -> None:
        self.c = None if c is None else _positive("c", c)
        self.period = _positive("period", period)
        self.law = "on-off" if self.c is None else "continuous"
        self._law = self._core_class(c=self.c, period=self.period)


class Skyhook(_Hook):
    """Skyhook on the rig's body (upper lever).

    Parameters
    ----------
    c : float, optional
        Continuous law: the skyhook damping (N s/m, > 0); None: on-off
        (``i_max`` while the damper takes power from the body).
    period : float
        Sampling period (s, > 0).

    Examples
    --------
    >>> from mrctl.suspension import Skyhook, preset
    >>> import numpy as np
    >>> rig = preset()
    >>> t = np.arange(0.0, 2.0, 1e-3)
    >>> out = rig.simulate_wheel(t, 2 * np.pi * 1.6, controller=Skyhook())
    >>> sorted(set(np.round(out["i"], 12).tolist()))
    [0.0, 1.0]
    """

    name = "skyhook"
    _core_class = _core.Skyhook


class Groundhook(_Hook):
    """Groundhook on the rig's wheel (lower lever).

    Parameters
    ----------
    c : float, optional
        Continuous law: the groundhook damping (N s/m, > 0); None: on-off.
    period : float
        Sampling period (s, > 0).

    Examples
    --------
    >>> from mrctl.suspension import Groundhook
    >>> Groundhook(c=400.0).law
    'continuous'
    """

    name = "groundhook"
    _core_class = _core.Groundhook
