"""Yielding stories: story shear springs with hysteresis, and P-Delta.

A story spring joins floor ``j - 1`` (0 the ground) and floor ``j`` and acts on the
story drift ``d_j = q_j - q_{j-1}``. Give one per story to `Structure.with_stories`
(``None`` keeps a story linear). The structure's ``K`` stays its small-drift stiffness:
each spring takes over its initial stiffness ``k_i`` of its story, and the rest of
``K`` (which must stay positive semidefinite) is the linear frame in parallel, so a
yielding structure whose stories stay elastic is exactly the linear one.

* `BilinearStory`: kinematic hardening, OpenSees ``Steel01`` with no isotropic
  hardening; integrated exactly (its kinks located as events, RK4 keeps fourth order).
* `BoucWenStory`: the Bouc-Wen law of the dampers (seed 2.4), OpenSees ``BoucWen``
  without degradation.
* `PDelta`: the geometric stiffness ``P_j / h_j`` of each story's gravity load.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import _core
from ..exceptions import ParameterError, ShapeError
from ._checks import as_vector

__all__ = ["BilinearStory", "BoucWenStory", "PDelta", "StoryModel", "check_stories"]

#: Standard gravity (m/s^2), for the default P-Delta loads.
_G = 9.80665


def _real(owner: str, name: str, value: Any) -> float:
    if isinstance(value, numbers.Real) and not isinstance(value, bool) and math.isfinite(value):
        return float(value)
    raise ParameterError(f"{owner}: argument `{name}` = {value!r} must be a finite number",
                         argument=name)


def _build(owner: str, cls: Any, **params: float) -> Any:
    clean = {k: _real(owner, k, v) for k, v in params.items()}
    try:
        return cls(**clean)
    except ParameterError as e:
        raise ParameterError(f"{owner}: {e}", argument=e.argument) from None


@dataclass(frozen=True)
class BilinearStory:
    r"""Bilinear story spring with kinematic hardening (OpenSees ``Steel01``, a1..a4 = 0).

    .. math::

        b k_0 d - (1 - b) F_y \le V \le b k_0 d + (1 - b) F_y

    with elastic branches of slope ``k0`` in between: yield at ``d_y = F_y / k_0``,
    hardening ``b k_0`` after it, elastic unloading, the Bauschinger effect of
    kinematic hardening (a reversal yields at ``2 F_y`` below the peak force).
    The kinks are located as events in the integration (Rust ``mr_core::structures``),
    so a run keeps RK4's accuracy across them.

    Parameters
    ----------
    k0 : float
        Initial (elastic) story stiffness (N/m), > 0.
    fy : float
        Yield story shear (N), > 0.
    b : float
        Post-yield over initial stiffness, in [0, 1).

    Examples
    --------
    >>> s = BilinearStory(k0=1e6, fy=1e4, b=0.05)
    >>> s.yield_drift
    0.01
    >>> s.drive([0.005, 0.02, 0.0]).round(1)  # elastic, hardening, unloading
    array([ 5000., 10500., -9500.])
    """

    k0: float
    fy: float
    b: float
    _model: Any = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        model = _build("BilinearStory", _core.BilinearStory, k0=self.k0, fy=self.fy, b=self.b)
        object.__setattr__(self, "_model", model)

    def __reduce__(self) -> tuple[type[BilinearStory], tuple[float, float, float]]:
        # Pickled by its parameters (the core model is rebuilt): Dask ships structures.
        return (type(self), (self.k0, self.fy, self.b))

    #: Names of the spring's states in the engine: the elastic branch's point, the
    #: regime and the work done on the spring.
    state_names = ("v_c", "d_c", "regime", "w")

    @property
    def yield_drift(self) -> float:
        """``d_y = F_y / k_0`` (m)."""
        return float(self._model.yield_drift())

    @property
    def initial_stiffness(self) -> float:
        """``k_0`` (N/m): the part of the story's stiffness the spring takes over."""
        return float(self._model.initial_stiffness())

    def drive(self, drift: ArrayLike) -> NDArray[np.float64]:
        """Story shear (N) after each drift (m) of a history, from rest (a material test).

        Steel01's update per increment: exact when the drift moves monotonically
        between samples.
        """
        return self._model.drive(np.ascontiguousarray(drift, dtype=float))


@dataclass(frozen=True)
class BoucWenStory:
    r"""Bouc-Wen story spring (Bouc 1971, Wen 1976) with the seed's law 2.4.

    .. math::

        V = \alpha k_0 d + (1 - \alpha) k_0 z, \qquad
        \dot z = -\phi |\dot d| z |z|^{n-1} - \beta \dot d |z|^n + \kappa \dot d

    ``z`` is a drift (m); ``|z|`` stays below ``z_u = (kappa / (phi + beta))^(1/n)``
    and the yield drift is ``d_y = z_u / kappa``. OpenSees' ``uniaxialMaterial BoucWen``
    (no degradation) is the same model with ``Ao = kappa``, ``gamma = beta``,
    ``beta = phi`` (its ``alpha``, ``ko``, ``n`` as here): see `from_opensees`.

    Parameters
    ----------
    k0 : float
        Elastic stiffness (N/m), > 0.
    alpha : float
        Post-yield over elastic stiffness, in [0, 1).
    phi, beta : float
        Shape parameters (1/m^n), ``phi >= |beta|``, ``phi + beta > 0``.
    kappa : float
        Initial slope of ``z`` against the drift (``A`` of Wen 1976), > 0.
    n : float
        Sharpness of the transition, >= 1.

    Examples
    --------
    >>> s = BoucWenStory(k0=1e6, alpha=0.05, phi=0.5e4, beta=0.5e4, kappa=1.0, n=2.0)
    >>> round(s.yield_drift, 6), s.initial_stiffness
    (0.01, 1000000.0)
    >>> BoucWenStory.from_opensees(alpha=0.05, ko=1e6, n=2.0, gamma=0.5e4, beta=0.5e4) == s
    True
    """

    k0: float
    alpha: float
    phi: float
    beta: float
    kappa: float = 1.0
    n: float = 1.0
    _model: Any = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        model = _build("BoucWenStory", _core.BoucWenStory, k0=self.k0, alpha=self.alpha,
                       phi=self.phi, beta=self.beta, kappa=self.kappa, n=self.n)
        object.__setattr__(self, "_model", model)

    def __reduce__(self) -> tuple[type[BoucWenStory], tuple[float, ...]]:
        # Pickled by its parameters (the core model is rebuilt): Dask ships structures.
        return (type(self), (self.k0, self.alpha, self.phi, self.beta, self.kappa, self.n))

    @classmethod
    def from_opensees(cls, *, alpha: float, ko: float, n: float, gamma: float, beta: float,
                      Ao: float = 1.0) -> BoucWenStory:
        """From the parameters of OpenSees' ``uniaxialMaterial BoucWen`` (no degradation).

        OpenSees integrates ``dz/dx = Ao - |z|^n (gamma + beta sgn(dx z))``: its ``Ao``
        is ``kappa``, its ``gamma`` is ``beta`` and its ``beta`` is ``phi``.
        """
        return cls(k0=ko, alpha=alpha, phi=beta, beta=gamma, kappa=Ao, n=n)

    #: Names of the spring's states in the engine: ``z`` and the work done on it.
    state_names = ("z", "w")

    @property
    def yield_drift(self) -> float:
        """``d_y = z_u / kappa`` (m): where the initial tangent of the hysteretic part
        meets its asymptote."""
        return float(self._model.yield_drift())

    @property
    def initial_stiffness(self) -> float:
        """``k_0 (alpha + (1 - alpha) kappa)`` (N/m), the tangent at rest."""
        return float(self._model.initial_stiffness())

    def drive(self, drift: ArrayLike, substeps: int = 8) -> NDArray[np.float64]:
        """Story shear (N) after each drift (m) of a history, from rest (a material test).

        ``z`` is integrated in the drift (the model is rate independent) with
        ``substeps`` RK4 steps per increment.
        """
        return self._model.drive(np.ascontiguousarray(drift, dtype=float), int(substeps))


StoryModel = (BilinearStory, BoucWenStory)


@dataclass(frozen=True)
class PDelta:
    r"""P-Delta as a geometric stiffness per story, ``theta_j = P_j / h_j``.

    The gravity load ``P_j`` on story ``j`` acting through its drift ``d_j`` over the
    height ``h_j`` adds the shear ``-P_j d_j / h_j``: the restoring force becomes
    ``R(q) - T^T diag(P / h) T q`` (a linearized geometric stiffness; Wilson & Habibullah
    1987, "Static and dynamic analysis of multi-story buildings including P-Delta
    effects", Earthquake Spectra 3(2)).

    Parameters
    ----------
    heights : array_like, shape (n,)
        Story heights ``h_j`` (m), > 0.
    loads : array_like, shape (n,), optional
        Gravity loads ``P_j`` (N), >= 0; by default the weight above each story,
        ``g sum_{i >= j} m_i`` (the diagonal of ``M``).

    Examples
    --------
    >>> import numpy as np
    >>> PDelta([3.0, 3.0]).resolve(np.diag([1e3, 1e3])).theta.round(1)
    array([6537.8, 3268.9])
    """

    heights: Sequence[float]
    loads: Sequence[float] | None = None

    def resolve(self, M: NDArray[np.float64]) -> PDelta:
        """This P-Delta for the structure of mass matrix ``M``, loads filled in and checked.

        Raises
        ------
        ShapeError
            If ``heights`` or ``loads`` do not have one value per story.
        ParameterError
            If a height is not positive or a load is negative.
        """
        n = M.shape[0]
        h = as_vector("heights", self.heights, n)
        if np.any(h <= 0):
            raise ParameterError(f"PDelta: `heights` = {h} must be > 0", argument="heights")
        if self.loads is None:
            P = _G * np.cumsum(np.diag(M)[::-1])[::-1]
        else:
            P = as_vector("loads", self.loads, n)
            if np.any(P < 0):
                raise ParameterError(f"PDelta: `loads` = {P} must be >= 0", argument="loads")
        return PDelta(tuple(h.tolist()), tuple(P.tolist()))

    @property
    def theta(self) -> NDArray[np.float64]:
        """``P_j / h_j`` (N/m); needs the loads (see `resolve`)."""
        if self.loads is None:
            raise ParameterError("PDelta: call resolve(M) for the default loads first",
                                 argument="loads")
        return np.asarray(self.loads, float) / np.asarray(self.heights, float)


def check_stories(stories: Any, K: NDArray[np.float64]) -> tuple[Any, ...]:
    """The story models of a structure of stiffness ``K``, validated.

    One item per story, each a `BilinearStory`, `BoucWenStory` or ``None``; the frame
    left in parallel, ``K - T^T diag(k_i) T``, must be positive semidefinite.

    Raises
    ------
    ShapeError
        If there is not one item per story (``stories``).
    ParameterError
        If an item is not a story model, or a spring's initial stiffness exceeds what
        its story has (``stories``).
    """
    n = K.shape[0]
    try:
        items = tuple(stories)
    except TypeError:
        raise ParameterError(f"argument `stories` = {stories!r} must be a sequence of story "
                             "models (BilinearStory, BoucWenStory or None)",
                             argument="stories") from None
    if len(items) != n:
        raise ShapeError(f"argument `stories` has {len(items)} items for {n} stories",
                         argument="stories")
    for j, s in enumerate(items):
        if s is not None and not isinstance(s, StoryModel):
            raise ParameterError(f"argument `stories`[{j}] = {s!r} is not a story model "
                                 "(BilinearStory, BoucWenStory or None)", argument="stories")
    k_i = np.array([0.0 if s is None else s.initial_stiffness for s in items])
    T = np.eye(n) - np.eye(n, k=-1)
    frame = K - T.T @ np.diag(k_i) @ T
    eig = np.linalg.eigvalsh(0.5 * (frame + frame.T))
    scale = float(np.max(np.abs(np.linalg.eigvalsh(K))))
    if eig[0] < -1e-9 * scale:
        raise ParameterError(
            "argument `stories`: the springs' initial stiffnesses exceed the structure's story "
            f"stiffnesses (K - T^T diag(k_i) T has eigenvalue {eig[0]:.6g} N/m); give each "
            "spring at most its story's stiffness", argument="stories")
    return items
