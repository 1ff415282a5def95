"""`build`: a validated `Case` -> the arguments of `mrctl.simulate`."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import controllers, devices, records, structures
from ..closed_loop import Settings, SimulationResult
from ..dampers import Damper
from ..dampers import presets as damper_presets
from ..exceptions import CaseFileError, MrctlError
from ..records import Record
from ..structures import Structure
from .load import Case

__all__ = ["SimulationArgs", "build", "build_structure", "build_record", "STRUCTURE_DEFAULTS",
           "DEVICE_PRESETS"]

#: Default dampers (one preset per damper location) and RTHT scales of each preset.
STRUCTURE_DEFAULTS: dict[str, dict[str, Any]] = {
    # 4.3.4: RD-1005 at the first floor, S_L = 7.25 (length), S_F = 60 (force).
    "three-story": dict(dampers=("rd1005",), s_l=7.25, s_f=60.0),
    # 4.2: two shear-mode dampers (4.9-4.11) at floors 1 and 2, unscaled.
    "six-story": dict(dampers=("six-story", "six-story"), s_l=1.0, s_f=1.0),
    # The same building with yielding stories (structures.presets.six_story_yielding).
    "six-story-yielding": dict(dampers=("six-story", "six-story"), s_l=1.0, s_f=1.0),
    # 4.1-4.11: the MR damper between the ground and the base, unscaled.
    "base-isolated": dict(dampers=("base-isolated",), s_l=1.0, s_f=1.0),
}

#: Keys of ``[structure]`` for ``six-story-yielding`` -> its keyword arguments.
_YIELDING = {"story_model": "model", "yield_fraction": "fraction", "hardening": "b",
             "story_height": "story_height"}

#: Devices a case names beside the damper presets (`mrctl.dampers.presets`).
DEVICE_PRESETS: dict[str, Any] = {
    # 4.3 with the regularization v_s = 1e-3 m/s (mrctl.dampers.presets.base_isolator).
    "base-isolator": damper_presets.base_isolator,
    "ideal-actuator": devices.IdealActuator,
}


@dataclass
class SimulationArgs:
    """``mrctl.simulate(structure, dampers, controller, excitation, settings)``;
    ``kwargs`` holds the settings the case sets (`mrctl.Settings` names)."""

    structure: Structure
    dampers: list[Damper]
    controller: Any
    excitation: Record
    kwargs: dict[str, Any] = field(default_factory=dict)

    @property
    def settings(self) -> Settings:
        """The run's settings: the defaults of `mrctl.Settings` with the case's."""
        return Settings(**self.kwargs)

    def as_batch_case(self) -> dict[str, Any]:
        """One case of `mrctl.simulate_batch`."""
        return dict(structure=self.structure, dampers=self.dampers, controller=self.controller,
                    excitation=self.excitation, settings=self.settings)

    def run(self) -> SimulationResult:
        """Run `mrctl.simulate` on these arguments."""
        from ..closed_loop import simulate
        return simulate(self.structure, self.dampers, self.controller, self.excitation,
                        self.settings)


def _err(case: Case, key: str, msg: str) -> CaseFileError:
    return CaseFileError(f"case file {case.path}: key `{key}`: {msg}", argument=key, key=key,
                         path=case.path)


def build_structure(case: Case, stiffness_factor: float = 1.0,
                    damping_factor: float = 1.0) -> Structure:
    """The case's structure, its ``K`` and ``C`` scaled by the factors (Monte Carlo)."""
    s = case.data["structure"]
    try:
        if "preset" in s:
            if s["preset"] == "base-isolated":  # the engine's relative coordinates (4.12)
                base = structures.presets.base_isolated(
                    "relative", dampers=[tuple(p) for p in s.get("dampers", [(0, 1)])])
            elif s["preset"] == "six-story-yielding":
                kw = {k: s[key] for key, k in _YIELDING.items() if key in s}
                if "dampers" in s:
                    kw["dampers"] = [tuple(p) for p in s["dampers"]]
                base = structures.presets.six_story_yielding(**kw)
            elif "dampers" in s:
                base = structures.presets.PRESETS[s["preset"]](
                    dampers=[tuple(p) for p in s["dampers"]])
            else:
                base = structures.presets.get(s["preset"])
            if stiffness_factor == 1.0 and damping_factor == 1.0:
                return base
            scaled = structures.from_matrices(
                base.M, damping_factor * base.C, stiffness_factor * base.K,
                dampers=base.dampers, L_s=base.L_s, coordinates=base.coordinates,
                floor_names=base.floor_names, name=base.name)
            if base.is_yielding:
                # A draw scales each story's whole stiffness, its spring's with it.
                springs = [None if st is None else dataclasses.replace(
                    st, k0=stiffness_factor * st.k0) for st in base.stories or ()]
                scaled = scaled.with_stories(springs or None, p_delta=base.p_delta)
            return scaled
        return structures.from_matrices(
            np.asarray(s["M"]), damping_factor * np.asarray(s["C"]),
            stiffness_factor * np.asarray(s["K"]), dampers=[tuple(p) for p in s["dampers"]],
            floor_names=s.get("floor_names"), name=s.get("name", case.name))
    except MrctlError as e:
        key = f"structure.{getattr(e, 'argument', None) or 'preset'}"
        raise _err(case, key, str(e)) from None


def build_record(case: Case, record: str | None = None) -> Record:
    """The case's excitation (or the bundled ``record`` instead), scaled and cut."""
    e = case.data["excitation"]
    try:
        if record is not None:
            rec = records.bundled(record)
        elif "record" in e:
            rec = records.bundled(e["record"])
        else:
            rec = records.load(e["file"], units=e.get("units"), dt=e.get("dt"))
    except FileNotFoundError:
        raise _err(case, "excitation.file", f"record file not found: {e['file']}") from None
    except MrctlError as err:
        key = "excitation.record" if record is not None or "record" in e else "excitation.file"
        raise _err(case, key, str(err)) from None
    if "scale" in e:
        rec = rec.scaled(e["scale"])
    if "duration" in e:
        n = int(round(e["duration"] / rec.dt)) + 1
        if n < rec.npts:
            rec = Record(rec.acc[:n], dt=rec.dt, units="m/s2", name=rec.name,
                         provenance=f"{rec.provenance}\nfirst {e['duration']:g} s")
    if e.get("ground_motion") == "baseline":
        g = rec.ground_motion()
        rec = Record(g.acceleration, dt=rec.dt, units="m/s2",
                     name=f"{rec.name} (baseline-corrected)",
                     provenance=f"{rec.provenance}\nbaseline-corrected")
    return rec


def _damper_model(case: Case, model: str, parameters: dict[str, float]) -> Damper:
    """``mrctl.dampers.<model>(**parameters)``, errors naming the case's keys."""
    from .. import dampers as damper_classes

    cls = getattr(damper_classes, model, None)
    if not (isinstance(cls, type) and issubclass(cls, Damper) and cls is not Damper):
        known = sorted(n for n in damper_classes.__all__
                       if isinstance(getattr(damper_classes, n), type)
                       and issubclass(getattr(damper_classes, n), Damper)
                       and getattr(damper_classes, n) is not Damper)
        raise _err(case, "dampers.model", f"{model!r} is not a damper class of mrctl.dampers "
                                          f"({', '.join(known)})")
    try:
        return cls(**parameters)
    except TypeError as e:
        raise _err(case, "dampers.parameters", f"{model}: {e}") from None
    except MrctlError as e:
        arg = getattr(e, "argument", None)
        raise _err(case, f"dampers.parameters{'.' + arg if arg else ''}", str(e)) from None


def build(case: Case, *, controller: str | None = None, record: str | None = None,
          stiffness_factor: float = 1.0, damping_factor: float = 1.0) -> SimulationArgs:
    """The arguments of `mrctl.simulate` for ``case``.

    Parameters
    ----------
    case : Case
        A validated case (`load_case`).
    controller, record : str, optional
        Override the case's controller name / use this bundled record instead (sweeps).
    stiffness_factor, damping_factor : float
        Scale the simulated structure's ``K`` and ``C`` (Monte Carlo draws); the
        controller is designed for the nominal structure, as a robustness study needs.

    Returns
    -------
    SimulationArgs

    Raises
    ------
    mrctl.exceptions.CaseFileError
        A value the case file accepted but the model refuses (unknown preset, wrong
        number of dampers, a controller option), naming the key and the file.

    Examples
    --------
    >>> from mrctl.cases import build, load_case, shipped
    >>> args = build(load_case(shipped("three-story-passive-on-el-centro")))
    >>> args.kwargs["s_l"], args.kwargs["s_f"], args.excitation.name
    (7.25, 60.0, 'el-centro-ns-nga')
    """
    d = case.data
    st = build_structure(case, stiffness_factor, damping_factor)
    nominal = st if stiffness_factor == damping_factor == 1.0 else build_structure(case)
    preset = d["structure"].get("preset")
    defaults = STRUCTURE_DEFAULTS.get(preset, dict(dampers=(), s_l=1.0, s_f=1.0))
    dm = d.get("dampers", {})
    names = dm.get("preset", list(defaults["dampers"]))
    names = [names] if isinstance(names, str) else list(names)
    if len(names) == 1:
        names = names * st.n_dampers
    if len(names) != st.n_dampers:
        raise _err(case, "dampers.preset", f"{len(names)} presets for {st.n_dampers} damper "
                                           "locations: give one, or one per location")
    if "model" in dm:
        dampers = [_damper_model(case, dm["model"], dm["parameters"])
                   for _ in range(st.n_dampers)]
    else:
        try:
            dampers = [DEVICE_PRESETS[n]() if n in DEVICE_PRESETS else damper_presets.get(n)
                       for n in names]
        except MrctlError as e:
            raise _err(case, "dampers.preset", f"{e} (or a device: "
                       f"{', '.join(DEVICE_PRESETS)})") from None
    v_max = dm.get("v_max", Settings().v_max)
    c = d["controller"]
    name = controller or c["name"]
    # The run's RTHT scales and step, as mrctl.simulate passes them (factories that
    # take them: f_max of the modified clipped laws in applied N, QFT periods).
    context = {"s_l": dm.get("s_l", defaults["s_l"]), "s_f": dm.get("s_f", defaults["s_f"]),
               **({"dt": d["integration"]["dt"]} if "dt" in d.get("integration", {}) else {})}
    try:
        ctl = controllers.make(name, nominal, dampers, v_max=v_max, period=c.get("period"),
                               context=context, **c.get("options", {}))
    except MrctlError as e:
        key = "controller.name" if getattr(e, "argument", None) == "controller" \
            else "controller.options"
        raise _err(case, key, str(e)) from None
    kwargs: dict[str, Any] = dict(v_max=v_max, s_l=dm.get("s_l", defaults["s_l"]),
                                  s_f=dm.get("s_f", defaults["s_f"]))
    integ = d.get("integration", {})
    for k in ("dt", "decimate", "actuator", "compensator", "with_uncontrolled", "method",
              "substeps", "rtol", "atol", "h_max"):
        if k in integ:
            kwargs[k] = integ[k]
    if d["excitation"].get("ground_motion") == "baseline":
        kwargs["ground_motion"] = "baseline"
    sens = d.get("sensors", {})
    for k in ("noise", "quantization", "seed"):
        if k in sens:
            kwargs[k] = sens[k]
    if "delay_samples" in sens:
        kwargs["delay"] = {"samples": sens["delay_samples"]}
    if "delay_steps" in sens:
        kwargs["delay"] = {"steps": sens["delay_steps"]}
    if d.get("failures"):
        fails: dict[int, dict[str, Any]] = {}
        for f in d["failures"]:
            fails[f["damper"]] = {k: f[k] for k in ("mode", "t_f", "v") if k in f}
        kwargs["failures"] = fails
    return SimulationArgs(st, dampers, ctl, build_record(case, record), kwargs)
