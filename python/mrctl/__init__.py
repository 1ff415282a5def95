"""mrctl: semiactive vibration control of structures with magnetorheological dampers.

Damper models (``mrctl.dampers``) and their presets from Zapateiro (2009) and the
literature (``mrctl.dampers.presets``); other devices (``mrctl.devices``: an ideal
actuator, an external device slot); structures (``mrctl.structures``); ground motions
and synthetic inputs (``mrctl.records``); controllers (``mrctl.controllers``); the
closed loop (``mrctl.simulate``, ``mrctl.simulate_batch``, ``mrctl.ClosedLoop``, one
``mrctl.Settings``); indices, reductions and PSDs (``mrctl.analysis``); error norms
(``mrctl.metrics``); saved results (``mrctl.io``, ``mrctl.load``); the ``mrctl``
command line. The numerical work runs in the compiled core ``mrctl._core`` (Rust).
"""

from __future__ import annotations

from . import (analysis, closed_loop, controllers, dampers, devices, exceptions, metrics,
               records, structures, suspension)
from . import lmi
from . import identify
from . import qft
from ._core import __version__
from .closed_loop import ClosedLoop, Settings, simulate, simulate_batch

# Controller names given to the closed loop are resolved by the controllers' registry.
closed_loop.use_registry(controllers.make)

from . import batch, cases, report  # noqa: E402  (after simulate_batch, which batch uses)
from . import io, risk  # noqa: E402
from .io import load  # noqa: E402

__all__ = ["analysis", "closed_loop", "controllers", "dampers", "devices", "exceptions",
           "metrics", "records", "simulate", "simulate_batch", "ClosedLoop", "Settings",
           "structures", "suspension", "__version__", "lmi", "qft", "batch", "cases",
           "report", "identify", "io", "load", "risk"]
