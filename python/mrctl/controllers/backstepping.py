r"""`Backstepping`: the 3-story building's backstepping controllers of the seed's 5.3
(5.35-5.49), run in Rust (``crates/mr_core/src/control/backstepping.rs``).

The first floor in absolute coordinates, :math:`y_1 = x_{a1} = q_1 + x_g`,
:math:`y_2 = \dot x_{a1}` (5.40-5.41), gets the desired damper force

.. math::

    f_{mr} = (m_1 - k_{11} + h_1 h_2 m_1) y_1 + (h_1 m_1 - c_{11} + h_2 m_1) y_2
             - f_c + f_g \qquad (5.42)

with the coupling :math:`f_c = c_{12}\dot x_{a2} + k_{12} x_{a2}` (5.38) and the ground
term :math:`f_g = (c_{11}+c_{12})\dot x_g + (k_{11}+k_{12}) x_g` (5.39). Applied exactly
it gives :math:`\dot V = -h_1 e_1^2 - h_2 e_2^2` for :math:`V = (e_1^2 + e_2^2)/2`,
:math:`e_1 = y_1`, :math:`e_2 = y_2 + h_1 y_1` (5.43-5.47). The voltage comes from the
clipped law 5.48 (``"clipped-backstepping"``) or from inverting the damper's Bouc-Wen
model (4.20) with an online :math:`z` observer and the RTHT scales :math:`S_L, S_F`
(5.49, ``"model-backstepping"``).

The gains. In SI the ``1`` beside :math:`m_1` in 5.42 is 1 s\ :sup:`-2` and
:math:`h_1, h_2` are rates (1/s): the target first-floor motion is
:math:`\ddot y_1 = -(1 + h_1 h_2) y_1 - (h_1 + h_2)\dot y_1`, a 1 rad/s (0.16 Hz)
oscillator in absolute coordinates. With the seed's :math:`h_1 = 10^{-3}`,
:math:`h_2 = 10^{-6}` (5.3.2; the defaults here) the gain terms :math:`h_1 h_2 m_1 =
2\times 10^{-5}` N/m and :math:`(h_1+h_2) m_1 = 20` N s/m are negligible beside
:math:`k_{11} = 9.9\times 10^{6}` N/m and :math:`c_{11} = 7.2\times 10^3` N s/m: the law
asks the damper to cancel the first story's own restoring and damping forces (an
isolation target for the first floor) and :math:`V` decays at a rate of about
:math:`10^{-3}` 1/s only. The gains barely change the commands. They are usable all
the same: the voltage laws realize the dissipative part of that demand, and on El Centro,
Loma Prieta and Northridge at 0.4 both controllers give J1, J2 < 1 and J3 below the
uncontrolled drift (``examples/backstepping_table52.py``,
``tests/test_controllers_backstepping.py``). Larger gains (e.g. 2 and 7 1/s) make V decay within
seconds with the ideal force; they also raise the demand.

5.49 as printed carries ``f_c - f_g + S_F[c_mra ...]``; solving
:math:`S_F f^*(v) = f_{mr}` of 5.42 for :math:`v` (as the seed says it does) gives
``-f_c + f_g - S_F[c_mra ...]``, which is implemented, with :math:`c_{0b} = c_{mrb}`
(SPEC-NOTES 9).
"""

from __future__ import annotations

from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike

from .. import _core
from ..dampers import BoucWen
from ..exceptions import ParameterError, SettingError, ShapeError
from ._checks import period_or_none
from ._checks import positive as _positive
from ._registry import register
from .base import Controller

__all__ = ["Backstepping", "H1", "H2", "LAWS"]

#: The seed's gains (5.3.2), 1/s.
H1 = 1e-3
H2 = 1e-6

#: Voltage laws: ``"clipped"`` (5.48), ``"model-based"`` (5.49), ``"direct"`` (the
#: command is the desired force 5.42 in N; for checking the force law only).
LAWS = ("clipped", "model-based", "direct")


class Backstepping(Controller):
    """Backstepping force law 5.42 for a damper at the first floor, with a voltage law.

    Parameters
    ----------
    m_1 : float
        First-floor mass (kg).
    k_row, c_row : array_like
        First rows of the stiffness (N/m) and damping (N s/m) matrices, ``k_11, k_12,
        ...`` (5.38-5.39 use ``k_11, k_12``; further entries enter ``f_c`` likewise).
    h1, h2 : float
        Backstepping gains (1/s, > 0); default the seed's 1e-3 and 1e-6 (see the module
        docstring for what they do at this scale).
    law : str
        One of `LAWS`.
    model : mrctl.dampers.BoucWen, optional
        The damper model inverted by ``"model-based"`` (5.49).
    eps : float
        Guard of 5.49's denominator (N/V): ``v = 0`` below it ("otherwise v = 0").
    period : float, optional
        Sampling period (s); None: the integration step.
    name : str
        The ``--controller`` name it reports.

    Examples
    --------
    >>> from mrctl.controllers.backstepping import Backstepping
    >>> c = Backstepping(20253.0, [9.932e6, -5.661e6, 0.0], [7243.2, -2070.0, 0.0])
    >>> c.requires
    ('force', 'q', 'qd', 'vg', 'xg')
    """

    def __init__(self, m_1: float, k_row: ArrayLike, c_row: ArrayLike, *, h1: float = H1,
                 h2: float = H2, law: Literal["clipped", "model-based", "direct"] = "clipped",
                 model: BoucWen | None = None, eps: float = 1e-6, period: float | None = None,
                 name: str = "clipped-backstepping") -> None:
        self.m_1 = _positive("m_1", m_1)
        self.h1 = _positive("h1", h1)
        self.h2 = _positive("h2", h2)
        self.eps = _positive("eps", eps)
        k = np.asarray(k_row, dtype=float)
        c = np.asarray(c_row, dtype=float)
        if k.ndim != 1 or k.size == 0 or c.shape != k.shape:
            raise ShapeError(f"arguments `k_row`, `c_row` must be 1-D of equal length, got "
                             f"{k.shape} and {c.shape}", argument="k_row")
        if not (np.all(np.isfinite(k)) and np.all(np.isfinite(c))):
            raise ParameterError("arguments `k_row`, `c_row` must be finite", argument="k_row")
        self.k_row, self.c_row = k, c
        if law not in LAWS:
            raise SettingError(f"argument `law` = {law!r}: expected one of {', '.join(LAWS)}",
                               argument="law")
        if law == "model-based" and not isinstance(model, BoucWen):
            raise ParameterError("the model-based law (5.49) needs `model`, a "
                                 "mrctl.dampers.BoucWen", argument="model")
        self.law, self.model = law, model
        self.period = period_or_none(period)
        self.name = name
        self.requires = tuple(sorted({"q", "qd", "xg", "vg"}
                                     | ({"force"} if law == "clipped" else set())))
        self._law = _core.Backstepping(
            self.m_1, k.tolist(), c.tolist(), h_1=self.h1, h_2=self.h2, law=law,
            model=None if model is None else model._model, eps=self.eps, period=self.period)


def _design(structure: Any, dampers: Any, law: Literal["clipped", "model-based"], name: str, *,
            period: float | None, h1: float, h2: float, eps: float) -> Backstepping:
    M = np.asarray(structure.M, float)
    D_s = np.asarray(structure.D_s, float)
    first = np.zeros(M.shape[0])
    first[0] = 1.0
    if D_s.shape != (1, M.shape[0]) or not np.array_equal(D_s[0], first):
        raise ParameterError(f"controller {name!r} needs one damper between the ground and "
                             "the first floor (D_s = [1, 0, ...], 5.36)", argument="structure")
    if np.any(M[0, 1:] != 0):
        raise ParameterError(f"controller {name!r} needs a lumped first-floor mass "
                             "(M[0, 1:] = 0, 5.36)", argument="structure")
    model = None
    if law == "model-based":
        model = list(dampers)[0]
        if not isinstance(model, BoucWen):
            raise ParameterError(f"controller {name!r} inverts a Bouc-Wen damper (5.49); got "
                                 f"{type(model).__name__}", argument="dampers")
    return Backstepping(M[0, 0], np.asarray(structure.K, float)[0],
                        np.asarray(structure.C, float)[0], h1=h1, h2=h2, law=law, model=model,
                        eps=eps, period=period, name=name)


@register("clipped-backstepping")
def _clipped_backstepping(structure: Any, dampers: Any, *, v_max: float = 5.0,
                          period: float | None = None, h1: Any = H1, h2: Any = H2) -> Any:
    """Backstepping 5.42 with the clipped law 5.48; gains ``h1, h2`` (1/s), default the
    seed's 1e-3, 1e-6."""
    return _design(structure, dampers, "clipped", "clipped-backstepping", period=period,
                   h1=h1, h2=h2, eps=1e-6)


@register("model-backstepping")
def _model_backstepping(structure: Any, dampers: Any, *, v_max: float = 5.0,
                        period: float | None = None, h1: Any = H1, h2: Any = H2,
                        eps: Any = 1e-6) -> Any:
    """Backstepping 5.42 through the Bouc-Wen inversion 5.49 (online ``z`` observer, RTHT
    scales of the run); gains ``h1, h2`` (1/s), default the seed's 1e-3, 1e-6; ``eps``
    (N/V) the guard of the denominator."""
    return _design(structure, dampers, "model-based", "model-backstepping", period=period,
                   h1=h1, h2=h2, eps=eps)


@register("suspension-backstepping")
def _suspension_backstepping(structure: Any, dampers: Any = None, *, v_max: float = 1.0,
                             period: float | None = None, h1: Any = None, h2: Any = None,
                             alpha_eq: Any = None) -> Any:
    """Backstepping 5.60 for the suspension rig (``structure`` a
    `mrctl.suspension.SuspensionRig`; run it with ``rig.simulate(..., controller=c)``);
    gains and period default to `mrctl.suspension.backstepping`'s ``H1, H2, PERIOD``."""
    from ..suspension import backstepping as sb
    from ..suspension.rig import SuspensionRig

    if not isinstance(structure, SuspensionRig):
        raise ParameterError("controller 'suspension-backstepping' is designed for the "
                             "suspension rig (mrctl.suspension.SuspensionRig), not a building",
                             argument="structure")
    return sb.SuspensionBackstepping(h1=sb.H1 if h1 is None else h1,
                                     h2=sb.H2 if h2 is None else h2,
                                     period=sb.PERIOD if period is None else period,
                                     alpha_eq=alpha_eq)
