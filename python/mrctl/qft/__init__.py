"""Quantitative feedback theory for SISO loops (seed ch. 6): uncertain plants, templates,
Horowitz-Sidi bounds, loop shaping, prefilter synthesis, validation, robust stability over
the parameter intervals (edge theorem), Nichols charts, the seed's controllers.

Typical use::

    from mrctl import qft
    plant = qft.plants.three_story_clipped()
    tpl = qft.templates(plant, omegas)
    b = [qft.combine([qft.bounds(t, spec="stability", W=2.0),
                      qft.bounds(t, spec="input", W=3e-2)]) for t in tpl]
    res = qft.auto_shape(b, plant, real_zeros=3, real_poles=3)

References: Horowitz & Sidi (1972), Int. J. Control 16(2):287-309; Chait & Yaniv (1993),
Int. J. Robust Nonlinear Control 3(1):47-54; Borghesani, Chait & Yaniv (1995), *QFT
Frequency Domain Control Design Toolbox*, Terasoft; Houpis, Rasmussen & Garcia-Sanz
(2006), *Quantitative Feedback Theory*, CRC Press.
"""

from __future__ import annotations

from . import plants, presets
from .bounds import Bound, bounds, combine, default_phases
from .controller import Compensator, lead_lag
from .nichols import nichols_plot
from .plants import IntervalSamples, UncertainPlant, interval, percent, values
from .prefilter import PrefilterResult, prefilter_band, synthesize_prefilter
from .robust import EdgeReport, robust_stability
from .shaping import (
    LoopCheck,
    ShapingResult,
    StabilityReport,
    auto_shape,
    check_loop,
    closed_loop_stability,
)
from .specs import (
    ControlEffort,
    InputDisturbance,
    OutputDisturbance,
    RobustStability,
    Spec,
    Tracking,
    prefilter_range,
)
from .templates import Template, templates
from .validation import SpecResult, closed_loop_responses, validate

__all__ = [
    "plants", "presets", "Bound", "bounds", "combine", "default_phases", "Compensator",
    "lead_lag", "nichols_plot", "UncertainPlant", "IntervalSamples", "interval", "percent",
    "values", "PrefilterResult", "prefilter_band", "synthesize_prefilter", "EdgeReport",
    "robust_stability",
    "LoopCheck", "ShapingResult", "StabilityReport", "auto_shape", "check_loop",
    "closed_loop_stability", "ControlEffort", "InputDisturbance", "OutputDisturbance",
    "RobustStability", "Spec", "Tracking", "prefilter_range", "Template", "templates",
    "SpecResult", "closed_loop_responses", "validate",
]
