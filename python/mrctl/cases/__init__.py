"""Case files: one closed-loop study (structure, dampers, sensors, controller,
excitation, integration settings, optional sweep) as TOML, validated with errors
that name the key and the file.

* `load_case` (path -> `Case`, SI), `parse_case` (a dict -> `Case`);
* `build` (`Case` -> the arguments of `mrctl.simulate`);
* the shipped cases: `names()`, `shipped(name)` (path of a shipped file),
  `load_shipped(name)`. Every example of the seed that runs with what is registered
  is shipped as a file ``<building>-<controller>-<record>``, records El Centro, Loma
  Prieta and Northridge x 0.4: the 3-story building uncontrolled / passive-off /
  passive-on and under every controller of Tables 5.2, 6.2, 7.1-7.3 and the
  comparison laws (clipped-optimal, modified-clipped-optimal, lyapunov, bang-bang,
  sliding-mode); the 6-story building uncontrolled / passive-off / passive-on and
  under qft-clipped and qft-model (Table 6.1, Rosenbrock integration); the RTHT
  actuator case; a damper given as model + parameters; the Monte Carlo study; the
  base-isolated building of Figs. 5.3-5.4 in its hybrid and passive configurations
  (``base-isolated-hybrid-el-centro``: the friction isolator 4.3 and the MR damper side
  by side at the base, relative coordinates, the baseline-corrected record, adaptive
  backstepping; ``base-isolated-passive-el-centro``: the isolator alone); the 6-story
  building made yielding under qft-clipped (``six-story-yielding-qft-clipped-el-centro``,
  issue 14, stated assumptions; ``mrctl ida`` runs it). A controller
  registered later that can be designed for the 3-story building gets a generated
  ``three-story-<controller>-<record>`` (no file) until it has one.

The key reference and the units rule are in `mrctl.cases.schema`.
"""

from __future__ import annotations

import sys
from importlib import resources
from pathlib import Path
from typing import cast

if sys.version_info >= (3, 11):
    import tomllib
else:  # Python 3.10
    import tomli as tomllib

from .. import controllers
from ..closed_loop import Settings
from ..exceptions import CaseFileError
from . import schema
from .build import (
    DEVICE_PRESETS,
    STRUCTURE_DEFAULTS,
    SimulationArgs,
    build,
    build_record,
    build_structure,
)
from .load import Case, load_case, parse_case

__all__ = ["Case", "load_case", "parse_case", "build", "build_record", "build_structure",
           "SimulationArgs", "STRUCTURE_DEFAULTS", "DEVICE_PRESETS", "names", "shipped",
           "load_shipped", "schema", "RECORDS", "BASELINES"]

#: The seed's three records (5.3.2, 6.2.2, 7.3), each used at 0.4.
RECORDS = ("el-centro", "loma-prieta", "northridge")

#: Controllers shipped as files (the baselines); others are generated.
BASELINES = ("uncontrolled", "passive-off", "passive-on")

_TEMPLATE = """\
# The seed's 3-story RTHT building with the RD-1005, S_L = 7.25, S_F = 60, controller
# {controller} with its factory's defaults, {record} x 0.4, RK4 at 5e-4 s (generated
# from mrctl.controllers.names()).
[case]
name = "three-story-{controller}-{record}"
description = "3-story building, {controller}, {record} x 0.4"
seed_ref = "Tables 5.2, 6.2, 7.1-7.3"

[structure]
preset = "three-story"

[dampers]
preset = "rd1005"
s_l = 7.25
s_f = 60.0
v_max = "5 V"

[controller]
name = "{controller}"

[excitation]
record = "{record}"
scale = 0.4

[integration]
dt = "5e-4 s"
"""


def _files() -> dict[str, Path]:
    root = resources.files("mrctl.cases").joinpath("data")
    return {Path(str(p)).stem: Path(str(p)) for p in root.iterdir() if p.name.endswith(".toml")}


_FITS: dict[tuple[str, int], bool] = {}


def _fits_three_story(name: str) -> bool:
    """Whether controller ``name`` can be designed for the 3-story building (cached)."""
    from ..controllers._registry import _FACTORIES
    from ..dampers import presets
    from ..exceptions import MrctlError
    from ..structures import presets as structure_presets

    key = (name, id(_FACTORIES.get(name)))
    if key not in _FITS:
        try:
            controllers.make(name, structure_presets.three_story(), [presets.rd1005()],
                             v_max=float(cast(float, Settings.v_max)))  # default: a float
            _FITS[key] = True
        except (MrctlError, TypeError, ValueError):
            _FITS[key] = False
    return _FITS[key]


def _generated() -> dict[str, str]:
    out = {}
    files = _files()
    for c in controllers.names():
        if c in BASELINES or all(f"three-story-{c}-{r}" in files for r in RECORDS) \
                or not _fits_three_story(c):
            continue
        for r in RECORDS:
            if f"three-story-{c}-{r}" not in files:
                out[f"three-story-{c}-{r}"] = _TEMPLATE.format(controller=c, record=r)
    return out


def names() -> tuple[str, ...]:
    """Names of the shipped cases (files and generated controller cases), sorted.

    Examples
    --------
    >>> "three-story-passive-on-el-centro" in names()
    True
    """
    return tuple(sorted({**_files(), **_generated()}))


def shipped(name: str) -> Path:
    """Path of the shipped case file ``name`` (generated cases have no file: use
    `load_shipped`)."""
    files = _files()
    if name not in files:
        raise CaseFileError(f"case {name!r}: no shipped case file of that name (see "
                            "mrctl.cases.names())", argument="name", key=None, path=name)
    return files[name]


def load_shipped(name: str) -> Case:
    """The shipped case ``name``, validated (a file, or a generated controller case)."""
    files = _files()
    if name in files:
        return load_case(files[name])
    gen = _generated()
    if name in gen:
        return parse_case(tomllib.loads(gen[name]), f"<shipped:{name}>")
    raise CaseFileError(f"case {name!r}: not a shipped case; shipped: {', '.join(names())}",
                        argument="name", key=None, path=name)
