"""Sliding friction isolator (seed 4.3) as a passive device of the closed loop."""

from __future__ import annotations

from typing import Any

from .. import _core
from ._base import Damper

__all__ = ["FrictionIsolator"]


class FrictionIsolator(Damper):
    r"""Friction isolator with a velocity-dependent coefficient (4.3), a passive device.

    .. math::

        f = \operatorname{sgn}_s(\dot x)\left[\mu_{max} - \Delta\mu\,
            e^{-\nu|\dot x|}\right] Q, \qquad
        \operatorname{sgn}_s(a) = \tanh(a / v_s)\ (v_s > 0), \quad
        \operatorname{sgn}(a)\ (v_s = 0)

    is its resisting force (the `mrctl.dampers` convention; the seed's ``Phi`` on the
    base is ``-f``), ``xdot`` the sliding velocity ``y_a' - x_g'`` when it spans the
    ground and the base. It ignores the command. Constantinou, Mokha & Reinhorn
    (1990), J. Struct. Eng. 116(2):455-474. `mrctl.structures.FrictionIsolator` holds
    the same formula (exact signum) for analysis; `from_isolator` converts it.

    ``v_s > 0`` regularizes the signum (Andersson, Soderberg & Bjorklund 2007, Tribol.
    Int. 40(4)): a fixed-step integrator otherwise chatters in the stick phase. The
    slope at rest is ``(mu_max - delta_mu) Q / v_s`` (N s/m); with RK4 step ``h`` on a
    mass ``m`` keep ``h (mu_max - delta_mu) Q / (m v_s)`` below about 2.78. No state.

    Parameters
    ----------
    mu_max : float
        Friction coefficient at high sliding velocity, > 0.
    delta_mu : float
        ``mu_max`` minus the coefficient at rest, ``0 <= delta_mu <= mu_max``.
    nu : float
        Rate of the transition (s/m), >= 0.
    Q : float
        Normal force (N), > 0 (``g`` times the supported mass, SPEC-NOTES 4).
    v_s : float
        Regularization velocity (m/s), >= 0; 0 for the exact signum.

    Examples
    --------
    >>> iso = FrictionIsolator(mu_max=0.185, delta_mu=0.09, nu=2.0, Q=1000.0)
    >>> round(iso.force([], 0.0, 1e-9, 0.0), 6), round(iso.force([], 0.0, -1.0, 5.0), 2)
    (95.0, -172.82)
    """

    _core_class = _core.FrictionIsolator
    command = "none"

    def __init__(self, mu_max: float, delta_mu: float, nu: float, Q: float,
                 v_s: float = 0.0) -> None:
        super().__init__(mu_max=mu_max, delta_mu=delta_mu, nu=nu, Q=Q, v_s=v_s)

    @classmethod
    def from_isolator(cls, isolator: Any, v_s: float = 0.0) -> FrictionIsolator:
        """The device of a `mrctl.structures.FrictionIsolator` with regularization ``v_s``."""
        return cls(mu_max=isolator.mu_max, delta_mu=isolator.delta_mu, nu=isolator.nu,
                   Q=isolator.Q, v_s=v_s)
