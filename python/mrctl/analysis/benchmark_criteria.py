"""The evaluation criteria of the structural-control benchmark problems (Ohtori et al.
2004), an alternative to the seed's indices.

The seed's J1-J6 (Table 5.1; `SimulationResult.indices`) are not the benchmark's: the
seed's J1 is a peak floor acceleration ratio, the benchmark's J1 a peak interstory
drift ratio, and so on. mrctl keeps the seed's names for the seed's indices; this
module computes the benchmark's set, named ``J1`` .. ``J17`` as in

    Y. Ohtori, R. E. Christenson, B. F. Spencer Jr., S. J. Dyke (2004), "Benchmark
    control problems for seismically excited nonlinear buildings", J. Eng. Mech.
    130(4), 366-385 (the evaluation criteria of its section "Control design problem").

For one earthquake, with the uncontrolled run of the same structure and record
(``max`` over time ``t`` and floor ``i`` or device ``l``; the normed value of a
history is ``||x|| = sqrt(1/t_f int_0^t_f x(t)^2 dt)``, by the trapezoidal rule over
the output times):

* J1 peak interstory drift ratio ``max |d_i|/h_i`` over its uncontrolled value;
* J2 peak floor (absolute) acceleration ``max |xdd_ai|`` over its uncontrolled value;
* J3 peak base shear ``max |sum_i m_i xdd_ai|`` (``L_s^T M xdd_a``) over its
  uncontrolled value;
* J4, J5, J6 the same three, normed: ``max_i ||d_i||/h_i``, ``max_i ||xdd_ai||``,
  ``||sum_i m_i xdd_ai||``, each over its uncontrolled value;
* J11 peak control force ``max |f_l|`` over the seismic weight ``W``;
* J12 peak device stroke ``max |y_l|`` over the peak uncontrolled floor displacement
  relative to the ground ``x^max``;
* J13 peak control power ``max_t sum_l P_l(t)`` over ``xd^max W`` (``xd^max`` the
  peak uncontrolled floor velocity relative to the ground);
* J14 total control power ``sum_l int P_l dt`` over ``x^max W``;
* J15, J16, J17 the numbers of devices, of sensors and of controller states, when given.

J7-J10 (ductility, dissipated energy of curvatures, plastic connections, normed
ductility) need the member curvatures of a nonlinear frame model; a shear building
has none, so they are not computed. The benchmark takes each criterion's maximum
over its set of earthquakes: `benchmark_criteria_over` does that.

Conventions here, stated because a result does not carry them: ``f_l`` is the force
applied to the structure (``result.force``, after S_F); the stroke is the elongation
in the structure ``y = D_s q``; ``P_l = |yd_l f_l|`` is the mechanical power, the
benchmark's definition for active devices (for semiactive devices it asks for the
power to operate the device, which a result does not hold: pass ``power``); the story
heights ``h_i`` default to 1 m (J1 and J4 are then drift ratios per metre, the same
ratios as with any uniform height); ``W = g L_s^T M L_s`` by default.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np

from .._typing import FloatArray
from ..closed_loop import SimulationResult
from ..exceptions import ParameterError, ShapeError
from ..structures import Structure

__all__ = ["benchmark_criteria", "benchmark_criteria_over", "CRITERIA"]

#: Criterion -> description (Ohtori et al. 2004).
CRITERIA = {
    "J1": "peak interstory drift ratio / uncontrolled",
    "J2": "peak floor acceleration / uncontrolled",
    "J3": "peak base shear / uncontrolled",
    "J4": "normed interstory drift ratio / uncontrolled",
    "J5": "normed floor acceleration / uncontrolled",
    "J6": "normed base shear / uncontrolled",
    "J11": "peak control force / seismic weight",
    "J12": "peak device stroke / peak uncontrolled displacement",
    "J13": "peak control power / (peak uncontrolled velocity x weight)",
    "J14": "total control energy / (peak uncontrolled displacement x weight)",
    "J15": "number of control devices",
    "J16": "number of sensors",
    "J17": "number of controller states",
}


def _integral(x: np.ndarray, t: np.ndarray) -> np.ndarray:
    """``int x dt`` along axis 0 by the trapezoidal rule."""
    dt = np.diff(t).reshape((-1,) + (1,) * (x.ndim - 1))
    return np.sum(0.5 * (x[1:] + x[:-1]) * dt, axis=0)


def _normed(t: np.ndarray, x: np.ndarray) -> np.ndarray:
    """``sqrt(1/t_f int x^2 dt)`` per column (trapezoidal rule)."""
    t_f = float(t[-1] - t[0])
    if t_f <= 0:
        raise ShapeError("a result needs at least two output times for the normed criteria",
                         argument="result")
    return np.sqrt(_integral(x * x, t) / t_f)


def _per_story(value: Any, n: int, name: str) -> np.ndarray:
    arr = np.broadcast_to(np.asarray(value, dtype=float), (n,)).copy() \
        if np.ndim(value) == 0 else np.asarray(value, dtype=float)
    if arr.shape != (n,):
        raise ShapeError(f"argument `{name}` has {arr.size} values for {n} stories",
                         argument=name)
    if not np.all(np.isfinite(arr)) or np.any(arr <= 0):
        raise ParameterError(f"argument `{name}` must be finite and > 0", argument=name)
    return arr


def benchmark_criteria(result: SimulationResult, uncontrolled: SimulationResult,
                       structure: Structure, *, heights: float | Any = 1.0,
                       weight: float | None = None, power: Any = None,
                       n_devices: int | None = None, n_sensors: int | None = None,
                       n_controller_states: int | None = None) -> dict[str, float]:
    """The benchmark criteria J1-J6, J11-J14 (and J15-J17 when given) of one run.

    Parameters
    ----------
    result : SimulationResult
        The controlled run (histories over the whole record: ``decimate=1`` keeps the
        peaks exact).
    uncontrolled : SimulationResult
        The same structure and record without devices (``controller="uncontrolled"``).
    structure : Structure
        The structure of both runs: its ``M``, ``L_s`` (base shear, weight) and
        ``D_s`` (device stroke ``y = D_s q``).
    heights : float or sequence
        Story heights ``h_i`` (m), one per story or one for all (default 1 m).
    weight : float, optional
        Seismic weight ``W`` (N); default ``g L_s^T M L_s``.
    power : array_like, optional
        Control power per device, shape ``(N, n_d)`` (W), on the result's times;
        default the mechanical ``|yd_l f_l|``.
    n_devices, n_sensors, n_controller_states : int, optional
        J15, J16, J17.

    Returns
    -------
    dict
        ``{"J1": ..., ...}`` (dimensionless; J15-J17 counts), keys as in `CRITERIA`.

    Examples
    --------
    >>> from mrctl import records, simulate, structures
    >>> from mrctl.dampers import presets
    >>> b = structures.presets.three_story()
    >>> rec = records.bundled("el-centro").scaled(0.4)
    >>> unc = simulate(b, [presets.rd1005()], "uncontrolled", rec, s_l=7.25, s_f=60.0)
    >>> on = simulate(b, [presets.rd1005()], "passive-on", rec, s_l=7.25, s_f=60.0)
    >>> j = benchmark_criteria(on, unc, b)
    >>> bool(j["J1"] < 1 and j["J4"] < 1), round(j["J11"] / on.indices["J5"], 6)
    (True, 1.0)
    """
    for name, r in (("result", result), ("uncontrolled", uncontrolled)):
        if not isinstance(r, SimulationResult):
            raise ParameterError(f"argument `{name}` must be a SimulationResult",
                                 argument=name)
    if not isinstance(structure, Structure):
        raise ParameterError("argument `structure` must be a mrctl.structures.Structure",
                             argument="structure")
    n = structure.n_dof
    for name, r in (("result", result), ("uncontrolled", uncontrolled)):
        if r.q.shape[1] != n:
            raise ShapeError(f"argument `{name}` has {r.q.shape[1]} floors, the structure "
                             f"{n}", argument=name)
    h = _per_story(heights, n, "heights")
    W = structure.weight if weight is None else float(weight)
    if not (np.isfinite(W) and W > 0):
        raise ParameterError(f"argument `weight` = {weight!r}: must be finite and > 0",
                             argument="weight")
    ML = np.asarray(structure.M, dtype=float).T @ np.asarray(structure.L_s, dtype=float)

    def responses(r: SimulationResult) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        t = np.asarray(r.t, dtype=float)
        ratio = np.asarray(r.drift, dtype=float) / h
        acc = np.asarray(r.acc, dtype=float)
        shear = acc @ ML
        return t, ratio, acc, shear

    t, d, a, v = responses(result)
    tu, du, au, vu = responses(uncontrolled)
    out = {
        "J1": np.abs(d).max() / np.abs(du).max(),
        "J2": np.abs(a).max() / np.abs(au).max(),
        "J3": np.abs(v).max() / np.abs(vu).max(),
        "J4": _normed(t, d).max() / _normed(tu, du).max(),
        "J5": _normed(t, a).max() / _normed(tu, au).max(),
        "J6": float(_normed(t, v[:, None])[0] / _normed(tu, vu[:, None])[0]),
    }
    d_s = np.asarray(structure.D_s, dtype=float)
    f = np.asarray(result.force, dtype=float)
    if f.shape[1] != d_s.shape[0]:
        raise ShapeError(f"argument `result` has {f.shape[1]} devices, the structure "
                         f"{d_s.shape[0]}", argument="result")
    y = np.asarray(result.q, dtype=float) @ d_s.T
    yd = np.asarray(result.qd, dtype=float) @ d_s.T
    x_max = np.abs(np.asarray(uncontrolled.q, dtype=float)).max()
    xd_max = np.abs(np.asarray(uncontrolled.qd, dtype=float)).max()
    if power is None:
        p = np.abs(yd * f)
    else:
        p = np.asarray(power, dtype=float)
        if p.shape != f.shape:
            raise ShapeError(f"argument `power` has shape {p.shape}, expected {f.shape}",
                             argument="power")
    if f.shape[1]:
        total = p.sum(axis=1)
        out.update({"J11": np.abs(f).max() / W, "J12": np.abs(y).max() / x_max,
                    "J13": total.max() / (xd_max * W),
                    "J14": float(_integral(total, t)) / (x_max * W)})
    for key, value in (("J15", n_devices), ("J16", n_sensors),
                       ("J17", n_controller_states)):
        if value is not None:
            if isinstance(value, bool) or int(value) != value or value < 0:
                raise ParameterError(f"{key}: the count {value!r} must be an integer >= 0",
                                     argument=key)
            out[key] = int(value)
    return {k: (float(v) if k not in ("J15", "J16", "J17") else v) for k, v in out.items()}


def benchmark_criteria_over(pairs: Iterable[tuple[SimulationResult, SimulationResult]]
                            | Mapping[str, tuple[SimulationResult, SimulationResult]],
                            structure: Structure, **kw: Any) -> dict[str, float]:
    """Each criterion's maximum over a set of earthquakes, as the benchmark reports it.

    ``pairs``: ``(controlled, uncontrolled)`` per earthquake (or a mapping of record
    name to such a pair); ``kw`` as in `benchmark_criteria`.
    """
    items = list(pairs.values() if isinstance(pairs, Mapping) else pairs)
    if not items:
        raise ParameterError("argument `pairs` is empty", argument="pairs")
    each = [benchmark_criteria(r, u, structure, **kw) for r, u in items]
    return {k: max(e[k] for e in each) for k in each[0]}
