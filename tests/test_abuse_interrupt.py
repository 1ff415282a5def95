"""Ctrl-C before the run loop (issue 16, defect 3, its leftovers): a SIGINT that arrives
while a large batch is built in Python or converted to Rust, or just as a run starts,
ends the process with KeyboardInterrupt within about a second, never by the signal and
never after the batch ran to its end. The CLI reports it in one line, exit 130.

Each case runs a child process that prints ``ready`` just before the phase under test;
the parent sends SIGINT shortly after and times the end. The bounds are generous (the
machine may be busy); the latencies are printed (``pytest -s``)."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

pytestmark = pytest.mark.skipif(os.name != "posix", reason="SIGINT to a child process")

#: The whole call takes several seconds (tens under load) without the interrupt.
BOUND_S = 2.0

_PRELUDE = textwrap.dedent("""
    import sys, time, numpy as np, mrctl
    from mrctl import structures, _core
    from mrctl.dampers import presets
    from mrctl.closed_loop.simulate import resolve, run_args, settings_of
    st, ds = structures.presets.three_story(), [presets.rd1005()]
    def interrupted(t0):
        print(f"interrupted after {time.perf_counter() - t0:.3f} s", flush=True)
        sys.exit(3)
""")

#: 100 000 two-sample runs: about 4 s of argument conversion (Rust, GIL held) and no
#: run loop to speak of; the interrupt watch of the loop alone never saw this SIGINT.
CORE_BATCH = _PRELUDE + textwrap.dedent("""
    t = 0.01 * np.arange(2)
    s = settings_of(None, dict(s_l=7.25, s_f=60.0, with_uncontrolled=False, decimate=0))
    run = run_args(st, ds, resolve("passive-on", st, ds, s), (t, 0 * t), s)
    runs = [dict(run) for _ in range(100_000)]
    t0 = time.perf_counter()
    try:
        print("ready", flush=True)
        _core.simulate_batch(runs, threads=1, histories=False)
    except KeyboardInterrupt:
        interrupted(t0)
    print("finished", flush=True)
""")

#: The public batch: 20 000 cases checked and resolved in Python, then converted.
PUBLIC_BATCH = _PRELUDE + textwrap.dedent("""
    t = 0.01 * np.arange(2)
    cases = [dict(structure=st, dampers=ds, controller="passive-on", excitation=(t, 0 * t),
                  s_l=7.25, s_f=60.0, with_uncontrolled=False)] * 20_000
    t0 = time.perf_counter()
    try:
        print("ready", flush=True)
        mrctl.simulate_batch(cases, threads=1)
    except KeyboardInterrupt:
        interrupted(t0)
    print("finished", flush=True)
""")

#: One long run (4e7 steps), signalled as it starts: before, in or after the conversion.
SINGLE = _PRELUDE + textwrap.dedent("""
    t = 0.02 * np.arange(200_001)
    ag = 0.5 * np.sin(2 * np.pi * 1.5 * t)
    t0 = time.perf_counter()
    try:
        print("ready", flush=True)
        mrctl.simulate(st, ds, "passive-on", (t, ag), s_l=7.25, s_f=60.0, dt=1e-4,
                       decimate=0, with_uncontrolled=False)
    except KeyboardInterrupt:
        interrupted(t0)
    print("finished", flush=True)
""")


def _interrupt(argv: list[str], delay: float, ready: bool = True
               ) -> tuple[subprocess.CompletedProcess, float]:
    p = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        if ready:
            assert p.stdout.readline().strip() == "ready", p.stderr.read()
        time.sleep(delay)
        t0 = time.perf_counter()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=120)
        latency = time.perf_counter() - t0
    finally:
        p.kill()
    assert p.returncode >= 0, f"killed by signal {signal.Signals(-p.returncode).name}: {err}"
    return subprocess.CompletedProcess(argv, p.returncode, out, err), latency


@pytest.mark.parametrize("script, delay", [(CORE_BATCH, 0.1), (CORE_BATCH, 0.5),
                                           (PUBLIC_BATCH, 0.1), (SINGLE, 0.0)],
                         ids=["core-batch-0.1s", "core-batch-0.5s", "public-batch",
                              "single-at-start"])
def test_ctrl_c_before_the_run_loop(script, delay):
    p, latency = _interrupt([sys.executable, "-c", script], delay)
    print(f"stopped {latency:.3f} s after SIGINT; child: {p.stdout.strip()}")
    assert p.returncode == 3, (p.returncode, p.stdout, p.stderr)
    assert "interrupted" in p.stdout and "finished" not in p.stdout
    assert latency < BOUND_S


def _mrctl() -> list[str]:
    beside = Path(sys.executable).with_name("mrctl")
    found = str(beside) if beside.exists() else shutil.which("mrctl")
    return [found] if found else [sys.executable, "-m", "mrctl.cli.main"]


def test_ctrl_c_while_mrctl_batch_builds_its_runs():
    """300 000 runs of the shipped study built in Python (seconds) when the signal
    comes: one line, exit 130, nothing written. The signal is sent well after the
    interpreter's start-up (timed here: a SIGINT during the imports, before mrctl's
    main, is Python's own traceback and death by SIGINT)."""
    t0 = time.perf_counter()
    subprocess.run([*_mrctl(), "batch", "--list"], capture_output=True, check=True)
    startup = time.perf_counter() - t0
    p, latency = _interrupt([*_mrctl(), "batch", "three-story-monte-carlo", "--sweep",
                             "samples=100000", "--no-progress"], 2.0 * startup + 1.0,
                            ready=False)
    print(f"mrctl batch stopped {latency:.3f} s after SIGINT: {p.stderr.strip()!r}")
    assert p.returncode == 130, (p.returncode, p.stderr)
    assert p.stderr.strip() == "mrctl: error: interrupted"
    assert "Traceback" not in p.stderr
    assert latency < BOUND_S
