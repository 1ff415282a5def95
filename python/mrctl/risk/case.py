"""An IDA from a case file: the ``[ida]`` table (`mrctl.cases.ida_schema`) checked and
converted to the arguments of `mrctl.risk.ida` / `risk_report`."""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from .. import limits
from ..cases import Case, build
from ..cases.schema import UNITS, parse_unit, split_quantity
from ..exceptions import CaseFileError, MrctlError, ParameterError, UnitsError
from .hunt_fill import HuntFill
from .ida import COLLAPSE_DRIFT, check_levels
from .measures import IntensityMeasure, intensity_measure

__all__ = ["IdaSpec", "ida_spec", "im_quantity", "im_levels"]


def im_quantity(text: str, im: IntensityMeasure, what: str) -> float:
    """``"0.4 g"`` -> 3.92266 (SI) for an acceleration IM; units required.

    Raises
    ------
    UnitsError
        No unit, or a unit not of the IM's dimension (``argument`` is ``what``).
    ParameterError
        Not a number, or not finite.

    Examples
    --------
    >>> from mrctl.risk import intensity_measure
    >>> round(im_quantity("0.4 g", intensity_measure("pga"), "level"), 5)
    3.92266
    """
    parts = split_quantity(text) if isinstance(text, str) else None
    units = UNITS[im.dimension]
    if parts is None or parts[1] is None:
        raise UnitsError(f"{what} {text!r}: write a number with its unit "
                         f"({', '.join(units)})", argument=what)
    factor = units.get(parse_unit(parts[1]))
    if factor is None:
        raise UnitsError(f"{what} {text!r}: {parts[1]!r} is not a unit of {im.dimension} "
                         f"({', '.join(units)}), the dimension of {im.name}", argument=what)
    value = parts[0] * factor
    if not math.isfinite(value):
        raise ParameterError(f"{what} {text!r}: not a finite number", argument=what)
    return value


def _range_count(a: float, b: float, step: float, text: str, what: str) -> int:
    """Levels of ``a:b:step`` (``b`` included), checked against `mrctl.limits`
    before anything is built."""
    if not (math.isfinite(a) and math.isfinite(b) and math.isfinite(step) and step > 0):
        raise ParameterError(f"{what} {text!r}: start, stop and step must be finite and "
                             "step > 0", argument=what)
    x = (b - a) / step + 1e-9
    n: float = math.floor(x) + 1 if math.isfinite(x) else math.inf  # inf: overflowed
    n = max(n, 0)
    return limits.check_samples(n, f"{what} {text!r}", "use a larger step or a narrower "
                                "range", argument=what, noun="levels")


def im_levels(text: str, im: IntensityMeasure, what: str = "levels") -> np.ndarray:
    """Levels from ``"0.1, 0.2, 0.4 g"`` or ``"0.1:1.0:0.1 g"`` (start:stop:step, stop
    included), SI.

    Raises
    ------
    UnitsError
        No unit, or a unit not of the IM's dimension.
    ParameterError
        Not numbers, a step <= 0, non-finite values.
    SizeLimitError
        A range of more levels than `mrctl.limits.max_samples` (checked before the array
        is built).

    Examples
    --------
    >>> from mrctl.risk import intensity_measure
    >>> (im_levels("0.1:0.3:0.1 g", intensity_measure("pga")) / 9.80665).round(12)
    array([0.1, 0.2, 0.3])
    """
    if not isinstance(text, str):
        raise ParameterError(f"{what} {text!r}: expected a string such as '0.1,0.2,0.4 g'",
                             argument=what)
    body, _, unit = text.strip().rpartition(" ")
    if not body:
        raise UnitsError(f"{what} {text!r}: give the unit after the numbers, e.g. "
                         "'0.1,0.2,0.4 g' or '0.05:1.0:0.05 g'", argument=what)
    units = UNITS[im.dimension]
    one = units.get(parse_unit(unit))
    if one is None:
        raise UnitsError(f"{what} {text!r}: {unit!r} is not a unit of {im.dimension} "
                         f"({', '.join(units)}), the dimension of {im.name}", argument=what)
    try:
        if ":" in body:
            a, b, s = (float(v) for v in body.split(":"))
        else:
            values = np.array([float(v) for v in body.replace(" ", "").split(",") if v])
    except ValueError:
        raise ParameterError(f"{what} {text!r}: expected numbers separated by commas, or "
                             "start:stop:step (step > 0), then the unit",
                             argument=what) from None
    if ":" in body:
        values = a + s * np.arange(_range_count(a, b, s, text, what))
    return values * one


@dataclass
class IdaSpec:
    """The IDA of a case: ``ida`` keywords and the report's settings (SI)."""

    records: str = "far-field"
    n_records: int | None = None
    im: str = "sa-t1"
    levels: np.ndarray | None = None
    controllers: list[str] = field(default_factory=list)
    hunt_fill: HuntFill | None = None
    story_heights: Any = None
    collapse_drift: float = COLLAPSE_DRIFT
    limit_states: tuple[float, ...] = (0.005, 0.015, 0.025, 0.05)
    design_level: float | None = None
    bootstrap: int = 200
    store: str | None = None


def _err(case: Case, key: str, msg: str) -> CaseFileError:
    return CaseFileError(f"case file {case.path}: key `ida.{key}`: {msg}",
                         argument=f"ida.{key}", key=f"ida.{key}", path=case.path)


def ida_spec(case: Case, structure: Any = None) -> IdaSpec:
    """The checked ``[ida]`` table of ``case`` (defaults when it has none).

    Raises
    ------
    CaseFileError
        Naming the key: unknown IM, levels not increasing or without units, limit states
        out of order, hunt-fill keys missing.
    """
    t = dict(case.data.get("ida", {}))
    spec = IdaSpec(controllers=[case.data["controller"]["name"]])
    if "records" in t:
        rec = t["records"]
        p = Path(rec)
        if not p.is_absolute() and case.path not in ("<string>",) and \
                (Path(case.path).parent / rec).is_dir():
            rec = str(Path(case.path).parent / rec)
        spec.records = rec
    try:
        im = intensity_measure(t.get("im", "sa-t1"), structure)
    except MrctlError as e:
        raise _err(case, "im", str(e)) from None
    spec.im = t.get("im", "sa-t1")
    for k in ("n_records", "bootstrap"):
        if k in t:
            setattr(spec, k, t[k])
    if "controllers" in t:
        spec.controllers = list(t["controllers"])
    if "levels" in t:
        lv = t["levels"]
        if set(lv) != {"value", "unit"} or not isinstance(lv["unit"], str):
            raise _err(case, "levels", "write {value = [...], unit = \"g\"}")
        try:
            if isinstance(lv["value"], str):  # "start:stop:step" or "a, b, c"
                spec.levels = check_levels(im_levels(f"{lv['value']} {lv['unit']}", im))
            else:
                one = im_quantity(f"1 {lv['unit']}", im, "levels")
                spec.levels = check_levels(np.asarray(lv["value"], float) * one)
        except (ValueError, TypeError, MrctlError) as e:
            raise _err(case, "levels", str(e)) from None
    if t.get("method", "grid") == "hunt-fill":
        try:
            first = im_quantity(t["hunt_first"], im, "hunt_first")
            step = im_quantity(t.get("hunt_step", t["hunt_first"]), im, "hunt_step")
            inc = im_quantity(t["hunt_increment"], im, "hunt_increment") \
                if "hunt_increment" in t else 0.0
            spec.hunt_fill = HuntFill(first, step, inc, runs=t.get("hunt_runs", 12))
        except KeyError as e:
            raise _err(case, e.args[0], "required with method = \"hunt-fill\"") from None
        except (ValueError, MrctlError) as e:
            raise _err(case, "method", str(e)) from None
    if "story_height" in t and "story_heights" in t:
        raise _err(case, "story_heights", "give story_height or story_heights, not both")
    spec.story_heights = t.get("story_height", t.get("story_heights"))
    if "collapse_drift" in t:
        spec.collapse_drift = t["collapse_drift"]
    if "limit_states" in t:
        from .fragility import check_limit_states

        try:
            spec.limit_states = tuple(check_limit_states(t["limit_states"]))
        except MrctlError as e:
            raise _err(case, "limit_states", str(e)) from None
    if "design_level" in t:
        try:
            spec.design_level = im_quantity(t["design_level"], im, "design_level")
        except ValueError as e:
            raise _err(case, "design_level", str(e)) from None
    if "store" in t:
        st = Path(t["store"])
        spec.store = str(st if st.is_absolute() or case.path == "<string>"
                         else Path(case.path).parent / st)
    return spec


def case_model(case: Case) -> tuple[Any, list[Any], dict[str, Any]]:
    """``(structure, dampers, settings)`` of ``case`` for `mrctl.risk.ida`."""
    args = build(case)
    settings = {k: v for k, v in args.kwargs.items() if k != "with_uncontrolled"}
    return args.structure, args.dampers, settings


def with_overrides(spec: IdaSpec, **values: Any) -> IdaSpec:
    """``spec`` with the given (non-None) fields replaced."""
    return replace(spec, **{k: v for k, v in values.items() if v is not None})
