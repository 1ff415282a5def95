"""The mixed H2/Hinf controllers in the closed loop (mrctl.controllers.h2hinf:
h2hinf-model with 7.29, h2hinf-clipped with the modified clipped algorithm): the static
gain and the laws against the numpy reference on random measurements, the gain of the
cached LMI design, the direction on the 3-story building, and bad input."""

from __future__ import annotations

import numpy as np
import pytest
from reference import ctl_linear_feedback as ref

import mrctl
from mrctl import _core, lmi, records, structures
from mrctl.controllers import H2Hinf, make
from mrctl.controllers import h2hinf as mod
from mrctl.dampers import presets as dp
from mrctl.exceptions import ParameterError, ShapeError

K_ROWS = 500
PERIOD = 5e-4
D_S = np.array([[1.0, 0.0, 0.0]])


def three():
    return structures.presets.three_story(), [dp.rd1005()]


def measurements(seed: int) -> dict:
    rng = np.random.default_rng(seed)
    t = np.arange(K_ROWS) * PERIOD
    q = np.cumsum(rng.normal(size=(K_ROWS, 3)), axis=0) * 1e-3
    return {"t": t, "q": q, "qd": np.gradient(q, t, axis=0),
            "acc": rng.normal(size=(K_ROWS, 3)) * 3.0, "ag": rng.normal(size=K_ROWS),
            "vg": np.zeros(K_ROWS), "xg": np.zeros(K_ROWS),
            "force": rng.normal(size=(K_ROWS, 1)) * 2e4,
            "force_physical": rng.normal(size=(K_ROWS, 1)) * 300.0}


def core_commands(c, m):
    return _core.controller_samples(c, n=3, n_d=1, dt=c.period, v_max=[5.0], s_l=[7.25],
                                    s_f=[60.0], d_s=D_S, l_s=[1.0] * 3, **m)


@pytest.mark.parametrize("design", ["mixed", "seed"])
@pytest.mark.parametrize("law", ["model", "clipped"])
def test_laws_match_the_reference(law, design):
    s, d = three()
    f_max = 9e4
    c = H2Hinf(s, d, law=law, design=design, f_max=f_max if law == "clipped" else None,
               period=PERIOD)
    K = mod.gain(design)
    assert np.array_equal(c.K, K)
    m = measurements(3 if law == "model" else 4)
    if design == "seed":  # 7.31's small gain: forces of its own scale
        m["force"] = m["force"] * 0.05
    outputs = [("acc", 0), ("acc", 1), ("acc", 2)]
    empty = np.zeros((0, 0)), np.zeros((0, 3)), np.zeros((1, 0))
    if law == "model":
        want = ref.commands(outputs, *empty, K, "bouc-wen-inverse", m, v_max=[5.0],
                            period=PERIOD, models=[d[0].params], d_s=D_S, s_l=[7.25],
                            s_f=[60.0])
    else:
        want = ref.commands(outputs, *empty, K, "modified-clipped", m, v_max=[5.0],
                            period=PERIOD, f_max=[f_max])
    got = core_commands(c, m)
    assert np.max(np.abs(got - want)) <= 1e-9 * max(1.0, np.max(np.abs(want)))
    if law == "clipped":
        assert 0.1 < np.mean(got > 0) < 0.9
        assert 0 < np.max(got) <= 5.0


def test_gain_is_the_verified_lmi_design_and_cached():
    d = lmi.three_story_design("mixed")
    assert np.allclose(mod.gain("mixed"), d.K, rtol=1e-12, atol=0)
    before = mod._lmi_gain.cache_info().hits
    make("h2hinf-model", *three())
    make("h2hinf-clipped", *three(), s_f=60.0)
    assert mod._lmi_gain.cache_info().hits >= before + 2
    assert mod.gain("seed").tolist() == [[493.90, -4.20, -95.95]]


@pytest.mark.parametrize("ctl", ["h2hinf-model", "h2hinf-clipped"])
def test_direction_on_el_centro(ctl):
    """El Centro x 0.4: both laws cut the peak and RMS accelerations and the drift below
    the uncontrolled building's, and the drift below passive-off's (0 V)."""
    s, d = three()
    rec = records.bundled("el-centro").scaled(0.4)
    kw = dict(s_l=7.25, s_f=60.0)
    r = mrctl.simulate(s, d, ctl, rec, **kw)
    off = mrctl.simulate(s, d, "passive-off", rec, with_uncontrolled=False, **kw)
    unc = mrctl.simulate(s, d, "uncontrolled", rec, with_uncontrolled=False)
    assert r.indices["J1"] < 1 and r.indices["J2"] < 1
    assert r.indices["J3"] < off.indices["J3"] < unc.indices["J3"]
    assert np.any(r.v > 0)


def test_bad_input():
    s, d = three()
    with pytest.raises(ParameterError, match="design"):
        H2Hinf(s, d, law="model", design="lqr")
    with pytest.raises(ParameterError, match="law"):
        H2Hinf(s, d, law="direct", design="seed")
    with pytest.raises(ParameterError, match="3-story"):
        H2Hinf(structures.presets.six_story(), [dp.six_story_damper()] * 2, law="model",
               design="seed")
    with pytest.raises(ParameterError, match="dampers"):
        H2Hinf(s, [dp.rd1005(), dp.rd1005()], law="model", design="seed")
    with pytest.raises(ParameterError, match="BoucWen"):
        H2Hinf(s, [dp.PRESETS["bingham-prototype-3v"]()], law="model", design="seed")
    with pytest.raises(ShapeError, match="D"):
        H2Hinf(s, d, law="model", K=[[1.0, 2.0]])
    with pytest.raises(ParameterError, match="f_max"):
        H2Hinf(s, d, law="clipped", design="seed")
    with pytest.raises(ParameterError, match="option|unexpected"):
        make("h2hinf-model", s, d, gamma=131.0)
