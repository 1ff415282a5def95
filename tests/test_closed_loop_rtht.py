"""The RTHT actuator loop of 4.3.5 (``_core.simulate``, ``actuator="rtht"``): the
hydraulic actuator with bumpless transfer (4.25-4.29) and the feed-forward
compensator (4.30-4.35), transfer functions read as SPEC-NOTES item 5, on the seed's
3-story building under El Centro NS x 0.4.

- every block's state-space realization against ``scipy.signal`` (step and
  frequency responses of the same transfer function), unit DC gains;
- the loop against the independent ``reference.rtht`` (scipy blocks, ``solve_ivp``)
  on a 4 s segment with a switching command;
- tracking: RMS(x_p - x_d) / RMS(x_d) with and without the compensator;
- peak drifts with the RTHT actuator against the ideal one.
"""

from __future__ import annotations

import numpy as np
import pytest
from core_run import core_run
from reference import closed_loop as ref
from reference import rtht as ref_rtht
from scipy import signal

from mrctl import _core
from mrctl.dampers import presets
from mrctl.exceptions import ParameterError, SettingError

RECORD = ("ground_motions", "reference", "elcentro1940_NS_classic_dt0.02_mps2.txt")
DT_RECORD = 0.02  # s
SCALE = 0.4
DT = 5e-4  # s, the seed's RK4 step (4.3.6)
G_S = np.array([-1.0, 0.0, 0.0])
L_S = np.ones(3)
D_S = np.array([1.0, 0.0, 0.0])


@pytest.fixture(scope="module")
def record(shared_file):
    ag = SCALE * np.loadtxt(shared_file(*RECORD))
    return np.arange(ag.size) * DT_RECORD, ag


def run(t, ag, controller, dt=DT, **kw):
    m, c, k = ref.matrices()
    return core_run(m, c, k, G_S, L_S, D_S, [presets.rd1005()], t, ag, dt=dt,
                    controller=controller, s_l=ref.S_L, s_f=ref.S_F, **kw)


def rms(a):
    return float(np.sqrt(np.mean(np.square(a))))


# scipy warns on normalizing 1 / (small s^3 + ...): the normalized numerator is large.
@pytest.mark.filterwarnings("ignore::scipy.signal.BadCoefficients")
@pytest.mark.parametrize("name", list(ref_rtht.TRANSFER_FUNCTIONS))
def test_blocks_against_scipy(name):
    num, den = ref_rtht.TRANSFER_FUNCTIONS[name]
    a, b, c, d = _core.rtht_actuator_blocks()[name]
    assert a.shape == (3, 3) and b.shape == (3, 1) and c.shape == (1, 3) and d.shape == (1, 1)
    ss = signal.StateSpace(a, b, c, d)
    tt = np.linspace(0.0, 0.1, 4001)  # s: ten times the slowest time constant
    _, y_ss = signal.step(ss, T=tt)
    _, y_tf = signal.step(signal.TransferFunction(num, den), T=tt)
    assert np.max(np.abs(y_ss - y_tf)) <= 1e-6 * np.max(np.abs(y_tf))
    w = np.logspace(0, 5, 60)  # rad/s
    _, h_ss = signal.freqresp(ss, w)
    _, h_tf = signal.freqresp(signal.TransferFunction(num, den), w)
    assert np.max(np.abs(h_ss - h_tf) / np.abs(h_tf)) <= 1e-9
    dc = (-c @ np.linalg.solve(a, b) + d).item()
    assert dc == pytest.approx(1.0, abs=1e-12)
    blocks = _core.rtht_actuator_blocks()
    assert blocks["tau_t"] == 0.0048 and blocks["k_t"] == 0.2


def test_state_space_realization():
    num, den = [2.0, 3.0, 5.0], [4.0, 1.0, 7.0, 2.0]
    a, b, c, d = _core.state_space(num, den)
    tt = np.linspace(0.0, 20.0, 2001)
    _, y_ss = signal.step(signal.StateSpace(a, b, c, d), T=tt)
    _, y_tf = signal.step(signal.TransferFunction(num, den), T=tt)
    assert np.max(np.abs(y_ss - y_tf)) <= 1e-6 * np.max(np.abs(y_tf))
    a, b, c, d = _core.state_space([3.0, 1.0], [0.0, 2.0, 4.0])  # biproper, leading zero
    assert a.tolist() == [[-2.0]] and d.item() == 1.5 and c.item() == 0.5 - 2.0 * 1.5
    with pytest.raises(ParameterError) as e:
        _core.state_space([1.0, 0.0, 0.0], [1.0, 1.0])  # s^2 / (s + 1): not proper
    assert e.value.argument == "num"
    with pytest.raises(ParameterError) as e:
        _core.state_space([1.0], [0.0])
    assert e.value.argument == "den"


@pytest.mark.parametrize("compensated", [True, False])
def test_against_reference(record, compensated):
    # 3 s of the record; the command is a table sampled and held every 0.1 s, so v
    # and the blend weight v_t move: 0 -> 5 V, held, 5 -> 0 V, 0 -> 2.5 V.
    t, ag = record[0][:151], record[1][:151]
    t_table, v_table, period = [0.0, 1.0, 1.5, 2.5, 3.0], [0.0, 5.0, 5.0, 0.0, 2.5], 0.1
    t_cmd = np.arange(0.0, 3.0 - 1e-9, period)
    want = ref_rtht.simulate(t, ag, t_cmd, np.interp(t_cmd, t_table, v_table), 3.0, 0.01,
                             compensated=compensated)
    # Tolerances (relative to each history's peak): RK4 converges to the reference,
    # at order ~2 only (the Bouc-Wen |x_p'| kinks and the command switches; from 5e-5
    # to 1e-5 s the error falls 24x). Measured at 5e-5 s: displacements <= 1.1e-7,
    # force <= 1.6e-6; at the seed's 5e-4 s: displacements <= 9.2e-6, force <= 1.3e-4
    # (the uncompensated loop; the compensated one is about 10x closer).
    for dt, tol_x, tol_f in [(5e-5, 1e-6, 1e-5), (DT, 1e-4, 1e-3)]:
        got = run(t, ag, _core.Scheduled(t_table, np.array(v_table)[:, None], period=period),
                  dt=dt, decimate=round(0.01 / dt), actuator="rtht",
                  compensator=compensated)
        np.testing.assert_allclose(got["t"], want["t"], rtol=0, atol=1e-12)
        # The last sample (t = 3 s) is a controller sample: the engine records it with
        # the new command (2.5 V), the reference with the one held before.
        for key, tol in [("q", tol_x), ("x_d", tol_x), ("x_c", tol_x), ("x_p", tol_x),
                         ("force_physical", tol_f)]:
            g = got[key] if key == "q" else got[key][:, 0]
            err = np.max(np.abs(g[:-1] - want[key][:-1])) / np.max(np.abs(want[key]))
            assert err <= tol, (dt, key, err)
    if not compensated:
        assert np.array_equal(got["x_c"], got["x_d"])


@pytest.fixture(scope="module")
def runs(record):
    t, ag = record
    out = {}
    for volts in (0.0, 5.0):
        out["ideal", volts] = run(t, ag, _core.Passive([volts], period=None))
        out["rtht", volts] = run(t, ag, _core.Passive([volts], period=None), actuator="rtht")
        out["uncompensated", volts] = run(t, ag, _core.Passive([volts], period=None),
                                          actuator="rtht", compensator=False)
    return out


def test_compensator_tracking(runs):
    # Fig. 4.10 of the seed: the measured piston displacement lies on the desired one,
    # the commanded one visibly leads it. Measured ratios RMS(x_p - x_d) / RMS(x_d):
    # passive-on 0.0114 compensated, 0.461 uncompensated (the actuator's ~20 ms of
    # lag on the stiffened building's response); passive-off 0.0057 and 0.085.
    for volts, comp_max, uncomp_min in [(5.0, 0.02, 0.3), (0.0, 0.01, 0.06)]:
        ratios = {}
        for kind in ("rtht", "uncompensated"):
            r = runs[kind, volts]
            x_d = r["x_d"][:, 0]
            assert np.allclose(x_d, r["q"][:, 0] / ref.S_L, rtol=1e-12, atol=0)
            ratios[kind] = rms(r["x_p"][:, 0] - x_d) / rms(x_d)
        assert ratios["rtht"] < comp_max
        assert ratios["uncompensated"] > uncomp_min
        assert ratios["uncompensated"] > 7.0 * ratios["rtht"]
        # The compensator leads: x_c differs from x_d by more than x_p does.
        r = runs["rtht", volts]
        assert rms(r["x_c"][:, 0] - r["x_d"][:, 0]) > 5.0 * rms(r["x_p"][:, 0] - r["x_d"][:, 0])


def test_peak_drifts_near_ideal(runs):
    # Measured peak 1st-floor drift (cm): passive-off 4.313 ideal, 4.314 rtht
    # (4.335 uncompensated); passive-on 1.094 ideal, 1.070 rtht (1.171 uncompensated).
    for volts, tol in [(0.0, 0.002), (5.0, 0.03)]:
        ideal, rtht = runs["ideal", volts], runs["rtht", volts]
        np.testing.assert_allclose(rtht["peak_drift"], ideal["peak_drift"], rtol=tol)
        assert "x_p" not in ideal and "x_d" not in ideal
    on = runs["rtht", 5.0]
    assert abs(100 * on["J3"] - 1.070) <= 0.005
    assert abs(on["J5"] - 0.113) <= 0.001


def test_settings_errors(record):
    t, ag = record[0][:51], record[1][:51]
    with pytest.raises(SettingError) as e:
        run(t, ag, _core.Passive([5.0], period=None), actuator="hydraulic")
    assert e.value.argument == "actuator"
    # The compensator's poles (~2.9e3 rad/s) leave RK4's stability region at 1e-3 s.
    with pytest.raises(SettingError) as e:
        run(t, ag, _core.Passive([5.0], period=None), dt=1e-3, actuator="rtht")
    assert e.value.argument == "dt"
    r = run(t, ag, _core.Passive([5.0], period=None), dt=1e-3, actuator="rtht", compensator=False)
    assert r["x_p"].shape == (r["t"].size, 1)
