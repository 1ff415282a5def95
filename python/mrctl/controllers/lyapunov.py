"""Lyapunov control (Jansen & Dyke 2000, "Semiactive control strategies for MR
dampers: comparative study", J. Eng. Mech. 126(8): 795-803).

With ``V(z) = 1/2 z^T P z`` of the structure's state ``z = [q; q']`` and ``P`` the
solution of the Lyapunov equation ``A^T P + P A = -Q`` (``A`` of
`mrctl.controllers.lqg.structure_model`), each damper is switched fully on when its
measured force lowers ``dV/dt``:

.. math::  v_i = V_{max} H(-z^T P B_i f_i).

``Q`` defaults to ``diag(K, M)`` (strain and kinetic energy weights of the building,
symmetric positive definite for any valid structure). The law reads ``q``, ``q'``
(here measured directly; Jansen & Dyke estimate them) and the damper forces.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .. import _core
from ..exceptions import NonFiniteError, ParameterError, ShapeError
from ..structures import Structure
from ._checks import period_or_none
from ._registry import register
from .base import Controller
from .lqg import structure_model

__all__ = ["Lyapunov", "lyapunov_matrix"]


def _spd(name: str, a: ArrayLike, n: int) -> np.ndarray:
    a = np.asarray(a, dtype=float)
    if a.shape != (n, n):
        raise ShapeError(f"argument `{name}` has shape {a.shape}, expected {(n, n)}",
                         argument=name)
    if not np.all(np.isfinite(a)):
        raise NonFiniteError(f"argument `{name}` holds NaN or infinity", argument=name)
    if not np.allclose(a, a.T, rtol=1e-10, atol=0.0):
        raise ParameterError(f"argument `{name}` must be symmetric", argument=name)
    if np.linalg.eigvalsh(0.5 * (a + a.T)).min() <= 0:
        raise ParameterError(f"argument `{name}` must be positive definite", argument=name)
    return 0.5 * (a + a.T)


def lyapunov_matrix(structure: Structure, Q: ArrayLike | None = None) -> np.ndarray:
    """``P`` with ``A^T P + P A = -Q`` (``Q`` symmetric positive definite, default
    ``diag(K, M)``).

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> s = presets.three_story()
    >>> P = lyapunov_matrix(s)
    >>> bool(np.linalg.eigvalsh(P).min() > 0)
    True
    """
    n = structure.n_dof
    import scipy.linalg as sla  # on first use: slow to import

    Q = sla.block_diag(structure.K, structure.M) if Q is None else _spd("Q", Q, 2 * n)
    A = structure_model(structure).A
    P = sla.solve_continuous_lyapunov(A.T, -Q)
    return 0.5 * (P + P.T)


class Lyapunov(Controller):
    """``v_i = V_max H(-z^T P B_i f_i)``, run in Rust (``control/lyapunov.rs``).

    Parameters
    ----------
    structure : mrctl.structures.Structure
        The building (relative coordinates): gives ``A`` and ``B``.
    Q : array_like, optional
        ``(2n, 2n)`` symmetric positive definite weight of the Lyapunov equation;
        default ``diag(K, M)``. Ignored when ``P`` is given.
    P : array_like, optional
        The Lyapunov matrix itself, symmetric positive definite.
    period : float, optional
        Controller period (s); None samples every integration step.

    Attributes
    ----------
    P : ndarray
        The Lyapunov matrix.
    PB : ndarray, shape (n_d, 2n)
        ``(P B)^T``: the rows the core uses.

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> c = Lyapunov(presets.three_story())
    >>> c.PB.shape, c.requires
    ((1, 6), ('force', 'q', 'qd'))
    """

    name = "lyapunov"
    requires = ("force", "q", "qd")

    def __init__(self, structure: Structure, *, Q: ArrayLike | None = None,
                 P: ArrayLike | None = None, period: float | None = None) -> None:
        n = structure.n_dof
        self.P = lyapunov_matrix(structure, Q) if P is None else _spd("P", P, 2 * n)
        self.PB = (self.P @ structure_model(structure).B).T.copy()
        self.period = period_or_none(period)
        self._law = _core.Lyapunov(self.PB, period=self.period)

    @property
    def n_dampers(self) -> int:
        """Dampers commanded."""
        return self.PB.shape[0]


@register("lyapunov")
def _lyapunov(structure: Any, dampers: Any, *, v_max: float = 5.0, period: float | None = None,
              Q: Any = None, P: Any = None) -> Lyapunov:
    """Lyapunov control (Jansen & Dyke 2000). Options: ``Q`` (default ``diag(K, M)``)
    or ``P``."""
    return Lyapunov(structure, Q=Q, P=P, period=period)
