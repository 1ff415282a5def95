r"""The QFT compensator ``G(s)``: gain, real and complex poles and zeros, lead/lag.

`Compensator` holds ``G(s) = num(s) / den(s)`` (coefficients, highest power first); it is
built from factors in the QFT toolbox's DC-normalized form (Borghesani, Chait & Yaniv
1995)

.. math::

    G(s) = k\, s^{-n_I} \frac{\prod_i (1 - s/z_i) \prod_j (s^2/\omega_{zj}^2
           + 2 \zeta_{zj} s/\omega_{zj} + 1)}{\prod_i (1 - s/p_i) \prod_j (s^2/\omega_{pj}^2
           + 2 \zeta_{pj} s/\omega_{pj} + 1)}

(a real zero ``z = -500`` is the seed's ``(0.002 s + 1)``), or from polynomials
(`from_tf`, the seed's 6.20, 6.21). It gives the frequency response, a balanced state
space realization and its discretization (Tustin or zero-order hold, by
``scipy.signal.cont2discrete``) for the controllers that run in the closed loop.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import real
from ..exceptions import NonFiniteError, ParameterError, SettingError, ShapeError

__all__ = ["Compensator", "lead_lag"]

METHODS = {"tustin": "bilinear", "zoh": "zoh"}


def _poly(a: ArrayLike, argument: str) -> NDArray[np.float64]:
    try:
        p = np.atleast_1d(np.asarray(a, dtype=np.float64))
    except (TypeError, ValueError):
        raise ParameterError(f"argument `{argument}` is not a real coefficient sequence",
                             argument=argument) from None
    if p.ndim != 1:
        raise ShapeError(f"argument `{argument}` must be 1-D (coefficients, highest power "
                         "first)", argument=argument)
    if not np.all(np.isfinite(p)):
        raise NonFiniteError(f"argument `{argument}` holds NaN or infinity", argument=argument)
    p = np.trim_zeros(p, "f")
    return p if p.size else np.zeros(1)


def _real_factor(z: float, argument: str) -> NDArray[np.float64]:
    z = float(z)
    if not np.isfinite(z) or z == 0:
        raise ParameterError(f"{argument}: a real root must be finite and non-zero (use "
                             "`integrators` for roots at the origin)", argument=argument)
    return np.array([-1.0 / z, 1.0])


def _complex_factor(pair: Sequence[float], argument: str) -> NDArray[np.float64]:
    try:
        wn, zeta = (float(x) for x in pair)
    except (TypeError, ValueError):
        raise ParameterError(f"{argument}: a complex pair is (omega_n, zeta)",
                             argument=argument) from None
    if not (np.isfinite(wn) and np.isfinite(zeta)) or wn <= 0:
        raise ParameterError(f"{argument}: omega_n = {wn} must be finite and > 0",
                             argument=argument)
    return np.array([1.0 / wn**2, 2.0 * zeta / wn, 1.0])


@dataclass(frozen=True, eq=False)
class Compensator:
    """A SISO linear compensator ``G(s) = num(s) / den(s)``.

    Parameters
    ----------
    num, den : array_like
        Polynomial coefficients, highest power first (``den`` not zero).
    name, input_unit, output_unit : str, optional
        What the compensator measures and commands (documentation only).

    Raises
    ------
    ParameterError
        Zero denominator or non-numeric coefficients.
    NonFiniteError
        NaN or infinite coefficients.
    """

    num: NDArray[np.float64]
    den: NDArray[np.float64]
    name: str = "G"
    input_unit: str = ""
    output_unit: str = ""
    notes: str = field(default="", repr=False)

    def __post_init__(self) -> None:
        num, den = _poly(self.num, "num"), _poly(self.den, "den")
        if not np.any(den):
            raise ParameterError("argument `den` is zero", argument="den")
        object.__setattr__(self, "num", num)
        object.__setattr__(self, "den", den)

    # ------------------------------------------------------------------ builders
    @classmethod
    def from_tf(cls, num: ArrayLike, den: ArrayLike, **kw: Any) -> Compensator:
        """From polynomial coefficients (highest power first)."""
        return cls(np.asarray(num, float), np.asarray(den, float), **kw)

    @classmethod
    def from_lti(cls, sys: Any, **kw: Any) -> Compensator:
        """From a continuous SISO python-control ``TransferFunction``/``StateSpace`` or
        scipy ``lti`` (its coefficients, or ``ss2tf`` of a state space; see
        `mrctl.controllers.lti_interop.siso_polynomials`).

        Examples
        --------
        >>> import scipy.signal
        >>> G = Compensator.from_lti(scipy.signal.lti([0.002, 1.0], [0.02, 1.0]))
        >>> G.order, G.dc_gain()
        (1, 1.0)
        """
        from ..controllers.lti_interop import siso_polynomials

        num, den = siso_polynomials(sys)
        return cls(num, den, **kw)

    @classmethod
    def from_factors(cls, gain: float, real_zeros: Sequence[float] | NDArray[np.float64] = (),
                     real_poles: Sequence[float] | NDArray[np.float64] = (),
                     complex_zeros: Sequence[Sequence[float]] = (),
                     complex_poles: Sequence[Sequence[float]] = (), integrators: int = 0,
                     **kw: Any) -> Compensator:
        """From the DC-normalized factors of the module docstring.

        Parameters
        ----------
        gain : float
            ``k`` (the DC gain when ``integrators == 0``).
        real_zeros, real_poles : sequence of float
            Root locations (``-500`` is ``(s/500 + 1)``); non-zero.
        complex_zeros, complex_poles : sequence of (omega_n, zeta)
            Second-order factors ``s^2/omega_n^2 + 2 zeta s/omega_n + 1``.
        integrators : int
            Poles at the origin (negative: zeros at the origin).
        """
        k = float(gain)
        if not np.isfinite(k):
            raise NonFiniteError("argument `gain` is not finite", argument="gain")
        if int(integrators) != integrators:
            raise ParameterError("argument `integrators` must be an integer",
                                 argument="integrators")
        num, den = np.array([k]), np.array([1.0])
        for z in real_zeros:
            num = np.polymul(num, _real_factor(z, "real_zeros"))
        for p in real_poles:
            den = np.polymul(den, _real_factor(p, "real_poles"))
        for pair in complex_zeros:
            num = np.polymul(num, _complex_factor(pair, "complex_zeros"))
        for pair in complex_poles:
            den = np.polymul(den, _complex_factor(pair, "complex_poles"))
        n_i = int(integrators)
        if n_i > 0:
            den = np.polymul(den, np.r_[1.0, np.zeros(n_i)]).astype(np.float64)
        elif n_i < 0:
            num = np.polymul(num, np.r_[1.0, np.zeros(-n_i)]).astype(np.float64)
        return cls(num, den, **kw)

    def __mul__(self, other: Compensator | float) -> Compensator:
        if isinstance(other, Compensator):
            return Compensator(np.polymul(self.num, other.num).astype(np.float64),
                               np.polymul(self.den, other.den).astype(np.float64),
                               name=f"{self.name}*{other.name}", input_unit=other.input_unit,
                               output_unit=self.output_unit)
        k = float(other)
        return Compensator(self.num * k, self.den, name=self.name, input_unit=self.input_unit,
                           output_unit=self.output_unit, notes=self.notes)

    __rmul__ = __mul__

    def with_units(self, input_scale: float, output_scale: float, input_unit: str,
                   output_unit: str, name: str | None = None, notes: str = "") -> Compensator:
        """The compensator seen in other units: ``G' = output_scale * G * input_scale``.

        ``input_scale`` converts the new input unit into the old one (e.g. 100 cm per m),
        ``output_scale`` the old output unit into the new one.
        """
        return Compensator(self.num * (input_scale * output_scale), self.den,
                           name=self.name if name is None else name, input_unit=input_unit,
                           output_unit=output_unit, notes=notes)

    # ------------------------------------------------------------------ properties
    @property
    def order(self) -> int:
        """Number of poles."""
        return self.den.size - 1

    @property
    def relative_degree(self) -> int:
        """Poles minus zeros (< 0: not proper)."""
        return self.den.size - self.num.size

    def is_proper(self, strict: bool = False) -> bool:
        """Whether ``deg num <= deg den`` (``<`` if ``strict``)."""
        return self.relative_degree > 0 if strict else self.relative_degree >= 0

    def poles(self) -> NDArray[np.complex128]:
        """Roots of ``den``."""
        return np.roots(self.den).astype(np.complex128)

    def zeros(self) -> NDArray[np.complex128]:
        """Roots of ``num``."""
        return np.roots(self.num).astype(np.complex128)

    def is_stable(self) -> bool:
        """Whether every pole has a negative real part (poles at the origin are not)."""
        p = self.poles()
        return bool(np.all(p.real < 0)) if p.size else True

    def freqresp(self, omega: ArrayLike) -> NDArray[np.complex128]:
        """``G(j omega)``, omega in rad/s."""
        s = 1j * np.asarray(omega, dtype=np.float64)
        return np.polyval(self.num, s) / np.polyval(self.den, s)

    def dc_gain(self) -> float:
        """``G(0)`` (inf with integrators)."""
        d = self.den[-1]
        return float(self.num[-1] / d) if d != 0 else np.inf

    def hf_gain(self) -> float:
        """``lim |G(s)|`` as ``s -> inf``: the high-frequency gain (0 if strictly proper)."""
        if self.relative_degree > 0:
            return 0.0
        if self.relative_degree < 0:
            return np.inf
        return float(abs(self.num[0] / self.den[0]))

    def check(self, require_proper: bool = True, require_stable: bool = False,
              argument: str = "controller") -> Compensator:
        """Raise `ParameterError` if improper (or, with ``require_stable``, unstable)."""
        if require_proper and not self.is_proper():
            raise ParameterError(f"compensator {self.name!r} is not proper (deg num "
                                 f"{self.num.size - 1} > deg den {self.order}): it cannot be "
                                 "realized", argument=argument)
        if require_stable and not self.is_stable():
            bad = self.poles()[self.poles().real >= 0]
            raise ParameterError(f"compensator {self.name!r} is not stable: poles {bad}",
                                 argument=argument)
        return self

    # ------------------------------------------------------------------ realizations
    def to_state_space(self, require_stable: bool = False
                       ) -> tuple[NDArray[np.float64], NDArray[np.float64],
                                  NDArray[np.float64], NDArray[np.float64]]:
        """A balanced continuous state space ``(A, B, C, D)`` (controllable form, then
        diagonal similarity scaling by ``scipy.linalg.matrix_balance``).

        Raises
        ------
        ParameterError
            If not proper (or not stable with ``require_stable``).
        """
        self.check(require_stable=require_stable)
        if self.order == 0:  # a pure gain: no state
            return (np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)),
                    np.array([[self.num[-1] / self.den[-1]]]))
        import scipy.linalg  # slow to import: on first use
        import scipy.signal

        lead = self.den[0]
        A, B, C, D = scipy.signal.tf2ss(self.num / lead, self.den / lead)
        if A.size:
            # matrix_balance: A_b = T^-1 A T with T = diag(scale); B_b = T^-1 B, C_b = C T.
            A, (scale, _) = scipy.linalg.matrix_balance(A, permute=False, separate=True)
            B = B / scale[:, None]
            C = C * scale[None, :]
        return A, B, C, D

    def discretize(self, period: float, method: str = "tustin", require_stable: bool = False
                   ) -> tuple[NDArray[np.float64], NDArray[np.float64],
                              NDArray[np.float64], NDArray[np.float64]]:
        """Discrete ``(A_d, B_d, C_d, D_d)`` at ``period`` (s): ``x_{k+1} = A_d x_k + B_d u_k``,
        ``y_k = C_d x_k + D_d u_k``.

        Parameters
        ----------
        period : float
            Controller sampling period, s (> 0).
        method : {"tustin", "zoh"}
            Bilinear (Tustin) or zero-order-hold discretization.
        require_stable : bool
            Raise if the compensator has poles with Re >= 0.

        Raises
        ------
        ParameterError
            Bad ``period``; improper (or unstable with ``require_stable``) compensator.
        SettingError
            Unknown ``method``.
        """
        try:
            T = float(period)
        except (TypeError, ValueError):
            raise ParameterError(f"argument `period` = {period!r} is not a number",
                                 argument="period") from None
        if not np.isfinite(T) or T <= 0:
            raise ParameterError(f"argument `period` = {period!r} must be finite and > 0",
                                 argument="period")
        if method not in METHODS:
            raise SettingError(f"argument `method` = {method!r}: choose from {sorted(METHODS)}",
                               argument="method")
        A, B, C, D = self.to_state_space(require_stable=require_stable)
        if A.size == 0:
            return A.reshape(0, 0), B.reshape(0, 1), C.reshape(1, 0), D.reshape(1, 1)
        import scipy.signal  # slow to import: on first use

        Ad, Bd, Cd, Dd, _ = scipy.signal.cont2discrete((A, B, C, D), T, method=METHODS[method])
        return Ad, Bd, Cd, Dd

    def __repr__(self) -> str:
        return (f"Compensator(name={self.name!r}, order={self.order}, dc_gain="
                f"{self.dc_gain():.6g}, hf_gain={self.hf_gain():.6g}, input={self.input_unit!r}, "
                f"output={self.output_unit!r})")


def lead_lag(phase_deg: float, omega: float, gain: float = 1.0) -> Compensator:
    """First-order lead (``phase_deg > 0``) or lag (< 0) giving ``phase_deg`` at ``omega``.

    ``(1 + s/z) / (1 + s/p)`` with ``sqrt(z p) = omega`` and ``p/z = (1 + sin phi) /
    (1 - sin phi)``, times ``gain``.

    Raises
    ------
    ParameterError
        If ``|phase_deg| >= 90`` or ``phase_deg == 0`` or ``omega <= 0``.
    """
    phase_deg, omega = real("phase_deg", phase_deg), real("omega", omega, positive=True)
    real("gain", gain)
    if not 0 < abs(phase_deg) < 90:
        raise ParameterError("lead/lag needs 0 < |phase_deg| < 90 and omega > 0",
                             argument="phase_deg")
    s = np.sin(np.radians(abs(phase_deg)))
    r = np.sqrt((1 + s) / (1 - s))
    z, p = (omega / r, omega * r) if phase_deg > 0 else (omega * r, omega / r)
    return Compensator.from_factors(gain, real_zeros=[-z], real_poles=[-p],
                                    name="lead" if phase_deg > 0 else "lag")
