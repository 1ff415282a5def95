r"""The hunt-and-fill tracing of an IDA curve (Vamvatsikos & Cornell 2002, "Incremental
dynamic analysis", Earthq. Eng. Struct. Dyn. 31(3), 491-514, sec. 5; the steps as in
Vamvatsikos & Cornell 2004, "Applied incremental dynamic analysis", Earthq. Spectra
20(2), 523-553).

Per record and controller, with a budget of ``runs``:

1. **hunt**: levels ``first``, then steps growing by ``increment``
   (:math:`x_{i+1} = x_i + s + i\,\delta`) until the first collapse (or ``max_level``);
2. **bracket**: bisect between the highest level without collapse and the lowest with
   one, until their gap is below ``resolution`` (relative to the lower);
3. **fill**: the remaining runs halve the largest gaps between the levels without
   collapse (from 0), largest first.

`HuntFill.trace` is a generator: it yields a level, receives whether that run collapsed,
and yields the next, so many traces advance together, each round a batch of runs.
"""

from __future__ import annotations

import math
from collections.abc import Generator
from dataclasses import dataclass

from ..exceptions import ParameterError

__all__ = ["HuntFill"]


def _pos(name: str, v: float, zero: bool = False) -> float:
    ok = isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) \
        and (v >= 0 if zero else v > 0)
    if not ok:
        raise ParameterError(f"argument `{name}` = {v!r}: must be a finite number "
                             f"{'>= 0' if zero else '> 0'}", argument=name, value=v)
    return float(v)


@dataclass(frozen=True)
class HuntFill:
    """Settings of hunt-and-fill (levels in SI units of the IM).

    Parameters
    ----------
    first : float
        First level.
    step : float
        First step of the hunt.
    increment : float
        Growth of the step at each hunt run (``0`` for a fixed step).
    runs : int
        Runs per record and controller (hunt + bracket + fill), >= 2.
    resolution : float
        Stop bracketing when (collapse - no collapse) / no collapse < resolution.
    max_level : float
        The hunt stops here even without a collapse.

    Examples
    --------
    >>> hf = HuntFill(first=1.0, step=1.0, increment=0.5, runs=8, resolution=0.05,
    ...               max_level=100.0)
    >>> gen = hf.trace(); x = next(gen); levels = [x]
    >>> while True:                       # collapse above 6.3
    ...     try:
    ...         x = gen.send(x > 6.3); levels.append(x)
    ...     except StopIteration:
    ...         break
    >>> [round(v, 3) for v in levels]
    [1.0, 2.0, 3.5, 5.5, 8.0, 6.75, 6.125, 6.438]
    """

    first: float
    step: float
    increment: float = 0.0
    runs: int = 12
    resolution: float = 0.05
    max_level: float = math.inf

    def __post_init__(self) -> None:
        _pos("first", self.first)
        _pos("step", self.step)
        _pos("increment", self.increment, zero=True)
        _pos("resolution", self.resolution)
        if not (isinstance(self.max_level, (int, float)) and self.max_level > self.first):
            raise ParameterError(f"argument `max_level` = {self.max_level!r}: must be > "
                                 f"first = {self.first}", argument="max_level")
        if isinstance(self.runs, bool) or not isinstance(self.runs, int) or self.runs < 2:
            raise ParameterError(f"argument `runs` = {self.runs!r}: must be an integer >= 2",
                                 argument="runs")

    def trace(self) -> Generator[float, bool, None]:
        """Yield levels; send back True when the run at the last level collapsed."""
        ok: list[float] = []           # levels without collapse
        used = 0
        x, s = self.first, self.step
        collapse = math.inf
        while used < self.runs:                                   # hunt
            used += 1
            if (yield x):
                collapse = x
                break
            ok.append(x)
            if x >= self.max_level:
                break
            x = min(x + s, self.max_level)
            s += self.increment
        while used < self.runs and math.isfinite(collapse):       # bracket
            lo = max(ok) if ok else 0.0
            if lo > 0 and (collapse - lo) / lo < self.resolution:
                break
            if lo == 0 and collapse < self.resolution * self.first:
                break
            x = 0.5 * (lo + collapse)
            used += 1
            if (yield x):
                collapse = x
            else:
                ok.append(x)
        while used < self.runs and ok:                            # fill
            pts = sorted([0.0, *ok])
            gaps = [(pts[i + 1] - pts[i], i) for i in range(len(pts) - 1)]
            width, i = max(gaps)
            x = pts[i] + 0.5 * width
            used += 1
            if (yield x):
                collapse = min(collapse, x)   # a collapse below: a "resurrection" curve
            else:
                ok.append(x)
