"""Linear systems from python-control and scipy.signal as the matrices the closed loop runs.

`discrete_matrices` turns a python-control ``StateSpace`` / ``TransferFunction`` or a
scipy ``lti`` / ``dlti`` (state space, transfer function or zeros-poles-gain) into the
discrete ``(A, B, C, D)`` of `mrctl.controllers.LinearFeedback`:
``x_{k+1} = A x_k + B y_k``, ``u_k = C x_k + D y_k``, sampled every ``period`` seconds.

- A continuous system is discretized at ``period`` by Tustin (the bilinear map
  ``s = (2/T) (z - 1)/(z + 1)``, optionally prewarped so that the continuous and discrete
  responses agree exactly at one frequency ``omega_0``: ``s = omega_0/tan(omega_0 T/2)
  (z - 1)/(z + 1)``) or by zero-order hold (exact at the samples for inputs held
  constant over a period), both by ``scipy.signal.cont2discrete``.
- A discrete system must have been sampled at ``period`` (relative difference below
  ``1e-9``); a system with an unspecified sampling time (``dt=True``) is taken at
  ``period``.

`continuous_matrices` gives ``(A, B, C, D)`` of a continuous system (for the QFT
compensator). python-control is optional: it is imported only when its objects are
passed.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import scipy.signal

from .._typing import FloatArray
from ..exceptions import NonFiniteError, ParameterError, SettingError, ShapeError

__all__ = ["discrete_matrices", "continuous_matrices", "sampling_time", "input_signals",
           "siso_polynomials", "METHODS"]

#: Discretization methods of `discrete_matrices` (our name -> scipy's).
METHODS = {"tustin": "bilinear", "zoh": "zoh"}

#: Relative tolerance between a discrete system's sampling time and the period.
DT_RTOL = 1e-9


def _control() -> Any:  # the python-control module, or None (untyped)
    try:
        import control  # noqa: PLC0415 (optional dependency)
    except ImportError:  # pragma: no cover - exercised only without python-control
        return None
    return control


def _is_control(sys: Any) -> bool:
    ctl = _control() if type(sys).__module__.split(".")[0] == "control" else None
    return ctl is not None and isinstance(sys, ctl.LTI)


def _is_scipy(sys: Any) -> bool:
    return isinstance(sys, (scipy.signal.lti, scipy.signal.dlti))


def sampling_time(sys: Any) -> float | bool:
    """The sampling time of ``sys``: 0 for a continuous system, a positive number for a
    discrete one, True for a discrete one with an unspecified sampling time.

    Raises
    ------
    ParameterError
        If ``sys`` is not a python-control or scipy.signal linear system (``sys``).

    Examples
    --------
    >>> import scipy.signal
    >>> sampling_time(scipy.signal.lti([1.0], [1.0, 1.0]))
    0
    >>> sampling_time(scipy.signal.dlti([1.0], [1.0, -0.5], dt=0.01))
    0.01
    """
    if _is_control(sys):
        dt = sys.dt
        if dt is None or dt is False or dt == 0:
            return 0
        return True if dt is True else float(dt)
    if isinstance(sys, scipy.signal.dlti):
        dt = sys.dt
        return True if dt is True else float(dt)
    if isinstance(sys, scipy.signal.lti):
        return 0
    raise ParameterError(
        f"argument `sys` is a {type(sys).__name__}: expected a python-control StateSpace "
        "or TransferFunction, or a scipy.signal lti/dlti", argument="sys")


def _state_space(sys: Any) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """``(A, B, C, D)`` of ``sys`` as float arrays, in its own time domain."""
    if _is_control(sys):
        ctl = _control()
        if not isinstance(sys, ctl.StateSpace):
            if not isinstance(sys, ctl.TransferFunction):
                raise ParameterError(f"argument `sys` is a python-control {type(sys).__name__}"
                                     ": expected a StateSpace or TransferFunction",
                                     argument="sys")
            try:
                sys = ctl.ss(sys)
            except Exception as e:  # MIMO realizations need slycot
                raise ParameterError(f"argument `sys`: python-control cannot realize this "
                                     f"transfer function as a state space ({e}); pass a "
                                     "StateSpace", argument="sys") from None
        mats = (sys.A, sys.B, sys.C, sys.D)
    elif _is_scipy(sys):
        ss = sys.to_ss()
        mats = (ss.A, ss.B, ss.C, ss.D)
    else:
        sampling_time(sys)  # raises the named error
        raise AssertionError  # pragma: no cover
    A, B, C, D = (np.atleast_2d(np.asarray(m, dtype=float)) for m in mats)
    nx = A.shape[0] if A.size else 0
    if A.size == 0:
        n_in = D.shape[1]
        n_out = D.shape[0]
        A, B, C = np.zeros((0, 0)), np.zeros((0, n_in)), np.zeros((n_out, 0))
    for name, m in (("A", A), ("B", B), ("C", C), ("D", D)):
        if not np.all(np.isfinite(m)):
            raise NonFiniteError(f"argument `sys`: its {name} matrix holds NaN or infinity",
                                 argument="sys")
    if A.shape != (nx, nx) or B.shape[0] != nx or C.shape[1] != nx \
            or D.shape != (C.shape[0], B.shape[1]):
        raise ShapeError(f"argument `sys` has inconsistent matrices A {A.shape}, B {B.shape}, "
                         f"C {C.shape}, D {D.shape}", argument="sys")
    return A, B, C, D


def continuous_matrices(sys: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``(A, B, C, D)`` of the continuous system ``sys``.

    Raises
    ------
    ParameterError
        If ``sys`` is discrete or not a linear system (``sys``).

    Examples
    --------
    >>> import scipy.signal
    >>> A, B, C, D = continuous_matrices(scipy.signal.lti([2.0], [1.0, 3.0]))
    >>> float(A[0, 0]), float(C[0, 0] * B[0, 0])
    (-3.0, 2.0)
    """
    if sampling_time(sys) != 0:
        raise ParameterError("argument `sys` is discrete: expected a continuous system",
                             argument="sys")
    return _state_space(sys)


def _period(period: Any) -> float:
    try:
        T = float(period)
    except (TypeError, ValueError):
        raise SettingError(f"argument `period` = {period!r} is not a number",
                           argument="period") from None
    if not (np.isfinite(T) and T > 0):
        raise SettingError(f"argument `period` = {period!r}: must be finite and > 0",
                           argument="period")
    return T


def discrete_matrices(sys: Any, period: float, method: str = "tustin",
                      prewarp: float | None = None
                      ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Discrete ``(A, B, C, D)`` of ``sys`` at ``period`` (see the module docstring).

    Parameters
    ----------
    sys : control.StateSpace, control.TransferFunction, scipy.signal.lti or dlti
        The controller, inputs the measured outputs, outputs the desired forces (or
        commands).
    period : float
        Controller sampling period (s).
    method : {"tustin", "zoh"}
        How a continuous ``sys`` is discretized (ignored for a discrete one).
    prewarp : float, optional
        Tustin only: the frequency ``omega_0`` (rad/s, ``0 < omega_0 < pi/period``)
        where the discrete response equals the continuous one.

    Raises
    ------
    SettingError
        Bad ``period``, unknown ``method``, ``prewarp`` with ZOH or out of range
        (``prewarp``), or a discrete ``sys`` sampled at another period (``period``).
    ParameterError
        If ``sys`` is not a linear system (``sys``).

    Examples
    --------
    A first-order lag ``1/(0.1 s + 1)`` at 1 kHz by zero-order hold:

    >>> import scipy.signal
    >>> A, B, C, D = discrete_matrices(scipy.signal.lti([1.0], [0.1, 1.0]), 1e-3, "zoh")
    >>> round(float(A[0, 0]), 6)   # exp(-0.01)
    0.99005
    """
    T = _period(period)
    if method not in METHODS:
        raise SettingError(f"argument `method` = {method!r}: expected one of "
                           f"{', '.join(METHODS)}", argument="method")
    dt = sampling_time(sys)
    A, B, C, D = _state_space(sys)
    if dt != 0:
        if dt is not True and abs(dt - T) > DT_RTOL * T:
            raise SettingError(f"argument `sys` is discrete with sampling time {dt!r} s, but "
                               f"the controller period is {T!r} s: resample it or pass a "
                               "continuous system", argument="period")
        return A, B, C, D
    T_map = T
    if prewarp is not None:
        if method != "tustin":
            raise SettingError("argument `prewarp` applies to method='tustin' only",
                               argument="prewarp")
        w0 = float(prewarp)
        if not (np.isfinite(w0) and 0 < w0 < np.pi / T):
            raise SettingError(f"argument `prewarp` = {prewarp!r}: must be in (0, pi/period) "
                               "rad/s", argument="prewarp")
        # s = (2/T') (z-1)/(z+1) with 2/T' = w0 / tan(w0 T/2).
        T_map = 2.0 * np.tan(w0 * T / 2.0) / w0
    if A.size == 0:
        return A, B, C, D
    Ad, Bd, Cd, Dd, _ = scipy.signal.cont2discrete((A, B, C, D), T_map, method=METHODS[method])
    return (np.asarray(Ad, float), np.asarray(Bd, float), np.asarray(Cd, float),
            np.asarray(Dd, float))


def input_signals(sys: Any, names: Any) -> list[tuple[str, int]]:
    """The inputs of a python-control ``sys`` as ``(name, index)`` pairs: labels
    ``name[i]`` (or ``name`` alone, index 0) with ``name`` in ``names``.

    Raises
    ------
    SettingError
        If ``sys`` has no input labels (a scipy system) or a label is not such a name
        (argument ``outputs``: pass them explicitly).
    """
    labels = getattr(sys, "input_labels", None) if _is_control(sys) else None
    if not labels:
        raise SettingError("argument `outputs` is needed: this system does not name its "
                           "inputs", argument="outputs")
    out = []
    for label in labels:
        key, _, rest = str(label).partition("[")
        index = rest[:-1] if rest.endswith("]") else ("0" if not rest else "")
        if key not in names or not index.isdigit():
            raise SettingError(f"argument `outputs` is needed: input {label!r} of `sys` is "
                               f"not a measured output (expected name[i] with name one of "
                               f"{', '.join(names)})", argument="outputs")
        out.append((key, int(index)))
    return out


def siso_polynomials(sys: Any) -> tuple[np.ndarray, np.ndarray]:
    """``(num, den)`` (highest power first) of a continuous single-input single-output
    ``sys``: a transfer function's own coefficients, a state space's by
    ``scipy.signal.ss2tf``.

    Raises
    ------
    ParameterError
        If ``sys`` is discrete or not a linear system (``sys``).
    ShapeError
        If ``sys`` is not SISO (``sys``).

    Examples
    --------
    >>> import scipy.signal
    >>> num, den = siso_polynomials(scipy.signal.lti([2.0], [1.0, 3.0]))
    >>> num.tolist(), den.tolist()
    ([2.0], [1.0, 3.0])
    """
    A, B, C, D = continuous_matrices(sys)
    if D.shape != (1, 1):
        raise ShapeError(f"argument `sys` has {D.shape[1]} inputs and {D.shape[0]} outputs: "
                         "expected a SISO system", argument="sys")
    if _is_control(sys) and isinstance(sys, _control().TransferFunction):
        num, den = sys.num[0][0], sys.den[0][0]
    elif isinstance(sys, scipy.signal.TransferFunction):
        num, den = sys.num, sys.den
    elif isinstance(sys, scipy.signal.ZerosPolesGain):
        tf = sys.to_tf()
        num, den = tf.num, tf.den
    else:
        num, den = scipy.signal.ss2tf(A, B, C, D) if A.size else (D[0], np.ones(1))
    return (np.atleast_1d(np.asarray(num, float)).ravel(),
            np.atleast_1d(np.asarray(den, float)).ravel())
