"""Prefilter synthesis for tracking specs (mrctl.qft.synthesize_prefilter): the band of
allowed |F| against a plain-numpy computation over the plant set, the synthesized F
checked independently (|F T_i| between B_L and B_U for every plant), and the
infeasible cases."""

from __future__ import annotations

import numpy as np
import pytest

from mrctl import qft
from mrctl.exceptions import InfeasibleDesign, ParameterError, SettingError

W = np.logspace(-1, 1.2, 25)


def plant():
    # P = k / (s (s + a)), k in [1, 4], a in [1, 3] (a classic QFT example's shape).
    return qft.UncertainPlant(lambda k, a: ([k], [1.0, a, 0.0]),
                              {"k": qft.interval(1.0, 4.0, 4), "a": qft.interval(1.0, 3.0, 3)},
                              {"k": 2.0, "a": 2.0})


G = qft.Compensator.from_factors(25.0, real_zeros=[-1.5], real_poles=[-60.0])


def spec():
    return qft.Tracking(upper=lambda w: 1.25 / abs(1j * w / 6 + 1),
                        lower=lambda w: 0.8 / abs(1j * w / 1.5 + 1) ** 2)


def closed_loops(Gc, P, w):
    """|L_i / (1 + L_i)| for every plant (numpy, from the plant's own model)."""
    s = 1j * w
    out = []
    for th in P.grid:
        num, den = P.model(**th)
        L = np.polyval(Gc.num, s) / np.polyval(Gc.den, s) * np.polyval(num, s) / np.polyval(den, s)
        out.append(np.abs(L / (1 + L)))
    return np.array(out)


def test_band_matches_numpy():
    lo, hi = qft.prefilter_band(G, plant(), spec(), W)
    T = 20 * np.log10(closed_loops(G, plant(), W))
    bu = np.array([spec().upper(w) for w in W])
    bl = np.array([spec().lower(w) for w in W])
    np.testing.assert_allclose(lo, 20 * np.log10(bl) - T.min(axis=0), atol=1e-9)
    np.testing.assert_allclose(hi, 20 * np.log10(bu) - T.max(axis=0), atol=1e-9)
    assert np.all(lo <= hi)


@pytest.mark.parametrize("structure", [dict(real_poles=2), dict(real_poles=1, real_zeros=1),
                                       dict(complex_poles=1)])
def test_synthesized_prefilter_meets_tracking_for_every_plant(structure):
    r = qft.synthesize_prefilter(G, plant(), spec(), W, **structure)
    assert r.ok and r.margin_db.min() >= 0
    F = r.prefilter
    FT = np.abs(F.freqresp(W))[None, :] * closed_loops(G, plant(), W)
    bu = np.array([spec().upper(w) for w in W])
    bl = np.array([spec().lower(w) for w in W])
    assert np.all(FT <= bu * (1 + 1e-9)) and np.all(FT >= bl * (1 - 1e-9))
    # mrctl's own validation with the prefilter agrees.
    v = qft.validate(G, plant(), [spec()], W, prefilter=F)["tracking"]
    assert v.ok
    assert F.is_proper()


def test_fixed_dc_gain():
    r = qft.synthesize_prefilter(G, plant(), spec(), W, real_poles=2, dc_gain_db=0.0)
    assert r.ok
    assert abs(abs(r.prefilter.freqresp(np.array([1e-6]))[0]) - 1.0) < 1e-6


def test_infeasible_band_and_bad_input():
    weak = qft.Compensator([0.5], [1.0])  # too little gain: the spread exceeds the band
    with pytest.raises(InfeasibleDesign) as e:
        qft.synthesize_prefilter(weak, plant(), spec(), W)
    assert e.value.status == "band"
    with pytest.raises(SettingError):
        qft.synthesize_prefilter(G, plant(), spec(), W, real_zeros=2, real_poles=1)
    with pytest.raises(ParameterError):
        qft.prefilter_band(G, plant(), qft.RobustStability(1.2), W)
    with pytest.raises(InfeasibleDesign) as e:  # a constant F cannot follow the band
        qft.synthesize_prefilter(G, plant(), spec(), W, real_poles=0)
    assert e.value.status == "shape"
