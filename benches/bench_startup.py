"""How quickly mrctl starts: ``import mrctl``, ``mrctl --help`` and ``mrctl simulate`` of
the 3-story El Centro run, each in a fresh interpreter, against the issue's goals.

Beside each: the bare interpreter (``python -c pass``, what no package can go under)
and, for the import, every subpackage imported up front (what ``import mrctl`` cost
before the subpackages became lazy). Wall time (best of ``--repeat``) and CPU time
(user + system of the child, less sensitive to a busy machine). Writes
``docs/benchmarks/startup.json``. Not a test: nothing here asserts a time.

Run: ``python benches/bench_startup.py [--repeat 5]``.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import subprocess
import sys
import time
from datetime import datetime, timezone
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "docs" / "_ext"))

MRCTL = shutil.which("mrctl") or "mrctl"
CASES = [
    # name, command, goal (s wall), peer name, peer command
    ("import mrctl", [sys.executable, "-c", "import mrctl"], 0.3,
     "eager (all subpackages)",
     [sys.executable, "-c", "import mrctl\nfor n in mrctl.__all__: getattr(mrctl, n)"]),
    ("mrctl --help", [MRCTL, "--help"], 0.5, "python -c pass", [sys.executable, "-c", "pass"]),
    ("mrctl simulate (3-story, El Centro)",
     [MRCTL, "simulate", "--structure", "three-story", "--controller", "passive-on",
      "--record", "el-centro"], 1.0, "python -c pass", [sys.executable, "-c", "pass"]),
]


def timed(cmd: list[str]) -> tuple[float, float]:
    """Wall and CPU (user + sys) seconds of one run of ``cmd``."""
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)


def best(cmd: list[str], repeat: int) -> tuple[float, float]:
    runs = [timed(cmd) for _ in range(repeat)]
    return min(w for w, _ in runs), min(c for _, c in runs)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--no-fragment", action="store_true", help="do not write the docs file")
    ap.add_argument("--docs", action="store_true", help="write the docs file (the default)")
    args = ap.parse_args()
    load = os.getloadavg()[0]
    print(f"startup, best of {args.repeat} (load average {load:.1f} on "
          f"{os.cpu_count()} cores); seconds")
    hdr = f"{'':<38}{'wall':>7}{'cpu':>7}{'goal':>7}  {'':<8}{'peer':<26}{'wall':>7}{'cpu':>7}"
    print(hdr)
    print("-" * len(hdr))
    rows = []
    for name, cmd, goal, peer_name, peer in CASES:
        best(cmd, 1)  # warm the file cache
        w, c = best(cmd, args.repeat)
        pw, pc = best(peer, args.repeat)
        ok = "met" if w <= goal else "MISSED"
        print(f"{name:<38}{w:7.3f}{c:7.3f}{goal:7.2f}  {ok:<8}{peer_name:<26}{pw:7.3f}{pc:7.3f}")
        rows.append({"case": name, "mrctl wall (s)": f"{w:.3f}", "mrctl cpu (s)": f"{c:.3f}",
                     "peer": peer_name, "peer wall (s)": f"{pw:.3f}",
                     "goal (s)": f"<= {goal:g}", "met": ok})
    if not args.no_fragment:
        from benchmarks_page import write_fragment

        path = write_fragment(
            "startup", "Starting quickly", rows,
            columns=["case", "mrctl wall (s)", "mrctl cpu (s)", "peer", "peer wall (s)",
                     "goal (s)", "met"],
            note=f"benches/bench_startup.py, best of {args.repeat}, load average {load:.1f}.",
            machine=f"{os.cpu_count()} cores",
            date=datetime.now(timezone.utc).strftime("%Y-%m-%d"))
        print(f"wrote {path.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
