"""``mrctl reproduce``: the reproduction report of the seed's studies."""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path

import click

# One BLAS thread for the report (set before numpy loads; an explicit setting wins): its
# matrices are small, and idle BLAS threads spin beside the simulation threads, which
# cost about 3 s of CPU of some 23 on 2 cores (benches/bench_reproduce.py). The worker
# process of Table 3.1's fits always had one; the report's numbers are the same.
if "numpy" not in sys.modules:
    for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(_var, "1")

from ..report import reproduce as run_report  # noqa: E402
from ..report import sections  # noqa: E402
from ._common import RuntimeFailure  # noqa: E402

__all__ = ["reproduce"]


@click.command()
@click.option("--out", "out_dir", required=True, metavar="DIR",
              type=click.Path(file_okay=False, path_type=Path),
              help="Output folder (created): report.md, report.html, report.json and "
                   "figures/*.png.")
@click.option("--only", multiple=True, metavar="ID",
              help="Run only this section (repeatable); ids: "
                   + ", ".join(s.id for s in sections()) + ".")
@click.option("--data", "data_dir", metavar="DIR", default=None, envvar="MRCTL_DATA",
              type=click.Path(file_okay=False, path_type=Path),
              help="The data folder of the real records and damper tests that are not "
                   "bundled, laid out as ../shared/data (ground_motions/reference, "
                   "mr_damper); default $MRCTL_DATA. Used by every real-data section "
                   "(Table 3.1's real test, the records table, Taft); without it those "
                   "rows say so.")
@click.option("--workers", type=click.IntRange(1, 64), default=None, metavar="N",
              help="Parallel workers (default 2, or 1 on one core): simulations on N "
                   "threads, Table 3.1's fits in a worker process. The numbers do not "
                   "depend on it.")
@click.option("--json", "as_json", is_flag=True,
              help="Print one JSON object: out, files, the status of every section "
                   "(computed, partial: some part needs what is not there yet, failed), "
                   "the runs made and wall_s.")
@click.option("--progress/--no-progress", default=True, show_default=True,
              help="Progress bar over the sections on stderr.")
def reproduce(out_dir: Path, only: tuple[str, ...], data_dir: Path | None,
              workers: int | None, as_json: bool, progress: bool) -> None:
    """Reproduce the seed's tables and figures on the bundled data.

    Writes DIR/report.md and DIR/report.html: Tables 3.1, 5.2, 6.1, 6.2, 7.1, 7.2,
    7.3 and the peak responses of Figs. 5.3-5.4 computed by mrctl beside the seed's
    own values, with PNG time histories, hysteresis loops, peak responses per floor
    and PSDs (Figs. 7.5, 7.6). Every row says whether it runs the seed's controller as
    the seed defines it, a stated reconstruction, or cannot be reproduced. A part that
    needs the data folder or a controller not registered says so. Exit status 1 if a
    section failed (the report is still written). Prints the wall and CPU time, and
    each section's wall time; the expensive fits are cached in DIR/.cache by their
    inputs and mrctl's code, so a second run into DIR reuses them (same numbers).

    \b
    Examples:
      mrctl reproduce --out out/report
      mrctl reproduce --out out/report --data ../shared/data
    """
    ids = [s.id for s in sections()]
    unknown = [i for i in only if i not in ids]
    if unknown:
        raise click.UsageError(f"--only {unknown[0]!r}: expected one of {', '.join(ids)}")
    if out_dir.exists() and not out_dir.is_dir():
        raise click.UsageError(f"--out {out_dir}: exists and is not a folder")
    if data_dir is not None and not data_dir.is_dir():
        raise click.UsageError(f"--data {data_dir}: not a folder (or MRCTL_DATA); the data "
                               "folder holds ground_motions/ and mr_damper/")
    n = len(only) if only else len(ids)
    try:
        if progress:
            with click.progressbar(length=n, label="sections",
                                   file=sys.stderr) as bar:
                result = run_report(out_dir, only or None,
                                    progress=lambda _id: bar.update(1), data=data_dir,
                                    workers=workers)
        else:
            result = run_report(out_dir, only or None, data=data_dir, workers=workers)
    except OSError as e:
        raise RuntimeFailure(f"cannot write the report under {out_dir}: "
                             f"{e.strerror or e}") from None
    if as_json:
        click.echo(json.dumps({"out": str(result.out), "files": result.files,
                               "status": result.status, "runs": result.runs,
                               "wall_s": result.wall_s, "cpu_s": result.cpu_s,
                               "section_wall_s": result.section_wall_s}))
    else:
        click.echo(f"wrote {out_dir / 'report.md'}, report.html, report.json and "
                   f"{len(result.files) - 3} figures in {result.wall_s:.1f} s, "
                   f"{result.cpu_s:.1f} s of CPU ({len(result.runs)} runs, "
                   f"{sum(r['steps'] for r in result.runs)} RK4 steps); per section (wall "
                   "s, sections overlap):")
        for s in sections():
            if s.id in result.status:
                took = result.section_wall_s.get(s.id, float("nan"))
                click.echo(f"  {s.id:<7} {result.status[s.id]:<10} {took:6.1f}  {s.title}")
    if result.failed:
        raise RuntimeFailure(f"section(s) {', '.join(result.failed)} failed; see "
                             f"{out_dir / 'report.md'}")
