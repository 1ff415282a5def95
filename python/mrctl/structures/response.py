"""`respond`: a (possibly yielding) structure under a record and prescribed forces, open loop."""

from __future__ import annotations

import numbers
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

if TYPE_CHECKING:
    from matplotlib.axes import Axes

from .. import _core
from ..exceptions import ParameterError, SettingError, ShapeError
from .structure import Structure

__all__ = ["respond", "Response"]


@dataclass(frozen=True, eq=False)
class Response:
    """Histories (SI) and per-story measures of an open-loop run.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Output times (s).
    q, qd, acc, drift : ndarray, shape (N, n)
        Relative displacement (m), velocity (m/s), absolute acceleration (m/s^2) and
        story drift (m).
    shear : ndarray, shape (N, n)
        Story shear of each spring (N; 0 for linear stories).
    peak_drift : ndarray, shape (n,)
        Peak |drift| per story over every step (m).
    ductility : ndarray, shape (n,)
        Peak drift over yield drift per story (NaN for linear stories).
    energy : ndarray, shape (n,)
        Dissipated hysteretic energy per story at the end (J): the work done on the
        spring less the elastic energy ``V^2 / (2 k_i)`` (Uang & Bertero 1990).
    steps, events : int
        RK4 steps, and bilinear events located.
    """

    t: NDArray[np.float64]
    q: NDArray[np.float64]
    qd: NDArray[np.float64]
    acc: NDArray[np.float64]
    drift: NDArray[np.float64]
    shear: NDArray[np.float64]
    peak_drift: NDArray[np.float64]
    ductility: NDArray[np.float64]
    energy: NDArray[np.float64]
    steps: int
    events: int

    def plot(self, story: int = 1, ax: Sequence[Axes] | None = None) -> Sequence[Axes]:
        """Drift history and hysteresis loop (shear against drift) of ``story`` (1-based)."""
        import matplotlib.pyplot as plt

        if not (isinstance(story, numbers.Integral) and 1 <= story <= self.drift.shape[1]):
            raise ParameterError(f"argument `story` = {story!r}: stories are 1.."
                                 f"{self.drift.shape[1]}", argument="story")
        if ax is None:
            _, ax = plt.subplots(1, 2, figsize=(10, 4))
        j = story - 1
        ax[0].plot(self.t, 100 * self.drift[:, j])
        ax[0].set_xlabel("time t (s)")
        ax[0].set_ylabel(f"story {story} drift (cm)")
        ax[1].plot(100 * self.drift[:, j], 1e-3 * self.shear[:, j])
        ax[1].set_xlabel(f"story {story} drift (cm)")
        ax[1].set_ylabel("story shear (kN)")
        for a in ax:
            a.grid(True, alpha=0.3)
        return ax


def _excitation(excitation: Any) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    from ..records import Record

    if isinstance(excitation, Record):
        return np.asarray(excitation.t, float), np.asarray(excitation.acc, float)
    try:
        t, ag = excitation
        t, ag = np.asarray(t, float), np.asarray(ag, float)
    except (TypeError, ValueError):
        raise ParameterError("argument `excitation` must be a mrctl.records.Record or a "
                             "(t, a_g) pair (s, m/s^2)", argument="excitation") from None
    if t.ndim != 1 or ag.shape != t.shape:
        raise ShapeError(f"argument `excitation`: t and a_g must be 1-D of equal length, got "
                         f"{t.shape} and {ag.shape}", argument="excitation")
    return t, ag


def respond(structure: Structure, excitation: Any, *, forces: ArrayLike | None = None,
            dt: float = 5e-4, decimate: int = 1) -> Response:
    r"""Open-loop response of ``structure`` to a ground motion and prescribed forces.

    .. math::

        M \ddot q + C \dot q + R(q) = G_s f(t) - M L_s \ddot x_g(t)

    ``R`` the linear frame with the story springs and P-Delta of the structure
    (`Structure.with_stories`); ``x_g''`` and ``f`` linear between the record's
    samples; RK4 at ``dt`` from rest, with the bilinear springs' kinks located as
    events (fourth order throughout). A reference for other programs (OpenSees) and
    the structure alone under forces from elsewhere; the closed loop
    (`mrctl.simulate`) runs the same stories with dampers and a controller.

    Parameters
    ----------
    structure : Structure
        In relative coordinates.
    excitation : mrctl.records.Record or (t, a_g)
        Ground acceleration (m/s^2).
    forces : array_like, shape (len(t), n_d), optional
        The dampers' forces at the record's samples (N), resisting-force convention
        (as `mrctl.dampers`), applied through ``G_s``; none by default.
    dt : float
        RK4 step (s), within RK4's stability limit ``2.8 / omega_max``.
    decimate : int
        Keep every ``decimate``-th step (peaks use every step).

    Returns
    -------
    Response

    Raises
    ------
    ParameterError
        If ``structure`` is not a `Structure` in relative coordinates.
    ShapeError
        If ``forces`` is not ``(len(t), n_d)``.
    SettingError
        If ``dt`` is not positive, exceeds the stability limit or the record, or
        ``decimate`` is not an integer >= 1.

    Examples
    --------
    >>> import numpy as np
    >>> from mrctl.structures import BilinearStory, ModalDamping, shear_building
    >>> s = shear_building([1e3], [1e6], damping=ModalDamping(0.02),
    ...                    stories=[BilinearStory(k0=1e6, fy=2e3, b=0.05)])
    >>> t = np.arange(0.0, 4.0, 0.01)
    >>> r = s.respond((t, 3.0 * np.sin(2 * np.pi * 4.0 * t)), dt=0.001)
    >>> bool(r.ductility[0] > 1), bool(r.energy[0] > 0), r.events > 0
    (True, True, True)
    """
    if not isinstance(structure, Structure):
        raise ParameterError("argument `structure` must be a mrctl.structures.Structure",
                             argument="structure")
    if structure.coordinates != "relative":
        raise ParameterError(f"argument `structure` is in {structure.coordinates} coordinates; "
                             "respond integrates relative ones (4.12)", argument="structure")
    if not (isinstance(dt, numbers.Real) and not isinstance(dt, bool) and np.isfinite(dt)
            and dt > 0):
        raise SettingError(f"argument `dt` = {dt!r}: must be finite and > 0", argument="dt")
    if isinstance(decimate, bool) or not isinstance(decimate, numbers.Integral) or decimate < 1:
        raise SettingError(f"argument `decimate` = {decimate!r}: must be an integer >= 1",
                           argument="decimate")
    t, ag = _excitation(excitation)
    n, n_d = structure.n_dof, structure.n_dampers
    f = None
    if forces is not None:
        f = np.asarray(forces, dtype=float)
        if f.ndim == 1 and n_d == 1:
            f = f[:, None]
        if f.shape != (t.size, n_d):
            raise ShapeError(f"argument `forces` has shape {f.shape}, expected {(t.size, n_d)} "
                             "(one column per damper, one row per record sample)",
                             argument="forces")
    stories = list(structure.stories) if structure.stories is not None else [None] * n
    theta = structure.p_delta_theta.tolist() if structure.p_delta is not None else []
    out = _core.structure_response(
        structure.M, structure.C, structure.K, structure.G_s.reshape(n, n_d),
        structure.L_s, structure.D_s.reshape(n_d, n),
        [None if s is None else s._model for s in stories],
        theta, t, ag, forces=f, dt=float(dt), decimate=int(decimate))
    q = out["q"]
    drift = q @ structure.drift_matrix.T
    return Response(t=out["t"], q=q, qd=out["qd"], acc=out["acc"], drift=drift,
                    shear=out["shear"], peak_drift=out["peak_drift"],
                    ductility=out["ductility"], energy=out["energy"], steps=int(out["steps"]),
                    events=int(out["events"]))
