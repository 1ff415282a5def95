"""Uncertain SISO plants from parametric models: parameter intervals and grids (seed 6.1).

An `UncertainPlant` is a function of named parameters returning the numerator and
denominator coefficients of ``P(s)`` (highest power first) together with the set of
parameter values to sample: intervals (``interval``), +-% ranges (``percent``) or
explicit values (``values``), combined as a Cartesian grid. The builders give the
seed's plants from `mrctl.structures.presets` in SI:

- `three_story_clipped`: 6.26, ``P_1 = 1 / (m_1 s^2 + c_11 s + k_11)`` with
  ``c_11``, ``k_11`` +-5 % (input: force on floor 1, N; output: x_r1, m);
- `three_story_model`: 6.35, ``P_2 = S_F z_0 / (m_1 s^2 + (c_11 + a_1 S_F/S_L) s +
  k_11 + a_2 S_F/S_L)`` with the damper parameters a_1, a_2, z_0 (input: u_d, N/m);
- `six_story`: 6.14 (floor 1) and 6.17 read with a_1 in the denominator
  (docs/seed-readings.md #10, as 6.13) (floor 2), with a_1, z_0 and +-10 % stiffness and damping
  (input: u_d, N/m; output: x_ri, m).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import limits
from .._validate import float_array, is_integer, real
from ..exceptions import NonFiniteError, ParameterError, ShapeError

__all__ = ["UncertainPlant", "IntervalSamples", "interval", "percent", "values",
           "three_story_clipped", "A2_UPPER_PRINTED", "A2_UPPER_CORRECTED",
           "three_story_model", "six_story", "RTHT_S_F", "RTHT_S_L"]

CM = 1e-2  # m per cm

#: RTHT force and length scales of the 3-story test (4.3.4): f = S_F f*, x_p = x / S_L.
RTHT_S_F = 60.0
RTHT_S_L = 7.25

PlantModel = Callable[..., tuple[ArrayLike, ArrayLike]]


def _finite_array(a: ArrayLike, argument: str) -> NDArray[np.float64]:
    try:  # float_array refuses complex, booleans, strings, ints beyond the float range
        arr = np.atleast_1d(float_array(argument, a))
    except ShapeError as e:
        raise ParameterError(str(e), argument=argument) from None
    if arr.ndim != 1 or arr.size == 0:
        raise ShapeError(f"argument `{argument}` must be a non-empty 1-D sequence",
                         argument=argument)
    if not np.all(np.isfinite(arr)):
        raise NonFiniteError(f"argument `{argument}` holds NaN or infinity",
                             argument=argument)
    return arr


class IntervalSamples(np.ndarray):
    """Samples of a parameter interval ``[lo, hi]`` that remember the interval (``lo``,
    ``hi``), so that robust stability can be checked over the whole interval
    (`mrctl.qft.robust_stability`), not only at the samples."""

    lo: float
    hi: float

    def __new__(cls, samples: NDArray[np.float64], lo: float, hi: float) -> IntervalSamples:
        obj = np.asarray(samples, dtype=np.float64).view(cls)
        obj.lo, obj.hi = float(lo), float(hi)
        return obj

    def __array_finalize__(self, obj: Any) -> None:
        self.lo = getattr(obj, "lo", float("nan"))
        self.hi = getattr(obj, "hi", float("nan"))


def interval(lo: float, hi: float, n: int = 5) -> NDArray[np.float64]:
    """``n`` equally spaced samples of the interval ``[lo, hi]`` (both ends included).

    The result remembers ``[lo, hi]`` (an `IntervalSamples`): the grid is what the
    templates sample; `mrctl.qft.robust_stability` checks the whole interval.

    Raises
    ------
    ParameterError
        If ``lo > hi`` or ``n < 1`` (``n == 1`` needs ``lo == hi``).
    """
    lo_, hi_ = real("lo", lo), real("hi", hi)
    if lo_ > hi_:
        raise ParameterError(f"interval [{lo}, {hi}] is empty", argument="lo")
    if not is_integer(n) or n < 1 or (n == 1 and lo_ != hi_):
        raise ParameterError(f"argument `n` = {n!r} must be an integer >= 2 "
                             "(1 for a point)", argument="n")
    limits.check_samples(n, f"interval: n = {n}", "use fewer samples", argument="n")
    samples = np.linspace(lo_, hi_, int(n))
    return samples if lo_ == hi_ else IntervalSamples(samples, lo_, hi_)


def percent(nominal: float, pct: float, n: int = 3) -> NDArray[np.float64]:
    """``n`` samples of ``nominal * (1 +- pct/100)`` (an interval, as `interval`).

    Raises
    ------
    ParameterError
        If ``pct`` is negative or not below 100.
    """
    if not 0.0 <= real("pct", pct) < 100.0:
        raise ParameterError(f"argument `pct` = {pct!r} must be in [0, 100)",
                             argument="pct")
    nominal = real("nominal", nominal)
    if pct == 0.0:
        return _finite_array([nominal], "nominal")
    lo, hi = sorted((nominal * (1 - pct / 100), nominal * (1 + pct / 100)))
    return interval(lo, hi, n)


def values(*vals: float) -> NDArray[np.float64]:
    """An explicit (discrete) set of parameter values (e.g. ``values(-z0, z0)``)."""
    return _finite_array(vals, "values")


@dataclass(frozen=True, eq=False)
class UncertainPlant:
    """An uncertain SISO plant ``P(s; theta)`` sampled on a parameter grid.

    Parameters
    ----------
    model : callable
        ``model(**theta) -> (num, den)``: polynomial coefficients of ``P(s)``, highest
        power first.
    parameters : mapping of str to array_like
        Values of each parameter; the plant set is their Cartesian product.
    nominal : mapping of str to float
        The nominal parameter values (the nominal plant ``P_0`` of the bounds).
    name, input_unit, output_unit : str
        Description of the plant's input and output.

    Raises
    ------
    ParameterError
        If ``nominal`` misses a parameter or the model fails at the nominal point.
    """

    model: PlantModel
    parameters: Mapping[str, ArrayLike]
    nominal: Mapping[str, float]
    name: str = "plant"
    input_unit: str = ""
    output_unit: str = ""
    _grid: tuple[dict[str, float], ...] = field(init=False, repr=False)
    _ranges: dict[str, tuple[float, float]] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        ranges = {k: (v.lo, v.hi) for k, v in self.parameters.items()
                  if isinstance(v, IntervalSamples)}
        object.__setattr__(self, "_ranges", ranges)
        params = {k: _finite_array(v, f"parameters[{k!r}]") for k, v in
                  self.parameters.items()}
        missing = set(params) - set(self.nominal)
        if missing:
            raise ParameterError(f"argument `nominal` misses {sorted(missing)}",
                                 argument="nominal")
        object.__setattr__(self, "parameters", params)
        names = list(params)
        grid = tuple(dict(zip(names, combo)) for combo in
                     itertools.product(*(params[k] for k in names)))
        object.__setattr__(self, "_grid", grid)
        self.tf(dict(self.nominal))

    @property
    def ranges(self) -> dict[str, tuple[float, float]]:
        """The parameters given as intervals (`interval`, `percent`): name -> (lo, hi).
        The others are discrete sets (`values`)."""
        return dict(self._ranges)

    @property
    def grid(self) -> tuple[dict[str, float], ...]:
        """Every parameter combination of the plant set."""
        return self._grid

    def __len__(self) -> int:
        return len(self._grid)

    def tf(self, theta: Mapping[str, float]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Numerator and denominator of ``P(s; theta)`` (validated, leading zeros trimmed)."""
        num, den = self.model(**theta)
        num = np.trim_zeros(np.atleast_1d(np.asarray(num, dtype=np.float64)), "f")
        den = np.trim_zeros(np.atleast_1d(np.asarray(den, dtype=np.float64)), "f")
        if den.size == 0 or not (np.all(np.isfinite(num)) and np.all(np.isfinite(den))):
            raise ParameterError(f"plant {self.name!r} at {dict(theta)} has a zero or "
                                 "non-finite denominator", argument="model")
        if num.size == 0:
            num = np.zeros(1)
        if num.size > den.size:
            raise ParameterError(f"plant {self.name!r} is not proper", argument="model")
        return num, den

    def tfs(self) -> list[tuple[NDArray[np.float64], NDArray[np.float64]]]:
        """``(num, den)`` of every plant of the set, in `grid` order."""
        return [self.tf(theta) for theta in self._grid]

    def freqresp(self, omega: ArrayLike) -> NDArray[np.complex128]:
        """``P(j omega)`` of every plant: shape ``(len(self), len(omega))``."""
        w = _finite_array(omega, "omega")
        s = 1j * w
        return np.array([np.polyval(n, s) / np.polyval(d, s) for n, d in self.tfs()])

    def nominal_freqresp(self, omega: ArrayLike) -> NDArray[np.complex128]:
        """``P_0(j omega)`` of the nominal plant."""
        w = _finite_array(omega, "omega")
        n, d = self.tf(dict(self.nominal))
        return np.polyval(n, 1j * w) / np.polyval(d, 1j * w)


def _signed(z0: float, signs: Sequence[int]) -> NDArray[np.float64]:
    s = sorted(set(signs)) if len(signs) else []
    if not s or any(x not in (-1, 1) for x in s):
        raise ParameterError(f"argument `z0_signs` = {signs!r} must hold -1 and/or 1",
                             argument="z0_signs")
    return values(*(x * z0 for x in s))


def _mid(a: NDArray[np.float64]) -> float:
    return float(0.5 * (a.min() + a.max()))


def three_story_clipped(pct: float = 5.0, n: int = 5) -> UncertainPlant:
    """Plant 6.26 of the 3-story building (clipped design of 6.29), SI.

    ``P_1(s) = 1 / (m_1 s^2 + c_11 s + k_11)`` from `mrctl.structures.presets.three_story`
    (m_1 = 20253 kg, c_11 = 7243.2 N s/m, k_11 = 9.932e6 N/m, docs/seed-readings.md #1), with
    ``c_11`` and ``k_11`` +-``pct`` % (seed: 5 %). Input: the force on floor 1, N
    (6.27); output: the first-floor displacement x_r1, m.
    """
    from ..structures.presets import three_story
    s = three_story()
    m1, c11, k11 = float(s.M[0, 0]), float(s.C[0, 0]), float(s.K[0, 0])

    def model(c11: float, k11: float) -> tuple[list[float], list[float]]:
        return [1.0], [m1, c11, k11]

    return UncertainPlant(model, {"c11": percent(c11, pct, n), "k11": percent(k11, pct, n)},
                          {"c11": c11, "k11": k11}, name="three-story P1 (6.26)",
                          input_unit="N", output_unit="m")


#: a_2's upper bound in 6.3.2: as printed, and k_mra + 5 k_mrb of the RD-1005 (1137.57 +
#: 5 x 1443.5; docs/seed-readings.md #20).
A2_UPPER_PRINTED = 6855.07
A2_UPPER_CORRECTED = 1137.57 + 5 * 1443.5


def three_story_model(n: int = 5, structure_pct: float = 0.0,
                      z0_signs: Sequence[int] = (-1, 1),
                      a2_upper: float = A2_UPPER_PRINTED) -> UncertainPlant:
    """Plant 6.35 of the 3-story building (model-based design of 6.37), SI.

    ``P_2(s) = S_F z_0 / (m_1 s^2 + (c_11 + a_1 S_F/S_L) s + k_11 + a_2 S_F/S_L)`` with
    the seed's a_1 = [754.41, 4318.06] N s/m, a_2 = [1137.57, ``a2_upper``] N/m (default
    6855.07 as printed, which the seed's design used; the RD-1005 gives k_mra + 5 k_mrb =
    1137.57 + 5 x 1443.5 = 8355.07 N/m, `A2_UPPER_CORRECTED`, docs/seed-readings.md #20),
    z_0 = {-1.11, 1.11} m,
    S_F = 60, S_L = 7.25 (4.3.4). ``structure_pct`` adds +-% on c_11 and k_11 (the seed
    states none for this design); ``z0_signs=(1,)`` keeps z_0 > 0 only. Input: u_d (N/m,
    the alpha-like gain of 6.31); output: x_r1, m. Nominal: interval midpoints and
    z_0 = +1.11 m.
    """
    from ..structures.presets import three_story
    s = three_story()
    m1, c11, k11 = float(s.M[0, 0]), float(s.C[0, 0]), float(s.K[0, 0])
    r = RTHT_S_F / RTHT_S_L

    def model(a1: float, a2: float, z0: float, c11: float,
              k11: float) -> tuple[list[float], list[float]]:
        return [RTHT_S_F * z0], [m1, c11 + a1 * r, k11 + a2 * r]

    params = {"a1": interval(754.41, 4318.06, n),  # N s/m (6.35 text)
              "a2": interval(1137.57, a2_upper, n),  # N/m (6.35 text; #20)
              "z0": _signed(1.11, z0_signs),  # +-1.11 m
              "c11": percent(c11, structure_pct, 3),
              "k11": percent(k11, structure_pct, 3)}
    nominal = {"a1": _mid(params["a1"]), "a2": _mid(params["a2"]), "z0": 1.11,
               "c11": c11, "k11": k11}
    return UncertainPlant(model, params, nominal, name="three-story P2 (6.35)",
                          input_unit="N/m (u_d)", output_unit="m")


def six_story(floor: int = 1, pct: float = 10.0, n: int = 5,
              z0_signs: Sequence[int] = (-1, 1)) -> UncertainPlant:
    """Plants 6.14 (floor 1) and 6.17 (floor 2) of the 6-story building, SI.

    ``P_i(s) = z_0 / (m_i s^2 + (c_ii + a_1) s + k_ii)`` with ``m_i``, ``c_ii`` (the
    diagonal of the modal-damping ``C``, the model's ``c_i + c_{i+1}``) and
    ``k_ii = k_i + k_{i+1}`` from `mrctl.structures.presets.six_story`; a_1 =
    [0.0064, 0.0324] N s/cm, z_0 = {-0.448, 0.448} cm, stiffness and damping
    +-``pct`` % (seed: 10 %). 6.17 is read with ``a_1`` in the denominator
    (docs/seed-readings.md #10, as 6.13); ``z0_signs=(1,)`` keeps z_0 > 0 only. Input: u_d in N/m
    (6.11: f_nonlin = z_0 u_d); output: x_ri in m. Nominal: a_1 midpoint, z_0 = +0.448 cm.

    Raises
    ------
    ParameterError
        If ``floor`` is not 1 or 2.
    """
    if floor not in (1, 2):
        raise ParameterError(f"argument `floor` = {floor!r} must be 1 or 2", argument="floor")
    from ..structures.presets import six_story as building
    s = building()
    i = floor - 1
    mi, cii, kii = float(s.M[i, i]), float(s.C[i, i]), float(s.K[i, i])

    def model(a1: float, z0: float, c: float, k: float) -> tuple[list[float], list[float]]:
        return [z0], [mi, c + a1, k]

    params = {"a1": interval(0.0064 / CM, 0.0324 / CM, n),  # 0.0064 ... 0.0324 N s/cm
              "z0": _signed(0.448 * CM, z0_signs),  # +-0.448 cm
              "c": percent(cii, pct, 3), "k": percent(kii, pct, 3)}
    nominal = {"a1": _mid(params["a1"]), "z0": 0.448 * CM, "c": cii, "k": kii}
    eq = "6.14" if floor == 1 else "6.17"
    return UncertainPlant(model, params, nominal, name=f"six-story P{floor} ({eq})",
                          input_unit="N/m (u_d)", output_unit="m")


def _check_omegas(omegas: Sequence[float] | ArrayLike,
                  argument: str = "omegas") -> NDArray[np.float64]:
    w = _finite_array(omegas, argument)
    if np.any(w <= 0):
        raise ParameterError(f"argument `{argument}` must hold positive frequencies (rad/s)",
                             argument=argument)
    return w
