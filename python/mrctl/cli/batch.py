"""``mrctl batch``: a Monte Carlo study of a case file, locally or on a Dask cluster."""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path
from typing import Any

import click

from .. import cases
from ..batch import Sweep, run_study, write_parquet
from ..batch.scheduler import check_address, tls_security
from ..cases.schema import SCHEMA
from ..exceptions import CaseFileError
from ._common import RuntimeFailure, user_errors

__all__ = ["batch", "load_case_arg"]

_SWEEP_KEYS = tuple(SCHEMA["sweep"])
_SUMMARY = ("J1", "J2", "J3", "J4", "J5", "J6")


def load_case_arg(spec: str) -> cases.Case:
    """A case file path, else a shipped case name (`mrctl.cases.names`)."""
    path = Path(spec)
    if path.suffix == ".toml" or path.exists() or "/" in spec:
        with user_errors():
            return cases.load_case(path)
    try:
        return cases.load_shipped(spec)
    except CaseFileError:
        raise click.UsageError(f"case {spec!r}: no such file and no shipped case of that name "
                               "(case files end in .toml; see 'mrctl batch --list')") from None


def _sweep_overrides(items: tuple[str, ...]) -> dict[str, Any]:
    from ..cases.load import _value

    out: dict[str, Any] = {}
    for item in items:
        key, sep, value = item.partition("=")
        key = key.strip()
        if not sep or key not in _SWEEP_KEYS:
            raise click.UsageError(f"--sweep {item!r}: expected KEY=VALUE with KEY one of "
                                   f"{', '.join(_SWEEP_KEYS)}")
        f = SCHEMA["sweep"][key]
        raw: Any = value.strip()
        if f.kind == "int":
            try:
                raw = int(raw)
            except ValueError:
                raise click.UsageError(f"--sweep {item!r}: {key} must be an integer") from None
        elif f.kind == "str-list":
            raw = [v.strip() for v in raw.split(",") if v.strip()]
        try:
            out[key] = _value("--sweep", key, f, raw)
        except CaseFileError as e:
            msg = str(e).split(": ", 2)[-1]
            raise click.UsageError(f"--sweep {item!r}: {msg}") from None
    return out


def _summary(df) -> list[dict[str, Any]]:
    rows = []
    for (rec, ctl), g in df.groupby(["record", "controller"], sort=False):
        row: dict[str, Any] = {"record": rec, "controller": ctl, "runs": int(len(g))}
        for j in _SUMMARY:
            if j in g:
                row[j] = {"mean": float(g[j].mean()), "std": float(g[j].std(ddof=1))
                          if len(g) > 1 else 0.0, "min": float(g[j].min()),
                          "max": float(g[j].max())}
        rows.append(row)
    return rows


def _table(out: dict[str, Any]) -> str:
    lines = [f"{out['case']}: {out['runs']} runs ({out['samples']} draws x "
             f"{len(out['records'])} records x {len(out['controllers'])} controllers; "
             f"+-{100 * out['stiffness']:g} % K, +-{100 * out['damping']:g} % C, seed "
             f"{out['seed']}) on {out['backend']} in {out['wall_s']:.2f} s "
             f"({out['runs_per_second']:.1f} runs/s)", "",
             f"  {'record':<14} {'controller':<22} {'J1':>13} {'J2':>13} {'J3 (cm)':>13} "
             f"{'J4 (m/s2)':>13} {'J5':>13} {'J6 (N)':>15}"]
    for r in out["summary"]:
        cells = []
        for j, k in zip(_SUMMARY, (1, 1, 100, 1, 1, 1)):
            s = r.get(j)
            cells.append(f"{k * s['mean']:.3g}+-{k * s['std']:.2g}" if s else "-")
        lines.append(f"  {r['record']:<14} {r['controller']:<22} " +
                     " ".join(f"{c:>13}" for c in cells[:5]) + f" {cells[5]:>15}")
    lines.append("")
    lines.append("  mean +- standard deviation over the draws")
    if out.get("out"):
        lines.append(f"  one row per run written to {out['out']}")
    return "\n".join(lines)


@click.command()
@click.argument("case", metavar="CASE", required=False)
@click.option("--sweep", "sweep_items", multiple=True, metavar="KEY=VALUE",
              help="Override a key of the case's [sweep] table: samples=N, seed=N, "
                   "stiffness='10 %', damping='10 %' (percent, unit required), "
                   "records=el-centro,northridge, controllers=passive-off,passive-on. "
                   "Repeat for several keys.")
@click.option("--scheduler", metavar="ADDRESS", default=None,
              help="Run on the Dask cluster of this scheduler (tcp://host:8786, or "
                   "tls://host:8786 with the --tls-* files); the workers need mrctl "
                   "installed, and results come back pickled: use only a scheduler you "
                   "trust. Default: locally, the Rust batch on all cores. Same results "
                   "either way for the same seed.")
@click.option("--tls-ca-file", default=None, metavar="FILE",
              help="CA certificate of a tls:// scheduler (with --tls-cert).")
@click.option("--tls-cert", default=None, metavar="FILE",
              help="Client certificate for a tls:// scheduler (PEM).")
@click.option("--tls-key", default=None, metavar="FILE",
              help="Client key, if not in the --tls-cert file.")
@click.option("--threads", type=click.IntRange(min=1), default=None,
              help="Local Rust threads (default: all cores).")
@click.option("--out", "out_path", type=click.Path(dir_okay=False, path_type=Path),
              default=None, metavar="FILE.parquet",
              help="Write one row per run (inputs, J1..J6, per-floor peaks, SI) to this "
                   "Parquet file.")
@click.option("--json", "as_json", is_flag=True,
              help="Print one JSON object: the study, backend, wall_s, runs_per_second "
                   "and per record and controller the mean, std, min, max of J1..J6 (SI: "
                   "J3 m, J4 m/s2, J6 N).")
@click.option("--progress/--no-progress", default=True, show_default=True,
              help="Progress bar on stderr.")
@click.option("--list", "list_cases", is_flag=True,
              help="List the shipped case names and exit.")
def batch(case: str | None, sweep_items: tuple[str, ...], scheduler: str | None,
          tls_ca_file: str | None, tls_cert: str | None, tls_key: str | None,
          threads: int | None, out_path: Path | None, as_json: bool, progress: bool,
          list_cases: bool) -> None:
    """Run the Monte Carlo study of CASE (a .toml case file or a shipped case name).

    Each draw scales K and C by factors uniform in [1 - p, 1 + p] (seeded); every draw
    runs under every record and every controller of the sweep.

    \b
    Example (the issue's study, 1,002 runs of the 3-story building):
      mrctl batch three-story-monte-carlo --out mc.parquet
      mrctl batch three-story-monte-carlo --sweep samples=20 --sweep 'stiffness=5 %'
    """
    if list_cases:
        click.echo("\n".join(cases.names()))
        return
    if case is None:
        raise click.UsageError("missing argument CASE (a .toml file or a shipped case name)")
    tls = (tls_ca_file, tls_cert, tls_key)
    with user_errors({"scheduler": "--scheduler", "security": "--tls-cert",
                      "tls_ca_file": "--tls-ca-file", "tls_cert": "--tls-cert",
                      "tls_key": "--tls-key"}):
        if scheduler is not None:
            check_address(scheduler)
        elif any(f is not None for f in tls):
            raise click.UsageError("--tls-ca-file, --tls-cert and --tls-key apply to a "
                                   "--scheduler tls://... address")
        security = tls_security(*tls)
        if scheduler is not None and scheduler.strip().startswith("tls://") \
                and security is None:
            raise click.UsageError(f"--scheduler {scheduler!r}: a tls:// scheduler needs "
                                   "--tls-ca-file and --tls-cert (--tls-key if separate)")
    c = load_case_arg(case)
    overrides = _sweep_overrides(sweep_items)
    extra = {} if security is None else {"security": security}
    with user_errors({"threads": "--threads", "scheduler": "--scheduler"}):
        sweep = Sweep.from_case(c, **overrides)
        n_runs = sweep.samples * len(sweep.records or (1,)) * len(sweep.controllers or (1,))
        if progress:
            with click.progressbar(length=n_runs, label="runs", file=sys.stderr) as bar:
                study = run_study(c, sweep, scheduler=scheduler, threads=threads,
                                  progress=bar.update, **extra)
        else:
            study = run_study(c, sweep, scheduler=scheduler, threads=threads, **extra)
    df = study.to_dataframe()
    if out_path is not None:
        try:
            write_parquet(df, out_path)
        except OSError as e:
            raise RuntimeFailure(f"cannot write {out_path}: {e.strerror or e}") from None
    specs = study.specs
    out: dict[str, Any]
    out = {"case": c.name, "path": c.path, "runs": len(specs), "samples": sweep.samples,
           "seed": sweep.seed, "stiffness": sweep.stiffness, "damping": sweep.damping,
           "records": sorted({s.record for s in specs}, key=[s.record for s in specs].index),
           "controllers": sorted({s.controller for s in specs},
                                 key=[s.controller for s in specs].index),
           "backend": study.backend, "wall_s": study.wall_s,
           "runs_per_second": study.runs_per_second, "summary": _summary(df),
           "out": str(out_path) if out_path else None}
    if as_json:
        bad = [r for r in out["summary"] for j in _SUMMARY
               if j in r and not all(math.isfinite(v) for v in r[j].values())]
        if bad:
            raise RuntimeFailure("a run gave a non-finite index")
        click.echo(json.dumps(out))
    else:
        click.echo(_table(out))
