"""The behaviour every damper model shares: validation, simulation, state access."""

from __future__ import annotations

import math
import numbers
from typing import Any, ClassVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import float_array, is_bool, is_complex, is_integer, real, show
from ..exceptions import NonFiniteError, ParameterError, SettingError, ShapeError

__all__ = ["Damper", "as_history"]

METHODS = ("rk4", "dopri5", "rosenbrock", "rosenbrock-fixed")


def as_history(name: str, a: ArrayLike, n: int | None = None) -> NDArray[np.float64]:
    """Return ``a`` as a contiguous 1-D float64 array; a scalar is repeated ``n`` times.

    Raises
    ------
    ShapeError
        If ``a`` is not 1-D (or a scalar when ``n`` is given), or not real numbers
        (complex, booleans, strings: see `mrctl._validate.float_array`).
    """
    arr = float_array(name, a)
    if arr.ndim == 0 and n is not None:
        arr = np.full(n, float(arr))
    if arr.ndim != 1:
        raise ShapeError(
            f"argument `{name}` must be 1-D, got shape {arr.shape}", argument=name
        )
    return np.ascontiguousarray(arr)


def _scalar(name: str, value: Any) -> float:
    """An input value as a finite float, or a `ShapeError` (not a real number) or
    `NonFiniteError` naming it."""
    x = real(name, value, finite=False, error=ShapeError)
    if not math.isfinite(x):
        raise NonFiniteError(f"argument `{name}` = {value!r}: must be finite", argument=name,
                             value=value)
    return x


def _setting(name: str, value: Any, integer: bool = False, flag: bool = False) -> Any:
    """A simulate setting as a float (an int >= 1, a bool), or a `SettingError` naming it."""
    if flag:
        if isinstance(value, (bool, np.bool_, numbers.Integral)):
            return bool(value)
        raise SettingError(f"argument `{name}` = {value!r}: must be a bool", argument=name)
    ok = isinstance(value, numbers.Real) and not is_bool(value)
    if ok and integer:
        ok = 1 <= value < 2**63 and (is_integer(value) or float(value).is_integer())
    if not ok:
        want = "an integer >= 1" if integer else "a real number"
        raise SettingError(f"argument `{name}` = {show(value)}: must be {want}", argument=name)
    return int(value) if integer else real(name, value, finite=False, error=SettingError)


class Damper:
    """Base class of the damper models: a compiled model plus shared methods.

    Subclasses set ``_core_class`` and define ``__init__`` with the model's keywords
    (SI units) and call ``Damper.__init__(self, **keywords)``.
    """

    _core_class: ClassVar[Any]
    #: What the command ``v`` is: ``"voltage"`` (V) or ``"current"`` (A).
    command: ClassVar[str] = "voltage"

    def __init__(self, **params: Any) -> None:
        for k, v in params.items():  # bool and complex would pass a float conversion
            if is_bool(v) or is_complex(v):
                raise ParameterError(
                    f"{type(self).__name__}: argument `{k}` = {v!r}: must be a real number, "
                    f"not {'a boolean' if is_bool(v) else 'complex'}", argument=k, value=v)
        try:
            self._model = self._core_class(**params)
        except (TypeError, OverflowError) as exc:  # a value of the wrong type
            items = params.items()
            bad: list[str | None] = (
                [k for k, v in items if v is not None and not isinstance(v, numbers.Real)]
                or [k for k, v in items if v is None] or [None])
            raise ParameterError(
                f"{type(self).__name__}: argument `{bad[0]}`: {exc}", argument=bad[0]
            ) from None

    @property
    def params(self) -> dict[str, Any]:
        """The parameters as constructor keywords (SI units)."""
        return dict(self._model.params())

    def with_params(self, **changes: Any) -> Damper:
        """A copy with some parameters changed."""
        p = self.params
        p.update(changes)
        return type(self)(**p)

    @property
    def state_names(self) -> list[str]:
        """Names of the internal state components."""
        return list(self._model.state_names)

    def initial_state(self) -> NDArray[np.float64]:
        """The internal state at rest with zero command."""
        return np.asarray(self._model.initial_state(), dtype=np.float64)

    def derivative(self, state: ArrayLike, x: float, xdot: float, v: float) -> NDArray[np.float64]:
        """Time derivative of the internal state at input ``(x, xdot, v)``."""
        s = as_history("state", state)
        u = _scalar("x", x), _scalar("xdot", xdot), _scalar("v", v)
        return np.asarray(self._model.derivative(s.tolist(), *u))

    def force(self, state: ArrayLike, x: float, xdot: float, v: float) -> float:
        """Damper force (N) at ``state`` and input ``(x, xdot, v)``."""
        s = as_history("state", state)
        u = _scalar("x", x), _scalar("xdot", xdot), _scalar("v", v)
        return float(self._model.force(s.tolist(), *u))

    def simulate(
        self,
        t: ArrayLike,
        x: ArrayLike,
        xdot: ArrayLike,
        v: ArrayLike | float,
        *,
        method: str = "rk4",
        substeps: int = 1,
        rtol: float = 1e-6,
        atol: float = 1e-9,
        h_max: float = np.inf,
        state0: ArrayLike | None = None,
        return_states: bool = False,
    ) -> NDArray[np.float64] | tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Simulate the damper on sampled histories.

        Parameters
        ----------
        t : array_like, shape (N,)
            Strictly increasing sample times (s).
        x, xdot : array_like, shape (N,)
            Relative displacement (m) and velocity (m/s) of the damper.
        v : array_like, shape (N,), or float
            Command: voltage (V), or current (A) for current-driven models.
        method : {"rk4", "dopri5", "rosenbrock", "rosenbrock-fixed"}
            Integrator. ``"rk4"`` (default, the seed's) takes ``substeps`` steps per
            sample interval; ``"dopri5"`` (Dormand-Prince 5(4)) is adaptive (``rtol``,
            ``atol``, ``h_max``); ``"rosenbrock"`` (RODAS3, order 3, L-stable) is
            adaptive too and ``"rosenbrock-fixed"`` takes ``substeps`` steps per sample
            interval: for stiff models such as Gavin's. Every method stops at each
            sample; the adaptive ones keep their step size from one interval to the next.
        substeps : int
            Fixed steps per sample interval (fixed-step methods).
        rtol, atol, h_max : float
            Error tolerances and largest step (s) of the adaptive methods.
        state0 : array_like, optional
            Initial internal state (default: at rest, see `initial_state`).
        return_states : bool
            Also return the state history.

        Returns
        -------
        force : ndarray, shape (N,)
            Damper force (N) at each sample.
        states : ndarray, shape (N, n_states)
            The internal states, if ``return_states``.

        Notes
        -----
        Inputs are interpolated linearly between samples, so the integrated ODE is
        defined by the samples alone.
        """
        tt = as_history("t", t)
        n = tt.size
        args = (tt, as_history("x", x), as_history("xdot", xdot), as_history("v", v, n))
        s0 = None if state0 is None else as_history("state0", state0).tolist()
        if not isinstance(method, str):
            raise SettingError(f"argument `method` = {method!r}: must be a string",
                               argument="method")
        return self._model.simulate(
            *args,
            method=method,
            substeps=_setting("substeps", substeps, integer=True),
            rtol=_setting("rtol", rtol),
            atol=_setting("atol", atol),
            h_max=_setting("h_max", h_max),
            state0=s0,
            return_states=_setting("return_states", return_states, flag=True),
        )

    def __repr__(self) -> str:
        inner = ", ".join(f"{k}={v!r}" for k, v in self.params.items())
        return f"{type(self).__name__}({inner})"

    def __eq__(self, other: object) -> bool:
        return type(other) is type(self) and other.params == self.params

    __hash__ = None  # type: ignore[assignment]
