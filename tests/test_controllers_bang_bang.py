"""Decentralized bang-bang control (McClamroch & Gavin 1995; Jansen & Dyke 2000): the
Rust law against the numpy reference on random measurement sequences, the seed's
comparison on the 3-story building (directions), and bad input before the run."""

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
from reference import ctl_bang_bang as ref

import mrctl
from mrctl import controllers, structures
from mrctl.controllers import BangBang
from mrctl.dampers import presets
from mrctl.exceptions import ParameterError, SettingError, ShapeError

STRUCTURES = {"three-story": structures.presets.three_story,
              "six-story": structures.presets.six_story,
              "six-story-interstory": lambda: structures.presets.six_story([(0, 1), (1, 2)])}


@pytest.mark.parametrize("energy", ["relative", "absolute"])
@pytest.mark.parametrize("preset", sorted(STRUCTURES))
def test_commands_match_the_reference(preset, energy):
    s = STRUCTURES[preset]()
    c = BangBang(s, energy=energy)
    m = random_measurements(s.n_dof, s.n_dampers, seed=5)
    m["vg"] = m["vg"] * 10.0  # ground velocity of the size of the floors'
    got = core_commands(c, s, m)
    want = ref.commands(np.asarray(s.G_s), np.asarray(s.L_s, float), m,
                        v_max=[5.0] * s.n_dampers, energy=energy)
    assert np.max(np.abs(got - want)) <= 1e-9
    assert 0.1 < np.mean(got > 0) < 0.9


@pytest.mark.parametrize("record", RECORDS)
def test_seed_directions_on_the_three_story_building(record):
    b, d = structures.presets.three_story(), [presets.rd1005()]
    c = controllers.make("bang-bang", b, d, v_max=5.0)
    assert c.requires == ("force", "qd")
    check_direction(c, record)


def test_bad_input_raises_before_the_run():
    b, d = structures.presets.three_story(), [presets.rd1005()]
    rec = first_seconds("el-centro", 1.0)
    with pytest.raises(SettingError) as e:
        BangBang(b, energy="total")
    assert e.value.argument == "energy"
    with pytest.raises(SettingError) as e:
        BangBang(b, period=0.0)
    assert e.value.argument == "period"
    c = BangBang(b, energy="absolute")
    with pytest.raises(ParameterError):
        mrctl.simulate(b, d, c, rec, v_max=0.0, **RTHT)
    with pytest.raises(SettingError) as e:  # needs the ground velocity
        mrctl.simulate(b, d, c, rec, measured=("qd", "force"), **RTHT)
    assert e.value.argument == "measured"
    with pytest.raises(ShapeError):
        mrctl.simulate(structures.presets.six_story(), [presets.six_story_damper()] * 2, c, rec)
    with pytest.raises(ShapeError):  # the core checks one coefficient per damper
        mrctl._core.BangBang(np.array([[1.0, 0, 0]]), [0.0, 0.0], period=1e-3)
