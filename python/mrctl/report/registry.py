"""The registry of report sections, their content blocks and the shared run context.

A section is a function ``fn(ctx) -> list[Block]`` registered with
``@register("7.3", "Table 7.3: ...", order=73)``; the lead adds sections as
controllers land. A section that cannot compute something says so with a `Missing`
block naming what it needs (e.g. a controller not registered yet).
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .. import controllers

__all__ = ["Text", "Table", "Image", "Missing", "Block", "Section", "register", "sections",
           "Context"]


@dataclass(frozen=True)
class Text:
    """A paragraph (markdown inline syntax)."""

    text: str


@dataclass(frozen=True)
class Table:
    """A table: header cells and rows of cells (strings)."""

    header: Sequence[str]
    rows: Sequence[Sequence[str]]
    caption: str = ""


@dataclass(frozen=True)
class Image:
    """A PNG under the report folder (``path`` relative to it) with a caption."""

    path: str
    caption: str


@dataclass(frozen=True)
class Missing:
    """Something the section cannot compute yet, and why."""

    what: str
    why: str


Block = Text | Table | Image | Missing


@dataclass(frozen=True)
class Section:
    """A registered section.

    ``runs(ctx)``, if given, lists the simulations the section will ask for, as
    ``(case, controller, record, options)`` (`Context.run`) or ``(key, fn)``
    (`Context.task`): `reproduce` starts them on several threads before the sections.
    ``process=True`` runs the section in a worker process beside the
    others (for Python-bound work such as fits: it must not need the shared runs).
    """

    id: str
    title: str
    fn: Callable[[Context], list[Block]]
    order: float
    runs: Callable[[Context], list[tuple]] | None = None
    process: bool = False


_SECTIONS: dict[str, Section] = {}


def register(id: str, title: str, order: float,
             runs: Callable[[Context], list[tuple]] | None = None,
             process: bool = False) -> Callable:
    """Decorator: register ``fn(ctx) -> list[Block]`` as section ``id`` (see `Section`
    for ``runs`` and ``process``)."""

    def wrap(fn: Callable[[Context], list[Block]]) -> Callable[[Context], list[Block]]:
        if id in _SECTIONS and _SECTIONS[id].fn is not fn:
            raise ValueError(f"report section {id!r} registered twice")
        _SECTIONS[id] = Section(id, title, fn, order, runs, process)
        return fn

    return wrap


def _describe(options: dict[str, Any]) -> str:
    """Controller options as a short string for the run log."""
    def fmt(v):
        if isinstance(v, tuple):
            return "[" + ", ".join(f"{x:.6g}" for x in v) + "]"
        return str(v)
    return ", ".join(f"{k}={fmt(v)}" for k, v in sorted(options.items()))


def sections() -> list[Section]:
    """The registered sections in report order."""
    return sorted(_SECTIONS.values(), key=lambda s: s.order)


@dataclass
class Context:
    """What the sections share: the output folder, the data folder, cached runs, and a
    log of what ran.

    ``run(case, controller, record, options)`` runs the shipped case ``case`` (e.g.
    ``"three-story-passive-off-el-centro"``) with that controller and record once and
    caches the result with its record; ``log`` lists every simulation made. ``data`` is
    the folder of the real records and damper tests that are not bundled
    (``mrctl reproduce --data DIR`` or ``MRCTL_DATA``; laid out as ``../shared/data``).
    """

    out: Path
    log: list[dict[str, Any]] = field(default_factory=list)
    data: Path | None = None
    workers: int = 1
    _cache: dict[tuple, Any] = field(default_factory=dict)
    _pending: dict[tuple, Any] = field(default_factory=dict)
    _errors: dict[tuple, BaseException] = field(default_factory=dict)
    _lock: Any = field(default_factory=threading.Lock)
    _pool: Any = None

    def data_file(self, *parts: str) -> Path | None:
        """``<data>/<parts>`` if the data folder (``--data`` / ``MRCTL_DATA``) is set and
        holds it, else None."""
        if self.data is None:
            return None
        p = self.data.joinpath(*parts)
        return p if p.exists() else None

    @staticmethod
    def registered(names: Sequence[str]) -> str | None:
        """The first of ``names`` that is a registered controller, or None."""
        have = set(controllers.names())
        return next((n for n in names if n in have), None)

    def task(self, key: tuple, fn: Callable[[], Any]) -> Any:
        """``fn()`` once per ``key``, cached; a caller that finds it running in another
        thread waits for it (thread-safe: `prefetch`). An error is raised again to every
        caller."""
        with self._lock:
            if key in self._cache:
                return self._cache[key]
            if key in self._errors:
                raise self._errors[key]
            event = self._pending.get(key)
            mine = event is None
            if mine:
                event = self._pending[key] = threading.Event()
        assert event is not None  # ours or another thread's
        if not mine:
            event.wait()
            with self._lock:
                if key in self._cache:
                    return self._cache[key]
            raise self._errors[key]
        try:
            value = fn()
            with self._lock:
                self._cache[key] = value
        except BaseException as e:
            with self._lock:
                self._errors[key] = e
            raise
        finally:
            event.set()
        return value

    def run(self, case: str, controller: str, record: str,
            options: dict[str, Any] | None = None, **overrides: Any):
        """``(SimulationResult, Record)`` of the shipped ``case`` with ``controller``
        (and its factory ``options``) and the bundled ``record``; ``overrides`` update
        ``integration``. Runs are cached by all of these (thread-safe: `prefetch`)."""
        from ..cases import build, load_shipped

        opts = tuple(sorted((options or {}).items()))
        key = (case, controller, record, opts, tuple(sorted(overrides.items())))

        def compute():
            c = load_shipped(case)
            if overrides:
                c = c.replace("integration", **overrides)
            if opts:
                c = c.replace("controller", options={**c.get("controller", "options", {}),
                                                     **dict(opts)})
            args = build(c, controller=controller, record=record)
            t0 = time.perf_counter()
            res = args.run()
            self.record_run({"case": case, "controller": controller, "record": record,
                             "options": _describe(dict(opts)),
                             "scale": c.get("excitation", "scale", 1.0),
                             "dt": res.settings["dt"], "steps": res.steps,
                             "wall_s": time.perf_counter() - t0, **overrides})
            return (res, args.excitation)

        return self.task(key, compute)

    def record_run(self, entry: dict[str, Any]) -> None:
        """Add a run made outside `run` to the log (thread-safe)."""
        with self._lock:
            self.log.append(entry)

    def _executor(self):
        from concurrent.futures import ThreadPoolExecutor

        with self._lock:
            if self._pool is None:
                self._pool = ThreadPoolExecutor(max_workers=max(1, self.workers))
            return self._pool

    def map(self, fn: Callable[[Any], Any], items: Sequence[Any]) -> list[Any]:
        """``[fn(x) for x in items]`` on the ``workers`` threads (for engine runs, which
        release the GIL), in order."""
        if self.workers <= 1 or len(items) <= 1:
            return [fn(x) for x in items]
        return list(self._executor().map(fn, items))

    def prefetch(self, runs: Sequence[Any]) -> None:
        """Start runs on the ``workers`` threads (the engine releases the GIL) and return
        at once: a section that asks for one waits for it (or computes it, if not
        started). Each item is ``(case, controller, record, options)`` (`run`) or
        ``(key, fn)`` (`task`); tasks and the 6-story runs go first. A failing item is left for the
        section that needs it to report."""
        from ..exceptions import MrctlError

        def one(item):
            try:
                if len(item) == 2:
                    self.task(*item)
                else:
                    self.run(*item)
            except MrctlError:
                pass

        seen, todo = set(), []
        for item in runs:
            key = item[0] if len(item) == 2 else (
                item[0], item[1], item[2], tuple(sorted((item[3] or {}).items())))
            if key not in seen:
                seen.add(key)
                todo.append(item)
        # The long ones first: tasks (base-isolated runs, designs), then the 6-story runs.
        todo.sort(key=lambda r: 0 if len(r) == 2 else 1 if r[0].startswith("six-story")
                  else 2)
        if self.workers <= 1:
            return
        pool = self._executor()
        for item in todo:
            pool.submit(one, item)

    def close(self) -> None:
        """Wait for the started runs and stop the threads."""
        with self._lock:
            pool, self._pool = self._pool, None
        if pool is not None:
            pool.shutdown(wait=True)

    def figure(self, fig, name: str) -> str:
        """Save ``fig`` as ``<out>/figures/<name>.png``; the path relative to ``out``."""
        from .figures import save

        d = self.out / "figures"
        d.mkdir(parents=True, exist_ok=True)
        save(fig, d / f"{name}.png")
        return f"figures/{name}.png"
