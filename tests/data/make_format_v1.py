"""How ``result_format_v1.nc`` and ``study_format_v1.nc`` were written (mrctl 0.1.0,
format version 1), with the sidecar ``format_v1.json`` holding their indices and the
SHA-256 of every array. Kept as a record: re-running it with a later mrctl writes
that version's format, so the committed files must not be regenerated (they are the
fixed earlier version that tests/test_io.py loads).

    python tests/data/make_format_v1.py
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np

import mrctl
from mrctl import records, structures
from mrctl.batch import Sweep, run_study
from mrctl.cases import load_shipped
from mrctl.dampers import presets

HERE = Path(__file__).resolve().parent


def sha(a) -> str:
    return hashlib.sha256(np.ascontiguousarray(a).tobytes()).hexdigest()


def main() -> None:
    assert mrctl.io.FORMAT_VERSION == 1, "this script writes the version-1 fixtures only"
    rec = records.bundled("el-centro").scaled(0.4)
    r = mrctl.simulate(structures.presets.three_story(), [presets.rd1005()], "passive-on",
                       (rec.t[:100], rec.acc[:100]), s_l=7.25, s_f=60.0, decimate=50,
                       actuator="rtht")
    settings = {"controller": "passive-on", "record": "el-centro", "scale": 0.4,
                "dt": 5e-4, "s_l": 7.25, "s_f": 60.0, "v_max": [5.0], "actuator": "rtht",
                "decimate": 50, "h_max": float("inf"), "noise": None}
    r = type(r)(**{**r.__dict__, "settings": settings, "wall_s": 0.0})
    r.save(HERE / "result_format_v1.nc")
    case = load_shipped("three-story-monte-carlo").replace("excitation", duration=1.0)
    st = run_study(case, Sweep.from_case(case, samples=1), threads=1)
    st.metadata["case_path"] = "three-story-monte-carlo.toml"  # no path of this machine
    st.wall_s = 0.0
    st.save(HERE / "study_format_v1.nc")
    side = {
        "result": {"indices": r.indices, "steps": r.steps, "shape_q": list(r.q.shape),
                   "sha256": {k: sha(getattr(r, k)) for k in
                              ("t", "q", "qd", "acc", "drift", "force", "force_physical", "v")}
                   | {f"extra.{k}": sha(r.extra[k]) for k in ("x_d", "x_c", "x_p")},
                   "settings": {k: v for k, v in settings.items() if k != "h_max"}},
        "study": {"runs": len(st.specs), "records": [s.record for s in st.specs],
                  "J3": [x["indices"]["J3"] for x in st.results],
                  "sha256_peak_drift": sha(np.array([x["peaks"]["drift"]
                                                     for x in st.results]))},
    }
    (HERE / "format_v1.json").write_text(json.dumps(side, indent=1) + "\n")


if __name__ == "__main__":
    main()
