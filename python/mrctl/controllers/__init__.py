"""Controllers for the closed loop (issues 4, 5, 12): each design object builds its
compiled law (a controller class of ``mrctl._core`` holding the ``mr_core`` law) at
construction, so bad gains or shapes fail there; designs (Riccati equations, Kalman
gains, LMIs, QFT) are computed here. The baselines (`Uncontrolled`, `Passive`,
`Scheduled`) and a user's own controller (`Callback`, any Python function) are
controllers like the others.

`make(name, structure, dampers, ...)` builds a controller from its ``--controller``
name; `names()` lists them.
"""

from __future__ import annotations

from . import baselines
from ._registry import make, names, register
from .base import Controller
from .baselines import Passive, Scheduled, Uncontrolled
from .callback import Callback
from .adaptive_backstepping import AdaptiveBackstepping
from .backstepping import Backstepping
from .linear_feedback import LinearFeedback
from .bang_bang import BangBang
from .clipped_optimal import ClippedOptimal
from .h2hinf import H2Hinf
from .lyapunov import Lyapunov
from .qft import QftController
from .sliding_mode import SlidingMode

__all__ = ["Controller", "Uncontrolled", "Passive", "Scheduled", "Callback",
           "AdaptiveBackstepping", "Backstepping", "LinearFeedback", "BangBang",
           "ClippedOptimal", "Lyapunov", "SlidingMode", "H2Hinf", "QftController", "make",
           "names", "register", "baselines"]
