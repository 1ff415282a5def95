"""`simulate`: a structure with MR dampers under a ground motion, stepped in Rust; one
call of the extension per run (the uncontrolled reference, the controlled run and
J1-J6 all in the core)."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .. import _core
from .._typing import FloatArray
from ..dampers import Damper
from ..exceptions import DivergenceError, ParameterError, SettingError, ShapeError
from ..records import Record
from ..structures import Structure
from .result import SimulationResult
from .settings import Settings

__all__ = ["simulate", "use_registry", "state_names", "story_state_names"]

#: The registry that resolves a controller given by name (``make(name, structure,
#: dampers, v_max=..., context=...)``), set by the package (`use_registry`): the
#: closed loop does not import the controllers.
_registry: Callable[..., Any] | None = None


def use_registry(make: Callable[..., Any] | None) -> None:
    """Resolve controller names with ``make`` (`mrctl.controllers.make`, set when
    `mrctl` is imported)."""
    global _registry
    _registry = make


def _excitation(excitation: Record | tuple[ArrayLike, ArrayLike]
                ) -> tuple[FloatArray, FloatArray]:
    if isinstance(excitation, Record):
        return np.asarray(excitation.t, float), np.asarray(excitation.acc, float)
    try:
        t, ag = excitation
    except (TypeError, ValueError):
        raise ParameterError(
            "argument `excitation` must be a mrctl.records.Record or a (t, a_g) pair "
            "(s, m/s^2)", argument="excitation") from None
    t, ag = np.asarray(t, float), np.asarray(ag, float)
    if t.ndim != 1 or ag.shape != t.shape:
        raise ShapeError(f"argument `excitation`: t and a_g must be 1-D of equal length, "
                         f"got {t.shape} and {ag.shape}", argument="excitation")
    return t, ag


def _ground(excitation: Any, ground_motion: str) -> dict[str, Any]:
    """The ``vg``, ``xg`` of the run for ``ground_motion``."""
    if ground_motion == "exact":
        return {"vg": None, "xg": None}
    if not isinstance(excitation, Record):
        raise SettingError("argument `ground_motion` = 'baseline' needs a mrctl.records.Record "
                           "excitation", argument="ground_motion")
    g = excitation.ground_motion()
    return {"vg": g.velocity, "xg": g.displacement}


def _check_measured(controller: Any, measured: Sequence[str] | None) -> None:
    """Raise before the run when the controller reads a channel the sensors lack."""
    if measured is None:
        return
    missing = set(getattr(controller, "requires", ())) - set(measured)
    if missing:
        raise SettingError(
            f"controller {getattr(controller, 'name', type(controller).__name__)!r} needs "
            f"{', '.join(sorted(missing))}, which the sensors (measured = "
            f"{', '.join(sorted(measured))}) do not provide", argument="measured")


def settings_of(settings: Settings | None, keywords: dict[str, Any]) -> Settings:
    """``settings`` (default `Settings()`) with the keyword settings of a call."""
    if settings is not None and not isinstance(settings, Settings):
        raise SettingError("argument `settings` must be a mrctl.Settings", argument="settings")
    return (settings or Settings()).replace(**keywords) if keywords else (settings or Settings())


def resolve(controller: Any, structure: Structure, dampers: Sequence[Damper],
            settings: Settings) -> Any:
    """The controller object of ``controller``: itself, or the one its name designs for
    ``structure`` with the registry (`use_registry`)."""
    if isinstance(controller, str):
        if _registry is None:
            # The package imports its subpackages on first use: it hands the registry
            # over when the closed loop first meets a name.
            from .. import _controller_registry

            use_registry(_controller_registry())
        make = _registry
        assert make is not None  # set by use_registry
        controller = make(controller, structure, dampers,
                               v_max=float(np.max(settings.v_max)),
                               context={"s_l": settings.s_l, "s_f": settings.s_f,
                                        "dt": settings.dt})
    if not hasattr(controller, "_law"):
        raise ParameterError("argument `controller` must be a controller (mrctl.controllers) "
                             "or a name", argument="controller")
    return controller


def run_args(structure: Structure, dampers: Sequence[Damper], controller: Any,
             excitation: Any, settings: Settings) -> dict[str, Any]:
    """Check a run and give it the form the extension reads (``excitation`` None: the
    caller gives the ground acceleration, `mrctl.ClosedLoop`)."""
    if not isinstance(structure, Structure):
        raise ParameterError("argument `structure` must be a mrctl.structures.Structure",
                             argument="structure")
    if structure.coordinates != "relative":
        raise ParameterError(
            f"argument `structure` is in {structure.coordinates} coordinates; the engine "
            "integrates relative coordinates (4.12, 4.15)", argument="structure")
    dampers = list(dampers)
    if len(dampers) != structure.n_dampers:
        raise ShapeError(f"argument `dampers` has {len(dampers)} models, the structure has "
                         f"{structure.n_dampers} damper locations", argument="dampers")
    for i, d in enumerate(dampers):
        if not isinstance(d, Damper):
            raise ParameterError(f"argument `dampers`[{i}] is not a mrctl.dampers model",
                                 argument="dampers")
    core_settings = settings._core(structure.n_dampers)
    _check_measured(controller, settings.measured)
    if excitation is None:
        if settings.ground_motion != "exact":
            raise SettingError("argument `ground_motion` = 'baseline' needs a record",
                               argument="ground_motion")
        t = ag = None
        ground: dict[str, Any] = {"vg": None, "xg": None}
    else:
        t, ag = _excitation(excitation)
        ground = _ground(excitation, settings.ground_motion)
    stories = p_delta = None
    if structure.is_yielding:
        items = structure.stories or (None,) * structure.n_dof
        stories = [None if s is None else s._model for s in items]
        p_delta = structure.p_delta_theta.tolist() if structure.p_delta is not None else None
    return dict(m=structure.M, c=structure.C, k=structure.K, g_s=structure.G_s,
                l_s=structure.L_s, d_s=structure.D_s, stories=stories, p_delta=p_delta,
                devices=[d._model for d in dampers],
                t_record=t, ag=ag, **ground, controller=controller, settings=core_settings,
                with_uncontrolled=bool(settings.with_uncontrolled))


def state_names(n: int, dampers: Sequence[Damper]) -> list[str]:
    """Names of the engine's state components: ``q[i]``, ``qd[i]`` (floor ``i``), then
    ``damper[j].<state>`` of each damper; RTHT actuator states follow them, then a
    yielding structure's story states (`story_state_names`)."""
    names = [f"q[{i}]" for i in range(n)] + [f"qd[{i}]" for i in range(n)]
    for j, d in enumerate(dampers):
        names += [f"damper[{j}].{s}" for s in d.state_names]
    return names


def story_state_names(structure: Structure) -> list[str]:
    """Names of a yielding structure's story states (``story[j].<state>``), last in the
    engine's state."""
    names: list[str] = []
    for j, s in enumerate(structure.stories or ()):
        if s is not None:
            names += [f"story[{j}].{x}" for x in s.state_names]
    return names


def named(e: DivergenceError, names: Sequence[str]) -> DivergenceError:
    """``e`` with the diverged state's name in its message and ``state`` attribute."""
    i = getattr(e, "component", None)
    if i is None:
        return e
    name = names[i] if i < len(names) else f"actuator or story state {i - len(names)}"
    attrs = {k: v for k, v in vars(e).items() if k != "state"}
    new = DivergenceError(f"{e} (state {name})", **attrs)
    new.state = name
    return new


def summary(out: dict[str, Any]) -> tuple[dict[str, float], dict[str, Any]]:
    """Indices and per-floor / per-damper peaks of a core result."""
    indices: dict[str, float] = {k: float(out[k]) for k in ("J1", "J2", "J3", "J4", "J5", "J6")
                                 if k in out}
    peaks = {"drift": out["peak_drift"], "q": out["peak_q"], "qd": out["peak_qd"],
             "acc": out["peak_acc"], "force": out["peak_force"],
             "force_physical": out["peak_force_physical"]}
    if "ductility" in out:  # a yielding structure
        peaks["ductility"] = out["ductility"]
        peaks["energy"] = out["energy"]
    return indices, peaks


def result(out: dict[str, Any], structure: Structure, wall: float,
           settings: Settings | None = None) -> SimulationResult:
    """The `SimulationResult` of a core result with histories, keeping ``settings``
    (as `Settings.to_dict`)."""
    extra: dict[str, Any] = {}
    if "uncontrolled" in out:
        extra["uncontrolled"] = dict(out["uncontrolled"])
    for key in ("x_d", "x_c", "x_p", "shear", "events"):
        if key in out:
            extra[key] = out[key]
    drift = np.asarray(out["q"]) @ np.asarray(structure.drift_matrix).T
    indices, peaks = summary(out)
    return SimulationResult(t=out["t"], q=out["q"], qd=out["qd"], acc=out["acc"], drift=drift,
                            force=out["force"], force_physical=out["force_physical"],
                            v=out["v"], indices=indices, peaks=peaks, steps=int(out["steps"]),
                            wall_s=wall, extra=extra,
                            settings={} if settings is None else settings.to_dict())


def simulate(
    structure: Structure,
    dampers: Sequence[Damper],
    controller: Any,
    excitation: Record | tuple[ArrayLike, ArrayLike],
    settings: Settings | None = None,
    **keywords: Any,
) -> SimulationResult:
    """Simulate ``structure`` with ``dampers`` under ``excitation`` (4.12, 4.15).

    Parameters
    ----------
    structure : mrctl.structures.Structure
        A structure in relative coordinates (e.g. ``structures.presets.three_story()``);
        its ``D_s`` maps the floor displacements to each damper's elongation.
    dampers : sequence of mrctl.dampers.Damper
        One device per damper location of the structure: an MR damper model, a passive
        device (`mrctl.dampers.FrictionIsolator`) or a force actuator
        (`mrctl.devices.IdealActuator`).
    controller : controller object or str
        A controller of `mrctl.controllers` (the baselines `Uncontrolled`, `Passive`,
        `Scheduled`, a designed law, or a user's `Callback`), or a name of
        `mrctl.controllers.names()` (e.g. ``"uncontrolled"``, ``"passive-off"`` (0 V),
        ``"passive-on"`` (``v_max``)), designed for ``structure`` with its defaults.
    excitation : mrctl.records.Record or (t, a_g)
        Ground acceleration (m/s^2), linear between its samples.
    settings : mrctl.Settings, optional
        The run's settings (`mrctl.Settings`, whose docstring gives every setting and its
        default: ``dt``, ``v_max``, the RTHT scales ``s_l``, ``s_f``,
        ``method``, sensors, failures, ...).
    **keywords
        Any setting by name (``dt=...``, ``method=...``, ``s_l=...``), replacing that
        of ``settings``; an unknown name is a `SettingError`.

    Returns
    -------
    SimulationResult
        Histories, peaks and J1-J6 (J1, J2 against the uncontrolled structure on the
        same record when ``with_uncontrolled``); the reference's peaks in
        ``extra["uncontrolled"]``.

    Examples
    --------
    >>> from mrctl import records, structures
    >>> from mrctl.closed_loop import simulate
    >>> from mrctl.dampers import presets
    >>> r = simulate(structures.presets.three_story(), [presets.rd1005()], "passive-on",
    ...              records.bundled("el-centro").scaled(0.4), s_l=7.25, s_f=60.0)
    >>> bool(r.indices["J1"] < 1 and r.indices["J2"] < 1)
    True
    """
    s = settings_of(settings, keywords)
    s.validate()
    controller = resolve(controller, structure, dampers, s)
    run = run_args(structure, dampers, controller, excitation, s)
    names = state_names(structure.n_dof, list(dampers))
    if s.actuator == "ideal":
        names += story_state_names(structure)
    t0 = time.perf_counter()
    try:
        out = _core.simulate(run)
    except DivergenceError as e:
        raise named(e, names) from None
    return result(out, structure, time.perf_counter() - t0, s)

