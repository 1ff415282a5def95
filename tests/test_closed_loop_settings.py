"""Engine options of issue 3: the integrators over each step (RK4 substeps, adaptive
Dormand-Prince, Rosenbrock for the stiff six-story damper), divergence errors naming
the state, and stuck commands kept within [0, v_max]."""

from __future__ import annotations

import numpy as np
import pytest

import mrctl
from mrctl import records, structures
from mrctl.dampers import presets
from mrctl.exceptions import DivergenceError, SettingError

RTHT = dict(s_l=7.25, s_f=60.0, with_uncontrolled=False)


@pytest.fixture(scope="module")
def el_centro():
    return records.bundled("el-centro").scaled(0.4)


def test_integrators_agree_on_the_three_story_building(el_centro):
    """The same loop under four integrators against a tight Dormand-Prince run: RK4 at
    5e-4 s (the seed's) within 2e-5 relative in the peaks, RK4 at 4 substeps and the
    Rosenbrock method within 1e-6."""
    s, d = structures.presets.three_story(), [presets.rd1005()]
    rec = el_centro.resampled(0.02)
    ref = mrctl.simulate(s, d, "passive-on", rec, **RTHT, method="dopri5", rtol=1e-10,
                         atol=1e-13)
    for kw, tol in ((dict(), 2e-5), (dict(method="rk4", substeps=4), 1e-6),
                    (dict(method="rosenbrock", rtol=1e-8, atol=1e-11), 1e-6)):
        r = mrctl.simulate(s, d, "passive-on", rec, **RTHT, **kw)
        assert r.t.shape == ref.t.shape
        for key in ("drift", "acc"):
            rel = np.max(np.abs(r.peaks[key] - ref.peaks[key]) / ref.peaks[key])
            assert rel < tol, (kw, key, rel)


def test_stiff_six_story_damper_needs_an_implicit_method():
    """phi = beta = 300 cm^-2 = 3e6 m^-2 (4.14): RK4 at 5e-4 s diverges on the
    unscaled El Centro, and says when and in which state; Rosenbrock integrates it and
    agrees with RK4 at 8 substeps (6.25e-5 s) to 1e-6."""
    s = structures.presets.six_story()
    d = [presets.six_story_damper(), presets.six_story_damper()]
    rec = records.bundled("el-centro")
    with pytest.raises(DivergenceError) as e:
        mrctl.simulate(s, d, "passive-off", rec, with_uncontrolled=False)
    assert 3.0 < e.value.t < 4.0
    assert e.value.state in {f"q[{i}]" for i in range(6)} | {
        f"qd[{i}]" for i in range(6)} | {"damper[0].z", "damper[1].z"}
    assert "state " in str(e.value)
    ros = mrctl.simulate(s, d, "passive-off", rec, with_uncontrolled=False, method="rosenbrock",
                         rtol=1e-7, atol=1e-10)
    sub = mrctl.simulate(s, d, "passive-off", rec, with_uncontrolled=False, method="rk4",
                         substeps=8)
    for key in ("drift", "force"):
        rel = np.max(np.abs(ros.peaks[key] - sub.peaks[key]) / sub.peaks[key])
        assert rel < 1e-6, (key, rel)


def test_stuck_command_is_clipped_to_v_max(el_centro):
    s, d = structures.presets.three_story(), [presets.rd1005()]
    rec = el_centro.resampled(0.02)
    on = mrctl.simulate(s, d, "passive-on", rec, **RTHT)
    stuck = mrctl.simulate(s, d, "passive-off", rec, **RTHT,
                           failures=[{"mode": "stuck", "t_f": 0.0, "v": 9.0}])
    assert np.array_equal(on.q, stuck.q)
    assert np.max(stuck.v) == 5.0


@pytest.mark.parametrize("kw, arg", [(dict(method="euler"), "method"),
                                     (dict(substeps=0), "substeps"),
                                     (dict(method="dopri5", rtol=-1.0), "rtol"),
                                     (dict(method="rosenbrock", h_max=0.0), "h_max")])
def test_bad_integrator_settings(el_centro, kw, arg):
    s, d = structures.presets.three_story(), [presets.rd1005()]
    with pytest.raises(SettingError) as e:
        mrctl.simulate(s, d, "passive-on", el_centro, **RTHT, **kw)
    assert e.value.argument == arg


def test_cli_method_option():
    """`mrctl simulate --method rosenbrock` runs the stiff six-story building that RK4
    at 5e-4 s cannot, and says which integrator it used."""
    import json

    from click.testing import CliRunner

    from mrctl.cli.main import cli

    r = CliRunner().invoke(cli, ["simulate", "--structure", "six-story", "--controller",
                                 "passive-on", "--record", "el-centro", "--method",
                                 "rosenbrock", "--json"])
    assert r.exit_code == 0, r.output
    out = json.loads(r.stdout)
    assert out["method"] == "rosenbrock" and out["steps"] > 0
    bad = CliRunner().invoke(cli, ["simulate", "--structure", "six-story", "--controller",
                                   "passive-on", "--record", "el-centro"])
    assert bad.exit_code == 1 and "--method rosenbrock" in bad.output
