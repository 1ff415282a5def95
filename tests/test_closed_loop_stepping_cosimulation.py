"""The co-simulation example (examples/cosimulation_external_force.py): the 3-story
building stepped at 1 kHz by `mrctl.ClosedLoop` with its MR damper outside the loop
(a second RD-1005 model stepped in Python, its force fed back each period) agrees with
the monolithic run of the same damper inside the engine."""

from __future__ import annotations

import importlib.util
from pathlib import Path

from mrctl import records

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "cosimulation_external_force.py"


def load_example():
    spec = importlib.util.spec_from_file_location("cosimulation_external_force", EXAMPLE)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_cosimulation_at_1_khz_agrees_with_the_monolithic_run():
    ex = load_example()
    rec = records.bundled("el-centro").scaled(0.4)
    n = int(round(8.0 / rec.dt)) + 1
    rec = records.Record(rec.acc[:n], dt=rec.dt, units="m/s2", name="el-centro-8s")
    r = ex.run(rec)
    assert ex.PERIOD == 1e-3 and r["periods"] == 8000
    # The explicit, one-period staggered coupling at 1 kHz: within a few percent.
    assert r["drift_error"] < 0.03, r["drift_error"]
    assert r["force_error"] < 0.05, r["force_error"]
    assert r["co"].steps == r["mono"].steps
