"""Sensor options and damper failures of mrctl.simulate. The sensor path itself
(noise statistics, quantization, delay, seeds) is tested on what a recording
controller receives in crates/mr_core/tests/closed_loop_sensors.rs; here the
options' plumbing, their errors and the failures' effect on the structure."""

import numpy as np
import pytest

from mrctl import records, simulate, structures
from mrctl.controllers import Passive
from mrctl.dampers import presets
from mrctl.exceptions import SettingError, ShapeError

RTHT = dict(s_l=7.25, s_f=60.0)  # 4.3.4


@pytest.fixture(scope="module")
def setup():
    rec = records.bundled("el-centro").scaled(0.4)
    # The first 10 s (the strong motion) keeps each run short.
    n = int(round(10.0 / rec.dt)) + 1
    return structures.presets.three_story(), [presets.rd1005()], (rec.t[:n], rec.acc[:n])


def _same(a, b):
    assert a.indices == b.indices
    for k in ("q", "qd", "acc", "force", "force_physical", "v"):
        assert np.array_equal(getattr(a, k), getattr(b, k)), k


def test_zero_sensor_settings_reproduce_the_plain_run(setup):
    b, d, rec = setup
    plain = simulate(b, d, "passive-on", rec, **RTHT)
    zero = simulate(b, d, "passive-on", rec, noise={"acc": 0.0, "q": [0.0, 0.0, 0.0]},
                    quantization={"force": 0.0}, delay={"samples": 0}, seed=3,
                    failures=[None], **RTHT)
    _same(plain, zero)
    # The baselines do not read the measurements: sensors change nothing for them.
    noisy = simulate(b, d, "passive-on", rec, noise={"acc": {"fraction": 0.1, "rms": 1.0}},
                     quantization={"q": 1e-4}, delay={"steps": 4}, seed=5, **RTHT)
    _same(plain, noisy)


def test_stuck_damper(setup):
    b, d, rec = setup
    # Passive-off stuck at 5 V from the start is passive-on, bit for bit.
    stuck0 = simulate(b, d, "passive-off", rec, failures=[{"mode": "stuck", "t_f": 0.0,
                                                            "v": 5.0}], **RTHT)
    _same(stuck0, simulate(b, d, "passive-on", rec, **RTHT))
    # Stuck at 0 V from 3 s on: identical before, the command 0 after.
    on = simulate(b, d, "passive-on", rec, **RTHT)
    late = simulate(b, d, Passive(5.0), rec, failures={0: {"mode": "stuck", "t_f": 3.0,
                                                           "v": 0.0}}, **RTHT)
    kf = int(round(3.0 / 5e-4))
    assert np.array_equal(late.q[:kf + 1], on.q[:kf + 1])
    assert np.all(late.v[:kf] == 5.0) and np.all(late.v[kf:] == 0.0)
    # Losing the 5 V damper's help raises the later drift.
    assert np.max(np.abs(late.drift[kf:, 0])) > 1.2 * np.max(np.abs(on.drift[kf:, 0]))


def test_lost_damper(setup):
    b, d, rec = setup
    lost0 = simulate(b, d, "passive-on", rec, failures=[{"mode": "lost", "t_f": 0.0}], **RTHT)
    unc = simulate(b, d, "uncontrolled", rec, **RTHT)
    assert np.array_equal(lost0.q, unc.q)
    assert lost0.indices["J3"] == unc.indices["J3"] and lost0.indices["J5"] == 0.0
    on = simulate(b, d, "passive-on", rec, **RTHT)
    late = simulate(b, d, "passive-on", rec, failures=[{"mode": "lost", "t_f": 4.0}], **RTHT)
    kf = int(round(4.0 / 5e-4))
    assert np.array_equal(late.force[:kf], on.force[:kf])
    assert np.all(late.force[kf:] == 0.0) and np.max(np.abs(on.force[kf:])) > 100.0


@pytest.mark.parametrize("kw, argument", [
    (dict(noise={"jerk": 0.1}), "noise"),
    (dict(noise={"acc": [0.1, 0.2]}), "noise_acc"),
    (dict(noise={"acc": -0.1}), "noise_acc"),
    (dict(quantization={"q": {"fraction": 0.1, "rms": 1.0}}), "quantization"),
    (dict(quantization={"force": float("nan")}), "quantization_force"),
    (dict(delay={"ms": 3}), "delay"),
    (dict(delay={"steps": 1.5}), "delay"),
    (dict(seed=-1), "seed"),
    (dict(failures=[{"mode": "melted", "t_f": 1.0}]), "failures"),
    (dict(failures=[{"mode": "stuck", "t_f": 1.0, "v": -2.0}]), "v_stuck"),
    (dict(failures=[{"mode": "lost", "t_f": float("inf")}]), "t_f"),
])
def test_option_errors(setup, kw, argument):
    b, d, rec = setup
    with pytest.raises((SettingError, ShapeError)) as e:
        simulate(b, d, "passive-on", rec, **kw, **RTHT)
    assert e.value.argument == argument


def test_failures_shape_error(setup):
    b, d, rec = setup
    with pytest.raises(ShapeError) as e:
        simulate(b, d, "passive-on", rec, failures=[None, None])
    assert e.value.argument == "failures"
    with pytest.raises(ShapeError):
        simulate(b, d, "passive-on", rec, failures={1: {"mode": "lost", "t_f": 1.0}})
