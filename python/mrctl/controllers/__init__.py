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
from . import hooks as _hooks  # noqa: F401  (registers skyhook, groundhook)
from ._registry import make, names, register
from .adaptive_backstepping import AdaptiveBackstepping
from .backstepping import Backstepping
from .bang_bang import BangBang
from .base import Controller
from .baselines import Passive, Scheduled, Uncontrolled
from .callback import Callback
from .clipped_optimal import ClippedOptimal
from .estimated import Estimated  # after the state laws it registers over
from .h2hinf import H2Hinf
from .linear_feedback import LinearFeedback
from .lqg_active import LqgActive
from .lyapunov import Lyapunov
from .maximum_energy_dissipation import MaximumEnergyDissipation
from .modulated_homogeneous_friction import ModulatedHomogeneousFriction
from .qft import QftController
from .sliding_mode import SlidingMode

__all__ = ["Controller", "Uncontrolled", "Passive", "Scheduled", "Callback",
           "AdaptiveBackstepping", "Backstepping", "LinearFeedback", "BangBang",
           "ClippedOptimal", "Lyapunov", "SlidingMode", "H2Hinf", "QftController",
           "MaximumEnergyDissipation", "ModulatedHomogeneousFriction", "Estimated",
           "LqgActive", "make",
           "names", "register", "baselines"]
