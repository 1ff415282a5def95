"""The ``[ida]`` table of a case file (incremental dynamic analysis, `mrctl.risk`).

``[ida]``
    ``records`` (str: a record set, ``far-field``, ``near-field``, ... or a folder of
    AT2 files relative to the case file), ``n_records`` (int: the first n of the set),
    ``im`` (``sa-t1``, ``sa:<T>``, ``pga``, ``pgv``), ``levels`` (``{value = [...],
    unit = "g"}`` or ``{value = "0.05:1.0:0.05", unit = "g"}``, start:stop:step with
    the stop included: IM levels, increasing, in g or m/s2 for accelerations, m/s for PGV),
    ``controllers`` (list of controller names; default the case's controller),
    ``method`` (``grid``, default, or ``hunt-fill``), ``hunt_first``, ``hunt_step``,
    ``hunt_increment`` (IM quantities, e.g. ``"0.1 g"``), ``hunt_runs`` (int),
    ``story_height`` (length, every story) or ``story_heights`` (``{value = [...], unit =
    "m"}``), ``collapse_drift`` (percent, default ``"10 %"``), ``limit_states``
    (``{value = [0.5, 1.5, 2.5, 5], unit = "%"}``), ``design_level`` (IM quantity),
    ``bootstrap`` (int), ``store`` (str: folder of the finished runs, relative to the
    case file).
"""

from __future__ import annotations

from .schema import Field

__all__ = ["IDA_FIELDS"]

F = Field

#: Keys of ``[ida]``; the IM quantities (levels, hunt_*, design_level) are checked
#: against the IM's dimension by `mrctl.risk.case`.
IDA_FIELDS: dict[str, Field] = {
    "records": F("str", "record set name or folder of AT2 files"),
    "n_records": F("int", "use the first n records of the set"),
    "im": F("str", "intensity measure (sa-t1, sa:<T>, pga, pgv)"),
    "levels": F("table", "IM levels {value = [...] or \"start:stop:step\", unit = ...}, "
                "increasing"),
    "controllers": F("str-list", "controller names"),
    "method": F("str", "levels: fixed grid or hunt-and-fill", choices=("grid", "hunt-fill")),
    "hunt_first": F("str", "first level of hunt-and-fill (IM quantity)"),
    "hunt_step": F("str", "first step of hunt-and-fill (IM quantity)"),
    "hunt_increment": F("str", "step growth of hunt-and-fill (IM quantity)"),
    "hunt_runs": F("int", "runs per record and controller (hunt-and-fill)"),
    "story_height": F("quantity", "story height, every story", "length"),
    "story_heights": F("array", "story heights, one per story", "length"),
    "collapse_drift": F("quantity", "drift ratio of collapse", "percent"),
    "limit_states": F("array", "drift limit states, increasing", "percent"),
    "design_level": F("str", "design (MCE) level (IM quantity)"),
    "bootstrap": F("int", "bootstrap resamples of the fragility bands"),
    "store": F("str", "folder of finished runs (resumable)"),
}
