"""`LinearFeedback`: measured outputs -> a discrete linear system -> desired damper
forces -> a voltage law, run in Rust at the controller's period.

The common shape of the clipped-optimal controller (Dyke et al. 1996: a Kalman filter
on the measured accelerations and forces with an LQR gain), the QFT compensators of
ch. 6 (discretized by Tustin or ZOH) and the static H2/Hinf gains of ch. 7.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike

from .. import _core
from ..dampers import BoucWen, Damper
from ..exceptions import NonFiniteError, ParameterError, SettingError, ShapeError
from .base import Controller

#: The laws of `LinearFeedback` (see its docstring).
Law = Literal["clipped", "modified-clipped", "bouc-wen-inverse", "magnitude", "direct"]

__all__ = ["LinearFeedback", "OUTPUT_NAMES", "LAWS"]

#: Output names: per floor, per damper, or ground (index 0).
OUTPUT_NAMES = {"q": "floor", "qd": "floor", "drift": "floor", "drift_velocity": "floor",
                "acc": "floor", "abs_q": "floor", "abs_qd": "floor", "ag": "ground",
                "vg": "ground", "xg": "ground", "force": "damper", "force_physical": "damper"}

#: Voltage laws (see `LinearFeedback`).
LAWS = ("clipped", "modified-clipped", "bouc-wen-inverse", "magnitude", "direct")

# The measured channel group behind each output name.
_GROUP = {"q": "q", "qd": "qd", "drift": "q", "drift_velocity": "qd", "acc": "acc",
          "abs_q": "q", "abs_qd": "qd", "ag": "ag", "vg": "vg", "xg": "xg", "force": "force",
          "force_physical": "force_physical"}


def _matrix(name: str, a: ArrayLike, shape: tuple[int, int]) -> np.ndarray:
    m = np.asarray(a, dtype=float)
    if m.size == 0 and 0 in shape:
        return np.zeros(shape)
    m = np.atleast_2d(m)
    if m.shape != shape:
        raise ShapeError(f"argument `{name}` has shape {m.shape}, expected {shape}",
                         argument=name)
    if not np.all(np.isfinite(m)):
        raise NonFiniteError(f"argument `{name}` holds NaN or infinity", argument=name)
    return m


class LinearFeedback(Controller):
    """Discrete linear feedback with a semiactive voltage law.

    At every sample ``k`` (period ``period``) the measured outputs ``y_k`` give the
    desired forces ``f_c = C x_k + D y_k`` (N, as applied to the structure) and the
    state moves to ``x_{k+1} = A x_k + B y_k``; then the voltage law gives the command:

    - ``"clipped"``: ``v = V_max H((f_c - f) f)`` (Dyke et al. 1996; seed 5.48);
    - ``"modified-clipped"``: ``v = V_max min(|f_c| / f_max, 1)`` where ``(f_c - f) f
      > 0``, else 0 (Yoshida & Dyke 2004);
    - ``"bouc-wen-inverse"``: the command that makes each damper's Bouc-Wen model
      (4.20) give ``f_c / S_F``, with ``z`` from an online observer (5.28) and the
      elongation ``D_s q / S_L``; 0 when the denominator is below ``eps`` (5.49, 7.29);
    - ``"direct"``: ``v = f_c`` (the linear system outputs commands: a voltage, or the
      force of a force-commanded device such as `mrctl.devices.IdealActuator`, so that
      an active controller, e.g. an LQR gain ``D = -K`` on ``[q; q']``, runs too).

    The law is compiled at construction (``_law``); the run binds it to the
    structure (sizes checked, ``V_max`` and the RTHT scales taken from the run).

    Parameters
    ----------
    outputs : sequence of (str, int)
        The measured outputs, in the order of the columns of ``B`` and ``D``: names of
        `OUTPUT_NAMES` with a floor or damper index (0-based; 0 for ``ag, vg, xg``).
    A, B, C, D : array_like
        The discrete system, shapes ``(nx, nx)``, ``(nx, ny)``, ``(n_d, nx)``,
        ``(n_d, ny)``; ``nx = 0`` (empty ``A, B, C``) is a static gain ``f_c = D y``.
    law : str
        One of `LAWS`.
    period : float
        The sampling period (s) the system was discretized at.
    f_max : float or sequence, optional
        Force capacity per damper (N), for ``"modified-clipped"``.
    models : sequence of mrctl.dampers.BoucWen, optional
        The damper models to invert, for ``"bouc-wen-inverse"``.
    eps : float
        Guard of the inversion's denominator (N/V).
    alpha_a, alpha_b : float or sequence, optional
        Per damper, for ``"magnitude"``: ``|f_c| = alpha_a + alpha_b v`` (units of
        ``f_c``; ``alpha_a >= 0``, ``alpha_b > 0``). Both or neither.
    x0 : array_like, optional
        Initial state (default zero).
    name : str
        The ``--controller`` name it reports.

    Examples
    --------
    A static velocity feedback on the first floor, clipped:

    >>> from mrctl.controllers import LinearFeedback
    >>> c = LinearFeedback([("qd", 0)], [], [], [], [[-2.0e4]], law="clipped", period=1e-3)
    >>> c.n_dampers
    1
    """

    def __init__(self, outputs: Sequence[tuple[str, int]], A: ArrayLike, B: ArrayLike,
                 C: ArrayLike, D: ArrayLike, *, law: Law, period: float,
                 f_max: float | Sequence[float] | None = None,
                 models: Sequence[Damper] | None = None, eps: float = 1e-6,
                 alpha_a: float | Sequence[float] | None = None,
                 alpha_b: float | Sequence[float] | None = None,
                 x0: ArrayLike | None = None, name: str = "linear-feedback") -> None:
        outs = []
        for item in outputs:
            try:
                key, index = item
            except (TypeError, ValueError):
                raise SettingError(f"argument `outputs` item {item!r} must be (name, index)",
                                   argument="outputs") from None
            if key not in OUTPUT_NAMES:
                raise SettingError(f"argument `outputs` has {key!r}: expected one of "
                                   f"{', '.join(OUTPUT_NAMES)}", argument="outputs")
            if int(index) != index or index < 0:
                raise SettingError(f"argument `outputs` index {index!r} must be an integer "
                                   ">= 0", argument="outputs")
            outs.append((key, int(index)))
        D = np.atleast_2d(np.asarray(D, dtype=float))
        n_d, ny = D.shape
        if ny != len(outs):
            raise ShapeError(f"argument `D` has {ny} columns, expected {len(outs)} (one per "
                             "output)", argument="D")
        A = np.asarray(A, dtype=float)
        nx = 0 if A.size == 0 else np.atleast_2d(A).shape[0]
        self.A = _matrix("A", A, (nx, nx))
        self.B = _matrix("B", B, (nx, ny))
        self.C = _matrix("C", C, (n_d, nx))
        self.D = _matrix("D", D, (n_d, ny))
        self.x0 = _matrix("x0", np.zeros(nx) if x0 is None else x0, (1, nx)).ravel()
        if law not in LAWS:
            raise SettingError(f"argument `law` = {law!r}: expected one of {', '.join(LAWS)}",
                               argument="law")
        if not (np.isfinite(period) and period > 0):
            raise SettingError(f"argument `period` = {period!r}: must be finite and > 0",
                               argument="period")
        self.outputs = outs
        self.law = law
        self.period = float(period)
        self.name = name
        self.eps = float(eps)
        if not (np.isfinite(self.eps) and self.eps > 0):
            raise ParameterError(f"argument `eps` = {eps!r}: must be > 0", argument="eps")
        self.f_max = None
        if law == "modified-clipped":
            if f_max is None:
                raise ParameterError("the modified clipped law needs `f_max`",
                                     argument="f_max")
            fm = np.broadcast_to(np.asarray(f_max, dtype=float), (n_d,)).copy()
            if not np.all(np.isfinite(fm) & (fm > 0)):
                raise ParameterError("argument `f_max` must be finite and > 0",
                                     argument="f_max")
            self.f_max = fm
        self.alpha = None
        if (alpha_a is None) != (alpha_b is None):
            raise ParameterError("give both `alpha_a` and `alpha_b`, or neither",
                                 argument="alpha_b" if alpha_b is None else "alpha_a")
        if alpha_a is not None:
            if law != "magnitude":
                raise ParameterError(f"`alpha_a`, `alpha_b` belong to the magnitude law, not "
                                     f"{law!r}", argument="alpha_a")
            aa = np.broadcast_to(np.asarray(alpha_a, dtype=float), (n_d,)).copy()
            ab = np.broadcast_to(np.asarray(alpha_b, dtype=float), (n_d,)).copy()
            if not np.all(np.isfinite(aa) & (aa >= 0)):
                raise ParameterError("argument `alpha_a` must be finite and >= 0",
                                     argument="alpha_a")
            if not np.all(np.isfinite(ab) & (ab > 0)):
                raise ParameterError("argument `alpha_b` must be finite and > 0",
                                     argument="alpha_b")
            self.alpha = (aa, ab)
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
        self.requires = tuple(sorted({_GROUP[k] for k, _ in outs}
                                     | ({"force"} if law in ("clipped", "modified-clipped")
                                        or (law == "magnitude" and self.alpha is None)
                                        else set())
                                     | ({"q", "qd"} if law == "bouc-wen-inverse" else set())))
        self._law = _core.LinearFeedback(
            outs, self.A, self.B, self.C, self.D, law=law, period=self.period,
            f_max=None if self.f_max is None else self.f_max.tolist(),
            models=None if self.models is None else [m._model for m in self.models],
            eps=self.eps,
            alpha_a=None if self.alpha is None else self.alpha[0].tolist(),
            alpha_b=None if self.alpha is None else self.alpha[1].tolist(),
            x0=self.x0.tolist())

    @classmethod
    def from_lti(cls, sys: Any, period: float, method: str = "tustin", *,
                 law: Law, outputs: Sequence[tuple[str, int]] | None = None,
                 prewarp: float | None = None, **kwargs: Any) -> LinearFeedback:
        """From a python-control or scipy.signal linear system ``sys`` (inputs the
        measured ``outputs``, outputs one desired force or command per damper).

        A continuous ``sys`` is discretized at ``period`` (``method`` ``"tustin"``,
        optionally prewarped at ``prewarp`` rad/s, or ``"zoh"``); a discrete one must
        have been sampled at ``period`` (see `mrctl.controllers.lti_interop`).
        ``outputs`` defaults to the input names of a python-control ``sys`` when they
        are measured-output names (``"drift[0]"``, ``"acc[2]"``, ``"ag"``...: the
        output names of `mrctl.structures.Structure.to_control`). Other keywords
        (``f_max``, ``models``, ``eps``, ``name``) as the constructor.

        Raises
        ------
        SettingError
            Bad ``period`` or ``method``, or a discrete ``sys`` sampled at another
            period (argument ``period``).
        ShapeError
            If ``sys`` does not have one input per output (``D``).

        Examples
        --------
        A velocity feedback through a first-order lag, ``-2e4 / (0.005 s + 1)``:

        >>> import scipy.signal
        >>> from mrctl.controllers import LinearFeedback
        >>> sys = scipy.signal.lti([-2.0e4], [0.005, 1.0])
        >>> c = LinearFeedback.from_lti(sys, 1e-3, "tustin", outputs=[("qd", 0)],
        ...                             law="clipped")
        >>> c.A.shape, c.period
        ((1, 1), 0.001)
        """
        from .lti_interop import discrete_matrices, input_signals

        A, B, C, D = discrete_matrices(sys, period, method, prewarp)
        if outputs is None:
            outputs = input_signals(sys, OUTPUT_NAMES)
        return cls(outputs, A, B, C, D, law=law, period=period, **kwargs)

    @property
    def n_dampers(self) -> int:
        """Dampers commanded (rows of ``D``)."""
        return self.D.shape[0]
