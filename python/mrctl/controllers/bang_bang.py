"""Decentralized bang-bang control (McClamroch & Gavin 1995, "Closed loop structural
control using electrorheological dampers", Proc. American Control Conf.: 4173-4177;
as applied to MR dampers by Jansen & Dyke 2000, J. Eng. Mech. 126(8): 795-803).

The Lyapunov function is the vibratory energy ``V = 1/2 q'^T M q' + 1/2 q^T K q``
(Jansen & Dyke's relative form, the default) or, as in McClamroch & Gavin, with the
absolute velocities ``q' + L_s xdot_g`` in the kinetic energy (``energy="absolute"``).
The damper forces enter ``dV/dt`` as ``-xdot^T f`` (``G_s = -D_s^T``), so

.. math::  v_i = V_{max} H(\\dot x_i f_i), \\qquad
           \\dot x_i = D_{s,i} (q' [+ L_s \\dot x_g]),

each damper switched on exactly when it dissipates: it needs only the velocity across
itself and its own force.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .. import _core
from ..exceptions import SettingError
from ..structures import Structure
from ._checks import period_or_none
from ._registry import register
from .base import Controller

__all__ = ["BangBang", "ENERGIES"]

#: The energy forms of the Lyapunov function.
ENERGIES = ("relative", "absolute")


class BangBang(Controller):
    """``v_i = V_max H(xdot_i f_i)``, run in Rust (``control/bang_bang.rs``).

    Parameters
    ----------
    structure : mrctl.structures.Structure
        The building (relative coordinates): its ``D_s`` and ``L_s``.
    energy : {"relative", "absolute"}
        Velocities relative to the ground (Jansen & Dyke 2000) or absolute
        (McClamroch & Gavin 1995) in the kinetic energy.
    period : float, optional
        Controller period (s); None samples every integration step.

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> c = BangBang(presets.three_story(), energy="absolute")
    >>> c.g.tolist(), c.requires
    ([1.0], ('force', 'qd', 'vg'))
    """

    name = "bang-bang"

    def __init__(self, structure: Structure, *, energy: str = "relative",
                 period: float | None = None) -> None:
        if energy not in ENERGIES:
            raise SettingError(f"argument `energy` = {energy!r}: expected one of "
                               f"{', '.join(ENERGIES)}", argument="energy")
        D_s = np.asarray(structure.D_s, float)
        self.energy = energy
        self.g = (D_s @ np.asarray(structure.L_s, float) if energy == "absolute"
                  else np.zeros(D_s.shape[0]))
        self.requires = ("force", "qd", "vg") if energy == "absolute" else ("force", "qd")
        self.period = period_or_none(period)
        self._law = _core.BangBang(D_s, self.g.tolist(), period=self.period)


@register("bang-bang")
def _bang_bang(structure: Any, dampers: Any, *, v_max: float = 5.0, period: float | None = None,
               energy: Any = "relative") -> BangBang:
    """Decentralized bang-bang (McClamroch & Gavin 1995). Option: ``energy``
    (``"relative"``, Jansen & Dyke 2000's choice, or ``"absolute"``)."""
    return BangBang(structure, energy=energy, period=period)
