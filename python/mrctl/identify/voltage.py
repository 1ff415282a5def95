"""Command dependence of the parameters (seed 3.2.2-3.2.3, 3.1, 3.2).

The seed fits each constant-voltage test separately, sees which parameters vary
linearly with the voltage (Bouc-Wen: ``alpha`` and ``c_0``, 3.1; hyperbolic tangent:
``k_0, k_1, c_1, f_0``, 3.2) and then uses the linear laws. `study` does the same for
any model: `fit_each`, `trends` (a line through each coordinate against the command),
then one fit of the command-dependent form over all tests at once, with slopes for
the coordinates that vary. `saturation` states where the force stops growing
linearly with the command (the seed: above 3 V; Figure 3.2).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..exceptions import ParameterError
from .data import DamperTest
from .fit import FitResult, fit
from .forms import get_form

__all__ = ["Trend", "VoltageStudy", "fit_each", "trends", "saturation", "study"]

#: A coordinate is "constant" when its spread over the levels is below this fraction
#: of its mean magnitude; "linear" when a line explains this share of its variance.
CONSTANT_SPREAD = 0.25
LINEAR_R2 = 0.9
#: The force is linear in the command while each increment per unit command stays
#: above this fraction of the first one.
SATURATION_RATIO = 0.6


@dataclass
class Trend:
    """A coordinate against the command: values, least-squares line and verdict."""

    name: str
    levels: np.ndarray
    values: np.ndarray
    intercept: float
    slope: float
    r2: float
    kind: str  # "constant", "linear" or "nonlinear"

    def as_dict(self) -> dict[str, Any]:
        return {"levels": self.levels.tolist(), "values": self.values.tolist(),
                "intercept": self.intercept, "slope": self.slope, "r2": self.r2,
                "kind": self.kind}


@dataclass
class VoltageStudy:
    """Per-test fits, trends, saturation and the joint command-dependent fit."""

    model_name: str
    per_test: list[FitResult]
    levels: np.ndarray
    trends: dict[str, Trend]
    varying: list[str]
    saturation: dict[str, Any]
    joint: FitResult


def _levels(tests: Sequence[DamperTest]) -> np.ndarray:
    out = []
    for d in tests:
        lvl = d.command_level
        if lvl is None:
            raise ParameterError(f"test {d.name!r} has a varying command; the per-level study "
                                 "needs constant-command tests", argument="tests")
        out.append(lvl)
    return np.array(out)


def fit_each(model: str, tests: Sequence[DamperTest], **kw: Any) -> list[FitResult]:
    """Fit ``model`` to each constant-command test alone (intercepts only)."""
    _levels(tests)
    return [fit(model, d, voltage_dependent=False, **kw) for d in tests]


def trends(per_test: Sequence[FitResult], levels: ArrayLike) -> dict[str, Trend]:
    """A least-squares line through each coordinate against the command level."""
    lv = np.asarray(levels, dtype=float)
    out = {}
    for name in per_test[0].coordinates:
        y = np.array([r.coordinates[name] for r in per_test])
        if np.ptp(lv) > 0:
            slope, icpt = np.polyfit(lv, y, 1)
            fitted = icpt + slope * lv
            ss = float(np.sum((y - y.mean()) ** 2))
            r2 = 1.0 - float(np.sum((y - fitted) ** 2)) / ss if ss > 0 else 1.0
        else:
            slope, icpt, r2 = 0.0, float(y.mean()), 1.0
        spread = np.ptp(y) / max(float(np.mean(np.abs(y))), 1e-300)
        kind = ("constant" if spread < CONSTANT_SPREAD else
                "linear" if r2 >= LINEAR_R2 else "nonlinear")
        out[name] = Trend(name, lv, y, float(icpt), float(slope), float(r2), kind)
    return out


def saturation(tests: Sequence[DamperTest], transient: float = 0.0) -> dict[str, Any]:
    """Where the force amplitude stops growing linearly with the command.

    For each level (tests of one amplitude/frequency case) the force amplitude is
    half the peak-to-peak force; the response is linear while the increment per unit
    command stays above `SATURATION_RATIO` times the first increment.
    """
    lv = _levels(tests)
    amp = np.array([0.5 * np.ptp(d.f[d.t >= d.t[0] + transient]) for d in tests])
    order = np.argsort(lv)
    lv, amp = lv[order], amp[order]
    uniq = np.unique(lv)
    a = np.array([amp[lv == u].mean() for u in uniq])
    unit = tests[0].command_unit
    if uniq.size < 3:
        return {"levels": uniq.tolist(), "force_amplitude": a.tolist(), "linear_up_to": None,
                "statement": "fewer than 3 command levels: saturation not assessed"}
    rates = np.diff(a) / np.diff(uniq)
    k = uniq.size - 1
    for j in range(1, rates.size):
        if rates[j] < SATURATION_RATIO * rates[0]:
            k = j
            break
    top = float(uniq[k])
    if k == uniq.size - 1:
        text = (f"force amplitude linear in the command over {uniq[0]:g}-{top:g} {unit} "
                f"(increments {', '.join(f'{r:.0f}' for r in rates)} N/{unit}); no "
                "saturation in the tested range")
    else:
        text = (f"force amplitude linear up to {top:g} {unit}, saturating beyond it "
                f"(increments {', '.join(f'{r:.0f}' for r in rates)} N/{unit}); the linear "
                f"laws 3.1/3.2 extrapolate wrongly above {top:g} {unit}")
    return {"levels": uniq.tolist(), "force_amplitude": a.tolist(), "linear_up_to": top,
            "statement": text}


def study(model: str, tests: Sequence[DamperTest], *, varying: Sequence[str] | None = None,
          starts_each: int = 4, starts_joint: int = 2, transient: float = 0.0,
          fixed: dict[str, Any] | None = None, **kw: Any) -> VoltageStudy:
    """Per-level fits, trends, saturation and the joint command-dependent fit.

    Parameters
    ----------
    model : str
        A form name (`forms.FORMS`).
    tests : sequence of DamperTest
        Constant-command tests at two or more levels.
    varying : sequence of str, optional
        Intercept coordinates given a slope in the joint fit (default: those whose
        trend is not "constant").
    starts_each, starts_joint : int
        Multi-starts of the per-level fits and of the joint fit.
    transient : float
        Seconds left out at the start of each test.
    fixed : dict, optional
        Coordinates held fixed in every fit.
    **kw
        Passed on to `fit`.

    Returns
    -------
    VoltageStudy
    """
    form = get_form(model)
    lv = _levels(tests)
    if np.unique(lv).size < 2:
        raise ParameterError("the study needs tests at two or more command levels",
                             argument="tests")
    fixed = dict(fixed or {})
    each = fit_each(form.name, tests, starts=starts_each, transient=transient, fixed=fixed, **kw)
    tr = trends(each, lv)
    bases = set(form.slopes.values())
    if varying is None:
        varying = [n for n, t in tr.items() if n in bases and t.kind != "constant"]
    for n in varying:
        if n not in bases:
            raise ParameterError(f"argument `varying`: {n!r} has no slope in {form.name}; "
                                 f"choose from {', '.join(sorted(bases))}", argument="varying")
    slope_of = {b: s for s, b in form.slopes.items()}
    joint_fixed = {**fixed, **{s: 0.0 for s, b in form.slopes.items() if b not in varying}}
    initial = {}
    for n, t in tr.items():
        if n in varying:
            initial[n] = max(t.intercept, 0.0) if n in bases else t.intercept
            initial[slope_of[n]] = max(t.slope, 0.0)
        else:
            initial[n] = float(np.median(t.values))
    joint = fit(form.name, tests, voltage_dependent=True, fixed=joint_fixed, initial=initial,
                starts=starts_joint, transient=transient, **kw)
    return VoltageStudy(form.name, each, lv, tr, list(varying), saturation(tests, transient),
                        joint)
