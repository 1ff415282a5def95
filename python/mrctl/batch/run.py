"""Run a study: locally through `mrctl.simulate_batch` (Rust, all cores) or on a Dask
cluster, with the same results for the same seed.

Every run is a deterministic function of the case and its `RunSpec` (the core's RK4
and seeded sensor noise do not depend on the thread or the process), so splitting the
runs into chunks, threads or Dask workers changes nothing: the local and the Dask
results are the same bits. On Dask each chunk travels as plain data (the validated
`Case` and its RunSpecs) and is built and run on the worker, one Rust thread per
task; record files named by a case must be readable by the workers at the same path.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any

from .. import simulate_batch
from .._validate import real
from ..cases import Case, build
from ..exceptions import ParameterError, SettingError
from ..io._values import plain
from .frame import to_dataframe
from .scheduler import check_address
from .sweep import RunSpec, Sweep, runs

if TYPE_CHECKING:
    import pandas as pd
    import xarray as xr

__all__ = ["StudyResult", "run_study", "run_chunk"]


@dataclass
class StudyResult:
    """The runs of a study and their results.

    Attributes
    ----------
    specs : list of RunSpec
        The runs, in order.
    results : list of dict
        `mrctl.simulate_batch` results (``indices``, ``peaks``, ``steps``), in run order.
    backend : str
        ``"local (N threads)"`` or ``"dask (SCHEDULER)"``.
    wall_s : float
        Wall-clock time of the runs (s).
    metadata : dict
        Plain values kept by `save`: the case's tables (``case``), its file
        (``case_path``) and the sweep (``sweep``).
    """

    specs: list[RunSpec]
    results: list[dict[str, Any]]
    backend: str
    wall_s: float
    metadata: dict[str, Any] = field(default_factory=dict)

    @property
    def runs_per_second(self) -> float:
        """Runs per wall-clock second."""
        return len(self.specs) / self.wall_s if self.wall_s > 0 else float("inf")

    def to_dataframe(self) -> pd.DataFrame:
        """One row per run (see `mrctl.batch.to_dataframe`)."""
        df = to_dataframe(self.specs, self.results)
        df.attrs["metadata"] = dict(self.metadata)
        return df

    def to_xarray(self) -> xr.Dataset:
        """The study as an `xarray.Dataset` over ``run`` (layout in `mrctl.io.study_file`)."""
        from ..io import study_to_xarray

        return study_to_xarray(self)

    def save(self, path: str | os.PathLike[str]) -> None:
        """Save to ``path`` (netCDF-4); `mrctl.load` reads it back (`mrctl.io`)."""
        from ..io import save

        save(self, path)


def _cases(case: Case, specs: Sequence[RunSpec]) -> list[dict[str, Any]]:
    own = case.data["excitation"].get("record") or case.data["excitation"].get("file")
    out = []
    for s in specs:
        args = build(case, controller=s.controller, record=None if s.record == own else s.record,
                     stiffness_factor=s.stiffness_factor, damping_factor=s.damping_factor)
        out.append(args.as_batch_case())
    return out


def run_chunk(case: Case, specs: Sequence[RunSpec], threads: int = 1) -> list[dict[str, Any]]:
    """Build and run ``specs`` of ``case`` with `mrctl.simulate_batch` (the Dask task)."""
    return simulate_batch(_cases(case, specs), threads=threads)


def _chunks(specs: Sequence[RunSpec], size: int) -> list[list[RunSpec]]:
    return [list(specs[i:i + size]) for i in range(0, len(specs), size)]


def run_study(case: Case, sweep: Sweep | None = None, *, client: Any = None,
              scheduler: str | None = None, threads: int | None = None,
              chunk_size: int | None = None,
              progress: Callable[[int], None] | None = None,
              connect_timeout: float = 10.0, security: Any = None) -> StudyResult:
    """Run the sweep ``sweep`` of ``case`` (default the case's ``[sweep]`` table).

    Parameters
    ----------
    case : mrctl.cases.Case
        The study's case (`mrctl.cases.load_case`).
    sweep : Sweep, optional
        Draws, records and controllers; default ``Sweep.from_case(case)``.
    client : dask.distributed.Client, optional
        Run on this Dask cluster.
    scheduler : str, optional
        Or the address of a Dask scheduler (``"tcp://host:8786"``, ``"tls://host:8786"``):
        a client is opened for the study and closed after it. The address is checked
        before any wait (`mrctl.batch.scheduler.check_address`). Results come back
        pickled: use only schedulers you trust.
    threads : int, optional
        Local Rust threads (default: all cores); ignored on Dask.
    chunk_size : int, optional
        Runs per task (Dask) or per progress step (local); default about 4 chunks
        per worker thread, at most 64 runs.
    progress : callable, optional
        Called with the number of runs just finished, as chunks complete.
    connect_timeout : float
        With ``scheduler``, seconds to wait for it (default 10).
    security : distributed.Security, optional
        With ``scheduler``, its TLS certificates (``tls://``;
        `mrctl.batch.scheduler.tls_security` makes one from files).

    Returns
    -------
    StudyResult
        Same ``results`` for the same case and sweep, whatever the backend.

    Examples
    --------
    >>> from mrctl.cases import load_shipped
    >>> from mrctl.batch import Sweep, run_study
    >>> case = load_shipped("three-story-monte-carlo").replace("excitation", duration=5.0)
    >>> study = run_study(case, Sweep.from_case(case, samples=2), threads=2)
    >>> study.to_dataframe().shape[0]
    6
    """
    if client is not None and scheduler is not None:
        raise ParameterError("give `client` or `scheduler`, not both", argument="scheduler")
    if scheduler is not None:
        check_address(scheduler)
        if scheduler.strip().startswith("tls://") and security is None:
            raise SettingError(f"argument `scheduler` = {scheduler!r}: a tls:// scheduler "
                               "needs `security` (mrctl.batch.scheduler.tls_security(ca_file, "
                               "cert))", argument="security")
        real("connect_timeout", connect_timeout, positive=True, error=SettingError)
    elif security is not None:
        raise ParameterError("argument `security` applies to a `scheduler` address",
                             argument="security")
    sweep = Sweep.from_case(case) if sweep is None else sweep
    specs = runs(case, sweep)
    meta = plain({"case": case.data, "case_path": case.path, "sweep": asdict(sweep)})
    if client is None and scheduler is None:
        if threads is not None and (isinstance(threads, bool) or int(threads) != threads
                                    or threads < 1):
            raise SettingError(f"argument `threads` = {threads!r}: must be an integer >= 1",
                               argument="threads")
        n = int(threads) if threads is not None else (os.cpu_count() or 1)
        size = chunk_size or min(64, max(n, -(-len(specs) // (4 * n))))
        t0 = time.perf_counter()
        results: list[dict[str, Any]] = []
        for ch in _chunks(specs, size):
            results += run_chunk(case, ch, threads=n)
            if progress is not None:
                progress(len(ch))
        return StudyResult(specs, results, f"local ({n} threads)", time.perf_counter() - t0,
                           meta)
    out = _run_dask(case, specs, client, scheduler, chunk_size, progress, connect_timeout,
                    security)
    out.metadata.update(meta)
    return out


def _run_dask(case: Case, specs: Sequence[RunSpec], client: Any, scheduler: str | None,
              chunk_size: int | None, progress: Callable[[int], None] | None, timeout: float,
              security: Any = None) -> StudyResult:
    try:
        from dask.distributed import Client, as_completed
    except ImportError:  # pragma: no cover - dask is a declared extra
        raise SettingError("Dask is not installed: pip install 'mrctl[dask]'",
                           argument="client") from None
    own = client is None
    if own:
        try:
            kw = {} if security is None else {"security": security}
            client = Client(scheduler, timeout=f"{float(timeout)}s", **kw)
        except (OSError, TimeoutError, ValueError) as e:
            raise SettingError(f"cannot reach the Dask scheduler {scheduler!r}: {e}",
                               argument="scheduler") from None
    try:
        workers = max(1, sum(client.nthreads().values()))
        size = chunk_size or min(64, max(1, -(-len(specs) // (4 * workers))))
        chunks = _chunks(specs, size)
        t0 = time.perf_counter()
        futures = client.map(run_chunk, [case] * len(chunks), chunks, pure=False)
        index = {f.key: i for i, f in enumerate(futures)}
        parts: list[list[dict[str, Any]] | None] = [None] * len(chunks)
        for fut in as_completed(futures):
            i = index[fut.key]
            parts[i] = fut.result()
            if progress is not None:
                progress(len(chunks[i]))
        wall = time.perf_counter() - t0
        results = [r for p in parts for r in (p or [])]
        addr = getattr(client.scheduler, "address", None) or scheduler or "client"
        return StudyResult(list(specs), results, f"dask ({addr}, {workers} worker threads)",
                           wall)
    finally:
        if own:
            client.close()
