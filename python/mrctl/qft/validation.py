"""Design validation: closed-loop frequency responses over the plant set (seed 6.1, last step).

For each specification, the closed-loop magnitude of every plant of the set at each
frequency, its worst case and the ratio to the bound (``<= 1`` met). Tracking is
checked with the prefilter ``F``: ``B_L <= |F L / (1 + L)| <= B_U``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..exceptions import ParameterError
from .controller import Compensator
from .plants import UncertainPlant, _check_omegas
from .specs import Spec, Tracking

__all__ = ["SpecResult", "closed_loop_responses", "validate"]


@dataclass(frozen=True)
class SpecResult:
    """One specification over the plant set.

    Attributes
    ----------
    name : str
    omega : ndarray
        Frequencies, rad/s.
    responses : ndarray, shape (n_plants, n_omega)
        Closed-loop magnitudes (for tracking: ``|F T|``).
    worst : ndarray
        Max over the set (tracking: max of ``|F T| / B_U`` and ``B_L / |F T|`` times 1).
    bound : ndarray
        ``W(omega)`` (tracking: ``B_U``).
    ratio : ndarray
        ``worst / bound`` (tracking: the larger of the two ratios); ``<= 1`` means met.
    """

    name: str
    omega: NDArray[np.float64]
    responses: NDArray[np.float64]
    worst: NDArray[np.float64]
    bound: NDArray[np.float64]
    ratio: NDArray[np.float64]

    @property
    def ok(self) -> bool:
        """Whether the spec holds at every frequency (ratio <= 1 + 1e-9)."""
        return bool(np.all(self.ratio <= 1.0 + 1e-9))


def closed_loop_responses(controller: Compensator, plant: UncertainPlant, omegas: ArrayLike,
                          spec: Spec) -> NDArray[np.float64]:
    """``|N / (1 + G P)|`` of ``spec`` for every plant: shape (n_plants, n_omega)."""
    w = _check_omegas(omegas)
    P = plant.freqresp(w)
    G = np.broadcast_to(controller.freqresp(w), P.shape)
    return spec.magnitude(G * P, P, G)


def validate(controller: Compensator, plant: UncertainPlant, specs: Sequence[Spec | Tracking],
             omegas: ArrayLike,
             prefilter: Compensator | None = None) -> dict[str, SpecResult]:
    """Closed-loop responses of ``controller`` over ``plant`` against each spec.

    Parameters
    ----------
    controller : Compensator
    plant : UncertainPlant
    specs : sequence of Spec or Tracking
    omegas : array_like
        Frequencies, rad/s (the design frequencies or a dense grid).
    prefilter : Compensator, optional
        ``F`` for tracking specs (default 1).

    Returns
    -------
    dict
        Spec name -> `SpecResult`.

    Raises
    ------
    ParameterError
        If a spec is not a specification, or two share a name.
    """
    w = _check_omegas(omegas)
    out: dict[str, SpecResult] = {}
    P = plant.freqresp(w)
    Gw = controller.freqresp(w)
    L = Gw[None, :] * P
    for spec in specs:
        if isinstance(spec, Tracking):
            F = np.ones_like(w, dtype=complex) if prefilter is None else prefilter.freqresp(w)
            r = np.abs(F[None, :] * L / (1 + L))
            bu = np.array([spec.upper(x) if callable(spec.upper) else spec.upper for x in w], float)
            bl = np.array([spec.lower(x) if callable(spec.lower) else spec.lower for x in w], float)
            ratio = np.maximum(r.max(axis=0) / bu, bl / r.min(axis=0))
            res = SpecResult(spec.name, w, r, r.max(axis=0), bu, ratio)
        elif isinstance(spec, Spec):
            r = spec.magnitude(L, P, np.broadcast_to(Gw, P.shape))
            W = np.array([spec.weight(x) for x in w])
            res = SpecResult(spec.name, w, r, r.max(axis=0), W, r.max(axis=0) / W)
        else:
            raise ParameterError(f"{spec!r} is not a specification", argument="specs")
        if res.name in out:
            raise ParameterError(f"two specs named {res.name!r}", argument="specs")
        out[res.name] = res
    return out
