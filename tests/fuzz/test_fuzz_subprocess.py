"""The abort-type cases of issue 16 through the real console script: each must end by
itself with exit 2 (or 1) and one line ``mrctl: error: ...``; a process killed by a
signal (SIGABRT of a failed allocation, SIGKILL of the OOM killer) or one that does not
end within the hang bound (a FIFO read, ``/dev/zero``) fails the test."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest

HANG_S = float(os.environ.get("MRCTL_FUZZ_HANG_S", "60")) * 2


def _mrctl() -> list[str]:
    beside = Path(sys.executable).with_name("mrctl")
    found = str(beside) if beside.exists() else shutil.which("mrctl")
    return [found] if found else [sys.executable, "-m", "mrctl.cli.main"]


def run(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONWARNINGS": "ignore"}
    env.pop("MRCTL_ALLOW_PATH", None)
    try:
        p = subprocess.run([*_mrctl(), *args], capture_output=True, text=True,
                           timeout=HANG_S, env=env, cwd=cwd)
    except subprocess.TimeoutExpired:
        pytest.fail(f"mrctl {' '.join(args)} did not end within {HANG_S:g} s: a hang")
    if p.returncode < 0:
        pytest.fail(f"mrctl {' '.join(args)} was killed by signal "
                    f"{signal.Signals(-p.returncode).name}: {p.stderr[-500:]}")
    return p


def assert_error(p: subprocess.CompletedProcess, code: int, *words: str) -> None:
    assert p.returncode == code, (p.returncode, p.stdout, p.stderr)
    lines = p.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("mrctl: error: "), p.stderr
    for w in words:
        assert w in lines[0], (w, lines[0])


@pytest.fixture(scope="module")
def folder(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("abuse")
    (d / "deep.toml").write_bytes(b"a = " + b"[" * 3000 + b"]" * 3000)
    (d / "binary.toml").write_bytes(b"\xff\xfe\x00\x01[case]" * 20)
    head = ('[structure]\npreset = "three-story"\n[controller]\nname = "passive-on"\n'
            '[excitation]\nunits = "g"\ndt = "0.01 s"\n')
    (d / "passwd.toml").write_text(head + 'file = "/etc/passwd"\n')
    (d / "zero.toml").write_text(head + 'file = "/dev/zero"\n')
    if hasattr(os, "mkfifo"):
        os.mkfifo(d / "fifo")
    return d


@pytest.mark.skipif(not Path("/dev/zero").exists(), reason="no /dev/zero")
def test_record_dev_zero_and_fifo(folder):
    assert_error(run("records", "inspect", "/dev/zero", "--units", "g", "--dt-record", "0.01"), 2,
                 "character device")
    if (folder / "fifo").exists():
        assert_error(run("simulate", "--structure", "three-story", "--controller", "passive-on",
                         "--record", str(folder / "fifo"), "--units", "g", "--dt-record",
                         "0.01"), 2, "named pipe")


def test_case_files_that_broke_the_parser(folder):
    assert_error(run("simulate", "--case", str(folder / "deep.toml")), 2, "nested")
    assert_error(run("simulate", "--case", str(folder / "binary.toml")), 2, "UTF-8")


def test_case_files_cannot_read_the_machine(folder):
    p = run("simulate", "--case", str(folder / "passwd.toml"))
    assert_error(p, 2, "outside the folders", "--allow-path")
    assert "root:" not in p.stderr
    if Path("/dev/zero").exists():
        assert_error(run("--allow-path", "/dev", "simulate", "--case",
                         str(folder / "zero.toml")), 2, "character device")


def test_huge_sweep_is_a_setting_error():
    assert_error(run("batch", "three-story-monte-carlo", "--sweep", "samples=10000000000000",
                     "--no-progress"), 2, "max_runs")


def test_tiny_dt_does_not_abort():
    assert_error(run("simulate", "--structure", "three-story", "--controller", "passive-on",
                     "--record", "el-centro", "--dt", "1e-12"), 2)
