"""Linear structure models: shear buildings, their damping, modes and state space.

A `Structure` holds ``M``, ``C``, ``K`` (SI), the ground influence vector ``L_s``
and the dampers' floor pairs, from which the location matrix ``G_s`` (4.12, 4.15)
and the elongation matrix ``D_s`` follow (``G_s = -D_s^T`` for the dampers'
resisting forces of `mrctl.dampers`). Build one with `shear_building` or
`from_matrices`; the seed's buildings are in `mrctl.structures.presets`.
`from_opensees` extracts one from the openseespy model built in the process.
Yielding stories (`BilinearStory`, `BoucWenStory`, `PDelta`) join a structure with
`Structure.with_stories`; `respond` runs a structure open loop under a record and
prescribed forces.

Examples
--------
>>> from mrctl import structures
>>> s = structures.presets.three_story()
>>> s.modes().frequencies.round(2)
array([1.09, 3.17, 4.74])
"""

from __future__ import annotations

from . import presets
from .damping import ModalDamping, Rayleigh, StoryDampers, chain_matrix
from .friction_isolator import FrictionIsolator
from .modal import ModalProperties, modal_analysis, undamped_modes
from .opensees import from_opensees
from .response import Response, respond
from .shear_building import from_matrices, shear_building
from .state_space import StateSpace, state_space
from .stories import BilinearStory, BoucWenStory, PDelta
from .structure import G, Structure

__all__ = [
    "Structure", "shear_building", "from_matrices", "Rayleigh", "ModalDamping",
    "StoryDampers", "chain_matrix", "FrictionIsolator", "ModalProperties", "modal_analysis",
    "undamped_modes", "StateSpace", "state_space", "G", "presets", "BilinearStory",
    "BoucWenStory", "PDelta", "respond", "Response", "from_opensees",
]
