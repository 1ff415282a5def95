"""Bingham damper (seed 2.1, corrected per SPEC-NOTES item 2; 3.2.1) against its
algebraic reference (``reference.bingham``), validation, and physical sanity."""

from __future__ import annotations

import numpy as np
import pytest
from checks import energy, rel_err
from reference import bingham as ref
from reference.common import random_histories, sine_histories

from mrctl.dampers import Bingham, presets
from mrctl.exceptions import ParameterError

DT = 2e-4
P = dict(f_ca=10.0, f_cb=15.0, c_0a=20.0, c_0b=30.0, f_0=0.5)


def histories(kind: str):
    if kind == "sine":
        return sine_histories(freq=4.0, amp=0.01, duration=0.5, dt=DT)
    return random_histories(seed=5, duration=0.5, dt=DT, amp=0.01)


@pytest.mark.parametrize("kind", ["sine", "random"])
def test_unfiltered_matches_reference_to_rounding(kind):
    # The model is algebraic: the same few products, summed in another order, so
    # only rounding (a few ulps of the largest term) separates the two.
    d = Bingham(**P)
    t, x, xd, v = histories(kind)
    fref, _ = ref.simulate(d.params, t, x, xd, v)
    assert rel_err(d.simulate(t, x, xd, v), fref) <= 1e-12


@pytest.mark.parametrize("kind", ["sine", "random"])
def test_filtered_matches_reference(kind):
    # Against the filter's exact solution: RK4's local error on v_f' = -eta (v_f - v)
    # is ~(eta h)^5 / 120 = 8e-16 relative at eta h = 2.5e-3 (4 substeps), so the
    # filter state and the force agree to ~1e-12.
    d = Bingham(**P, eta=50.0)
    t, x, xd, v = histories(kind)
    fref, vfref = ref.simulate(d.params, t, x, xd, v)
    f, s = d.simulate(t, x, xd, v, substeps=4, return_states=True)
    assert np.max(np.abs(s[:, 0] - vfref)) <= 1e-12 * np.max(np.abs(vfref))
    assert rel_err(f, fref) <= 1e-12


def test_sign_of_zero_velocity_is_zero():
    d = Bingham(**P)
    assert d.force(d.initial_state(), 0.004, 0.0, 3.0) == P["f_0"]
    assert d.force(d.initial_state(), 0.0, 1e-300, 0.0) == pytest.approx(P["f_ca"] + P["f_0"])


def test_preset_is_the_3v_fit_in_si():
    d = presets.get("bingham-prototype-3v")
    assert d.params == dict(f_ca=10.0, f_cb=0.0, c_0a=20.0, c_0b=0.0, f_0=0.0, eta=None)
    # 4 Hz, 0.8 cm (3.2.1): the peak is f_c + c_0 a w = 10 N + 0.2 N s/cm * 20.1 cm/s.
    t, x, xd, _ = sine_histories(freq=4.0, amp=0.008, duration=0.25, dt=1e-4, v=3.0)
    f = d.simulate(t, x, xd, 3.0)
    assert f.max() == pytest.approx(10.0 + 20.0 * 0.008 * 8 * np.pi, rel=1e-6)


@pytest.mark.parametrize("name, bad", [
    ("f_ca", -1.0), ("f_ca", np.nan), ("f_cb", np.inf), ("c_0a", -0.1), ("c_0b", np.nan),
    ("f_0", np.inf), ("eta", 0.0), ("eta", -5.0), ("eta", np.nan),
])
def test_invalid_parameter_is_named(name, bad):
    with pytest.raises(ParameterError) as e:
        Bingham(**{**P, name: bad})
    assert e.value.argument == name


def steady_cycle(d, v, amp=0.01, freq=2.0, cycles=2, dt=1e-4):
    t, x, xd, _ = sine_histories(freq=freq, amp=amp, duration=cycles / freq, dt=dt, v=v)
    f = d.simulate(t, x, xd, v)
    last = t >= t[-1] - 1.0 / freq - 0.5 * dt
    return t[last], xd[last], f[last]


VOLTS = np.arange(0.0, 6.0)


@pytest.mark.parametrize("eta", [None, 50.0])
def test_energy_per_cycle_positive_and_loops_shift_up(eta):
    # Linear laws, no saturation: every volt raises the upper branch and the energy.
    d = Bingham(**P, eta=eta)
    cycles = [steady_cycle(d, v) for v in VOLTS]
    e = [energy(*c) for c in cycles]
    assert e[0] > 0 and np.all(np.diff(e) > 0), e
    peaks = [c[2].max() for c in cycles]
    troughs = [c[2].min() for c in cycles]
    assert np.all(np.diff(peaks) > 0) and np.all(np.diff(troughs) < 0)
