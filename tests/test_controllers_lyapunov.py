"""Lyapunov control (Jansen & Dyke 2000): the Rust law against the numpy reference on
random measurement sequences, the Lyapunov equation, the seed's comparison on the
3-story building (directions), and bad input before the run."""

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
from reference import ctl_lyapunov as ref

import mrctl
from mrctl import controllers, structures
from mrctl.controllers import Lyapunov
from mrctl.controllers.lqg import structure_model
from mrctl.dampers import presets
from mrctl.exceptions import ParameterError, SettingError, ShapeError

STRUCTURES = {"three-story": structures.presets.three_story,
              "six-story": structures.presets.six_story}


@pytest.mark.parametrize("custom_q", [False, True])
@pytest.mark.parametrize("preset", sorted(STRUCTURES))
def test_commands_match_the_reference(preset, custom_q):
    s = STRUCTURES[preset]()
    n, n_d = s.n_dof, s.n_dampers
    Q = np.diag(np.linspace(1.0, 3.0, 2 * n)) * np.abs(s.K).max() if custom_q else None
    c = Lyapunov(s, Q=Q)
    m = random_measurements(n, n_d, seed=11 + custom_q)
    got = core_commands(c, s, m)
    P, B = ref.design(s.M, s.C, s.K, s.G_s, np.asarray(s.L_s, float), Q=Q)
    assert np.allclose(c.P, P, rtol=1e-8, atol=1e-10 * np.abs(P).max())
    want = ref.commands(P, B, m, v_max=[5.0] * n_d)
    assert np.max(np.abs(got - want)) <= 1e-9
    assert 0.1 < np.mean(got > 0) < 0.9


def test_lyapunov_equation_and_decrease():
    s = structures.presets.three_story()
    c = Lyapunov(s)
    A = structure_model(s).A
    Q = -(A.T @ c.P + c.P @ A)
    assert np.allclose(Q[:3, :3], s.K, rtol=1e-7, atol=1e-7 * np.abs(s.K).max())
    assert np.allclose(Q[3:, 3:], s.M, rtol=1e-7, atol=1e-7 * np.abs(s.M).max())
    # On: the damper's term z^T P B f of dV/dt is negative whenever the law says on.
    m = random_measurements(3, 1, seed=2)
    v = core_commands(c, s, m)[:, 0]
    z = np.hstack([m["q"], m["qd"]])
    term = (z @ c.PB.T)[:, 0] * m["force"][:, 0]
    assert np.all(term[v > 0] < 0) and np.all(term[v == 0] >= 0)


@pytest.mark.parametrize("record", RECORDS)
def test_seed_directions_on_the_three_story_building(record):
    b, d = structures.presets.three_story(), [presets.rd1005()]
    c = controllers.make("lyapunov", b, d, v_max=5.0)
    assert c.requires == ("force", "q", "qd")
    check_direction(c, record)


def test_bad_input_raises_before_the_run():
    b, d = structures.presets.three_story(), [presets.rd1005()]
    rec = first_seconds("el-centro", 1.0)
    for kw, err, arg in [({"Q": -np.eye(6)}, ParameterError, "Q"),
                         ({"Q": np.eye(4)}, ShapeError, "Q"),
                         ({"Q": np.triu(np.ones((6, 6)))}, ParameterError, "Q"),
                         ({"P": -np.eye(6)}, ParameterError, "P"),
                         ({"P": np.eye(6) * np.nan}, mrctl.exceptions.NonFiniteError, "P"),
                         ({"period": -1e-3}, SettingError, "period")]:
        with pytest.raises(err) as e:
            Lyapunov(b, **kw)
        assert e.value.argument == arg, kw
    c = Lyapunov(b)
    with pytest.raises(ParameterError):
        mrctl.simulate(b, d, c, rec, v_max=0.0, **RTHT)
    with pytest.raises(SettingError) as e:
        mrctl.simulate(b, d, c, rec, measured=("acc", "force"), **RTHT)
    assert e.value.argument == "measured"
    with pytest.raises(ShapeError):
        mrctl.simulate(structures.presets.six_story(), [presets.six_story_damper()] * 2, c, rec)
    with pytest.raises(ShapeError):  # the core checks the gain's shape too
        mrctl._core.Lyapunov(np.ones((1, 5)), period=1e-3)
    with pytest.raises(ShapeError):  # and binds it to the run's size
        mrctl._core.controller_samples(mrctl._core.Lyapunov(np.ones((1, 4)), period=1e-3),
                                       n=3, n_d=1, dt=1e-3, v_max=[5.0], s_l=[1.0],
                                       s_f=[1.0], d_s=np.array([[1.0, 0, 0]]), l_s=[1.0] * 3,
                                       **random_measurements(3, 1, 0, k=2))
