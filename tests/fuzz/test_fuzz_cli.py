"""Fuzz the command line through click's CliRunner: any argv built from the options'
vocabulary ends with exit 0, or exit 1/2 and one line ``mrctl: error: ...`` on stderr;
never a traceback, never an "internal error" (an exception mrctl did not expect)."""

from __future__ import annotations

import inspect
import os

import pytest
from click.testing import CliRunner
from hypothesis import strategies as st

from mrctl.cli.main import cli

from fuzzkit import fuzz


def _runner() -> CliRunner:
    if "mix_stderr" in inspect.signature(CliRunner).parameters:
        return CliRunner(mix_stderr=False)
    return CliRunner()


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("cli")
    (d / "acc.txt").write_text("0.0\n12.5\n-30.0\n4.0\n")
    (d / "bin.dat").write_bytes(b"\x00\x01\xff" * 50)
    (d / "test.csv").write_text("t,x,f\n" + "\n".join(f"{i * 1e-3},{(i % 7) * 1e-3},{i % 5}"
                                                      for i in range(40)))
    (d / "case.toml").write_text('[structure]\npreset = "three-story"\n[controller]\n'
                                 'name = "passive-on"\n[excitation]\nfile = "/etc/passwd"\n')
    (d / "deep.toml").write_bytes(b"a = " + b"[" * 3000 + b"]" * 3000)
    (d / "binary.toml").write_bytes(b"\xff\xfe\x00\x01" * 20)
    out = {k: str(d / k) for k in ("acc.txt", "bin.dat", "test.csv", "case.toml", "deep.toml",
                                   "binary.toml")}
    out["dir"] = str(d)
    out["out"] = str(d / "out" / "x.png")
    if hasattr(os, "mkfifo"):
        os.mkfifo(d / "fifo")
        out["fifo"] = str(d / "fifo")
    return out


FILE_KEYS = ["acc.txt", "bin.dat", "test.csv", "case.toml", "deep.toml", "binary.toml", "dir",
             "fifo"]
WORDS = ["el-centro", "loma-prieta", "x", "", "-1", "0", "1e-300", "1e300", "nan", "inf", "5",
         "0.4", "g", "gal", "furlong", "rk4", "dopri5", "passive-on", "uncontrolled",
         "three-story", "six-story", "/dev/zero", "/dev/null", "/etc/passwd", "--", "-",
         "\x00", "é", "a" * 300, "samples=1", "samples=10000000000000", "samples=x",
         "stiffness=10 %", "records=x", "seed=-1", "=", "bogus=1"]
COMMANDS = {
    "records list": ["--json", "--bogus"],
    "records inspect": ["@file", "@word", "--units", "--dt", "--json"],
    "records plot": ["@file", "@word", "--out", "--scale", "--units", "--dt"],
    "simulate": ["--structure", "--controller", "--record", "--scale", "--units", "--dt-record",
                 "--v-max", "--method", "--substeps", "--json", "--case", "@word"],
    "batch": ["@file", "@word", "--sweep", "--sweep", "--no-progress", "--json", "--list",
              "--threads"],
    "identify": ["--model", "--data", "--columns", "--units", "--voltage", "--starts", "--json"],
    "qft": ["--bogus", "@word"],
    "reproduce": ["--bogus", "--only"],
    "": ["--allow-path", "--version", "--help", "--bogus", "@word"],
}
#: Options whose value must stay cheap: the engine's memory pre-check for a tiny --dt is
#: the next pass's (issue 16, item 1), so --dt itself is left out of this fuzz.
VALUES = {"--dt-record": ["0.01", "0", "-1", "nan", "x", "1e-300"],
          "--substeps": ["1", "0", "2", "x", "10000000"],
          "--starts": ["1", "0", "x"],
          "--threads": ["1", "0", "x"],
          "--model": ["bingham", "x", ""],
          "--columns": ["t,x,f", "t,x", "q", ""],
          "--method": ["rk4", "dopri5", "euler"]}


@st.composite
def argvs(draw, files):
    cmd = draw(st.sampled_from(sorted(COMMANDS)))
    argv = cmd.split()
    if cmd == "" and draw(st.booleans()):
        argv += ["--allow-path", draw(st.sampled_from([files["dir"], "/nonexistent", "x"]))]
        cmd = draw(st.sampled_from(sorted(c for c in COMMANDS if c)))
        argv += cmd.split()
    for tok in draw(st.lists(st.sampled_from(COMMANDS[cmd]), max_size=6)):
        if tok == "@file":
            key = draw(st.sampled_from(FILE_KEYS))
            argv.append(files.get(key, files["dir"]))
        elif tok == "@word":
            argv.append(draw(st.sampled_from(WORDS)))
        elif tok.startswith("--") and tok not in ("--json", "--list", "--no-progress",
                                                    "--version", "--help"):
            argv.append(tok)
            pool = VALUES.get(tok, WORDS + [files.get(k, files["dir"]) for k in FILE_KEYS]
                              + [files["out"]])
            if tok == "--substeps" and "--method" not in argv:
                pool = ["1", "0", "x"]
            if draw(st.integers(0, 9)):
                argv.append(draw(st.sampled_from(pool)))
        else:
            argv.append(tok)
    if argv[:1] == ["simulate"] and "--case" not in argv:
        # a full record at the default step is a real run: keep it to the cheap building
        argv += ["--structure", "three-story", "--controller", "passive-on"]
    return argv


@fuzz(data=st.data())
def test_cli_argv(files, data):
    argv = data.draw(argvs(files), label="argv")
    result = _runner().invoke(cli, argv, prog_name="mrctl")
    assert result.exit_code in (0, 1, 2), (argv, result.exit_code, result.output)
    if result.exception is not None:
        assert isinstance(result.exception, SystemExit), (argv, repr(result.exception))
    err = result.stderr
    assert "Traceback" not in err and "internal error" not in err, (argv, err)
    if result.exit_code != 0:
        lines = [ln for ln in err.splitlines() if not ln.startswith("runs")]
        assert len(lines) == 1 and lines[0].startswith("mrctl: error: "), (argv, err)
        assert "root:x" not in err, (argv, err)
