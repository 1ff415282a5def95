"""The seams of the engine (issue 12): one `mrctl.simulate` call crosses into the
extension once; a controller name reaches its Rust law through a short, typed path
(no kind strings, no upward import); the settings' defaults live in `mrctl.Settings`."""

from __future__ import annotations

import ast
import inspect
import re
from pathlib import Path

import numpy as np
import pytest

import mrctl
from mrctl import Settings, _core, controllers, records, structures
from mrctl.dampers import presets
from mrctl.exceptions import SettingError

ROOT = Path(__file__).resolve().parents[1]
PKG = Path(mrctl.__file__).resolve().parent  # the imported copy (editable or installed)
ENTRY_POINTS = ("simulate", "simulate_batch", "controller_samples", "ClosedLoop")


@pytest.fixture
def crossings(monkeypatch):
    """Count the calls of the extension's run entry points."""
    counts = {name: 0 for name in ENTRY_POINTS}
    for name in ENTRY_POINTS:
        real = getattr(_core, name)

        def counted(*args, _real=real, _name=name, **kw):
            counts[_name] += 1
            return _real(*args, **kw)

        monkeypatch.setattr(_core, name, counted)
    return counts


def short_record(seconds=3.0):
    rec = records.bundled("el-centro").scaled(0.4)
    n = int(round(seconds / rec.dt)) + 1
    return records.Record(rec.acc[:n], dt=rec.dt, units="m/s2", name="el-centro")


@pytest.mark.parametrize("name", ["passive-on", "clipped-optimal", "model-backstepping",
                                  "uncontrolled"])
def test_one_simulate_is_one_crossing(crossings, name):
    b, d = structures.presets.three_story(), [presets.rd1005()]
    r = mrctl.simulate(b, d, name, short_record(), s_l=7.25, s_f=60.0)
    assert crossings == {"simulate": 1, "simulate_batch": 0, "controller_samples": 0,
                         "ClosedLoop": 0}
    assert {"J1", "J2", "J3", "J4", "J5", "J6"} <= set(r.indices)
    if name == "uncontrolled":
        assert r.indices["J1"] == r.indices["J2"] == 1.0
    else:  # the reference's peaks come back from the same call
        assert {"peak_acc", "acc_rms", "J3", "J4"} <= set(r.extra["uncontrolled"])


def test_a_batch_is_one_crossing(crossings):
    b, d = structures.presets.three_story(), [presets.rd1005()]
    cases = [dict(structure=b, dampers=d, controller=c, excitation=short_record(),
                  s_l=7.25, s_f=60.0) for c in ("passive-off", "lyapunov", "bang-bang")]
    out = mrctl.simulate_batch(cases, threads=2)
    assert crossings["simulate_batch"] == 1 and crossings["simulate"] == 0
    assert len(out) == 3


def law_classes():
    """The compiled controller classes of the extension."""
    return {n: c for n, c in vars(_core).items()
            if isinstance(c, type) and "period" in dir(c) and n not in ("ClosedLoop",)}


def test_a_name_reaches_its_law_through_four_files(monkeypatch):
    """From the name (resolved by the registry the closed loop receives) to the Rust law,
    the files in between: the registry, the design's module(s) on the call stack when
    the law is built, and the binding's class file (the law itself is the fifth, the
    destination). Every registered controller that fits a building is traced."""
    stacks: dict[str, list[set[str]]] = {}
    for cls_name, cls in law_classes().items():
        def traced(*args, _cls=cls, _n=cls_name, **kw):
            files = {Path(f.filename).resolve() for f in inspect.stack()[1:]}
            stacks.setdefault(_n, []).append({str(f.relative_to(PKG)) for f in files
                                              if PKG in f.parents})
            return _cls(*args, **kw)
        monkeypatch.setattr(_core, cls_name, traced)
    three, six = structures.presets.three_story(), structures.presets.six_story()
    traced_names = 0
    for name in controllers.names():
        stacks.clear()
        for b, d in ((three, [presets.rd1005()]), (six, [presets.six_story_damper()] * 2)):
            try:
                c = controllers.make(name, b, d, v_max=5.0)
                break
            except mrctl.exceptions.MrctlError:
                continue
        else:
            continue
        if c._law is None:  # the uncontrolled structure has no law
            continue
        traced_names += 1
        # A composite (the estimator-fed law) builds its inner law first: trace the
        # outer one, the law the loop receives.
        law_name = type(c._law).__name__
        [files] = stacks[law_name]
        assert len(stacks) == 1 or name == "estimated", (name, sorted(stacks))
        rust = ROOT / "crates" / "mr_py" / "src" / "controllers"
        pyclass = [p for p in rust.glob("*.rs") if f'"{law_name}"' in p.read_text()]
        assert len(pyclass) == 1, law_name
        assert "controllers/_registry.py" in files
        assert len(files) + len(pyclass) <= 4, (name, sorted(files))
        assert not any(f.startswith("closed_loop/") for f in files)
    assert traced_names >= 12


def test_no_kind_strings_and_no_upward_import():
    # The bindings extract controllers by type: no ("kind", dict) descriptions.
    for p in (ROOT / "crates" / "mr_py" / "src").rglob("*.rs"):
        text = p.read_text()
        for kind in ("\"linear_feedback\"", "\"lyapunov\"", "\"bang_bang\"",
                     "\"sliding_mode\"", "\"adaptive_backstepping\"",
                     "\"suspension_backstepping\"", "\"passive\"", "\"scheduled\""):
            assert kind not in text, (p.name, kind)
        assert not re.search(r"fn (req|opt)<", text), p.name
    for p in (PKG / "controllers").glob("*.py"):
        assert "def _spec" not in p.read_text(), p.name
    # mrctl.closed_loop imports no controllers (names come through its registry).
    for p in (PKG / "closed_loop").glob("*.py"):
        for node in ast.walk(ast.parse(p.read_text())):
            if isinstance(node, ast.ImportFrom):
                module = ("." * node.level) + (node.module or "")
                assert "controllers" not in module, (p.name, module)
            if isinstance(node, ast.Import):
                assert not any("controllers" in a.name for a in node.names), p.name
    assert not hasattr(mrctl.closed_loop, "controller_from_name")
    assert not hasattr(mrctl.closed_loop, "NAMES")


def test_settings_hold_every_default_once():
    s = Settings()
    assert (s.dt, s.v_max, s.method, s.substeps, s.rtol, s.atol) == \
        (5e-4, 5.0, "rk4", 1, 1e-6, 1e-9)
    assert s.h_max == np.inf and s.with_uncontrolled and s.ground_motion == "exact"
    # The keywords of simulate fill a Settings; a misspelt one is an error.
    with pytest.raises(SettingError) as e:
        mrctl.simulate(structures.presets.three_story(), [presets.rd1005()], "passive-on",
                       short_record(), d_t=1e-3)
    assert e.value.argument == "d_t"
    # Nowhere else in the closed loop, the CLI or the case builder is 5e-4 typed.
    for p in [*(PKG / "closed_loop").glob("*.py"), PKG / "cli" / "simulate.py",
              PKG / "cases" / "build.py"]:
        code = "\n".join(line for line in p.read_text().splitlines()
                         if not line.strip().startswith(("#", "``", ">>>")))
        body = re.sub(r'"""(.*?)"""', "", code, flags=re.S)
        if p.name != "settings.py":
            assert "5e-4" not in body, p.name


@pytest.mark.parametrize("bad, arg", [
    (dict(dt=0.0), "dt"), (dict(dt=np.nan), "dt"), (dict(v_max=-1.0), "v_max"),
    (dict(s_l=0.0), "s_l"), (dict(method="euler"), "method"), (dict(substeps=0), "substeps"),
    (dict(rtol=-1.0), "rtol"), (dict(h_max=0.0), "h_max"), (dict(actuator="x"), "actuator"),
    (dict(decimate=-1), "decimate"), (dict(seed=-1), "seed"), (dict(delay={"ms": 1}), "delay"),
    (dict(noise={"speed": 1.0}), "noise"), (dict(measured=("speed",)), "measured"),
    (dict(ground_motion="raw"), "ground_motion"), (dict(compensator="yes"), "compensator"),
    (dict(failures=[{"mode": "melted"}]), "failures"),
])
def test_settings_validate_names_the_setting(bad, arg):
    with pytest.raises(mrctl.exceptions.MrctlError) as e:
        Settings(**bad).validate()
    assert e.value.argument == arg
