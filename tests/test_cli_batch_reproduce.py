"""``mrctl batch`` and ``mrctl reproduce``: JSON output, Parquet, the full report,
one-line errors and exit codes (0 done, 1 the work failed, 2 bad input)."""

import inspect
import json

import pandas as pd
from click.testing import CliRunner

from mrctl import report
from mrctl.cli.main import cli
from mrctl.exceptions import DivergenceError
from mrctl.report import registry

SMALL = """\
[structure]
preset = "three-story"

[controller]
name = "passive-on"

[excitation]
record = "el-centro"
scale = 0.4
duration = "5 s"

[sweep]
samples = 3
seed = 11
stiffness = "10 %"
damping = "10 %"
records = ["el-centro", "northridge"]
controllers = ["passive-off", "passive-on"]
"""


def run(*args):
    if "mix_stderr" in inspect.signature(CliRunner).parameters:
        return CliRunner(mix_stderr=False).invoke(cli, list(args), prog_name="mrctl")
    return CliRunner().invoke(cli, list(args), prog_name="mrctl")


def one_line_error(res, code, *words):
    assert res.exit_code == code, res.output
    err = res.stderr.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("mrctl: error: "), res.stderr
    for w in words:
        assert w in err[0], err[0]
    assert "Traceback" not in res.stderr


def test_batch_json_and_parquet(tmp_path):
    case = tmp_path / "small.toml"
    case.write_text(SMALL)
    out = tmp_path / "runs.parquet"
    res = run("batch", str(case), "--sweep", "samples=4", "--out", str(out), "--json",
              "--threads", "2")
    assert res.exit_code == 0, res.stderr
    doc = json.loads(res.stdout)
    assert doc["runs"] == 16 and doc["samples"] == 4 and doc["seed"] == 11
    assert doc["records"] == ["el-centro", "northridge"]
    assert doc["backend"] == "local (2 threads)" and doc["runs_per_second"] > 0
    df = pd.read_parquet(out)
    assert len(df) == 16 and set(df.controller) == {"passive-off", "passive-on"}
    s = {(r["record"], r["controller"]): r for r in doc["summary"]}
    g = df[(df.record == "northridge") & (df.controller == "passive-on")]
    assert s["northridge", "passive-on"]["J3"]["mean"] == g.J3.mean()
    assert s["northridge", "passive-on"]["runs"] == 4


def test_batch_table_and_shipped_case():
    res = run("batch", "three-story-monte-carlo", "--sweep", "samples=1", "--sweep",
              "records=northridge", "--no-progress")
    assert res.exit_code == 0, res.stderr
    assert "1 runs (1 draws x 1 records x 1 controllers; +-10 % K" in res.stdout
    assert "northridge" in res.stdout and "passive-on" in res.stdout
    listed = run("batch", "--list")
    assert "three-story-monte-carlo" in listed.stdout.split()


def test_batch_errors(tmp_path):
    one_line_error(run("batch", "no-such-case"), 2, "no-such-case", "no shipped case")
    one_line_error(run("batch", str(tmp_path / "gone.toml")), 2, "gone.toml",
                   "file not found")
    bad = tmp_path / "bad.toml"
    bad.write_text(SMALL.replace('duration = "5 s"', "duration = 5"))
    one_line_error(run("batch", str(bad)), 2, "`excitation.duration`", "unit missing",
                   str(bad))
    bad.write_text(SMALL.replace("samples = 3", "samples = 3\nsize = 2"))
    one_line_error(run("batch", str(bad)), 2, "`sweep.size`", "unknown key")
    bad.write_text(SMALL.replace("samples = 3", 'samples = "3"'))
    one_line_error(run("batch", str(bad)), 2, "`sweep.samples`", "expected an integer")
    case = tmp_path / "small.toml"
    case.write_text(SMALL)
    one_line_error(run("batch", str(case), "--sweep", "stiffness=10"), 2, "unit missing")
    one_line_error(run("batch", str(case), "--sweep", "depth=3"), 2, "KEY=VALUE")
    one_line_error(run("batch", str(case), "--sweep", "samples=two"), 2, "integer")
    one_line_error(run("batch", str(case), "--sweep", "records=atlantis",
                       "--no-progress"), 2, "atlantis")
    one_line_error(run("batch", str(case), "--threads", "0"), 2, "--threads")
    one_line_error(run("batch", str(case), "--sweep", "samples=1", "--no-progress", "--out",
                       str(tmp_path / "no" / "dir" / "x.parquet")), 1, "cannot write")


def test_batch_diverging_run_exits_1(tmp_path, monkeypatch):
    import mrctl.batch.run as run_mod

    def boom(*a, **k):
        raise DivergenceError("simulation diverged at t = 1 s", argument=None)

    monkeypatch.setattr(run_mod, "simulate_batch", boom)
    case = tmp_path / "small.toml"
    case.write_text(SMALL)
    one_line_error(run("batch", str(case), "--no-progress"), 1, "diverged")


def test_reproduce_writes_the_whole_report(tmp_path):
    out = tmp_path / "rep"
    res = run("reproduce", "--out", str(out), "--json")
    assert res.exit_code == 0, res.stderr
    doc = json.loads(res.stdout)
    md = (out / "report.md").read_text()
    for title in ("Table 3.1", "Table 5.2", "Figures 5.3-5.4", "Table 6.1", "Table 6.2",
                  "Table 7.1", "Table 7.2", "Table 7.3", "PSDs (7.5, 7.6)"):
        assert any(h.startswith("## ") and title in h for h in md.splitlines()), title
    for f in doc["files"]:
        assert (out / f).stat().st_size > 0
    pngs = [f for f in doc["files"] if f.endswith(".png")]
    assert len(pngs) >= 5 and all(f"]({p})" in md for p in pngs)
    # Says what it ran: every simulation, with its steps.
    assert len(doc["runs"]) >= 15 and "What ran" in md
    assert set(doc["status"]) == {s.id for s in report.sections()}
    assert doc["wall_s"] > 0  # reported, never a timing threshold
    # The seed's values sit beside ours (Table 5.2, El Centro, Clipped BS.).
    assert ("| Clipped BS. | seed (printed) | RTHT experiment with the real damper | 0.55 | "
            "0.28 | 3.11 |") in md
    n_tables = sum(line.startswith("|---") for line in md.splitlines())
    assert (out / "report.html").read_text().count("<table>") == n_tables >= 10


def test_reproduce_errors_and_failures(tmp_path, monkeypatch):
    one_line_error(run("reproduce", "--out", str(tmp_path), "--only", "9.9"), 2, "9.9")
    f = tmp_path / "file"
    f.write_text("x")
    one_line_error(run("reproduce", "--out", str(f)), 2, "--out")
    monkeypatch.setattr(registry, "_SECTIONS", dict(registry._SECTIONS))

    @report.register("x.9", "Broken", order=999)
    def _broken(ctx):
        raise DivergenceError("diverged on purpose", argument=None)

    res = run("reproduce", "--out", str(tmp_path / "r"), "--only", "3.1", "--only", "x.9",
              "--no-progress")
    one_line_error(res, 1, "x.9 failed")
    assert (tmp_path / "r" / "report.md").exists() and "3.1" in res.stdout


def test_help_documents_the_options():
    b = run("batch", "--help").stdout
    for opt in ("--sweep", "--scheduler", "--threads", "--out", "--json", "--progress"):
        assert opt in b
    r = run("reproduce", "--help").stdout
    for opt in ("--out", "--only", "--json", "--progress"):
        assert opt in r
