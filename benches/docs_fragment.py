"""``--docs``: keep a benchmark's printed report as a fragment of the docs' benchmarks page.

``python benches/bench_x.py --docs [its own options]`` runs the script as usual (its
output still printed) and writes what it printed, with the machine and the date, to
``docs/benchmarks/bench_x.json`` (`benchmarks_page.write_fragment` of ``docs/_ext``),
with the machine, the date and the load average before and after the run;
the site's benchmarks page shows every fragment. The numbers on that page are thus the
scripts' own output, never typed by hand. Run it on the reference machine, idle: the
scripts time mrctl and its peer in the same run, so a loaded machine skews both.
"""

from __future__ import annotations

import datetime
import io
import os
import platform
import sys
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


class _Tee(io.TextIOBase):
    """Writes to the terminal and keeps a copy."""

    def __init__(self, out):
        self.out, self.kept = out, io.StringIO()

    def write(self, s: str) -> int:
        self.out.write(s)
        self.kept.write(s)
        return len(s)

    def flush(self) -> None:
        self.out.flush()


def _machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}"


def _load() -> str:
    try:
        return f"{os.getloadavg()[0]:.1f}"
    except OSError:  # no load average on this platform
        return "?"


def documented(main: Callable[[], object], name: str, title: str,
               folder: Path | None = None) -> Path | None:
    """Run ``main``; with ``--docs`` among the arguments (removed before ``main`` parses
    them) write its printed output to ``docs/benchmarks/<name>.json`` (or ``folder``)
    and return that path."""
    if "--docs" not in sys.argv[1:]:
        main()
        return None
    sys.argv = [a for a in sys.argv if a != "--docs"]
    tee = _Tee(sys.stdout)
    load_before = _load()
    sys.stdout = tee
    try:
        main()
    finally:
        sys.stdout = tee.out
    sys.path.insert(0, str(ROOT / "docs" / "_ext"))
    from benchmarks_page import write_fragment

    args = " ".join(sys.argv[1:])
    where = {} if folder is None else {"folder": Path(folder)}
    path = write_fragment(name, title, [], columns=[], text=tee.kept.getvalue(), **where,
                          note=f"``python benches/{name}.py{' ' + args if args else ''}``",
                          machine=_machine(),
                          load=f"1-min load average {load_before} before the run, "
                               f"{_load()} after",
                          date=datetime.datetime.now(datetime.timezone.utc)
                          .strftime("%Y-%m-%d %H:%M UTC"))
    print(f"fragment written: {path}")
    return path
