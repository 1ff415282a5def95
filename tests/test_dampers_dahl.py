"""Viscous + Dahl damper (seed 2.13-2.14, Ikhouane & Dyke 2007) against its reference."""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest
from checks import energy, rel_err
from reference import dahl as ref
from reference.common import random_histories, sine_histories

from mrctl.dampers import Dahl
from mrctl.exceptions import ParameterError

DT = 2e-4  # sample interval (s) of the test histories
DURATION = 0.5  # s

# A shear-mode damper of the size of the seed's prototype (no published preset here).
PARAMS = dict(k_xa=500.0, k_xb=300.0, k_wa=50.0, k_wb=80.0, rho=2000.0, sigma=1.0)


def histories(kind: str):
    if kind == "sine":
        return sine_histories(freq=4.0, amp=0.01, duration=DURATION, dt=DT)
    return random_histories(seed=5, duration=DURATION, dt=DT, amp=0.01)


@cache
def reference(kind: str, eta, sigma: float):
    """The reference force and states (cached: the scipy solve is the slow part)."""
    p = dict(PARAMS, sigma=sigma, eta=eta)
    return ref.simulate(p, *histories(kind))


# |xdot| makes w' = rho (xdot - sigma |xdot| w) kinked at velocity reversals, where w''
# jumps by J = 2 rho sigma |xddot| |w|. An RK4 step across the kink commits a local
# error of at most ~J h^2 / 24 in w (the Simpson error of a kinked integrand), which
# the contracting w equation then damps; as for the Bouc-Wen n = 1 case we bound the
# global force error by k_w,max J h^2 / 12 and take enough substeps to put that bound
# below 5e-7 of the peak force, so the 1e-6 tolerance holds with a factor 2 to spare.
def kink_substeps(p, t, xd, v, fmax):
    xdd = np.gradient(xd, t)
    J = 2 * p["rho"] * p["sigma"] * np.max(np.abs(xdd)) / p["sigma"]  # |w| <= 1/sigma
    kw = p["k_wa"] + abs(p["k_wb"]) * np.max(np.abs(v))
    h = np.sqrt(5e-7 * fmax * 12 / (kw * J))
    return int(np.ceil(DT / h))


@pytest.mark.parametrize("kind", ["sine", "random"])
@pytest.mark.parametrize("eta", [None, 57.0])
@pytest.mark.parametrize("sigma", [1.0, 0.5])
def test_against_reference(kind, eta, sigma):
    d = Dahl(**{**PARAMS, "sigma": sigma}, eta=eta)
    p = d.params
    t, x, xd, v = histories(kind)
    fref, yref = reference(kind, eta, sigma)
    sub = kink_substeps(p, t, xd, v, np.max(np.abs(fref)))
    f, s = d.simulate(t, x, xd, v, substeps=sub, return_states=True)
    assert rel_err(f, fref) <= 1e-6
    assert np.max(np.abs(s[:, 0] - yref[:, 0])) <= 1e-6 / sigma
    if eta is not None:
        assert np.max(np.abs(s[:, 1] - yref[:, 1])) <= 1e-6 * np.max(np.abs(yref[:, 1]))


def test_scaling_redundancy():
    # w -> a w with (k_w / a, a rho, sigma / a) gives the same force (why sigma = 1).
    a = 2.5
    d1 = Dahl(**PARAMS)
    p = dict(PARAMS, k_wa=PARAMS["k_wa"] / a, k_wb=PARAMS["k_wb"] / a,
             rho=PARAMS["rho"] * a, sigma=PARAMS["sigma"] / a)
    d2 = Dahl(**p)
    t, x, xd, v = histories("random")
    f1 = d1.simulate(t, x, xd, v, substeps=8)
    f2 = d2.simulate(t, x, xd, v, substeps=8)
    assert rel_err(f2, f1) <= 1e-12


@pytest.mark.parametrize("method", ["dopri5", "rosenbrock"])
def test_adaptive_methods_against_reference(method):
    # Every method integrates one sample interval at a time, so no step crosses a
    # kink of the inputs; the adaptive ones at rtol 1e-9 stay well inside 1e-6.
    d = Dahl(**PARAMS, eta=57.0)
    t, x, xd, v = histories("random")
    fref, _ = reference("random", 57.0, 1.0)
    f = d.simulate(t, x, xd, v, method=method, rtol=1e-9, atol=1e-12)
    assert rel_err(f, fref) <= 1e-6


@pytest.mark.parametrize(
    "name,bad",
    [("k_xa", -1.0), ("k_xb", np.nan), ("k_wa", -0.1), ("k_wb", np.inf), ("rho", 0.0),
     ("rho", -5.0), ("sigma", 0.0), ("sigma", np.nan), ("eta", 0.0), ("eta", -1.0)],
)
def test_parameter_errors_name_the_parameter(name, bad):
    with pytest.raises(ParameterError) as e:
        Dahl(**{**PARAMS, name: bad})
    assert e.value.argument == name


def steady_cycle(d, v, freq=2.0, amp=0.01, cycles=3, dt=1e-4):
    t, x, xd, _ = sine_histories(freq=freq, amp=amp, duration=cycles / freq, dt=dt, v=v)
    f, s = d.simulate(t, x, xd, v, substeps=4, return_states=True)
    last = t >= t[-1] - 1.0 / freq - 0.5 * dt
    return t[last], x[last], xd[last], f[last], s[last]


def test_energy_per_cycle_positive_and_growing():
    d = Dahl(**PARAMS)
    e = []
    for v in np.linspace(0.0, 5.0, 6):
        t, _, xd, f, _ = steady_cycle(d, v)
        e.append(energy(t, xd, f))
    assert e[0] > 0 and np.all(np.diff(e) > 0), e
    # At 0 V: viscous k_x pi A^2 omega, plus the Dahl part: after each reversal
    # w = +-(1 - 2 exp(-rho s)) over the travel s, so each stroke 2A gives
    # k_w (2A - 2/rho) (exp(-2 rho A) = e^-40 is negligible).
    A, om = 0.01, 2 * np.pi * 2.0
    exact0 = PARAMS["k_xa"] * np.pi * A**2 * om + 4 * PARAMS["k_wa"] * (A - 1 / PARAMS["rho"])
    assert e[0] == pytest.approx(exact0, rel=1e-3)


def test_loops_shift_up_with_voltage_and_w_bounded():
    d = Dahl(**PARAMS)
    curves = [steady_cycle(d, v) for v in np.linspace(0.0, 5.0, 6)]
    t, x, xd, _, s = curves[0]
    w = s[:, 0]
    assert np.max(np.abs(w)) <= d.w_bound() * (1 + 1e-12)
    assert np.max(np.abs(w)) >= 0.99 * d.w_bound()  # a 1 cm stroke saturates w
    f = np.array([c[3] for c in curves])
    up, down = (xd > 0) & (w > 0), (xd < 0) & (w < 0)
    assert up.sum() > 0.3 * t.size and down.sum() > 0.3 * t.size
    # df/dv = k_xb xdot + k_wb w: the upper branch rises, the lower falls
    assert np.all(np.diff(f[:, up], axis=0) > 0)
    assert np.all(np.diff(f[:, down], axis=0) < 0)


def test_params_round_trip_and_state_names():
    d = Dahl(**PARAMS, eta=30.0)
    assert Dahl(**d.params) == d
    assert d.state_names == ["w", "v_f"]
    assert d.command == "voltage"
