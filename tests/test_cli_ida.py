"""``mrctl ida`` and the ``[ida]`` case-file table (issue 14); IDA on a Dask cluster."""

from __future__ import annotations

import json

import numpy as np
import pytest
from test_cli import assert_one_line_error, run

from mrctl import records, risk
from mrctl.cases import parse_case
from mrctl.exceptions import CaseFileError
from mrctl.risk.case import case_model, ida_spec

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib  # type: ignore[no-redef]

CASE = """\
[structure]
preset = "three-story"

[controller]
name = "passive-on"

[excitation]
record = "el-centro"
scale = 0.4

[integration]
dt = "1e-3 s"

[ida]
records = "far-field"
n_records = 2
im = "pga"
levels = {value = [0.1, 0.3], unit = "g"}
controllers = ["passive-off", "passive-on"]
story_height = "3 m"
collapse_drift = "10 %"
limit_states = {value = [0.5, 1.0], unit = "%"}
design_level = "0.3 g"
bootstrap = 10
"""


@pytest.fixture()
def case_file(tmp_path):
    p = tmp_path / "ida.toml"
    p.write_text(CASE)
    return p


def test_ida_table_parses_to_si():
    case = parse_case(tomllib.loads(CASE))
    s, _, settings = case_model(case)
    spec = ida_spec(case, s)
    np.testing.assert_allclose(spec.levels, [0.1 * records.G0, 0.3 * records.G0])
    assert spec.controllers == ["passive-off", "passive-on"]
    assert spec.story_heights == 3.0 and spec.collapse_drift == pytest.approx(0.1)
    assert spec.limit_states == pytest.approx((0.005, 0.01))
    assert spec.design_level == pytest.approx(0.3 * records.G0)
    assert settings["dt"] == 1e-3 and settings["s_l"] == 7.25


@pytest.mark.parametrize("line, key, words", [
    ('levels = {value = [0.3, 0.1], unit = "g"}', "ida.levels", "increase"),
    ('levels = {value = [0.1, 0.3], unit = "m/s"}', "ida.levels", "acceleration"),
    ('limit_states = {value = [1.0, 0.5], unit = "%"}', "ida.limit_states", "out of order"),
    ('im = "sd-t9"', "ida.im", "unknown intensity measure"),
    ('design_level = "0.3"', "ida.design_level", "unit"),
])
def test_bad_ida_tables(line, key, words):
    k = line.split(" =")[0]
    text = "\n".join(line if ln.startswith(k + " =") else ln for ln in CASE.splitlines())
    case = parse_case(tomllib.loads(text))
    with pytest.raises(CaseFileError, match=words) as e:
        ida_spec(case, case_model(case)[0])
    assert e.value.key == key


def test_unknown_ida_key_is_refused():
    with pytest.raises(CaseFileError, match="ida.speed"):
        parse_case(tomllib.loads(CASE + "speed = 2\n"))


def test_cli_ida_from_the_case_file(case_file, tmp_path):
    out = tmp_path / "report"
    res = run("ida", str(case_file), "--json", "--no-progress", "--out", str(out))
    assert res.exit_code == 0, res.stderr
    o = json.loads(res.stdout)
    assert o["runs"] == 2 * 2 * 2 and o["im"] == "pga"
    assert [r["controller"] for r in o["summary"]] == ["passive-off", "passive-on"]
    assert (out / "report.md").exists() and (out / "summary.csv").exists()
    assert (out / "runs.parquet").exists()
    # the same study through the API
    case = parse_case(tomllib.loads(CASE))
    s, d, settings = case_model(case)
    recs = records.record_set("far-field").subset(n=2)
    res_api = risk.ida(s, d, ["passive-off", "passive-on"], recs,
                       levels=np.array([0.1, 0.3]) * records.G0, im="pga", story_heights=3.0,
                       settings=settings)
    med = np.median(res_api.drift_at("passive-on", 0.3 * records.G0))
    assert o["summary"][1]["median_drift"] == pytest.approx(med, rel=1e-12)
    # options override the table; a store makes the second call run nothing
    store = tmp_path / "store"
    args = ("ida", str(case_file), "--json", "--no-progress", "--controllers", "passive-on",
            "--levels", "0.1,0.2 g", "--store", str(store), "--limit-states", "0.5 %")
    first = json.loads(run(*args).stdout)
    again = json.loads(run(*args).stdout)
    assert first["executed"] == 4 and again["executed"] == 0
    assert first["fragility"] == again["fragility"]


@pytest.mark.parametrize("opts, code, words", [
    (("--levels", "0.3,0.1 g"), 2, ("--levels", "increase")),
    (("--levels", "0.1,0.3"), 2, ("--levels", "unit")),
    (("--limit-states", "1.5,0.5 %"), 2, ("out of order",)),
    (("--im", "foo"), 2, ("--im", "unknown intensity measure")),
    (("--records", "no-such-set"), 2, ("no-such-set",)),
    (("--design-level", "0.3 m/s"), 2, ("--design-level",)),
])
def test_cli_bad_input(case_file, opts, code, words):
    assert_one_line_error(run("ida", str(case_file), "--no-progress", *opts), code, *words)


def test_ida_on_a_dask_cluster_gives_the_local_bits():
    distributed = pytest.importorskip("dask.distributed")
    from mrctl import structures
    from mrctl.dampers import presets
    from mrctl.records import Record

    s = structures.presets.three_story()
    d = [presets.rd1005()]
    recs = [Record(r.acc[: int(6 / r.dt)], dt=r.dt, units="m/s2", name=r.name)
            for r in records.record_set("far-field").records[:2]]
    kw = dict(levels=[1.0, 2.0], im="pga", story_heights=3.0,
              settings={"dt": 1e-3, "s_l": 7.25, "s_f": 60.0})
    local = risk.ida(s, d, ["passive-off", "passive-on"], recs, threads=2, **kw)
    with distributed.LocalCluster(n_workers=2, processes=True, host="127.0.0.1",
                                  threads_per_worker=1, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            remote = risk.ida(s, d, ["passive-off", "passive-on"], recs, client=client,
                              chunk_size=1, **kw)
    np.testing.assert_array_equal(local.frame["max_drift_ratio"],
                                  remote.frame["max_drift_ratio"])
    np.testing.assert_array_equal(local.frame["peak_force"], remote.frame["peak_force"])
