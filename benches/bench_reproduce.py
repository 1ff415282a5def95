"""How long ``mrctl reproduce`` takes, measured: the README's figure comes from here.

Runs ``mrctl reproduce`` in a fresh interpreter three ways: into a new folder (every fit
and simulation computed), again into the same folder (the fits of Table 3.1 come from
the folder's cache, keyed by their inputs and mrctl's code: same numbers), and, with
``--data DIR``, into a new folder with the data folder (the real-data rows too). For
each: wall time, CPU time (user + system of the command and its worker processes) and
the slowest sections (wall, as the command prints them). The goal of issue 13 is 30 s
wall on 2 cores; on a machine shared with other jobs the CPU time is the steadier
figure (the wall time is at least CPU / cores). The peer is the same command with one
worker (``--workers 1``: no parallel sections or threads). Writes
``docs/benchmarks/reproduce.json`` and the README's sentence on how long the first
command takes (between the ``<!-- reproduce-time -->`` markers, `readme_sentence`;
tests/test_report_reproduce_speed.py checks that the README says what the fragment holds).
Not a test: nothing here asserts a time.

Run: ``python benches/bench_reproduce.py [--data ../shared/data] [--no-peer]``.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from datetime import datetime, timezone
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "docs" / "_ext"))

GOAL_S = 30.0
README = ROOT / "README.md"
MARK = ("<!-- reproduce-time -->", "<!-- /reproduce-time -->")


def readme_sentence(fragment: dict) -> str:
    """The README's sentence from the fragment: the first run's wall and CPU time."""
    first = fragment["rows"][0]
    return (f"took {first['wall (s)']} s wall ({first['cpu (s)']} s of CPU) on "
            f"{fragment['machine']} at load average {first['load average']}, "
            f"{fragment['date']}, measured by `benches/bench_reproduce.py`")


def write_readme(fragment: dict) -> None:
    """Put `readme_sentence` between the README's markers."""
    text = README.read_text()
    a, b = text.index(MARK[0]) + len(MARK[0]), text.index(MARK[1])
    README.write_text(text[:a] + readme_sentence(fragment) + text[b:])


def run(out: Path, *extra: str) -> dict:
    """Wall and CPU seconds of one ``mrctl reproduce --out out``, and its report.json."""
    cmd = [sys.executable, "-c", "from mrctl.cli.main import main; main()", "reproduce",
           "--out", str(out), "--no-progress", *extra]
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, env={
        k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"})
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode not in (0, 1):  # 1: a section failed, the report is written
        raise SystemExit(f"mrctl reproduce failed ({proc.returncode}): {proc.stderr}")
    rep = json.loads((out / "report.json").read_text())
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    return {"wall": wall, "cpu": cpu, "report": rep}


def slowest(rep: dict, k: int = 3) -> str:
    took = sorted(rep["section_wall_s"].items(), key=lambda kv: -kv[1])[:k]
    return ", ".join(f"{s} {t:.1f}" for s, t in took)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=None, help="the data folder (as mrctl reproduce)")
    ap.add_argument("--no-peer", action="store_true", help="skip the one-worker run")
    ap.add_argument("--no-fragment", action="store_true", help="do not write the docs file")
    ap.add_argument("--docs", action="store_true",
                    help="write the docs file (the default; kept for the --docs convention)")
    args = ap.parse_args()
    load = os.getloadavg()[0]
    print(f"mrctl reproduce, {os.cpu_count()} cores, load average {load:.1f}; seconds")
    hdr = f"{'run':<44}{'wall':>8}{'cpu':>8}{'goal':>7}  {'':<7}slowest sections (wall)"
    print(hdr)
    print("-" * len(hdr))
    rows = []
    tmp = Path(tempfile.mkdtemp(prefix="mrctl-reproduce-"))
    try:
        plan = [("new folder", tmp / "a", ()), ("same folder again (cached fits)", tmp / "a", ())]
        if args.data:
            plan.append(("new folder, --data", tmp / "b", ("--data", args.data)))
        if not args.no_peer:
            plan.append(("peer: new folder, --workers 1", tmp / "c", ("--workers", "1")))
        for name, out, extra in plan:
            load_now = os.getloadavg()[0]
            r = run(out, *extra)
            ok = "met" if r["wall"] <= GOAL_S else "MISSED"
            print(f"{name:<44}{r['wall']:8.1f}{r['cpu']:8.1f}{GOAL_S:7.0f}  {ok:<7}"
                  f"{slowest(r['report'])}")
            rows.append({"run": name, "wall (s)": f"{r['wall']:.1f}",
                         "cpu (s)": f"{r['cpu']:.1f}", "goal (s)": f"<= {GOAL_S:g}",
                         "met": ok, "load average": f"{load_now:.1f}",
                         "slowest sections (wall s)": slowest(r["report"])})
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    if not args.no_fragment:
        from benchmarks_page import write_fragment

        path = write_fragment(
            "reproduce", "mrctl reproduce", rows,
            columns=["run", "wall (s)", "cpu (s)", "goal (s)", "met", "load average",
                     "slowest sections (wall s)"],
            note=("benches/bench_reproduce.py; the load average is the machine's when each "
                  "run started: on a busy machine the wall time is longer than on an idle "
                  "one, the CPU time (command and worker processes) much less so."),
            machine=f"{os.cpu_count()} cores",
            date=datetime.now(timezone.utc).strftime("%Y-%m-%d"))
        write_readme(json.loads(path.read_text()))
        print(f"wrote {path.relative_to(ROOT)} and the README's sentence")


if __name__ == "__main__":
    main()
