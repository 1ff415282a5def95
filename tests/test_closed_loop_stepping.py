"""Caller-driven stepping (`mrctl.ClosedLoop`, issue 12): stepping a record period by
period gives the bits of `mrctl.simulate`; a caller-given ground acceleration drives
the same loop as a record sampled at the controller period; an external device takes
its force from the caller; bad calls are named errors."""

from __future__ import annotations

import numpy as np
import pytest

import mrctl
from mrctl import ClosedLoop, records, structures
from mrctl.controllers import Passive, make
from mrctl.dampers import presets
from mrctl.devices import ExternalForce, IdealActuator
from mrctl.exceptions import ParameterError, ShapeError, SimulationError

RTHT = dict(s_l=7.25, s_f=60.0)


def same_bits(a, b) -> bool:
    a, b = np.asarray(a, float), np.asarray(b, float)
    return a.shape == b.shape and bool(np.all(a.view(np.int64) == b.view(np.int64)))


@pytest.fixture(scope="module")
def quake():
    rec = records.bundled("el-centro").scaled(0.4)
    n = int(round(6.0 / rec.dt)) + 1
    return records.Record(rec.acc[:n], dt=rec.dt, units="m/s2", name="el-centro-6s")


@pytest.mark.parametrize("name", ["clipped-optimal", "lyapunov", "sliding-mode",
                                  "passive-on"])
def test_stepping_the_record_gives_the_bits_of_simulate(quake, name):
    b, d = structures.presets.three_story(), [presets.rd1005()]
    c = make(name, b, d, **({"s_f": 60.0} if name == "modified-clipped-optimal" else {}))
    whole = mrctl.simulate(b, d, c, quake, with_uncontrolled=False, **RTHT)
    cl = ClosedLoop(b, d, c, excitation=quake, **RTHT)
    per = cl.steps_per_period
    while cl.steps + per <= whole.steps:
        cl.step()
    cl.advance_to_end()
    r = cl.result()
    for key in ("t", "q", "qd", "acc", "force", "force_physical", "v"):
        assert same_bits(getattr(r, key), getattr(whole, key)), key
    assert r.indices == {k: v for k, v in whole.indices.items() if k not in ("J1", "J2")}
    assert r.steps == whole.steps
    with pytest.raises(SimulationError):  # past the end of the record
        cl.step()
    # advance(n) is n steps, and reset starts over.
    cl.reset()
    cl.advance(10)
    assert cl.steps == 10 * per and cl.t == pytest.approx(10 * per * 5e-4)


def test_caller_given_ground_acceleration(quake):
    """The record resampled at the controller period, given one sample per step, is
    the record itself to rounding (the two interpolate the same samples)."""
    b, d = structures.presets.three_story(), [presets.rd1005()]
    period = 1e-3
    c = make("lyapunov", b, d, period=period)
    t = np.arange(0.0, 6.0 + 1e-9, period)
    ag = np.interp(t, quake.t, quake.acc)
    whole = mrctl.simulate(b, d, c, (t, ag), with_uncontrolled=False, **RTHT)
    cl = ClosedLoop(b, d, c, ag0=ag[0], **RTHT)
    with pytest.raises(SimulationError):  # the ground acceleration is the caller's
        cl.step()
    out = cl.advance(len(ag) - 1, ag=ag[1:])
    r = cl.result()
    assert r.steps == whole.steps
    assert out.t == pytest.approx(t[-1])
    assert np.max(np.abs(r.q - whole.q)) <= 1e-9 * np.max(np.abs(whole.q))
    assert np.max(np.abs(r.force - whole.force)) <= 1e-7 * np.max(np.abs(whole.force))


def test_external_force_equals_the_actuator_it_stands_for(quake):
    """An external device whose force the caller holds at what an ideal actuator is
    commanded: the same motion, bit for bit (from the first step on)."""
    b = structures.presets.three_story()
    f = 800.0
    act = mrctl.simulate(b, [IdealActuator()], Passive(f), quake, with_uncontrolled=False)
    cl = ClosedLoop(b, [ExternalForce()], Passive(3.0), excitation=quake)
    assert cl.external == [True]
    out = cl.step(force=[f])
    assert out.v.tolist() == [3.0]  # the command goes to the external device
    assert out.force_physical.tolist() == [f]
    cl.advance_to_end()
    r = cl.result()
    assert same_bits(r.q[1:], act.q[1:])
    with pytest.raises(ShapeError):
        cl.step(force=[1.0, 2.0])


def test_outputs_state_and_names(quake):
    b, d = structures.presets.three_story(), [presets.rd1005()]
    cl = ClosedLoop(b, d, "passive-on", excitation=quake, **RTHT)
    out = cl.step()
    assert cl.state.shape == (len(cl.state_names),)
    assert cl.state_names[:2] == ["q[0]", "q[1]"] and cl.state_names[6] == "damper[0].z"
    np.testing.assert_array_equal(cl.state[:3], out.q)
    assert out.x_p[0] == pytest.approx(out.q[0] / 7.25, rel=1e-15)
    now = cl.outputs
    assert now.t == out.t and np.array_equal(now.q, out.q)


def test_bad_construction_is_named():
    b = structures.presets.three_story()
    with pytest.raises(ShapeError):
        ClosedLoop(b, [presets.rd1005()] * 2, "passive-on")
    with pytest.raises(ParameterError):
        ClosedLoop(b, [presets.rd1005()], object())
    with pytest.raises(mrctl.exceptions.SettingError) as e:
        ClosedLoop(b, [presets.rd1005()], "passive-on", dtt=1e-3)
    assert e.value.argument == "dtt"
