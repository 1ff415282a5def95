r"""The INTECO semiactive suspension rig (SAS) of the seed's 4.4, SI units.

Two rocking levers (lower: the car wheel, upper: the car body) joined by a spring and
the Lord RD-1097-01 MR damper; the wheel rolls on an eccentric wheel turning at
:math:`\Omega(t)`. Equations 4.36-4.51 with SPEC-NOTES item 7 and the damper of
4.52-4.54 (SPEC-NOTES item 8); the model, its geometry and the torques derived from it
are documented in ``crates/mr_core/src/suspension/rig.rs``. In short:

.. math::

    J_2 \dot\omega_2 &= -k_2\omega_2 - m_u g R_2\cos\alpha_2
        + F_s \partial_{\alpha_2} L_s - f_{mr}\partial_{\alpha_2} L_f \\
    J_1 \dot\omega_1 &= -k_1\omega_1 + m_l g R_1 \cos(\alpha_1+\beta)
        - R_1\cos(\alpha_1+\beta) F_g + F_s \partial_{\alpha_1} L_s
        - f_{mr}\partial_{\alpha_1} L_f \\
    F_s &= K_s (l_{0s} - L_s), \quad
    F_g = \max(0, K_g\delta + f_g\dot\delta), \quad
    \delta = l_0 + r + R_1\sin(\alpha_1+\beta) - D_x + e(t)

with :math:`L_s, L_f` the spring and damper line lengths of 4.42-4.45, the damper
elongation :math:`x_p = L_f - L_{f,eq}` and the eccentric input
:math:`e = \varepsilon(1-\cos\varphi)`, :math:`\dot\varphi = \Omega`.

Assumed values (the seed gives none; see `preset`): J_1 = 0.08 kg m2, J_2 = 0.50 kg m2,
k_1 = k_2 = 0.05 N m s, m_u = 2 kg, m_l = 1.5 kg, K_s = 2000 N/m, K_g = 2e4 N/m,
l_0s = 0.127 m, f_g = 20 N s/m, beta = atan(r_3/l_3) = 0.2450 rad, eccentricity
:data:`EPS` = 2 mm (the tire keeps contact through the 0 A resonance). They give the
equilibrium alpha_2 = 0.553 rad (seed 5.4.1: 0.55 rad), a body mode of 1.56 Hz with the
damper linearized at 0 A (1.48 Hz without it), and the amplitude peak of the 0 A
0.75-2 Hz chirp of 5.4.2 near 1.62 Hz (Fig. 4.16: about 1.6 Hz, seen on such a sweep).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import _core
from ..dampers import SuspensionTanh, presets
from ..dampers._base import _scalar, as_history
from ..exceptions import ParameterError, ShapeError

__all__ = ["EPS", "SuspensionRig", "chirp_speed", "eccentric_input", "preset"]

#: Assumed eccentricity of the driving wheel (m): half the stroke of e(t).
EPS = 0.002

_ASSUMED: dict[str, float] = dict(_core.SuspensionRig.assumed_parameters())
_DAMPER_KEYS = ("f_c1", "f_c2", "c_mr1", "c_mr2", "mu", "p", "eta")


def _f64(name: str, a: ArrayLike, n: int | None = None) -> NDArray[np.float64]:
    """A contiguous 1-D float64 array; a scalar is broadcast to length ``n`` if given."""
    arr = np.asarray(a, dtype=float)
    if n is not None and arr.ndim == 0:
        arr = np.full(n, float(arr))
    if arr.ndim != 1:
        raise ShapeError(f"argument `{name}` must be 1-D, got shape {arr.shape}", argument=name)
    return np.ascontiguousarray(arr)


def eccentric_input(t: ArrayLike, omega: ArrayLike,
                    eps: float = EPS) -> tuple[NDArray[np.float64], NDArray[np.float64],
                                               NDArray[np.float64]]:
    r"""Road input of the eccentric wheel: :math:`e = \varepsilon(1-\cos\varphi)`.

    Parameters
    ----------
    t : array_like
        Sample times (s), strictly increasing.
    omega : array_like or float
        Wheel angular speed :math:`\Omega` (rad/s) at the samples.
    eps : float
        Eccentricity (m, >= 0).

    Returns
    -------
    e, edot, phi : ndarray
        Eccentricity (m), its rate (m/s) and the wheel angle (rad, trapezoidal integral
        of ``omega``, exact for a linear chirp).
    """
    tt = _f64("t", t)
    return _core.eccentric_input(tt, _f64("omega", omega, tt.size), float(eps))


def chirp_speed(t: ArrayLike, f0: float = 0.75, f1: float = 2.0,
                duration: float | None = None) -> NDArray[np.float64]:
    r"""Wheel speed of a linear frequency sweep, :math:`\Omega = 2\pi(f_0 + (f_1-f_0)t/T)`.

    The rig is excited at the wheel's rotation frequency; 0.75-2 Hz is the sweep of the
    seed's 5.4.2 (Fig. 5.12), and Fig. 4.16 starts at 2 pi rad/s.

    Parameters
    ----------
    t : array_like
        Sample times (s).
    f0, f1 : float
        Start and end frequencies (Hz).
    duration : float, optional
        Sweep duration T (s); default ``t[-1] - t[0]``.

    Returns
    -------
    ndarray
        Wheel speed (rad/s).
    """
    tt = _f64("t", t)
    T = float(tt[-1] - tt[0]) if duration is None else float(duration)
    if not T > 0:
        raise ParameterError(f"parameter `duration` = {T}: must be > 0", argument="duration")
    return 2 * np.pi * (f0 + (f1 - f0) * np.clip((tt - tt[0]) / T, 0.0, 1.0))


class SuspensionRig:
    """Semiactive suspension rig (seed 4.36-4.51) with the RD-1097-01 damper.

    Parameters
    ----------
    damper : SuspensionTanh, optional
        The MR damper (default ``presets.rd1097()``).
    e_0 : float
        Eccentricity of the static equilibrium (m); the simulations start there.
    **params : float
        Rig parameters by the seed's names (Table 4.1 and the assumed ones):
        ``J_1, J_2`` (kg m2), ``k_1, k_2`` (N m s), ``m_u, m_l`` (kg), ``K_s, K_g`` (N/m),
        ``l_0s`` (m), ``f_g`` (N s/m), ``beta`` (rad), ``r_1f, r_2f, r_1s, r_2s, R_1,
        R_2, D_x, l_0, r, b`` (m), ``alpha_1f, alpha_2f, alpha_1s, alpha_2s`` (rad).
        Those not given take the assumed values of `preset`.

    Raises
    ------
    ParameterError
        A parameter out of range (named), an unknown keyword, or no static equilibrium.

    Examples
    --------
    >>> rig = preset()
    >>> [round(a, 3) for a in rig.equilibrium()]
    [0.387, 0.553]
    """

    def __init__(self, *, damper: SuspensionTanh | None = None, e_0: float = 0.0,
                 **params: float) -> None:
        unknown = sorted(set(params) - set(_ASSUMED))
        if unknown:
            raise ParameterError(f"unknown rig parameter(s) {unknown}", argument=unknown[0])
        d = presets.rd1097() if damper is None else damper
        if not isinstance(d, SuspensionTanh):
            raise ParameterError("`damper` must be a SuspensionTanh", argument="damper")
        kw: dict[str, Any] = {**_ASSUMED, **{k: float(v) for k, v in params.items()}}
        dp = d.params
        kw.update({k: dp[k] for k in _DAMPER_KEYS})
        self.damper = d
        self._core = _core.SuspensionRig(**kw, e_0=float(e_0))

    def params(self) -> dict[str, float]:
        """The rig's parameters (keywords of the constructor, damper's included)."""
        return dict(self._core.params())

    def equilibrium(self) -> tuple[float, float]:
        """Static equilibrium ``(alpha_1, alpha_2)`` (rad), found by Newton."""
        return self._core.equilibrium()

    def derivative(self, state: ArrayLike, e: float = 0.0, edot: float = 0.0,
                   i: float = 0.0) -> NDArray[np.float64]:
        """``dy/dt`` of ``[alpha_1, omega_1, alpha_2, omega_2, i_f]`` (4.36, 4.37).

        Raises
        ------
        ShapeError
            ``state`` not 1-D of length 5, or an argument not real numbers (complex,
            booleans, strings), named.
        NonFiniteError
            A NaN or infinite argument (named), or a state outside the model's range.
        """
        s = as_history("state", state)
        u = _scalar("e", e), _scalar("edot", edot), _scalar("i", i)
        return np.asarray(self._core.derivative(s.tolist(), *u))

    def linearize(self, i: float = 0.0, h: float = 1e-7
                  ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Jacobians around the equilibrium by central differences.

        Parameters
        ----------
        i : float
            Damper current (A) held at the equilibrium (the damper's filter at ``i``).
        h : float
            Difference step (rad, rad/s, m, m/s).

        Returns
        -------
        A : ndarray, shape (4, 4)
            ``d[alpha_1', omega_1', alpha_2', omega_2'] / d[alpha_1, omega_1, alpha_2, omega_2]``.
        B : ndarray, shape (4, 2)
            Derivative with respect to the road input ``[e, edot]``.
        """
        y0 = np.array(self._core.equilibrium_state())
        y0[4] = i
        e0 = self._core.params()["e_0"]

        def f(y: NDArray[np.float64], e: float, ed: float) -> NDArray[np.float64]:
            return self.derivative(y, e, ed, i)[:4]

        A = np.empty((4, 4))
        for j in range(4):
            dy = np.zeros(5)
            dy[j] = h
            A[:, j] = (f(y0 + dy, e0, 0.0) - f(y0 - dy, e0, 0.0)) / (2 * h)
        B = np.column_stack([(f(y0, e0 + h, 0.0) - f(y0, e0 - h, 0.0)) / (2 * h),
                             (f(y0, e0, h) - f(y0, e0, -h)) / (2 * h)])
        return A, B

    def natural_frequencies(self, i: float = 0.0) -> tuple[NDArray[np.float64],
                                                           NDArray[np.float64]]:
        """Natural frequencies (Hz) and damping ratios of the linearized rig.

        From the eigenvalues :math:`\\lambda` of ``A`` of `linearize`:
        :math:`f_n = |\\lambda|/2\\pi`, :math:`\\zeta = -\\mathrm{Re}\\,\\lambda/|\\lambda|`,
        one entry per oscillatory pair (real eigenvalues are listed too), ascending.
        """
        lam = np.linalg.eigvals(self.linearize(i)[0])
        lam = lam[lam.imag >= 0]
        order = np.argsort(np.abs(lam))
        lam = lam[order]
        return np.abs(lam) / (2 * np.pi), -lam.real / np.abs(lam)

    def simulate(self, t: ArrayLike, e: ArrayLike, edot: ArrayLike, i: ArrayLike = 0.0, *,
                 substeps: int = 1, state0: ArrayLike | None = None,
                 controller: Any = None, i_max: float = 1.0
                 ) -> dict[str, NDArray[np.float64]]:
        """Simulate from the static equilibrium (fixed-step RK4).

        Parameters
        ----------
        t : array_like
            Sample times (s), strictly increasing; the RK4 step is the sample interval
            divided by ``substeps``.
        e, edot : array_like
            Eccentricity (m) and its rate (m/s) at the samples, interpolated linearly.
        i : array_like or float
            Damper current (A), held between samples.
        substeps : int
            RK4 steps per sample interval.
        state0 : array_like, optional
            Initial ``[alpha_1, omega_1, alpha_2, omega_2, i_f]``; default the equilibrium.
        controller : optional
            A sampled controller of the current (e.g.
            `mrctl.suspension.SuspensionBackstepping`): it reads the levers' state at the
            sample times every ``controller.period`` seconds, its command is clipped to
            ``[0, i_max]`` and held (ZOH); ``i`` is then ignored.
        i_max : float
            Current limit with a controller (A, > 0; the RD-1097-01's 1 A).

        Returns
        -------
        dict of ndarray
            ``t, alpha_1, omega_1, alpha_2, omega_2`` (rad, rad/s), ``x_p, xdot_p``
            (damper elongation from equilibrium, m, m/s), ``f_mr`` (N), ``f_s`` (spring,
            N), ``f_g`` (tire, N), ``i_f`` (A), ``i`` (the current held from each
            sample, A).
        """
        tt = _f64("t", t)
        n = tt.size
        s0 = None if state0 is None else [float(s) for s in np.ravel(state0)]
        if controller is not None:
            out = self._core.simulate_controlled(tt, _f64("e", e, n), _f64("edot", edot, n),
                                                 controller, i_max=float(i_max),
                                                 substeps=int(substeps), state0=s0)
        else:
            out = self._core.simulate(tt, _f64("e", e, n), _f64("edot", edot, n),
                                      _f64("i", i, n), substeps=int(substeps), state0=s0)
        return {"t": tt, **out}

    def controller_samples(self, controller: Any, states: ArrayLike, *, i_max: float = 1.0
                           ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """The desired force (N) and current (A) of ``controller`` on each row
        ``[alpha_1, omega_1, alpha_2, omega_2]`` of ``states``, sampled in order after
        a reset (the current before the loop's clipping to ``[0, i_max]``)."""
        a = np.ascontiguousarray(np.atleast_2d(np.asarray(states, dtype=float)))
        return self._core.controller_samples(controller, a, i_max=float(i_max))

    def simulate_wheel(self, t: ArrayLike, omega: ArrayLike, i: ArrayLike = 0.0, *,
                       eps: float = EPS, substeps: int = 1, controller: Any = None,
                       i_max: float = 1.0) -> dict[str, NDArray[np.float64]]:
        """`simulate` driven by the eccentric wheel's speed ``omega`` (rad/s).

        The road input comes from `eccentric_input`; the result also holds ``e`` and
        ``edot``. ``controller`` and ``i_max`` as in `simulate`.
        """
        e, ed, _ = eccentric_input(t, omega, eps)
        out = self.simulate(t, e, ed, i, substeps=substeps, controller=controller,
                            i_max=i_max)
        out["e"], out["edot"] = e, ed
        return out


def preset() -> SuspensionRig:
    """The rig with Table 4.1 and the assumed values of the module docstring.

    Table 4.1 is SI already (its radii printed in "rad" read as m; r_2s = 0.1619 m,
    SPEC-NOTES 7); the damper is ``presets.rd1097()``.
    """
    return SuspensionRig()
