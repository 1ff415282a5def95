"""``mrctl records``: one name for the record step (--dt-record, --dt deprecated), --column
for multi-column files, --values-per-line for wrapped series (old PEER, OpenSees)."""

from __future__ import annotations

import inspect
import json

import numpy as np
import pytest
from click.testing import CliRunner

from mrctl import records
from mrctl.cli.main import cli
from mrctl.exceptions import ParameterError, RecordFormatError, UnitsError
from mrctl.records.text import load_text, parse_flat


def run(*args):
    kw = {"mix_stderr": False} if "mix_stderr" in inspect.signature(CliRunner).parameters else {}
    return CliRunner(**kw).invoke(cli, list(args), prog_name="mrctl")


@pytest.fixture
def one_column(tmp_path):
    p = tmp_path / "acc.txt"
    p.write_text("0.0\n12.5\n-30.0\n4.0\n")
    return p


@pytest.fixture
def pair(tmp_path):
    p = tmp_path / "fn_fp.csv"
    p.write_text("time,FN (g),FP (g)\n0,0,0\n0.01,0.1,-0.3\n0.02,-0.2,0.05\n0.03,0,0\n")
    return p


@pytest.fixture
def wrapped(tmp_path):
    # an OpenSees Path file: 5 values a line, 12 values, the last line short
    acc = np.round(np.sin(np.arange(12) * 0.7) * 0.2, 4)
    lines = [" ".join(f"{v:.4f}" for v in acc[i:i + 5]) for i in range(0, 12, 5)]
    p = tmp_path / "path.txt"
    p.write_text("\n".join(lines) + "\n")
    return p, acc


def test_dt_record_is_the_name_and_dt_still_works_with_a_warning(one_column):
    new = run("records", "inspect", str(one_column), "--units", "gal", "--dt-record", "0.01",
              "--json")
    assert new.exit_code == 0 and new.stderr == ""
    old = run("records", "inspect", str(one_column), "--units", "gal", "--dt", "0.01", "--json")
    assert old.exit_code == 0
    assert "--dt is deprecated" in old.stderr and "--dt-record" in old.stderr
    assert json.loads(old.stdout) == json.loads(new.stdout)
    both = run("records", "inspect", str(one_column), "--units", "gal", "--dt", "0.01",
               "--dt-record", "0.01")
    assert both.exit_code == 2 and "--dt-record only" in both.stderr
    helptext = run("records", "inspect", "--help").stdout
    assert "--dt-record" in helptext and "--dt " not in helptext  # the alias is hidden


def test_column_by_index_and_by_name(pair, tmp_path):
    r0 = run("records", "inspect", str(pair), "--column", "0", "--json")
    r1 = run("records", "inspect", str(pair), "--column", "FP (g)", "--json")
    assert r0.exit_code == 0 and r1.exit_code == 0, (r0.stderr, r1.stderr)
    assert json.loads(r0.stdout)["pga_g"] == pytest.approx(0.2, rel=1e-12)
    assert json.loads(r1.stdout)["pga_g"] == pytest.approx(0.3, rel=1e-12)
    assert json.loads(r0.stdout)["pga_g"] == records.load(pair, column=0).pga_g
    missing = run("records", "inspect", str(pair))
    assert missing.exit_code == 2 and "option --column" in missing.stderr
    bad = run("records", "inspect", str(pair), "--column", "7")
    assert bad.exit_code == 2 and "option --column" in bad.stderr
    out = tmp_path / "fp.png"
    assert run("records", "plot", str(pair), "--column", "1", "--out", str(out)).exit_code == 0
    assert out.read_bytes()[:4] == b"\x89PNG"
    bundled = run("records", "inspect", "el-centro", "--column", "0")
    assert bundled.exit_code == 2 and "--column applies to record files" in bundled.stderr


def test_values_per_line(wrapped):
    p, acc = wrapped
    r = run("records", "inspect", str(p), "--values-per-line", "5", "--units", "m/s2",
            "--dt-record", "0.02", "--json")
    assert r.exit_code == 0, r.stderr
    info = json.loads(r.stdout)
    assert info["npts"] == 12 and info["pga_m_s2"] == pytest.approx(np.abs(acc).max())
    rec = load_text(p, units="m/s2", dt=0.02, values_per_line=5)
    np.testing.assert_array_equal(rec.acc, acc)
    # without the option the ragged rows are refused, as before
    r = run("records", "inspect", str(p), "--units", "m/s2", "--dt-record", "0.02")
    assert r.exit_code == 2 and "fields where the first data row has" in r.stderr
    # a wrong wrapping is named
    r = run("records", "inspect", str(p), "--values-per-line", "4", "--units", "m/s2",
            "--dt-record", "0.02")
    assert r.exit_code == 2 and "values_per_line is 4" in r.stderr
    r = run("records", "inspect", str(p), "--values-per-line", "0", "--units", "m/s2",
            "--dt-record", "0.02")
    assert r.exit_code == 2
    r = run("records", "inspect", str(p), "--values-per-line", "5", "--units", "m/s2")
    assert r.exit_code == 2 and "option --dt-record is required" in r.stderr


def test_load_values_per_line(wrapped, tmp_path):
    """`records.load(values_per_line=)`: the API of --values-per-line."""
    p, acc = wrapped
    rec = records.load(p, units="m/s2", dt=0.02, values_per_line=5)
    np.testing.assert_array_equal(rec.acc, acc)
    assert rec.dt == 0.02 and "5 values per line" in rec.provenance
    with pytest.raises(ParameterError, match="`column` does not apply"):
        records.load(p, units="m/s2", dt=0.02, values_per_line=5, column=0)
    with pytest.raises(ParameterError, match="values_per_line"):
        records.load(p, units="m/s2", dt=0.02, values_per_line=0)
    at2 = tmp_path / "r.AT2"
    at2.write_text("PEER NGA STRONG MOTION DATABASE RECORD\ntest\n"
                   "ACCELERATION TIME SERIES IN UNITS OF G\n"
                   "NPTS=    4, DT=   .0100 SEC\n  .1 .2 -.1 .0\n")
    assert records.load(at2).npts == 4
    with pytest.raises(ParameterError, match="`values_per_line` does not apply to an AT2"):
        records.load(at2, values_per_line=4)


def test_parse_flat_errors():
    with pytest.raises(RecordFormatError, match="line 1: 3 values before the last line"):
        parse_flat(["1 2 3", "4 5 6 7", "8"], "f.txt", 4, units="g", dt=0.01)
    with pytest.raises(RecordFormatError, match="line 2: value 1 is not a number$"):
        parse_flat(["1 2", "a b"], "f.txt", 2, units="g", dt=0.01)
    with pytest.raises(UnitsError):
        parse_flat(["1 2"], "f.txt", 2, dt=0.01)
    with pytest.raises(ParameterError, match="values_per_line"):
        parse_flat(["1 2"], "f.txt", 0, units="g", dt=0.01)
    with pytest.raises(ParameterError, match="`dt` is required"):
        parse_flat(["1 2"], "f.txt", 2, units="g")
    rec = parse_flat(["# comment", "1 2", "", "3"], "f.txt", 2, units="g", dt=0.01)
    assert rec.npts == 3 and "2 values per line" in rec.provenance
