"""Plant templates at chosen frequencies and the nominal plant (seed 6.1, first step).

A template is the set of values ``P(j omega)`` of every plant of the uncertain set at one
frequency, drawn on the Nichols chart (phase in degrees, gain in dB); the nominal point
``P_0(j omega)`` is the one the bounds refer to (Horowitz & Sidi 1972, Int. J. Control
16(2); Houpis, Rasmussen & Garcia-Sanz 2006, *Quantitative Feedback Theory*, CRC).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..exceptions import NonFiniteError, ParameterError, ShapeError
from .plants import UncertainPlant, _check_omegas

__all__ = ["Template", "templates", "nichols_coordinates"]


def nichols_coordinates(z: ArrayLike, unwrap: bool = True) -> tuple[NDArray[np.float64],
                        NDArray[np.float64]]:
    """Phase (degrees, in (-360, 0] unless ``unwrap`` follows a curve) and gain (dB) of ``z``."""
    z = np.asarray(z, dtype=np.complex128)
    ph = np.degrees(np.angle(z))
    if unwrap and z.ndim == 1 and z.size > 1:
        ph = np.degrees(np.unwrap(np.radians(ph)))
        ph -= 360.0 * np.ceil(ph[0] / 360.0)
    else:
        ph = np.where(ph > 0, ph - 360.0, ph)
    with np.errstate(divide="ignore"):
        return ph, 20.0 * np.log10(np.abs(z))


@dataclass(frozen=True, eq=False)
class Template:
    """The template at ``omega`` (rad/s): ``points`` = ``P_i(j omega)``, ``nominal`` = ``P_0``.

    Parameters
    ----------
    omega : float
        Frequency, rad/s (> 0).
    points : array_like of complex
        Plant values at ``omega``; 1-D, non-empty, finite, non-zero.
    nominal : complex
        Nominal plant value (need not be one of ``points``).

    Raises
    ------
    ShapeError, NonFiniteError, ParameterError
        For an empty, non-1-D, non-finite or zero-valued input.
    """

    omega: float
    points: NDArray[np.complex128]
    nominal: complex

    def __post_init__(self) -> None:
        pts = np.asarray(self.points, dtype=np.complex128)
        if pts.ndim != 1 or pts.size == 0:
            raise ShapeError("argument `points` must be a non-empty 1-D array",
                             argument="points")
        nom = complex(self.nominal)
        if not (np.all(np.isfinite(pts)) and np.isfinite(nom) and np.isfinite(self.omega)):
            raise NonFiniteError("template holds NaN or infinity", argument="points")
        if np.any(pts == 0) or nom == 0:
            raise ParameterError("a template point is zero (no phase)", argument="points")
        if self.omega <= 0:
            raise ParameterError(f"argument `omega` = {self.omega!r} must be > 0",
                                 argument="omega")
        object.__setattr__(self, "points", pts)
        object.__setattr__(self, "nominal", nom)
        object.__setattr__(self, "omega", float(self.omega))

    def nichols(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Phase (deg, in (-360, 0]) and gain (dB) of the points."""
        return nichols_coordinates(self.points, unwrap=False)

    @property
    def relative(self) -> NDArray[np.complex128]:
        """``P_i / P_0``: the template seen from the nominal point."""
        return self.points / self.nominal

    def spread_db(self) -> float:
        """Gain spread of the template, max - min dB."""
        g = 20 * np.log10(np.abs(self.points))
        return float(g.max() - g.min())


def templates(plant: UncertainPlant, omegas: Sequence[float] | ArrayLike,
              nominal: Mapping[str, float] | None = None) -> list[Template]:
    """Templates of ``plant`` at the frequencies ``omegas`` (rad/s).

    Parameters
    ----------
    plant : UncertainPlant
    omegas : array_like
        Frequencies, rad/s (> 0).
    nominal : mapping, optional
        Parameter values of the nominal plant ``P_0`` (default ``plant.nominal``); any
        values, inside the set or not. Missing parameters keep ``plant.nominal``'s.

    Raises
    ------
    ParameterError
        Non-positive frequency or an unknown nominal parameter.

    Examples
    --------
    >>> from mrctl.qft import plants
    >>> t = templates(plants.three_story_clipped(), [6.85])
    >>> len(t[0].points)
    25
    """
    w = _check_omegas(omegas)
    values = plant.freqresp(w)
    theta = dict(plant.nominal)
    if nominal is not None:
        unknown = set(nominal) - set(theta)
        if unknown:
            raise ParameterError(f"argument `nominal`: unknown parameters {sorted(unknown)}",
                                 argument="nominal")
        theta.update(nominal)
    n, d = plant.tf(theta)
    P0 = np.polyval(n, 1j * w) / np.polyval(d, 1j * w)
    return [Template(float(wk), values[:, k], complex(P0[k])) for k, wk in enumerate(w)]
