"""Builders of `Structure`: a shear building from story data, or explicit matrices."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..exceptions import ParameterError, ShapeError
from ._checks import as_vector
from .damping import ModalDamping, Rayleigh, StoryDampers, chain_matrix
from .stories import PDelta
from .structure import Structure

__all__ = ["shear_building", "from_matrices", "DampingSpec"]

DampingSpec = Rayleigh | ModalDamping | StoryDampers | None


def shear_building(masses: ArrayLike, stiffnesses: ArrayLike, *, damping: DampingSpec,
                   dampers: Sequence[tuple[int, int]] = (), L_s: ArrayLike | None = None,
                   coordinates: str = "relative", floor_names: Sequence[str] | None = None,
                   name: str = "", stories: Sequence[Any] | None = None,
                   p_delta: PDelta | None = None) -> Structure:
    r"""A shear building: lumped floor masses joined by story springs (4.6-4.8).

    ``M = diag(m_i)`` (4.6) and ``K`` the tridiagonal 4.8, story ``i`` joining floor
    ``i - 1`` (0 the ground) and floor ``i``; ``C`` from ``damping``.

    Parameters
    ----------
    masses : array_like, shape (n,)
        Floor masses ``m_1 ... m_n`` (kg), from the ground up; positive.
    stiffnesses : array_like, shape (n,)
        Story stiffnesses ``k_1 ... k_n`` (N/m); ``k_1`` joins the ground and floor 1.
    damping : Rayleigh, ModalDamping, StoryDampers or None
        How to build ``C`` (`mrctl.structures.damping`); ``None`` for ``C = 0``.
    dampers : sequence of (int, int), optional
        Damper floor pairs, 0 the ground: ``[(0, 1), (1, 2)]`` puts one damper
        between the ground and floor 1 and one between floors 1 and 2 (see
        `Structure`).
    L_s, coordinates, floor_names, name
        As in `Structure`.
    stories : sequence of BilinearStory, BoucWenStory or None, optional
        Yielding story springs, one per story (see `Structure`); each takes over its
        initial stiffness of ``stiffnesses``: give it ``k0 = stiffnesses[j]`` for a
        story that is all spring.
    p_delta : PDelta, optional
        P-Delta geometric stiffness (see `Structure`).

    Returns
    -------
    Structure

    Raises
    ------
    ShapeError
        If ``masses`` and ``stiffnesses`` differ in length (``stiffnesses``).
    ParameterError
        If a mass (``masses``) or stiffness (``stiffnesses``) is not positive, or
        ``damping`` is not a damping specification (``damping``).

    Examples
    --------
    >>> from mrctl.structures import ModalDamping
    >>> s = shear_building([1e5, 1e5], [2e8, 1e8], damping=ModalDamping(0.02),
    ...                    dampers=[(0, 1)])
    >>> s.K
    array([[ 3.e+08, -1.e+08],
           [-1.e+08,  1.e+08]])
    >>> s.modes().damping_ratios.round(6)
    array([0.02, 0.02])

    A yielding one (bilinear stories with 5 % hardening):

    >>> from mrctl.structures import BilinearStory
    >>> y = shear_building([1e5, 1e5], [2e8, 1e8], damping=ModalDamping(0.02),
    ...                    stories=[BilinearStory(2e8, 4e5, 0.05),
    ...                             BilinearStory(1e8, 2e5, 0.05)])
    >>> y.yield_drifts
    array([0.002, 0.002])
    """
    m = as_vector("masses", masses)
    k = as_vector("stiffnesses", stiffnesses)
    if k.size != m.size:
        raise ShapeError(f"argument `stiffnesses` has {k.size} values for {m.size} masses",
                         argument="stiffnesses")
    for arg, arr in (("masses", m), ("stiffnesses", k)):
        if np.any(arr <= 0):
            i = int(np.argmax(arr <= 0))
            raise ParameterError(f"argument `{arg}`: value {i} = {arr[i]:.6g} must be "
                                 "positive", argument=arg)
    M = np.diag(m)
    K = chain_matrix(k)
    if damping is None:
        C = np.zeros_like(M)
    elif isinstance(damping, (Rayleigh, ModalDamping, StoryDampers)):
        C = damping.matrix(M, K)
    else:
        raise ParameterError(
            f"argument `damping` = {damping!r}: use Rayleigh, ModalDamping, StoryDampers "
            "or None", argument="damping")
    return Structure(M=M, C=C, K=K, dampers=dampers, L_s=L_s, coordinates=coordinates,
                     floor_names=floor_names, name=name, stories=stories, p_delta=p_delta)


def from_matrices(M: ArrayLike, C: ArrayLike, K: ArrayLike, *,
                  dampers: Sequence[tuple[int, int]] = (), L_s: ArrayLike | None = None,
                  coordinates: str = "relative", floor_names: Sequence[str] | None = None,
                  name: str = "") -> Structure:
    """A structure from explicit ``M``, ``C``, ``K`` (SI), validated by `Structure`.

    Drifts (``Structure.drift_matrix``) assume the degrees of freedom form a chain
    from the ground (``q_1`` on the ground, ``q_i`` on ``q_{i-1}``).

    Parameters
    ----------
    M, C, K : array_like, shape (n, n)
        Mass (kg), damping (N s/m), stiffness (N/m).
    dampers, L_s, coordinates, floor_names, name
        As in `Structure`.

    Returns
    -------
    Structure

    Examples
    --------
    >>> s = from_matrices([[1.0]], [[0.0]], [[39.47841760435743]], dampers=[(0, 1)])
    >>> s.modes().frequencies.round(9), s.G_s
    (array([1.]), array([[-1.]]))
    """
    return Structure(M=M, C=C, K=K, dampers=dampers,  # type: ignore[arg-type]
                     L_s=L_s, coordinates=coordinates, floor_names=floor_names, name=name)
