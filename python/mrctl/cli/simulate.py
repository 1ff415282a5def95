"""``mrctl simulate``: one closed-loop run of a preset building under a record (4.12, 4.15)."""

from __future__ import annotations

import json
from typing import Any

import click

from .. import closed_loop, controllers, structures
from ..cases.build import STRUCTURE_DEFAULTS
from ..closed_loop import Settings
from ..dampers import presets as damper_presets
from ..exceptions import DivergenceError
from ._common import UNITS_CHOICE, FiniteFloat, RuntimeFailure, load_record, one_line, user_errors

__all__ = ["simulate", "STRUCTURE_DEFAULTS", "ACTUATORS"]

#: The settings' defaults (`mrctl.Settings`), the options' defaults below.
DEFAULTS = Settings()

#: Actuators: ``ideal`` is x_p = x_r1 / S_L; ``rtht`` the RTHT actuator of 4.23-4.35.
ACTUATORS = closed_loop.settings.ACTUATORS

_OPTIONS = {"units": "--units", "dt": "--dt-record", "factor": "--scale"}
_SIM_OPTIONS = {"dt": "--dt", "v_max": "--v-max", "s_l": "--s-l", "s_f": "--s-f",
                "method": "--method", "substeps": "--substeps"}

_UNITS = {"J1": "1", "J2": "1", "J3": "m", "J4": "m/s2", "J5": "1", "J6": "N",
          "peak_drift": "m", "peak_q": "m", "peak_qd": "m/s", "peak_acc": "m/s2",
          "peak_force": "N", "peak_force_physical": "N", "wall_s": "s", "dt": "s",
          "peak_ductility": "1", "hysteretic_energy": "J",
          "v_max": "V (A for current-driven dampers)"}

_INDEX_LABELS = {
    "J1": "peak floor acceleration / uncontrolled",
    "J2": "normed floor acceleration / uncontrolled",
    "J3": "peak 1st-floor drift (m)",
    "J4": "peak 1st-floor absolute acceleration (m/s2)",
    "J5": "peak damper force / building weight",
    "J6": "RMS physical damper force (N)",
}


def _dampers(structure: str, n: int, chosen: tuple[str, ...]) -> list[str]:
    names = list(chosen) if chosen else list(STRUCTURE_DEFAULTS[structure]["dampers"])
    if len(names) == 1:
        names *= n
    if len(names) != n:
        raise click.UsageError(
            f"--damper given {len(names)} times; the {structure} structure has {n} damper "
            f"location{'s' if n > 1 else ''}: give it once (every location) or once per "
            "location")
    return names


def _table(out: dict[str, Any], floors: tuple[str, ...]) -> str:
    rec = out["record"]
    lines = [
        f"{out['structure']}, {out['controller']}, dampers {', '.join(out['dampers'])} "
        f"(S_L = {out['s_l']:g}, S_F = {out['s_f']:g}, v_max = {out['v_max']:g}), "
        f"{out['actuator']} actuator{' with compensator' if out['compensator'] else ''}",
        f"record {rec['name']} x {rec['scale']:g} (PGA {rec['pga_m_s2']:.4g} m/s2), "
        f"{out.get('method', 'rk4')} at dt = {out['dt']:g} s"
        + (f" ({out['substeps']} substeps)" if out.get("substeps", 1) > 1 else ""),
        "",
    ]
    if "case" in out:
        lines.insert(0, f"case {out['case']} ({out['path']})")
    for key, label in _INDEX_LABELS.items():
        if key in out:
            lines.append(f"  {key}  {label:<46} {out[key]:.6g}")
    lines.append("  (J1-J6: the seed's Table 5.1, not the J1-J17 of the benchmark problems, "
                 "Ohtori et al. 2004)")
    lines += ["", f"  {'floor':<10} {'drift (cm)':>11} {'rel. disp. (cm)':>16} "
                  f"{'abs. acc. (m/s2)':>17}"]
    for name, d, q, a in zip(floors, out["peak_drift"], out["peak_q"], out["peak_acc"]):
        lines.append(f"  {name:<10} {100 * d:>11.4f} {100 * q:>16.4f} {a:>17.4f}")
    if "peak_ductility" in out:  # a yielding structure, per story
        lines += ["", f"  {'story':<10} {'ductility':>11} {'hyst. energy (J)':>16}"]
        for name, mu, e in zip(floors, out["peak_ductility"], out["hysteretic_energy"]):
            mu_s = "linear" if mu is None else f"{mu:.4f}"
            lines.append(f"  {name:<10} {mu_s:>11} {e:>16.6g}")
    lines += ["", f"  peak damper force (N): "
                  f"{', '.join(f'{f:.6g}' for f in out['peak_force_physical'])} physical, "
                  f"{', '.join(f'{f:.6g}' for f in out['peak_force'])} on the structure",
              f"  {out['steps']} steps in {out['wall_s']:.3f} s"]
    return "\n".join(lines)


#: Options a case file replaces (with --case only --controller, --record and --json apply).
_CASE_EXCLUSIVE = {"structure": "--structure", "units": "--units", "dt_record": "--dt-record",
                   "scale": "--scale", "dt": "--dt", "damper_names": "--damper",
                   "v_max": "--v-max", "s_l": "--s-l", "s_f": "--s-f",
                   "actuator": "--actuator", "compensator": "--compensator/--no-compensator",
                   "method": "--method", "substeps": "--substeps"}


def _from_case(spec: str, controller: str | None, record: str | None, given: list[str]
               ) -> tuple[dict[str, Any], tuple[str, ...]]:
    """Run the case ``spec`` (a .toml file or a shipped case name); ``controller`` and
    the bundled ``record`` override the case's. Returns the output dict and floor names."""
    from .. import cases
    from .batch import load_case_arg

    if given:
        raise click.UsageError(f"option {given[0]} cannot be combined with --case (the case "
                               "file sets it; only --controller, --record (a bundled "
                               "record) and --json apply)")
    case = load_case_arg(spec)
    with user_errors():
        args = cases.build(case, controller=controller, record=record)
    kw = args.kwargs
    with user_errors(_SIM_OPTIONS):
        try:
            result = args.run()
        except DivergenceError as exc:
            raise RuntimeFailure(f"{one_line(exc)}; in the case file, a smaller "
                                 "integration.dt, integration.substeps or integration.method "
                                 "= \"rosenbrock\" may help") from None
    d = case.data
    dm = d.get("dampers", {})
    names = dm.get("preset") or dm.get("model") or \
        list(cases.STRUCTURE_DEFAULTS.get(d["structure"].get("preset"), {}).get("dampers", ()))
    names = [names] * args.structure.n_dampers if isinstance(names, str) else list(names)
    if len(names) == 1:
        names *= args.structure.n_dampers
    rec = args.excitation
    out: dict[str, Any] = {
        "case": case.name, "path": case.path,
        "structure": d["structure"].get("preset", args.structure.name),
        "controller": controller or d["controller"]["name"], "dampers": names,
        "actuator": kw.get("actuator", "ideal"),
        "compensator": kw.get("actuator") == "rtht" and kw.get("compensator", True),
        "dt": kw.get("dt", DEFAULTS.dt), "method": kw.get("method", DEFAULTS.method),
        "substeps": kw.get("substeps", DEFAULTS.substeps), "v_max": kw["v_max"],
        "s_l": kw["s_l"],
        "s_f": kw["s_f"],
        "record": {"name": rec.name, "source": "bundled" if record or "record" in
                   d["excitation"] else d["excitation"]["file"],
                   "scale": d["excitation"].get("scale", 1.0), "dt": rec.dt, "npts": rec.npts,
                   "pga_m_s2": rec.pga},
        **result.summary(), "units": _UNITS,
    }
    return out, tuple(args.structure.floor_names or ())


@click.command()
@click.option("--case", "case_spec", default=None, metavar="FILE|NAME",
              help="Run a case file (TOML, see mrctl.cases.schema) or a shipped case "
                   "(mrctl.cases.names(), e.g. three-story-passive-on-el-centro) instead of "
                   "--structure/--record and the other options; --controller and --record "
                   "(a bundled record name) override the case's, --json applies.")
@click.option("--structure", default=None, metavar="NAME",
              type=click.Choice(sorted(structures.presets.PRESETS)),
              help="Preset building: three-story (RTHT test, 4.15-4.19) or six-story "
                   "(4.12-4.14). base-isolated is in absolute coordinates, which the "
                   "engine does not integrate, and is refused.")
@click.option("--controller", default=None, metavar="NAME",
              type=click.Choice(list(controllers.names())),
              help="Controller, designed for the structure with its documented defaults "
                   "(uncontrolled: no damper force; passive-off: 0 V; passive-on: --v-max; "
                   "see mrctl.controllers). J1 and J2 come from an uncontrolled run of the "
                   "same record.")
@click.option("--record", "record_spec", default=None, metavar="PATH|NAME",
              help="Ground acceleration: a record file (PEER AT2, one- or two-column text, "
                   "CSV) or a bundled record (see 'mrctl records list', e.g. el-centro).")
@click.option("--units", type=UNITS_CHOICE, default=None, metavar="[g|m/s2|cm/s2]",
              help="Units of a record file's values (gal = cm/s2); required when the file "
                   "does not state them.")
@click.option("--dt-record", type=FiniteFloat(positive=True), default=None, metavar="S",
              help="Sampling step of a record file (s); required when it has no time "
                   "column and is not AT2.")
@click.option("--scale", type=FiniteFloat(nonzero=True), default=1.0, show_default=True,
              help="Amplitude scale of the record (the seed's 3-story studies use 0.4).")
@click.option("--dt", type=FiniteFloat(positive=True), default=DEFAULTS.dt, show_default=True,
              metavar="S", help="RK4 step of the closed loop (s).")
@click.option("--damper", "damper_names", multiple=True, metavar="PRESET",
              type=click.Choice(sorted(damper_presets.PRESETS)),
              help="Damper preset, once for every damper location or once per location "
                   "(default: rd1005 for three-story, six-story twice for six-story).")
@click.option("--v-max", type=FiniteFloat(positive=True), default=DEFAULTS.v_max,
              show_default=True,
              help="Command saturation (V; A for current-driven dampers such as rd1097); "
                   "the passive-on command.")
@click.option("--s-l", type=FiniteFloat(positive=True), default=None,
              help="RTHT length scale S_L: the damper sees elongation / S_L (default 7.25 "
                   "for three-story, 4.3.4; 1 otherwise).")
@click.option("--s-f", type=FiniteFloat(positive=True), default=None,
              help="RTHT force scale S_F: the structure receives S_F times the damper "
                   "force (default 60 for three-story, 4.3.4; 1 otherwise).")
@click.option("--actuator", type=click.Choice(ACTUATORS), default=DEFAULTS.actuator,
              show_default=True,
              help="Actuator between the building and the damper: ideal (x_p = x_r1 / "
                   "S_L) or rtht (three-story only: the RTHT hydraulic actuator with "
                   "bumpless transfer, 4.23-4.29).")
@click.option("--compensator/--no-compensator", default=DEFAULTS.compensator,
              show_default=True,
              help="With --actuator rtht, pre-compensate the actuator command by the "
                   "feed-forward compensator (4.30-4.35).")
@click.option("--method", type=click.Choice(closed_loop.settings.METHODS),
              default=DEFAULTS.method, show_default=True,
              help="Integrator over each step --dt: rk4 (the seed's; with --substeps > 1 "
                   "each step is split), dopri5 (adaptive Dormand-Prince 5(4)), rosenbrock "
                   "(adaptive, L-stable: for stiff dampers such as six-story's) or "
                   "rosenbrock-fixed (--substeps steps).")
@click.option("--substeps", type=click.IntRange(1, 10**6), default=DEFAULTS.substeps,
              show_default=True,
              help="Fixed steps per --dt of rk4 and rosenbrock-fixed.")
@click.option("--json", "as_json", is_flag=True,
              help="Print one JSON object (SI units) on stdout: the inputs, J1..J6 (J3 in "
                   "m, J4 in m/s2, J6 in N), per-floor peaks peak_drift, peak_q (relative "
                   "displacement, m), peak_qd (m/s), peak_acc (absolute acceleration, m/s2), "
                   "per-damper peak_force and peak_force_physical (N), steps and wall_s.")
def simulate(case_spec: str | None, structure: str | None, controller: str | None,
             record_spec: str | None, units: str | None,
             dt_record: float | None, scale: float, dt: float, damper_names: tuple[str, ...],
             v_max: float, s_l: float | None, s_f: float | None, actuator: str,
             compensator: bool, method: str, substeps: int, as_json: bool) -> None:
    """Simulate a preset building with MR dampers under a ground motion (RK4, Rust).

    --structure, --controller and --record are required unless --case is given.

    \b
    Example (the seed's 3-story building, passive-on, El Centro x 0.4):
      mrctl simulate --structure three-story --controller passive-on \\
                     --record el-centro --scale 0.4 --json
      mrctl simulate --case three-story-passive-on-el-centro --json
    """
    if case_spec is not None:
        ctx = click.get_current_context()
        given = [opt for name, opt in _CASE_EXCLUSIVE.items()
                 if ctx.get_parameter_source(name) not in (
                     click.core.ParameterSource.DEFAULT, None)]
        case_out, floors = _from_case(case_spec, controller, record_spec, given)
        _emit(case_out, floors, as_json)
        return
    for value, opt in ((structure, "--structure"), (controller, "--controller"),
                       (record_spec, "--record")):
        if value is None:
            raise click.UsageError(f"Missing option '{opt}' (or give --case)")
    assert structure is not None and controller is not None and record_spec is not None
    building = structures.presets.get(structure)
    if building.coordinates != "relative":
        raise click.UsageError(
            f"--structure {structure} is in {building.coordinates} coordinates (4.1-4.8) and "
            "the closed-loop engine integrates relative ones (4.12, 4.15); use "
            f"{' or '.join(STRUCTURE_DEFAULTS)}")
    sim_kw: dict[str, Any] = {}
    if actuator != "ideal":
        if structure != "three-story":
            raise click.UsageError(
                f"--actuator {actuator} is the actuator of the three-story RTHT test (4.3); "
                f"use --actuator ideal with {structure}")
        sim_kw.update(actuator=actuator, compensator=compensator)
    defaults = STRUCTURE_DEFAULTS[structure]
    s_l = defaults["s_l"] if s_l is None else s_l
    s_f = defaults["s_f"] if s_f is None else s_f
    names = _dampers(structure, building.n_dampers, damper_names)
    rec, source = load_record(record_spec, units, dt_record, _OPTIONS)
    with user_errors(_OPTIONS):
        rec = rec.scaled(scale)
    with user_errors(_SIM_OPTIONS):
        try:
            result = closed_loop.simulate(building, [damper_presets.get(n) for n in names],
                                          controller, rec, dt=dt, v_max=v_max, s_l=s_l,
                                          s_f=s_f, method=method, substeps=substeps,
                                          **sim_kw)
        except DivergenceError as exc:
            raise RuntimeFailure(f"{one_line(exc)}; a smaller --dt, --substeps or "
                                 "--method rosenbrock may help (stiff damper models need "
                                 "it)") from None
    out: dict[str, Any] = {
        "structure": structure, "controller": controller, "dampers": names,
        "actuator": actuator, "compensator": actuator == "rtht" and compensator,
        "dt": dt, "method": method, "substeps": substeps, "v_max": v_max, "s_l": s_l,
        "s_f": s_f,
        "record": {"name": rec.name, "source": source, "scale": scale, "dt": rec.dt,
                   "npts": rec.npts, "pga_m_s2": rec.pga},
        **result.summary(), "units": _UNITS,
    }
    _emit(out, tuple(building.floor_names or ()), as_json)


def _emit(out: dict[str, Any], floors: tuple[str, ...], as_json: bool) -> None:
    if as_json:
        try:
            text = json.dumps(out, allow_nan=False)
        except ValueError:
            raise RuntimeFailure("the run gave a non-finite index or peak") from None
        click.echo(text)
    else:
        click.echo(_table(out, floors))
