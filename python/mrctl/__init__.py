"""mrctl: semiactive vibration control of structures with magnetorheological dampers.

Damper models (``mrctl.dampers``) and their presets from Zapateiro (2009) and the
literature (``mrctl.dampers.presets``); other devices (``mrctl.devices``: an ideal
actuator, an external device slot); structures (``mrctl.structures``); ground motions
and synthetic inputs (``mrctl.records``); controllers (``mrctl.controllers``); the
closed loop (``mrctl.simulate``, ``mrctl.simulate_batch``, ``mrctl.ClosedLoop``, one
``mrctl.Settings``); indices, reductions and PSDs (``mrctl.analysis``); error norms
(``mrctl.metrics``); saved results (``mrctl.io``, ``mrctl.load``); the ``mrctl``
command line. The numerical work runs in the compiled core ``mrctl._core`` (Rust).

The subpackages are imported on first use (``mrctl.records`` loads when first read), so
that ``import mrctl`` and the command line start quickly; ``from mrctl import simulate``
and ``mrctl.simulate`` work as if everything were imported up front (controller names
given to the closed loop are resolved by ``mrctl.controllers``' registry, which the
package hands the closed loop when it first meets a name).
"""

from __future__ import annotations

import importlib
from typing import Any

from ._core import __version__

# Subpackages, imported on first attribute access (PEP 562).
_SUBMODULES = ("analysis", "batch", "cases", "closed_loop", "controllers", "dampers",
               "devices", "exceptions", "identify", "io", "lmi", "metrics", "qft", "records",
               "report", "risk", "structures", "suspension")
# Names re-exported from a subpackage: name -> subpackage.
_FUNCTIONS = {"simulate": "closed_loop", "simulate_batch": "closed_loop",
              "ClosedLoop": "closed_loop", "Settings": "closed_loop", "load": "io"}

__all__ = ["analysis", "closed_loop", "controllers", "dampers", "devices", "exceptions",
           "metrics", "records", "simulate", "simulate_batch", "ClosedLoop", "Settings",
           "structures", "suspension", "__version__", "lmi", "qft", "batch", "cases",
           "report", "identify", "io", "load", "risk"]


def __getattr__(name: str) -> Any:
    """Import a subpackage (or the subpackage of a re-exported name) on first use."""
    if name in _SUBMODULES:
        return importlib.import_module(f".{name}", __name__)
    if name in _FUNCTIONS:
        value = getattr(importlib.import_module(f".{_FUNCTIONS[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _controller_registry() -> Any:
    """What the closed loop resolves controller names with (`mrctl.closed_loop.
    use_registry`): `mrctl.controllers.make`, imported when first needed."""
    from .controllers import make

    return make


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
