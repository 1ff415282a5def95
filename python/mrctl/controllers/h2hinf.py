"""The mixed H2/Hinf static output feedback of ch. 7 in the closed loop: the gain
``K`` of `mrctl.lmi.three_story_design` (LMIs 7.22, 7.27, gain 7.28, plant 7.30) on the
absolute floor accelerations gives the desired damper force ``F_2inf = K a_abs``
(7.7; N, applied, the damper's resisting-force sign of `mrctl.structures`, which is
`LinearFeedback`'s ``f_c`` sign: `mrctl.lmi.gain_signals`), and the voltage is

- ``h2hinf-model``: 7.29, ``v = (F_2inf / S_F - (c_mra xdot_p + k_mra x_p + alpha_mra
  z)) / (c_mrb xdot_p + k_mrb x_p + alpha_mrb z)``, the Bouc-Wen model 4.20 inverted
  with an online ``z`` observer (``x_p = x_r1 / S_L``); 0 where the denominator is
  below ``eps``;
- ``h2hinf-clipped``: the modified clipped algorithm (Yoshida & Dyke 2004, J. Eng.
  Mech. 130(4): 386-392), ``v = V_max min(|F_2inf| / f_max, 1)`` where ``(F_2inf - f)
  f > 0``, else 0, ``f_max`` the damper's force capacity. The cap is part of that law:
  with the RD-1005 (1260 N at 5 V and 5 cm/s, `bouc_wen_capacity`) times S_F = 60,
  ``f_max = 75.6 kN`` applied, so the command reaches V_max only when the demand reaches
  the damper's capacity and stays well below it otherwise (the report prints the peak
  command; docs/seed-readings.md #26). Pass ``f_max`` to set another capacity.

The LMI design takes 5-12 s and is cached per mode (``functools.lru_cache``, computed
once even when several threads ask). The gain
is designed for the nominal 3-story preset (docs/seed-readings.md #12: its verified ``gamma`` is
far from the seed's 131); any structure with 3 floors and the damper between the
ground and floor 1 runs it (e.g. under model error).
"""

from __future__ import annotations

import functools
import threading
from collections.abc import Sequence
from typing import Any

import numpy as np

from .._validate import real
from ..dampers import BoucWen
from ..exceptions import ParameterError, SettingError
from ..structures import Structure
from ._registry import register
from .capacity import XDOT_REF, bouc_wen_capacity
from .linear_feedback import LinearFeedback

__all__ = ["H2Hinf", "DEFAULT_PERIOD", "DESIGNS", "gain"]

#: Default controller period (s): the seed's T_s = 5e-4 s (7.3).
DEFAULT_PERIOD = 5e-4

#: ``design`` choices: the LMI modes of `mrctl.lmi.mixed_h2_hinf_sof`, or the seed's 7.31.
DESIGNS = ("mixed", "hinf", "seed")


_DESIGN_LOCK = threading.Lock()


@functools.cache
def _lmi_gain(mode: str) -> tuple[float, ...]:
    from .. import lmi

    return tuple(np.asarray(lmi.three_story_design(mode).K, dtype=float).ravel())


def _locked_gain(mode: str) -> tuple[float, ...]:
    # One design per mode even when several threads build controllers at once.
    with _DESIGN_LOCK:
        return _lmi_gain(mode)


def gain(design: str = "mixed") -> np.ndarray:
    """The gain ``K`` (1 x 3, N per m/s^2) of ``design`` (cached LMI design, or 7.31).

    Raises
    ------
    ParameterError
        Unknown ``design``.
    """
    if design not in DESIGNS:
        raise ParameterError(f"argument `design` = {design!r}: expected one of "
                             f"{', '.join(DESIGNS)}", argument="design")
    if design == "seed":
        from ..lmi.presets import SEED_K

        return np.array(SEED_K, dtype=float).reshape(1, 3)
    return np.array(_locked_gain(design)).reshape(1, 3)


def _check_structure(structure: Structure) -> None:
    if not isinstance(structure, Structure):
        raise ParameterError(f"argument `structure` must be a mrctl.structures.Structure, "
                             f"got {type(structure).__name__}", argument="structure")
    d_s = np.asarray(structure.D_s, dtype=float)
    if structure.n_dof != 3 or not np.array_equal(d_s, np.eye(1, 3)):
        raise ParameterError(f"the H2/Hinf gain is designed for the 3-story building with "
                             f"one damper between the ground and floor 1 (D_s = [[1, 0, 0]]);"
                             f" got {structure.n_dof} floors, D_s = {d_s.tolist()}",
                             argument="structure")


class H2Hinf(LinearFeedback):
    """Mixed H2/Hinf static feedback ``F_2inf = K a_abs`` with a semiactive law.

    Parameters
    ----------
    structure : mrctl.structures.Structure
        A 3-story building with one damper between the ground and floor 1.
    dampers : sequence of mrctl.dampers.Damper
        One model; a ``BoucWen`` for ``law="model"``.
    law : {"model", "clipped"}
        7.29 (Bouc-Wen inversion) or the modified clipped algorithm.
    design : {"mixed", "hinf", "seed"}
        The LMI design of `mrctl.lmi.three_story_design`, or the seed's 7.31 gain.
    K : array_like, optional
        A gain (1 x 3, N per m/s^2) to use instead of ``design``.
    f_max : float, optional
        Force capacity (N, applied) for ``law="clipped"``.
    period : float
        Controller period (s).
    eps : float
        Guard of 7.29's denominator (N/V, physical).

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> from mrctl.dampers import presets as dp
    >>> c = H2Hinf(presets.three_story(), [dp.rd1005()], law="model", design="seed")
    >>> c.K.tolist(), c.requires
    ([[493.9, -4.2, -95.95]], ('acc', 'q', 'qd'))
    """

    def __init__(self, structure: Structure, dampers: Sequence[Any], *, law: str,
                 design: str = "mixed", K: Any = None, f_max: float | None = None,
                 period: float = DEFAULT_PERIOD, eps: float = 1e-6) -> None:
        _check_structure(structure)
        if law not in ("model", "clipped"):
            raise ParameterError(f"argument `law` = {law!r}: expected 'model' or 'clipped'",
                                 argument="law")
        if len(dampers) != 1:
            raise ParameterError(f"argument `dampers` has {len(dampers)} models, the "
                                 "structure 1 damper", argument="dampers")
        if law == "model" and not isinstance(dampers[0], BoucWen):
            raise ParameterError("argument `dampers`[0] must be a mrctl.dampers.BoucWen for "
                                 "the inversion 7.29", argument="dampers")
        # The cheap checks before the LMI design (tens of seconds) that `gain` may run.
        real("period", period, positive=True, error=SettingError)
        real("eps", eps, positive=True)
        if f_max is not None and np.ndim(f_max) == 0:
            real("f_max", f_max, positive=True)
        if K is None and design not in DESIGNS:
            gain(design)  # the error naming `design`
        given = K is not None
        super().__init__([("acc", i) for i in range(3)], [], [], [],
                         K if given else gain(design),
                         law="bouc-wen-inverse" if law == "model" else "modified-clipped",
                         period=period, f_max=f_max,
                         models=list(dampers) if law == "model" else None, eps=eps,
                         name=f"h2hinf-{law}")
        self.K = self.D
        self.design = "given" if given else design


def _period(period: float | None, dt: float | None) -> float:
    """The controller period: ``period``, else 5e-4 s or the run's ``dt`` if longer;
    ``dt`` is checked here, before the design, not after it."""
    if dt is not None:
        dt = real("dt", dt, positive=True, error=SettingError)
    if period is not None:
        return period
    return DEFAULT_PERIOD if dt is None else max(dt, DEFAULT_PERIOD)


@register("h2hinf-model")
def _h2hinf_model(structure: Any, dampers: Any, *, v_max: float = 5.0, period: float | None = None,
                  dt: float | None = None, design: Any = "mixed", K: Any = None,
                  eps: Any = 1e-6) -> H2Hinf:
    """Mixed H2/Hinf (7.3) with the Bouc-Wen inversion 7.29.

    Options: ``design`` ("mixed" | "hinf" | "seed" (7.31)), ``K`` (a 1 x 3 gain instead),
    ``eps`` (1e-6); ``period`` defaults to 5e-4 s (or the run's ``dt`` if longer).
    """
    return H2Hinf(structure, dampers, law="model", design=design, K=K,
                  period=_period(period, dt), eps=eps)


@register("h2hinf-clipped")
def _h2hinf_clipped(structure: Any, dampers: Any, *, v_max: float = 5.0,
                    period: float | None = None, dt: float | None = None, design: Any = "mixed",
                    K: Any = None, f_max: Any = None, s_f: Any = 1.0,
                    xdot_ref: Any = XDOT_REF) -> H2Hinf:
    """Mixed H2/Hinf (7.3) with the modified clipped algorithm (Yoshida & Dyke 2004).

    Options as ``h2hinf-model``, plus ``f_max`` (N, applied; default the Bouc-Wen
    capacity at ``v_max`` and ``xdot_ref`` = 5 cm/s times ``s_f``, the RTHT force scale).
    """
    period = _period(period, dt)
    if f_max is None:
        try:
            f_max = bouc_wen_capacity(dampers[0], v_max, xdot_ref=xdot_ref, s_f=s_f)
        except (ParameterError, IndexError) as e:
            raise ParameterError(f"h2hinf-clipped: {e}", argument="f_max") from None
    return H2Hinf(structure, dampers, law="clipped", design=design, K=K, f_max=f_max,
                  period=period)
