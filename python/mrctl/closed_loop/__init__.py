"""Closed-loop simulation: a structure with MR dampers (or other devices), a sampled
controller and a ground motion, stepped in Rust (`simulate`, `simulate_batch`, or
one controller period at a time with `ClosedLoop`), with the indices of Table 5.1 and
one settings object (`Settings`).

The closed loop takes controller objects; a controller given by name is resolved by
the registry the package hands it (`use_registry`, `mrctl.controllers.make`).
"""

from .batch import simulate_batch
from .result import SimulationResult
from .settings import Settings
from .simulate import simulate, use_registry
from .stepping import ClosedLoop, LoopOutputs

__all__ = ["simulate", "simulate_batch", "SimulationResult", "Settings", "ClosedLoop",
           "LoopOutputs", "use_registry"]
