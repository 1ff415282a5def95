"""LuGre-based MR damper (Jimenez & Alvarez-Icaza 2005) against its reference."""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest
from checks import energy, rel_err
from reference import lugre as ref
from reference.common import random_histories, sine_histories

from mrctl.dampers import LuGre
from mrctl.exceptions import ParameterError

DT = 2e-4  # sample interval (s) of the test histories
DURATION = 0.5  # s

# Values of the order of a 1 kN damper (no preset: the paper's could not be checked):
# |z| <= 1/(sigma_0 a_0) = 6.7 mm; at 5 V and 0.25 m/s the z terms give ~630 N and
# the viscous ones ~700 N.
PARAMS = dict(sigma_a=2e4, sigma_0=1.5e4, sigma_1=50.0, sigma_2=800.0, sigma_b=400.0, a_0=0.01)


def histories(kind: str):
    if kind == "sine":
        return sine_histories(freq=4.0, amp=0.01, duration=DURATION, dt=DT)
    return random_histories(seed=7, duration=DURATION, dt=DT, amp=0.01)


@cache
def reference(kind: str, eta):
    """The reference force and states (cached: the scipy solve is the slow part)."""
    return ref.simulate(dict(PARAMS, eta=eta), *histories(kind))


# z' = xdot - sigma_0 a_0 |xdot| z is kinked at velocity reversals, where z'' jumps by
# J = 2 sigma_0 a_0 |xddot| |z| <= 2 |xddot|. As for the Dahl model, the global error in
# z is bounded by J h^2 / 12 (the RK4 step across a kink, then damped by the z
# equation); z enters the force with weight sigma_a + sigma_0 v + sigma_1 sigma_0 a_0
# |xdot| (the last through sigma_1 z'). The substeps put that bound below 5e-7 of the
# peak force.
def kink_substeps(p, t, xd, v, fmax):
    J = 2 * np.max(np.abs(np.gradient(xd, t)))
    weight = (p["sigma_a"] + p["sigma_0"] * np.max(v)
              + p["sigma_1"] * p["sigma_0"] * p["a_0"] * np.max(np.abs(xd)))
    h = np.sqrt(5e-7 * fmax * 12 / (weight * J))
    return int(np.ceil(DT / h))


@pytest.mark.parametrize("kind", ["sine", "random"])
@pytest.mark.parametrize("eta", [None, 57.0])
def test_against_reference(kind, eta):
    d = LuGre(**PARAMS, eta=eta)
    p = d.params
    t, x, xd, v = histories(kind)
    fref, yref = reference(kind, eta)
    sub = kink_substeps(p, t, xd, v, np.max(np.abs(fref)))
    f, s = d.simulate(t, x, xd, v, substeps=sub, return_states=True)
    assert rel_err(f, fref) <= 1e-6
    assert np.max(np.abs(s[:, 0] - yref[:, 0])) <= 1e-6 * d.z_bound()
    if eta is not None:
        assert np.max(np.abs(s[:, 1] - yref[:, 1])) <= 1e-6 * np.max(np.abs(yref[:, 1]))


def test_force_formula_at_a_state():
    # f = sigma_a z + sigma_0 z v + sigma_1 z' + sigma_2 xdot + sigma_b xdot v, no offset.
    d = LuGre(**PARAMS)
    p = PARAMS
    z, x, xd, v = 0.003, 0.001, -0.2, 2.0
    zdot = xd - p["sigma_0"] * p["a_0"] * abs(xd) * z
    assert d.derivative([z, 0.0], x, xd, v)[0] == pytest.approx(zdot, rel=1e-15)
    f = (p["sigma_a"] * z + p["sigma_0"] * z * v + p["sigma_1"] * zdot + p["sigma_2"] * xd
         + p["sigma_b"] * xd * v)
    assert d.force([z, 0.0], x, xd, v) == pytest.approx(f, rel=1e-14)
    assert d.force([0.0, 0.0], 0.01, 0.0, 5.0) == 0.0  # at rest: no force at any voltage


@pytest.mark.parametrize("method", ["dopri5", "rosenbrock"])
def test_adaptive_methods_against_reference(method):
    # Every method integrates one sample interval at a time, so no step crosses a
    # kink of the inputs; the adaptive ones at rtol 1e-9 stay well inside 1e-6.
    d = LuGre(**PARAMS, eta=57.0)
    t, x, xd, v = histories("random")
    fref, _ = reference("random", 57.0)
    f = d.simulate(t, x, xd, v, method=method, rtol=1e-9, atol=1e-12)
    assert rel_err(f, fref) <= 1e-6


@pytest.mark.parametrize(
    "name,bad",
    [("sigma_a", -1.0), ("sigma_0", 0.0), ("sigma_0", np.nan), ("sigma_1", -1.0),
     ("sigma_2", np.inf), ("sigma_b", -0.5), ("a_0", 0.0), ("a_0", -1.0), ("eta", 0.0)],
)
def test_parameter_errors_name_the_parameter(name, bad):
    with pytest.raises(ParameterError) as e:
        LuGre(**{**PARAMS, name: bad})
    assert e.value.argument == name


def steady_cycle(d, v, freq=2.0, amp=0.01, cycles=3, dt=1e-4):
    t, x, xd, _ = sine_histories(freq=freq, amp=amp, duration=cycles / freq, dt=dt, v=v)
    f, s = d.simulate(t, x, xd, v, substeps=2, return_states=True)
    last = t >= t[-1] - 1.0 / freq - 0.5 * dt
    return t[last], x[last], xd[last], f[last], s[last]


def test_energy_per_cycle_positive_and_growing():
    d = LuGre(**PARAMS)
    e = []
    for v in np.linspace(0.0, 5.0, 6):
        t, _, xd, f, _ = steady_cycle(d, v)
        e.append(energy(t, xd, f))
    assert e[0] > 0 and np.all(np.diff(e) > 0), e


def test_loops_shift_up_with_voltage_and_z_bounded():
    d = LuGre(**PARAMS)
    curves = [steady_cycle(d, v) for v in np.linspace(0.0, 5.0, 6)]
    t, x, xd, _, s = curves[0]
    z = s[:, 0]
    assert np.max(np.abs(z)) <= d.z_bound() * (1 + 1e-12)
    # steady cycle: after each stroke 2A, z_max = z_bound tanh(sigma_0 a_0 A)
    lam = PARAMS["sigma_0"] * PARAMS["a_0"]
    assert np.max(np.abs(z)) == pytest.approx(d.z_bound() * np.tanh(lam * 0.01), rel=1e-4)
    f = np.array([c[3] for c in curves])
    # df/dv = sigma_0 z + sigma_b xdot: the upper branch rises, the lower falls
    up, down = (xd > 0) & (z > 0), (xd < 0) & (z < 0)
    assert up.sum() > 0.3 * t.size and down.sum() > 0.3 * t.size
    assert np.all(np.diff(f[:, up], axis=0) > 0)
    assert np.all(np.diff(f[:, down], axis=0) < 0)


def test_params_round_trip_and_state_names():
    d = LuGre(**PARAMS, eta=30.0)
    assert LuGre(**d.params) == d
    assert d.state_names == ["z", "v_f"]
