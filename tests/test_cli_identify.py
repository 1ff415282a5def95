"""``mrctl identify``: JSON keys, units and columns, one-line errors, exit codes."""

import inspect
import json

import numpy as np
import pytest
from click.testing import CliRunner

from mrctl.cli.main import cli


@pytest.fixture(scope="module")
def utfsm(shared_file):
    """The UTFSM 2022 sinusoidal tests (folder)."""
    return shared_file("mr_damper", "utfsm2022_sinusoidal")


def run(*args):
    kw = {"mix_stderr": False} if "mix_stderr" in inspect.signature(CliRunner).parameters else {}
    return CliRunner(**kw).invoke(cli, list(args), prog_name="mrctl")


def _file(tmp_path, t=None):
    t = np.arange(0.0, 2.0, 0.005) if t is None else t
    w = 2 * np.pi * 1.0
    x, xd = 10 * np.sin(w * t), 10 * w * np.cos(w * t)  # mm, mm/s
    f = 300 * np.tanh(xd / 5) + 2.0 * xd  # N
    p = tmp_path / "test.txt"
    np.savetxt(p, np.column_stack([t, x, xd, f]))
    return p


def test_identify_json_on_a_utfsm_test(utfsm):
    r = run("identify", "--model", "bingham", "--data", str(utfsm / "25mm0x5Hz1A.txt"),
            "--columns", "t,x,xdot,f", "--units", "s,mm,mm/s,N", "--current", "1",
            "--starts", "1", "--json")
    assert r.exit_code == 0, r.output + r.stderr
    out = json.loads(r.stdout)
    assert {"E_t", "E_x", "E_xdot", "params", "stderr", "status", "converged"} <= set(out)
    assert out["E_t"] == pytest.approx(0.185, abs=0.002)
    assert set(out["params"]) >= {"f_ca", "c_0a", "f_0"}
    assert all(out["stderr"][k] > 0 for k in ("f_ca", "c_0a"))
    assert out["data"]["command"] == "1 A"


def test_identify_text_output_and_fix(tmp_path):
    p = _file(tmp_path)
    r = run("identify", "--model", "suspension-tanh", "--data", str(p), "--columns",
            "t,x,xdot,f", "--units", "s,mm,mm/s,N", "--voltage", "0", "--fix", "p=0",
            "--starts", "1")
    assert r.exit_code == 0, r.output + r.stderr
    assert "E_t =" in r.stdout and "f_c2" in r.stdout


@pytest.mark.parametrize("args, message", [
    (["--units", "s,mm,N"], "units"),
    (["--units", "s,mm,mm/s,parsec"], "not a unit of `f`"),
    (["--columns", "t,x,xdot,q"], "unknown role"),
])
def test_identify_bad_input_is_one_line_exit_2(tmp_path, args, message):
    p = _file(tmp_path)
    base = {"--columns": "t,x,xdot,f", "--units": "s,mm,mm/s,N"}
    base.update(dict(zip(args[::2], args[1::2])))
    flat = [a for kv in base.items() for a in kv]
    r = run("identify", "--model", "bingham", "--data", str(p), *flat, "--voltage", "0")
    assert r.exit_code == 2
    assert message in r.stderr and r.stderr.count("\n") == 1


def test_identify_non_monotonic_time_and_missing_file(tmp_path):
    t = np.arange(0.0, 2.0, 0.005)
    t[50] = t[49]
    p = _file(tmp_path, t)
    r = run("identify", "--model", "bingham", "--data", str(p), "--columns", "t,x,xdot,f",
            "--units", "s,mm,mm/s,N", "--voltage", "0")
    assert r.exit_code == 2 and "not strictly increasing" in r.stderr
    r = run("identify", "--model", "bingham", "--data", str(tmp_path / "nope.txt"),
            "--columns", "t,x,xdot,f", "--units", "s,mm,mm/s,N", "--voltage", "0")
    assert r.exit_code == 2 and "not found" in r.stderr
