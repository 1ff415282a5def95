"""What makes ``mrctl reproduce`` quicker must not change a number (issue 13): fits on
several threads equal the serial fit bit for bit, the fit cache is keyed by the code as
well as the inputs, and the command reports its wall and CPU time per section. No
timing thresholds here: benches/bench_reproduce.py measures the times."""

from __future__ import annotations

import numpy as np
import pytest
from click.testing import CliRunner

from mrctl import report
from mrctl.cli.main import cli
from mrctl.exceptions import ParameterError
from mrctl.identify import fit_model
from mrctl.report import cache, table_3_1


@pytest.fixture(scope="module")
def test_data():
    return table_3_1.synthetic_test()


@pytest.mark.parametrize("form, starts", [("bingham", 2), ("bouc-wen", 2)])
def test_fit_on_threads_is_the_serial_fit(test_data, form, starts):
    one = fit_model(form, test_data, seed=0, starts=starts)
    two = fit_model(form, test_data, seed=0, starts=starts, workers=2)
    assert one.params == two.params and one.nfev == two.nfev and one.status == two.status
    assert one.start_costs == two.start_costs
    assert np.array_equal(one.predict(test_data), two.predict(test_data))


def test_fit_workers_must_be_positive(test_data):
    with pytest.raises(ParameterError, match="workers"):
        fit_model("bingham", test_data, workers=0)


def test_cache_key_holds_the_code(monkeypatch):
    a = np.arange(3.0)
    key = cache.input_hash(a, "gavin")
    assert key == cache.input_hash(a.copy(), "gavin") != cache.input_hash(a, "bingham")
    monkeypatch.setattr(cache, "_CODE", ["other code"])
    assert cache.input_hash(a, "gavin") != key  # changed code: the fits are recomputed


def test_code_version_covers_the_package():
    v = cache.code_version()
    assert len(v) == 64 and v == cache.code_version()


def test_reproduce_reports_wall_and_cpu_per_section(tmp_path):
    res = report.reproduce(tmp_path, only=["7.3", "6.2"], workers=2)
    assert set(res.section_wall_s) == {"7.3", "6.2"}
    assert res.cpu_s > 0 and res.wall_s > 0
    assert "s of CPU)" in (tmp_path / "report.md").read_text()
    out = CliRunner().invoke(cli, ["reproduce", "--out", str(tmp_path / "cli"), "--only",
                                   "7.3", "--no-progress"])
    assert out.exit_code == 0, out.output
    assert "s of CPU" in out.output
    line = next(ln for ln in out.output.splitlines() if ln.strip().startswith("7.3"))
    float(line.split()[2])  # the section's wall time


def test_readme_time_of_reproduce_is_the_measured_one():
    # the README's figure is written by benches/bench_reproduce.py from its fragment
    import importlib.util
    import json
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    spec = importlib.util.spec_from_file_location("bench_reproduce",
                                                  root / "benches" / "bench_reproduce.py")
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    fragment = json.loads((root / "docs" / "benchmarks" / "reproduce.json").read_text())
    text = (root / "README.md").read_text()
    a, b = text.index(bench.MARK[0]) + len(bench.MARK[0]), text.index(bench.MARK[1])
    assert text[a:b] == bench.readme_sentence(fragment)


@pytest.mark.parametrize("given, expected", [(None, "1"), ("3", "3")])
def test_reproduce_command_runs_one_blas_thread_unless_told(given, expected):
    import os
    import subprocess
    import sys

    env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_NUM_THREADS"}
    if given is not None:
        env["OPENBLAS_NUM_THREADS"] = given
    code = ("import os, mrctl.cli.main as m; m.cli.get_command(None, 'reproduce'); "
            "print(os.environ['OPENBLAS_NUM_THREADS'])")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                         text=True, check=True).stdout.split()
    assert out[-1] == expected
