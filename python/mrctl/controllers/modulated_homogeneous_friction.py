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

import numpy as np
from numpy.typing import NDArray

from ..exceptions import ParameterError
from ..structures import Structure

__all__ = ["friction_gain", "DEFAULT_ZETA"]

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
