r"""`SuspensionBackstepping`: the backstepping controller of the suspension rig (seed
5.4.1, 5.50-5.62), run in Rust (``crates/mr_core/src/suspension/backstepping.rs``).

In :math:`z_1 = \alpha_2 - \alpha_{2,eq}`, :math:`z_2 = \omega_2` the upper lever obeys
:math:`\dot z_2 = f + g f_{mr}` with :math:`f = J_2^{-1}(M_{21}+M_{22}+M_{s2})` and
:math:`g` the damper's arm over :math:`J_2` (5.55-5.56); the desired force

.. math::

    f_{mr} = -\frac{(\alpha_2 - \alpha_{2,eq})(1 + h_1 h_2) + (h_1 + h_2)\omega_2 + f}{g}
    \qquad (5.60)

gives :math:`\dot V = -h_1 e_1^2 - h_2 e_2^2` (5.61), i.e. the target body motion
:math:`\ddot z_1 = -(1 + h_1 h_2) z_1 - (h_1 + h_2)\dot z_1`. The current is the
inverse of 4.52-4.54 (SPEC-NOTES 8, the corrected 5.62), clipped to :math:`[0, i_{max}]`
(the rig's 1 A, `I_MAX`): 0 where the demand is not dissipative.

The seed gives no gains for the rig. The defaults `H1`, `H2` put the target at
:math:`\sqrt{1 + h_1 h_2}` rad/s with :math:`h_1 + h_2` of damping, chosen so that the
1.6 Hz resonance of the body is reduced (tests/test_suspension_backstepping.py).
"""

from __future__ import annotations

import numpy as np

from .. import _core
from ..controllers._checks import positive as _positive
from ..controllers.base import Controller
from ..exceptions import ParameterError

__all__ = ["SuspensionBackstepping", "H1", "H2", "I_MAX", "PERIOD"]

#: Default gains (1/s): the seed gives none for the rig.
H1 = 1.0
H2 = 20.0
#: Current limit of the rig's RD-1097-01 (A): "up to 100 N at a current of 1 A" (4.4).
I_MAX = 1.0
#: Default sampling period (s).
PERIOD = 1e-3


class SuspensionBackstepping(Controller):
    """Backstepping 5.60 for the rig's upper lever, the current from 4.52-4.54 inverted.

    Parameters
    ----------
    h1, h2 : float
        Gains (1/s, > 0); default `H1`, `H2`.
    alpha_eq : float, optional
        Equilibrium angle of the upper lever (rad); default the rig's static equilibrium
        (0.553 rad for the preset; the seed's 0.55 rad).
    period : float
        Sampling period (s, > 0): a multiple of the simulation's sample interval; the
        current is held in between.
    eps : float
        Guard on the arm ``|g|`` (1/(kg m)): ``f_mr = 0`` below it.

    Examples
    --------
    >>> from mrctl.suspension import SuspensionBackstepping, preset
    >>> import numpy as np
    >>> rig, ctl = preset(), SuspensionBackstepping()
    >>> t = np.arange(0.0, 2.0, 1e-3)
    >>> out = rig.simulate_wheel(t, 2 * np.pi * 1.6, controller=ctl)
    >>> bool(0.0 <= out["i"].min() and out["i"].max() <= 1.0)
    True
    """

    name = "suspension-backstepping"
    requires = ("alpha_1", "omega_1", "alpha_2", "omega_2")

    def __init__(self, *, h1: float = H1, h2: float = H2, alpha_eq: float | None = None,
                 period: float = PERIOD, eps: float = 1e-9) -> None:
        self.h1 = _positive("h1", h1)
        self.h2 = _positive("h2", h2)
        self.period = _positive("period", period)
        self.eps = _positive("eps", eps)
        if alpha_eq is not None:
            alpha_eq = float(alpha_eq)
            if not np.isfinite(alpha_eq):
                raise ParameterError(f"argument `alpha_eq` = {alpha_eq!r}: must be finite",
                                     argument="alpha_eq")
        self.alpha_eq = alpha_eq
        self._law = _core.SuspensionBackstepping(h_1=self.h1, h_2=self.h2, period=self.period,
                                                 eps=self.eps, alpha_eq=alpha_eq)
