"""``mrctl simulate --case``: a case file or a shipped case name runs as the API call,
--controller and --record override the case, the other options are refused with it, and
bad case files give one-line errors naming the key and the file (exit 2)."""

import json

import numpy as np
from test_cli import assert_one_line_error, run

from mrctl.cases import build, load_shipped

CASE = """\
[structure]
preset = "three-story"

[dampers]
preset = "rd1005"
s_l = 7.25
s_f = 60.0

[controller]
name = "passive-on"

[excitation]
record = "el-centro"
scale = 0.4
duration = "4 s"

[integration]
dt = "5e-4 s"
method = "rk4"
substeps = 2
"""


def test_shipped_case_json_matches_the_api():
    res = run("simulate", "--case", "three-story-passive-on-el-centro", "--json")
    assert res.exit_code == 0, res.stderr
    out = json.loads(res.stdout)
    ref = build(load_shipped("three-story-passive-on-el-centro")).run()
    assert out["case"] == "three-story-passive-on-el-centro"
    assert out["structure"] == "three-story" and out["dampers"] == ["rd1005"]
    assert (out["dt"], out["method"], out["s_l"], out["s_f"]) == (5e-4, "rk4", 7.25, 60.0)
    assert out["record"]["scale"] == 0.4
    for k in ("J1", "J2", "J3", "J4", "J5", "J6"):
        assert out[k] == ref.indices[k]
    np.testing.assert_array_equal(out["peak_drift"], ref.peaks["drift"])


def test_case_file_with_overrides_and_text_output(tmp_path):
    path = tmp_path / "c.toml"
    path.write_text(CASE)
    res = run("simulate", "--case", str(path), "--controller", "passive-off",
              "--record", "northridge", "--json")
    assert res.exit_code == 0, res.stderr
    out = json.loads(res.stdout)
    ref = build(load_shipped("three-story-passive-off-northridge")
                .replace("excitation", duration=4.0)
                .replace("integration", substeps=2)).run()
    assert out["controller"] == "passive-off" and out["record"]["name"].startswith("northridge")
    assert out["substeps"] == 2 and out["path"] == str(path)
    assert out["J3"] == ref.indices["J3"]
    text = run("simulate", "--case", str(path))
    assert text.exit_code == 0, text.stderr
    assert text.stdout.startswith(f"case c ({path})")
    assert "rk4 at dt = 0.0005 s (2 substeps)" in text.stdout


def test_options_the_case_sets_are_refused():
    for opt in (["--dt", "1e-4"], ["--structure", "six-story"], ["--scale", "0.5"],
                ["--method", "rosenbrock"], ["--no-compensator"]):
        name = "--compensator/--no-compensator" if opt[0] == "--no-compensator" else opt[0]
        res = run("simulate", "--case", "three-story-passive-on-el-centro", *opt)
        assert_one_line_error(res, 2, f"option {name} cannot be combined with --case")


def test_bad_case_files_are_one_line_errors(tmp_path):
    assert_one_line_error(run("simulate", "--case", str(tmp_path / "nope.toml")), 2,
                          "nope.toml: file not found")
    assert_one_line_error(run("simulate", "--case", "no-such-case"), 2,
                          "no such file and no shipped case")
    bad = tmp_path / "bad.toml"
    bad.write_text(CASE.replace('dt = "5e-4 s"', "dt = 5e-4"))
    assert_one_line_error(run("simulate", "--case", str(bad)), 2, "`integration.dt`",
                          "unit missing", str(bad))
    bad.write_text(CASE.replace('substeps = 2', 'substeps = 2\nrtol = 1e-6'))
    assert_one_line_error(run("simulate", "--case", str(bad)), 2, "`integration.rtol`",
                          "applies to method")
    bad.write_text(CASE.replace('name = "passive-on"', 'name = "no-such-law"'))
    assert_one_line_error(run("simulate", "--case", str(bad)), 2, "`controller.name`")
    bad.write_text(CASE)
    assert_one_line_error(run("simulate", "--case", str(bad), "--record", "nowhere"), 2,
                          "`excitation.record`", "nowhere")


def test_without_case_the_three_options_are_required():
    assert_one_line_error(run("simulate", "--structure", "three-story", "--record", "el-centro"),
                          2, "Missing option '--controller'", "--case")
    res = run("simulate", "--help")
    assert res.exit_code == 0 and "--case FILE|NAME" in res.stdout
