"""The base-isolated building's cases (Figs. 5.3-5.4) as case files: two devices at the
base (the friction isolator and the MR damper), relative coordinates and the
baseline-corrected record expressed in TOML give the runs of
`mrctl.analysis.base_isolation.base_isolated_cases`, bit for bit."""

from __future__ import annotations

import numpy as np

from mrctl import cases, records
from mrctl.analysis.base_isolation import base_isolated_cases

SECONDS = 6.0


def test_hybrid_and_passive_cases_are_the_analysis_runs():
    rec = records.bundled("el-centro")
    n = int(round(SECONDS / rec.dt)) + 1
    cut = records.Record(rec.acc[:n], dt=rec.dt, units="m/s2", name=rec.name)
    res = base_isolated_cases(cut)
    for name, config in (("base-isolated-hybrid-el-centro", "hybrid"),
                         ("base-isolated-passive-el-centro", "passive")):
        case = cases.load_shipped(name).replace("excitation", duration=SECONDS)
        args = cases.build(case)
        assert args.structure.coordinates == "relative"
        assert args.settings.ground_motion == "baseline"
        r = args.run()
        np.testing.assert_array_equal(r.peaks["q"], res.peaks[config]["q"])
        np.testing.assert_array_equal(r.peaks["qd"], res.peaks[config]["qd"])
    hybrid = cases.build(cases.load_shipped("base-isolated-hybrid-el-centro"))
    assert [type(d).__name__ for d in hybrid.dampers] == ["FrictionIsolator", "BoucWen"]
    assert hybrid.structure.D_s.shape == (2, 11)
