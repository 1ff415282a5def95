"""`ClosedLoop`: the closed loop stepped by the caller, one controller period at a
time (co-simulation, real-time hybrid testing, a user's own outer loop).

The same engine as `simulate` (``mr_core::closed_loop::ClosedLoop``): stepping a
record to its end gives the bits of `simulate` (tests/test_closed_loop_stepping.py). Without a
record the caller gives the ground acceleration at the end of each period (linear from
the previous one). A device `mrctl.devices.ExternalForce` takes its force from the
caller each period, held over it; the caller reads what the device sees (``x_p``,
``xdot_p``) and the command the controller gave it (``v``).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import _core
from .._validate import float_array, real
from ..dampers import Damper
from ..exceptions import DivergenceError, ShapeError
from ..records import Record
from ..structures import Structure
from .result import SimulationResult
from .settings import Settings
from .simulate import named, resolve, result, run_args, settings_of, state_names, story_state_names

__all__ = ["ClosedLoop", "LoopOutputs"]


@dataclass(frozen=True)
class LoopOutputs:
    """The loop's values at one time (SI).

    Attributes
    ----------
    t : float
        Time (s).
    q, qd, acc : ndarray, shape (n,)
        Relative displacement (m), velocity (m/s), absolute acceleration (m/s^2).
    force, force_physical : ndarray, shape (n_d,)
        Device forces as applied (``S_F f``) and physical (N).
    v : ndarray, shape (n_d,)
        The commands held from now on (V, A, or N for an actuator); for an external
        device, the command its controller gave it.
    x_p, xdot_p : ndarray, shape (n_d,)
        The displacement (m) and velocity (m/s) each device sees (its elongation over
        ``S_L``, or the RTHT actuator's piston).
    """

    t: float
    q: NDArray[np.float64]
    qd: NDArray[np.float64]
    acc: NDArray[np.float64]
    force: NDArray[np.float64]
    force_physical: NDArray[np.float64]
    v: NDArray[np.float64]
    x_p: NDArray[np.float64]
    xdot_p: NDArray[np.float64]


def _outputs(d: dict[str, Any]) -> LoopOutputs:
    return LoopOutputs(**{k: d[k] for k in LoopOutputs.__dataclass_fields__})


class ClosedLoop:
    """A structure, its devices, a controller and settings, stepped by the caller.

    Parameters
    ----------
    structure : mrctl.structures.Structure
        In relative coordinates.
    devices : sequence of mrctl.dampers.Damper
        One device per damper location (MR dampers, `mrctl.devices.IdealActuator`,
        `mrctl.devices.ExternalForce`, ...).
    controller : controller object or str
        As in `mrctl.simulate`.
    settings : mrctl.Settings, optional
        The run's settings; ``**keywords`` replace single settings.
    excitation : mrctl.records.Record or (t, a_g), optional
        A record to step through; None (default): the caller gives the ground
        acceleration with each `step`.
    ag0 : float
        With a caller-given ground acceleration, its value at ``t = 0`` (m/s^2).

    Examples
    --------
    >>> import numpy as np
    >>> from mrctl import ClosedLoop, structures
    >>> from mrctl.controllers import Passive
    >>> from mrctl.dampers import presets
    >>> cl = ClosedLoop(structures.presets.three_story(), [presets.rd1005()],
    ...                 Passive(5.0, period=1e-3), s_l=7.25, s_f=60.0)
    >>> for k in range(1, 101):                 # 0.1 s of a 2 Hz ground motion
    ...     out = cl.step(ag=np.sin(2 * np.pi * 2.0 * 1e-3 * k))
    >>> round(cl.t, 6), cl.steps_per_period, out.v.tolist()
    (0.1, 2, [5.0])
    """

    def __init__(self, structure: Structure, devices: Sequence[Damper], controller: Any,
                 settings: Settings | None = None, *,
                 excitation: Record | tuple[ArrayLike, ArrayLike] | None = None,
                 ag0: float = 0.0, **keywords: Any) -> None:
        s = settings_of(settings, keywords)
        s.validate()
        self.structure = structure
        self.devices = list(devices)
        self.controller = resolve(controller, structure, self.devices, s)
        self.settings = s
        self._names = state_names(structure.n_dof, self.devices)
        if s.actuator == "ideal":
            self._names += story_state_names(structure)
        run = run_args(structure, self.devices, self.controller, excitation, s)
        self._cl = _core.ClosedLoop(run, ag0=float(ag0))

    def _call(self, fn: Callable[..., Any], *args: Any) -> Any:
        try:
            return fn(*args)
        except DivergenceError as e:
            raise named(e, self._names) from None

    def reset(self) -> None:
        """Back to rest at the start (the controller reset, the histories cleared)."""
        self._call(self._cl.reset)

    def step(self, ag: float | None = None, force: ArrayLike | None = None) -> LoopOutputs:
        """One controller period.

        Parameters
        ----------
        ag : float, optional
            The ground acceleration at the end of the period (m/s^2), without a record;
            None on a record.
        force : array_like, optional
            The forces of the external devices (N, one per `mrctl.devices.ExternalForce`,
            in device order), held over the period; None keeps the last ones.

        Returns
        -------
        LoopOutputs
            At the end of the period.

        Raises
        ------
        ShapeError
            ``ag`` or ``force`` not real numbers (booleans, complex, strings) or
            ``force`` not 1-D, named.
        """
        a = None if ag is None else real("ag", ag, finite=False, error=ShapeError)
        f = None
        if force is not None:
            fa = np.atleast_1d(float_array("force", force))
            if fa.ndim != 1:
                raise ShapeError(f"argument `force` must be 1-D, got shape {fa.shape}",
                                 argument="force")
            f = fa.tolist()
        return _outputs(self._call(self._cl.step, a, f))

    def advance(self, n: int, ag: ArrayLike | None = None,
                force: ArrayLike | None = None) -> LoopOutputs:
        """``n`` controller periods: ``ag`` their end accelerations (``n`` values,
        without a record), ``force`` the external forces per period ``(n, n_ext)`` or
        for all of them ``(n_ext,)``. Returns the outputs at the end; the histories are
        in `result`."""
        a = None if ag is None else np.asarray(ag, float)
        f = None if force is None else np.asarray(force, float)
        return _outputs(self._call(self._cl.advance, int(n), a, f))

    def advance_to_end(self) -> LoopOutputs:
        """On to the end of the record."""
        return _outputs(self._call(self._cl.advance_to_end))

    @property
    def outputs(self) -> LoopOutputs:
        """The values at the current time."""
        return _outputs(self._cl.outputs())

    @property
    def state(self) -> NDArray[np.float64]:
        """The continuous state, in the order of `state_names`."""
        return self._cl.state

    @property
    def state_names(self) -> list[str]:
        """``q[i]``, ``qd[i]``, ``damper[j].<state>``; RTHT actuator states follow, then
        a yielding structure's ``story[j].<state>``."""
        return list(self._names)

    @property
    def t(self) -> float:
        """The current time (s)."""
        return self._cl.t

    @property
    def steps(self) -> int:
        """Integration steps taken."""
        return self._cl.steps

    @property
    def steps_per_period(self) -> int:
        """Integration steps per controller period."""
        return self._cl.steps_per_period

    @property
    def period(self) -> float:
        """The controller period (s)."""
        return self.steps_per_period * self.settings.dt

    @property
    def external(self) -> list[bool]:
        """Per device: whether its force comes from the caller."""
        return self._cl.external

    def result(self) -> SimulationResult:
        """Histories (at ``settings.decimate``), peaks and J3-J6 so far."""
        return result(self._cl.result(), self.structure, 0.0, self.settings)
