"""mrctl: semiactive vibration control of structures with magnetorheological dampers.

Damper models (``mrctl.dampers``) and their presets from Zapateiro (2009) and the
literature (``mrctl.dampers.presets``); structures (``mrctl.structures``); ground
motions and synthetic inputs (``mrctl.records``); the closed loop
(``mrctl.closed_loop``, ``mrctl.simulate``); indices, reductions and PSDs
(``mrctl.analysis``); error norms (``mrctl.metrics``); saved results (``mrctl.io``,
``mrctl.load``); the ``mrctl`` command line. The
numerical work runs in the compiled core ``mrctl._core`` (Rust).
"""

from __future__ import annotations

from . import (analysis, closed_loop, controllers, dampers, exceptions, metrics, records,
               structures, suspension)
from . import lmi
from . import identify
from . import qft
from ._core import __version__
from .closed_loop import simulate, simulate_batch
from . import batch, cases, report  # after simulate_batch, which batch uses
from . import io, risk
from .io import load

__all__ = ["analysis", "closed_loop", "controllers", "dampers", "exceptions", "metrics",
           "records", "simulate", "simulate_batch", "structures", "suspension", "__version__", "lmi",
           "qft", "batch", "cases", "report", "identify", "io", "load", "risk"]
