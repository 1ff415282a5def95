"""`reproduce`: run every registered section and write ``report.md``, ``report.html``,
``report.json`` and ``figures/*.png`` under the output folder."""

from __future__ import annotations

import json
import os
import platform
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from .. import __version__, controllers
from ..exceptions import MrctlError, ParameterError
from .registry import Block, Context, Image, Missing, Section, Table, Text, sections
from .render import markdown, to_html

__all__ = ["ReportResult", "reproduce", "data_folder", "DATA_ENV"]

TITLE = "mrctl: reproduction of Zapateiro (2009)"

#: Environment variable naming the data folder (as ``--data``).
DATA_ENV = "MRCTL_DATA"

#: Thread-count variables of the BLAS libraries, set to 1 in the worker process.
_ONE_THREAD = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


@dataclass
class ReportResult:
    """What `reproduce` wrote and ran.

    Attributes
    ----------
    out : Path
        The output folder.
    files : list of str
        Files written, relative to ``out``.
    status : dict
        Section id -> ``"computed"``, ``"partial"`` (some parts need what is not
        there yet) or ``"failed: <error>"``.
    runs : list of dict
        Every simulation made (case, controller, record, scale, dt, steps, wall_s).
    wall_s : float
        Wall-clock time (s).
    cpu_s : float
        CPU time (user + system, s) of this process and its worker processes during the
        call (nan where the platform does not say): beside ``wall_s``, what the work
        cost on a machine shared with other jobs.
    section_wall_s : dict
        Section id -> its wall-clock time (s): from its start to its last block, the
        runs it waited for included (sections overlap: they do not add up to ``wall_s``).
    """

    out: Path
    files: list[str]
    status: dict[str, str]
    runs: list[dict]
    wall_s: float
    cpu_s: float = float("nan")
    section_wall_s: dict[str, float] = field(default_factory=dict)

    @property
    def failed(self) -> list[str]:
        """Ids of the sections that raised."""
        return [k for k, v in self.status.items() if v.startswith("failed")]


def _cpu_seconds() -> float:
    """User + system CPU seconds of this process and its waited-for children."""
    try:
        import resource
    except ImportError:  # not on this platform
        return float("nan")
    own, kids = (resource.getrusage(w) for w in (resource.RUSAGE_SELF,
                                                 resource.RUSAGE_CHILDREN))
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def _status(blocks: Sequence[Block]) -> str:
    return "partial" if any(isinstance(b, Missing) for b in blocks) else "computed"


def data_folder(data: str | os.PathLike[str] | None) -> Path | None:
    """The data folder: ``data``, else the ``MRCTL_DATA`` variable, else None.

    Raises
    ------
    ParameterError
        If the folder given does not exist.
    """
    if data is None:
        data = os.environ.get(DATA_ENV) or None
        if data is None:
            return None
    p = Path(data).expanduser()
    if not p.is_dir():
        raise ParameterError(f"argument `data` = {str(data)!r}: not a folder (the data "
                             "folder holds ground_motions/ and mr_damper/, laid out as "
                             "../shared/data)", argument="data")
    return p.resolve()


def _run_section(s: Section, ctx: Context) -> tuple[list[Block], str, float]:
    ts = time.perf_counter()
    try:
        blocks = s.fn(ctx)
        status = _status(blocks)
    except MrctlError as e:
        blocks = [Missing("this section", f"it failed: {type(e).__name__}: {e}")]
        status = f"failed: {type(e).__name__}: {e}"
    return blocks, status, time.perf_counter() - ts


def _in_process(sec_id: str, out: str, data: str | None, workers: int = 1):
    """A section run in a worker process: its blocks, status, time and run log (its
    threads: ``workers``)."""
    s = next(x for x in sections() if x.id == sec_id)
    ctx = Context(Path(out), data=None if data is None else Path(data), workers=workers)
    try:
        blocks, status, took = _run_section(s, ctx)
    finally:
        ctx.close()
    return blocks, status, took, ctx.log


def reproduce(out: str | os.PathLike[str], only: Sequence[str] | None = None,
              progress: Callable[[str], None] | None = None,
              data: str | os.PathLike[str] | None = None,
              workers: int | None = None) -> ReportResult:
    """Run the report's sections and write the report under ``out``.

    Parameters
    ----------
    out : path
        Output folder (created). Expensive fits are cached in ``out/.cache`` by a hash
        of their inputs: a second run into the same folder reuses them (same numbers).
    only : sequence of str, optional
        Section ids to run (default all, `mrctl.report.sections`).
    progress : callable, optional
        Called with each section id once it is done.
    data : path, optional
        The data folder of the real records and damper tests that are not bundled
        (laid out as ``../shared/data``: ``ground_motions/reference``, ``mr_damper``);
        default the ``MRCTL_DATA`` environment variable. Without it the sections that
        need it say which rows and the command to add them.
    workers : int, optional
        Parallel workers (default: 2, or 1 on a single core): the simulations run on
        that many threads, and the Python-bound sections (Table 3.1's fits) in a worker
        process beside the others. The numbers do not depend on it.

    Returns
    -------
    ReportResult
        A section that raises an mrctl error is reported as failed in the report
        (and in ``status``) and the others still run.

    Raises
    ------
    ParameterError
        ``data`` is not a folder.
    """
    t0, cpu0 = time.perf_counter(), _cpu_seconds()
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    data_dir = data_folder(data)
    n_workers = (min(2, os.cpu_count() or 1) if workers is None else max(1, int(workers)))
    ctx = Context(out, data=data_dir)
    secs = [s for s in sections() if only is None or s.id in only]
    results: dict[str, tuple[list[Block], str, float]] = {}
    futures = {}
    pool = None
    ctx.workers = n_workers
    if n_workers > 1 and any(s.process for s in secs):
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor

        # A fresh interpreter with one BLAS thread: the fits' small least-squares
        # problems only lose to BLAS threads spinning beside the simulations.
        pool = ProcessPoolExecutor(max_workers=1, mp_context=multiprocessing.get_context(
            "spawn"))
        saved = {k: os.environ.get(k) for k in _ONE_THREAD}
        os.environ.update({k: "1" for k in _ONE_THREAD})
        try:
            for s in secs:
                if s.process:
                    futures[s.id] = pool.submit(_in_process, s.id, str(out),
                                                None if data_dir is None else str(data_dir),
                                                n_workers)
        finally:
            for k, v in saved.items():
                if v is None:
                    os.environ.pop(k, None)
                else:
                    os.environ[k] = v
    try:
        runs = [r for s in secs if s.runs is not None and s.id not in futures
                for r in s.runs(ctx)]
        ctx.prefetch(runs)
        for s in secs:
            if s.id in futures:
                continue
            results[s.id] = _run_section(s, ctx)
            if progress is not None:
                progress(s.id)
        for sec_id, fut in futures.items():
            blocks, status, took, log = fut.result()
            results[sec_id] = (blocks, status, took)
            ctx.log.extend(log)
            if progress is not None:
                progress(sec_id)
    finally:
        ctx.close()
        if pool is not None:
            pool.shutdown()
    wall, cpu = time.perf_counter() - t0, _cpu_seconds() - cpu0
    ctx.log.sort(key=lambda r: (r["case"], r["controller"], r["record"], r.get("options", "")))
    status = {s.id: results[s.id][1] for s in secs}
    took = {s.id: results[s.id][2] for s in secs}
    rendered = [(s.id, s.title, [*results[s.id][0],
                                 Text(f"*Section computed in {took[s.id]:.1f} s.*")])
                for s in secs]
    steps = sum(r["steps"] for r in ctx.log)
    runs_rows = [[r["case"], r["controller"], r.get("options", ""), r["record"],
                  f"{r['scale']:g}", f"{r['dt']:g}", str(r["steps"]), f"{r['wall_s']:.2f}"]
                 for r in ctx.log]
    data_text = (f"Data folder: `{data_dir}`." if data_dir is not None else
                 "No data folder given: the rows that need the real data that is not "
                 "bundled say so (`--data DIR` or MRCTL_DATA).")
    preamble: list[Block] = [
        Text(f"Generated by `mrctl reproduce` (mrctl {__version__}, Python "
             f"{platform.python_version()}, {os.cpu_count()} cores, {n_workers} workers) in "
             f"{wall:.1f} s ({cpu:.1f} s of CPU): {len(ctx.log)} runs, {steps} loop steps. "
             f"{data_text} Every row "
             "beside the seed's values is labelled: *as the seed* (the seed's controller "
             "and data, in our simulation), *reconstruction* (a stated alternative "
             "reading, docs/seed-readings.md), *not reproducible* (with the reason), or "
             "*not in the seed* (baselines, mrctl's own designs). Controllers registered: "
             f"{', '.join(controllers.names())}. The list of runs is at the end."),
        Table(["section", "status", "time (s)"],
              [[f"{s.title}", status[s.id], f"{took[s.id]:.1f}"] for s in secs]),
    ]
    appendix: list[tuple[str, str, list[Block]]] = [("runs", "What ran", [
        Text("Every simulation (shipped case used as the template; controller, options and "
             "record as listed):"),
        Table(["case", "controller", "options", "record", "scale", "dt (s)", "steps",
               "wall (s)"], runs_rows)])]
    (out / "report.md").write_text(markdown(TITLE, preamble, rendered, appendix))
    (out / "report.html").write_text(to_html(TITLE, preamble, rendered, appendix))
    files = ["report.md", "report.html", "report.json"] + sorted(
        b.path for _, _, blocks in rendered for b in blocks if isinstance(b, Image))
    (out / "report.json").write_text(json.dumps(
        {"status": status, "section_wall_s": took, "runs": ctx.log, "wall_s": wall,
         "cpu_s": cpu,
         "files": files, "data": None if data_dir is None else str(data_dir),
         "workers": n_workers, "controllers": list(controllers.names())}, indent=2))
    return ReportResult(out, files, status, ctx.log, wall, cpu, took)
