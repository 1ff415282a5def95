"""Intensity measures of an IDA: ``sa-t1`` (5 %-damped pseudo-acceleration at the
structure's first period), ``sa:<T>`` (at a given period, s), ``pga``, ``pgv``.

Levels are in SI: m/s^2 for the accelerations, m/s for PGV. A record is brought to a level
``x`` by the factor ``x / IM(record)`` (the IM of every measure here is linear in the
amplitude).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from ..exceptions import ParameterError
from ..records import Record, pga, pgv, response_spectrum
from ..records.units import G0

__all__ = ["IntensityMeasure", "intensity_measure", "IM_NAMES"]

#: The intensity measures by name (``sa:<T>`` takes a period in s, e.g. ``sa:1.0``).
IM_NAMES = ("sa-t1", "sa:<T>", "pga", "pgv")


@dataclass(frozen=True)
class IntensityMeasure:
    """An intensity measure.

    Attributes
    ----------
    name : str
        ``"sa-t1"``, ``"sa:<T>"``, ``"pga"`` or ``"pgv"``.
    period : float or None
        Period of a spectral measure (s).
    damping : float
        Damping ratio of a spectral measure.
    dimension : str
        ``"acceleration"`` (m/s^2) or ``"velocity"`` (m/s).
    """

    name: str
    period: float | None = None
    damping: float = 0.05
    dimension: str = "acceleration"

    @property
    def unit(self) -> str:
        """Display unit: g for accelerations, m/s for PGV."""
        return "g" if self.dimension == "acceleration" else "m/s"

    @property
    def scale(self) -> float:
        """SI value of one display unit (``G0`` for g)."""
        return G0 if self.dimension == "acceleration" else 1.0

    @property
    def label(self) -> str:
        """Axis label, e.g. ``Sa(T1 = 0.752 s) (g)``."""
        if self.name == "sa-t1":
            return f"Sa(T1 = {self.period:.3g} s, {100 * self.damping:g} %) ({self.unit})"
        if self.name.startswith("sa:"):
            return f"Sa({self.period:.3g} s, {100 * self.damping:g} %) ({self.unit})"
        return f"{self.name.upper()} ({self.unit})"

    def of(self, record: Record) -> float:
        """The measure of ``record`` (SI).

        Examples
        --------
        >>> from mrctl import records
        >>> im = intensity_measure("pga")
        >>> round(im.of(records.bundled("el-centro")) / im.scale, 3)
        0.281
        """
        if self.period is not None:
            return float(response_spectrum(record, self.period, self.damping).psa[0])
        return pga(record) if self.name == "pga" else pgv(record)


def intensity_measure(spec: str | IntensityMeasure, structure: Any = None,
                      damping: float = 0.05) -> IntensityMeasure:
    """The intensity measure named ``spec``.

    Parameters
    ----------
    spec : str or IntensityMeasure
        ``"sa-t1"`` (needs ``structure``), ``"sa:<T>"`` (``"sa:1.0"``: T in s), ``"pga"``,
        ``"pgv"``.
    structure : mrctl.structures.Structure, optional
        For ``sa-t1``: T1 is its first modal period.
    damping : float
        Damping ratio of the spectral measures.

    Raises
    ------
    ParameterError
        Unknown name, bad period, ``sa-t1`` without a structure.

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> im = intensity_measure("sa-t1", presets.six_story())
    >>> round(im.period, 4), im.unit
    (0.7516, 'g')
    """
    if isinstance(spec, IntensityMeasure):
        return spec
    if not isinstance(spec, str):
        raise ParameterError(f"argument `im` = {spec!r}: expected one of "
                             f"{', '.join(IM_NAMES)}", argument="im")
    name = spec.strip().lower()
    if name in ("pga", "pgv"):
        return IntensityMeasure(name, None, damping,
                                "acceleration" if name == "pga" else "velocity")
    if name == "sa-t1":
        if structure is None or not hasattr(structure, "modes"):
            raise ParameterError("argument `im` = 'sa-t1' needs the structure (its first "
                                 "period)", argument="im")
        f1 = float(structure.modes().frequencies[0])
        return IntensityMeasure("sa-t1", 1.0 / f1, damping)
    if name.startswith("sa:"):
        try:
            period = float(name[3:].removesuffix("s").strip())
        except ValueError:
            period = float("nan")
        if not (math.isfinite(period) and period > 0):
            raise ParameterError(f"argument `im` = {spec!r}: the period of sa:<T> must be a "
                                 "number > 0 (s)", argument="im")
        return IntensityMeasure(f"sa:{period:g}", period, damping)
    raise ParameterError(f"argument `im` = {spec!r}: unknown intensity measure; expected one "
                         f"of {', '.join(IM_NAMES)}", argument="im", value=spec)
