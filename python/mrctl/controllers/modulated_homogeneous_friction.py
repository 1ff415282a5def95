"""Modulated homogeneous friction (Inaudi 1997, "Modulated homogeneous friction: a
semi-active damping strategy", Earthquake Eng. Struct. Dyn. 26(3): 361-376; as applied
to MR dampers by Jansen & Dyke 2000, J. Eng. Mech. 126(8): 795-803).

Each damper is a friction device whose normal force follows the amplitude of its own
deformation ``Delta_i = D_s,i q``: with ``P[Delta_i]`` the deformation at the most recent
local extreme (the last zero of ``Delta_i'``),

.. math::  f_i^* = g_n |P[\\Delta_i(t)]|, \\qquad v_i = V_{max} H(f_i^* - |f_i|),

the damper on while its force is below the friction level, off above it. It reads the
damper's deformation and its rate (``q``, ``q'``) and its force.

The gain ``g_n`` (N/m, per damper) defaults from the damping the friction would give:
over a harmonic cycle of amplitude ``X`` a homogeneous friction force ``g_n X``
dissipates ``4 g_n X^2``, which against the strain energy ``k X^2 / 2`` of the stiffness
``k`` the damper works against is the equivalent viscous damping ratio
``zeta = 2 g_n / (pi k)``; so ``g_n = pi zeta k / 2`` with ``k_i = 1 / (d_i^T K^-1
d_i)`` (the structure's static stiffness between the damper's ends: the story
stiffness of a damper across one story of a shear building) and ``zeta = 0.1`` by
default. This default is a design choice of mrctl, not Jansen & Dyke's value; the
damper's capacity bounds the force it can follow.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from .. import _core
from ..exceptions import ParameterError, ShapeError
from ..structures import Structure
from ._checks import period_or_none
from ._registry import register
from .base import Controller

__all__ = ["ModulatedHomogeneousFriction", "friction_gain", "DEFAULT_ZETA"]

#: Default equivalent damping ratio behind ``g_n`` (see the module docstring).
DEFAULT_ZETA = 0.1


def friction_gain(structure: Structure, zeta: float = DEFAULT_ZETA) -> NDArray[np.float64]:
    """``g_n`` per damper (N/m): ``pi zeta k_i / 2``, ``k_i = 1 / (d_i^T K^-1 d_i)``.

    Parameters
    ----------
    structure : mrctl.structures.Structure
        The building with its dampers.
    zeta : float
        Equivalent damping ratio of the friction on the stiffness it works against
        (> 0).

    Examples
    --------
    A damper across the first story of the 6-story building (story stiffness
    27 300 N/m):

    >>> from mrctl.structures import presets
    >>> g = friction_gain(presets.six_story())
    >>> round(float(g[0]), 1), round(np.pi * 0.1 * 27300 / 2, 1)
    (4288.3, 4288.3)
    """
    if not isinstance(structure, Structure):
        raise ParameterError("argument `structure` must be a mrctl.structures.Structure",
                             argument="structure")
    if not (np.isfinite(zeta) and zeta > 0):
        raise ParameterError(f"argument `zeta` = {zeta!r}: must be finite and > 0",
                             argument="zeta")
    D = np.asarray(structure.D_s, float)
    flex = np.einsum("ij,ji->i", D, np.linalg.solve(structure.K, D.T))
    return np.pi * zeta / (2.0 * flex)


class ModulatedHomogeneousFriction(Controller):
    """``v_i = V_max H(g_n,i |P[Delta_i]| - |f_i|)``, run in Rust
    (``control/modulated_homogeneous_friction.rs``).

    Parameters
    ----------
    structure : mrctl.structures.Structure
        The building: its ``D_s`` (and ``K`` for the default gain).
    g_n : float or array_like, optional
        Friction gain per damper (N/m, > 0); default `friction_gain` at ``zeta``.
    zeta : float
        Equivalent damping ratio of the default gain (see the module docstring).
    period : float, optional
        Controller period (s); None samples every integration step. The prior-peak
        operator is sampled: the extreme is placed between the two samples where the
        deformation rate changes sign (``control/modulated_homogeneous_friction.rs``).

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> c = ModulatedHomogeneousFriction(presets.three_story(), period=1e-3)
    >>> c.name, c.requires, c.g_n.shape
    ('modulated-homogeneous-friction', ('force', 'q', 'qd'), (1,))
    """

    name = "modulated-homogeneous-friction"
    requires = ("force", "q", "qd")

    def __init__(self, structure: Structure, *, g_n: Any = None, zeta: float = DEFAULT_ZETA,
                 period: float | None = None) -> None:
        self.D_s = np.asarray(structure.D_s, float)
        n_d = self.D_s.shape[0]
        if g_n is None:
            g = friction_gain(structure, zeta)
        else:
            g = np.atleast_1d(np.asarray(g_n, dtype=float))
            if g.size == 1:
                g = np.full(n_d, float(g[0]))
            if g.shape != (n_d,):
                raise ShapeError(f"argument `g_n` has shape {g.shape}, expected ({n_d},)",
                                 argument="g_n")
            if not (np.all(np.isfinite(g)) and np.all(g > 0)):
                raise ParameterError(f"argument `g_n` = {g.tolist()}: must be finite and "
                                     "> 0 (N/m)", argument="g_n")
        self.g_n = g
        self.period = period_or_none(period)
        self._law = _core.ModulatedHomogeneousFriction(self.D_s, self.g_n.tolist(),
                                                       period=self.period)


@register("modulated-homogeneous-friction")
def _modulated_homogeneous_friction(structure: Any, dampers: Any, *, v_max: float = 5.0,
                                    period: float | None = None, g_n: Any = None,
                                    zeta: Any = DEFAULT_ZETA) -> ModulatedHomogeneousFriction:
    """Modulated homogeneous friction (Inaudi 1997; Jansen & Dyke 2000). Options:
    ``g_n`` (N/m per damper) or ``zeta`` (default 0.1: ``g_n = pi zeta k_i / 2``, k_i
    the stiffness across damper i; a design choice of mrctl)."""
    return ModulatedHomogeneousFriction(structure, g_n=g_n, zeta=zeta, period=period)
