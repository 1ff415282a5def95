"""`mrctl reproduce --data DIR` (and MRCTL_DATA) from an installed, non-editable copy: a
wheel built by `maturin build`, installed with `pip install --no-deps --target` into a
temporary folder outside the repository, run from there. The real-data rows must come
from the data folder given, not from a path relative to the package's files.

The wheel build reuses the workspace's release target (seconds once `maturin develop
--release` or `pip install .` has built it); the report runs the records section only,
the cheapest one that reads the data folder."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import data_root

ROOT = Path(__file__).resolve().parents[1]
DATA = data_root().resolve()  # ../shared/data, or $MRCTL_DATA
CLASSIC = DATA / "ground_motions" / "reference" / "elcentro1940_NS_classic_dt0.02_mps2.txt"

needs_data = pytest.mark.skipif(not CLASSIC.is_file(),
                                reason=f"{CLASSIC} is not present (set MRCTL_DATA)")


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> Path:
    """The folder holding an installed (non-editable) copy of mrctl."""
    maturin = shutil.which("maturin")
    if maturin is None:
        pytest.fail("maturin is needed to build the wheel (it is the build backend)")
    tmp = tmp_path_factory.mktemp("installed")
    out = subprocess.run([maturin, "build", "--release", "--out", str(tmp / "wheel")],
                         cwd=ROOT, capture_output=True, text=True, timeout=3600)
    assert out.returncode == 0, out.stderr[-2000:]
    wheel = next((tmp / "wheel").glob("mrctl-*.whl"))
    site = tmp / "site"
    pip = subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--no-deps",
                          "--disable-pip-version-check", "--target", str(site), str(wheel)],
                         capture_output=True, text=True, timeout=600)
    assert pip.returncode == 0, pip.stderr[-2000:]
    return site


def _mrctl(site: Path, cwd: Path, *args: str, env_data: str | None = None):
    env = {k: v for k, v in os.environ.items() if k != "MRCTL_DATA"}
    env["PYTHONPATH"] = str(site)
    if env_data is not None:
        env["MRCTL_DATA"] = env_data
    code = ("import sys, mrctl; from mrctl.cli.main import cli; "
            "print('MRCTL_FILE', mrctl.__file__, file=sys.stderr); "
            "cli(sys.argv[1:], prog_name='mrctl')")
    return subprocess.run([sys.executable, "-c", code, *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=1800)


@needs_data
def test_reproduce_data_from_an_installed_copy(installed, tmp_path):
    # --data: the classic El Centro row (the README's 5.52 / 4.31 / 1.09 cm) is computed.
    r = _mrctl(installed, tmp_path, "reproduce", "--out", str(tmp_path / "a"), "--only",
               "records", "--data", str(DATA), "--no-progress")
    assert r.returncode == 0, r.stderr[-3000:]
    used = r.stderr.split("MRCTL_FILE", 1)[1].split()[0]
    assert Path(used).resolve().is_relative_to(installed.resolve())  # not the repository
    md = (tmp_path / "a" / "report.md").read_text()
    row = next(ln for ln in md.splitlines() if "classic El Centro NS" in ln
               and ln.startswith("| El Centro"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[2:4] == ["5.52", "3.56"] and cells[4] == "4.31" and cells[5] == "1.09"
    assert json.loads((tmp_path / "a" / "report.json").read_text())["data"] == str(DATA)
    # MRCTL_DATA instead of --data: the same row.
    r = _mrctl(installed, tmp_path, "reproduce", "--out", str(tmp_path / "b"), "--only",
               "records", "--no-progress", env_data=str(DATA))
    assert r.returncode == 0, r.stderr[-3000:]
    assert row in (tmp_path / "b" / "report.md").read_text()


def test_reproduce_without_data_says_which_rows_and_the_command(installed, tmp_path):
    r = _mrctl(installed, tmp_path, "reproduce", "--out", str(tmp_path / "c"), "--only",
               "records", "--no-progress")
    assert r.returncode == 0, r.stderr[-3000:]
    md = (tmp_path / "c" / "report.md").read_text()
    assert "Not computed: the rows of the files not bundled: classic El Centro NS" in md
    assert "`mrctl reproduce --out DIR --data ../shared/data` (or set MRCTL_DATA)" in md
    bad = _mrctl(installed, tmp_path, "reproduce", "--out", str(tmp_path / "d"), "--data",
                 str(tmp_path / "nope"))
    assert bad.returncode == 2 and "--data" in bad.stderr and "Traceback" not in bad.stderr
