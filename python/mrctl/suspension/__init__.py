"""The semiactive suspension rig of the seed's 4.4 (INTECO SAS) with its MR damper, and its
controllers: backstepping (5.50-5.62), skyhook and groundhook."""

from .backstepping import SuspensionBackstepping
from .hooks import Groundhook, Skyhook
from .rig import EPS, SuspensionRig, chirp_speed, eccentric_input, preset

__all__ = ["EPS", "SuspensionBackstepping", "Skyhook", "Groundhook", "SuspensionRig",
           "chirp_speed", "eccentric_input", "preset"]
