"""`Structure`: a linear structure M, C, K with ground influence and damper locations."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..exceptions import ParameterError, ShapeError
from ._checks import (
    as_matrix,
    as_vector,
    is_integer,
    positive_definite,
    positive_semidefinite,
    symmetric,
)
from .modal import ModalProperties, modal_analysis
from .state_space import DEFAULT_OUTPUTS, StateSpace, state_space
from .stories import PDelta, check_stories

__all__ = ["Structure", "G"]

#: Standard gravity (m/s^2), for weights.
G = 9.80665

COORDINATES = ("relative", "absolute")


def _damper_pairs(dampers: Any, n: int) -> tuple[tuple[int, int], ...]:
    """Validated ``(a, b)`` floor pairs, 0 the ground and 1..n the degrees of freedom."""
    try:
        items = list(dampers)
    except TypeError:
        raise ParameterError(f"argument `dampers` = {dampers!r} must be a sequence of "
                             "(a, b) floor pairs", argument="dampers") from None
    pairs = []
    for j, item in enumerate(items):
        try:
            a, b = item
        except (TypeError, ValueError):
            raise ParameterError(f"argument `dampers`: item {j} = {item!r} is not an "
                                 "(a, b) floor pair", argument="dampers") from None
        if not (is_integer(a) and is_integer(b)):
            raise ParameterError(f"argument `dampers`: item {j} = {item!r} must hold "
                                 "integer floor numbers", argument="dampers")
        for floor in (a, b):
            if not 0 <= floor <= n:
                raise ParameterError(
                    f"argument `dampers`: damper {j} = {tuple(item)!r} is attached to floor "
                    f"{floor}, which does not exist (0 is the ground, floors are 1..{n})",
                    argument="dampers")
        if a == b:
            raise ParameterError(f"argument `dampers`: damper {j} = {tuple(item)!r} joins a "
                                 "floor to itself", argument="dampers")
        pairs.append((int(a), int(b)))
    return tuple(pairs)


def _readonly(a: NDArray[np.float64]) -> NDArray[np.float64]:
    a = np.array(a, dtype=np.float64)
    a.flags.writeable = False
    return a


@dataclass(frozen=True, eq=False, repr=False)
class Structure:
    r"""A linear structure with dampers, in the form of the seed's 4.12 and 4.15.

    Relative coordinates (``q`` relative to the ground, 4.12, 4.15):

    .. math::

        M \ddot q + C \dot q + K q = G_s f - M L_s \ddot x_g ;

    absolute coordinates (``q_a = q + L_s x_g``, 4.1-4.5): the same matrices with
    the ground entering through the springs and dashpots that hold the structure,

    .. math::

        M \ddot q_a + C \dot q_a + K q_a = G_s f + C L_s \dot x_g + K L_s x_g .

    **Dampers.** Damper ``j`` is given by a floor pair ``(a, b)``: floor numbers count
    the degrees of freedom from the ground, 0 is the ground and ``i`` is ``q[i-1]``
    (``floor_names[i-1]``); ``(0, 1)`` is a damper between the ground and the first
    floor, ``(1, 2)`` one between floors 1 and 2. Its elongation is
    ``x_j = q_b - q_a`` (``q_0 = 0``), so ``x = D_s q`` (relative coordinates; in
    absolute ones ``x = D_s (q_a - L_s x_g)``) and its rate ``D_s q'``.

    **Sign of G_s.** ``f_j`` is the damper's *resisting* force, the convention of
    `mrctl.dampers` (positive for positive elongation rate in the viscous range).
    It pulls floor ``b`` back and floor ``a`` forward, so ``G_s = -D_s^T``; the power
    the dampers put in, ``q'^T G_s f = -x'^T f``, is never positive for passive
    dampers (``f_j x_j' >= 0``). For the 3-story building this is the seed's
    ``G_s = [-1, 0, 0]^T`` (4.19) with ``D_s = [1, 0, 0]``. The seed's 4.9 writes the
    force *on the structure* (``f_mr = -c (y' - x_g') - alpha z``), which is why 4.13
    prints ``+1``: with the resisting force it is ``-1`` (compare 6.12-6.13).

    Parameters
    ----------
    M, C, K : array_like, shape (n, n)
        Mass (kg), damping (N s/m) and stiffness (N/m) matrices. ``M`` and ``K``
        symmetric positive-definite, ``C`` symmetric positive semidefinite.
    dampers : sequence of (int, int), optional
        Floor pairs of the dampers (see above); none by default.
    L_s : array_like, shape (n,), optional
        Ground influence vector; ones by default (4.14, 4.19).
    coordinates : {"relative", "absolute"}
        What ``q`` is: relative to the ground (4.12, 4.15) or absolute (4.1-4.5).
    floor_names : sequence of str, optional
        A name per degree of freedom; ``"floor 1"`` ... by default.
    name : str
        A label.
    stories : sequence of BilinearStory, BoucWenStory or None, optional
        Yielding story springs, one item per story (``None``: linear), for a chain
        of floors from the ground (story ``j`` between floors ``j - 1`` and ``j``);
        each takes over its initial stiffness of ``K`` (see
        `mrctl.structures.stories`). ``K`` stays the small-drift stiffness, so
        ``modes()`` and ``to_state_space()`` describe the structure before it yields.
    p_delta : PDelta, optional
        P-Delta geometric stiffness per story (applied in time histories).

    Attributes
    ----------
    G_s : ndarray, shape (n, n_d)
        Damper location matrix, ``-D_s^T``.
    D_s : ndarray, shape (n_d, n)
        Damper elongations ``x = D_s q``.

    Raises
    ------
    ShapeError
        If a matrix is not square or sizes disagree (names ``M``, ``C``, ``K``,
        ``L_s``, ``floor_names``).
    NonFiniteError
        If an entry is NaN or infinite (names the matrix).
    ParameterError
        If ``M`` has a non-positive mass, ``M`` or ``K`` is not symmetric
        positive-definite, ``C`` is not symmetric positive semidefinite, a damper is
        attached to a floor that does not exist (``dampers``), ``coordinates`` is
        unknown, a story item is not a story model or takes more stiffness than its
        story has (``stories``), or ``p_delta`` is not a `PDelta`.

    Examples
    --------
    >>> import numpy as np
    >>> s = Structure(M=np.diag([2.0, 1.0]), C=np.zeros((2, 2)),
    ...               K=np.array([[300.0, -100.0], [-100.0, 100.0]]), dampers=[(0, 1), (1, 2)])
    >>> s.G_s
    array([[-1.,  1.],
           [ 0., -1.]])
    >>> s.D_s
    array([[ 1.,  0.],
           [-1.,  1.]])
    >>> s.modes().frequencies.round(4)
    array([1.1254, 2.2508])
    """

    M: NDArray[np.float64]
    C: NDArray[np.float64]
    K: NDArray[np.float64]
    dampers: Sequence[tuple[int, int]] = ()
    L_s: ArrayLike | None = None
    coordinates: str = "relative"
    floor_names: Sequence[str] | None = None
    name: str = ""
    stories: Sequence[Any] | None = None
    p_delta: PDelta | None = None
    G_s: NDArray[np.float64] = field(init=False)
    D_s: NDArray[np.float64] = field(init=False)

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        M = as_matrix("M", self.M)
        n = M.shape[0]
        C = as_matrix("C", self.C, n, n)
        K = as_matrix("K", self.K, n, n)
        diag = np.diag(M)
        if np.any(diag <= 0):
            i = int(np.argmax(diag <= 0))
            raise ParameterError(
                f"argument `M`: mass M[{i},{i}] = {diag[i]:.6g} must be positive", argument="M")
        M = symmetric("M", M)
        positive_definite("M", M)
        K = symmetric("K", K)
        positive_definite("K", K)
        C = symmetric("C", C)
        positive_semidefinite("C", C)
        L = np.ones(n) if self.L_s is None else as_vector("L_s", self.L_s, n)
        if not isinstance(self.coordinates, str) or self.coordinates not in COORDINATES:
            raise ParameterError(f"argument `coordinates` = {self.coordinates!r}: use "
                                 "'relative' or 'absolute'", argument="coordinates")
        if self.floor_names is None:
            names = tuple(f"floor {i + 1}" for i in range(n))
        else:
            names = tuple(str(x) for x in self.floor_names)
            if len(names) != n:
                raise ShapeError(f"argument `floor_names` has {len(names)} names for {n} "
                                 "degrees of freedom", argument="floor_names")
        pairs = _damper_pairs(self.dampers, n)
        D = np.zeros((len(pairs), n))
        for j, (a, b) in enumerate(pairs):
            if b > 0:
                D[j, b - 1] += 1.0
            if a > 0:
                D[j, a - 1] -= 1.0
        for key, value in (("M", M), ("C", C), ("K", K), ("L_s", L), ("D_s", D),
                           ("G_s", 0.0 - D.T)):
            set_(self, key, _readonly(value))
        set_(self, "dampers", pairs)
        set_(self, "floor_names", names)
        set_(self, "name", str(self.name))
        if self.stories is not None:
            set_(self, "stories", check_stories(self.stories, K))
        if self.p_delta is not None:
            if not isinstance(self.p_delta, PDelta):
                raise ParameterError(f"argument `p_delta` = {self.p_delta!r} must be a "
                                     "mrctl.structures.PDelta", argument="p_delta")
            set_(self, "p_delta", self.p_delta.resolve(M))

    def __repr__(self) -> str:
        extra = ", yielding" if self.is_yielding else ""
        return (f"Structure({self.name!r}, n_dof={self.n_dof}, dampers={self.dampers}, "
                f"coordinates={self.coordinates!r}{extra})")

    @property
    def is_yielding(self) -> bool:
        """Whether a story has a hysteretic spring or P-Delta is on."""
        springs = self.stories is not None and any(s is not None for s in self.stories)
        return springs or self.p_delta is not None

    @property
    def yield_drifts(self) -> NDArray[np.float64]:
        """Yield drift of each story's spring (m; NaN for linear stories)."""
        items = self.stories or (None,) * self.n_dof
        return np.array([np.nan if s is None else s.yield_drift for s in items])

    @property
    def p_delta_theta(self) -> NDArray[np.float64]:
        """P-Delta coefficients ``P_j / h_j`` per story (N/m; zeros without P-Delta)."""
        return np.zeros(self.n_dof) if self.p_delta is None else self.p_delta.theta

    def with_stories(self, stories: Sequence[Any] | None,
                     p_delta: PDelta | None = None) -> Structure:
        """The same structure with yielding story springs (and P-Delta).

        Each spring takes over its initial stiffness of its story (see
        `mrctl.structures.stories`); ``with_stories(None)`` is the linear structure.

        Examples
        --------
        >>> from mrctl.structures import BilinearStory, presets
        >>> s = presets.three_story()
        >>> k = [4271e3, 5661e3, 5661e3]  # story stiffnesses of 4.18 (kN/m as N/m)
        >>> y = s.with_stories([BilinearStory(k0=ki, fy=50e3, b=0.05) for ki in k])
        >>> y.is_yielding, y.yield_drifts.round(4)
        (True, array([0.0117, 0.0088, 0.0088]))
        """
        return dataclasses.replace(self, stories=stories, p_delta=p_delta)

    def linear(self) -> Structure:
        """The structure without story springs and P-Delta (its small-drift model)."""
        return dataclasses.replace(self, stories=None, p_delta=None)

    def respond(self, excitation: Any, **kwargs: Any) -> Any:
        """Open-loop response to a record and prescribed forces; see
        `mrctl.structures.respond`."""
        from .response import respond

        return respond(self, excitation, **kwargs)

    @property
    def n_dof(self) -> int:
        """Number of degrees of freedom ``n``."""
        return int(self.M.shape[0])

    @property
    def n_dampers(self) -> int:
        """Number of dampers ``n_d``."""
        return len(self.dampers)

    @property
    def total_mass(self) -> float:
        """``L_s^T M L_s`` (kg): the sum of the floor masses for a shear building."""
        L = cast("NDArray[np.float64]", self.L_s)  # an array after __post_init__
        return float(L @ self.M @ L)

    @property
    def weight(self) -> float:
        """Building weight ``W = g L_s^T M L_s`` (N), the normalizer of J5 (Table 5.1)."""
        return G * self.total_mass

    @property
    def drift_matrix(self) -> NDArray[np.float64]:
        """``T`` with drifts ``T q``: ``q_1``, ``q_2 - q_1``, ... (a chain from the ground)."""
        n = self.n_dof
        return np.eye(n) - np.eye(n, k=-1)

    def modes(self) -> ModalProperties:
        """Natural frequencies, mode shapes, damping ratios and participation factors.

        Returns
        -------
        ModalProperties
            See `mrctl.structures.modal.ModalProperties`.

        Examples
        --------
        >>> from mrctl.structures import presets
        >>> presets.six_story().modes().frequencies.round(2)
        array([ 1.33,  3.91,  6.27,  8.26,  9.77, 10.72])
        """
        return modal_analysis(self.M, self.C, self.K, cast("NDArray[np.float64]", self.L_s))

    def to_state_space(self, outputs: Sequence[str] = DEFAULT_OUTPUTS,
                       coordinates: str | None = None) -> StateSpace:
        """State-space model ``(A, B, C, D)``; see `mrctl.structures.state_space.state_space`.

        State ``[q; q']``; inputs ``[a_g, f_1 ... f_nd]`` in relative coordinates,
        ``[x_g, v_g, f_1 ... f_nd]`` in absolute ones; outputs in the order of
        ``outputs`` (default: relative displacements, relative velocities, drifts,
        absolute accelerations, ``n`` rows each).

        Examples
        --------
        >>> from mrctl.structures import presets
        >>> ss = presets.three_story().to_state_space()
        >>> len(ss.output_names), ss.output_names[-1]
        (12, 'acceleration[floor 3]')
        """
        return state_space(self, outputs, coordinates)

    def to_control(self, outputs: Sequence[str] = DEFAULT_OUTPUTS,
                   coordinates: str | None = None) -> Any:
        """The state space of `to_state_space` as a python-control ``StateSpace``.

        Inputs ``ag`` (ground acceleration, m/s^2; ``xg``, ``vg`` in absolute
        coordinates) and ``f[j]`` (damper forces, N, resisting); outputs named by block,
        0-based: ``q[i]``, ``qd[i]`` (relative displacement, velocity), ``drift[i]``,
        ``acc[i]`` (absolute acceleration), ``stroke[j]``, ``stroke_velocity[j]``
        (see `mrctl.structures.state_space.SIGNALS`).

        Examples
        --------
        >>> from mrctl.structures import presets
        >>> sys = presets.three_story().to_control(["drift", "acceleration"])
        >>> sys.output_labels[:4]
        ['drift[0]', 'drift[1]', 'drift[2]', 'acc[0]']
        """
        return state_space(self, outputs, coordinates).to_control()

    def to_scipy(self, outputs: Sequence[str] = DEFAULT_OUTPUTS,
                 coordinates: str | None = None) -> Any:
        """The state space of `to_state_space` as a ``scipy.signal.StateSpace``
        (inputs and outputs in the order of `to_control`).

        Examples
        --------
        >>> from mrctl.structures import presets
        >>> presets.three_story().to_scipy(["drift"]).C.shape
        (3, 6)
        """
        return state_space(self, outputs, coordinates).to_scipy()

    def with_dampers(self, dampers: Sequence[tuple[int, int]]) -> Structure:
        """The same structure with other dampers (e.g. ``[]`` for none).

        Examples
        --------
        >>> from mrctl.structures import presets
        >>> presets.three_story().with_dampers([]).n_dampers
        0
        """
        return dataclasses.replace(self, dampers=dampers)
