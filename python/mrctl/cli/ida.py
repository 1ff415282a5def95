"""``mrctl ida``: incremental dynamic analysis of a case under a record set, fragility
curves and the design-level summary, locally or on a Dask cluster, resumable."""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path
from typing import Any

import click

from ._common import RuntimeFailure, user_errors
from .batch import load_case_arg

__all__ = ["ida"]


def _percent_list(text: str, option: str) -> list[float]:
    body, _, unit = text.strip().rpartition(" ")
    if unit != "%" or not body:
        raise click.UsageError(f"{option} {text!r}: give percentages with the unit, e.g. "
                               "'0.5,1.5,2.5,5 %'")
    try:
        return [float(v) / 100 for v in body.replace(" ", "").split(",") if v]
    except ValueError:
        raise click.UsageError(f"{option} {text!r}: expected numbers separated by commas "
                               "then '%'") from None


def _quantity(text: str | None, im, option: str, length: bool = False) -> float | None:
    from ..cases.schema import UNITS, parse_unit, split_quantity
    from ..risk.case import im_quantity

    if text is None:
        return None
    try:
        if length:
            parts = split_quantity(text)
            f = UNITS["length"].get(parse_unit(parts[1])) if parts and parts[1] else None
            if parts is None or f is None or not parts[0] > 0:
                raise ValueError(f"{option} {text!r}: a length > 0 with its unit (m, cm, "
                                 "mm, in)")
            return parts[0] * f
        return im_quantity(text, im, option)
    except ValueError as e:  # the message starts with the option (UnitsError, ...)
        raise click.UsageError(str(e)) from None


@click.command()
@click.argument("case", metavar="CASE")
@click.option("--records", "records_", metavar="SET", default=None,
              help="Record set: far-field (FEMA P695, 44 motions), near-field, "
                   "near-field-pulse, near-field-no-pulse, or a folder of AT2 files "
                   "(default: the case's [ida] records, else far-field).")
@click.option("--n-records", type=click.IntRange(min=1), default=None,
              help="Use the first N records of the set.")
@click.option("--im", default=None, metavar="IM",
              help="Intensity measure: sa-t1 (default), sa:<T> (T in s), pga, pgv.")
@click.option("--levels", default=None, metavar="LEVELS",
              help="IM levels with their unit: '0.1,0.2,0.4 g' or '0.05:1.0:0.05 g' "
                   "(start:stop:step); m/s for pgv. Increasing.")
@click.option("--hunt-fill", "hunt", default=None, metavar="FIRST,STEP,INCREMENT UNIT",
              help="Trace by hunt-and-fill instead of a grid, e.g. '0.1,0.1,0.05 g'.")
@click.option("--runs", type=click.IntRange(min=2), default=12, show_default=True,
              help="Runs per record and controller with --hunt-fill.")
@click.option("--controllers", default=None, metavar="A,B,...",
              help="Controller names (default: the case's [ida] controllers, else its "
                   "controller), e.g. uncontrolled,passive-off,passive-on,qft-clipped.")
@click.option("--story-height", default=None, metavar="LENGTH",
              help="Story height with its unit (e.g. '3 m'), for drift ratios.")
@click.option("--collapse-drift", default=None, metavar="PERCENT",
              help="Collapse drift ratio, e.g. '10 %' (default 10 %); divergence is "
                   "collapse too.")
@click.option("--limit-states", default=None, metavar="PERCENTS",
              help="Drift limit states, increasing, e.g. '0.5,1.5,2.5,5 %'.")
@click.option("--design-level", default=None, metavar="IM",
              help="Design (MCE) level with its unit, e.g. '0.4 g': the summary and the "
                   "collapse margin ratio.")
@click.option("--bootstrap", type=click.IntRange(min=0), default=None,
              help="Bootstrap resamples of the records for the bands (default 200).")
@click.option("--store", type=click.Path(file_okay=False, path_type=Path), default=None,
              help="Folder of the finished runs (Parquet): a stopped study resumes there.")
@click.option("--out", "out_dir", type=click.Path(file_okay=False, path_type=Path),
              default=None, help="Write report.md, summary.csv, runs.parquet and the "
                                 "figures here.")
@click.option("--threads", type=click.IntRange(min=1), default=None,
              help="Local Rust threads (default: all cores).")
@click.option("--scheduler", metavar="ADDRESS", default=None,
              help="Run on the Dask cluster of this scheduler (tcp://host:8786); results "
                   "come back pickled: use only a scheduler you trust.")
@click.option("--json", "as_json", is_flag=True, help="Print the summary as JSON (SI).")
@click.option("--progress/--no-progress", default=True, show_default=True,
              help="Progress bar on stderr.")
def ida(case: str, records_: str | None, n_records: int | None, im: str | None,
        levels: str | None, hunt: str | None, runs: int, controllers: str | None,
        story_height: str | None, collapse_drift: str | None, limit_states: str | None,
        design_level: str | None, bootstrap: int | None, store: Path | None,
        out_dir: Path | None, threads: int | None, scheduler: str | None, as_json: bool,
        progress: bool) -> None:
    """Incremental dynamic analysis of CASE (a .toml case file or a shipped case name):
    the case's structure, dampers and integration settings under a record set scaled to
    each level, for each controller; then lognormal fragilities of the drift limit
    states and, with --design-level, the median drift and the probability of exceeding
    each limit there, per controller, with bootstrap bands.

    \b
    Example (the linear 6-story building, 0.3 m stories assumed):
      mrctl ida six-story-passive-on-el-centro --records far-field --n-records 8 \\
        --im sa-t1 --levels '0.1:0.8:0.1 g' --story-height '0.3 m' \\
        --controllers uncontrolled,passive-off,passive-on,qft-clipped \\
        --design-level '0.4 g' --out ida-report
    """
    import numpy as np

    from ..records import record_set
    from ..risk import HuntFill, intensity_measure, risk_report
    from ..risk.case import case_model, ida_spec, im_levels

    if scheduler is not None:
        from ..batch.scheduler import check_address

        with user_errors({"scheduler": "--scheduler"}):
            check_address(scheduler)  # before the design and the 10 s connection wait
        if scheduler.strip().startswith("tls://"):  # ida has no --tls-* options
            raise click.UsageError(f"--scheduler {scheduler!r}: mrctl ida connects over "
                                   "tcp:// only; for TLS use mrctl batch --tls-*, or the "
                                   "Python API (mrctl.risk.ida with a dask Client)")
    c = load_case_arg(case)
    with user_errors({"store": "--store", "threads": "--threads", "im": "--im",
                      "levels": "--levels", "limit_states": "--limit-states",
                      "story_heights": "--story-height", "design_level": "--design-level",
                      "records": "--records"}):
        structure, dampers, settings = case_model(c)
        spec = ida_spec(c, structure)
        measure = intensity_measure(im or spec.im, structure)
        if levels is not None:
            try:
                spec.levels = im_levels(levels, measure, "--levels")
            except ValueError as e:  # UnitsError, ParameterError, SizeLimitError
                raise click.UsageError(str(e)) from None
        if hunt is not None:
            body, _, unit = hunt.strip().rpartition(" ")
            try:
                first, step, inc = (float(v) for v in body.split(","))
            except ValueError:
                raise click.UsageError(f"--hunt-fill {hunt!r}: expected FIRST,STEP,INCREMENT "
                                       "UNIT, e.g. '0.1,0.1,0.05 g'") from None
            one = _quantity(f"1 {unit}", measure, "--hunt-fill")
            assert one is not None  # "1 UNIT" is a quantity
            spec.hunt_fill = HuntFill(first * one, step * one, inc * one, runs=runs)
            spec.levels = None
        if spec.levels is None and spec.hunt_fill is None:
            raise click.UsageError("give --levels or --hunt-fill (or [ida] levels in the "
                                   "case file)")
        ctls = [v.strip() for v in controllers.split(",") if v.strip()] if controllers \
            else spec.controllers
        heights = _quantity(story_height, measure, "--story-height", length=True)
        heights = heights if heights is not None else spec.story_heights
        if collapse_drift is not None:
            spec.collapse_drift = _percent_list(collapse_drift, "--collapse-drift")[0]
        limits = _percent_list(limit_states, "--limit-states") if limit_states \
            else list(spec.limit_states)
        design = _quantity(design_level, measure, "--design-level") \
            if design_level else spec.design_level
        recs = record_set(records_ or spec.records)
        k = n_records or spec.n_records
        if k is not None:
            recs = recs.subset(n=k)
        store_dir = store or spec.store
        n_runs = len(ctls) * len(recs) * (len(spec.levels) if spec.levels is not None
                                          else spec.hunt_fill.runs if spec.hunt_fill else 0)
        kw: dict[str, Any] = dict(im=measure, story_heights=heights,
                                  collapse_drift=spec.collapse_drift, settings=settings,
                                  store=store_dir, threads=threads)
        client = None
        if scheduler is not None:
            try:
                from dask.distributed import Client
                client = Client(scheduler, timeout="10s")
            except (OSError, TimeoutError, ValueError, ImportError) as e:
                raise click.UsageError(f"--scheduler {scheduler!r}: cannot connect: {e}") from None
            kw["client"] = client
        try:
            bar = click.progressbar(length=n_runs, label="runs", file=sys.stderr) \
                if progress else None
            if bar is not None:
                bar.__enter__()
                kw["progress"] = bar.update
            try:
                from ..risk import fragility
                from ..risk import ida as run_ida
                if spec.hunt_fill is not None or design is None:
                    result = run_ida(structure, dampers, ctls, recs, levels=spec.levels,
                                     hunt_fill=spec.hunt_fill, **kw)
                    frag = fragility(result, limits, bootstrap=spec.bootstrap
                                     if bootstrap is None else bootstrap)
                    report = None
                else:
                    report = risk_report(structure, dampers, ctls, recs, levels=spec.levels,
                                         design_level=design, limit_states=limits,
                                         bootstrap=spec.bootstrap if bootstrap is None
                                         else bootstrap, figures=out_dir is not None, **kw)
                    result, frag = report.result, report.fragility
            finally:
                if bar is not None:
                    bar.__exit__(None, None, None)
        finally:
            if client is not None:
                client.close()
    out: dict[str, Any] = {
        "case": c.name, "records": recs.name, "n_records": len(recs), "im": measure.name,
        "im_label": measure.label, "controllers": ctls, "runs": int(len(result.frame)),
        "executed": result.executed, "method": result.method,
        "collapse_drift": result.collapse_drift,
        "fragility": frag.table.replace([np.inf], None).to_dict("records")}
    if report is not None:
        out["design_level"] = design
        out["summary"] = report.summary.replace([np.inf], None).to_dict("records")
        if out_dir is not None:
            try:
                report.save(out_dir)
            except OSError as e:
                raise RuntimeFailure(f"cannot write {out_dir}: {e.strerror or e}") from None
    elif out_dir is not None:
        try:
            out_dir.mkdir(parents=True, exist_ok=True)
            result.frame.to_parquet(out_dir / "runs.parquet", index=False)
            frag.table.to_csv(out_dir / "fragility.csv", index=False)
        except OSError as e:
            raise RuntimeFailure(f"cannot write {out_dir}: {e.strerror or e}") from None
    if as_json:
        click.echo(json.dumps(out, default=lambda v: None if isinstance(v, float) and
                              not math.isfinite(v) else str(v)))
        return
    s = measure.scale
    click.echo(f"{c.name}: IDA of {len(recs)} records ({recs.name}) x {len(ctls)} "
               f"controllers, {result.method} levels: {len(result.frame)} runs "
               f"({result.executed} run now); IM {measure.label}")
    click.echo("")
    click.echo(f"  {'controller':<22} {'limit':>7} {'median':>10} {'beta':>6} "
               f"{'90 % band of the median':>26}")
    for r in frag.table.to_dict("records"):
        med = r["theta"] / s
        click.echo(f"  {r['controller']:<22} {100 * r['limit']:>6.3g}% {med:>10.4g} "
                   f"{r['beta']:>6.3g} {r['theta_lo'] / s:>12.4g} - {r['theta_hi'] / s:<12.4g}")
    if report is not None:
        click.echo("")
        click.echo(report.markdown())
    if out_dir is not None:
        click.echo(f"  written to {out_dir}")

