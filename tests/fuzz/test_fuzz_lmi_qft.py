"""Fuzz the design tools: `mrctl.lmi` (the mixed H2/Hinf design on small plants of
every scale, `hinf_norm`) and `mrctl.qft` (specifications, intervals, templates and
bounds, lead-lag), valid values mixed with junk."""

from __future__ import annotations

import numpy as np
from fuzzkit import JUNK, arrays, assert_finite, clean, fuzz, numbers
from hypothesis import strategies as st

from mrctl import lmi, qft

SCALES = st.sampled_from([1.0, 1.0, 1e-8, 1e8, 1e200, 0.0])


@st.composite
def plants(draw):
    """The ten matrices of `mrctl.lmi.Plant` for n = 2 states, one input, one
    disturbance, one output of each kind; one of them sometimes junk."""
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    n = 2
    shapes = [(n, n), (n, 1), (n, 1), (1, n), (1, 1), (1, 1), (1, n), (1, 1), (n, n), (1, 1)]
    mats = [rng.standard_normal(s) for s in shapes]
    mats[4] = mats[5] = mats[7] = np.zeros((1, 1))
    mats[8], mats[9] = np.eye(n), np.eye(1)
    mats[0] = mats[0] * draw(SCALES)
    if draw(st.booleans()):
        i = draw(st.integers(0, 9))
        mats[i] = draw(st.one_of(st.just(np.zeros(shapes[i])), arrays(n=2), JUNK))
    return mats


@fuzz(mats=plants(), mode=st.sampled_from(["hinf", "mixed", "x"]),
      x0=st.one_of(st.none(), arrays(n=2)), gamma=st.one_of(st.none(), numbers(1, 1e4)),
      cost=10)
def test_mixed_design(mats, mode, x0, gamma):
    d = clean(lmi.mixed_h2_hinf_sof, *mats, mode=mode, x0=x0, gamma=gamma)
    if d is not None:
        assert_finite(d.K, "K")
        assert_finite(d.gamma, "gamma")


@fuzz(mats=plants())
def test_hinf_norm(mats):
    r = clean(lmi.hinf_norm, mats[0], mats[2], mats[3], mats[5])
    if r is not None and r[0] != float("inf"):  # inf: A is not stable (documented)
        assert_finite(r, "(norm, omega)")


WEIGHTS = st.one_of(numbers(1e-3, 1e3), JUNK, st.just(lambda w: 1.0 + w),
                    st.just(lambda w: "x"), st.just(lambda w: -w))
SPECS = st.sampled_from([qft.RobustStability, qft.OutputDisturbance, qft.InputDisturbance,
                         qft.ControlEffort])


@fuzz(spec=SPECS, W=WEIGHTS, omega=numbers(1e-3, 1e3))
def test_specs(spec, W, omega):
    s = clean(spec, W)
    if s is not None:
        w = clean(s.weight, omega)
        if w is not None:
            assert_finite(w)
    t = clean(qft.Tracking, W, W)
    if t is not None:
        clean(t.delta_db, omega)


@fuzz(lo=numbers(-1e3, 1e3), hi=numbers(-1e3, 1e3), n=st.one_of(st.integers(-2, 8), JUNK),
      pct=numbers(0, 100))
def test_parameter_sets(lo, hi, n, pct):
    for r in (clean(qft.interval, lo, hi, n), clean(qft.percent, lo, pct, n),
              clean(qft.values, lo, hi)):
        if r is not None:
            assert_finite(np.asarray(r))


@fuzz(omegas=st.one_of(arrays(n=3, good=lambda rng, n: 10 ** rng.uniform(-1, 2, n)), JUNK),
      W=WEIGHTS, spec=st.sampled_from(["stability", "input", "output", "effort", "x"]),
      cost=3)
def test_templates_and_bounds(omegas, W, spec):
    plant = qft.plants.three_story_clipped(n=2)
    tpl = clean(qft.templates, plant, omegas)
    if not tpl:
        return
    b = clean(qft.bounds, tpl[0], spec=spec, W=W)
    if b is not None:
        clean(qft.combine, [b, b])


@fuzz(phase=numbers(-120, 120), omega=numbers(1e-3, 1e3), gain=numbers(1e-3, 1e3))
def test_lead_lag(phase, omega, gain):
    c = clean(qft.lead_lag, phase, omega, gain)
    if c is not None:
        r = clean(c, 1j * 2.0) if callable(c) else None
        if r is not None:
            assert_finite(abs(r))
