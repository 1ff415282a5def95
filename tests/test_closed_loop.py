"""The closed-loop engine (``mrctl._core.simulate``) on the seed's
3-story RTHT building (4.15-4.22, ideal actuator) under El Centro NS x 0.4.

- passive-off / passive-on against the independent plain-Python RK4 of
  ``reference.closed_loop`` over the whole record: histories to 1e-8 of their peak
  (both integrate the same ODE with the same RK4 steps, so the difference is rounding:
  about 1e-10 is observed; the issue asks for 1e-4);
- the SPEC-NOTES reference figures (J3 = 5.52 / 4.31 / 1.09 cm, J5 = 0.113 on);
- the uncontrolled building against scipy.signal.lsim of its state-space model
  (lsim holds the input first-order between samples, as the engine does, and is
  exact for it; RK4 at 5e-4 s is within ~1e-7 of that);
- commands held between controller samples, and the error cases.
"""

from __future__ import annotations

import numpy as np
import pytest
from core_run import core_run
from reference import closed_loop as ref
from scipy import signal

from mrctl import _core
from mrctl.dampers import presets
from mrctl.exceptions import (
    DivergenceError,
    NonFiniteError,
    ParameterError,
    SettingError,
    ShapeError,
)

RECORD = ("ground_motions", "reference", "elcentro1940_NS_classic_dt0.02_mps2.txt")
DT_RECORD = 0.02  # s
SCALE = 0.4  # the seed's amplitude scale (ch. 5-7)
DT = 5e-4  # s, the seed's RK4 step (4.3.6)
G_S = np.array([-1.0, 0.0, 0.0])  # 4.19
L_S = np.ones(3)
D_S = np.array([1.0, 0.0, 0.0])  # the damper spans floor 1 and the ground


@pytest.fixture(scope="module")
def record(shared_file):
    ag = SCALE * np.loadtxt(shared_file(*RECORD))
    return np.arange(ag.size) * DT_RECORD, ag


def run(record, controller, **kw):
    m, c, k = ref.matrices()
    t, ag = record
    return core_run(m, c, k, G_S, L_S, D_S, [presets.rd1005()], t, ag, dt=DT,
                    controller=controller, s_l=ref.S_L, s_f=ref.S_F, **kw)


def passive(v):
    return _core.Passive([v], period=None)


@pytest.mark.parametrize("volts", [0.0, 5.0])
def test_passive_against_reference(record, volts):
    r = run(record, passive(volts))
    t, x, xd, acc, fs, dissipated = ref.simulate(record[1], DT_RECORD, DT, volts)
    assert r["t"].shape == t.shape
    assert dissipated > 0.0  # G_s = -1 with the resisting force: the damper dissipates
    for got, want in [(r["q"], x), (r["qd"], xd), (r["acc"], acc),
                      (r["force_physical"][:, 0], fs)]:
        assert np.max(np.abs(got - want)) <= 1e-8 * np.max(np.abs(want))
    assert r["J3"] == pytest.approx(np.max(np.abs(x[:, 0])), rel=1e-8)
    assert r["J4"] == pytest.approx(np.max(np.abs(acc[:, 0])), rel=1e-8)
    assert r["J6"] == pytest.approx(np.sqrt(np.mean(fs**2)), rel=1e-8)
    assert np.allclose(r["force"], ref.S_F * r["force_physical"], rtol=1e-12, atol=0)


def test_uncontrolled_against_reference(record):
    r = run(record, None)
    _, x, _, acc, _, _ = ref.simulate(record[1], DT_RECORD, DT, 0.0, with_damper=False)
    assert np.max(np.abs(r["q"] - x)) <= 1e-8 * np.max(np.abs(x))
    assert np.max(np.abs(r["acc"] - acc)) <= 1e-8 * np.max(np.abs(acc))
    assert np.all(r["force"] == 0.0)


def test_spec_notes_reference_figures(record):
    unc = run(record, None)
    off = run(record, passive(0.0))
    on = run(record, passive(5.0), with_uncontrolled=True)
    # SPEC-NOTES "Reference numbers": 5.52, 4.31, 1.09 cm; J5 = 0.113 passive-on.
    assert abs(100 * unc["J3"] - 5.52) <= 0.01
    assert abs(100 * off["J3"] - 4.31) <= 0.01
    assert abs(100 * on["J3"] - 1.09) <= 0.01
    assert abs(on["J5"] - 0.113) <= 0.0005
    assert on["weight"] == pytest.approx(9.80665 * 3 * ref.M, rel=1e-12)
    assert on["J1"] == pytest.approx(on["peak_acc"].max() / unc["peak_acc"].max(), rel=1e-12)
    assert 0.0 < on["J1"] < 1.0 and 0.0 < on["J2"] < 1.0
    assert on["peak_drift"][0] == on["J3"]
    assert on["steps"] == round((record[0][-1] - record[0][0]) / DT)


def test_uncontrolled_against_lsim(record):
    m, c, k = ref.matrices()
    mi = np.linalg.inv(m)
    n = 3
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-mi @ k, -mi @ c]])
    b = np.concatenate([np.zeros(n), -L_S])[:, None]
    # Outputs: relative displacements, then absolute accelerations -M^-1 (K q + C q').
    cc = np.block([[np.eye(n), np.zeros((n, n))], [-mi @ k, -mi @ c]])
    t, ag = record
    _, y, _ = signal.lsim((a, b, cc, np.zeros((2 * n, 1))), ag, t)
    every = round(DT_RECORD / DT)
    r = run(record, None, decimate=every)
    assert r["t"].shape == t.shape
    np.testing.assert_allclose(np.abs(r["q"]).max(axis=0), np.abs(y[:, :n]).max(axis=0),
                               rtol=1e-6)
    np.testing.assert_allclose(np.abs(r["acc"]).max(axis=0), np.abs(y[:, n:]).max(axis=0),
                               rtol=1e-6)


def test_scheduled_commands_are_held(record):
    t, ag = record[0][:101], record[1][:101]
    m, c, k = ref.matrices()
    period = 20 * DT
    r = core_run(
        m, c, k, G_S, L_S, D_S, [presets.rd1005()], t, ag, dt=DT,
        controller=_core.Scheduled([0.0, 2.0], np.array([[0.0], [10.0]]), period=period),
        v_max=3.0, s_l=ref.S_L, s_f=ref.S_F)
    held = np.minimum(5.0 * (np.floor(r["t"] / period + 1e-9) * period), 3.0)
    np.testing.assert_allclose(r["v"][:, 0], held, rtol=0, atol=1e-12)


def test_bad_input(record):
    m, c, k = ref.matrices()
    t, ag = record[0][:51], record[1][:51]
    d = [presets.rd1005()]

    def call(**kw):
        args = dict(m=m, c=c, k=k, g_s=G_S, l_s=L_S, d_s=D_S, dampers=d, t_record=t, ag=ag)
        opts = {key: kw.pop(key) for key in list(kw) if key not in args}
        args.update(kw)
        return core_run(*args.values(), **opts)

    with pytest.raises(ParameterError) as e:
        call(dampers=["not a damper"])
    assert e.value.argument == "dampers"
    with pytest.raises(ShapeError) as e:
        call(dampers=d * 2)
    assert e.value.argument == "dampers"
    with pytest.raises(ParameterError) as e:
        call(m=np.diag([1.0, -1.0, 1.0]))
    assert e.value.argument == "M"
    with pytest.raises(ShapeError) as e:
        call(k=np.eye(2))
    assert e.value.argument == "K"
    with pytest.raises(SettingError) as e:
        call(controller=_core.Passive([1.0], period=1.5 * DT))
    assert e.value.argument == "period"
    with pytest.raises(SettingError) as e:  # omega_max = 2.98e4 rad/s: dt omega = 15
        call(k=1e6 * k)
    assert e.value.argument == "dt"
    with pytest.raises(ParameterError) as e:
        call(controller=("bang-bang", [1.0]))  # not a controller
    assert e.value.argument == "controller"
    bad = ag.copy()
    bad[7] = np.nan
    with pytest.raises(NonFiniteError) as e:
        call(ag=bad)
    assert e.value.argument == "ag"
    with pytest.raises(DivergenceError) as e:
        call(c=-1e8 * np.eye(3))  # growth rate 4.9e3 /s: overflow within 0.2 s
    assert 0.0 < e.value.t < 1.0 and e.value.component in range(8)
