"""RD-1097-01 suspension damper, tanh model driven by current (seed 4.52-4.54)."""

from __future__ import annotations

import numpy as np
import pytest
from checks import energy, rel_err
from reference import suspension_tanh as ref
from reference.common import random_histories, sine_histories

from mrctl.dampers import SuspensionTanh, presets
from mrctl.exceptions import NonFiniteError, ParameterError, ShapeError

DT = 2e-4
DURATION = 0.5
I_MAX = 1.0  # A: the RD-1097-01 reaches about 100 N at 1 A (seed 4.4)


def histories(kind: str):
    # the command is a current: 0 .. 1 A
    if kind == "sine":
        return sine_histories(freq=1.6, amp=0.02, duration=DURATION, dt=DT,
                              v=0.5 * (1 - np.cos(np.pi * np.arange(0, DURATION + DT / 2, DT)
                                                  / DURATION)))
    return random_histories(seed=11, duration=DURATION, dt=DT, amp=0.02, vmax=I_MAX)


def test_preset_is_the_seeds_rd1097():
    d = presets.get("rd1097")
    assert isinstance(d, SuspensionTanh) and d.command == "current"
    assert d.params == dict(f_c1=62.0, f_c2=1.5, c_mr1=48.0, c_mr2=14.0, mu=130.0, p=1.0,
                            eta=None)
    # "forces of up to 100 N at a current of 1 A" (seed 4.4) at suspension speeds
    assert 60.0 < d.force(d.initial_state(), 0.0, 0.5, 1.0) < 100.0


@pytest.mark.parametrize("kind", ["sine", "random"])
def test_against_reference_unfiltered(kind):
    # Algebraic model: the force is evaluated, not integrated, so it must agree to
    # rounding.
    d = presets.rd1097()
    t, x, xd, i = histories(kind)
    fref, _ = ref.simulate(d.params, t, x, xd, i)
    assert rel_err(d.simulate(t, x, xd, i), fref) <= 1e-13


@pytest.mark.parametrize("kind", ["sine", "random"])
def test_against_reference_filtered(kind):
    # The filter is linear and smooth between samples: plain RK4 error (h eta)^4 ~ 1e-11.
    d = presets.rd1097().with_params(eta=57.0)
    t, x, xd, i = histories(kind)
    fref, yref = ref.simulate(d.params, t, x, xd, i)
    f, s = d.simulate(t, x, xd, i, return_states=True)
    assert rel_err(f, fref) <= 1e-6
    assert np.max(np.abs(s[:, 0] - yref[:, 0])) <= 1e-8


def test_seed_reading_of_4_52():
    # SPEC-NOTES 8: p x_p enters both terms; at xdot_p = 0 the force is that of
    # velocity p x_p.
    d = presets.rd1097()
    s0 = d.initial_state()
    assert d.force(s0, 0.03, 0.0, 0.4) == pytest.approx(d.force(s0, 0.0, 0.03, 0.4), rel=1e-15)
    f = (62 * 0.4 + 1.5) * np.tanh(130 * 0.05) + (48 * 0.4 + 14) * 0.05
    assert d.force(s0, 0.01, 0.04, 0.4) == pytest.approx(f, rel=1e-14)


def test_inverse_round_trip_and_saturation():
    d = presets.rd1097()
    rng = np.random.default_rng(1)
    x = rng.uniform(-0.02, 0.02, 200)
    xd = rng.uniform(-0.3, 0.3, 200)
    i = rng.uniform(0.0, I_MAX, 200)
    f = ref.force(d.params, x, xd, i)
    back = d.current_for(f, x, xd, I_MAX)
    np.testing.assert_allclose(back, i, rtol=0, atol=1e-10)
    # any desired force: the reference minimizer of |f(i) - f_d| over [0, i_max]
    fd = rng.uniform(-150, 150, 200)
    np.testing.assert_allclose(d.current_for(fd, x, xd, I_MAX),
                               ref.current(d.params, fd, x, xd, I_MAX), rtol=0, atol=1e-12)
    got = d.current_for(fd, x, xd, I_MAX)
    assert np.all((got >= 0) & (got <= I_MAX))
    assert np.any(got == 0.0) and np.any(got == I_MAX)
    # scalars in, float out; s = xdot_p + p x_p = 0: the force cannot depend on i
    assert d.current_for(30.0, 0.0, 0.0, I_MAX) == 0.0
    assert d.current_for(30.0, 0.01, -0.01, I_MAX) == 0.0
    assert isinstance(d.current_for(30.0, 0.0, 0.1, I_MAX), float)
    # broadcasting: one state, several forces
    assert d.current_for([10.0, 20.0, 30.0], 0.0, 0.1, I_MAX).shape == (3,)


def test_inverse_errors():
    d = presets.rd1097()
    with pytest.raises(ParameterError) as e:
        d.current_for(10.0, 0.0, 0.1, 0.0)
    assert e.value.argument == "i_max"
    with pytest.raises(NonFiniteError) as e:
        d.current_for([10.0, np.nan], 0.0, 0.1, 1.0)
    assert (e.value.argument, e.value.index) == ("f_desired", 1)
    with pytest.raises(NonFiniteError) as e:
        d.current_for(10.0, np.inf, 0.1, 1.0)
    assert e.value.argument == "x_p"
    with pytest.raises(ShapeError):
        d.current_for([1.0, 2.0], [0.0, 0.0, 0.0], 0.1, 1.0)


@pytest.mark.parametrize(
    "name,bad",
    [("f_c1", -1.0), ("f_c2", np.nan), ("c_mr1", -1.0), ("c_mr2", np.inf), ("mu", 0.0),
     ("mu", -1.0), ("p", -1.0), ("eta", 0.0)],
)
def test_parameter_errors_name_the_parameter(name, bad):
    with pytest.raises(ParameterError) as e:
        SuspensionTanh(**{**presets.rd1097().params, name: bad})
    assert e.value.argument == name


def steady_cycle(d, i, freq=1.6, amp=0.02, cycles=2, dt=1e-4):
    t, x, xd, _ = sine_histories(freq=freq, amp=amp, duration=cycles / freq, dt=dt, v=i)
    f = d.simulate(t, x, xd, i)
    last = t >= t[-1] - 1.0 / freq - 0.5 * dt
    return t[last], x[last], xd[last], f[last]


def test_energy_per_cycle_positive_and_growing():
    d = presets.rd1097()
    e = []
    for i in np.linspace(0.0, 1.0, 6):
        t, _, xd, f = steady_cycle(d, i)
        e.append(energy(t, xd, f))
    assert e[0] > 0 and np.all(np.diff(e) > 0), e
    # At 0 A: the viscous part c_mr2 pi A^2 omega (the c_mr2 p x_p term is elastic, no
    # work) plus the tanh part, which for mu |s| >> 1 is f_c2 times the integral of
    # sgn(s) dx = 4 A cos(phi), s = xdot + p x leading xdot by phi = atan(p / omega).
    A, om = 0.02, 2 * np.pi * 1.6
    phi = np.arctan(1.0 / om)
    assert e[0] == pytest.approx(14.0 * np.pi * A**2 * om + 4 * 1.5 * A * np.cos(phi), rel=5e-3)


def test_loops_shift_up_with_current():
    d = presets.rd1097()
    curves = [steady_cycle(d, i) for i in np.linspace(0.0, 1.0, 6)]
    t, x, xd, _ = curves[0]
    f = np.array([c[3] for c in curves])
    s = xd + d.params["p"] * x
    # df/di = f_c1 tanh(mu s) + c_mr1 s has the sign of s
    assert np.all(np.diff(f[:, s > 0], axis=0) > 0)
    assert np.all(np.diff(f[:, s < 0], axis=0) < 0)
    assert np.all(np.diff(f.max(axis=1)) > 0) and np.all(np.diff(f.min(axis=1)) < 0)


def test_filter_state_and_round_trip():
    d = presets.rd1097().with_params(eta=40.0)
    assert d.state_names == ["i_f"]
    assert SuspensionTanh(**d.params) == d
