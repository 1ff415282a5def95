"""Fuzz the command line through click's CliRunner: any argv built from the options'
vocabulary ends with exit 0, or exit 1/2 and one line ``mrctl: error: ...`` on stderr;
never a traceback, never an "internal error" (an exception mrctl did not expect)."""

from __future__ import annotations

import inspect
import os

import pytest
from click.testing import CliRunner
from fuzzkit import fuzz
from hypothesis import strategies as st

from mrctl.cli.main import cli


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
             "fifo", "out"]
WORDS = ["el-centro", "loma-prieta", "x", "", "-1", "0", "1e-300", "1e300", "nan", "inf", "5",
         "0.4", "g", "gal", "furlong", "rk4", "dopri5", "passive-on", "uncontrolled",
         "three-story", "six-story", "/dev/zero", "/dev/null", "/etc/passwd", "--", "-",
         "\x00", "\u00e9", "a" * 300, "--bogus"]
SWEEPS = ["samples=1", "samples=2", "samples=0", "samples=10000000000000", "samples=x",
          "stiffness=10 %", "stiffness=10", "damping=200 %", "records=el-centro", "records=x",
          "controllers=passive-off", "controllers=", "seed=-1", "seed=3", "=", "bogus=1"]
#: Per command: (required options, each with its pool; optional options with theirs).
#: --dt of simulate is left out: the engine's memory pre-check for a tiny step is the
#: next pass's (issue 16, item 1), and a tiny step would abort this process.
NUM = ["0.01", "0", "-1", "nan", "inf", "x", "1e-300", "1e300", "5"]
REC = ["el-centro", "northridge", "x", "@acc.txt", "@bin.dat", "@dir", "@fifo", "/dev/zero",
       "/etc/passwd", ""]
COMMANDS = {
    "records list": ([], {"--json": None, "--bogus": None}),
    "records inspect": ([("", REC)], {"--units": ["g", "gal", "furlong", ""], "--dt": NUM,
                                      "--dt-record": NUM, "--column": ["0", "1", "x", "-1"],
                                      "--values-per-line": ["1", "5", "0", "x"],
                                      "--json": None}),
    "records plot": ([("", REC), ("--out", ["@out", "@dir", "x.xyz", "/dev/null"])],
                     {"--units": ["g", "x"], "--dt": NUM, "--scale": NUM,
                      "--ground-motion": None}),
    "simulate": ([("--structure", ["three-story", "x", ""]),
                  ("--controller", ["passive-on", "uncontrolled", "passive-off", "x"]),
                  ("--record", REC)],
                 {"--scale": NUM, "--units": ["g", "gal", "x"], "--dt-record": NUM,
                  "--v-max": NUM, "--s-l": NUM, "--method": ["rk4", "dopri5", "x"],
                  "--damper": ["rd1005", "x"], "--actuator": ["ideal", "rtht", "x"],
                  "--json": None}),
    "simulate --case": ([("", ["@case.toml", "@deep.toml", "@binary.toml", "@bin.dat",
                               "@fifo", "@dir", "three-story-passive-on-el-centro", "x",
                               "/dev/zero"])],
                        {"--controller": ["passive-off", "x"], "--record": REC,
                         "--json": None, "--dt": ["0.01"]}),
    "batch": ([("", ["three-story-monte-carlo", "@case.toml", "@deep.toml", "@bin.dat",
                     "@fifo", "x"]), ("--sweep", ["samples=1"]), ("--no-progress", None)],
              {"--sweep": SWEEPS, "--json": None, "--threads": ["1", "0", "x"],
               # only malformed addresses: a well-formed one would wait for its scheduler
               "--scheduler": ["tcp://localhost:99999", "ftp://h:1", "tcp://:1", "h:x", ""],
               "--tls-cert": ["@acc.txt", "@dir", "@fifo"],
               "--out": ["@out", "@dir"], "--list": None}),
    "identify": ([("--model", ["bingham", "bouc-wen", "x"]),
                  ("--data", ["@test.csv", "@bin.dat", "@fifo", "@dir", "/dev/zero", "x"]),
                  ("--columns", ["t,x,f", "t,x", "q", ""]),
                  ("--units", ["s,mm,N", "s,m", "s,parsec,N", ""])],
                 {"--voltage": NUM, "--current": NUM, "--starts": ["1"], "--json": None,
                  "--decimate": ["1", "2", "0", "x"], "--transient": NUM}),
    "qft": ([], {"--bogus": None, "--help": None}),
    "reproduce": ([], {"--bogus": None, "--only": ["9.9"]}),
}


@st.composite
def argvs(draw, files):
    def value(pool):
        v = draw(st.sampled_from(pool))
        return files.get(v[1:], files["dir"]) if v.startswith("@") else v

    argv: list[str] = []
    if draw(st.integers(0, 4)) == 0:
        argv += ["--allow-path", draw(st.sampled_from([files["dir"], "/dev", "/nonexistent",
                                                       "x"]))]
    if draw(st.integers(0, 9)) == 0:
        argv.append(draw(st.sampled_from(["--version", "--help", "--traceback", "--bogus"])))
    cmd = draw(st.sampled_from(sorted(COMMANDS)))
    argv += cmd.split()
    required, optional = COMMANDS[cmd]
    for opt, pool in required:
        if draw(st.integers(0, 9)) == 0 and not (cmd == "batch" and opt == "--sweep"):
            continue  # sometimes leave a required one out (not the batch's small sweep)
        if opt:
            argv.append(opt)
        if pool is not None:
            argv.append(value(pool))
    for opt in draw(st.lists(st.sampled_from(sorted(optional)), max_size=4)):
        argv.append(opt)
        if optional[opt] is not None and draw(st.integers(0, 9)):
            argv.append(value(optional[opt]))
    if draw(st.integers(0, 9)) == 0:
        argv.insert(draw(st.integers(0, len(argv))), draw(st.sampled_from(WORDS)))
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
        # the progress bar ("runs") and a documented warning ("warning: --dt is
        # deprecated ...") may precede the one error line
        lines = [ln for ln in err.splitlines() if not ln.startswith(("runs", "warning: "))]
        assert len(lines) == 1 and lines[0].startswith("mrctl: error: "), (argv, err)
        assert "root:x" not in err, (argv, err)
