r"""The seed's mixed H2/Hinf problem for the 3-story building (7.30), in SI.

From `mrctl.structures.presets.three_story` (``M``, ``C``, ``K`` in kg, N s/m, N/m;
``G_s = [-1, 0, 0]^T``, the damper between the ground and floor 1), with relative
coordinates ``x = [q; q']`` (m, m/s) and the ground acceleration ``w = a_g`` (m/s^2):

.. math::

    A = \begin{bmatrix} 0 & I \\ -M^{-1}K & -M^{-1}C \end{bmatrix}, \;
    B_1 = \begin{bmatrix} 0 \\ M^{-1}G_s \end{bmatrix}, \;
    B_2 = \begin{bmatrix} 0 \\ -L_s \end{bmatrix}, \;
    C_1 = \begin{bmatrix} 0 & \Lambda_1 \\ -\Lambda_2 M^{-1}K & -\Lambda_2 M^{-1}C
    \end{bmatrix}, \;
    D_{11} = \begin{bmatrix} 0 \\ \Lambda_2 M^{-1}G_s \end{bmatrix},

``D12 = 0``, ``C2 = [-M^{-1}K, -M^{-1}C]``, ``D21 = M^{-1}G_s``, ``S1 = I``, ``S2 = I``,
``Lambda_1 = diag(500, 500, 500)``, ``Lambda_2 = diag(500, 150, 1000)``.

So ``y_c = [Lambda_1 q'; Lambda_2 a_abs]`` (relative velocities in m/s, absolute
accelerations in m/s^2, weighted), and the measured output ``y_o = a_abs``: the
absolute accelerations of floors 1, 2, 3 (m/s^2), in that order. ``u`` is the desired
damper force (N), the damper's resisting force of `mrctl.structures` (positive for a
positive elongation rate of the first story): the gain ``K`` (1 x 3, N s^2/m) gives
``f_desired = K @ [a_abs1, a_abs2, a_abs3]``. The seed's units differ only in the
initial state of 7.3 (in and in/s, docs/seed-readings.md #15), converted here, and its unit-free
gain 7.31 (seed: ``K = [493.90, -4.20, -95.95]``, ``gamma = 131``; docs/seed-readings.md #12: the
bound cannot hold, every stabilized loop has ``||T(0)|| = ||Lambda_2 L_s|| = 1128``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, cast

import numpy as np
import scipy.linalg as sla
from numpy.typing import NDArray

from ..structures import presets as structure_presets
from .problem import Plant

if TYPE_CHECKING:
    from .design import MixedDesign

__all__ = ["three_story_problem", "three_story_design", "ThreeStoryProblem", "gain_signals",
           "LAMBDA_1",
           "LAMBDA_2", "X0_SEED", "SEED_GAMMA", "SEED_K", "SEED_J0", "INCH"]

_M = NDArray[np.float64]
#: ``(A, B1, B2, C1, D11, D12, C2, D21, S1, S2)``.
_PlantMatrices = tuple[_M, _M, _M, _M, _M, _M, _M, _M, _M, _M]

INCH = 0.0254  # m per inch

#: Weights of the controlled output (7.30).
LAMBDA_1 = np.diag([500.0, 500.0, 500.0])
LAMBDA_2 = np.diag([500.0, 150.0, 1000.0])

#: Initial state of 7.3 for J0: [0.005, 0.008, 0.01] in and [0.5, 0.8, 1] in/s.
X0_SEED = INCH * np.array([0.005, 0.008, 0.01, 0.5, 0.8, 1.0])

#: The seed's result (7.31 and the text after 7.31); reported, not reproduced.
SEED_GAMMA = 131.0
SEED_K = np.array([[493.90, -4.20, -95.95]])
SEED_J0 = 1.02e9


@dataclass(frozen=True, eq=False)
class ThreeStoryProblem:
    """The plant of 7.30 with names for its signals.

    Attributes
    ----------
    plant : Plant
    x0 : ndarray, shape (6,)
        The seed's initial state (m, m/s).
    state_names, measured_names, input_names, disturbance_names, controlled_names : tuple
    """

    plant: Plant
    x0: NDArray[np.float64]
    state_names: tuple[str, ...]
    measured_names: tuple[str, ...]
    input_names: tuple[str, ...]
    disturbance_names: tuple[str, ...]
    controlled_names: tuple[str, ...]

    def matrices(self) -> _PlantMatrices:
        """``(A, B1, B2, C1, D11, D12, C2, D21, S1, S2)``, the arguments of
        `mrctl.lmi.mixed_h2_hinf_sof`."""
        p = self.plant
        return (p.A, p.B1, p.B2, p.C1, p.D11, p.D12, p.C2, p.D21, p.S1, p.S2)


def three_story_problem() -> ThreeStoryProblem:
    """The 3-story problem of 7.30 in SI (see the module docstring).

    Examples
    --------
    >>> prob = three_story_problem()
    >>> prob.plant.dims, prob.measured_names[0]
    ((6, 1, 1, 6, 3), 'acceleration[floor 1] (m/s^2, absolute)')
    """
    s = structure_presets.three_story()
    M, C, K, G = s.M, s.C, s.K, s.G_s
    L = cast("NDArray[np.float64]", s.L_s)  # an array after Structure.__post_init__
    n = s.n_dof
    mk, mc, mg = (sla.cho_solve(sla.cho_factor(M), X) for X in (K, C, G))
    Z, I = np.zeros((n, n)), np.eye(n)
    plant = Plant(
        A=np.block([[Z, I], [-mk, -mc]]),
        B1=np.vstack([np.zeros_like(mg), mg]),
        B2=np.concatenate([np.zeros(n), -L])[:, None],
        C1=np.block([[Z, LAMBDA_1], [-LAMBDA_2 @ mk, -LAMBDA_2 @ mc]]),
        D11=np.vstack([np.zeros_like(mg), LAMBDA_2 @ mg]),
        D12=np.zeros((2 * n, 1)),
        C2=np.hstack([-mk, -mc]),
        D21=mg,
        S1=np.eye(2 * n),
        S2=np.eye(s.n_dampers),
    )
    floors = cast("tuple[str, ...]", s.floor_names)
    return ThreeStoryProblem(
        plant=plant,
        x0=X0_SEED.copy(),
        state_names=tuple(f"q[{f}] (m)" for f in floors)
        + tuple(f"q'[{f}] (m/s)" for f in floors),
        measured_names=tuple(f"acceleration[{f}] (m/s^2, absolute)" for f in floors),
        input_names=("f[0-1] (N, desired damper force)",),
        disturbance_names=("a_g (m/s^2)",),
        controlled_names=tuple(f"500 q'[{f}]" for f in floors)
        + tuple(f"{lam:g} acceleration[{f}]" for lam, f in zip(np.diag(LAMBDA_2), floors)),
    )


def gain_signals() -> dict[str, tuple[str, ...] | str]:
    """What a gain ``K`` of the 3-story problem multiplies and what it gives.

    Returns
    -------
    dict
        ``"inputs"``: the measured outputs ``K`` multiplies, in the order of ``C2`` (the
        absolute floor accelerations in m/s^2, `mrctl.closed_loop` ``Measurements.acc``
        order); ``"output"``: the desired damper force (N, resisting-force sign).

    Examples
    --------
    >>> gain_signals()["inputs"][2]
    'acceleration[floor 3] (m/s^2, absolute)'
    """
    prob = three_story_problem()
    return {"inputs": prob.measured_names, "output": prob.input_names[0]}


def three_story_design(mode: str = "mixed") -> MixedDesign:
    """The verified design of 7.30 (``x0`` of 7.3 for ``J0``); see `gain_signals`.

    Parameters
    ----------
    mode : {"mixed", "hinf"}

    Returns
    -------
    MixedDesign
        ``K`` (1 x 3) maps the absolute floor accelerations (m/s^2, floors 1-3) to the
        desired damper force (N).
    """
    from .design import mixed_h2_hinf_sof

    prob = three_story_problem()
    return mixed_h2_hinf_sof(*prob.matrices(), mode=mode, x0=prob.x0)
