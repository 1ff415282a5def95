"""A yielding version of the seed's 6-story building (`six_story_yielding`).

The seed's 6-story WUSCEEL model (4.12-4.14) is linear. Made yielding here, by stated
assumptions (not the seed's data):

* every story becomes a spring with its story stiffness ``k_i = 273 N/cm`` as the
  initial stiffness (the whole story yields; no linear frame left in parallel), so the
  building before yielding is exactly the seed's linear model and its modes;
* story ``i`` yields at ``F_y,i = fraction * V_i``, ``V_i`` the peak story shear of the
  uncontrolled linear building (no damper) under the design record (El Centro NS x 0.4,
  the seed's scaling); the default ``fraction = 0.5`` makes every story yield under the
  design record (uncontrolled peak ductilities 1.4-3.1, bilinear);
* bilinear stories with 5 % hardening (``b = 0.05``, a usual value for steel moment
  frames), or Bouc-Wen stories of the same initial stiffness, yield drift and
  post-yield ratio (``n`` sets the sharpness);
* P-Delta only when a story height is given (the seed does not state one), with the
  weight above each story as its gravity load.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from functools import lru_cache

import numpy as np

from ..exceptions import ParameterError
from .stories import BilinearStory, BoucWenStory, PDelta
from .structure import Structure

__all__ = ["six_story_yielding", "DESIGN_RECORD", "DESIGN_SCALE"]

#: The design record of the yield strengths and its scale (the seed's 0.4).
DESIGN_RECORD = "el-centro"
DESIGN_SCALE = 0.4


@lru_cache(maxsize=8)
def _design_shears(record: str, scale: float) -> tuple[float, ...]:
    """Peak story shears (N) of the linear 6-story building, no dampers, under the record."""
    from ..records import bundled
    from .presets import six_story

    s = six_story(dampers=())
    k = np.diag(s.K)[-1]  # every story has 273 N/cm
    r = s.respond(bundled(record).scaled(scale), dt=5e-4, decimate=10**9)
    return tuple(float(v) for v in k * r.peak_drift)


def six_story_yielding(model: str = "bilinear", fraction: float = 0.5, b: float = 0.05,
                       n: float = 2.0, dampers: Sequence[tuple[int, int]] = ((0, 1), (0, 2)),
                       story_height: float | None = None, record: str = DESIGN_RECORD,
                       scale: float = DESIGN_SCALE) -> Structure:
    """The seed's 6-story building (4.12-4.14) with yielding stories (stated assumptions).

    See the module's documentation for the assumptions. The linear model (``K``, ``C``
    from the measured modal damping, modes) is the seed's, so controllers designed on
    `presets.six_story` apply unchanged.

    Parameters
    ----------
    model : {"bilinear", "bouc-wen"}
        Story spring model.
    fraction : float
        Yield shear over the uncontrolled linear peak story shear under the design
        record, > 0.
    b : float
        Post-yield over initial stiffness (``b`` of `BilinearStory`, ``alpha`` of
        `BoucWenStory`), in [0, 1).
    n : float
        Bouc-Wen sharpness (>= 1; ``phi = beta = 0.5 / d_y^n``, ``kappa = 1``, so the
        yield drift is ``d_y = F_y / k_i``).
    dampers : sequence of (int, int)
        Damper floor pairs (the seed's: ground to floors 1 and 2).
    story_height : float, optional
        Story height (m) for P-Delta; none by default.
    record, scale : str, float
        The design record (bundled) and its scale factor.

    Returns
    -------
    Structure

    Examples
    --------
    >>> s = six_story_yielding()
    >>> s.is_yielding, s.n_dampers
    (True, 2)
    >>> [round(st.fy, 1) for st in s.stories]  # N
    [121.4, 107.3, 101.8, 91.6, 78.7, 49.1]
    """
    from .presets import six_story

    if model not in ("bilinear", "bouc-wen"):
        raise ParameterError(f"argument `model` = {model!r}: use 'bilinear' or 'bouc-wen'",
                             argument="model")
    if not (np.isfinite(fraction) and fraction > 0):
        raise ParameterError(f"argument `fraction` = {fraction!r}: must be finite and > 0",
                             argument="fraction")
    if not (np.isfinite(scale) and scale > 0):
        raise ParameterError(f"argument `scale` = {scale!r}: must be finite and > 0",
                             argument="scale")
    base = six_story(dampers=dampers)
    k = float(np.diag(base.K)[-1])  # 273 N/cm per story
    fy = [fraction * v for v in _design_shears(record, float(scale))]
    stories: list[BilinearStory | BoucWenStory]
    if model == "bilinear":
        stories = [BilinearStory(k0=k, fy=f, b=b) for f in fy]
    else:
        stories = []
        for f in fy:
            p = 0.5 / (f / k) ** n
            stories.append(BoucWenStory(k0=k, alpha=b, phi=p, beta=p, kappa=1.0, n=n))
    p_delta = None if story_height is None else PDelta([story_height] * base.n_dof)
    return dataclasses.replace(base, stories=stories, p_delta=p_delta,
                               name=f"six-story-yielding ({model})")
