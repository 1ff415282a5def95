"""The engine's promises under abuse (issue 16, items 1-3): a run whose histories cannot
fit fails before allocating, with a SettingError saying how much and how to decimate; a
numerical blow-up is caught by the plausibility bound while still finite; Ctrl-C stops
a single run and a batch (KeyboardInterrupt) instead of being ignored."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import mrctl
from mrctl import records, structures
from mrctl.dampers import presets
from mrctl.exceptions import DivergenceError, SettingError

THREE = dict(s_l=7.25, s_f=60.0, v_max=5.0)


def test_histories_that_cannot_fit_are_a_setting_error():
    rec = records.bundled("el-centro").scaled(0.4)
    with pytest.raises(SettingError, match=r"decimate") as e:
        mrctl.simulate(structures.presets.three_story(), [presets.rd1005()], "passive-on",
                       rec, dt=1e-12, **THREE)
    assert e.value.argument == "decimate"
    # the suggested decimation is a whole number of steps > 1
    assert int(e.value.value) > 1


def test_the_cli_reproducer_is_one_line_not_an_abort():
    # issue 16 item 1: this aborted the interpreter (SIGABRT) allocating 430 TB
    p = subprocess.run([sys.executable, "-m", "mrctl.cli.main", "simulate", "--structure",
                        "three-story", "--controller", "passive-on", "--record", "el-centro",
                        "--dt", "1e-12"], capture_output=True, text=True, timeout=300)
    assert p.returncode in (1, 2), (p.returncode, p.stderr)  # not killed by a signal
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("mrctl: error:"), p.stderr
    assert "decimate" in lines[0] and "bytes" in lines[0]


def six_story_blowup(**settings):
    # The fuzzer's input: the first 300 samples of the bundled El Centro, times 9.80665
    # (its values in g read as m/s^2 twice over: a 2.8 g peak), at dt 2.5e-4 s with 4
    # RK4 substeps: the stiff dampers (phi = beta = 3e6) are beyond RK4's stability.
    rec = records.bundled("el-centro")
    t, ag = rec.t[:300], 9.80665 * rec.acc[:300]
    d = presets.six_story_damper()
    return mrctl.simulate(structures.presets.six_story(), [d, d], "passive-on", (t, ag),
                          dt=2.5e-4, substeps=4, with_uncontrolled=False, **settings)


def test_a_finite_blowup_is_caught():
    # issue 16 item 2: this returned J3 = 6.2e10 m with no error
    with pytest.raises(DivergenceError, match=r"plausibility bound") as e:
        six_story_blowup()
    assert 0.0 < e.value.t < 3.0
    assert 0 <= e.value.component < 12 and np.isfinite(e.value.value)


def test_the_bound_can_be_turned_off():
    r = six_story_blowup(plausibility=None)
    assert r.indices["J3"] > 1e9  # the garbage the bound exists to stop: 6.2e10 m


def test_a_physical_run_passes_the_bound():
    # the same building and record at the seed's settings (Rosenbrock for the stiff
    # dampers): well within the bound even at a factor 1
    rec = records.bundled("el-centro")
    d = presets.six_story_damper()
    r = mrctl.simulate(structures.presets.six_story(), [d, d], "passive-on",
                       (rec.t[:300], 9.80665 * rec.acc[:300]), dt=2.5e-4,
                       method="rosenbrock", with_uncontrolled=False, plausibility=1.0)
    assert r.indices["J3"] < 0.5


def test_plausibility_is_checked():
    with pytest.raises(SettingError, match="plausibility"):
        mrctl.Settings(plausibility=-1.0).validate()


LONG_RUN = textwrap.dedent("""
    import sys, numpy as np, mrctl
    from mrctl import structures
    from mrctl.dampers import presets
    t = 0.02 * np.arange(2_000_001)            # 40 000 s at dt 1e-4: 4e8 steps a case
    ag = 0.5 * np.sin(2 * np.pi * 1.5 * t)
    case = dict(structure=structures.presets.three_story(), dampers=[presets.rd1005()],
                controller="passive-on", excitation=(t, ag), s_l=7.25, s_f=60.0,
                dt=1e-4, decimate=0, with_uncontrolled=False)
    print("running", flush=True)
    try:
        if sys.argv[1] == "batch":
            mrctl.simulate_batch([case] * 4, threads=2)
        else:
            mrctl.simulate(**case)
    except KeyboardInterrupt:
        print("interrupted", flush=True)
        sys.exit(3)
    print("finished", flush=True)
""")


@pytest.mark.skipif(os.name != "posix", reason="SIGINT to a child process")
@pytest.mark.parametrize("kind", ["single", "batch"])
def test_ctrl_c_stops_the_run(kind):
    p = subprocess.Popen([sys.executable, "-c", LONG_RUN, kind], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    try:
        assert p.stdout.readline().strip() == "running"
        time.sleep(2.0)  # inside the loop by now (the arguments are converted)
        t0 = time.perf_counter()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=60)
        latency = time.perf_counter() - t0
    finally:
        p.kill()
    print(f"{kind}: stopped {latency:.3f} s after SIGINT")
    assert p.returncode == 3, (p.returncode, out, err)
    assert "interrupted" in out
    # Generous: the run itself takes minutes; the goal is ~0.2 s, and the
    # latency is printed above (and measured by benches/bench_guards.py).
    assert latency < 10.0
