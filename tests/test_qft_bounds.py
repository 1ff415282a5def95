"""QFT bounds (mrctl.qft.bounds) against a brute-force gain x phase grid.

The brute force evaluates each closed-loop magnitude directly (no quadratic
inequality) for every template point on a 0.02 dB x 10 deg grid (-40 to 60 dB) of the nominal loop
L0 = k e^{j phi}, and the bound must agree with it to 0.1 dB: every brute-force
transition lies within 0.1 dB of a bound edge, and every grid point whose feasibility
disagrees with the bound lies within 0.1 dB of an edge.
"""

from __future__ import annotations

import numpy as np
import pytest

from mrctl import qft
from mrctl.exceptions import ParameterError, SettingError, ShapeError
from mrctl.qft import presets

GAINS = np.arange(-40.0, 60.0 + 1e-9, 0.02)  # dB
PHASES = np.arange(-360.0, 0.0 + 1e-9, 10.0)  # deg
TOL_DB = 0.1


def brute_force(points, P0, kind, W, phases=PHASES, gains=GAINS):
    """Feasibility (phase, gain) of L0 = 10^(g/20) e^{j phi} by direct evaluation."""
    k = 10.0 ** (gains / 20.0)
    ok = np.empty((phases.size, gains.size), bool)
    for j, ph in enumerate(phases):
        L0 = k * np.exp(1j * np.radians(ph))
        L = L0[:, None] * (points / P0)[None, :]
        G = (L0 / P0)[:, None]
        num = {"stability": L, "output": np.ones_like(L), "input": points[None, :] + 0 * L,
               "effort": G + 0 * L}[kind]
        ok[j] = np.all(np.abs(num) <= W * np.abs(1 + L), axis=1)
    return ok


def bound_error(bound, ok, phases=PHASES, gains=GAINS):
    """Largest distance (dB) from a brute-force disagreement or transition to a bound edge."""
    worst = 0.0
    for j in range(len(phases)):
        iv = bound.intervals[j]
        iv = iv[~np.isnan(iv[:, 0])]
        edges = iv[np.isfinite(iv)].ravel()
        forb = np.zeros(gains.size, bool)
        for lo, hi in iv:
            forb |= (gains > lo) & (gains < hi)
        dist = (np.min(np.abs(gains[:, None] - edges[None, :]), axis=1) if edges.size
                else np.full(gains.size, np.inf))
        disagree = forb == ok[j]  # forbidden by the bound but feasible, or vice versa
        if np.any(disagree):
            worst = max(worst, float(dist[disagree].max()))
        flips = np.nonzero(ok[j, 1:] != ok[j, :-1])[0]
        if flips.size:
            mid = 0.5 * (gains[flips] + gains[flips + 1])
            d = (np.min(np.abs(mid[:, None] - edges[None, :]), axis=1) if edges.size
                 else np.full(mid.size, np.inf))
            worst = max(worst, float(d.max()))
    return worst


def textbook_plant():
    # P = k / (s (s + a)), k, a in [1, 10] (Borghesani, Chait & Yaniv 1995 example).
    return qft.UncertainPlant(lambda k, a: ([k], [1.0, a, 0.0]),
                              {"k": qft.interval(1, 10, 5), "a": qft.interval(1, 10, 5)},
                              {"k": 1.0, "a": 1.0}, name="k/(s(s+a))")


CASES = [
    ("textbook", textbook_plant, [0.5, 2.0, 10.0],
     [("stability", 1.2), ("stability", 1.0), ("output", 0.5), ("effort", 2.0)]),
    ("three-story P1", qft.plants.three_story_clipped,
     list(2 * np.pi * np.array(presets.THREE_STORY_HZ)), [("stability", 2.0), ("input", 2e-7)]),
    ("three-story P2", qft.plants.three_story_model,
     list(2 * np.pi * np.array(presets.THREE_STORY_HZ)), [("stability", 2.0), ("input", 3e-6)]),
    ("six-story P1", qft.plants.six_story,
     list(2 * np.pi * np.array(presets.SIX_STORY_HZ)[[0, 2, 5]]),
     [("stability", 1.2), ("input", 3.4e-8)]),
    ("six-story P2", lambda: qft.plants.six_story(2),
     list(2 * np.pi * np.array(presets.SIX_STORY_HZ)[[1, 4]]),
     [("stability", 1.2), ("input", 3.4e-8)]),
]


@pytest.mark.parametrize("name,factory,omegas,specs", CASES, ids=[c[0] for c in CASES])
def test_bounds_match_brute_force(name, factory, omegas, specs):
    plant = factory()
    kinds_seen = set()
    for t in qft.templates(plant, omegas):
        for kind, W in specs:
            b = qft.bounds(t, t.nominal, kind, W, PHASES)
            ok = brute_force(t.points, t.nominal, kind, W)
            err = bound_error(b, ok)
            assert err <= TOL_DB, (name, t.omega, kind, err)
            kinds_seen.update(b.kind)
    assert "two-sided" in kinds_seen or "lower" in kinds_seen


def test_bound_kinds_textbook():
    t = qft.templates(textbook_plant(), [1.0])[0]
    stab = qft.bounds(t, spec="stability", W=1.2)
    assert stab.kind[180] == "two-sided" and stab.kind[90] in ("none", "two-sided")
    assert np.isnan(stab.lower[0]) and np.isnan(stab.upper[0])  # phase -360: no bound
    out = qft.bounds(t, spec="output", W=0.5)
    assert set(out.kind) == {"lower"} and np.all(out.lower == -np.inf)
    same = qft.bounds(t, t.nominal, qft.RobustStability, 1.2)  # spec class + W
    assert np.array_equal(np.nan_to_num(same.intervals), np.nan_to_num(stab.intervals))
    eff = qft.bounds(t, spec="effort", W=0.5)
    assert "upper" in set(eff.kind) and np.all(eff.upper[eff.kind == "upper"] == np.inf)


def test_combine_is_union_and_most_restrictive():
    t = qft.templates(textbook_plant(), [2.0])[0]
    a = qft.bounds(t, spec="stability", W=1.2)
    b = qft.bounds(t, spec="output", W=0.5)
    c = qft.combine([a, b])
    g = np.linspace(-40, 60, 501)
    for ph in c.phases[::7]:
        for gg in g[::25]:
            assert c.allows(ph, gg)[0] == (a.allows(ph, gg)[0] and b.allows(ph, gg)[0])


def test_tracking_bisection_against_brute_force():
    plant = textbook_plant()
    t = qft.templates(plant, [1.0])[0]
    spec = qft.Tracking(upper=1.1, lower=0.6)  # 5.25 dB spread allowed
    b = qft.bounds(t, spec=spec, phases_deg=PHASES, gain_range_db=(-40, 60), scan_step_db=0.25)
    k = 10 ** (GAINS / 20)
    ok = np.empty((PHASES.size, GAINS.size), bool)
    for j, ph in enumerate(PHASES):
        L = (k * np.exp(1j * np.radians(ph)))[:, None] * t.relative[None, :]
        T = 20 * np.log10(np.abs(L / (1 + L)))
        ok[j] = T.max(axis=1) - T.min(axis=1) <= 20 * np.log10(1.1 / 0.6)
    assert bound_error(b, ok) <= TOL_DB
    with pytest.raises(SettingError):
        qft.bounds(t, spec=spec, method="closed-form")


def test_bisection_method_agrees_with_closed_form_for_magnitude_specs():
    t = qft.templates(qft.plants.three_story_clipped(), [2 * np.pi * 3.17])[0]
    a = qft.bounds(t, spec="stability", W=2.0)
    b = qft.bounds(t, spec="stability", W=2.0, method="bisection", scan_step_db=0.1)
    fa = np.nan_to_num(a.intervals, posinf=1e3, neginf=-1e3)
    fb = np.nan_to_num(b.intervals, posinf=1e3, neginf=-1e3)
    assert np.max(np.abs(fa - fb)) < 1e-4


def test_bound_at_arbitrary_phase_is_exact():
    t = qft.templates(textbook_plant(), [1.0])[0]
    b = qft.bounds(t, spec="stability", W=1.2)
    iv = b.at([-180.0, 180.0, -540.0])  # the same phase three times
    assert np.allclose(iv[0], b.intervals[180][:iv[0].shape[0]])
    assert np.allclose(iv[0], iv[1]) and np.allclose(iv[0], iv[2])


def test_bad_input():
    t = qft.templates(textbook_plant(), [1.0])[0]
    with pytest.raises(ParameterError):
        qft.bounds(t, spec="nonsense", W=1.0)
    with pytest.raises(ParameterError):
        qft.bounds(t, spec="stability")  # no W
    with pytest.raises(ParameterError):
        qft.bounds(t, spec=qft.RobustStability(1.2), W=1.2)
    with pytest.raises(ParameterError):
        qft.bounds(t, spec="stability", W=-1.0)
    with pytest.raises(ShapeError):
        qft.bounds(t, spec="stability", W=1.2, phases_deg=np.zeros((2, 2)))
    with pytest.raises(SettingError):
        qft.bounds(t, spec="stability", W=1.2, method="newton")
    with pytest.raises(ParameterError):
        qft.bounds(t, nominal=0.0, spec="stability", W=1.2)
    other = qft.templates(textbook_plant(), [2.0])[0]
    with pytest.raises(ParameterError):
        qft.combine([qft.bounds(t, spec="stability", W=1.2),
                     qft.bounds(other, spec="stability", W=1.2)])
    with pytest.raises(ShapeError):
        qft.combine([qft.bounds(t, spec="stability", W=1.2),
                     qft.bounds(t, spec="output", W=1.2, phases_deg=[-180.0, -90.0])])
    with pytest.raises(ShapeError):
        qft.Template(1.0, np.array([]), 1.0)
    with pytest.raises(ParameterError):
        qft.templates(textbook_plant(), [-1.0])
    with pytest.raises(ParameterError):
        qft.templates(textbook_plant(), [1.0], nominal={"zeta": 1.0})


def test_nominal_choice_moves_the_bound_not_the_spec():
    # A different nominal plant shifts the bound by |P0'/P0| in gain and arg(P0'/P0) in
    # phase: the loop G is judged the same either way.
    plant = textbook_plant()
    t1 = qft.templates(plant, [2.0])[0]
    t2 = qft.templates(plant, [2.0], nominal={"k": 10.0, "a": 10.0})[0]
    assert np.allclose(t1.points, t2.points) and t1.nominal != t2.nominal
    G = 3.0 * np.exp(-0.4j)
    b1 = qft.bounds(t1, spec="stability", W=1.2)
    b2 = qft.bounds(t2, spec="stability", W=1.2)
    for g in (0.5, 1.0, 3.0, 10.0):
        L1, L2 = g * G * t1.nominal, g * G * t2.nominal
        m1 = b1.margin_db(np.degrees(np.angle(L1)), 20 * np.log10(abs(L1)))[0]
        m2 = b2.margin_db(np.degrees(np.angle(L2)), 20 * np.log10(abs(L2)))[0]
        assert (m1 >= 0) == (m2 >= 0) and np.isclose(m1, m2, atol=1e-9)
