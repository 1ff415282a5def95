"""SIMD lanes in batches (issue 13): a case that runs in lanes gives the bits it gives
alone, over the shipped cases, Monte Carlo draws, thread counts, and with a lane that
diverges; ``Settings(lanes=False)`` is the scalar engine."""

import numpy as np
import pytest

import mrctl
from mrctl import Settings, cases
from mrctl.cases.build import build
from mrctl.exceptions import DivergenceError, SettingError

DURATION = 2.0  # s of each record: the lanes see the whole loop in a few thousand steps


def shipped_batch(name, factors=(1.0, 0.93, 1.08)):
    """The shipped case ``name`` (shortened) as batch cases over stiffness/damping draws."""
    case = cases.load_shipped(name).replace("excitation", duration=DURATION)
    return [build(case, stiffness_factor=f, damping_factor=2.0 - f).as_batch_case()
            for f in factors]


def scalar(batch):
    return [dict(c, settings=c["settings"].replace(lanes=False)) for c in batch]


def assert_same(a, b):
    """Every index and peak of every case: the same bits (so also within 1e-12 of the
    peaks, the issue's tolerance)."""
    assert len(a) == len(b)
    for x, y in zip(a, b):
        assert x["steps"] == y["steps"]
        assert x["indices"].keys() == y["indices"].keys()
        for k in x["indices"]:
            assert np.array_equal(x["indices"][k], y["indices"][k], equal_nan=True), k
        for k in x["peaks"]:
            assert np.array_equal(x["peaks"][k], y["peaks"][k], equal_nan=True), k
        for k in ("J1", "J2"):
            if k in x:
                assert x[k] == y[k]
        if "uncontrolled" in x:
            for k, v in x["uncontrolled"].items():
                assert np.array_equal(v, y["uncontrolled"][k], equal_nan=True), k


NAMES = [n for n in cases.names() if n != "three-story-monte-carlo"]


@pytest.mark.parametrize("name", NAMES)
def test_shipped_cases_give_the_same_bits_in_lanes(name):
    batch = shipped_batch(name)
    assert_same(mrctl.simulate_batch(batch, threads=1),
                mrctl.simulate_batch(scalar(batch), threads=1))


def test_monte_carlo_draws_on_any_number_of_threads():
    from mrctl.batch.sweep import Sweep, runs

    case = cases.load_shipped("three-story-monte-carlo").replace("excitation",
                                                                 duration=DURATION)
    batch = []
    for ctl in ("clipped-backstepping", "passive-on", "passive-off", "uncontrolled"):
        sweep = Sweep.from_case(case, samples=4, controllers=[ctl])
        batch += [build(case, controller=s.controller, record=s.record,
                        stiffness_factor=s.stiffness_factor,
                        damping_factor=s.damping_factor).as_batch_case()
                  for s in runs(case, sweep)]
    one_by_one = mrctl.simulate_batch(scalar(batch), threads=1)
    for threads in (1, 2):
        assert_same(mrctl.simulate_batch(batch, threads=threads), one_by_one)
    # and each as mrctl.simulate gives it alone
    alone = mrctl.simulate(**{k: v for k, v in batch[5].items()})
    assert np.array_equal(alone.peaks["drift"], one_by_one[5]["peaks"]["drift"])


def test_a_diverging_lane_stops_with_its_own_error():
    batch = shipped_batch("three-story-passive-on-el-centro", factors=(1.0,) * 9)
    # far past RK4's stability on this building, no plausibility bound: it overflows
    batch[4]["settings"] = batch[4]["settings"].replace(dt=0.05, plausibility=None)
    with pytest.raises(DivergenceError) as lanes:
        mrctl.simulate_batch(batch, threads=1)
    with pytest.raises(DivergenceError) as alone:
        mrctl.simulate_batch(scalar(batch), threads=1)
    assert lanes.value.case == alone.value.case == 4
    assert str(lanes.value) == str(alone.value)
    # the other lanes are untouched
    rest = batch[:4] + batch[5:]
    assert_same(mrctl.simulate_batch(rest, threads=1),
                mrctl.simulate_batch(scalar(rest), threads=1))


def test_lanes_setting_is_checked_and_reported():
    with pytest.raises(SettingError) as e:
        Settings(lanes="yes").validate()
    assert e.value.argument == "lanes"
    assert Settings().lanes is True
    assert mrctl._core.lane_width() in (4, 8)
