"""`ida`: incremental dynamic analysis (Vamvatsikos & Cornell 2002) of a structure with
dampers under a record set, for several controllers at once, on a fixed grid of intensity
levels or by hunt-and-fill, through the batch layer, resumable.

Each run scales a record to an intensity level (``factor = level / IM(record)``) and keeps
the peak interstory drift ratio per story, the peak floor acceleration and the peak damper
forces; a run collapses when its largest drift ratio reaches ``collapse_drift`` or it
diverges (`DivergenceError`: the state became non-finite).
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Generator, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from ..dampers import Damper
from ..exceptions import ParameterError, SettingError, ShapeError
from ..records import Record
from ..structures import Structure
from .hunt_fill import HuntFill
from .measures import IntensityMeasure, intensity_measure
from .result import IdaResult
from .runner import Chunk, controller_label, run_chunks
from .store import RunStore, run_key

if TYPE_CHECKING:
    import pandas as pd

__all__ = ["ida", "check_levels"]

#: Default collapse criterion: 10 % peak interstory drift ratio (a common "numerical
#: collapse" limit of IDA studies, Vamvatsikos & Cornell 2002 sec. 4).
COLLAPSE_DRIFT = 0.10


def check_levels(levels: Any, name: str = "levels") -> np.ndarray:
    """IDA levels as an array: finite, > 0 and strictly increasing.

    Raises
    ------
    ParameterError
        Empty, non-finite, non-positive, or not strictly increasing (``index`` says where).

    Examples
    --------
    >>> check_levels([0.1, 0.2, 0.4])
    array([0.1, 0.2, 0.4])
    """
    try:
        x = np.asarray(levels, dtype=np.float64)
    except (TypeError, ValueError):
        raise ParameterError(f"argument `{name}` must be a sequence of numbers",
                             argument=name) from None
    if x.ndim != 1 or x.size == 0:
        raise ParameterError(f"argument `{name}` must be a non-empty 1-D sequence",
                             argument=name)
    bad = np.flatnonzero(~(np.isfinite(x) & (x > 0)))
    if bad.size:
        i = int(bad[0])
        raise ParameterError(f"argument `{name}`[{i}] = {x[i]!r}: levels must be finite and "
                             "> 0", argument=name, index=i)
    down = np.flatnonzero(np.diff(x) <= 0)
    if down.size:
        i = int(down[0]) + 1
        raise ParameterError(f"argument `{name}` must increase strictly: {name}[{i}] = "
                             f"{x[i]!r} after {x[i - 1]!r}", argument=name, index=i)
    return x


def _heights(structure: Structure, heights: Any) -> np.ndarray:
    """Story heights (m), one per story: ``heights`` (a number or one per story), else the
    structure's own ``story_heights`` attribute.

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> _heights(presets.three_story(), 3.0)
    array([3., 3., 3.])
    """
    n = structure.n_dof
    if heights is None:
        heights = getattr(structure, "story_heights", None)
        if heights is None:
            raise ParameterError("argument `story_heights` is required: the structure does not "
                                 "give its story heights (m), and drift ratios need them",
                                 argument="story_heights")
    h = np.broadcast_to(np.asarray(heights, float), (n,)).copy() \
        if np.ndim(heights) == 0 else np.asarray(heights, float)
    if h.shape != (n,):
        raise ShapeError(f"argument `story_heights` has {h.size} values for {n} stories",
                         argument="story_heights")
    if not np.all(np.isfinite(h) & (h > 0)):
        raise ParameterError("argument `story_heights`: each must be finite and > 0 (m)",
                             argument="story_heights")
    return h


def _records(records: Any) -> list[Record]:
    if isinstance(records, str):
        from ..records import record_set
        records = record_set(records)
    items = list(records)
    if not items:
        raise ShapeError("argument `records` is empty", argument="records")
    names = set()
    for i, r in enumerate(items):
        if not isinstance(r, Record):
            raise ParameterError(f"argument `records`[{i}] is not a mrctl.records.Record",
                                 argument="records", index=i)
        if r.name in names:
            raise ParameterError(f"argument `records`: two records named {r.name!r}",
                                 argument="records")
        names.add(r.name)
    return items


def _description(structure: Structure, dampers: Sequence[Damper], settings: dict[str, Any],
                 im: IntensityMeasure, heights: Any, collapse_drift: float) -> dict[str, Any]:
    # A yielding structure's stories are part of what a study is (same M, C, K as the
    # linear one); a linear structure's description is unchanged.
    yielding = ({"stories": [repr(st) for st in structure.stories or ()],
                 "p_delta": structure.p_delta_theta.tolist()}
                if structure.is_yielding else {})
    return {**yielding,
            "M": np.asarray(structure.M).tolist(), "C": np.asarray(structure.C).tolist(),
            "K": np.asarray(structure.K).tolist(), "dampers_at": list(structure.dampers),
            "damper_models": [[type(d).__name__, d.params] for d in dampers],
            "settings": {k: (np.asarray(v).tolist() if isinstance(v, np.ndarray) else v)
                         for k, v in sorted(settings.items())},
            "im": [im.name, im.period, im.damping], "heights": heights.tolist(),
            "collapse_drift": collapse_drift}


def ida(structure: Structure, dampers: Sequence[Damper], controllers: Sequence[Any],
        records: Any, *, levels: Any = None, hunt_fill: HuntFill | None = None,
        im: str | IntensityMeasure = "sa-t1", story_heights: Any = None,
        collapse_drift: float = COLLAPSE_DRIFT, settings: dict[str, Any] | None = None,
        store: str | os.PathLike[str] | None = None, threads: int | None = None,
        client: Any = None, chunk_size: int | None = None,
        progress: Callable[[int], None] | None = None) -> IdaResult:
    """Incremental dynamic analysis of ``structure`` for several controllers.

    Parameters
    ----------
    structure : mrctl.structures.Structure
    dampers : sequence of mrctl.dampers.Damper
        One per damper location.
    controllers : sequence of str or controller objects
        E.g. ``["uncontrolled", "passive-off", "passive-on", "qft-clipped"]``; names are
        designed for ``structure`` by `mrctl.controllers.make` once per chunk.
    records : sequence of Record, RecordSet, or a set name (``"far-field"``)
    levels : sequence of float, optional
        Fixed grid of IM levels (SI: m/s^2 for Sa and PGA, m/s for PGV), strictly
        increasing. Give ``levels`` or ``hunt_fill``.
    hunt_fill : HuntFill, optional
        Trace each curve by hunt-and-fill instead.
    im : str or IntensityMeasure
        ``"sa-t1"`` (default), ``"sa:<T>"``, ``"pga"``, ``"pgv"``.
    story_heights : float or sequence, optional
        Story heights (m) for drift ratios; default the structure's ``story_heights``.
    collapse_drift : float
        Collapse when the peak drift ratio reaches this (default 0.10); divergence is
        collapse too.
    settings : dict, optional
        Keywords of `mrctl.simulate` (``dt``, ``method``, ``substeps``, ``v_max``, ``s_l``,
        ``s_f`` ...), the same for every run.
    store : path-like, optional
        Folder of the finished runs (Parquet); runs found there are not run again.
    threads : int, optional
        Local Rust threads (default: all cores); ignored with ``client``.
    client : dask.distributed.Client, optional
        Run the chunks on this Dask cluster.
    chunk_size : int, optional
        Runs per chunk (a task, a stored file); default about 4 chunks per thread, <= 32.
    progress : callable, optional
        Called with the number of runs just finished (stored runs count at the start).

    Returns
    -------
    IdaResult

    Raises
    ------
    ParameterError
        Levels not increasing or not > 0; both or neither of ``levels`` and
        ``hunt_fill``; unknown IM; a record that is not a Record; no story heights.
    SettingError
        ``store`` holds another study; bad ``threads``.

    Examples
    --------
    >>> import numpy as np
    >>> from mrctl import records, risk
    >>> from mrctl.structures import shear_building
    >>> from mrctl.structures.damping import ModalDamping
    >>> s = shear_building([1e3], [4e5], damping=ModalDamping([0.05]))
    >>> recs = [records.bundled("el-centro").resampled(0.02)]
    >>> res = risk.ida(s, [], ["uncontrolled"], recs, levels=[1.0, 2.0], im="pga",
    ...                story_heights=3.0, settings={"dt": 0.005}, threads=1)
    >>> d = res.frame.sort_values("level").max_drift_ratio.to_numpy()
    >>> round(float(d[1] / d[0]), 9)            # a linear building: drift doubles
    2.0
    """
    if not isinstance(structure, Structure):
        raise ParameterError("argument `structure` must be a mrctl.structures.Structure",
                             argument="structure")
    dampers = list(dampers)
    for i, d in enumerate(dampers):
        if not isinstance(d, Damper):
            raise ParameterError(f"argument `dampers`[{i}] is not a mrctl.dampers model",
                                 argument="dampers")
    if len(dampers) != structure.n_dampers:
        raise ShapeError(f"argument `dampers` has {len(dampers)} models, the structure has "
                         f"{structure.n_dampers} damper locations", argument="dampers")
    ctls = list(controllers)
    if not ctls:
        raise ParameterError("argument `controllers` is empty", argument="controllers")
    labels = [controller_label(c) for c in ctls]
    if len(set(labels)) != len(labels):
        raise ParameterError(f"argument `controllers`: two controllers named alike in "
                             f"{labels}", argument="controllers")
    recs = _records(records)
    measure = intensity_measure(im, structure)
    if (levels is None) == (hunt_fill is None):
        raise ParameterError("give exactly one of `levels` (a fixed grid) and `hunt_fill`",
                             argument="levels")
    grid = check_levels(levels) if levels is not None else None
    if hunt_fill is not None and not isinstance(hunt_fill, HuntFill):
        raise ParameterError("argument `hunt_fill` must be a mrctl.risk.HuntFill",
                             argument="hunt_fill")
    if not (isinstance(collapse_drift, (int, float)) and math.isfinite(collapse_drift)
            and collapse_drift > 0):
        raise ParameterError(f"argument `collapse_drift` = {collapse_drift!r}: must be > 0 "
                             "(a drift ratio: 0.1 is 10 %)", argument="collapse_drift")
    heights = _heights(structure, story_heights)
    settings = dict(settings or {})
    if threads is not None and (isinstance(threads, bool) or int(threads) != threads
                                or threads < 1):
        raise SettingError(f"argument `threads` = {threads!r}: must be an integer >= 1",
                           argument="threads")
    n_threads = int(threads) if threads is not None else (os.cpu_count() or 1)
    im_values = {r.name: measure.of(r) for r in recs}
    for name, v in im_values.items():
        if not v > 0:
            raise ParameterError(f"record {name!r} has {measure.name} = 0: it cannot be "
                                 "scaled", argument="records")
    runner = _Runner(structure, dampers, settings, heights, ctls, labels, recs, im_values,
                     float(collapse_drift), n_threads, client, chunk_size, progress,
                     RunStore(store, _description(structure, dampers, settings, measure,
                                                  heights, collapse_drift))
                     if store is not None else None)
    if grid is not None:
        tasks = [(c, r.name, float(x)) for c in labels for r in recs for x in grid]
        runner.run(tasks)
    else:
        assert hunt_fill is not None  # checked above: levels or hunt_fill
        _trace_all(runner, hunt_fill, labels, recs)
    return IdaResult(runner.frame(), measure, labels, [r.name for r in recs],
                     float(collapse_drift), heights, "grid" if grid is not None
                     else "hunt-fill", runner.executed)




def _trace_all(runner: _Runner, hf: HuntFill, labels: list[str], recs: list[Record]) -> None:
    """Advance every (controller, record) trace one run per round."""
    traces: dict[tuple[str, str], Generator[float, bool, None]] = {}
    pending: dict[tuple[str, str], float] = {}
    for c in labels:
        for rec in recs:
            gen = hf.trace()
            traces[(c, rec.name)] = gen
            pending[(c, rec.name)] = next(gen)
    while pending:
        tasks = [(c, r, x) for (c, r), x in pending.items()]
        done = runner.run(tasks)
        nxt: dict[tuple[str, str], float] = {}
        for (c, r), x in pending.items():
            try:
                nxt[(c, r)] = traces[(c, r)].send(bool(done[run_key(c, r, x)]["collapsed"]))
            except StopIteration:
                pass
        pending = nxt


class _Runner:
    """Runs tasks ``(controller, record, level)`` not yet in the store, in chunks."""

    def __init__(self, structure: Structure, dampers: Sequence[Damper], settings: dict[str, Any],
                 heights: Any, ctls: Sequence[Any], labels: Sequence[str], recs: Sequence[Record],
                 im_values: dict[str, float], collapse_drift: float, threads: int, client: Any,
                 chunk_size: int | None, progress: Callable[[int], None] | None,
                 store: RunStore | None) -> None:
        self.structure, self.settings, self.heights = structure, settings, heights
        self.damper_specs = [(type(d), d.params) for d in dampers]
        self.ctl = dict(zip(labels, ctls))
        self.recs = {r.name: r for r in recs}
        self.im_values = im_values
        self.collapse_drift = collapse_drift
        self.threads, self.client, self.chunk_size = threads, client, chunk_size
        self.progress, self.store = progress, store
        self.rows: dict[str, dict[str, Any]] = {}
        self.executed = 0
        if store is not None:
            df = store.frame()
            for row in df.to_dict("records") if len(df) else []:
                self.rows[row["key"]] = row

    def _finish(self, rows: list[dict[str, Any]]) -> None:
        for row in rows:
            row["collapsed"] = bool(row["status"] != "ok"
                                    or row["max_drift_ratio"] >= self.collapse_drift)
            self.rows[row["key"]] = row
        if self.store is not None:
            self.store.write(rows)
        self.executed += len(rows)
        if self.progress is not None:
            self.progress(len(rows))

    def run(self, tasks: list[tuple[str, str, float]]) -> dict[str, dict[str, Any]]:
        keyed = [(run_key(c, r, x), c, r, x) for c, r, x in tasks]
        todo = [t for t in keyed if t[0] not in self.rows]
        if self.progress is not None and len(todo) < len(keyed):
            self.progress(len(keyed) - len(todo))
        workers = self.threads if self.client is None else max(
            1, sum(self.client.nthreads().values()))
        size = self.chunk_size or min(32, max(1, -(-len(todo) // (4 * workers))))
        chunks = []
        for label in self.ctl:
            mine = [t for t in todo if t[1] == label]
            for i in range(0, len(mine), size):
                part = mine[i:i + size]
                runs = [(k, self.recs[r], x / self.im_values[r], x) for k, _, r, x in part]
                chunks.append(Chunk(self.structure, self.damper_specs, self.settings,
                                    self.ctl[label], label, runs, self.heights))
        run_chunks(chunks, threads=self.threads, client=self.client, on_done=self._finish)
        return {k: self.rows[k] for k, *_ in keyed}

    def frame(self) -> pd.DataFrame:
        import pandas as pd

        df = pd.DataFrame(list(self.rows.values()))
        return df.sort_values(["controller", "record", "level"], kind="stable",
                              key=lambda s: s.map({c: i for i, c in enumerate(self.ctl)})
                              if s.name == "controller" else s).reset_index(drop=True)
