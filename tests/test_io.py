"""mrctl.io: results saved to netCDF and loaded back bit for bit, with units, settings
and the mrctl version; files of the fixed earlier format version 1 (tests/data/) load."""

from __future__ import annotations

import dataclasses
import hashlib
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import mrctl
from mrctl import records, structures
from mrctl.batch import Sweep, run_study
from mrctl.cases import load_shipped
from mrctl.closed_loop import SimulationResult
from mrctl.dampers import presets
from mrctl.exceptions import ResultFileError

DATA = Path(__file__).resolve().parent / "data"
HISTORIES = ("t", "q", "qd", "acc", "drift", "force", "force_physical", "v")


@dataclasses.dataclass(frozen=True)
class _Settings:  # stands for the engine's frozen settings dataclass
    dt: float = 5e-4
    v_max: tuple = (5.0,)
    h_max: float = float("inf")
    method: str = "rk4"


@pytest.fixture(scope="module")
def result():
    rec = records.bundled("el-centro").scaled(0.4)
    r = mrctl.simulate(structures.presets.three_story(), [presets.rd1005()], "passive-on",
                       (rec.t[:300], rec.acc[:300]), s_l=7.25, s_f=60.0, decimate=7,
                       actuator="rtht")
    return dataclasses.replace(r, settings=dataclasses.asdict(_Settings()))


def _sha(a) -> str:
    return hashlib.sha256(np.ascontiguousarray(a).tobytes()).hexdigest()


def test_round_trip_is_bitwise_with_metadata(result, tmp_path):
    p = tmp_path / "sub" / "run.nc"
    result.save(p)
    back = mrctl.load(p)
    assert isinstance(back, SimulationResult)
    for k in HISTORIES:
        a, b = getattr(result, k), getattr(back, k)
        assert b.dtype == a.dtype and b.shape == a.shape and _sha(a) == _sha(b), k
    assert back.indices == result.indices and list(back.indices) == list(result.indices)
    assert back.peaks.keys() == result.peaks.keys()
    for k, v in result.peaks.items():
        assert _sha(np.asarray(v)) == _sha(back.peaks[k]), k
    assert (back.steps, back.wall_s) == (result.steps, result.wall_s)
    assert back.settings == {"dt": 5e-4, "v_max": [5.0], "h_max": float("inf"),
                             "method": "rk4"}
    assert back.extra.keys() == result.extra.keys()
    for k in ("x_d", "x_c", "x_p"):
        assert _sha(result.extra[k]) == _sha(back.extra[k])
    unc, unc_back = result.extra["uncontrolled"], back.extra["uncontrolled"]
    assert unc_back["J3"] == unc["J3"] and np.array_equal(unc_back["peak_acc"],
                                                          unc["peak_acc"])
    # saving the loaded result again gives the same content
    back.save(tmp_path / "again.nc")
    again = mrctl.load(tmp_path / "again.nc")
    assert all(np.array_equal(getattr(again, k), getattr(back, k)) for k in HISTORIES)


def test_file_carries_units_version_and_dimensions(result, tmp_path):
    ds = result.to_xarray()
    assert dict(ds.sizes) == {"t": result.t.size, "floor": 3, "damper": 1}
    assert ds["q"].dims == ("t", "floor") and ds["force"].dims == ("t", "damper")
    assert ds["extra.x_p"].dims == ("t", "damper")
    units = {k: ds[k].attrs["units"] for k in ("t", "q", "qd", "acc", "drift", "force",
                                               "v", "J3", "J4", "J6", "peak_acc")}
    assert units == {"t": "s", "q": "m", "qd": "m/s", "acc": "m/s2", "drift": "m",
                     "force": "N", "v": "V", "J3": "m", "J4": "m/s2", "J6": "N",
                     "peak_acc": "m/s2"}
    assert "Table 5.1" in ds["J1"].attrs["long_name"]
    p = tmp_path / "run.nc"
    result.save(p)
    assert mrctl.io.file_info(p) == {"kind": "mrctl.SimulationResult",
                                     "format_version": mrctl.io.FORMAT_VERSION,
                                     "mrctl_version": mrctl.__version__}
    # the file is plain netCDF-4: xarray alone reads it, units included
    import xarray as xr
    with xr.open_dataset(p, engine="h5netcdf") as raw:
        assert raw["acc"].attrs["units"] == "m/s2"
        assert raw.attrs["mrctl_version"] == mrctl.__version__


def test_format_version_1_file_loads():
    side = json.loads((DATA / "format_v1.json").read_text())["result"]
    r = mrctl.load(DATA / "result_format_v1.nc")
    assert mrctl.io.file_info(DATA / "result_format_v1.nc")["format_version"] == 1
    assert list(r.q.shape) == side["shape_q"] and r.steps == side["steps"]
    assert r.indices == side["indices"]
    for k, digest in side["sha256"].items():
        arr = r.extra[k.split(".", 1)[1]] if k.startswith("extra.") else getattr(r, k)
        assert _sha(arr) == digest, k
    assert r.settings["h_max"] == float("inf")
    assert {k: v for k, v in r.settings.items() if k != "h_max"} == side["settings"]
    assert r.to_dataframe().shape == (side["shape_q"][0], 3 * 4 + 3)


def test_format_version_1_study_loads():
    side = json.loads((DATA / "format_v1.json").read_text())["study"]
    s = mrctl.load(DATA / "study_format_v1.nc")
    assert len(s.specs) == side["runs"] and [x.record for x in s.specs] == side["records"]
    assert [x["indices"]["J3"] for x in s.results] == side["J3"]
    assert _sha(np.array([x["peaks"]["drift"] for x in s.results])) == \
        side["sha256_peak_drift"]
    assert s.metadata["case"]["structure"] == {"preset": "three-story"}
    assert s.to_dataframe().shape[0] == side["runs"]


def test_study_round_trip(tmp_path):
    case = load_shipped("three-story-monte-carlo").replace("excitation", duration=1.0)
    st = run_study(case, Sweep.from_case(case, samples=2), threads=2)
    assert st.metadata["sweep"]["samples"] == 2
    assert st.metadata["case"]["excitation"]["duration"] == 1.0
    st.save(tmp_path / "study.nc")
    back = mrctl.load(tmp_path / "study.nc")
    assert back.specs == st.specs and back.backend == st.backend
    assert back.metadata == st.metadata
    pd.testing.assert_frame_equal(back.to_dataframe(), st.to_dataframe(), check_exact=True)
    ds = st.to_xarray()
    assert ds["peak_drift"].dims == ("run", "floor") and ds["J4"].attrs["units"] == "m/s2"


def test_bad_files_and_objects(result, tmp_path):
    with pytest.raises(FileNotFoundError):
        mrctl.load(tmp_path / "none.nc")
    junk = tmp_path / "junk.nc"
    junk.write_text("not netcdf\n")
    with pytest.raises(ResultFileError, match="not a netCDF-4 file"):
        mrctl.load(junk)
    import xarray as xr
    other = tmp_path / "other.nc"
    xr.Dataset({"a": ("x", np.arange(3.0))}).to_netcdf(other, engine="h5netcdf")
    with pytest.raises(ResultFileError, match="not a file written by mrctl"):
        mrctl.load(other)
    newer = tmp_path / "newer.nc"
    ds = result.to_xarray()
    ds.attrs["mrctl_format_version"] = mrctl.io.FORMAT_VERSION + 1
    ds.to_netcdf(newer, engine="h5netcdf")
    with pytest.raises(ResultFileError, match="newer than this mrctl reads") as e:
        mrctl.load(newer)
    assert e.value.format_version == mrctl.io.FORMAT_VERSION + 1
    with pytest.raises(ResultFileError, match="cannot save a dict"):
        mrctl.io.save({"q": 1}, tmp_path / "x.nc")
    with pytest.raises(ResultFileError, match="not a plain value"):
        dataclasses.replace(result, settings={"f": object()}).save(tmp_path / "y.nc")
