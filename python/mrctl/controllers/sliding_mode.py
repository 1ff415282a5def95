"""Sliding mode control (Utkin 1992; seed 2.3.1) of a building with MR dampers.

Structure ``z' = A z + B f + E a_g``, ``z = [q; q']`` (`mrctl.controllers.lqg`).

- Sliding surface ``sigma = S z = 0``: ``S = (B^T P B)^{-1} B^T P`` with ``P`` the LQR
  Riccati solution of the building (weights of `mrctl.controllers.lqg.lqr_gain`), the
  LQR-based surface of Yang, Wu & Agrawal (1995, J. Eng. Mech. 121(12): 1330-1339).
  On ``sigma = 0`` with the equivalent control, ``d/dt (z^T P z) = -z^T Q z <= 0``
  (``z^T P B = 0`` there), so the sliding motion is stable. The normalization
  ``S B = I`` puts ``sigma`` in N s.
- Reaching law ``sigma' = -f_sw sat(sigma / Phi)``: the desired force

  .. math::  f_c = -S A z - f_{sw}\\, \\mathrm{sat}(S z / \\Phi),

  ``f_sw`` (N) dominating the matched ground-acceleration term ``S E a_g`` up to
  ``a_ref`` (default 3 m/s^2), the boundary layer ``Phi = tau f_sw`` against chattering
  (Slotine & Li 1991, *Applied Nonlinear Control*, ch. 7; ``tau``, default 10 ms, the
  time constant of ``sigma`` inside the layer).
- Voltage through the damper model (default for Bouc-Wen dampers): the inverse
  Bouc-Wen model with an online ``z`` observer (5.49, 5.28; ``"bouc-wen-inverse"``),
  saturated to ``[0, V_max]``; or the clipped law 5.48 (``law="clipped"``), the default
  for other damper models.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from .. import _core
from ..dampers import BoucWen, Damper
from ..exceptions import NonFiniteError, ParameterError, SettingError
from ..structures import Structure
from ._checks import period_or_none
from ._registry import register
from .base import Controller
from .lqg import lqr_gain, structure_model

__all__ = ["SlidingMode", "LAWS"]

#: Voltage laws of the sliding mode controller.
LAWS = ("bouc-wen-inverse", "clipped")


def _positive(name: str, x: Any, n: int) -> np.ndarray:
    a = np.broadcast_to(np.asarray(x, dtype=float), (n,)).copy()
    if not np.all(np.isfinite(a)):
        raise NonFiniteError(f"argument `{name}` holds NaN or infinity", argument=name)
    if not np.all(a > 0):
        raise ParameterError(f"argument `{name}` = {x!r}: must be > 0", argument=name)
    return a


class SlidingMode(Controller):
    """Sliding mode control run in Rust (``control/sliding_mode.rs``).

    Parameters
    ----------
    structure : mrctl.structures.Structure
        The building (relative coordinates).
    law : {"bouc-wen-inverse", "clipped"}
        How the desired force becomes a command.
    models : sequence of mrctl.dampers.BoucWen, optional
        The damper models to invert (required for ``"bouc-wen-inverse"``).
    f_sw : float or sequence, optional
        Switching force per damper (N, > 0); default ``|S E| a_ref``.
    a_ref : float
        Ground acceleration (m/s^2, > 0) the default ``f_sw`` dominates.
    tau : float
        Boundary-layer time constant (s, > 0): ``Phi = tau f_sw``.
    q_drift, q_disp, r, Q, R
        LQR weights of the surface (`mrctl.controllers.lqg.lqr_gain`).
    eps : float
        Guard of the inversion's denominator (N/V).
    period : float, optional
        Controller period (s); None samples every integration step.

    Attributes
    ----------
    S, G : ndarray, shape (n_d, 2n)
        Surface and equivalent-control gain ``S A``.
    f_sw, phi : ndarray
        Switching force and boundary layer per damper.

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> from mrctl.dampers import presets as dp
    >>> c = SlidingMode(presets.three_story(), models=[dp.rd1005()])
    >>> c.S.shape, c.law, c.requires
    ((1, 6), 'bouc-wen-inverse', ('force', 'q', 'qd'))
    """

    name = "sliding-mode"
    requires = ("force", "q", "qd")

    def __init__(self, structure: Structure, *, law: str = "bouc-wen-inverse",
                 models: Sequence[Damper] | None = None, f_sw: Any = None,
                 a_ref: float = 3.0, tau: float = 0.01, q_drift: float = 1.0,
                 q_disp: float = 0.0, r: float = 1.0, Q: Any = None, R: Any = None,
                 eps: float = 1e-6, period: float | None = None) -> None:
        if law not in LAWS:
            raise SettingError(f"argument `law` = {law!r}: expected one of {', '.join(LAWS)}",
                               argument="law")
        n_d = structure.n_dampers
        model = structure_model(structure)
        K, Q, R = lqr_gain(structure, q_drift=q_drift, q_disp=q_disp, r=r, Q=Q, R=R)
        # K = R^-1 B^T P, so B^T P = R K.
        BtP = R @ K
        SB = BtP @ model.B
        self.S = np.linalg.solve(SB, BtP)
        self.G = self.S @ model.A
        a_ref = float(_positive("a_ref", a_ref, 1)[0])
        self.f_sw = (np.abs(self.S @ model.E).ravel() * a_ref if f_sw is None
                     else _positive("f_sw", f_sw, n_d))
        self.tau = float(_positive("tau", tau, 1)[0])
        self.phi = self.tau * self.f_sw
        self.eps = float(_positive("eps", eps, 1)[0])
        self.law = law
        self.models = None
        if law == "bouc-wen-inverse":
            if models is None or len(models) != n_d:
                raise ParameterError(f"the Bouc-Wen inversion needs `models`, one per damper "
                                     f"({n_d})", argument="models")
            for j, m in enumerate(models):
                if not isinstance(m, BoucWen):
                    raise ParameterError(f"argument `models`[{j}] must be a "
                                         "mrctl.dampers.BoucWen", argument="models")
            self.models = list(models)
        self.period = period_or_none(period)
        self._law = _core.SlidingMode(
            self.S, self.G, np.diag(self.f_sw), self.phi.tolist(), law=law,
            models=None if self.models is None else [m._model for m in self.models],
            eps=self.eps, period=self.period)

    @property
    def n_dampers(self) -> int:
        """Dampers commanded."""
        return self.S.shape[0]


@register("sliding-mode")
def _sliding_mode(structure: Any, dampers: Any, *, v_max: float = 5.0, period: float | None = None,
                  law: Any = None, f_sw: Any = None, a_ref: Any = 3.0, tau: Any = 0.01,
                  q_drift: Any = 1.0, q_disp: Any = 0.0, r: Any = 1.0, Q: Any = None, R: Any = None,
                  eps: Any = 1e-6) -> SlidingMode:
    """Sliding mode control. Options: ``law`` (default ``"bouc-wen-inverse"`` for
    Bouc-Wen dampers, else ``"clipped"``), ``f_sw``, ``a_ref`` (3 m/s^2), ``tau``
    (10 ms), the LQR weights ``q_drift`` (1), ``q_disp`` (0), ``r`` (1), ``Q``, ``R``,
    and ``eps``."""
    dampers = list(dampers)
    if law is None:
        law = ("bouc-wen-inverse" if dampers and all(isinstance(d, BoucWen) for d in dampers)
               else "clipped")
    return SlidingMode(structure, law=law,
                       models=dampers if law == "bouc-wen-inverse" else None, f_sw=f_sw,
                       a_ref=a_ref, tau=tau, q_drift=q_drift, q_disp=q_disp, r=r, Q=Q, R=R,
                       eps=eps, period=period)
