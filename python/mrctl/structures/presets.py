"""Structures of the seed's chapter 4, converted to SI once, here.

Each function returns a new `Structure`; the seed's units are in a comment beside
each value. ``PRESETS`` maps a preset name to its function. The semiactive
suspension rig (4.36-4.51) is a nonlinear two-lever mechanism, not a linear shear
structure, so it is not here.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from ..exceptions import ParameterError
from .damping import ModalDamping, StoryDampers
from .friction_isolator import FrictionIsolator
from .shear_building import from_matrices, shear_building
from .structure import G, Structure

__all__ = ["PRESETS", "get", "three_story", "six_story", "base_isolated", "base_isolator",
           "isolator_normal_force", "Q_READINGS"]

CM = 1e-2  # m per cm

# Base-isolated building (4.1-4.8): base and 10 floors of 6e5 kg.
_BI_MASS = 6e5  # kg
_BI_FLOORS = 10
_BI_K0 = 1.184e7  # N/m, base
_BI_ZETA0 = 0.1  # base
_BI_ZETA = 0.05  # structure


def three_story() -> Structure:
    """3-story building of the real-time hybrid test, damper at the first floor (4.15-4.19).

    ``K`` is the seed's 4.18 in kN/m (printed as N/m; docs/seed-readings.md #1), ``C`` the
    printed 4.17 in N s/m. Frequencies 1.094 / 3.169 / 4.738 Hz, damping 0.31 /
    0.62 / 0.63 % (seed: 1.09 / 3.17 / 4.74 Hz). One damper between the ground and
    floor 1: ``G_s = [-1, 0, 0]^T`` as 4.19, for the damper's resisting force.

    Examples
    --------
    >>> s = three_story()
    >>> s.G_s.ravel(), s.total_mass
    (array([-1.,  0.,  0.]), 60759.0)
    """
    M = 20253.0 * np.eye(3)  # 20253 kg per floor (4.16)
    C = np.array([[7243.2, -2070.0, 0.0],  # N s/m (4.17)
                  [-2070.0, 4138.2, -2070.0],
                  [0.0, -2070.0, 2070.0]])
    K = 1e3 * np.array([[9932.0, -5661.0, 0.0],  # kN/m (4.18 prints N/m: docs/seed-readings.md #1)
                        [-5661.0, 11338.0, -5661.0],
                        [0.0, -5661.0, 5661.0]])
    return from_matrices(M, C, K, dampers=[(0, 1)], name="three-story")


#: Measured modal damping ratios of the 6-story building (4.2: h_e in %).
SIX_STORY_H_E = (0.0138, 0.0071, 0.0064, 0.0056, 0.0048, 0.0091)


def six_story(dampers: Sequence[tuple[int, int]] = ((0, 1), (0, 2))) -> Structure:
    """6-story WUSCEEL building with two MR dampers (4.12-4.14).

    ``k_i = 273 N/cm`` and ``m_i = 0.227 N s^2/cm`` give 1.33 / 3.91 / 6.27 / 8.26 /
    9.77 / 10.72 Hz (measured: 1.29 ... 10.81 Hz, docs/seed-readings.md #14). ``C`` carries the
    measured modal damping ``h_e`` in the model's own modes (`ModalDamping`).

    The default dampers act between the ground and floors 1 and 2, as 4.13 places
    each force on one floor and 6.12-6.13 make each damper's force depend on its
    floor's motion relative to the ground: ``G_s = -[e_1, e_2]`` for the resisting
    force (4.13 prints ``+1`` for the force on the structure of 4.9). Pass
    ``dampers=[(0, 1), (1, 2)]`` for a damper between floors 1 and 2 instead.

    Examples
    --------
    >>> s = six_story()
    >>> float(s.M[0, 0]), float(s.K[5, 5])
    (22.7, 27300.0)
    """
    return shear_building(
        [0.227 / CM] * 6,  # 0.227 N s^2/cm = 22.7 kg per floor
        [273.0 / CM] * 6,  # 273 N/cm per story
        damping=ModalDamping(SIX_STORY_H_E),  # h_e = 1.38, 0.71, 0.64, 0.56, 0.48, 0.91 %
        dampers=dampers,
        name="six-story",
    )


def base_isolated(coordinates: str = "absolute",
                  dampers: Sequence[tuple[int, int]] = ((0, 1),)) -> Structure:
    r"""Base-isolated 10-story building, linear part (4.1-4.8).

    Degrees of freedom ``[y_a, x_a1 ... x_a10]`` (base, then floors), masses
    ``m_i = 6e5 kg`` (base included); story springs ``k_0 = 1.184e7 N/m`` (ground to
    base) and ``k_1 ... k_10`` from ``9e8`` to ``4.5e8 N/m`` linearly (``k_1 = k_bf``
    joins the base and floor 1); dashpots ``c_0 ... c_10`` likewise (4.7), so that
    ``C L_s = [c_0, 0, ...]`` and ``K L_s = [k_0, 0, ...]``: the ground enters at the
    base only, ``f_g = -c_0 x_g' - k_0 x_g`` (4.4). 4.5 prints ``c_bf (x_g' - x_a1')``;
    read ``c_bf (y_a' - x_a1')``, the coupling term of 4.1 and of 5.19-5.20.

    Damping ratios into dashpots (the seed gives ratios only):

    - base: ``c_0 = 2 zeta_0 sqrt(k_0 m_T)``, ``m_T`` the total mass, so the
      isolation mode with a rigid superstructure, ``w_b = sqrt(k_0 / m_T)``, has
      ``zeta_0 = 0.1`` (the usual isolator damping ratio, Naeim & Kelly 1999,
      *Design of Seismic Isolated Structures*, ch. 2); the model's first mode gets
      0.093 at 0.208 Hz (the superstructure flexes a little);
    - stories: ``c_i = 2 zeta_i sqrt(k_i m_i)`` with ``zeta_i = 0.05``, the seed's
      per-story ``zeta_i`` (a ratio of each story's own spring and floor mass),
      which keeps the story dashpots of 4.7 and ``c_bf = c_1`` of 4.5. The fixed-base
      modes then have 0.76 % (first) to 9.6 % (tenth) damping.

    One MR damper between the ground and the base, ``dampers=[(0, 1)]``
    (4.2, 4.9: elongation ``y_a - x_g``). The friction isolator (4.3) is
    nonlinear: see `base_isolator`; as a passive device of the closed loop
    (`mrctl.dampers.presets.base_isolator`) it takes a damper location of its own,
    e.g. ``dampers=[(0, 1), (0, 1)]`` for isolator and MR damper side by side.

    ``coordinates="relative"`` gives the same system in the engine's form 4.12,
    ``q = x_a - x_g`` (base first): the ground enters the absolute form only through
    ``C L_s = [c_0, 0, ...]`` and ``K L_s = [k_0, 0, ...]``, so ``M, C, K`` and
    ``L_s = 1`` are the same and ``M q'' + C q' + K q = G_s f - M L_s x_g''``; the
    isolator's and the damper's elongation rate ``q_b'`` is the base's velocity
    relative to the ground, as in 4.3 and 4.9.

    Parameters
    ----------
    coordinates : {"absolute", "relative"}
        What ``q`` is (see `Structure`).
    dampers : sequence of (int, int)
        Damper (and passive device) locations; one MR damper at the base by default.

    Examples
    --------
    >>> s = base_isolated()
    >>> s.coordinates, s.n_dof, s.floor_names[:2]
    ('absolute', 11, ('base', 'floor 1'))
    >>> (s.K @ s.L_s)[:2], float(s.modes().frequencies[0].round(3))
    (array([11840000.,        0.]), 0.208)
    >>> base_isolated("relative", dampers=[(0, 1), (0, 1)]).D_s[:, :2]
    array([[1., 0.],
           [1., 0.]])
    """
    m = np.full(_BI_FLOORS + 1, _BI_MASS)  # 6e5 kg, base and floors
    k = np.concatenate([[_BI_K0], np.linspace(9e8, 4.5e8, _BI_FLOORS)])  # N/m
    c = 2.0 * _BI_ZETA * np.sqrt(k * m)
    c[0] = 2.0 * _BI_ZETA0 * np.sqrt(_BI_K0 * m.sum())
    return shear_building(
        m, k, damping=StoryDampers(c), dampers=dampers, coordinates=coordinates,
        floor_names=["base"] + [f"floor {i}" for i in range(1, _BI_FLOORS + 1)],
        name="base-isolated",
    )


#: The two readings of the isolator's normal force Q (4.3; docs/seed-readings.md #4, #28).
Q_READINGS = ("physical", "printed")


def isolator_normal_force(Q: float | str = "physical") -> float:
    """The normal force ``Q`` (N) of the friction isolator (4.3) under one reading.

    ``"physical"``: ``Q = g sum_{i=1}^{10} m_i = 5.88e7 N``, the weight the isolator
    carries; ``"printed"``: the seed's ``Q = sum m_i = 6e6`` read as N (the only value
    that reproduces the narrative of Figs. 5.3-5.4: with the physical Q the isolator
    sticks most of the time and the MR damper changes nothing); a number: ``Q`` in N.

    Raises
    ------
    ParameterError
        Unknown reading, or a number that is not finite and > 0.

    Examples
    --------
    >>> isolator_normal_force(), isolator_normal_force("printed")
    (58839900.0, 6000000.0)
    """
    total = _BI_FLOORS * _BI_MASS  # sum_{i=1}^{10} m_i = 6e6 kg (the seed sums the floors)
    if isinstance(Q, str):
        if Q == "physical":
            return G * total  # g sum m_i, N
        if Q == "printed":
            return float(total)  # sum m_i as printed, read as N
        raise ParameterError(f"argument `Q` = {Q!r}: expected 'physical', 'printed' or a "
                             "force in N", argument="Q")
    q = float(Q)
    if not (np.isfinite(q) and q > 0):
        raise ParameterError(f"argument `Q` = {Q!r}: must be finite and > 0 (N)",
                             argument="Q")
    return q


def base_isolator(Q: float | str = "physical") -> FrictionIsolator:
    """Friction isolator of the base-isolated building (4.3), between ground and base.

    ``mu_max = 0.185``, ``delta_mu = 0.09``, ``nu = 2.0`` (s/m), and the normal force
    ``Q`` of `isolator_normal_force`: by default the physical ``g sum_{i=1}^{10} m_i``
    (the seed's ``Q = sum m_i`` is a mass; ``Q="printed"`` reads it as N, docs/
    seed-readings.md #4). The seed sums the ten floors, not the base. The seed's
    ``mu = 0.1`` is not used by 4.3 (the low-velocity coefficient is
    ``mu_max - delta_mu = 0.095``).

    Examples
    --------
    >>> iso = base_isolator()
    >>> iso.Q, iso.location
    (58839900.0, (0, 1))
    >>> base_isolator("printed").Q
    6000000.0
    """
    return FrictionIsolator(
        mu_max=0.185,
        delta_mu=0.09,
        nu=2.0,  # s/m
        Q=isolator_normal_force(Q),  # N
        location=(0, 1),
    )


#: Each takes the keyword ``dampers`` (pairs of the damper locations) and more.
PRESETS: dict[str, Callable[..., Structure]] = {
    "three-story": three_story,
    "six-story": six_story,
    "base-isolated": base_isolated,
}


def get(name: str) -> Structure:
    """The preset structure called ``name`` (see ``PRESETS``).

    Raises
    ------
    ParameterError
        If there is no such preset (``name``).

    Examples
    --------
    >>> get("three-story").n_dof
    3
    """
    try:
        factory = PRESETS[name]
    except KeyError:
        raise ParameterError(f"unknown structure preset {name!r}; choose from "
                             f"{sorted(PRESETS)}", argument="name") from None
    return factory()


# The yielding 6-story building of issue 14 (stated assumptions, structures/yielding.py).
from .yielding import six_story_yielding  # noqa: E402

__all__ += ["six_story_yielding"]
PRESETS["six-story-yielding"] = six_story_yielding
