r"""Closed-loop specifications of SISO QFT (seed 6.1-6.3, Fig. 6.1 with H = 1).

Each magnitude specification has the form ``|N| <= W(omega) |1 + L|`` for every plant
of the set, ``L = G P``:

============================  ===================  =====================================
class                         closed loop          seed / QFT toolbox problem type
============================  ===================  =====================================
`RobustStability` (W_s1)      ``|L / (1 + L)|``    robust stability / noise, type 1
`OutputDisturbance` (W_s2)    ``|1 / (1 + L)|``    sensitivity, D_2 of 6.1, type 2
`InputDisturbance` (W_s3)     ``|P / (1 + L)|``    D_1 of 6.1 (the seed's W_s3), type 3
`ControlEffort` (W_s4)        ``|G / (1 + L)|``    U from N, D_2 of 6.2, type 4
============================  ===================  =====================================

(Borghesani, Chait & Yaniv 1995, *QFT Frequency Domain Control Design Toolbox*,
Terasoft; Houpis, Rasmussen & Garcia-Sanz 2006, ch. 4). With ``L_0 = k e^{j phi}``,
``L_i = k q_i``, ``q_i = e^{j phi} P_i / P_0`` and ``N_i = alpha_i + beta_i k``, each
is the quadratic inequality in the loop gain ``k`` of Chait & Yaniv (1993, Int. J.
Robust Nonlinear Control 3(1)):
``(W^2 |q|^2 - |beta|^2) k^2 + 2 (W^2 Re q - Re(conj(alpha) beta)) k + W^2 - |alpha|^2 >= 0``.

`Tracking` (type 7) bounds the spread of ``|L / (1 + L)|`` over the template by
``B_U / B_L``; the prefilter ``F`` then places it between ``B_L`` and ``B_U``
(`prefilter_range`).
"""

from __future__ import annotations

import math
import numbers
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._typing import ComplexArray, FloatArray
from .._validate import is_bool, real, show
from ..exceptions import NonFiniteError, ParameterError

__all__ = ["Spec", "RobustStability", "OutputDisturbance", "InputDisturbance",
           "ControlEffort", "Tracking", "prefilter_range"]

Weight = float | Callable[[float], float]


def _weight(W: Weight, omega: float, argument: str = "W") -> float:
    omega = real("omega", omega)
    try:
        value = W(omega) if callable(W) else W
    except Exception as e:  # noqa: BLE001 - the user's function: named, chained
        raise ParameterError(f"weight `{argument}({omega})` raised {type(e).__name__}: {e}",
                             argument=argument) from e
    if isinstance(value, np.ndarray) and value.size == 1 and value.dtype.kind in "iuf":
        value = value.reshape(()).item()
    if is_bool(value) or not isinstance(value, numbers.Real):
        what = f"{argument}({omega})" if callable(W) else argument
        raise ParameterError(f"weight `{what}` = {show(value)}: must be a real number > 0 "
                             "(or a function of omega returning one)", argument=argument,
                             value=value)
    try:
        w = float(value)
    except OverflowError:
        w = math.inf
    if not np.isfinite(w):
        raise NonFiniteError(f"weight `{argument}` at omega = {omega} is not finite",
                             argument=argument)
    if w <= 0:
        raise ParameterError(f"weight `{argument}` at omega = {omega} is {w}; it must be > 0",
                             argument=argument)
    return w


@dataclass(frozen=True)
class Spec(ABC):
    """Base of the magnitude specifications ``|N| <= W |1 + L|``.

    Parameters
    ----------
    W : float or callable
        The bound, constant or a function of omega (rad/s); > 0.
    """

    W: Weight
    name = "spec"
    closed_form = True

    def __post_init__(self) -> None:
        if not callable(self.W):
            _weight(self.W, 1.0)

    def weight(self, omega: float) -> float:
        """``W(omega)``, validated (> 0, finite)."""
        return _weight(self.W, omega)

    @abstractmethod
    def alpha_beta(self, P: NDArray[np.complex128], P0: complex,
                   phase: NDArray[np.float64]) -> tuple[NDArray[np.complex128],
                   NDArray[np.complex128]]:
        """``alpha``, ``beta`` of ``N = alpha + beta k`` for points ``P`` and phases (rad)."""

    @abstractmethod
    def numerator(self, L: ArrayLike, P: ArrayLike, G: ArrayLike) -> NDArray[np.complex128]:
        """``N`` of the spec for loop ``L``, plant ``P``, controller ``G`` values."""

    def magnitude(self, L: ArrayLike, P: ArrayLike, G: ArrayLike) -> NDArray[np.float64]:
        """The closed-loop magnitude ``|N / (1 + L)|`` the spec bounds."""
        L = np.asarray(L, dtype=np.complex128)
        return np.abs(self.numerator(L, P, G) / (1.0 + L))


@dataclass(frozen=True)
class RobustStability(Spec):
    """``|L / (1 + L)| <= W_s1``: robust stability margin (seed's W_s1; type 1)."""

    name = "robust stability"

    def alpha_beta(self, P: ComplexArray, P0: complex,
                   phase: FloatArray) -> tuple[ComplexArray, ComplexArray]:
        q = np.exp(1j * phase)[:, None] * (P / P0)[None, :]
        return np.zeros_like(q), q

    def numerator(self, L: ArrayLike, P: ArrayLike, G: ArrayLike) -> ComplexArray:
        return np.asarray(L, dtype=np.complex128)


@dataclass(frozen=True)
class OutputDisturbance(Spec):
    """``|1 / (1 + L)| <= W_s2``: output disturbance rejection, sensitivity (type 2)."""

    name = "output disturbance"

    def alpha_beta(self, P: ComplexArray, P0: complex,
                   phase: FloatArray) -> tuple[ComplexArray, ComplexArray]:
        shape = (phase.size, P.size)
        return np.ones(shape, dtype=np.complex128), np.zeros(shape, dtype=np.complex128)

    def numerator(self, L: ArrayLike, P: ArrayLike, G: ArrayLike) -> ComplexArray:
        return np.ones_like(np.asarray(L, dtype=np.complex128))


@dataclass(frozen=True)
class InputDisturbance(Spec):
    """``|P / (1 + L)| <= W_s3``: plant-input disturbance rejection (seed's W_s3; type 3).

    ``W_s3`` carries the plant's units (output per input, e.g. m/N).
    """

    name = "input disturbance"

    def alpha_beta(self, P: ComplexArray, P0: complex,
                   phase: FloatArray) -> tuple[ComplexArray, ComplexArray]:
        shape = (phase.size, P.size)
        alpha = np.broadcast_to(P[None, :], shape).astype(np.complex128)
        return alpha, np.zeros(shape, np.complex128)

    def numerator(self, L: ArrayLike, P: ArrayLike, G: ArrayLike) -> ComplexArray:
        return np.broadcast_to(np.asarray(P, dtype=np.complex128), np.shape(L))


@dataclass(frozen=True)
class ControlEffort(Spec):
    """``|G / (1 + L)| <= W_s4``: control effort from noise / output disturbance (type 4).

    ``W_s4`` carries the controller's units (input per output of the plant).
    """

    name = "control effort"

    def alpha_beta(self, P: ComplexArray, P0: complex,
                   phase: FloatArray) -> tuple[ComplexArray, ComplexArray]:
        beta = np.broadcast_to((np.exp(1j * phase) / P0)[:, None], (phase.size, P.size))
        return np.zeros_like(beta), beta.astype(np.complex128)

    def numerator(self, L: ArrayLike, P: ArrayLike, G: ArrayLike) -> ComplexArray:
        return np.broadcast_to(np.asarray(G, dtype=np.complex128), np.shape(L))


@dataclass(frozen=True)
class Tracking:
    """Tracking: ``B_L <= |F L / (1 + L)| <= B_U`` over the plant set (type 7).

    The loop bound limits the spread ``max_i |T_i| / min_i |T_i|`` (in dB) to
    ``20 log10(B_U / B_L)``, ``T = L / (1 + L)`` (Horowitz & Sidi 1972); the prefilter
    then shifts the band (`prefilter_range`). No closed form: `bounds` bisects.

    Parameters
    ----------
    upper, lower : float or callable
        ``B_U(omega)`` and ``B_L(omega)`` (magnitudes, > 0, ``B_U > B_L``).
    """

    upper: Weight
    lower: Weight
    name = "tracking"
    closed_form = False

    def __post_init__(self) -> None:
        for argument in ("upper", "lower"):
            if not callable(getattr(self, argument)):
                _weight(getattr(self, argument), 1.0, argument)

    def delta_db(self, omega: float) -> float:
        """Allowed spread ``20 log10(B_U / B_L)`` at ``omega``."""
        bu, bl = _weight(self.upper, omega, "upper"), _weight(self.lower, omega, "lower")
        if bu <= bl:
            raise ParameterError(f"tracking bounds at omega = {omega}: B_U = {bu} <= B_L = {bl}",
                                 argument="upper")
        return float(20 * np.log10(bu / bl))

    def violation(self, L: NDArray[np.complex128], omega: float) -> NDArray[np.float64]:
        """Spread of ``|T|`` in dB minus the allowed spread; ``L`` shape (..., n_points)."""
        t = 20 * np.log10(np.abs(L / (1.0 + L)))
        return t.max(axis=-1) - t.min(axis=-1) - self.delta_db(omega)


def prefilter_range(T: ArrayLike, upper: float, lower: float) -> tuple[float, float]:
    """Allowed prefilter gain ``(|F|_min, |F|_max)`` in dB at one frequency.

    ``T`` holds ``|L_i / (1 + L_i)|`` over the plant set; ``F`` must put every
    ``|F T_i|`` between ``lower`` and ``upper``. An empty range (min > max) means the
    loop does not meet the tracking bound there.
    """
    t = 20 * np.log10(np.abs(np.asarray(T, dtype=np.complex128)))
    return float(20 * np.log10(lower) - t.min()), float(20 * np.log10(upper) - t.max())
