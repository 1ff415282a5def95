"""The QFT controllers in the closed loop (mrctl.controllers.qft: qft-clipped, qft-model):
the discretized compensators against an independent scipy realization (transfer
function -> bilinear/ZOH -> lfilter) on random measurements, the laws, the direction
of the seed's designs on the 3-story and 6-story buildings, and bad input."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg
import scipy.signal

import mrctl
from mrctl import _core, records, structures
from mrctl.controllers import LinearFeedback, QftController, make
from mrctl.dampers import presets as dp
from mrctl.exceptions import ParameterError, SettingError
from mrctl.qft import presets as qp

K = 600
PERIOD = 5e-4


def three():
    return structures.presets.three_story(), [dp.rd1005()]


def six():
    return structures.presets.six_story(), [dp.six_story_damper(), dp.six_story_damper()]


def measurements(seed: int, n: int, n_d: int) -> dict:
    rng = np.random.default_rng(seed)
    t = np.arange(K) * PERIOD
    q = np.cumsum(rng.normal(size=(K, n)), axis=0) * 2e-4  # random walk, mm-cm range
    return {"t": t, "q": q, "qd": np.gradient(q, t, axis=0), "acc": rng.normal(size=(K, n)),
            "ag": rng.normal(size=K), "vg": rng.normal(size=K) * 0.1,
            "xg": rng.normal(size=K) * 0.01, "force": rng.normal(size=(K, n_d)) * 500.0,
            "force_physical": rng.normal(size=(K, n_d)) * 10.0}


def core_commands(c, s, m, v_max=5.0, s_f=60.0):
    nd = s.n_dampers
    return _core.controller_samples(c, n=s.n_dof, n_d=nd, dt=c.period, v_max=[v_max] * nd,
                                    s_l=[7.25] * nd, s_f=[s_f] * nd,
                                    d_s=np.asarray(s.D_s, float), l_s=[1.0] * s.n_dof, **m)


def lfilter_reference(comp, x, method):
    """The compensator from its poles, zeros and gain, discretized independently of the
    controller's state space: Tustin by `scipy.signal.bilinear_zpk` in second-order
    sections (sosfilt), ZOH by the matrix exponential of the ``tf2ss`` realization
    stepped in numpy; both from rest."""
    z, p = np.roots(comp.num), np.roots(comp.den)
    k = comp.num[np.flatnonzero(comp.num)[0]] / comp.den[0]
    if method == "tustin":
        zd, pd, kd = scipy.signal.bilinear_zpk(z, p, k, fs=1.0 / PERIOD)
        return scipy.signal.sosfilt(scipy.signal.zpk2sos(zd, pd, kd), x)
    A, B, C, D = scipy.signal.tf2ss(comp.num, comp.den)
    n = A.shape[0]
    E = scipy.linalg.expm(np.block([[A, B], [np.zeros((1, n + 1))]]) * PERIOD)
    Ad, Bd = E[:n, :n], E[:n, n:]
    xs, out = np.zeros(n), np.empty(len(x))
    for i, u in enumerate(x):
        out[i] = (C @ xs)[0] + D[0, 0] * u
        xs = Ad @ xs + Bd[:, 0] * u
    return out


CASES = [(three, "clipped", "G1", ("three-story-g1",)),
         (three, "clipped", "G2", ("three-story-g2",)),
         (six, "clipped", None, ("six-story-g1", "six-story-g2"))]


@pytest.mark.parametrize("method", ["tustin", "zoh"])
@pytest.mark.parametrize("build,law,design,names", CASES)
def test_clipped_force_and_law_match_the_reference(build, law, design, names, method):
    s, d = build()
    c = QftController(s, d, law=law, design=design, period=PERIOD, method=method)
    assert c.presets == names
    m = measurements(len(names) + (method == "zoh"), s.n_dof, s.n_dampers)
    f_c = np.column_stack([lfilter_reference(qp.PRESETS[nm](), m["q"][:, j], method)
                           for j, nm in enumerate(names)])
    # The same discrete system with the direct law gives f_c itself.
    direct = LinearFeedback(c.outputs, c.A, c.B, c.C, c.D, law="direct", period=PERIOD)
    got = core_commands(direct, s, m)
    assert np.max(np.abs(got - f_c)) <= 1e-9 * np.max(np.abs(f_c))
    # Measured forces of the compensator's scale, so that both branches of 5.48 occur.
    m["force"] = m["force"] / 500.0 * np.std(f_c, axis=0)
    if names == ("three-story-g1",):  # 6.29 gives the signed force F_mr: 5.48 itself
        assert c.voltage_law == "clipped"
        want = np.where((f_c - m["force"]) * m["force"] > 0, 5.0, 0.0)
    else:  # z_0 U_d with U_d a magnitude (docs/seed-readings.md #18): 5.48 on magnitudes
        assert c.voltage_law == "magnitude-clipped"
        want = np.where(np.abs(f_c) > np.abs(m["force"]), 5.0, 0.0)
    v = core_commands(c, s, m)
    # Samples where (f_c - f) f sits within round-off of 0 could flip; none here.
    assert np.array_equal(v, want)
    assert 0.1 < np.mean(v > 0) < 0.9


@pytest.mark.parametrize("build,names", [(three, ("three-story-g2",)),
                                         (six, ("six-story-g1", "six-story-g2"))])
def test_model_inversion_matches_the_reference(build, names):
    """v = (|U_d| - alpha_mra) / alpha_mrb with U_d from the loop controller (6.9, 6.31
    read with the magnitude, docs/seed-readings.md #18)."""
    s, d = build()
    c = QftController(s, d, law="model", period=PERIOD)
    assert c.voltage_law == "magnitude-inverse"
    m = measurements(11, s.n_dof, s.n_dampers)
    u_d = np.column_stack([
        lfilter_reference(qp.design(nm).loop_controller, 50 * m["q"][:, j], "tustin")
        for j, nm in enumerate(names)])
    want = np.column_stack([(np.abs(u_d[:, j]) - d[j].params["alpha_a"])
                            / d[j].params["alpha_b"] for j in range(len(names))])
    m["q"] = 50 * m["q"]  # displacements of some cm: the 3-story demand crosses alpha_mra
    got = core_commands(c, s, m)
    assert np.max(np.abs(got - want)) <= 1e-9 * np.max(np.abs(want))
    assert np.any(got > 0)
    # The sign of the demand does not matter (the signed reading would idle half of it):
    # the mirrored motion gives the same commands.
    m["q"], m["qd"] = -m["q"], -m["qd"]
    assert np.array_equal(core_commands(c, s, m), got)


def test_three_story_model_read_in_cm_acts():
    """6.37 with its input read in cm (the reconstruction of docs/seed-readings.md #19):
    the command leaves 0 V and the drift falls below passive-off's."""
    s, d = three()
    rec = records.bundled("el-centro").scaled(0.4)
    kw = dict(s_l=7.25, s_f=60.0)
    off = mrctl.simulate(s, d, "passive-off", rec, **kw)
    cm = mrctl.simulate(s, d, QftController(s, d, law="model", input_unit="cm"), rec, **kw)
    assert np.max(cm.v) > 1.0 and cm.indices["J1"] < off.indices["J1"]
    with pytest.raises(ParameterError, match="input_unit"):
        QftController(s, d, law="model", input_unit="mm")


def test_three_story_clipped_direction():
    """El Centro x 0.4: 6.29 clipped cuts the drift and the RMS acceleration; the
    switching on a displacement feedback raises the peak acceleration (J1 > 1); the
    damper only dissipates (semiactive: its work on the structure is negative)."""
    s, d = three()
    rec = records.bundled("el-centro").scaled(0.4)
    r = mrctl.simulate(s, d, "qft-clipped", rec, s_l=7.25, s_f=60.0)
    unc = mrctl.simulate(s, d, "uncontrolled", rec, with_uncontrolled=False).indices["J3"]
    assert r.indices["J2"] < 0.8
    assert r.indices["J3"] < 0.6 * unc
    power = r.force[:, 0] * r.qd[:, 0]  # damper force x elongation rate
    dt = np.diff(r.t)
    dissipated = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * dt)])
    assert dissipated[-1] > 0
    # The energy the damper has absorbed since t = 0 is not monotone: z and the k_mr x_p
    # term (switched with v) store and give back some, at most 1.1 % of the total here,
    # and it goes below zero only by that stored energy early on (-1.6 J of 7600 J).
    assert np.min(dissipated) > -1e-3 * dissipated[-1]
    assert np.min(dissipated - np.maximum.accumulate(dissipated)) > -0.02 * dissipated[-1]


def test_three_story_model_inversion_commands_zero():
    """6.37 as printed: |u_d| stays below alpha_mra = 33.27 N/m (|G2| <= 418 N/m per m
    at every frequency, drifts of a few cm), so 6.31 inverted commands 0 V throughout:
    the run is passive-off exactly (the seed's Table 6.2, J5 = 0.11, does not show this;
    reported)."""
    s, d = three()
    rec = records.bundled("el-centro").scaled(0.4)
    kw = dict(s_l=7.25, s_f=60.0, with_uncontrolled=False)
    r = mrctl.simulate(s, d, "qft-model", rec, **kw)
    off = mrctl.simulate(s, d, "passive-off", rec, **kw)
    assert np.all(r.v == 0.0)
    assert np.array_equal(r.q, off.q)


@pytest.mark.parametrize("ctl", ["qft-clipped", "qft-model"])
def test_six_story_direction(ctl):
    """El Centro x 0.4 (Rosenbrock: RK4 at 2.5e-4 s diverges on the stiff dampers under
    the switching commands): both laws cut J1, J2 and the first-floor drift."""
    s, d = six()
    rec = records.bundled("el-centro").scaled(0.4)
    r = mrctl.simulate(s, d, ctl, rec, dt=5e-4, method="rosenbrock")
    unc = mrctl.simulate(s, d, "uncontrolled", rec, with_uncontrolled=False, dt=5e-4)
    assert r.indices["J1"] < 1 and r.indices["J2"] < 1
    assert r.peaks["q"][0] < 0.9 * unc.peaks["q"][0]
    # The magnitude laws command most of the time, and leave V_max near |U_d| = 0.
    assert np.mean(r.v > 0) > 0.5 and np.mean(r.v < 5.0 - 1e-9) > 0.02


def test_six_story_table_6_1_j1():
    """Table 6.1 with the shipped 6-story cases (4 RK4 substeps of 2.5e-4 s, records x
    0.4): qft-model's J1 within 0.06 of the seed's 0.8185 / 0.6268 / 0.8244 (El Centro,
    Loma Prieta, Northridge), the |U_d| law (docs/seed-readings.md #18)."""
    from mrctl.cases import build, load_shipped

    seed = {"el-centro": 0.8185, "loma-prieta": 0.6268, "northridge": 0.8244}
    for rec, j1 in seed.items():
        r = build(load_shipped(f"six-story-qft-model-{rec}")).run()
        assert abs(r.indices["J1"] - j1) < 0.06, (rec, r.indices["J1"])


def test_factories_and_options():
    s, d = three()
    assert make("qft-clipped", s, d).presets == ("three-story-g1",)
    assert make("qft-clipped", s, d, design="G2").presets == ("three-story-g2",)
    assert make("qft-model", s, d).presets == ("three-story-g2",)
    assert make("qft-clipped", s, d, dt=1e-3).period == 1e-3
    assert make("qft-model", *six()).presets == ("six-story-g1", "six-story-g2")


def test_bad_input():
    s, d = three()
    with pytest.raises(ParameterError, match="design"):
        QftController(s, d, law="clipped", design="G3")
    with pytest.raises(ParameterError, match="u_d"):
        QftController(s, d, law="model", design="G1")
    with pytest.raises(ParameterError, match="law"):
        QftController(s, d, law="bang")
    with pytest.raises(ParameterError, match="floors"):
        QftController(_two_story(), [dp.rd1005()], law="clipped")
    with pytest.raises(ParameterError, match="D_s"):
        QftController(structures.presets.six_story(dampers=[(0, 1), (1, 2)]), six()[1],
                      law="clipped")
    with pytest.raises(ParameterError, match="dampers"):
        QftController(s, [dp.rd1005(), dp.rd1005()], law="clipped")
    with pytest.raises(ParameterError, match="BoucWen"):
        QftController(s, [dp.PRESETS["bingham-prototype-3v"]()], law="model")
    with pytest.raises(SettingError, match="method"):
        QftController(s, d, law="clipped", method="euler")
    with pytest.raises(ParameterError, match="period"):
        QftController(s, d, law="clipped", period=-1e-3)
    with pytest.raises(ParameterError, match="option|unexpected"):
        make("qft-model", s, d, gain=2.0)


def _two_story():
    from mrctl.structures import shear_building

    return shear_building([1e3, 1e3], [1e6, 1e6], damping=None, dampers=[(0, 1)])
