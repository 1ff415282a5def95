"""mrctl.closed_loop.simulate: the Python API over the Rust engine, on the seed's
3-story building (SPEC-NOTES reference numbers) and with bad input."""

import numpy as np
import pytest

from mrctl import records, structures
from mrctl.closed_loop import simulate
from mrctl.controllers import Passive, Scheduled, Uncontrolled
from mrctl.dampers import presets
from mrctl.exceptions import ParameterError, ShapeError

CLASSIC = ("ground_motions", "reference", "elcentro1940_NS_classic_dt0.02_mps2.txt")
RTHT = dict(s_l=7.25, s_f=60.0)  # 4.3.4


@pytest.fixture(scope="module")
def el_centro(shared_file):
    return records.load(shared_file(*CLASSIC), units="m/s2", dt=0.02).scaled(0.4)


@pytest.mark.parametrize("controller, drift_cm", [
    ("uncontrolled", 5.52), ("passive-off", 4.31), ("passive-on", 1.09)])
def test_spec_notes_reference_drifts(el_centro, controller, drift_cm):
    r = simulate(structures.presets.three_story(), [presets.rd1005()], controller,
                 el_centro, **RTHT)
    assert 100 * r.indices["J3"] == pytest.approx(drift_cm, abs=0.005)
    assert r.peaks["drift"][0] == pytest.approx(r.indices["J3"], rel=1e-12)
    if controller == "passive-on":
        assert r.indices["J5"] == pytest.approx(0.113, abs=0.0005)
    if controller != "uncontrolled":
        assert r.indices["J1"] < 1 and r.indices["J2"] < 1


def test_objects_and_names_agree(el_centro):
    b, d = structures.presets.three_story(), [presets.rd1005()]
    by_name = simulate(b, d, "passive-on", el_centro, **RTHT)
    by_obj = simulate(b, d, Passive(5.0), el_centro, **RTHT)
    table = simulate(b, d, Scheduled([0.0, 100.0], [5.0, 5.0]), el_centro, **RTHT)
    assert by_name.indices == by_obj.indices
    assert table.indices["J3"] == pytest.approx(by_obj.indices["J3"], rel=1e-12)
    summary = by_obj.summary()
    assert set(summary) >= {"J1", "J2", "J3", "J4", "J5", "J6", "peak_drift", "steps"}


def test_bad_input():
    b = structures.presets.three_story()
    rec = records.bundled("el-centro")
    with pytest.raises(ShapeError) as e:
        simulate(b, [], "passive-on", rec)
    assert e.value.argument == "dampers"
    with pytest.raises(ParameterError) as e:
        simulate(b, [object()], "passive-on", rec)
    assert e.value.argument == "dampers"
    with pytest.raises(ParameterError) as e:
        simulate(b, [presets.rd1005()], "clipped-ish", rec)
    assert e.value.argument == "controller"
    with pytest.raises(ParameterError) as e:
        simulate(b, [presets.rd1005()], Uncontrolled(), "el-centro")
    assert e.value.argument == "excitation"
    with pytest.raises(ShapeError):
        simulate(b, [presets.rd1005()], Uncontrolled(), (np.arange(3.0), np.zeros(4)))
    with pytest.raises(ParameterError) as e:
        simulate(structures.presets.base_isolated(), [presets.base_isolated_damper()],
                 "passive-on", rec)
    assert e.value.argument == "structure"


def test_rtht_actuator_option(el_centro):
    b, d = structures.presets.three_story(), [presets.rd1005()]
    ideal = simulate(b, d, "passive-on", el_centro, **RTHT)
    rtht = simulate(b, d, "passive-on", el_centro, actuator="rtht", **RTHT)
    # The compensated actuator tracks the desired piston motion (tests/test_closed_loop_rtht.py):
    # peak drift within 3 % of the ideal actuator's.
    assert rtht.indices["J3"] == pytest.approx(ideal.indices["J3"], rel=0.03)
    xd, xp = np.asarray(rtht.extra["x_d"]), np.asarray(rtht.extra["x_p"])
    assert np.sqrt(np.mean((xp - xd) ** 2) / np.mean(xd ** 2)) < 0.02
    from mrctl.exceptions import SettingError
    with pytest.raises(SettingError) as e:
        simulate(b, d, "passive-on", el_centro, actuator="hydraulic", **RTHT)
    assert e.value.argument == "actuator"
