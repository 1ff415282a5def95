"""analysis.benchmark_criteria: the evaluation criteria of the benchmark problems
(Ohtori et al. 2004) on a case computed by hand, and against the seed's indices."""

from __future__ import annotations

import numpy as np
import pytest

from mrctl import analysis, records, simulate, structures
from mrctl.closed_loop import SimulationResult
from mrctl.dampers import presets
from mrctl.exceptions import ParameterError, ShapeError
from mrctl.structures import G, shear_building

T = np.array([0.0, 1.0, 2.0])


def _result(q, qd, acc, force):
    q, qd, acc, force = (np.asarray(x, dtype=float) for x in (q, qd, acc, force))
    drift = np.column_stack([q[:, 0], q[:, 1] - q[:, 0]])
    return SimulationResult(t=T, q=q, qd=qd, acc=acc, drift=drift, force=force,
                            force_physical=force, v=np.zeros_like(force), indices={},
                            peaks={}, steps=2, wall_s=0.0)


@pytest.fixture
def case():
    b = shear_building([2.0, 1.0], [100.0, 100.0], damping=None, dampers=[(0, 1)])
    unc = _result([[0, 0], [1, 3], [0, 0]], [[0, 0], [2, 0], [0, -4]],
                  [[0, 0], [4, -2], [0, 0]], np.zeros((3, 1)))
    ctl = _result([[0, 0], [0.5, 1], [0, 0]], [[0, 0], [1, 0], [0, -1]],
                  [[0, 0], [2, 1], [0, 0]], [[0], [3], [-6]])
    return b, ctl, unc


def test_hand_computed_case(case):
    b, ctl, unc = case
    j = analysis.benchmark_criteria(ctl, unc, b, heights=[2.0, 4.0], n_devices=1,
                                    n_sensors=3, n_controller_states=0)
    # By hand: drift ratios d/h peak 0.25 vs 0.5; accelerations 2 vs 4; base shear
    # 2 a_1 + a_2 = 5 vs 6. Every history is (0, x, 0) on t = 0, 1, 2, so its normed
    # value is |x| / sqrt(2) and J4-J6 equal J1-J3. W = 3 g; stroke y = q_1 peaks at 0.5
    # against x^max = 3; power |yd f| = (0, 3, 0): peak 3 over xd^max W = 4 * 3 g, and
    # its integral 3 over x^max W = 3 * 3 g.
    expected = {"J1": 0.5, "J2": 0.5, "J3": 5 / 6, "J4": 0.5, "J5": 0.5, "J6": 5 / 6,
                "J11": 6 / (3 * G), "J12": 1 / 6, "J13": 3 / (12 * G), "J14": 3 / (9 * G),
                "J15": 1, "J16": 3, "J17": 0}
    assert j.keys() == expected.keys()
    for k, v in expected.items():
        assert j[k] == pytest.approx(v, rel=1e-14), k
    assert set(j) <= set(analysis.CRITERIA)
    # with the default 1 m heights J1 is the peak drift ratio 0.5 / 2 (floor 2 uncontrolled)
    j1 = analysis.benchmark_criteria(ctl, unc, b)
    assert j1["J1"] == pytest.approx(0.25) and "J15" not in j1
    # a given device power replaces the mechanical |yd f|
    jp = analysis.benchmark_criteria(ctl, unc, b, power=[[0.0], [1.0], [1.0]], weight=10.0)
    assert jp["J13"] == pytest.approx(1 / (4 * 10.0)) and jp["J14"] == pytest.approx(1.5 / 30)
    assert jp["J11"] == pytest.approx(0.6)


def test_maximum_over_earthquakes(case):
    b, ctl, unc = case
    worse = _result(2 * ctl.q, ctl.qd, ctl.acc, ctl.force)
    j = analysis.benchmark_criteria_over({"a": (ctl, unc), "b": (worse, unc)}, b)
    assert j["J12"] == pytest.approx(2 / 6) and j["J2"] == pytest.approx(0.5)


def test_bad_input(case):
    b, ctl, unc = case
    with pytest.raises(ShapeError):
        analysis.benchmark_criteria(ctl, unc, b, heights=[1.0, 2.0, 3.0])
    with pytest.raises(ParameterError):
        analysis.benchmark_criteria(ctl, unc, b, heights=[1.0, 0.0])
    with pytest.raises(ParameterError):
        analysis.benchmark_criteria(ctl, "unc", b)
    with pytest.raises(ParameterError):
        analysis.benchmark_criteria(ctl, unc, b, weight=-1.0)
    with pytest.raises(ShapeError):
        analysis.benchmark_criteria(ctl, unc, b, power=np.zeros((2, 1)))
    with pytest.raises(ShapeError):
        analysis.benchmark_criteria(ctl, unc, structures.presets.three_story())
    with pytest.raises(ParameterError):
        analysis.benchmark_criteria(ctl, unc, b, n_sensors=-1)
    with pytest.raises(ParameterError):
        analysis.benchmark_criteria_over([], b)


def test_on_the_seed_building_against_the_seed_indices():
    """J11 is the seed's J5 (peak applied force over W); J2 is the seed's J1 (peak
    floor acceleration over the uncontrolled one, both over every floor)."""
    b = structures.presets.three_story()
    rec = records.bundled("el-centro").scaled(0.4)
    unc = simulate(b, [presets.rd1005()], "uncontrolled", rec, s_l=7.25, s_f=60.0)
    on = simulate(b, [presets.rd1005()], "passive-on", rec, s_l=7.25, s_f=60.0)
    j = analysis.benchmark_criteria(on, unc, b)
    assert j["J11"] == pytest.approx(on.indices["J5"], rel=1e-12)
    assert j["J2"] == pytest.approx(on.indices["J1"], rel=1e-12)
    assert 0 < j["J1"] < 1 and 0 < j["J4"] < 1 and 0 < j["J12"] < 1
