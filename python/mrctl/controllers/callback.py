"""`Callback`: a user's own controller, any Python callable ``fn(t, y) -> v`` called at
the controller period from the Rust loop.

The loop runs in Rust with the GIL released; at each sample it takes the GIL for the
call only. ``y`` is a new float64 array of the chosen measurements (``outputs``, in
order: by default every floor's relative displacement, then velocity, then absolute
acceleration, then every device's applied force: ``[q_1 .. q_n, q'_1 .. q'_n,
a_1 .. a_n, f_1 .. f_nd]``, SI units); ``v`` is one command per device (V for an MR
damper, N for an actuator; a float when there is one device), clipped by the loop to
each device's range. A callable with a ``reset()`` method is reset at the start of each
run. An exception raised in ``fn`` stops the run with a `ControllerError` naming the
time (the exception chained); a command of the wrong shape or not finite stops it with
a `ShapeError` or `NonFiniteError`; Ctrl-C stops it with ``KeyboardInterrupt``.

Cost: a call costs a few microseconds of Python (``benches/bench_controllers.py``
times it next to the Rust controllers), so a callback at every 5e-4 s step of a
54 s record adds a few tenths of a second.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from .. import _core
from ..exceptions import ParameterError, SettingError
from ._checks import period_or_none
from .base import Controller

__all__ = ["Callback", "DEFAULT_OUTPUTS", "GROUPS"]

#: The measurements ``y`` holds by default, each group whole.
DEFAULT_OUTPUTS = ("q", "qd", "acc", "force")

#: Output names, and the measured channel group each reads.
GROUPS = {"q": "q", "qd": "qd", "acc": "acc", "drift": "q", "drift_velocity": "qd",
          "abs_q": "q", "abs_qd": "qd", "force": "force", "force_physical": "force_physical",
          "ag": "ag", "vg": "vg", "xg": "xg"}


class Callback(Controller):
    """``v = fn(t, y)`` at every sample (see the module docstring).

    Parameters
    ----------
    fn : callable
        ``fn(t, y) -> v``: ``t`` the sample time (s), ``y`` a 1-D float64 array of the
        ``outputs``; returns one command per device (array-like or float).
    period : float, optional
        Sampling period (s), a multiple of the integration step; None (default)
        samples every step.
    outputs : sequence of str or (str, int)
        What ``y`` holds, in order: a name of `GROUPS` for the whole group (every
        floor, every device, or the one ground value), or ``(name, index)`` for one
        floor or device (0-based). Default `DEFAULT_OUTPUTS`.
    name : str
        The name it reports.

    Examples
    --------
    A velocity feedback on the first floor through the damper model's command:

    >>> from mrctl import records, simulate, structures
    >>> from mrctl.controllers import Callback
    >>> from mrctl.dampers import presets
    >>> on = Callback(lambda t, y: 5.0 if y[0] * y[1] > 0 else 0.0, period=1e-3,
    ...               outputs=[("qd", 0), ("force", 0)])
    >>> r = simulate(structures.presets.three_story(), [presets.rd1005()], on,
    ...              records.bundled("el-centro").scaled(0.4), s_l=7.25, s_f=60.0)
    >>> bool(r.indices["J1"] < 1 and r.indices["J2"] < 1)
    True
    """

    def __init__(self, fn: Callable[[float, np.ndarray], Any], period: float | None = None,
                 *, outputs: Sequence[str | tuple[str, int]] = DEFAULT_OUTPUTS,
                 name: str = "callback") -> None:
        if not callable(fn):
            raise ParameterError("argument `fn` must be callable as fn(t, y) -> v",
                                 argument="fn")
        spec: list[tuple[str, int | None]] = []
        for item in outputs:
            index: Any
            key, index = (item, None) if isinstance(item, str) else tuple(item)
            if key not in GROUPS:
                raise SettingError(f"argument `outputs` has {key!r}: expected one of "
                                   f"{', '.join(GROUPS)}", argument="outputs")
            if index is not None and (isinstance(index, bool) or int(index) != index
                                      or index < 0):
                raise SettingError(f"argument `outputs` index {index!r} must be an integer "
                                   ">= 0", argument="outputs")
            spec.append((key, None if index is None else int(index)))
        self.fn = fn
        self.outputs = spec
        self.period = period_or_none(period)
        self.name = name
        self.requires = tuple(sorted({GROUPS[k] for k, _ in spec}))
        self._law = _core.Callback(fn, period=self.period, outputs=spec)
