"""The semiactive suspension rig (seed 4.36-4.51, SPEC-NOTES 7) against an independent
scipy reference, and the seed's rig behaviour (resonance near 1.6 Hz, Fig. 4.16, 5.4.2)."""

from __future__ import annotations

import numpy as np
import pytest
from reference import suspension_rig as ref

from mrctl.dampers import presets
from mrctl.exceptions import ParameterError, ShapeError
from mrctl.suspension import EPS, SuspensionRig, chirp_speed, eccentric_input, preset

DT = 1e-3


@pytest.fixture(scope="module")
def rig():
    return preset()


def _dev(a):
    return np.max(np.abs(a - a[0]))


def test_equilibrium_matches_reference_and_is_at_rest(rig):
    a1, a2 = rig.equilibrium()
    r1, r2, _ = ref.equilibrium(rig.params())
    assert abs(a1 - r1) < 1e-10 and abs(a2 - r2) < 1e-10
    # near the seed's alpha_2,equ = 0.55 rad (5.4.1)
    assert abs(a2 - 0.55) < 0.01
    d = rig.derivative([a1, 0.0, a2, 0.0, 0.0])
    assert np.max(np.abs(d)) < 1e-9


@pytest.mark.parametrize("case", ["0A", "step"])
def test_agrees_with_reference(rig, case):
    # 1 s at the 1.6 Hz resonance; the tire keeps contact and the model is smooth, so
    # fixed-step RK4 must match the tight DOP853 solution. At 1 A the damper's tanh
    # (mu = 130 s/m) makes a fast mode (about -2000 1/s, 330 Hz): 0.1 ms steps resolve it;
    # the current step excites it, hence 0.05 ms there.
    t = np.arange(0.0, 1.0 + DT / 2, DT)
    e, ed, _ = eccentric_input(t, np.full(t.size, 2 * np.pi * 1.6))
    i = np.zeros_like(t) if case == "0A" else np.where(t >= 0.5, 1.0, 0.0)
    out = rig.simulate(t, e, ed, i, substeps=10 if case == "0A" else 20)
    r = ref.simulate(rig.params(), t, e, ed, i)
    for j, name in ((0, "alpha_1"), (2, "alpha_2")):
        err = np.max(np.abs(out[name] - r[:, j])) / _dev(r[:, j])
        assert err <= 1e-6, (name, err)
    for j, name in ((1, "omega_1"), (3, "omega_2"), (6, "f_mr")):
        err = np.max(np.abs(out[name] - r[:, j])) / np.max(np.abs(r[:, j]))
        assert err <= 1e-6, (name, err)
    assert np.min(out["f_g"]) > 0  # smooth case: contact kept


def test_linearized_resonance_near_1_6_hz(rig):
    fn, zeta = rig.natural_frequencies(0.0)
    body = fn[np.argmin(np.abs(fn - 1.6))]
    assert abs(body - 1.6) <= 0.1, fn
    A, B = rig.linearize(0.0)
    assert A.shape == (4, 4) and B.shape == (4, 2)
    # the road enters through the tire, on the lower lever only
    assert B[1, 0] < 0 and np.all(B[[0, 2, 3], :] == 0)


def test_chirp_peak_near_1_6_hz_at_0A(rig):
    # 5.4.2 / Fig. 5.12: the wheel swept 0.75 -> 2 Hz over 20 s, current 0 A.
    t = np.arange(0.0, 20.0 + DT / 2, DT)
    w = chirp_speed(t, 0.75, 2.0)
    out = rig.simulate_wheel(t, w, 0.0)
    dev = np.abs(out["alpha_2"] - rig.equilibrium()[1])
    f_peak = w[np.argmax(dev)] / (2 * np.pi)
    assert abs(f_peak - 1.6) <= 0.1, f_peak


def _resonant_amplitude(rig, i):
    t = np.arange(0.0, 12.0 + DT / 2, DT)
    out = rig.simulate_wheel(t, np.full(t.size, 2 * np.pi * 1.6), i)
    tail = t >= 8.0
    return np.max(np.abs(out["alpha_2"][tail] - rig.equilibrium()[1])), out


def test_current_reduces_resonant_amplitude(rig):
    # 1.6 Hz steady state (Fig. 5.13): the amplitude falls with the current until the
    # damper's friction locks the levers together (about 0.1 A here); beyond, the
    # locked rig's amplitude stays (within 1 %) at less than half the 0 A one.
    amps = [_resonant_amplitude(rig, i)[0] for i in (0.0, 0.01, 0.02, 0.05, 0.25, 1.0)]
    assert np.all(np.diff(amps[:4]) < 0), amps
    assert max(amps[3:]) < 0.5 * amps[0], amps
    assert abs(amps[5] / amps[4] - 1) < 0.01, amps


@pytest.mark.parametrize("i", [0.0, 1.0])
def test_damper_force_within_100_N_on_the_seed_tests(rig, i):
    t = np.arange(0.0, 20.0 + DT / 2, DT)
    chirp = chirp_speed(t, 0.75, 2.0)
    stepped = 2 * np.pi * np.where(t < 10.0, 1.6, 0.1)  # Fig. 5.14: 1.6 Hz -> 0.1 Hz
    resonance = np.full(t.size, 2 * np.pi * 1.6)  # Fig. 5.13
    for w in (chirp, stepped, resonance):
        out = rig.simulate_wheel(t, w, i)
        assert np.max(np.abs(out["f_mr"])) < 100.0


def test_eccentric_input():
    t = np.linspace(0, 1, 101)
    e, ed, phi = eccentric_input(t, 3.0, EPS)
    np.testing.assert_allclose(phi, 3.0 * t, atol=1e-14)
    np.testing.assert_allclose(e, EPS * (1 - np.cos(3 * t)), atol=1e-16)
    np.testing.assert_allclose(ed, EPS * 3 * np.sin(3 * t), atol=1e-15)
    with pytest.raises(ParameterError) as ex:
        eccentric_input(t, 3.0, -1.0)
    assert ex.value.argument == "eps"


@pytest.mark.parametrize("name, value", [("K_s", -1.0), ("J_2", 0.0), ("m_u", np.nan),
                                         ("k_1", -0.1), ("beta", np.inf), ("b", 0.0)])
def test_bad_parameters_name_themselves(name, value):
    with pytest.raises(ParameterError) as ex:
        SuspensionRig(**{name: value})
    assert ex.value.argument == name


def test_bad_construction_and_inputs(rig):
    with pytest.raises(ParameterError) as ex:
        SuspensionRig(K_q=1.0)
    assert ex.value.argument == "K_q"
    with pytest.raises(ParameterError) as ex:  # the tire never reaches the eccentric
        SuspensionRig(D_x=0.5)
    assert ex.value.argument == "equilibrium"
    with pytest.raises(ParameterError) as ex:
        SuspensionRig(damper=presets.rd1097().__class__(f_c1=-1, f_c2=1.5, c_mr1=48,
                                                        c_mr2=14, mu=130, p=1))
    assert ex.value.argument == "f_c1"
    t = np.arange(0.0, 0.01, DT)
    with pytest.raises(ShapeError):
        rig.simulate(t, np.zeros(3), np.zeros(t.size))
    with pytest.raises(ValueError):
        rig.simulate(t, np.zeros(t.size), np.full(t.size, np.nan))
    assert rig.params()["J_2"] == 0.5 and rig.params()["f_c1"] == 62.0


def test_state_shape_and_current_filter(rig):
    with pytest.raises(ShapeError):
        rig.derivative([0.0, 0.0, 0.0])
    # with the damper's first-order current filter (eta = 50 1/s) i_f follows a held
    # 1 A command as 1 - exp(-eta t)
    d = presets.rd1097().__class__(f_c1=62, f_c2=1.5, c_mr1=48, c_mr2=14, mu=130, p=1,
                                   eta=50.0)
    r = SuspensionRig(damper=d)
    assert r.equilibrium() == pytest.approx(rig.equilibrium(), abs=1e-14)
    t = np.arange(0.0, 0.2 + DT / 2, DT)
    out = r.simulate(t, np.zeros_like(t), np.zeros_like(t), 1.0, substeps=4)
    np.testing.assert_allclose(out["i_f"], 1 - np.exp(-50 * t), atol=1e-9)
