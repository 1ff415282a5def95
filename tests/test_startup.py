"""Starting quickly (issue 13): ``import mrctl``, the command line and ``mrctl.simulate``
do not import the heavy optional libraries (scipy.signal, matplotlib, pandas, dask,
xarray) until a function needs them. No timing here: the modules loaded are what a test
can check; the times are measured by benches/bench_startup.py."""

from __future__ import annotations

import importlib
import json
import subprocess
import sys

import pytest
from click.testing import CliRunner

HEAVY = ("scipy.signal", "scipy.optimize", "scipy.stats", "matplotlib", "pandas", "dask",
         "xarray", "pyarrow")


def loaded_after(code: str) -> list[str]:
    """The HEAVY modules a fresh interpreter has imported after running ``code``."""
    probe = (f"{code}\nimport json, sys\n"
             f"print(json.dumps([m for m in {HEAVY!r} if m in sys.modules]))")
    out = subprocess.run([sys.executable, "-c", probe], check=True, capture_output=True,
                         text=True).stdout
    return json.loads(out.splitlines()[-1])


@pytest.mark.parametrize("code", [
    "import mrctl",
    "import mrctl.cli.main",
    "from mrctl import simulate, records, structures; from mrctl.dampers import presets",
    "import mrctl.cli.simulate",
])
def test_no_heavy_import(code):
    assert loaded_after(code) == []


def test_import_mrctl_loads_no_numerics():
    # the package itself is lazy: numpy and scipy load with the first subpackage used
    assert loaded_after("import mrctl; import sys; assert 'numpy' not in sys.modules, "
                        "sorted(sys.modules)") == []


def test_lazy_attributes_work():
    import mrctl

    assert mrctl.simulate is mrctl.closed_loop.simulate
    assert mrctl.load is mrctl.io.load
    for name in mrctl.__all__:
        assert getattr(mrctl, name) is not None
        assert name in dir(mrctl)
    with pytest.raises(AttributeError, match="no attribute 'nonexistent'"):
        mrctl.nonexistent  # noqa: B018


def test_command_summaries_match_the_commands():
    from mrctl.cli import main

    for name, (module, summary) in main.COMMANDS.items():
        cmd = getattr(importlib.import_module(f"mrctl.cli.{module}"), name)
        assert cmd.get_short_help_str(10_000) == summary, name


def test_help_lists_every_command():
    from mrctl.cli.main import COMMANDS, cli

    res = CliRunner().invoke(cli, ["--help"])
    assert res.exit_code == 0
    listed = [line.split()[0] for line in res.output.split("Commands:")[1].splitlines()
              if line.strip()]
    assert listed == sorted(COMMANDS)
    # and a command runs through the lazy group
    res = CliRunner().invoke(cli, ["records", "--help"])
    assert res.exit_code == 0 and "records [OPTIONS]" in res.output


def prefixes_loaded_after(code: str, prefixes: tuple[str, ...]) -> list[str]:
    """The top-level names among ``prefixes`` of the modules a fresh interpreter has
    imported after running ``code`` (``SystemExit`` of a command line ignored)."""
    body = "\n".join("    " + line for line in code.splitlines())
    probe = (f"try:\n{body}\nexcept SystemExit:\n    pass\nimport json, sys\n"
             f"print(json.dumps(sorted({{p for p in {prefixes!r} for m in sys.modules "
             f"if m == p or m.startswith(p + '.')}})))")
    out = subprocess.run([sys.executable, "-c", probe], check=True, capture_output=True,
                         text=True).stdout
    return json.loads(out.splitlines()[-1])


def test_help_loads_no_numerics():
    # `mrctl --help` lists the commands from COMMANDS: no numpy, no case machinery
    # (the --allow-path context variable lives in mrctl._files for that reason)
    code = "from mrctl.cli.main import main\nmain(['--help'])"
    assert prefixes_loaded_after(code, ("numpy", "scipy", "mrctl.cases",
                                        "mrctl.closed_loop")) == []


def test_simulate_of_a_preset_loads_no_scipy():
    # the 3-story El Centro run of the command line builds its structure, record and
    # passive controller with numpy alone: scipy.linalg (~0.2 s to import) is imported
    # by the functions that need it (modal analysis, Riccati designs, baseline fit)
    code = ("from mrctl.cli.main import main\n"
            "main(['simulate', '--structure', 'three-story', '--controller', 'passive-on',"
            " '--record', 'el-centro'])")
    assert prefixes_loaded_after(code, ("scipy", "matplotlib", "pandas", "xarray",
                                        "dask")) == []


def test_scipy_linalg_still_there_when_needed():
    # the deferred imports are real: a Riccati design and a modal analysis run
    code = ("from mrctl.structures import presets\nfrom mrctl.controllers import lqg\n"
            "s = presets.three_story()\nlqg.lqr_design(s, regulator='discrete', period=1e-3)\n"
            "lqg.lqr_design(s)\ns.modes()")
    assert prefixes_loaded_after(code, ("scipy",)) == ["scipy"]
