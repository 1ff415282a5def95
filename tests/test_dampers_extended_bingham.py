"""Extended Bingham damper (Gamota & Filisko 1991; seed 2.2) against the piecewise
pre-/post-yield reference (``reference.extended_bingham``), validation, and sanity."""

from __future__ import annotations

import numpy as np
import pytest
from checks import energy, rel_err
from reference import extended_bingham as ref
from reference.bingham import filtered_command
from reference.common import random_histories, sine_histories

from mrctl.dampers import ExtendedBingham
from mrctl.exceptions import ParameterError

DT = 2e-4
DURATION = 0.5  # two cycles of the 4 Hz sine
P = dict(f_ca=20.0, f_cb=40.0, c_0a=500.0, c_0b=200.0, k1=2e3, c1=1e3, k2=5e5, f_0=1.0)
# Fastest rate of the ODE: max(k2 / c_0a, (k1 + k2) / c1) = 1000 1/s.
LAMBDA = max(P["k2"] / P["c_0a"], (P["k1"] + P["k2"]) / P["c1"])


def histories(kind: str):
    if kind == "sine":
        return sine_histories(freq=4.0, amp=0.01, duration=DURATION, dt=DT)
    return random_histories(seed=3, duration=DURATION, dt=DT, amp=0.01)


# The dead zone x1' = sgn(F) max(|F| - f_c, 0) / c0 is Lipschitz but kinked where the
# Bingham element yields or locks, so x1'' jumps there by J = |F'| / c0 (x1' = 0 at
# the switch). An RK4 step across such a jump commits a local error of ~J h^2 / 24
# in x1 and x2 (the Simpson error of a kinked integrand), which the spring k2 turns
# into a force error k2 J h^2 / 24; the switches are isolated and the linear solid
# relaxes the error between them, so we take as the tolerance twice that bound for
# the largest jump, k2 J_max h^2 / 12 (J from the reference's switches), where the
# step resolves the ODE (h * LAMBDA <= 0.05; beyond it the smooth O(h^4) part
# competes). Measured: 0.01-0.35 of the bound.
SUBSTEPS = (4, 8, 16, 32, 64)


@pytest.mark.parametrize("eta", [None, 50.0])
@pytest.mark.parametrize("kind", ["sine", "random"])
def test_against_piecewise_reference(kind, eta):
    d = ExtendedBingham(**P, eta=eta)
    t, x, xd, v = histories(kind)
    fref, sref, kinks = ref.simulate(d.params, t, x, xd, v)
    assert kinks, "the test must cross the yield surface"
    j_max = max(j for _, j in kinks)
    errs = []
    for sub in SUBSTEPS:
        h = DT / sub
        assert h * LAMBDA <= 0.05
        f, s = d.simulate(t, x, xd, v, substeps=sub, return_states=True)
        err = rel_err(f, fref)
        tol = P["k2"] * j_max * h**2 / 12 / np.max(np.abs(fref))
        assert err <= tol, (sub, err, tol)
        errs.append(err)
    assert errs[-1] <= 1e-6
    if eta is not None:
        vf = filtered_command(t, v, eta)
        assert np.max(np.abs(s[:, 2] - vf)) <= 1e-12 * np.max(np.abs(vf))


def test_pre_yield_is_the_linear_solid():
    # Below the yield force the Bingham element stays locked (x1 = 0) and the damper is
    # the standard linear solid: the force amplitude is |k2 (k1 + i w c1) / (k1 + k2 +
    # i w c1)| times the displacement amplitude in steady state.
    d = ExtendedBingham(**{**P, "f_ca": 1e4})
    freq, amp = 4.0, 1e-4
    t, x, xd, _ = sine_histories(freq=freq, amp=amp, duration=1.0, dt=1e-4, v=0.0)
    f, s = d.simulate(t, x, xd, 0.0, substeps=4, return_states=True)
    assert np.all(s[:, 0] == 0.0)
    w = 2 * np.pi * freq
    g = P["k2"] * (P["k1"] + 1j * w * P["c1"]) / (P["k1"] + P["k2"] + 1j * w * P["c1"])
    last = t >= 0.75
    assert np.max(np.abs(f[last] - P["f_0"])) == pytest.approx(abs(g) * amp, rel=1e-4)


@pytest.mark.parametrize("name, bad", [
    ("f_ca", -1.0), ("f_ca", np.nan), ("f_cb", -1.0), ("c_0a", 0.0), ("c_0a", -1.0),
    ("c_0b", -1.0), ("c_0b", np.inf), ("k1", -1.0), ("k1", np.nan), ("c1", 0.0),
    ("c1", -1.0), ("k2", 0.0), ("k2", np.inf), ("f_0", np.nan), ("eta", 0.0),
    ("eta", -1.0),
])
def test_invalid_parameter_is_named(name, bad):
    with pytest.raises(ParameterError) as e:
        ExtendedBingham(**{**P, name: bad})
    assert e.value.argument == name


def steady_cycle(d, v, amp=0.01, freq=2.0, cycles=2, dt=1e-4):
    t, x, xd, _ = sine_histories(freq=freq, amp=amp, duration=cycles / freq, dt=dt, v=v)
    # filter (if any) settled at v, so that a locked element never yields
    f, s = d.simulate(t, x, xd, v, substeps=4, state0=[0.0, 0.0, v], return_states=True)
    last = t >= t[-1] - 1.0 / freq - 0.5 * dt
    return t[last], xd[last], f[last], s[last]


@pytest.mark.parametrize("eta", [None, 50.0])
def test_energy_per_cycle_positive_and_loops_shift_up_until_locked(eta):
    # Linear laws on f_c and c0: while the Bingham element yields in the cycle, each
    # volt raises the peak force and the energy. Once f_c exceeds the linear solid's
    # force amplitude |k2 (k1 + i w c1) / (k1 + k2 + i w c1)| a (127 N at 2 Hz, 1 cm:
    # from about 2.7 V on) the element stays locked and the loop is the linear
    # solid's, the same at every higher voltage: the model saturates.
    d = ExtendedBingham(**P, eta=eta)
    cycles = [steady_cycle(d, v) for v in np.arange(0.0, 6.0)]
    e = np.array([energy(*c[:3]) for c in cycles])
    peaks = np.array([c[2].max() for c in cycles])
    troughs = np.array([c[2].min() for c in cycles])
    yields = np.array([np.ptp(c[3][:, 0]) > 0 for c in cycles])
    n = int(yields.sum())
    assert 2 <= n < yields.size and np.all(yields[:n]), yields  # yielding, then locked
    assert np.all(e > 0)
    assert np.all(np.diff(e[:n + 1]) > 0) and np.all(np.diff(peaks[:n + 1]) > 0)
    assert np.all(np.diff(troughs[:n + 1]) < 0)
    np.testing.assert_allclose(peaks[n:], peaks[n], rtol=1e-12)
    np.testing.assert_allclose(e[n:], e[n], rtol=1e-12)
    w = 2 * np.pi * 2.0
    g = P["k2"] * (P["k1"] + 1j * w * P["c1"]) / (P["k1"] + P["k2"] + 1j * w * P["c1"])
    assert 0.5 * (peaks[n] - troughs[n]) == pytest.approx(abs(g) * 0.01, rel=1e-3)
