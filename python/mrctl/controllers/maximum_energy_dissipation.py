"""Maximum energy dissipation (Jansen & Dyke 2000, "Semiactive control strategies for MR
dampers: comparative study", J. Eng. Mech. 126(8): 795-803, after McClamroch & Gavin
1995).

The Lyapunov law whose Lyapunov function is the structure's relative vibratory energy
``V = 1/2 q'^T M q' + 1/2 q^T K q``: the dampers enter ``dV/dt`` through the power
``-xdot_i f_i``, so

.. math::  v_i = V_{max} H(\\dot x_i f_i), \\qquad \\dot x_i = D_{s,i} q',

each damper switched on exactly when it dissipates. It reads the velocity across the
damper (relative to the ground, never the ground's own) and its force. The decentralized
bang-bang law with the absolute energy is `mrctl.controllers.BangBang`.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .. import _core
from ..structures import Structure
from ._checks import period_or_none
from ._registry import register
from .base import Controller

__all__ = ["MaximumEnergyDissipation"]


class MaximumEnergyDissipation(Controller):
    """``v_i = V_max H(xdot_i f_i)``, ``xdot_i = D_s,i q'``, run in Rust
    (``control/maximum_energy_dissipation.rs``).

    Parameters
    ----------
    structure : mrctl.structures.Structure
        The building: its ``D_s``.
    period : float, optional
        Controller period (s); None samples every integration step.

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> c = MaximumEnergyDissipation(presets.three_story(), period=1e-3)
    >>> c.name, c.requires
    ('maximum-energy-dissipation', ('force', 'qd'))
    """

    name = "maximum-energy-dissipation"
    requires = ("force", "qd")

    def __init__(self, structure: Structure, *, period: float | None = None) -> None:
        self.D_s = np.asarray(structure.D_s, float)
        self.period = period_or_none(period)
        self._law = _core.MaximumEnergyDissipation(self.D_s, period=self.period)


@register("maximum-energy-dissipation")
def _maximum_energy_dissipation(structure: Any, dampers: Any, *, v_max: float = 5.0,
                                period: float | None = None) -> MaximumEnergyDissipation:
    """Maximum energy dissipation (Jansen & Dyke 2000): each damper on while it
    dissipates the relative vibratory energy. No options."""
    return MaximumEnergyDissipation(structure, period=period)
