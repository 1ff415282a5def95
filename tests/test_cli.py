"""The ``mrctl`` command line: JSON output of `simulate` and `records`, exit codes and
one-line errors, through click's CliRunner and one real call of the console script."""

import inspect
import json
import os
import shutil
import subprocess
import sys
from importlib import resources
from pathlib import Path

import click
import pytest
from click.testing import CliRunner

from mrctl import closed_loop, records, structures
from mrctl.cli import main as cli_main
from mrctl.cli.main import cli
from mrctl.dampers import presets
from mrctl.exceptions import DivergenceError

CLASSIC = ("ground_motions", "reference", "elcentro1940_NS_classic_dt0.02_mps2.txt")
AT2 = resources.files("mrctl.records").joinpath("data", "RSN6_IMPVALL.I_I-ELC180-hor1.AT2")
SIM = ["simulate", "--structure", "three-story", "--controller", "passive-on"]
EL_CENTRO_04 = [*SIM, "--record", "el-centro", "--scale", "0.4", "--json"]
KEYS = {"J1", "J2", "J3", "J4", "J5", "J6", "peak_drift", "peak_q", "peak_qd", "peak_acc",
        "peak_force", "peak_force_physical", "steps", "wall_s", "record", "dampers", "units"}


def _runner() -> CliRunner:
    # click < 8.2 mixes stderr into stdout unless told not to; 8.2 keeps them apart.
    if "mix_stderr" in inspect.signature(CliRunner).parameters:
        return CliRunner(mix_stderr=False)
    return CliRunner()


def run(*args: str):
    return _runner().invoke(cli, list(args), prog_name="mrctl")


def assert_one_line_error(result, code: int, *words: str) -> None:
    assert result.exit_code == code, (result.exit_code, result.stdout, result.stderr)
    assert result.stdout == ""
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("mrctl: error: "), result.stderr
    assert "Traceback" not in result.stderr
    for w in words:
        assert w in lines[0], (w, lines[0])


@pytest.fixture(scope="module")
def text_record(tmp_path_factory) -> Path:
    p = tmp_path_factory.mktemp("rec") / "acc.txt"
    p.write_text("0.0\n12.5\n-30.0\n4.0\n")  # gal, no time column
    return p


def test_simulate_json_three_story_passive_on():
    r = run(*EL_CENTRO_04)
    assert r.exit_code == 0, r.stderr
    out = json.loads(r.stdout)  # stdout holds the JSON object and nothing else
    assert set(out) >= KEYS
    assert out["dampers"] == ["rd1005"] and (out["s_l"], out["s_f"]) == (7.25, 60.0)
    assert out["record"]["name"] == "el-centro-ns-nga" and out["record"]["scale"] == 0.4
    assert 0 < out["J1"] < 1 and 0 < out["J2"] < 1
    assert len(out["peak_drift"]) == len(out["peak_q"]) == len(out["peak_acc"]) == 3
    assert out["J3"] == out["peak_drift"][0] == out["peak_q"][0]
    assert out["J4"] == out["peak_acc"][0]
    assert out["steps"] == round(53.71 / 5e-4) and out["wall_s"] > 0
    assert out["units"]["J3"] == "m" and out["units"]["J4"] == "m/s2"
    # The command line runs what the Python API runs with the seed's RTHT scales (4.3.4).
    api = closed_loop.simulate(structures.presets.three_story(), [presets.rd1005()],
                               "passive-on", records.bundled("el-centro").scaled(0.4),
                               s_l=7.25, s_f=60.0)
    for k in ("J1", "J2", "J3", "J4", "J5", "J6"):
        assert out[k] == api.indices[k]


def test_simulate_file_record_reproduces_spec_notes_drift(shared_file):
    # SPEC-NOTES: passive-on, classic El Centro NS x 0.4, peak 1st-floor drift 1.09 cm.
    r = run(*SIM, "--record", str(shared_file(*CLASSIC)), "--units", "m/s2",
            "--dt-record", "0.02",
            "--scale", "0.4", "--json")
    assert r.exit_code == 0, r.stderr
    out = json.loads(r.stdout)
    assert 100 * out["J3"] == pytest.approx(1.09, abs=0.005)
    assert out["record"]["source"].startswith("file ")


def test_simulate_table_and_six_story():
    r = run(*EL_CENTRO_04[:-1])
    assert r.exit_code == 0, r.stderr
    assert "J3  peak 1st-floor drift (m)" in r.stdout and "floor 3" in r.stdout
    r = run("simulate", "--structure", "six-story", "--controller", "passive-off",
            "--record", "el-centro", "--scale", "0.4", "--json")
    assert r.exit_code == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["dampers"] == ["six-story", "six-story"] and len(out["peak_drift"]) == 6
    assert len(out["peak_force"]) == 2 and (out["s_l"], out["s_f"]) == (1.0, 1.0)


@pytest.mark.parametrize("args, code, words", [
    (["--record", "nope"], 2, ["'nope'", "bundled: el-centro"]),
    (["--record", "missing/acc.txt"], 2, ["record file not found"]),
    (["--record", "el-centro", "--units", "g"], 2, ["--units applies to record files"]),
    (["--record", "el-centro", "--units", "furlong"], 2, ["--units", "furlong"]),
    (["--record", "el-centro", "--dt", "nan"], 2, ["--dt", "not a finite number"]),
    (["--record", "el-centro", "--dt", "-1"], 2, ["--dt", "must be > 0"]),
    (["--record", "el-centro", "--dt", "0.1"], 2, ["option --dt", "stability limit"]),
    (["--record", "el-centro", "--scale", "abc"], 2, ["--scale", "not a number"]),
    (["--record", "el-centro", "--damper", "foo"], 2, ["--damper", "foo"]),
    (["--record", "el-centro", "--damper", "rd1005", "--damper", "rd1005"], 2,
     ["--damper given 2 times"]),
    (["--record", "el-centro", "--actuator", "warp"], 2, ["--actuator"]),
    ([], 2, ["Missing option '--record'"]),
])
def test_simulate_bad_input_is_one_line(args, code, words):
    assert_one_line_error(run(*SIM, *args), code, *words)


def test_simulate_record_file_errors(text_record, tmp_path):
    base = [*SIM, "--record", str(text_record)]
    assert_one_line_error(run(*base, "--dt-record", "0.01"), 2, "acc.txt",
                          "option --units is required")
    assert_one_line_error(run(*base, "--units", "gal"), 2, "option --dt-record is required")
    nan = tmp_path / "nan.txt"
    nan.write_text("0.0\n1.0\nnan\n2.0\n")
    assert_one_line_error(run(*SIM, "--record", str(nan), "--units", "g", "--dt-record",
                              "0.01"), 2, "nan.txt", "non-finite")
    assert_one_line_error(run(*SIM, "--record", str(tmp_path)), 2, "a directory")
    with resources.as_file(AT2) as at2:
        assert_one_line_error(run(*SIM, "--record", str(at2), "--units", "m/s2"), 2,
                              "contradicts the header's units 'g'")


def test_simulate_refuses_base_isolated():
    assert_one_line_error(
        run("simulate", "--structure", "base-isolated", "--controller", "passive-on",
            "--record", "el-centro"), 2, "absolute coordinates", "three-story or six-story")


def test_simulate_rtht_actuator():
    ideal = json.loads(run(*EL_CENTRO_04).stdout)
    r = run(*EL_CENTRO_04, "--actuator", "rtht")
    assert r.exit_code == 0, r.stderr
    out = json.loads(r.stdout)
    assert (out["actuator"], out["compensator"]) == ("rtht", True)
    # The compensated actuator (4.30-4.35) tracks x_r1 / S_L closely: the peak drift moves
    # by well under 2 % from the ideal actuator's (0.4 % when written).
    assert out["J3"] == pytest.approx(ideal["J3"], rel=0.02)
    r = run(*EL_CENTRO_04, "--actuator", "rtht", "--no-compensator")
    assert r.exit_code == 0 and json.loads(r.stdout)["compensator"] is False
    assert_one_line_error(
        run("simulate", "--structure", "six-story", "--controller", "passive-on", "--record",
            "el-centro", "--actuator", "rtht"), 2, "three-story RTHT test")


def test_divergence_is_a_runtime_error(monkeypatch):
    def diverge(*args, **kwargs):
        raise DivergenceError("simulation diverged at t = 3.38 s: state component 0 = NaN",
                              t=3.38)

    monkeypatch.setattr(closed_loop, "simulate", diverge)
    assert_one_line_error(run(*EL_CENTRO_04), 1, "diverged at t = 3.38 s", "smaller --dt")


def test_records_list_and_inspect(text_record):
    r = run("records", "list", "--json")
    assert r.exit_code == 0, r.stderr
    rows = json.loads(r.stdout)
    assert {"el-centro-ns-nga", "loma-prieta-cls000", "northridge-syl032"} <= {
        row["name"] for row in rows}
    r = run("records", "list")
    assert r.exit_code == 0 and "el-centro-ns-nga" in r.stdout and "el-centro " in r.stdout
    r = run("records", "inspect", "el-centro", "--json")
    assert r.exit_code == 0, r.stderr
    info = json.loads(r.stdout)
    assert (info["name"], info["npts"], info["dt"], info["units"]) == (
        "el-centro-ns-nga", 5372, 0.01, "g")
    assert info["duration"] == pytest.approx(53.71, rel=1e-12)
    assert info["pga_g"] == pytest.approx(0.281, abs=5e-4)  # tabulated PGA (BUNDLED)
    assert info["pga_m_s2"] == pytest.approx(info["pga_g"] * 9.80665, rel=1e-12)
    r = run("records", "inspect", str(text_record), "--units", "gal", "--dt-record", "0.01",
            "--json")
    info = json.loads(r.stdout)
    assert (info["npts"], info["units"], info["dt"]) == (4, "cm/s2", 0.01)
    assert info["pga_m_s2"] == pytest.approx(0.30, rel=1e-12)  # 30 gal
    r = run("records", "inspect", "loma-prieta")
    assert r.exit_code == 0 and "PGA" in r.stdout and "m/s2" in r.stdout


def test_records_errors(text_record, tmp_path):
    assert_one_line_error(run("records", "inspect", "nope"), 2, "no bundled record")
    assert_one_line_error(run("records", "inspect", str(text_record), "--dt-record", "0.01"),
                          2, "option --units is required")
    assert_one_line_error(run("records", "inspect", "el-centro", "--dt-record", "0.02"), 2,
                          "--dt-record applies to record files")
    assert_one_line_error(run("records", "plot", "el-centro"), 2, "Missing option '--out'")
    assert_one_line_error(run("records", "plot", "el-centro", "--out", str(tmp_path / "a.xyz")),
                          2, "not an image format")
    blocker = tmp_path / "file"
    blocker.write_text("")
    assert_one_line_error(run("records", "plot", "el-centro", "--out",
                              str(blocker / "x.png")), 1, "cannot write")


def test_records_plot_writes_png(tmp_path):
    out = tmp_path / "sub" / "el-centro.png"
    r = run("records", "plot", "el-centro", "--out", str(out), "--ground-motion")
    assert r.exit_code == 0, r.stderr
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000


def test_every_option_is_documented():
    def commands(cmd, path):
        yield path, cmd
        if isinstance(cmd, click.Group):
            for name, sub in cmd.commands.items():
                yield from commands(sub, f"{path} {name}")

    for path, cmd in commands(cli, "mrctl"):
        assert cmd.help, path
        for p in cmd.params:
            if isinstance(p, click.Option):
                assert p.help, f"{path} {p.opts}"
        r = run(*path.split()[1:], "--help")
        assert r.exit_code == 0 and "Usage: mrctl" in r.stdout, path


def _console_script() -> list[str]:
    beside = Path(sys.executable).with_name("mrctl")
    found = str(beside) if beside.exists() else shutil.which("mrctl")
    assert found, "the `mrctl` console script is not installed: maturin develop / pip install ."
    return [found]


def test_console_script_subprocess(text_record):
    env = {**os.environ, "PYTHONWARNINGS": "ignore"}
    p = subprocess.run([*_console_script(), *EL_CENTRO_04], capture_output=True, text=True,
                       timeout=120, env=env)
    assert p.returncode == 0, p.stderr
    out = json.loads(p.stdout)
    assert out["J1"] < 1 and out["J2"] < 1 and out["steps"] == 107420
    p = subprocess.run([*_console_script(), "records", "inspect", str(text_record)],
                       capture_output=True, text=True, timeout=120, env=env)
    assert p.returncode == 2 and p.stdout == ""
    assert p.stderr.count("\n") == 1 and p.stderr.startswith("mrctl: error: ")
    p = subprocess.run([sys.executable, "-m", "mrctl.cli.main", "--version"],
                       capture_output=True, text=True, timeout=120, env=env)
    assert p.returncode == 0 and p.stdout.strip().startswith("mrctl ")
    assert callable(cli_main.main)
