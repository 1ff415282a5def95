"""Backstepping of the suspension rig (suspension-backstepping; seed 5.50-5.62): the law
against the numpy reference on random states, the seed's tests of Figs. 5.12-5.14 with
and without control, the sampled (ZOH) current, and the checks before a run."""

from __future__ import annotations

import numpy as np
import pytest
from reference import ctl_suspension_backstepping as ref
from reference import suspension_rig as rig_ref

import mrctl
from mrctl import structures
from mrctl.controllers import make
from mrctl.dampers import presets
from mrctl.exceptions import ParameterError
from mrctl.suspension import SuspensionBackstepping, chirp_speed, preset

DT = 1e-3
#: The RD-1097-01: up to 100 N at 1 A (seed 4.4).
F_LIMIT, I_MAX = 100.0, 1.0


@pytest.fixture(scope="module")
def rig():
    return preset()


@pytest.mark.parametrize("gains", [(1.0, 20.0), (1e-3, 1e-6), (5.0, 0.5)])
def test_law_matches_the_reference(rig, gains):
    h1, h2 = gains
    p = rig.params()
    a1, a2, L_f0 = rig_ref.equilibrium(p)
    rng = np.random.default_rng(int(h2 * 10))
    k = 300
    states = np.column_stack([a1 + 0.02 * rng.normal(size=k), 0.5 * rng.normal(size=k),
                              a2 + 0.05 * rng.normal(size=k), 0.5 * rng.normal(size=k)])
    ctl = SuspensionBackstepping(h1=h1, h2=h2)
    f, i = rig.controller_samples(ctl, states, i_max=I_MAX)
    want = np.array([ref.force_and_current(p, L_f0, a2, h1, h2, s, I_MAX) for s in states])
    assert np.max(np.abs(f - want[:, 0])) <= 1e-9 * np.max(np.abs(want[:, 0]))
    assert np.max(np.abs(i - want[:, 1])) <= 1e-9 * I_MAX
    assert 0.1 < np.mean(i > 0) < 0.9  # dissipative demand about half of the time


def _tests():
    t = np.arange(0.0, 20.0 + DT / 2, DT)
    return t, {"chirp": chirp_speed(t, 0.75, 2.0),  # Fig. 5.12: 0.75 -> 2 Hz over 20 s
               "resonance": np.full(t.size, 2 * np.pi * 1.6),  # Fig. 5.13
               "step": 2 * np.pi * np.where(t < 10.0, 1.6, 0.1)}  # Fig. 5.14


@pytest.fixture(scope="module")
def responses(rig):
    t, speeds = _tests()
    out = {}
    for name, w in speeds.items():
        out[name] = (rig.simulate_wheel(t, w, 0.0),
                     rig.simulate_wheel(t, w, controller=SuspensionBackstepping()))
    return t, out


# Peak |alpha_2 - alpha_2,eq| reduction by the controller against 0 A, per test: the
# values found are 72.9 % (chirp), 71.2 % (resonance, steady state), 72.6 % (step, its
# 1.6 Hz part); RMS omega_2 falls 74-82 %; peak force 11.5 N. Asserted with a margin.
@pytest.mark.parametrize("name,window,least", [("chirp", (0.0, 20.0), 0.6),
                                               ("resonance", (8.0, 20.0), 0.6),
                                               ("step", (5.0, 10.0), 0.6)])
def test_control_reduces_the_upper_lever_response(rig, responses, name, window, least):
    t, out = responses
    a2 = rig.equilibrium()[1]
    off, on = out[name]
    sel = (t >= window[0]) & (t <= window[1])
    peak_off = np.max(np.abs(off["alpha_2"][sel] - a2))
    peak_on = np.max(np.abs(on["alpha_2"][sel] - a2))
    assert 1 - peak_on / peak_off >= least, (name, peak_on, peak_off)
    rms_off, rms_on = (np.sqrt(np.mean(o["omega_2"][sel] ** 2)) for o in (off, on))
    assert rms_on < 0.5 * rms_off
    # force within the rig's limit, current within [0, 1 A]
    assert np.max(np.abs(on["f_mr"])) <= F_LIMIT
    assert np.all((on["i"] >= 0) & (on["i"] <= I_MAX))


def test_current_is_sampled_and_held(rig):
    t = np.arange(0.0, 2.0 + DT / 2, DT)
    ctl = SuspensionBackstepping(period=5 * DT)
    out = rig.simulate_wheel(t, np.full(t.size, 2 * np.pi * 1.6), controller=ctl, i_max=0.3)
    i = out["i"]
    blocks = i[: (i.size // 5) * 5].reshape(-1, 5)
    assert np.all(blocks == blocks[:, :1])  # held over each period
    assert i.max() <= 0.3 and np.any(i > 0)


def test_bad_input(rig):
    for kw, arg in [({"h1": -1.0}, "h1"), ({"h2": 0.0}, "h2"), ({"period": 0.0}, "period"),
                    ({"alpha_eq": np.inf}, "alpha_eq")]:
        with pytest.raises(ParameterError) as e:
            SuspensionBackstepping(**kw)
        assert e.value.argument == arg
    t = np.arange(0.0, 0.1, DT)
    with pytest.raises(ParameterError):  # current limit <= 0
        rig.simulate_wheel(t, 10.0, controller=SuspensionBackstepping(), i_max=0.0)
    with pytest.raises(ParameterError):
        rig.simulate_wheel(t, 10.0, controller=object())
    with pytest.raises(ParameterError) as e:  # a controller of a building, not of the rig
        rig._core.simulate_controlled(t, np.zeros(t.size), np.zeros(t.size),
                                      mrctl.controllers.Passive(0.5), i_max=1.0, substeps=1,
                                      state0=None)
    assert e.value.argument == "controller"
    # the factory designs for the rig only
    c = make("suspension-backstepping", rig, [presets.rd1097()], v_max=1.0)
    assert isinstance(c, SuspensionBackstepping)
    with pytest.raises(ParameterError):
        make("suspension-backstepping", structures.presets.three_story(), [presets.rd1005()])
