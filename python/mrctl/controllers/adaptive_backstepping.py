"""`AdaptiveBackstepping`: the base-isolated building's adaptive backstepping laws
(seed 5.2, Theorems 1 and 2, 5.6-5.34), run in Rust at the controller's period."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, Literal

import numpy as np

from .. import _core
from ..dampers import BoucWen, FrictionIsolator
from ..exceptions import ParameterError, SettingError, ShapeError
from ._checks import period_or_none
from ._checks import positive as _positive
from ._registry import register
from .base import Controller

__all__ = ["AdaptiveBackstepping", "base_parameters", "SEED_GAINS"]

#: The seed's gains of 5.2.2: ``h1, h2`` (1/s), ``lambda``, ``r1..r4``.
SEED_GAINS = {"h1": 1.5, "h2": 86.3, "lam": 1.0, "r": (10.0, 1.0, 10.0, 1.0)}


def _four(name: str, value: Any, positive: bool) -> tuple[float, ...]:
    a = np.asarray(value, dtype=float)
    if a.shape != (4,):
        raise ShapeError(f"argument `{name}` has shape {a.shape}, expected (4,) "
                         "(c0, k0, c_bf, k_bf)", argument=name)
    if not np.all(np.isfinite(a)) or (positive and np.any(a <= 0)):
        raise ParameterError(f"argument `{name}` = {a.tolist()} must be finite"
                             + (" and > 0" if positive else ""), argument=name)
    return tuple(float(x) for x in a)


def base_parameters(structure: Any, base: int = 0) -> dict[str, float]:
    """``m0, c0, k0, c_bf, k_bf`` of a shear building's base (4.2, 4.5, 4.7-4.8).

    The base is degree of freedom ``base`` (0), the first floor the next one: ``C[0, 0]
    = c0 + c_bf``, ``C[0, 1] = -c_bf`` and likewise for ``K``.

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> p = base_parameters(presets.base_isolated("relative"))
    >>> p["m0"], p["k0"], p["k_bf"]
    (600000.0, 11840000.0, 900000000.0)
    """
    M, C, K = (np.asarray(a, float) for a in (structure.M, structure.C, structure.K))
    b = base
    return {"m0": float(M[b, b]), "c0": float(C[b, b] + C[b, b + 1]),
            "k0": float(K[b, b] + K[b, b + 1]), "c_bf": float(-C[b, b + 1]),
            "k_bf": float(-K[b, b + 1])}


class AdaptiveBackstepping(Controller):
    r"""Adaptive backstepping of a base with an MR damper (Theorems 1 and 2).

    With ``y1, y2`` the absolute base displacement and velocity (measured ``q_b + x_g``,
    ``q_b' + x_g'``), ``e1 = y1``, ``e2 = y2 + h1 y1`` (5.13-5.15), the desired MR
    force on the base is

    - Theorem 1 (5.8): ``u = -Phi - f_g + c0^ y2 + k0^ y1 + f_bf^ - m0 h1 y2 - m0 e1
      - m0 h2 e2`` with the measured isolator force ``Phi``, ``f_g = c0 x_g' + k0 x_g``
      (4.4 prints the opposite sign; the base's spring and dashpot pull it towards the
      ground) and ``z`` from the measured MR force at the held command (clipped to its
      bound ``(kappa / (phi + beta))^(1/n)`` when ``phi >= |beta|``);
    - Theorem 2 (5.29): ``-Phi - f_g`` replaced by ``Delta1 y2 - (Delta0 + Delta1 D_v +
      F) sgn(e2)`` (5.22-5.27, ``F = c0 D_v + k0 D_d``), ``z`` by the estimate ``zhat`` of
      5.28 (``zhat + lambda e2`` in the denominator);

    ``f_bf^ = c_bf^ (y2 - x_a1') + k_bf^ (y1 - x_a1)``, and the command inverts 4.9:
    ``v = (-u - c_a s - alpha_a z) / (c_b s + alpha_b z)`` (0 when ``|den| < eps``),
    saturated to ``[0, v_max]``. The estimates follow ``c0^' = -(r1 / m0) e2 y2``,
    ``k0^' = -(r2 / m0) e2 y1``, ``c_bf^' = -(r3 / m0) e2 (y2 - x_a1')``, ``k_bf^' =
    -(r4 / m0) e2 (y1 - x_a1)``: the sign that gives 5.21 ``V' = -h1 e1^2 - h2 e2^2``
    with 5.16 (5.9-5.12 print the opposite one). They are integrated at the controller
    rate with the regressors held between samples. ``s`` is the damper's elongation
    rate (``damper_velocity="relative"``, 4.9-4.10) or ``y2`` as 5.8 and 5.29 print
    (``"absolute"``). Theorem 2 states ``h2 = lambda alpha_mra / m0`` (0.075 1/s with the
    seed's values) while its example uses ``h2 = 86.3``, ``lambda = 1``: ``h2`` is a free
    gain here. Zapateiro, Karimi & Luo (2008); the seed's 5.2.

    Parameters
    ----------
    model : mrctl.dampers.BoucWen
        The MR damper model (4.9-4.11), without command filter.
    m0, c0, k0 : float
        Base mass (kg) and nominal base damping (N s/m) and stiffness (N/m).
    theta0 : sequence of 4 floats
        Initial estimates ``c0^, k0^, c_bf^, k_bf^``.
    theorem : {1, 2}
        Which law (default 2, the implementable one).
    h1, h2, lam : float
        Gains ``h1, h2 > 0`` (1/s) and ``lambda >= 0``; the seed's 1.5, 86.3, 1.
    r : sequence of 4 floats
        Adaptation gains ``r1..r4 > 0``; the seed's (10, 1, 10, 1).
    isolator : FrictionIsolator, optional
        The friction isolator (Theorem 2's bounds 5.26-5.27 need it).
    isolator_index : int or None
        Damper index of the isolator (Theorem 1 reads its force); None: no isolator.
    mr_index : int
        Damper index of the MR damper.
    D_d, D_v : float
        Bounds of ``|x_g|`` (m) and ``|x_g'|`` (m/s) (5.22), Theorem 2.
    s0 : float, optional
        Largest sliding velocity ``|y2 - x_g'|_0`` (m/s) of 5.26-5.27; ``1 / nu`` (5.23)
        by default.
    damper_velocity : {"relative", "absolute"}
        See above.
    base, first : int
        Degree-of-freedom indices of the base and of the first floor.
    period : float, optional
        Sampling period (s); None (default) samples every integration step.
    eps : float
        Guard of the denominator (N/V).

    Examples
    --------
    >>> from mrctl.dampers import presets
    >>> c = AdaptiveBackstepping(model=presets.base_isolated_damper(), m0=6e5, c0=1.77e6,
    ...                          k0=1.184e7, theta0=[1.77e6, 1.184e7, 2.3e7, 9e8],
    ...                          isolator=presets.base_isolator())
    >>> c.requires
    ('q', 'qd', 'vg', 'xg')
    """

    name = "adaptive-backstepping"

    def __init__(self, *, model: BoucWen, m0: float, c0: float, k0: float, theta0: Sequence[float],
                 theorem: int = 2, h1: float = 1.5, h2: float = 86.3, lam: float = 1.0,
                 r: Sequence[float] = (10.0, 1.0, 10.0, 1.0),
                 isolator: FrictionIsolator | None = None, isolator_index: int | None = 0,
                 mr_index: int = 1, D_d: float = 0.25, D_v: float = 0.4, s0: float | None = None,
                 damper_velocity: Literal["relative", "absolute"] = "relative", base: int = 0,
                 first: int = 1, period: float | None = None, eps: float = 1e-6) -> None:
        if not isinstance(model, BoucWen):
            raise ParameterError("argument `model` must be a mrctl.dampers.BoucWen",
                                 argument="model")
        if model.params["eta"] is not None:
            raise ParameterError("argument `model` must have no command filter (eta): the "
                                 "law inverts 4.9", argument="model")
        if theorem not in (1, 2) or isinstance(theorem, bool):
            raise SettingError(f"argument `theorem` = {theorem!r}: expected 1 or 2",
                               argument="theorem")
        if damper_velocity not in ("relative", "absolute"):
            raise SettingError(f"argument `damper_velocity` = {damper_velocity!r}: expected "
                               "'relative' or 'absolute'", argument="damper_velocity")
        self.theorem = int(theorem)
        self.model = model
        self.m0 = _positive("m0", m0)
        self.c0 = _positive("c0", c0, allow_zero=True)
        self.k0 = _positive("k0", k0, allow_zero=True)
        self.theta0 = _four("theta0", theta0, positive=False)
        self.h1 = _positive("h1", h1)
        self.h2 = _positive("h2", h2)
        self.lam = _positive("lam", lam, allow_zero=True)
        self.r = _four("r", r, positive=True)
        self.period = period_or_none(period)
        self.eps = _positive("eps", eps)
        self.damper_velocity = damper_velocity
        for nm, i in (("mr_index", mr_index), ("base", base), ("first", first)):
            if isinstance(i, bool) or int(i) != i or i < 0:
                raise ParameterError(f"argument `{nm}` = {i!r} must be an integer >= 0",
                                     argument=nm)
        if isolator_index is not None and (int(isolator_index) != isolator_index
                                           or isolator_index < 0
                                           or isolator_index == mr_index):
            raise ParameterError(f"argument `isolator_index` = {isolator_index!r} must be a "
                                 "damper index other than `mr_index`",
                                 argument="isolator_index")
        self.mr_index, self.base, self.first = int(mr_index), int(base), int(first)
        self.isolator_index = None if isolator_index is None else int(isolator_index)
        self.friction = None
        if self.theorem == 2:
            if not isinstance(isolator, FrictionIsolator):
                raise ParameterError("Theorem 2 needs `isolator` (a mrctl.dampers."
                                     "FrictionIsolator) for its friction bounds 5.26-5.27",
                                     argument="isolator")
            p = isolator.params
            s0 = 1.0 / p["nu"] if s0 is None and p["nu"] > 0 else s0
            if s0 is None:
                raise ParameterError("argument `s0` is required when nu = 0", argument="s0")
            self.friction = {"mu_max": p["mu_max"], "delta_mu": p["delta_mu"], "nu": p["nu"],
                             "Q": p["Q"], "s0": _positive("s0", s0),
                             "D_d": _positive("D_d", D_d, allow_zero=True),
                             "D_v": _positive("D_v", D_v, allow_zero=True)}
        groups = {"q", "qd", "xg", "vg"}
        if self.theorem == 1:
            groups |= {"force_physical"} | ({"force"} if self.isolator_index is not None
                                            else set())
        self.requires = tuple(sorted(groups))
        f = self.friction
        self._law = _core.AdaptiveBackstepping(
            theorem=self.theorem, damper_velocity=self.damper_velocity, m0=self.m0,
            h1=self.h1, h2=self.h2, lam=self.lam, r=list(self.r), theta0=list(self.theta0),
            c0=self.c0, k0=self.k0,
            friction=None if f is None else (f["mu_max"], f["delta_mu"], f["nu"], f["Q"],
                                             f["s0"], f["D_d"], f["D_v"]),
            base=self.base, first=self.first, mr=self.mr_index,
            isolator=self.isolator_index, model=self.model._model, eps=self.eps,
            period=self.period)

    def bounds(self) -> tuple[float, float]:
        """Theorem 2's ``(Delta1, Delta0 + Delta1 D_v + F)`` of 5.22-5.27 (N s/m, N).

        Examples
        --------
        >>> from mrctl.dampers import presets
        >>> c = AdaptiveBackstepping(model=presets.base_isolated_damper(), m0=6e5, c0=0.0,
        ...                          k0=0.0, theta0=[0, 0, 0, 0], D_v=0.0,
        ...                          isolator=presets.base_isolator())
        >>> [round(b / 58839900.0, 4) for b in c.bounds()]   # per unit Q
        [0.2313, 0.0356]
        """
        if self.friction is None:
            return (0.0, 0.0)
        f = self.friction
        nu, s = f["nu"], f["s0"]
        den = 1 + nu * s + nu**2 * s**2 / 2 + nu**3 * s**3 / 6
        d0 = (f["mu_max"] - f["delta_mu"]) / den * f["Q"]
        d1 = f["mu_max"] * (nu + nu**2 * s / 2 + nu**3 * s**2 / 6) / den * f["Q"]
        return (d1, d0 + d1 * f["D_v"] + self.c0 * f["D_v"] + self.k0 * f["D_d"])


@register("adaptive-backstepping")
def _adaptive_backstepping(structure: Any, dampers: Any, *, v_max: float = 5.0,
                           period: float | None = None, theorem: Any = 2, h1: Any = 1.5,
                           h2: Any = 86.3, lam: Any = 1.0, r: Any = (10.0, 1.0, 10.0, 1.0),
                           theta0: Any = None, D_d: Any = 0.25, D_v: Any = 0.4, s0: Any = None,
                           damper_velocity: Any = "relative",
                           eps: Any = 1e-6) -> AdaptiveBackstepping:
    """Adaptive backstepping (Theorems 1, 2) designed for a base-isolated ``structure``.

    The MR damper is the first `mrctl.dampers.BoucWen` of ``dampers`` and the isolator
    the first `mrctl.dampers.FrictionIsolator` (none: ``Phi = 0``, and Theorem 2 then
    needs one); the base is degree of freedom 0. ``m0, c0, k0`` are read from the
    structure (`base_parameters`) and the estimates start at the structure's own
    values, ``theta0 = (c0, k0, c_bf, k_bf)``, unless given. Defaults: Theorem 2, the
    seed's gains ``h1 = 1.5``, ``h2 = 86.3``, ``lambda = 1``, ``r = (10, 1, 10, 1)``;
    ``D_d = 0.25 m``, ``D_v = 0.4 m/s`` (bounds of El Centro- and Taft-class ground
    motion: El Centro NS has 0.33 m/s, Taft 0.16 m/s), ``s0 = 1 / nu`` (5.23),
    ``period`` None (every integration step).
    """
    dampers = list(dampers)
    mr = next((i for i, d in enumerate(dampers) if isinstance(d, BoucWen)), None)
    if mr is None:
        raise ParameterError("adaptive-backstepping needs a Bouc-Wen MR damper among "
                             "`dampers`", argument="dampers")
    iso = next((i for i, d in enumerate(dampers) if isinstance(d, FrictionIsolator)), None)
    p = base_parameters(structure)
    if theta0 is None:
        theta0 = (p["c0"], p["k0"], p["c_bf"], p["k_bf"])
    _positive("v_max", v_max)
    return AdaptiveBackstepping(
        model=dampers[mr], m0=p["m0"], c0=p["c0"], k0=p["k0"], theta0=theta0,
        theorem=theorem, h1=h1, h2=h2, lam=lam, r=r,
        isolator=None if iso is None else dampers[iso], isolator_index=iso, mr_index=mr,
        D_d=D_d, D_v=D_v, s0=s0, damper_velocity=damper_velocity,
        period=period, eps=eps)
