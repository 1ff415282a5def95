"""Run IDA chunks through the batch layer: `mrctl.simulate_batch` on local Rust threads,
or one chunk a task on a Dask cluster, with diverging runs kept as results.

A chunk is plain data (`Chunk`): the structure, each damper as its class and parameters
(the compiled models do not pickle), the simulate settings, one controller (a name, built
once per chunk by `mrctl.controllers.make`, or a picklable controller object) and the runs
(record, factor). `simulate_batch` stops at the first case that fails; a run that diverges
(`DivergenceError`) is recorded as such (a collapse) and the rest of the chunk is run again
without it, so one diverging run costs one more pass over the chunk, not the study.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import controllers as _controllers
from ..closed_loop import Settings, simulate_batch
from ..exceptions import DivergenceError, MrctlError
from ..records import Record
from ..structures import Structure

__all__ = ["Chunk", "run_chunk", "controller_label"]


def controller_label(controller: Any) -> str:
    """The name of a controller (a name, or an object's ``name`` or class name)."""
    if isinstance(controller, str):
        return controller
    name = getattr(controller, "name", None)
    return str(name) if name else type(controller).__name__.lower()


@dataclass
class Chunk:
    """Runs of one controller, as plain data a Dask worker can rebuild.

    Attributes
    ----------
    structure : Structure
    dampers : list of (class, dict)
        Each damper's class and parameters (`Damper.params`).
    settings : dict
        Keywords of `mrctl.simulate` (``dt``, ``method``, ``substeps``, ``v_max``,
        ``s_l``, ``s_f`` ...).
    controller : str or controller object
    label : str
        The controller's name in the results.
    runs : list of (key, Record, factor, level)
    heights : ndarray
        Story heights (m), for drift ratios.
    """

    structure: Structure
    dampers: list[tuple[type, dict[str, Any]]]
    settings: dict[str, Any]
    controller: Any
    label: str
    runs: list[tuple[str, Record, float, float]] = field(default_factory=list)
    heights: Any = None


def _controller(chunk: Chunk, dampers: list[Any]) -> Any:
    c = chunk.controller
    if not isinstance(c, str):
        return c
    s = Settings().replace(**chunk.settings)  # the defaults of the settings not given
    context = {"s_l": s.s_l, "s_f": s.s_f, "dt": s.dt}
    return _controllers.make(c, chunk.structure, dampers, v_max=float(np.max(s.v_max)),
                             context=context)


def _row(chunk: Chunk, run: tuple[str, Record, float, float], res: dict[str, Any] | None,
         err: DivergenceError | None) -> dict[str, Any]:
    key, rec, factor, level = run
    h = np.asarray(chunk.heights, float)
    row: dict[str, Any] = {"key": key, "controller": chunk.label, "record": rec.name,
                           "level": float(level), "factor": float(factor)}
    n, nd = chunk.structure.n_dof, chunk.structure.n_dampers
    if res is None:
        row.update(status="diverged", t_diverged=float(getattr(err, "t", np.nan) or np.nan),
                   message=str(err), max_drift_ratio=np.inf, peak_acc=np.nan,
                   peak_force=np.nan)
        row.update({f"drift_ratio_{i + 1}": np.inf for i in range(n)})
        row.update({f"force_{j + 1}": np.nan for j in range(nd)})
        return row
    drift = np.asarray(res["peaks"]["drift"], float) / h
    force = np.asarray(res["peaks"]["force_physical"], float).ravel()
    row.update(status="ok", t_diverged=np.nan, message="",
               max_drift_ratio=float(np.max(drift)),
               peak_acc=float(np.max(res["peaks"]["acc"])),
               peak_force=float(np.max(force)) if force.size else 0.0)
    row.update({f"drift_ratio_{i + 1}": float(d) for i, d in enumerate(drift)})
    row.update({f"force_{j + 1}": float(f) for j, f in enumerate(force)})
    return row


def run_chunk(chunk: Chunk, threads: int = 1) -> list[dict[str, Any]]:
    """Run a chunk; one result row per run, in order (the Dask task).

    Rows hold ``key``, ``controller``, ``record``, ``level`` (IM, SI), ``factor``,
    ``status`` (``"ok"`` or ``"diverged"``), ``max_drift_ratio``, ``drift_ratio_i`` per
    story, ``peak_acc`` (m/s^2), ``peak_force`` and ``force_j`` (N, physical), and for a
    diverged run ``t_diverged`` (s) and the ``message``.
    """
    dampers = [cls(**params) for cls, params in chunk.dampers]
    ctl = _controller(chunk, dampers)
    settings = dict(chunk.settings, with_uncontrolled=False)
    cases = [dict(structure=chunk.structure, dampers=dampers, controller=ctl,
                  excitation=rec.scaled(factor), **settings)
             for _, rec, factor, _ in chunk.runs]
    out: list[dict[str, Any] | None] = [None] * len(cases)
    errors: dict[int, DivergenceError] = {}
    todo = list(range(len(cases)))
    while todo:
        try:
            res = simulate_batch([cases[i] for i in todo], threads=threads)
        except DivergenceError as e:
            i = todo[int(getattr(e, "case", 0) or 0)]
            errors[i] = e
            todo.remove(i)
            continue
        except MrctlError:
            raise
        for i, r in zip(todo, res):
            out[i] = r
        todo = []
    return [_row(chunk, run, out[i], errors.get(i)) for i, run in enumerate(chunk.runs)]


def run_chunks(chunks: Sequence[Chunk], *, threads: int = 1, client: Any = None,
               on_done: Any = None) -> None:
    """Run ``chunks`` locally (in order) or on ``client`` (as they finish), calling
    ``on_done(rows)`` with each chunk's rows."""
    if client is None:
        for ch in chunks:
            on_done(run_chunk(ch, threads))
        return
    from dask.distributed import as_completed

    futures = client.map(run_chunk, list(chunks), pure=False)
    for fut in as_completed(futures):
        on_done(fut.result())
