"""``mrctl records``: list the bundled ground motions, inspect or plot any record."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import click

from .. import records as _records
from ..records import Record
from ..records.text import load_text
from ._common import UNITS_CHOICE, FiniteFloat, RuntimeFailure, load_record, user_errors

__all__ = ["records", "record_info"]

_OPTIONS = {"units": "--units", "dt": "--dt-record", "column": "--column",
            "values_per_line": "--values-per-line"}


def record_info(rec: Record, source: str) -> dict[str, Any]:
    """Name, source, units of the source, dt (s), npts, duration (s), t0 (s), PGA (m/s2, g)."""
    return {"name": rec.name, "source": source, "units": rec.units, "dt": rec.dt,
            "npts": rec.npts, "duration": rec.duration, "t0": rec.t0, "pga_m_s2": rec.pga,
            "pga_g": rec.pga_g}


def _column(value: str | None) -> int | str | None:
    """``--column``: a 0-based index among the acceleration columns, or a header name."""
    if value is None:
        return None
    return int(value) if value.strip().isdigit() else value


def _record_argument(f):
    f = click.option("--values-per-line", type=click.IntRange(min=1), default=None,
                     metavar="N",
                     help="Read a series wrapped over lines of N values (older PEER "
                          "files without an NPTS/DT header, OpenSees Path files), row "
                          "by row; needs --dt-record and --units.")(f)
    f = click.option("--column", default=None, metavar="INDEX|NAME",
                     help="Acceleration column of a multi-column file: a 0-based index "
                          "among the acceleration columns or a header name (the API's "
                          "column=).")(f)
    f = click.option("--dt", "dt_deprecated", type=FiniteFloat(positive=True), default=None,
                     metavar="S", hidden=True,
                     help="Deprecated alias of --dt-record.")(f)
    f = click.option("--dt-record", "dt", type=FiniteFloat(positive=True), default=None,
                     metavar="S",
                     help="Sampling step of a record file (s); required when it has no "
                          "time column and is not AT2 (as in 'mrctl simulate').")(f)
    f = click.option("--units", type=UNITS_CHOICE, default=None, metavar="[g|m/s2|cm/s2]",
                     help="Units of a record file's values (gal = cm/s2); required when "
                          "the file does not state them.")(f)
    return click.argument("record_spec", metavar="NAME|PATH")(f)


def _load(spec: str, units: str | None, dt: float | None, dt_deprecated: float | None,
          column: str | None, values_per_line: int | None) -> tuple[Record, str]:
    """The record of ``spec`` with the options of `_record_argument`; ``--dt`` still
    works, with a deprecation warning on stderr."""
    options = dict(_OPTIONS)
    if dt_deprecated is not None:
        if dt is not None:
            raise click.UsageError("give --dt-record only (--dt is its deprecated alias)")
        click.echo("warning: --dt is deprecated in 'mrctl records'; use --dt-record",
                   err=True)
        dt, options["dt"] = dt_deprecated, "--dt"
    path = Path(spec)
    if column is None and values_per_line is None or not path.is_file():
        if (column is not None or values_per_line is not None) and not path.is_file():
            given = "--column" if column is not None else "--values-per-line"
            if not path.exists():
                load_record(spec, units, dt, options)  # the message of a bad name or path
            raise click.UsageError(f"{given} applies to record files, not to {spec!r}")
        return load_record(spec, units, dt, options)
    with user_errors(options):
        if values_per_line is not None:
            rec = load_text(path, units=units, dt=dt, values_per_line=values_per_line,
                            column=_column(column))
        else:
            rec = _records.load(path, units=units, dt=dt, column=_column(column))
    return rec, f"file {path}"


@click.group()
def records() -> None:
    """Ground-motion records: the bundled ones, and any file mrctl reads.

    A record is a bundled name (see 'mrctl records list') or a file: PEER AT2 (NGA or
    older), one- or two-column text, CSV. Values are stored in m/s2.
    """


@records.command("list")
@click.option("--json", "as_json", is_flag=True,
              help="Print a JSON array of the metadata (name, aliases, file, event, "
                   "station, component, format, units, dt in s, npts, pga_g, source, "
                   "licence) on stdout.")
def list_(as_json: bool) -> None:
    """List the bundled records with their metadata (provenance in
    mrctl/records/data/PROVENANCE.md)."""
    rows = _records.list_bundled()
    if as_json:
        click.echo(json.dumps(rows))
        return
    click.echo(f"{'name':<24} {'alias':<12} {'dt (s)':>7} {'npts':>6} {'PGA (g)':>8}  "
               "event, station, component")
    for r in rows:
        click.echo(f"{r['name']:<24} {', '.join(r['aliases']) or '-':<12} {r['dt']:>7g} "
                   f"{r['npts']:>6} {r['pga_g']:>8.3f}  {r['event']}, {r['station']}, "
                   f"{r['component']}")


@records.command()
@_record_argument
@click.option("--json", "as_json", is_flag=True,
              help="Print one JSON object on stdout: name, source, units (of the source), "
                   "dt (s), npts, duration (s), t0 (s), pga_m_s2, pga_g.")
def inspect(record_spec: str, units: str | None, dt: float | None, dt_deprecated: float | None,
            column: str | None, values_per_line: int | None, as_json: bool) -> None:
    """Show a record's name, step, length, duration, PGA and units."""
    rec, source = _load(record_spec, units, dt, dt_deprecated, column, values_per_line)
    info = record_info(rec, source)
    if as_json:
        click.echo(json.dumps(info))
        return
    click.echo("\n".join([
        f"name      {info['name']}",
        f"source    {source}",
        f"units     {info['units']} (values held in m/s2)",
        f"dt        {info['dt']:g} s",
        f"npts      {info['npts']}",
        f"duration  {info['duration']:g} s (from t0 = {info['t0']:g} s)",
        f"PGA       {info['pga_m_s2']:.6g} m/s2 = {info['pga_g']:.6g} g",
    ]))


@records.command()
@_record_argument
@click.option("--out", "out", required=True, type=click.Path(dir_okay=False, path_type=Path),
              metavar="FILE.png",
              help="Image to write (PNG, or any format matplotlib writes: .pdf, .svg, ...); "
                   "missing folders are created.")
@click.option("--scale", type=FiniteFloat(nonzero=True), default=1.0, show_default=True,
              help="Amplitude scale of the record.")
@click.option("--ground-motion", is_flag=True,
              help="Also draw the ground velocity and displacement (integrated with "
                   "baseline correction).")
def plot(record_spec: str, units: str | None, dt: float | None, dt_deprecated: float | None,
         column: str | None, values_per_line: int | None, out: Path, scale: float,
         ground_motion: bool) -> None:
    """Plot a record's acceleration (in g) against time to an image file."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rec, _ = _load(record_spec, units, dt, dt_deprecated, column, values_per_line)
    with user_errors({"factor": "--scale"}):
        rec = rec.scaled(scale)
    fmt = out.suffix.lstrip(".").lower()
    if fmt not in plt.figure().canvas.get_supported_filetypes():
        plt.close("all")
        raise click.UsageError(f"--out {out}: not an image format matplotlib writes "
                               "(use .png, .pdf, .svg, ...)")
    plt.close("all")
    with user_errors():
        ax = rec.plot(ground_motion=ground_motion)
    fig = (ax[0] if ground_motion else ax).figure
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(out, dpi=120)
    except OSError as exc:
        raise RuntimeFailure(f"cannot write {out}: {exc.strerror or exc}") from None
    finally:
        plt.close(fig)
    click.echo(f"wrote {out}")
