"""Damping specifications that build the damping matrix C from M and K.

Three forms: `Rayleigh` (``C = alpha M + beta K``), `ModalDamping` (a ratio per
undamped mode) and `StoryDampers` (story dashpots, the tridiagonal C of 4.7).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import finite_array, float_array
from ..exceptions import ParameterError, ShapeError
from ._checks import as_vector, is_integer
from .modal import undamped_modes

__all__ = ["Rayleigh", "ModalDamping", "StoryDampers", "chain_matrix"]


def chain_matrix(values: ArrayLike) -> NDArray[np.float64]:
    r"""Tridiagonal matrix of a chain of story elements (4.7, 4.8).

    Story ``i`` (1-based) joins floor ``i - 1`` (0 is the ground) and floor ``i``:

    .. math::

        A_{ii} = a_i + a_{i+1}, \quad A_{i,i+1} = A_{i+1,i} = -a_{i+1}, \quad
        A_{nn} = a_n .

    Parameters
    ----------
    values : array_like, shape (n,)
        Story stiffnesses ``k_i`` (N/m) or dashpots ``c_i`` (N s/m).

    Returns
    -------
    ndarray, shape (n, n)

    Examples
    --------
    >>> chain_matrix([3.0, 2.0, 1.0])
    array([[ 5., -2.,  0.],
           [-2.,  3., -1.],
           [ 0., -1.,  1.]])
    """
    a = finite_array("values", values)
    if a.ndim != 1 or a.size == 0:
        raise ShapeError(f"argument `values` must be a non-empty 1-D array, got shape "
                         f"{a.shape}", argument="values")
    n = a.size
    out = np.diag(a.copy())
    out[: n - 1, : n - 1] += np.diag(a[1:])
    idx = np.arange(n - 1)
    out[idx, idx + 1] = -a[1:]
    out[idx + 1, idx] = -a[1:]
    return out


def _ratios(name: str, value: ArrayLike) -> NDArray[np.float64]:
    arr = as_vector(name, np.atleast_1d(float_array(name, value)))
    if np.any(arr < 0):
        raise ParameterError(f"argument `{name}` = {arr}: damping ratios must be >= 0",
                             argument=name)
    return arr


@dataclass(frozen=True)
class Rayleigh:
    r"""Rayleigh damping ``C = alpha M + beta K``.

    Give either ``alpha`` and ``beta`` directly, or ``ratios`` ``(zeta_i, zeta_j)``
    at two ``frequencies`` (Hz) or at two undamped ``modes`` (1-based); then

    .. math::

        \zeta(\omega) = \frac{\alpha}{2\omega} + \frac{\beta\omega}{2}

    is solved for ``alpha`` and ``beta`` so that ``zeta(w_i) = zeta_i``,
    ``zeta(w_j) = zeta_j`` exactly (Chopra 2012, *Dynamics of Structures*, 11.4).

    Parameters
    ----------
    alpha : float, optional
        Mass coefficient (1/s), with ``beta``.
    beta : float, optional
        Stiffness coefficient (s), with ``alpha``.
    ratios : float or (float, float), optional
        Damping ratios at the two anchors (a float means the same at both).
    frequencies : (float, float), optional
        Anchor frequencies (Hz), distinct and positive.
    modes : (int, int), optional
        Anchor modes (1-based, ascending frequency), distinct.

    Examples
    --------
    >>> from mrctl.structures import shear_building
    >>> s = shear_building([1e5] * 3, [2e8] * 3,
    ...                    damping=Rayleigh(ratios=0.05, modes=(1, 3)))
    >>> (100 * s.modes().damping_ratios).round(3)
    array([5.   , 4.206, 5.   ])
    """

    alpha: float | None = None
    beta: float | None = None
    ratios: float | Sequence[float] | None = None
    frequencies: Sequence[float] | None = None
    modes: Sequence[int] | None = None

    def __post_init__(self) -> None:
        direct = self.alpha is not None or self.beta is not None
        anchors = [a for a in ("frequencies", "modes") if getattr(self, a) is not None]
        if direct:
            if self.alpha is None or self.beta is None or anchors or self.ratios is not None:
                raise ParameterError(
                    "Rayleigh: give `alpha` and `beta` together, and nothing else",
                    argument="alpha" if self.alpha is None else "beta")
            for name in ("alpha", "beta"):
                v = getattr(self, name)
                if not np.isfinite(v) or v < 0:
                    raise ParameterError(f"Rayleigh: `{name}` = {v!r} must be finite, >= 0",
                                         argument=name)
            return
        if self.ratios is None or len(anchors) != 1:
            raise ParameterError(
                "Rayleigh: give `alpha` and `beta`, or `ratios` with exactly one of "
                "`frequencies` or `modes`", argument="ratios")
        r = _ratios("ratios", self.ratios)
        if r.size not in (1, 2):
            raise ShapeError(f"Rayleigh: `ratios` must be one or two values, got {r.size}",
                             argument="ratios")
        if self.frequencies is not None:
            f = as_vector("frequencies", self.frequencies, 2)
            if np.any(f <= 0) or f[0] == f[1]:
                raise ParameterError(
                    f"Rayleigh: `frequencies` = {f} must be two distinct positive values",
                    argument="frequencies")
        else:
            m = list(self.modes)  # type: ignore[arg-type]
            if len(m) != 2 or not all(is_integer(i) and i >= 1 for i in m) or m[0] == m[1]:
                raise ParameterError(
                    f"Rayleigh: `modes` = {self.modes!r} must be two distinct integers >= 1",
                    argument="modes")

    def coefficients(self, M: NDArray[np.float64],
                     K: NDArray[np.float64]) -> tuple[float, float]:
        """``(alpha, beta)`` for the structure ``(M, K)``.

        Raises
        ------
        ParameterError
            If an anchor mode exceeds the number of degrees of freedom (``modes``).
        """
        if self.alpha is not None and self.beta is not None:
            return float(self.alpha), float(self.beta)
        zeta = np.broadcast_to(np.atleast_1d(np.asarray(self.ratios, float)), (2,))
        if self.frequencies is not None:
            w = 2.0 * np.pi * np.asarray(self.frequencies, float)
        else:
            omega, _ = undamped_modes(M, K)
            i, j = self.modes  # type: ignore[misc]
            if max(i, j) > omega.size:
                raise ParameterError(
                    f"Rayleigh: `modes` = {self.modes!r} but the structure has "
                    f"{omega.size} modes", argument="modes")
            w = omega[[i - 1, j - 1]]
        a = np.array([[0.5 / w[0], 0.5 * w[0]], [0.5 / w[1], 0.5 * w[1]]])
        alpha, beta = np.linalg.solve(a, zeta)
        if alpha < 0 or beta < 0:
            raise ParameterError(
                f"Rayleigh: the anchors give alpha = {alpha:.4g}, beta = {beta:.4g}; a "
                "negative coefficient makes C indefinite", argument="ratios")
        return float(alpha), float(beta)

    def matrix(self, M: NDArray[np.float64], K: NDArray[np.float64]) -> NDArray[np.float64]:
        """The damping matrix ``alpha M + beta K``."""
        alpha, beta = self.coefficients(M, K)
        return alpha * M + beta * K


@dataclass(frozen=True)
class ModalDamping:
    r"""Damping ratio per undamped mode: ``C = M Phi diag(2 zeta_i w_i) Phi^T M``.

    ``Phi`` holds the mass-normalized undamped mode shapes, so
    ``Phi^T C Phi = diag(2 zeta_i w_i)`` and mode ``i`` has exactly ``zeta_i``
    (classical damping; Chopra 2012, *Dynamics of Structures*, 11.5).

    Parameters
    ----------
    ratios : float or array_like, shape (n,)
        Damping ratios in ascending order of frequency; one value applies to all modes.

    Examples
    --------
    >>> from mrctl.structures import shear_building
    >>> s = shear_building([1.0, 1.0], [100.0, 100.0],
    ...                    damping=ModalDamping([0.02, 0.05]))
    >>> s.modes().damping_ratios.round(12)
    array([0.02, 0.05])
    """

    ratios: float | Sequence[float]

    def __post_init__(self) -> None:
        _ratios("ratios", self.ratios)

    def matrix(self, M: NDArray[np.float64], K: NDArray[np.float64]) -> NDArray[np.float64]:
        """The damping matrix for the structure ``(M, K)``.

        Raises
        ------
        ShapeError
            If ``ratios`` has neither one value nor one per mode.
        """
        n = M.shape[0]
        zeta = _ratios("ratios", self.ratios)
        if zeta.size not in (1, n):
            raise ShapeError(
                f"ModalDamping: `ratios` has {zeta.size} values for {n} modes",
                argument="ratios")
        omega, Phi = undamped_modes(M, K)
        MPhi = M @ Phi
        C = (MPhi * (2.0 * np.broadcast_to(zeta, (n,)) * omega)) @ MPhi.T
        return 0.5 * (C + C.T)


@dataclass(frozen=True)
class StoryDampers:
    r"""Explicit story dashpots ``c_i`` (N s/m): ``C`` is the tridiagonal 4.7.

    Dashpot ``i`` (1-based) acts on the drift between floor ``i - 1`` (0 is the
    ground) and floor ``i``, like the story spring ``k_i`` of 4.8.

    Parameters
    ----------
    c : array_like, shape (n,)
        Story dashpot coefficients (N s/m), >= 0.

    Examples
    --------
    >>> import numpy as np
    >>> StoryDampers([5173.2, 2070.0, 2070.0]).matrix(np.eye(3), np.eye(3))
    array([[ 7243.2, -2070. ,     0. ],
           [-2070. ,  4140. , -2070. ],
           [    0. , -2070. ,  2070. ]])
    """

    c: Sequence[float]

    def __post_init__(self) -> None:
        c = as_vector("c", self.c)
        if np.any(c < 0):
            raise ParameterError(f"StoryDampers: `c` = {c} must be >= 0", argument="c")

    def matrix(self, M: NDArray[np.float64], K: NDArray[np.float64]) -> NDArray[np.float64]:
        """The tridiagonal damping matrix (``M`` and ``K`` give only its size).

        Raises
        ------
        ShapeError
            If ``c`` does not have one value per story (``c``).
        """
        c = as_vector("c", self.c, M.shape[0])
        return chain_matrix(c)
