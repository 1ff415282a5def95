"""Sliding mode control: the Rust law (surface, reaching law, Bouc-Wen inversion or
clipped voltage) against the numpy reference on random measurement sequences, the
surface's design, the seed's comparison on the 3-story building (directions), and bad
input before the run."""

from __future__ import annotations

import numpy as np
import pytest
from ctl_common import (
    RECORDS,
    RTHT,
    check_direction,
    core_commands,
    first_seconds,
    random_measurements,
)
from reference import ctl_sliding_mode as ref

import mrctl
from mrctl import controllers, structures
from mrctl.controllers import SlidingMode
from mrctl.controllers.lqg import structure_model
from mrctl.dampers import presets
from mrctl.exceptions import ParameterError, SettingError, ShapeError

CASES = {"three-story": (structures.presets.three_story, presets.rd1005, 7.25, 60.0),
         "six-story": (structures.presets.six_story, presets.six_story_damper, 1.0, 1.0)}


@pytest.mark.parametrize("law", ["bouc-wen-inverse", "clipped"])
@pytest.mark.parametrize("case", sorted(CASES))
def test_commands_match_the_reference(case, law):
    make_s, make_d, s_l, s_f = CASES[case]
    s, damper = make_s(), make_d()
    n, n_d = s.n_dof, s.n_dampers
    c = SlidingMode(s, law=law, models=[damper] * n_d, tau=0.02, period=1e-3)
    m = random_measurements(n, n_d, seed=21)
    if case == "six-story":  # a 136 kg model: forces and motions of its size
        m["force"] *= 1e-2
    got = core_commands(c, s, m, s_l=s_l, s_f=s_f)
    des = ref.design(s.M, s.C, s.K, s.G_s, np.asarray(s.L_s, float), tau=0.02)
    assert np.allclose(c.S, des[0], rtol=1e-8, atol=1e-10 * np.abs(des[0]).max())
    want = ref.commands(des, m, v_max=[5.0] * n_d, law=law, models=[damper.params] * n_d,
                        d_s=np.asarray(s.D_s), s_l=[s_l] * n_d, s_f=[s_f] * n_d,
                        period=1e-3)
    assert np.max(np.abs(got - want)) <= 1e-9 * 5.0
    assert 0.05 < np.mean(got > 0) < 0.95
    if law == "bouc-wen-inverse":  # the inversion's continuous range is exercised
        assert np.mean((got > 0) & (got < 5.0)) > 0.02


def test_surface_design():
    s = structures.presets.three_story()
    c = SlidingMode(s, law="clipped")
    mod = structure_model(s)
    assert np.allclose(c.S @ mod.B, np.eye(1), atol=1e-10)  # S B = I
    assert np.allclose(c.G, c.S @ mod.A, rtol=1e-12)
    # The sliding motion (equivalent control on sigma = 0) is stable.
    Aeq = (np.eye(6) - mod.B @ c.S) @ mod.A
    ev = np.linalg.eigvals(Aeq)
    assert np.sort(np.abs(ev))[1:].min() > 0  # one zero: the surface's own direction
    assert ev.real.max() < 1e-9 * np.abs(ev).max()
    # f_sw dominates the matched ground-acceleration term at a_ref.
    assert c.f_sw[0] == pytest.approx(abs((c.S @ mod.E)[0, 0]) * 3.0, rel=1e-12)
    assert c.phi[0] == pytest.approx(0.01 * c.f_sw[0], rel=1e-12)


@pytest.mark.parametrize("record", RECORDS)
def test_seed_directions_on_the_three_story_building(record):
    b, d = structures.presets.three_story(), [presets.rd1005()]
    c = controllers.make("sliding-mode", b, d, v_max=5.0)
    assert c.law == "bouc-wen-inverse" and c.requires == ("force", "q", "qd")
    check_direction(c, record)


def test_bad_input_raises_before_the_run():
    b, d = structures.presets.three_story(), [presets.rd1005()]
    rec = first_seconds("el-centro", 1.0)
    gavin = [presets.shear_mode_prototype_gavin()]
    for kw, err, arg in [({"law": "inverse"}, SettingError, "law"),
                         ({"law": "bouc-wen-inverse"}, ParameterError, "models"),
                         ({"law": "bouc-wen-inverse", "models": gavin}, ParameterError,
                          "models"),
                         ({"f_sw": -1.0}, ParameterError, "f_sw"),
                         ({"f_sw": 0.0}, ParameterError, "f_sw"),
                         ({"tau": 0.0}, ParameterError, "tau"),
                         ({"a_ref": -3.0}, ParameterError, "a_ref"),
                         ({"r": -1.0}, ParameterError, "r"),
                         ({"Q": np.eye(3)}, ShapeError, "Q"),
                         ({"period": 0.0}, SettingError, "period")]:
        with pytest.raises(err) as e:
            SlidingMode(b, **({"law": "clipped"} | kw))
        assert e.value.argument == arg, kw
    c = SlidingMode(b, models=d)
    with pytest.raises(ParameterError):
        mrctl.simulate(b, d, c, rec, v_max=0.0, **RTHT)
    with pytest.raises(SettingError) as e:
        mrctl.simulate(b, d, c, rec, measured=("qd", "force"), **RTHT)
    assert e.value.argument == "measured"
    with pytest.raises(ShapeError):
        mrctl.simulate(structures.presets.six_story(), [presets.six_story_damper()] * 2, c, rec)
    with pytest.raises(ParameterError):  # a negative switching gain, caught by the core
        mrctl._core.SlidingMode(c.S, c.G, -np.diag(c.f_sw), c.phi.tolist(), law="clipped",
                                models=None, eps=1e-6, period=1e-3)
