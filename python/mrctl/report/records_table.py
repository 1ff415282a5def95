"""Report section: which record files the tables use, and how much the uncontrolled
3-story indices move with the component and the file (docs/seed-readings.md #30).

The seed names its records ("El Centro", "Loma Prieta", "Northridge") but neither the
component nor the file. The bundled defaults are PEER NGA files that may be
redistributed; the classic El Centro NS file (the README's 5.52 / 4.31 / 1.09 cm) and
the Northridge Sylmar 360 file sit in the data folder (``--data``) when given.
"""

from __future__ import annotations

import functools

from . import seed_values as seed
from .registry import Block, Context, Missing, Table, Text, register
from .studies import THREE_STORY_CASE

__all__ = ["BUNDLED_VARIANTS", "REFERENCE_VARIANTS"]

#: Seed record -> bundled files of the same event (components, older processings).
BUNDLED_VARIANTS = {
    "El Centro": ("el-centro-ns-nga", "el-centro-ew-nga", "el-centro-ns-peer-old",
                  "el-centro-ns-chopra"),
    "Loma Prieta": ("loma-prieta-cls000", "loma-prieta-cls090"),
    "Northridge": ("northridge-syl032",),
}

#: Seed record -> (file under the data folder, units, dt (s), label), not bundled.
REFERENCE_VARIANTS = {
    "El Centro": (("ground_motions", "reference", "elcentro1940_NS_classic_dt0.02_mps2.txt"),
                  "m/s2", 0.02, "classic El Centro NS (PGA 0.348 g)"),
    "Northridge": (("ground_motions", "reference", "northridge1994_sylmar_360_dt0.01_gal.txt"),
                   "cm/s2", 0.01, "Northridge Sylmar 360"),
}


def _record_name(label: str, name: str) -> str:
    """The tables' short name when ``name`` is the seed record's default (one cached run)."""
    from ..records import bundle

    short = seed.RECORDS[label]
    return short if bundle.ALIASES.get(short) == name else name


def _reference_tasks(ctx: Context) -> list[tuple]:
    out = []
    for parts, units, dt, what in REFERENCE_VARIANTS.values():
        path = ctx.data_file(*parts)
        if path is not None:
            out.append((("records-reference", str(path)),
                        functools.partial(_reference_runs, path, units, dt, what)))
    return out


def _runs(ctx: Context) -> list[tuple]:
    out = _reference_tasks(ctx)
    for label, names in BUNDLED_VARIANTS.items():
        for name in names:
            for c in ("uncontrolled", "passive-off", "passive-on"):
                out.append((THREE_STORY_CASE.format(rec=seed.RECORDS[label]), c,
                            _record_name(label, name), {}))
    return out


def _row(label: str, what: str, unc, off, on) -> list[str]:
    return [label, what, f"{100 * unc.indices['J3']:.2f}", f"{unc.indices['J4']:.2f}",
            f"{100 * off.indices['J3']:.2f}", f"{100 * on.indices['J3']:.2f}",
            f"{on.indices['J1']:.2f}", f"{on.indices['J2']:.2f}"]


def _reference_runs(path, units: str, dt: float, name: str):
    """Uncontrolled, passive-off and passive-on of the 3-story building under a file of
    the data folder, x 0.4 (the settings of the shipped three-story cases)."""
    from .. import records
    from ..cases import build, load_shipped

    rec = records.load(path, units=units, dt=dt, name=name).scaled(0.4)
    out = []
    for c in ("uncontrolled", "passive-off", "passive-on"):
        args = build(load_shipped(THREE_STORY_CASE.format(rec="el-centro")), controller=c)
        args.excitation = rec
        out.append(args.run())
    return out


@register("records", "Records: files, components, and how much the indices move with them",
          order=40, runs=_runs)
def _records(ctx: Context) -> list[Block]:
    from ..records import bundle

    header = ["seed's record", "file (component), x 0.4", "uncontrolled peak drift (cm)",
              "uncontrolled peak acc (m/s2)", "passive-off peak drift (cm)",
              "passive-on peak drift (cm)", "passive-on J1", "passive-on J2"]
    rows = []
    for label, names in BUNDLED_VARIANTS.items():
        case = THREE_STORY_CASE.format(rec=seed.RECORDS[label])
        for name in names:
            meta = bundle.BUNDLED[name]
            runs = [ctx.run(case, c, _record_name(label, name))[0] for c in
                    ("uncontrolled", "passive-off", "passive-on")]
            used = " **(the tables' record)**" if bundle.ALIASES.get(
                seed.RECORDS[label]) == name else ""
            rows.append(_row(label, f"`{name}` ({meta['component']}, PGA "
                                    f"{meta['pga_g']:.3f} g, bundled){used}", *runs))
    blocks: list[Block] = []
    missing = []
    for label, (parts, units, dt, what) in REFERENCE_VARIANTS.items():
        path = ctx.data_file(*parts)
        if path is None:
            missing.append(f"{what} (`{'/'.join(parts)}`)")
            continue
        runs = ctx.task(("records-reference", str(path)),
                        functools.partial(_reference_runs, path, units, dt, what))
        ctx.record_run({"case": "three-story (records table)", "controller":
                        "uncontrolled, passive-off, passive-on", "record": path.name,
                        "options": "", "scale": 0.4, "dt": runs[0].settings["dt"],
                        "steps": sum(r.steps for r in runs),
                        "wall_s": sum(r.wall_s for r in runs)})
        rows.append(_row(label, f"{what}: `{'/'.join(parts)}` (data folder)", *runs))
    blocks += [
        Text("Every table of this report names its record file and component. The seed "
             "names only the events; the uncontrolled and passive indices below show how "
             "much the choice of file moves them (3-story building, RTHT scales, x 0.4). "
             "The README's 5.52 / 4.31 / 1.09 cm (uncontrolled / passive-off / passive-on "
             "peak first-floor drift) come from the classic El Centro NS file of the data "
             "folder, not from the bundled `el-centro` (docs/seed-readings.md #30)."),
        Table(header, rows)]
    if missing:
        blocks.append(Missing(
            "the rows of the files not bundled: " + "; ".join(missing),
            "they are read from the data folder, which was not given; run "
            "`mrctl reproduce --out DIR --data ../shared/data` (or set MRCTL_DATA)"))
    return blocks
