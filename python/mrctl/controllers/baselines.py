"""The baselines (issue 3): the uncontrolled structure (no damper force), a constant
command per damper (`Passive`: passive-off at 0 V, passive-on at ``v_max``) and a
command table in time (`Scheduled`), with their ``--controller`` names."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .. import _core
from ..exceptions import ShapeError
from ._checks import period_or_none
from ._registry import register
from .base import Controller

__all__ = ["Uncontrolled", "Passive", "Scheduled"]


class Uncontrolled(Controller):
    """No damper force at all: the bare building (the reference of J1 and J2).

    Examples
    --------
    >>> from mrctl.controllers import Uncontrolled
    >>> Uncontrolled()._law is None
    True
    """

    name = "uncontrolled"
    _law = None

    def __eq__(self, other: Any) -> bool:
        return isinstance(other, Uncontrolled)

    def __hash__(self) -> int:
        return hash(Uncontrolled)


class Passive(Controller):
    """A constant command per damper: passive-off is ``Passive(0.0)``, passive-on
    ``Passive(v_max)``. ``v`` is one value for every damper or one per damper.

    Examples
    --------
    >>> from mrctl.controllers import Passive
    >>> Passive([0.0, 5.0]).v
    (0.0, 5.0)
    """

    name = "passive"

    def __init__(self, v: float | Sequence[float], period: float | None = None) -> None:
        a = np.asarray(v, dtype=float)
        if a.ndim > 1:
            raise ShapeError(f"argument `v` has shape {a.shape}, expected a number or one "
                             "per damper", argument="v")
        self.v = float(a) if a.ndim == 0 else tuple(a.tolist())
        self.period = period_or_none(period)
        self._law = _core.Passive(np.atleast_1d(a).tolist(), period=self.period)

    def __eq__(self, other: Any) -> bool:
        return isinstance(other, Passive) and (self.v, self.period) == (other.v, other.period)

    def __hash__(self) -> int:
        return hash((Passive, self.v, self.period))

    def __repr__(self) -> str:
        return f"Passive(v={self.v!r})"


class Scheduled(Controller):
    """A command table in time: ``t`` (s, increasing) and ``v`` of shape
    ``(len(t), n_dampers)`` (or ``(len(t),)`` for every damper), linear between rows,
    held at the first and last rows outside the table.

    Examples
    --------
    >>> from mrctl.controllers import Scheduled
    >>> Scheduled([0.0, 10.0], [0.0, 5.0]).period is None
    True
    """

    name = "scheduled"

    def __init__(self, t: ArrayLike, v: ArrayLike, period: float | None = None) -> None:
        self.t = np.asarray(t, dtype=float)
        self.v = np.asarray(v, dtype=float)
        if self.t.ndim != 1 or self.v.ndim not in (1, 2) or self.v.shape[0] != self.t.size:
            raise ShapeError(f"argument `v` of Scheduled has shape {self.v.shape}, expected "
                             f"({self.t.size},) or ({self.t.size}, n_dampers)", argument="v")
        self.period = period_or_none(period)
        self._law = _core.Scheduled(self.t.tolist(), self.v, period=self.period)


@register("uncontrolled")
def _uncontrolled(structure: Any, dampers: Any, *, v_max: float = 5.0,
                  period: float | None = None) -> Uncontrolled:
    """The bare structure: no damper force at all."""
    return Uncontrolled()


@register("passive-off")
def _passive_off(structure: Any, dampers: Any, *, v_max: float = 5.0,
                 period: float | None = None) -> Passive:
    """Every damper at 0 V."""
    return Passive(0.0, period=period)


@register("passive-on")
def _passive_on(structure: Any, dampers: Any, *, v_max: float = 5.0,
                period: float | None = None) -> Passive:
    """Every damper at ``v_max``."""
    return Passive(v_max, period=period)
