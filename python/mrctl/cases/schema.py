"""The keys of a case file, their types and units.

A case file is TOML with the tables below; every key is optional unless marked
required. **Units rule:** a value that has units is written with them, as a string
``"<number> <unit>"`` for a scalar (``dt = "5e-4 s"``, ``v_max = "5 V"``) and as an
inline table ``{value = [...], unit = "<unit>"}`` for an array (``K = {value =
[[...]], unit = "kN/m"}``); a bare number where units are required is an error.
Dimensionless values (scales, factors, counts) are bare numbers. Everything is
converted to SI on loading.

``[case]``
    ``name`` (str), ``description`` (str), ``seed_ref`` (str: the seed's table or
    figure this case reproduces).
``[structure]``
    ``preset`` (str: ``three-story`` 4.15-4.19, ``six-story`` 4.12-4.14 or
    ``base-isolated`` 4.1-4.8, the last in the engine's relative coordinates) with,
    for a preset that takes them (``six-story``, ``base-isolated``), ``dampers`` (its
    device locations: ``[[0, 1], [0, 1]]`` puts two devices at the base, the friction
    isolator and the MR damper of the hybrid building); or the matrices ``M`` (mass),
    ``C`` (damping), ``K`` (stiffness) with ``dampers`` (list of ``[a, b]`` floor
    pairs, 0 the ground), ``floor_names`` (list of str), ``name``.
``[dampers]``
    ``preset`` (str, one for every damper location, or a list of str, one per
    location: a damper preset of `mrctl.dampers.presets` or a device of
    `mrctl.cases.DEVICE_PRESETS` (``base-isolator``: the friction isolator 4.3 with
    its regularization; ``ideal-actuator``: a force actuator without limit or lag);
    default: the structure's own, ``rd1005`` / ``six-story`` / ``base-isolated``), or
    ``model`` (str: a damper class of `mrctl.dampers` by name, e.g. ``"BoucWen"``,
    one for every location) with ``parameters`` (table of the class's keyword
    arguments: a value with units as a quantity string in any unit below, e.g.
    ``c_a = "7.5441 N s/cm"``, ``phi = "0.42098 1/cm2"``, converted to SI; a bare
    number is the SI value in the units the class documents, which covers the
    dimensionless ones and the per-volt slopes such as ``alpha_b`` in N/(m V)), ``s_l``,
    ``s_f`` (RTHT length and force scales of 4.3.4, dimensionless; default 7.25 and
    60 for ``three-story``, 1 otherwise), ``v_max`` (command: V, or A for
    current-driven dampers; default ``"5 V"``).
``[controller]``
    ``name`` (str, required: one of `mrctl.controllers.names`), ``period`` (time),
    ``options`` (table of the controller factory's keywords, in its documented SI
    units).
``[excitation]``
    ``record`` (str: a bundled record, see ``mrctl records list``) or ``file`` (str:
    a record file, relative to the case file) with ``units`` (``g``, ``m/s2``,
    ``cm/s2``, when the file does not state them) and ``dt`` (time, the file's
    step, when it has no time column); ``scale`` (amplitude factor, the seed's
    0.4), ``duration`` (time: keep only the first part of the record),
    ``ground_motion`` (``exact``, the default, or ``baseline``: the run is driven by the
    record's baseline-corrected acceleration and the controller measures its
    baseline-corrected ground velocity and displacement, `mrctl.records.Record.
    ground_motion`, as the base-isolated building's adaptive backstepping needs).
``[integration]``
    ``dt`` (time, the loop's step: controller and history sampling, and the RK4
    step, default ``"5e-4 s"``), ``method`` (``rk4``, ``dopri5``, ``rosenbrock``,
    ``rosenbrock-fixed``: the integrator over each step, `mrctl.simulate`),
    ``substeps`` (int >= 1, for ``rk4`` and ``rosenbrock-fixed``), ``rtol``,
    ``atol`` (numbers > 0) and ``h_max`` (time), for ``dopri5`` and ``rosenbrock``;
    ``decimate`` (int), ``actuator`` (``ideal`` or ``rtht``), ``compensator``
    (bool), ``with_uncontrolled`` (bool).
``[sensors]``
    ``noise`` and ``quantization`` (tables: channel group -> standard deviation or
    step, in the channel's units: ``q``, ``xg`` length; ``qd``, ``vg`` velocity;
    ``acc``, ``ag`` acceleration; ``force``, ``force_physical`` force),
    ``delay_samples`` or ``delay_steps`` (int), ``seed`` (int, of the noise).
``[[failures]]``
    One table per failing damper: ``damper`` (int, 0-based), ``mode`` (``stuck`` or
    ``lost``), ``t_f`` (time), ``v`` (command, for ``stuck``).
``[sweep]`` (batch studies, `mrctl.batch`)
    ``samples`` (int, Monte Carlo draws), ``seed`` (int), ``stiffness`` and
    ``damping`` (percent, e.g. ``"10 %"``: each draw scales K and C by a factor
    uniform in ``[1 - p, 1 + p]``), ``records`` (list of bundled record names),
    ``controllers`` (list of controller names). Every draw runs under every record
    and every controller.
``[ida]`` (incremental dynamic analysis, `mrctl.risk`)
    See `mrctl.cases.ida_schema`.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from ..closed_loop import settings as _settings

__all__ = ["Field", "SCHEMA", "UNITS", "DIMENSIONS", "CHANNEL_DIMENSIONS", "METHODS",
           "parse_unit", "unit_factor", "any_unit_factor"]

G0 = 9.80665  # m/s^2

#: Unit spellings (normalized: no spaces around '/', '^' dropped) -> SI factor, per dimension.
UNITS: dict[str, dict[str, float]] = {
    "time": {"s": 1.0, "ms": 1e-3},
    "length": {"m": 1.0, "cm": 1e-2, "mm": 1e-3, "in": 0.0254},
    "velocity": {"m/s": 1.0, "cm/s": 1e-2, "mm/s": 1e-3, "in/s": 0.0254},
    "acceleration": {"m/s2": 1.0, "cm/s2": 1e-2, "gal": 1e-2, "g": G0},
    "force": {"N": 1.0, "kN": 1e3},
    "mass": {"kg": 1.0, "t": 1e3, "N s2/m": 1.0, "N s2/cm": 1e2, "kN s2/m": 1e3},
    "stiffness": {"N/m": 1.0, "kN/m": 1e3, "N/cm": 1e2, "kN/cm": 1e5},
    "damping": {"N s/m": 1.0, "kN s/m": 1e3, "N s/cm": 1e2},
    "command": {"V": 1.0, "A": 1.0},
    "percent": {"%": 1e-2},
    "inverse length": {"1/m": 1.0, "1/cm": 1e2, "1/mm": 1e3},
    "inverse area": {"1/m2": 1.0, "1/cm2": 1e4, "1/mm2": 1e6},
}

#: Integrators of `mrctl.simulate` (``method``).
METHODS = _settings.METHODS

#: Dimension names as written in error messages.
DIMENSIONS = {d: ", ".join(u) for d, u in UNITS.items()}

#: Units of each measured channel group of `mrctl.simulate`'s sensor models.
CHANNEL_DIMENSIONS = {"q": "length", "qd": "velocity", "acc": "acceleration",
                      "ag": "acceleration", "vg": "velocity", "xg": "length",
                      "force": "force", "force_physical": "force"}


def parse_unit(unit: str) -> str:
    """A unit string in the normalized spelling of `UNITS` (``m/s^2`` -> ``m/s2``)."""
    u = " ".join(unit.replace("^", "").replace("*", " ").replace("\u00b7", " ").split())
    return u.replace(" /", "/").replace("/ ", "/")


def unit_factor(unit: str, dimension: str) -> float | None:
    """SI factor of ``unit`` for ``dimension``; None when it is not a unit of it."""
    return UNITS[dimension].get(parse_unit(unit))


def any_unit_factor(unit: str) -> float | None:
    """SI factor of ``unit`` in whichever dimension of `UNITS` has it; None if none."""
    u = parse_unit(unit)
    return next((units[u] for units in UNITS.values() if u in units), None)


_NUMBER = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(\S.*?)?\s*$")


def split_quantity(text: str) -> tuple[float, str | None] | None:
    """``"5e-4 s"`` -> ``(5e-4, "s")``; ``"5"`` -> ``(5.0, None)``; None if no number."""
    m = _NUMBER.match(text)
    if not m:
        return None
    return float(m.group(1)), m.group(2)


@dataclass(frozen=True)
class Field:
    """One key: ``kind`` (``str``, ``int``, ``float``, ``bool``, ``quantity``,
    ``array``, ``str-list``, ``str-or-list``, ``pairs``, ``table``, ``channels``),
    its ``dimension`` for quantities, allowed ``choices``, and a short ``doc``.
    ``parameters`` is a table of numbers (SI) or quantity strings of any unit."""

    kind: str
    doc: str
    dimension: str | None = None
    choices: tuple[str, ...] | None = None
    required: bool = False


F = Field

#: Table -> key -> Field. ``failures`` is an array of tables.
SCHEMA: dict[str, dict[str, Field]] = {
    "case": {
        "name": F("str", "name of the case"),
        "description": F("str", "what the case is"),
        "seed_ref": F("str", "the seed's table or figure it reproduces"),
    },
    "structure": {
        "preset": F("str", "a preset building",
                    choices=("three-story", "six-story", "base-isolated")),
        "M": F("array", "mass matrix", "mass"),
        "C": F("array", "damping matrix", "damping"),
        "K": F("array", "stiffness matrix", "stiffness"),
        "dampers": F("pairs", "floor pairs [a, b] of the dampers (0: ground); with a preset "
                              "that takes them, its device locations"),
        "floor_names": F("str-list", "floor labels"),
        "name": F("str", "structure name"),
    },
    "dampers": {
        "preset": F("str-or-list", "damper preset, one or one per location"),
        "model": F("str", "damper class of mrctl.dampers (instead of preset)"),
        "parameters": F("parameters", "keyword arguments of the damper class (SI or "
                                      "quantity strings)"),
        "s_l": F("float", "RTHT length scale S_L (4.3.4)"),
        "s_f": F("float", "RTHT force scale S_F (4.3.4)"),
        "v_max": F("quantity", "command saturation", "command"),
    },
    "controller": {
        "name": F("str", "controller name (mrctl.controllers.names())", required=True),
        "period": F("quantity", "controller sampling period", "time"),
        "options": F("table", "design options of the controller factory (SI)"),
    },
    "excitation": {
        "record": F("str", "bundled record name"),
        "file": F("str", "record file, relative to the case file"),
        "units": F("str", "units of the record file", choices=("g", "m/s2", "cm/s2", "gal",
                                                              "m/s^2", "cm/s^2")),
        "dt": F("quantity", "sampling step of the record file", "time"),
        "scale": F("float", "amplitude scale factor"),
        "duration": F("quantity", "keep only the first part of the record", "time"),
        "ground_motion": F("str", "the ground motion the run and the controller see",
                           choices=("exact", "baseline")),
    },
    "integration": {
        "dt": F("quantity", "loop step (controller, histories, RK4)", "time"),
        "method": F("str", "integrator over each step", choices=METHODS),
        "substeps": F("int", "integrator steps per loop step (rk4, rosenbrock-fixed)"),
        "rtol": F("float", "relative tolerance (dopri5, rosenbrock)"),
        "atol": F("float", "absolute tolerance (dopri5, rosenbrock)"),
        "h_max": F("quantity", "largest adaptive step (dopri5, rosenbrock)", "time"),
        "decimate": F("int", "keep every k-th step in the histories"),
        "actuator": F("str", "actuator model", choices=("ideal", "rtht")),
        "compensator": F("bool", "RTHT compensator 4.30-4.35"),
        "with_uncontrolled": F("bool", "also run the bare building for J1, J2"),
    },
    "sensors": {
        "noise": F("channels", "noise standard deviation per channel group"),
        "quantization": F("channels", "quantization step per channel group"),
        "delay_samples": F("int", "measurement delay in controller samples"),
        "delay_steps": F("int", "measurement delay in integration steps"),
        "seed": F("int", "seed of the sensor noise"),
    },
    "failures": {
        "damper": F("int", "damper index (0-based)", required=True),
        "mode": F("str", "failure mode", choices=("stuck", "lost"), required=True),
        "t_f": F("quantity", "failure time", "time", required=True),
        "v": F("quantity", "stuck command", "command"),
    },
    "sweep": {
        "samples": F("int", "Monte Carlo draws"),
        "seed": F("int", "seed of the draws"),
        "stiffness": F("quantity", "+- uncertainty of K", "percent"),
        "damping": F("quantity", "+- uncertainty of C", "percent"),
        "records": F("str-list", "bundled records, each draw runs under every one"),
        "controllers": F("str-list", "controller names, each draw runs under every one"),
    },
}

#: Tables that are TOML arrays of tables.
ARRAY_TABLES = ("failures",)

#: Tables a case file must have.
REQUIRED_TABLES = ("structure", "controller", "excitation")

#: Keys whose value may be any object (free design options).
FREE_TABLES: dict[str, Any] = {"controller.options": None}

# The [ida] table lives in its own module (mrctl.risk's settings).
from .ida_schema import IDA_FIELDS  # noqa: E402

SCHEMA["ida"] = IDA_FIELDS
