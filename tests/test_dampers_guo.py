"""Guo et al. (2006) hyperbolic-tangent damper (seed 2.12) against its algebraic
reference (``reference.guo``), validation, and physical sanity."""

from __future__ import annotations

import numpy as np
import pytest
from checks import energy, rel_err
from reference import guo as ref
from reference.common import random_histories, sine_histories

from mrctl.dampers import Bingham, Guo
from mrctl.exceptions import ParameterError

DT = 2e-4
P = dict(a1_a=20.0, a1_b=60.0, a2_a=300.0, a2_b=150.0, a3=40.0, v0=0.03, x0=0.004)


def histories(kind: str):
    if kind == "sine":
        return sine_histories(freq=4.0, amp=0.01, duration=0.5, dt=DT)
    return random_histories(seed=7, duration=0.5, dt=DT, amp=0.01)


@pytest.mark.parametrize("kind", ["sine", "random"])
def test_unfiltered_matches_reference_to_rounding(kind):
    # Algebraic: only rounding (of tanh and a few products) separates the two.
    d = Guo(**P)
    t, x, xd, v = histories(kind)
    fref, _ = ref.simulate(d.params, t, x, xd, v)
    assert rel_err(d.simulate(t, x, xd, v), fref) <= 1e-12


@pytest.mark.parametrize("kind", ["sine", "random"])
def test_filtered_matches_reference(kind):
    # Exact filter in the reference; RK4 at eta h = 2.5e-3 errs by ~1e-15 relative.
    d = Guo(**P, eta=50.0)
    t, x, xd, v = histories(kind)
    fref, vfref = ref.simulate(d.params, t, x, xd, v)
    f, s = d.simulate(t, x, xd, v, substeps=4, return_states=True)
    assert np.max(np.abs(s[:, 0] - vfref)) <= 1e-12 * np.max(np.abs(vfref))
    assert rel_err(f, fref) <= 1e-12


def test_bingham_limit():
    # V0 = 0 and A3 -> inf: A1 sgn(xdot) + A2 xdot, the Bingham model (seed, 2.12).
    g = Guo(**{**P, "v0": 0.0, "a3": 1e12})
    b = Bingham(f_ca=P["a1_a"], f_cb=P["a1_b"], c_0a=P["a2_a"], c_0b=P["a2_b"], f_0=0.0)
    t, x, xd, v = histories("random")
    assert rel_err(g.simulate(t, x, xd, v), b.simulate(t, x, xd, v)) <= 1e-12


def test_hysteresis_phase_under_a_sine():
    # x = a sin(wt): the argument is a sqrt(w^2 + p^2) cos(wt - theta0),
    # theta0 = atan(V0 / (w X0)), so the force crosses zero theta0 / w after xdot does.
    w = 2 * np.pi * 4.0
    p = P["v0"] / P["x0"]
    theta0 = np.arctan(P["v0"] / (w * P["x0"]))
    d = Guo(**P)
    tc = (np.pi / 2 + theta0) / w
    assert d.force([0.0], 0.01 * np.sin(w * tc), 0.01 * w * np.cos(w * tc), 1.0) == \
        pytest.approx(0.0, abs=1e-9)
    assert 0.01 * w * np.cos(w * tc) + p * 0.01 * np.sin(w * tc) == pytest.approx(0.0, abs=1e-15)


@pytest.mark.parametrize("name, bad", [
    ("a1_a", -1.0), ("a1_b", np.nan), ("a2_a", -1.0), ("a2_b", np.inf), ("a3", 0.0),
    ("a3", -2.0), ("v0", -0.01), ("v0", np.nan), ("x0", 0.0), ("x0", -1e-3),
    ("eta", 0.0), ("eta", np.inf),
])
def test_invalid_parameter_is_named(name, bad):
    with pytest.raises(ParameterError) as e:
        Guo(**{**P, name: bad})
    assert e.value.argument == name


def steady_cycle(d, v, amp=0.01, freq=2.0, cycles=2, dt=1e-4):
    t, x, xd, _ = sine_histories(freq=freq, amp=amp, duration=cycles / freq, dt=dt, v=v)
    f = d.simulate(t, x, xd, v)
    last = t >= t[-1] - 1.0 / freq - 0.5 * dt
    return t[last], xd[last], f[last]


@pytest.mark.parametrize("eta", [None, 50.0])
def test_energy_per_cycle_positive_and_loops_shift_up(eta):
    # Linear laws on A1 and A2, no saturation: each volt raises peak force and energy.
    d = Guo(**P, eta=eta)
    cycles = [steady_cycle(d, v) for v in np.arange(0.0, 6.0)]
    e = [energy(*c) for c in cycles]
    assert e[0] > 0 and np.all(np.diff(e) > 0), e
    peaks = [c[2].max() for c in cycles]
    troughs = [c[2].min() for c in cycles]
    assert np.all(np.diff(peaks) > 0) and np.all(np.diff(troughs) < 0)
