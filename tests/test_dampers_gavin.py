"""Gavin's hyperbolic-tangent damper (seed 2.8-2.11, 3.2) against an independent
scipy reference (``reference.gavin``), and the integrators on it.

The model is stiff: near x0dot = 0 the yield term has slope f0 / (m0 V_ref) ~ 5e5 1/s
for the seed's prototype at 3 V. Explicit RK4 is accurate at 1e-6 s steps (the seed's
3.3 says 1e-6 s) but far off at 1e-4 s; the L-stable Rosenbrock method (RODAS3) is
accurate at 1e-4 s. Test case: the seed's Fig. 3.5, 4 Hz, 0.8 cm sinusoid at 3 V.
"""

from __future__ import annotations

import numpy as np
import pytest
from checks import rel_err
from reference import bouc_wen as bw_ref
from reference import gavin as ref
from reference.common import random_histories, sine_histories

from mrctl.dampers import Gavin, presets
from mrctl.exceptions import DivergenceError, ParameterError

DT = 1e-4  # sample interval (s)


@pytest.fixture(scope="module")
def fig35():
    """The 4 Hz, 0.8 cm, 3 V sinusoid (two cycles) and its reference force."""
    d = presets.shear_mode_prototype_gavin()
    t, x, xd, v = sine_histories(freq=4.0, amp=0.008, duration=0.5, dt=DT, v=3.0)
    fref, _ = ref.simulate(d.params, t, x, xd, v)
    return d, (t, x, xd, v), fref


def test_reference_is_the_seed_device(fig35):
    # About +-28 N at 3 V, the order of the seed's Fig. 3.5 (and of the Bouc-Wen fit).
    _, _, fref = fig35
    assert 25.0 < np.max(fref) < 32.0
    assert -32.0 < np.min(fref) < -25.0


def test_rk4_at_1e6_s_matches_reference(fig35):
    # 100 RK4 steps per 1e-4 s sample: h = 1e-6 s. Measured 1.2e-9.
    d, h, fref = fig35
    f = d.simulate(*h, method="rk4", substeps=100)
    assert rel_err(f, fref) <= 1e-6


def test_rosenbrock_fixed_at_1e4_s_matches_reference(fig35):
    # One RODAS3 step per sample, h = 1e-4 s (h * 5e5 = 50: stiff). Measured 2.9e-5.
    d, h, fref = fig35
    f = d.simulate(*h, method="rosenbrock-fixed", substeps=1)
    assert rel_err(f, fref) <= 1e-3


@pytest.mark.parametrize("rtol, bound", [(1e-6, 1e-3), (1e-8, 1e-6)])
def test_adaptive_rosenbrock_matches_reference(fig35, rtol, bound):
    # Measured 1.0e-7 at rtol 1e-6 and 1.1e-9 at rtol 1e-8 (atol = 1e-3 rtol).
    d, h, fref = fig35
    f = d.simulate(*h, method="rosenbrock", rtol=rtol, atol=1e-3 * rtol)
    assert rel_err(f, fref) <= bound


def test_rk4_at_1e4_s_is_far_off(fig35):
    # RK4 at h = 1e-4 s does not blow up (the tanh saturates once |x0dot| >> V_ref,
    # where the remaining linear modes, -467 and -1.04e4 1/s, are RK4-stable), but it
    # chatters around x0dot = 0 in the pre-yield phases: measured 24 % force error.
    d, h, fref = fig35
    f = d.simulate(*h, method="rk4", substeps=1)
    assert np.all(np.isfinite(f))
    assert rel_err(f, fref) > 0.1


def varying_voltage(duration=0.25):
    """The 4 Hz, 0.8 cm sine with a voltage sweeping the fit's range 0.6-4 V."""
    t, x, xd, _ = sine_histories(freq=4.0, amp=0.008, duration=duration, dt=DT)
    v = 2.3 - 1.7 * np.cos(2 * np.pi * 6.0 * t)
    return t, x, xd, v


def switching_voltage(duration=0.25):
    """The same sine with the voltage switching 1 V <-> 4 V every 25 ms (one-sample
    ramps, so df/dt is large inside the switching intervals)."""
    t, x, xd, _ = sine_histories(freq=4.0, amp=0.008, duration=duration, dt=DT)
    v = np.where(np.floor(t / 0.025) % 2 == 0, 1.0, 4.0)
    return t, x, xd, v


@pytest.mark.parametrize("case", ["varying", "switching-filtered"])
def test_voltage_dependence_against_reference(case):
    # Exercises the voltage column of the analytic Jacobian (filtered) and the input
    # derivative (df/dt) of the Rosenbrock steps. Measured (varying / switching):
    # 3e-9 / 8e-9 adaptive at rtol 1e-8, 9e-6 / 1.1e-5 fixed at 1e-4 s, 3e-9 RK4 at 1e-6 s.
    # The filtered case starts with v_f = 1 V, the command: from the rest state v_f = 0
    # the fit is outside its range (f0 < 0 below 0.28 V: an anti-damping yield term of
    # rate ~4e4 1/s, near the pole 1/(h gamma) = 2e4 1/s of a 1e-4 s RODAS3 step).
    if case == "varying":
        d, h, s0 = presets.shear_mode_prototype_gavin(), varying_voltage(), [0.0, 0.0, 0.0]
    else:
        d = presets.shear_mode_prototype_gavin().with_params(eta=57.0)
        h, s0 = switching_voltage(), [0.0, 0.0, 1.0]
    fref, yref = ref.simulate(d.params, *h, y0=s0)
    f, states = d.simulate(*h, method="rosenbrock", rtol=1e-8, atol=1e-11, state0=s0,
                           return_states=True)
    assert rel_err(f, fref) <= 1e-6
    assert np.max(np.abs(states[:, 1] - yref[:, 1])) <= 1e-6 * np.max(np.abs(yref[:, 1]))
    f = d.simulate(*h, method="rosenbrock-fixed", state0=s0)
    assert rel_err(f, fref) <= 1e-3
    f = d.simulate(*h, method="rk4", substeps=100, state0=s0)
    assert rel_err(f, fref) <= 1e-6


@pytest.mark.parametrize("kind", ["sine", "random"])
def test_dopri5_on_bouc_wen_matches_reference(kind):
    # RD-1005 (n = 2, filtered), 2e-4 s samples. Measured 3e-8 (sine), 2.6e-8 (random),
    # the level of the reference's own error.
    d = presets.rd1005()
    if kind == "sine":
        h = sine_histories(freq=4.0, amp=0.01, duration=0.5, dt=2e-4)
    else:
        h = random_histories(seed=3, duration=0.5, dt=2e-4, amp=0.01)
    fref, _ = bw_ref.simulate(d.params, *h)
    f = d.simulate(*h, method="dopri5", rtol=1e-9, atol=1e-12)
    assert rel_err(f, fref) <= 1e-6


def test_derivative_and_force_follow_the_equations():
    d = presets.shear_mode_prototype_gavin()
    p = d.params
    s, x, xd, v = [1e-3, 0.01, 0.0], 4e-3, 0.1, 2.0
    k0, k1, c1, f0 = ref.coefficients(p, v)
    acc = (k1 * (x - s[0]) + c1 * (xd - s[1]) - k0 * s[0] - p["c0"] * s[1]
           - f0 * np.tanh(s[1] / p["v_ref"])) / p["m0"]
    np.testing.assert_allclose(d.derivative(s, x, xd, v), [s[1], acc, 0.0], rtol=1e-13)
    assert d.force(s, x, xd, v) == pytest.approx(k1 * (x - s[0]) + c1 * (xd - s[1]),
                                                 rel=1e-13)
    assert d.state_names == ["x0", "x0dot", "v_f"]
    np.testing.assert_array_equal(d.initial_state(), [0.0, 0.0, 0.0])


def test_preset_is_the_seed_fit_in_si():
    d = presets.get("gavin-prototype")
    assert isinstance(d, Gavin)
    p = d.params
    assert p["k1_a"] == pytest.approx(14844.35)  # 148.4435 N/(cm V)
    assert p["k1_b"] == pytest.approx(-4744.74)  # -47.4474 N/cm
    assert p["m0"] == pytest.approx(0.008)  # 0.00008 N s^2/cm
    assert p["v_ref"] == pytest.approx(0.0033)  # 0.330 cm/s
    assert p["c0"] == pytest.approx(74.94)  # 0.7494 N s/cm
    assert p["eta"] is None
    assert Gavin(**p) == d


@pytest.mark.parametrize("name, value", [("m0", 0.0), ("v_ref", -1.0), ("c0", -1.0),
                                         ("k1_a", np.nan), ("f0_b", np.inf), ("eta", 0.0)])
def test_invalid_parameters_are_named(name, value):
    with pytest.raises(ParameterError) as e:
        presets.shear_mode_prototype_gavin().with_params(**{name: value})
    assert e.value.argument == name


def test_negative_intercepts_are_allowed():
    d = presets.shear_mode_prototype_gavin().with_params(k0_b=-1.0, c1_b=-0.1)
    assert d.params["k0_b"] == -1.0


@pytest.mark.parametrize("method", ["rk4", "rosenbrock-fixed", "rosenbrock", "dopri5"])
def test_outside_the_fit_range_the_divergence_is_reported(method):
    # At 0 V the seed's fit has k0 + k1 < 0 and f0 < 0: the force grows like e^(62 t)
    # and overflows near t = 11.4 s; every method reports when, and which state.
    d = presets.shear_mode_prototype_gavin()
    t = np.arange(0.0, 12.0, DT)
    w = 2 * np.pi * 4.0
    with pytest.raises(DivergenceError) as e:
        d.simulate(t, 0.008 * np.sin(w * t), 0.008 * w * np.cos(w * t), 0.0,
                   method=method)
    assert 11.0 < e.value.t < 12.0
    assert e.value.component in (0, 1)
