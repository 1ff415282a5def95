"""mrctl.simulate_batch: thread-count independence, agreement with simulate(),
flat memory when only indices are kept, and errors naming the failing case."""

import json
import subprocess
import sys

import numpy as np
import pytest

import mrctl
from mrctl import records, structures
from mrctl.dampers import presets
from mrctl.exceptions import SettingError, ShapeError

RTHT = dict(s_l=7.25, s_f=60.0)  # 4.3.4
POSITIONAL = ("structure", "dampers", "controller", "excitation")


def _record(seconds):
    rec = records.bundled("el-centro").scaled(0.4)
    n = int(round(seconds / rec.dt)) + 1
    return rec.t[:n], rec.acc[:n]


@pytest.fixture(scope="module")
def cases():
    b, d = structures.presets.three_story(), [presets.rd1005()]
    short, long = _record(6.0), _record(12.0)
    out = []
    for i, ctl in enumerate(["uncontrolled", "passive-off", "passive-on",
                             mrctl.controllers.Passive(2.5), "passive-on"]):
        case = dict(structure=b, dampers=d, controller=ctl,
                    excitation=short if i % 2 else long, **RTHT)
        if i == 4:
            case["failures"] = [{"mode": "stuck", "t_f": 2.0, "v": 1.0}]
            case["with_uncontrolled"] = False
        out.append(case)
    return out


def _equal(a, b):
    assert a["indices"] == b["indices"]
    assert a["steps"] == b["steps"]
    assert a["peaks"].keys() == b["peaks"].keys()
    for k in a["peaks"]:
        assert np.array_equal(a["peaks"][k], b["peaks"][k]), k


def test_one_and_two_threads_are_bitwise_identical(cases):
    one = mrctl.simulate_batch(cases, threads=1)
    two = mrctl.simulate_batch(cases, threads=2)
    assert len(one) == len(two) == len(cases)
    for a, b in zip(one, two):
        _equal(a, b)
        assert "q" not in a  # no histories unless asked


def test_batch_equals_simulate(cases):
    batch = mrctl.simulate_batch(cases, threads=2, histories=True)
    for case, r in zip(cases, batch):
        single = mrctl.simulate(*(case[k] for k in POSITIONAL),
                                **{k: v for k, v in case.items() if k not in POSITIONAL})
        assert r["indices"] == single.indices
        for k, v in single.peaks.items():
            assert np.array_equal(r["peaks"][k], v), k
        assert np.array_equal(r["q"], single.q) and np.array_equal(r["v"], single.v)
    assert "J1" not in batch[4]["indices"] and batch[0]["indices"]["J1"] == 1.0
    assert batch[2]["indices"]["J1"] < batch[1]["indices"]["J1"] < 1.0


# Peak RSS (VmHWM of /proc: getrusage's ru_maxrss would inherit the parent's peak
# across fork/exec) of a batch of N runs over the same 20 s record (40 000 steps
# each), in a fresh process: with histories each run keeps ~3.8 MB (t, 3 x 3 floor and 3 damper
# channels of 40 001 float64), without them only indices and peaks.
_RSS = r"""
import json, sys
import mrctl
from mrctl import records, structures
from mrctl.dampers import presets
n, hist = int(sys.argv[1]), sys.argv[2] == "1"
rec = records.bundled("el-centro").scaled(0.4)
m = int(round(20.0 / rec.dt)) + 1
case = dict(structure=structures.presets.three_story(), dampers=[presets.rd1005()],
            controller="passive-on", excitation=(rec.t[:m], rec.acc[:m]), s_l=7.25, s_f=60.0,
            with_uncontrolled=False)
def hwm():  # peak RSS of this process image (KiB)
    with open("/proc/self/status") as f:
        return next(int(l.split()[1]) for l in f if l.startswith("VmHWM:"))
mrctl.simulate_batch([case], threads=1)  # warm up: imports, first allocations
before = hwm()
out = mrctl.simulate_batch([case] * n, threads=1, histories=hist)
after = hwm()
print(json.dumps({"kib": after - before, "n": len(out)}))
"""


def _rss_growth(n, histories):
    p = subprocess.run([sys.executable, "-c", _RSS, str(n), "1" if histories else "0"],
                       capture_output=True, text=True, check=True, timeout=120)
    return json.loads(p.stdout)["kib"]


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc/self/status")
def test_memory_flat_in_the_number_of_runs():
    # Peak RSS growth (KiB) over the warm-up of 2 and 24 index-only runs: the per-run
    # summary is ~1 KiB, so 22 more runs may add well under 4 MiB; with histories they
    # would add ~80 MiB (checked below, so the measurement can see the difference).
    small, large = _rss_growth(2, False), _rss_growth(24, False)
    assert large - small < 4 * 1024, (small, large)
    kept = _rss_growth(24, True)
    assert kept - large > 40 * 1024, (large, kept)


def test_bad_case_names_its_index(cases):
    bad = list(cases)
    bad[3] = dict(bad[3], dampers=[presets.rd1005(), presets.rd1005()])
    with pytest.raises(ShapeError) as e:
        mrctl.simulate_batch(bad, threads=2)
    assert str(e.value).startswith("case 3: ") and e.value.case == 3
    assert e.value.argument == "dampers"
    # An error found in the Rust run itself (dt beyond RK4's stability limit).
    bad = list(cases)
    bad[2] = dict(bad[2], dt=0.2)
    with pytest.raises(SettingError) as e:
        mrctl.simulate_batch(bad, threads=2)
    assert str(e.value).startswith("case 2: ") and e.value.case == 2
    assert e.value.argument == "dt"
    with pytest.raises(SettingError):
        mrctl.simulate_batch(cases, threads=0)
    with pytest.raises(Exception) as e:
        mrctl.simulate_batch([dict(structure=cases[0]["structure"])])
    assert str(e.value).startswith("case 0: ")
    assert mrctl.simulate_batch([]) == []
