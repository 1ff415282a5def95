"""Velocity-dependent friction of a sliding base isolator (seed 4.3)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import finite_array
from ..exceptions import ParameterError
from ._checks import is_integer

__all__ = ["FrictionIsolator"]


@dataclass(frozen=True)
class FrictionIsolator:
    r"""Sliding friction isolator with a velocity-dependent coefficient (4.3).

    .. math::

        \Phi = -\operatorname{sgn}(\dot y_a - \dot x_g)
               \left[\mu_{max} - \Delta\mu\, e^{-\nu |\dot y_a - \dot x_g|}\right] Q

    is the force on the base (it enters 4.2 as ``+Phi``); ``y_a' - x_g'`` is the
    sliding velocity of the base relative to the ground. The friction coefficient
    rises from ``mu_max - delta_mu`` at rest to ``mu_max`` at high speed
    (Constantinou, Mokha & Reinhorn 1990, J. Struct. Eng. 116(2):455-474). Its
    resisting force (the `mrctl.dampers` convention) is ``-Phi``: the isolator
    enters the structure like a damper spanning ``location`` (``G_s`` column
    ``-D_s^T``).

    Parameters
    ----------
    mu_max : float
        Friction coefficient at high sliding velocity, > 0.
    delta_mu : float
        ``mu_max`` minus the coefficient at low velocity, ``0 <= delta_mu <= mu_max``.
    nu : float
        Rate of the transition (s/m), >= 0.
    Q : float
        Normal force (N), > 0: ``g`` times the supported mass (SPEC-NOTES 4).
    location : (int, int)
        Floor pair it spans, as for dampers (`Structure`); ``(0, 1)`` is ground-base.

    Examples
    --------
    >>> iso = FrictionIsolator(mu_max=0.185, delta_mu=0.09, nu=2.0, Q=1000.0)
    >>> iso.force([0.0, 1e-9, -1.0]).round(3)
    array([  0.  , -95.  , 172.82])
    """

    mu_max: float
    delta_mu: float
    nu: float
    Q: float
    location: tuple[int, int] = (0, 1)

    def __post_init__(self) -> None:
        for name in ("mu_max", "delta_mu", "nu", "Q"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float, np.floating)) \
                    or not np.isfinite(v):
                raise ParameterError(f"FrictionIsolator: `{name}` = {v!r} must be a finite "
                                     "number", argument=name)
        if self.mu_max <= 0:
            raise ParameterError(f"FrictionIsolator: `mu_max` = {self.mu_max} must be > 0",
                                 argument="mu_max")
        if not 0 <= self.delta_mu <= self.mu_max:
            raise ParameterError(f"FrictionIsolator: `delta_mu` = {self.delta_mu} must be "
                                 "in [0, mu_max]", argument="delta_mu")
        if self.nu < 0:
            raise ParameterError(f"FrictionIsolator: `nu` = {self.nu} must be >= 0",
                                 argument="nu")
        if self.Q <= 0:
            raise ParameterError(f"FrictionIsolator: `Q` = {self.Q} must be > 0",
                                 argument="Q")
        if not np.isfinite(self.mu_max * self.Q):  # the largest force, mu_max Q
            raise ParameterError(f"FrictionIsolator: `Q` = {self.Q}: the largest force "
                                 f"mu_max Q overflows", argument="Q")
        loc = tuple(self.location)
        if len(loc) != 2 or not all(is_integer(i) and i >= 0 for i in loc) or loc[0] == loc[1]:
            raise ParameterError(f"FrictionIsolator: `location` = {self.location!r} must "
                                 "be two distinct floor numbers", argument="location")
        object.__setattr__(self, "location", (int(loc[0]), int(loc[1])))

    def coefficient(self, sliding_velocity: ArrayLike) -> NDArray[np.float64]:
        """Friction coefficient ``mu_max - delta_mu exp(-nu |v|)`` at a sliding velocity."""
        v = finite_array("sliding_velocity", sliding_velocity)
        return self.mu_max - self.delta_mu * np.exp(-self.nu * np.abs(v))

    def force(self, sliding_velocity: ArrayLike) -> NDArray[np.float64]:
        """Force ``Phi`` on the base (N) of 4.3 at sliding velocity ``y_a' - x_g'`` (m/s).

        ``sgn(0) = 0``: at rest the force is left to the caller (stick phase).
        """
        v = finite_array("sliding_velocity", sliding_velocity)
        return 0.0 - np.sign(v) * self.coefficient(v) * self.Q
