"""A user's own controller (`mrctl.controllers.Callback`, issue 12): a Python function
called at the controller period from the Rust loop gives the bits of the Rust law it
restates; its exceptions, NaN and wrong shapes stop the run with named errors and the
time; a stateful callable is reset at each run."""

from __future__ import annotations

import numpy as np
import pytest

import mrctl
from mrctl import records, structures
from mrctl.controllers import BangBang, Callback, Passive
from mrctl.dampers import presets
from mrctl.exceptions import (
    ControllerError,
    NonFiniteError,
    ParameterError,
    SettingError,
    ShapeError,
)

RTHT = dict(s_l=7.25, s_f=60.0)


@pytest.fixture(scope="module")
def quake():
    rec = records.bundled("el-centro").scaled(0.4)
    n = int(round(4.0 / rec.dt)) + 1
    return records.Record(rec.acc[:n], dt=rec.dt, units="m/s2", name="el-centro-4s")


def test_callback_restating_bang_bang_gives_its_bits(quake):
    """Decentralized bang-bang, v = V_max H(xdot f) with xdot = q'_1 (D_s = [1, 0, 0]):
    the Python function and the Rust law, the same run bit for bit."""
    b, d = structures.presets.three_story(), [presets.rd1005()]
    rust = mrctl.simulate(b, d, BangBang(b, period=1e-3), quake, **RTHT)
    calls = []

    def law(t, y):
        calls.append(t)
        return 5.0 if y[0] * y[1] > 0.0 else 0.0

    py = mrctl.simulate(b, d, Callback(law, period=1e-3, outputs=[("qd", 0), ("force", 0)]),
                        quake, **RTHT)
    for key in ("q", "acc", "force", "v"):
        np.testing.assert_array_equal(getattr(py, key), getattr(rust, key))
    assert py.indices == rust.indices
    assert len(calls) == int(round(4.0 / 1e-3)) + 1  # one call per sample
    np.testing.assert_allclose(np.diff(calls), 1e-3, rtol=1e-9)


def test_default_measurements_and_their_order(quake):
    b, d = structures.presets.three_story(), [presets.rd1005()]
    seen = []

    def look(t, y):
        seen.append(y.copy())
        return np.array([2.0])

    r = mrctl.simulate(b, d, Callback(look, period=5e-4), quake, decimate=1,
                       with_uncontrolled=False, **RTHT)
    y = np.array(seen)
    assert y.shape == (r.t.size, 3 * 3 + 1)  # q, q', acc per floor, then the force
    # Row k (after the first) is what the loop recorded one step earlier's command gave.
    np.testing.assert_array_equal(y[:, :3], r.q)
    np.testing.assert_array_equal(y[:, 3:6], r.qd)
    np.testing.assert_array_equal(y[1:, 9], r.force[1:, 0])
    assert np.all(r.v == 2.0)
    passive = mrctl.simulate(b, d, Passive(2.0), quake, with_uncontrolled=False, **RTHT)
    np.testing.assert_array_equal(r.q, passive.q)


def test_an_exception_stops_the_run_with_the_time(quake):
    b, d = structures.presets.three_story(), [presets.rd1005()]

    def fails(t, y):
        if t > 1.0:
            raise RuntimeError("sensor lost")
        return 0.0

    with pytest.raises(ControllerError) as e:
        mrctl.simulate(b, d, Callback(fails, period=1e-3), quake, **RTHT)
    assert e.value.t == pytest.approx(1.001)
    assert isinstance(e.value.__cause__, RuntimeError)
    assert "sensor lost" in str(e.value) and "t = 1.001" in str(e.value)


@pytest.mark.parametrize("ret, err", [(np.nan, NonFiniteError), ([1.0, 2.0], ShapeError),
                                      ("five", ShapeError), (None, ShapeError)])
def test_bad_commands_are_named(quake, ret, err):
    b, d = structures.presets.three_story(), [presets.rd1005()]
    with pytest.raises(err) as e:
        mrctl.simulate(b, d, Callback(lambda t, y: ret, period=1e-3), quake, **RTHT)
    assert e.value.argument == "fn"
    assert "t = 0" in str(e.value)


def test_a_stateful_callable_is_reset_each_run(quake):
    class Counter:
        def __init__(self):
            self.n = 0
            self.resets = 0

        def reset(self):
            self.n = 0
            self.resets += 1

        def __call__(self, t, y):
            self.n += 1
            return [5.0 if self.n % 2 else 0.0]

    b, d = structures.presets.three_story(), [presets.rd1005()]
    f = Counter()
    c = Callback(f, period=1e-3)
    first = mrctl.simulate(b, d, c, quake, with_uncontrolled=False, **RTHT)
    second = mrctl.simulate(b, d, c, quake, with_uncontrolled=False, **RTHT)
    assert f.resets == 2
    np.testing.assert_array_equal(first.q, second.q)


def test_bad_callbacks_fail_at_construction():
    with pytest.raises(ParameterError):
        Callback(3.0, period=1e-3)
    with pytest.raises(SettingError):
        Callback(lambda t, y: 0.0, period=-1.0)
    with pytest.raises(SettingError):
        Callback(lambda t, y: 0.0, outputs=["speed"])
    with pytest.raises(SettingError):  # a floor the structure does not have, at the run
        mrctl.simulate(structures.presets.three_story(), [presets.rd1005()],
                       Callback(lambda t, y: 0.0, outputs=[("q", 7)]),
                       records.bundled("el-centro"), **RTHT)
