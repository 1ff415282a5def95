"""Spencer et al. (1997) modified Bouc-Wen damper (seed 2.5-2.7, corrected per
SPEC-NOTES item 3) against a tight scipy reference (``reference.spencer_bouc_wen``),
validation, its prototype preset, and physical sanity."""

from __future__ import annotations

import numpy as np
import pytest
from checks import energy, rel_err
from reference import spencer_bouc_wen as ref
from reference.bingham import filtered_command
from reference.common import random_histories, sine_histories

from mrctl.dampers import SpencerBoucWen, presets
from mrctl.exceptions import ParameterError

DT = 2e-4
CM = 0.01


def histories(kind: str):
    if kind == "sine":
        return sine_histories(freq=4.0, amp=0.01, duration=0.5, dt=DT)
    return random_histories(seed=3, duration=0.5, dt=DT, amp=0.01)


# Smooth enough (n = 2): relative force error <= 1e-6. The z equation's rate reaches
# lambda = 2 (phi + beta) |z|max |xdot - ydot| ~ 2e4 1/s on these histories, so RK4
# needs h * lambda ~ 0.1: 32 substeps of the 2e-4 s sample (measured: 2e-8-1.6e-7).
@pytest.mark.parametrize("eta", [None, 190.0])
@pytest.mark.parametrize("kind", ["sine", "random"])
def test_against_reference(kind, eta):
    d = presets.spencer1997_prototype().with_params(eta=eta)
    t, x, xd, v = histories(kind)
    fref, sref = ref.simulate(d.params, t, x, xd, v)
    f, s = d.simulate(t, x, xd, v, substeps=32, return_states=True)
    assert rel_err(f, fref) <= 1e-6
    for k in (0, 1):  # y and z
        assert np.max(np.abs(s[:, k] - sref[:, k])) <= 1e-6 * np.max(np.abs(sref[:, k]))
    if eta is not None:
        vf = filtered_command(t, v, eta)
        assert np.max(np.abs(s[:, 2] - vf)) <= 1e-10 * np.max(np.abs(vf))


def test_preset_table_1_in_si():
    p = presets.get("spencer1997").params
    expected = dict(alpha_a=140 / CM, alpha_b=695 / CM, c0_a=21.0 / CM, c0_b=3.50 / CM,
                    c1_a=283 / CM, c1_b=2.95 / CM, k0=46.9 / CM, k1=5.00 / CM, x0=14.3 * CM,
                    phi=363 / CM**2, beta=363 / CM**2, kappa=301.0, n=2.0, eta=190.0)
    for k, v in expected.items():
        assert p[k] == pytest.approx(v, rel=1e-12), k


def spencer_test(v, cycles=3):
    """Spencer et al.'s test: 2.5 Hz, 1.5 cm sinusoid at constant voltage v."""
    t, x, xd, _ = sine_histories(freq=2.5, amp=0.015, duration=cycles / 2.5, dt=1e-4, v=v)
    d = presets.spencer1997_prototype()
    f = d.simulate(t, x, xd, v, substeps=8, state0=[0.0, 0.0, v])
    last = t >= t[-1] - 1 / 2.5 - 0.5e-4
    return t[last], xd[last], f[last]


def test_peak_force_order_of_magnitude():
    # Spencer et al. (1997) show loops peaking near 1500 N at 2.25 V on this test;
    # the half peak-to-peak force here is ~1620 N (about -k1 x0 = -72 N offset).
    _, _, f = spencer_test(2.25)
    half = 0.5 * (f.max() - f.min())
    assert 1000.0 < half < 2500.0, half
    assert np.mean([f.max(), f.min()]) == pytest.approx(-5.00 / CM * 14.3 * CM, rel=0.05)


def test_energy_positive_and_loops_shift_up_with_voltage():
    # The paper's voltages 0-2.25 V and on to 5 V: linear laws, no saturation.
    cycles = [spencer_test(v) for v in (0.0, 0.75, 1.5, 2.25, 3.5, 5.0)]
    e = [energy(*c) for c in cycles]
    assert e[0] > 0 and np.all(np.diff(e) > 0), e
    peaks = [c[2].max() for c in cycles]
    troughs = [c[2].min() for c in cycles]
    assert np.all(np.diff(peaks) > 0) and np.all(np.diff(troughs) < 0)


def test_z_bounded():
    d = presets.spencer1997_prototype()
    p = d.params
    zb = (p["kappa"] / (p["phi"] + p["beta"])) ** 0.5
    assert d.z_bound() == pytest.approx(zb, rel=1e-14)
    t, x, xd, _ = sine_histories(freq=2.5, amp=0.015, duration=0.8, dt=1e-4, v=2.25)
    _, s = d.simulate(t, x, xd, 2.25, substeps=8, return_states=True)
    assert np.abs(s[:, 1]).max() <= zb * (1 + 1e-12)


P = presets.spencer1997_prototype().params


@pytest.mark.parametrize("name, bad", [
    ("alpha_a", -1.0), ("alpha_b", np.nan), ("c0_a", -1.0), ("c0_b", -1.0),
    ("c1_a", 0.0), ("c1_a", -1.0), ("c1_b", -1.0), ("k0", -1.0), ("k1", -1.0),
    ("x0", np.inf), ("phi", np.nan), ("beta", np.nan), ("beta", -4e6), ("kappa", 0.0),
    ("n", 0.5), ("n", np.nan), ("eta", 0.0), ("eta", -190.0),
])
def test_invalid_parameter_is_named(name, bad):
    with pytest.raises(ParameterError) as e:
        SpencerBoucWen(**{**P, name: bad})
    assert e.value.argument == name


def test_accumulator_offset_and_the_variant_without_it():
    """Spencer et al. (1997)'s x0 = 14.3 cm makes the damper push with k1 x0 = 71.5 N at
    rest; `spencer1997_prototype(accumulator_offset=False)` drops that constant force
    (docs/seed-readings.md #29) and nothing else."""
    with_x0 = presets.spencer1997_prototype()
    without = presets.spencer1997_prototype(accumulator_offset=False)
    t = np.linspace(0.0, 0.1, 1001)
    zero = np.zeros_like(t)
    k1_x0 = with_x0.params["k1"] * with_x0.params["x0"]
    assert k1_x0 == pytest.approx(71.5)
    np.testing.assert_allclose(with_x0.simulate(t, zero, zero, 0.0), -k1_x0, rtol=1e-12)
    np.testing.assert_allclose(without.simulate(t, zero, zero, 0.0), 0.0, atol=1e-12)
    x = 0.01 * np.sin(2 * np.pi * 2.5 * t)
    xd = 0.01 * 2 * np.pi * 2.5 * np.cos(2 * np.pi * 2.5 * t)
    np.testing.assert_allclose(with_x0.simulate(t, x, xd, 1.0) + k1_x0,
                               without.simulate(t, x, xd, 1.0), rtol=1e-9, atol=1e-9)
    assert {k: v for k, v in with_x0.params.items() if k != "x0"} == \
        {k: v for k, v in without.params.items() if k != "x0"}
