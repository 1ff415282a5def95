"""First-order (state-space) form of a structure with ground motion and damper inputs."""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, cast

import numpy as np
from numpy.typing import NDArray

from ..exceptions import ParameterError

if TYPE_CHECKING:
    import scipy.signal

    from .structure import Structure

__all__ = ["StateSpace", "state_space", "OUTPUTS", "DEFAULT_OUTPUTS", "SIGNALS"]

#: Output blocks `state_space` can produce, each one row per floor (per damper for
#: the ``damper_*`` blocks).
OUTPUTS = ("displacement", "velocity", "drift", "acceleration",
           "damper_displacement", "damper_velocity")
DEFAULT_OUTPUTS = ("displacement", "velocity", "drift", "acceleration")

#: Signal names of each output block in `StateSpace.to_control` (``name[i]``, 0-based:
#: the measured-output names of `mrctl.controllers.LinearFeedback` where it has them).
SIGNALS = {"displacement": "q", "velocity": "qd", "drift": "drift", "acceleration": "acc",
           "damper_displacement": "stroke", "damper_velocity": "stroke_velocity"}


@dataclass(frozen=True, eq=False)
class StateSpace:
    r"""A continuous linear model ``x' = A x + B u``, ``y = C x + D u``.

    Unpacks as ``A, B, C, D = model``; the names say what each row and column is.

    Attributes
    ----------
    A, B, C, D : ndarray
        State, input, output and feedthrough matrices.
    state_names, input_names, output_names : tuple of str
        One name per state, input and output.
    coordinates : str
        ``"relative"`` or ``"absolute"``: what the displacement states are.

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> A, B, C, D = presets.three_story().to_state_space(outputs=["drift"])
    >>> A.shape, B.shape, C.shape, D.shape
    ((6, 6), (6, 2), (3, 6), (3, 2))
    """

    A: NDArray[np.float64]
    B: NDArray[np.float64]
    C: NDArray[np.float64]
    D: NDArray[np.float64]
    state_names: tuple[str, ...]
    input_names: tuple[str, ...]
    output_names: tuple[str, ...]
    coordinates: str

    def __iter__(self) -> Iterator[NDArray[np.float64]]:
        return iter((self.A, self.B, self.C, self.D))

    def signal_names(self) -> tuple[tuple[str, ...], tuple[str, ...], tuple[str, ...]]:
        """``(states, inputs, outputs)`` as python-control signal names ``name[i]``
        (0-based): states ``q[i]``, ``qd[i]`` (``qa``, ``qad`` in absolute coordinates),
        inputs ``ag`` (or ``xg``, ``vg``) and ``f[j]``, outputs by `SIGNALS`."""
        n = self.A.shape[0] // 2
        q = "qa" if self.coordinates == "absolute" else "q"
        states = tuple(f"{q}[{i}]" for i in range(n)) + tuple(f"{q}d[{i}]" for i in range(n))
        ground = ("xg", "vg") if self.coordinates == "absolute" else ("ag",)
        inputs = ground + tuple(f"f[{j}]" for j in range(self.B.shape[1] - len(ground)))
        outputs: list[str] = []
        count: dict[str, int] = {}
        for name in self.output_names:
            key = SIGNALS[name.split("[", 1)[0]]
            outputs.append(f"{key}[{count.get(key, 0)}]")
            count[key] = count.get(key, 0) + 1
        return states, inputs, tuple(outputs)

    def to_control(self) -> Any:
        """This model as a python-control ``StateSpace`` (continuous), with the signal
        names of `signal_names`.

        Raises
        ------
        ImportError
            If python-control is not installed.

        Examples
        --------
        >>> from mrctl.structures import presets
        >>> sys = presets.three_story().to_state_space(["drift"]).to_control()
        >>> sys.input_labels, sys.output_labels
        (['ag', 'f[0]'], ['drift[0]', 'drift[1]', 'drift[2]'])
        """
        try:
            import control  # noqa: PLC0415 (optional dependency)
        except ImportError:  # pragma: no cover - python-control is a test dependency
            raise ImportError("StateSpace.to_control needs python-control "
                              "(pip install control)") from None
        states, inputs, outputs = self.signal_names()
        return control.ss(self.A, self.B, self.C, self.D, states=list(states),
                          inputs=list(inputs), outputs=list(outputs))

    def to_scipy(self) -> scipy.signal.StateSpace:
        """This model as a continuous ``scipy.signal.StateSpace`` (``lti``); the signal
        order is that of `signal_names`.

        Examples
        --------
        >>> from mrctl.structures import presets
        >>> sys = presets.three_story().to_state_space(["acceleration"]).to_scipy()
        >>> sys.A.shape, sys.B.shape, sys.C.shape
        ((6, 6), (6, 2), (3, 6))
        """
        import scipy.signal  # slow to import: on first use

        return scipy.signal.StateSpace(self.A, self.B, self.C, self.D)

    def output_slice(self, block: str) -> slice:
        """Rows of the output block ``block`` (e.g. ``"drift"``) in ``C`` and ``D``.

        Raises
        ------
        ParameterError
            If the model has no such block (``block``).
        """
        rows = [i for i, name in enumerate(self.output_names)
                if name.split("[", 1)[0] == block]
        if not rows:
            raise ParameterError(f"no output block {block!r} in this model", argument="block")
        return slice(rows[0], rows[-1] + 1)


def state_space(structure: Structure, outputs: Sequence[str] = DEFAULT_OUTPUTS,
                coordinates: str | None = None) -> StateSpace:
    r"""State-space model of ``structure`` with state ``x = [q; q']``.

    Relative coordinates (4.12, 4.15), inputs ``u = [a_g, f_1 ... f_nd]``:

    .. math::

        M \ddot q + C \dot q + K q = G_s f - M L_s \ddot x_g .

    Absolute coordinates (4.1-4.5, ``q_a = q + L_s x_g``), inputs
    ``u = [x_g, v_g, f_1 ... f_nd]`` (ground displacement and velocity):

    .. math::

        M \ddot q_a + C \dot q_a + K q_a = G_s f + C L_s \dot x_g + K L_s x_g .

    Both describe the same motion with the same ``M, C, K, G_s``.

    Parameters
    ----------
    structure : Structure
        The structure.
    outputs : sequence of str
        Output blocks, in this order, from ``"displacement"`` and ``"velocity"``
        (relative to the ground), ``"drift"`` (``q_i - q_{i-1}``, ``q_0`` the ground),
        ``"acceleration"`` (absolute), ``"damper_displacement"`` and
        ``"damper_velocity"`` (``D_s q``, ``D_s q'``, the dampers' elongations).
    coordinates : {"relative", "absolute"}, optional
        Coordinates of the state; default the structure's own.

    Returns
    -------
    StateSpace

    Raises
    ------
    ParameterError
        For an unknown output block (``outputs``) or coordinate system (``coordinates``).

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> ss = state_space(presets.three_story(), outputs=["drift", "acceleration"])
    >>> ss.input_names
    ('a_g', 'f[0-1]')
    >>> ss.output_names[:2]
    ('drift[floor 1]', 'drift[floor 2]')
    """
    coords = structure.coordinates if coordinates is None else coordinates
    if coords not in ("relative", "absolute"):
        raise ParameterError(f"coordinates = {coords!r}: use 'relative' or 'absolute'",
                             argument="coordinates")
    outputs = [outputs] if isinstance(outputs, str) else list(outputs)
    for block in outputs:
        if block not in OUTPUTS:
            raise ParameterError(f"unknown output {block!r}; choose from {OUTPUTS}",
                                 argument="outputs")
    M, C, K, G, D_s = structure.M, structure.C, structure.K, structure.G_s, structure.D_s
    # Structure.__post_init__ makes L_s an array and floor_names a tuple.
    L = cast("NDArray[np.float64]", structure.L_s)
    n, nd = structure.n_dof, structure.n_dampers
    import scipy.linalg as sla  # on first use: slow to import

    with np.errstate(all="ignore"):
        minv = sla.cho_solve(sla.cho_factor(M), np.hstack([K, C, G, np.column_stack([L])]))
    if not np.all(np.isfinite(minv)):
        raise ParameterError("argument `structure`: M^-1 K, M^-1 C or M^-1 G overflows double "
                             "precision (masses too small against the stiffness; check the "
                             "units)", argument="structure")
    minv_k, minv_c, minv_g = minv[:, :n], minv[:, n:2 * n], minv[:, 2 * n:2 * n + nd]
    Z, I = np.zeros((n, n)), np.eye(n)
    A = np.block([[Z, I], [-minv_k, -minv_c]])
    # Ground inputs: relative -> a_g; absolute -> x_g, v_g.
    if coords == "relative":
        ground = -L[:, None]
        ground_names: tuple[str, ...] = ("a_g",)
        disp_g = np.zeros((n, 1))  # q (relative) = state
        vel_g = np.zeros((n, 1))
    else:
        ground = np.column_stack([minv_k @ L, minv_c @ L])
        ground_names = ("x_g", "v_g")
        disp_g = np.column_stack([-L, np.zeros(n)])  # q = q_a - L x_g
        vel_g = np.column_stack([np.zeros(n), -L])  # q' = q_a' - L v_g
    ng = len(ground_names)
    B = np.vstack([np.zeros((n, ng + nd)), np.hstack([ground, minv_g])])
    acc_d = np.hstack([np.zeros((n, ng)) if coords == "relative" else ground, minv_g])
    zero_f = np.zeros((n, nd))
    T = structure.drift_matrix
    blocks = {
        "displacement": (np.hstack([I, Z]), np.hstack([disp_g, zero_f])),
        "velocity": (np.hstack([Z, I]), np.hstack([vel_g, zero_f])),
        "drift": (np.hstack([T, Z]), np.hstack([T @ disp_g, zero_f])),
        "acceleration": (np.hstack([-minv_k, -minv_c]), acc_d),
        "damper_displacement": (np.hstack([D_s, np.zeros((nd, n))]),
                                np.hstack([D_s @ disp_g, np.zeros((nd, nd))])),
        "damper_velocity": (np.hstack([np.zeros((nd, n)), D_s]),
                            np.hstack([D_s @ vel_g, np.zeros((nd, nd))])),
    }
    floors = cast("tuple[str, ...]", structure.floor_names)
    dampers = tuple(f"{a}-{b}" for a, b in structure.dampers)
    out_c, out_d, names = [], [], []
    for block in outputs:
        c, d = blocks[block]
        out_c.append(c)
        out_d.append(d)
        labels = dampers if block.startswith("damper_") else floors
        names += [f"{block}[{label}]" for label in labels]
    q = "q_a" if coords == "absolute" else "q"
    return StateSpace(
        A=A,
        B=B,
        C=np.vstack(out_c) if out_c else np.zeros((0, 2 * n)),
        D=np.vstack(out_d) if out_d else np.zeros((0, ng + nd)),
        state_names=tuple(f"{q}[{f}]" for f in floors) + tuple(f"{q}'[{f}]" for f in floors),
        input_names=ground_names + tuple(f"f[{d}]" for d in dampers),
        output_names=tuple(names),
        coordinates=coords,
    )
