"""Monte Carlo sweeps over uncertain parameters, record sets and controllers.

A draw scales the structure's stiffness ``K`` and damping ``C`` matrices by factors
``1 + p_K u_K`` and ``1 + p_C u_C``, ``u`` uniform in [-1, 1], from
``numpy.random.default_rng(seed)`` (PCG64): the same seed gives the same draws on
every machine. Each draw runs under every record and every controller (common random
numbers: controllers are compared on the same plants); run ``i`` is draw
``i // (R C)``, record ``(i // C) mod R``, controller ``i mod C``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from .. import limits
from ..cases import Case
from ..exceptions import ParameterError

__all__ = ["Sweep", "RunSpec", "runs"]


@dataclass(frozen=True)
class RunSpec:
    """One run of a sweep: its index, draw, record, controller and the factors."""

    run: int
    sample: int
    record: str
    controller: str
    stiffness_factor: float
    damping_factor: float


@dataclass(frozen=True)
class Sweep:
    """A Monte Carlo sweep.

    Parameters
    ----------
    samples : int
        Draws (>= 1).
    seed : int
        Seed of the draws.
    stiffness, damping : float
        Relative half-widths ``p`` of the uniform factors (0.1 for +-10 %), in [0, 1).
    records : sequence of str, optional
        Bundled record names; default the case's own record.
    controllers : sequence of str, optional
        Controller names; default the case's controller.
    """

    samples: int = 1
    seed: int = 0
    stiffness: float = 0.0
    damping: float = 0.0
    records: tuple[str, ...] | None = None
    controllers: tuple[str, ...] | None = None

    def __post_init__(self) -> None:
        if isinstance(self.samples, bool) or int(self.samples) != self.samples or \
                self.samples < 1:
            raise ParameterError(f"argument `samples` = {self.samples!r}: must be an integer "
                                 ">= 1", argument="samples")
        if isinstance(self.seed, bool) or int(self.seed) != self.seed or self.seed < 0:
            raise ParameterError(f"argument `seed` = {self.seed!r}: must be an integer >= 0",
                                 argument="seed")
        for name in ("stiffness", "damping"):
            p = getattr(self, name)
            if not (np.isfinite(p) and 0.0 <= p < 1.0):
                raise ParameterError(f"argument `{name}` = {p!r}: must be in [0, 1) (0.1 for "
                                     "+-10 %)", argument=name)
        for name in ("records", "controllers"):
            v = getattr(self, name)
            if v is not None:
                if isinstance(v, str) or not len(v) or not all(isinstance(x, str) for x in v):
                    raise ParameterError(f"argument `{name}` must be a non-empty sequence of "
                                         "names", argument=name)
                object.__setattr__(self, name, tuple(v))
        n = self.samples * len(self.records or (1,)) * len(self.controllers or (1,))
        limits.check_runs(n, f"the sweep ({self.samples} samples x "
                             f"{len(self.records or (1,))} records x "
                             f"{len(self.controllers or (1,))} controllers)")

    @classmethod
    def from_case(cls, case: Case, **overrides: Any) -> Sweep:
        """The case's ``[sweep]`` table (defaults above), updated by ``overrides``."""
        s = dict(case.data.get("sweep", {}))
        kw: dict[str, Any] = {k: s[k] for k in ("samples", "seed", "stiffness", "damping")
                              if k in s}
        for k in ("records", "controllers"):
            if k in s:
                kw[k] = tuple(s[k])
        kw.update({k: v for k, v in overrides.items() if v is not None})
        return cls(**kw)

    def with_(self, **changes: Any) -> Sweep:
        """A copy with ``changes``."""
        return replace(self, **changes)

    def draws(self) -> np.ndarray:
        """The factors, shape ``(samples, 2)``: stiffness, damping."""
        u = np.random.default_rng(int(self.seed)).uniform(-1.0, 1.0, size=(self.samples, 2))
        return 1.0 + u * np.array([self.stiffness, self.damping])


def runs(case: Case, sweep: Sweep) -> list[RunSpec]:
    """The runs of ``sweep`` on ``case``, in run order.

    Examples
    --------
    >>> from mrctl.cases import load_shipped
    >>> case = load_shipped("three-story-monte-carlo")
    >>> r = runs(case, Sweep.from_case(case, samples=2))
    >>> len(r), r[1].record, r[3].sample
    (6, 'loma-prieta', 1)
    """
    recs: Sequence[str] = sweep.records or (case.data["excitation"].get("record")
                                            or case.data["excitation"]["file"],)
    ctls: Sequence[str] = sweep.controllers or (case.data["controller"]["name"],)
    out: list[RunSpec] = []
    for s, (kf, cf) in enumerate(sweep.draws()):
        for r in recs:
            for c in ctls:
                out.append(RunSpec(len(out), s, r, c, float(kf), float(cf)))
    return out
