"""The bundled FEMA P695 record sets and the folder loader (issue 14)."""

from __future__ import annotations

import shutil
from importlib import resources

import numpy as np
import pandas as pd
import pytest

from mrctl import records
from mrctl.exceptions import ParameterError, RecordFormatError


def test_far_field_set():
    ff = records.record_set("far-field")
    assert len(ff) == 44 and len(set(ff.metadata["rsn"])) == 22      # 22 pairs
    m = ff.metadata
    assert list(m["name"]) == ff.names
    for col in ("event", "year", "magnitude", "station", "component_name", "rsn",
                "r_rup_km", "r_jb_km", "site_class", "vs30_m_s"):
        assert m[col].notna().all(), col
    pga = np.array([r.pga_g for r in ff])
    np.testing.assert_allclose(pga, m["pga_g"], rtol=1e-5)
    np.testing.assert_array_equal([r.npts for r in ff], m["npts"])
    np.testing.assert_array_equal([r.dt for r in ff], m["dt_s"])
    # FEMA P695 Table A-4: the far-field set's magnitudes are 6.5-7.6, PGAmax 0.21-0.82 g
    assert m["magnitude"].between(6.5, 7.6).all()
    per_record = m.groupby("record_id")["pga_g"].max()
    assert per_record.min() == pytest.approx(0.21, abs=0.006)
    assert per_record.max() == pytest.approx(0.82, abs=0.006)
    # P695's normalization factor is one per record, shared by its two components
    assert (m.groupby("record_id")["normalization_factor"].nunique() == 1).all()


def test_near_field_sets_and_the_bundled_northridge():
    nf = records.record_set("near-field")
    assert len(nf) == 56
    assert len(records.record_set("near-field-pulse")) == 28
    assert len(records.record_set("near-field-no-pulse")) == 28
    # The single near-field record bundled before (the same source) is NF10a, sample for
    # sample.
    row = nf.metadata[nf.metadata["component_name"] == "NORTHR/SYL_032"].iloc[0]
    rec = nf[int(row.name)]
    old = records.bundled("northridge")
    assert rec.dt == old.dt and rec.npts == old.npts
    np.testing.assert_allclose(rec.acc, old.acc, rtol=1e-12, atol=0)


def test_subset_and_metadata_table():
    ff = records.record_set("far-field")
    s = ff.subset(["FF03b", "FF01a"])
    assert s.names == ["FF03b", "FF01a"]
    assert list(s.metadata["name"]) == ["FF03b", "FF01a"]
    with pytest.raises(ParameterError, match="FF99a"):
        ff.subset(["FF99a"])
    m = records.p695_metadata()
    assert len(m) == 100 and m["name"].is_unique


def test_load_folder(tmp_path):
    src = resources.files("mrctl.records").joinpath("data")
    for f in ("RSN6_IMPVALL.I_I-ELC180-hor1.AT2", "RSN753_LOMAP_CLS000-hor1.AT2"):
        shutil.copy(src.joinpath(f), tmp_path / f)
    (tmp_path / "notes.txt").write_text("not a record")
    s = records.record_set(str(tmp_path))
    assert s.names == ["RSN6_IMPVALL.I_I-ELC180-hor1", "RSN753_LOMAP_CLS000-hor1"]
    assert s[0].pga_g == pytest.approx(records.bundled("el-centro").pga_g, rel=1e-12)
    meta = pd.DataFrame({"file": ["RSN6_IMPVALL.I_I-ELC180-hor1.AT2",
                                  "RSN753_LOMAP_CLS000-hor1.AT2"], "rsn": [6, 753],
                         "magnitude": [6.95, 6.93]})
    s2 = records.load_folder(tmp_path, metadata=meta)
    assert list(s2.metadata["rsn"]) == [6, 753]
    with pytest.raises(RecordFormatError, match="no row"):
        records.load_folder(tmp_path, metadata=meta.iloc[:1])
    with pytest.raises(ParameterError, match="no file"):
        records.load_folder(tmp_path, pattern="*.xyz")
    with pytest.raises(ParameterError, match="not a bundled record set"):
        records.record_set("far_field")
