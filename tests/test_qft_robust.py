"""Robust stability over the parameter intervals (mrctl.qft.robust_stability): the
Hurwitz matrix and Bialas' segment test against the roots of densely sampled
polynomials, the edge theorem against the grid on the seed's designs, a family whose
instability lies between the grid points, and the refusal of a non-affine model."""

from __future__ import annotations

import numpy as np
import pytest

from mrctl import qft
from mrctl.exceptions import SettingError
from mrctl.qft import presets
from mrctl.qft.robust import hurwitz_matrix, segment_stable


def roots_stable(p) -> bool:
    return bool(np.all(np.roots(p).real < 0))


def random_stable(rng, degree=4):
    roots = []
    for _ in range(rng.integers(0, degree // 2 + 1)):
        a, b = -rng.random() * 0.5 - 0.01, rng.random() * 5
        roots += [a + 1j * b, a - 1j * b]
    while len(roots) < degree:
        roots.append(-rng.random() * 5 - 0.01)
    return np.real(np.poly(roots))


def test_hurwitz_minors_match_the_roots():
    rng = np.random.default_rng(0)
    for _ in range(300):
        p = np.r_[1.0, rng.normal(size=rng.integers(2, 7)) + 0.5]
        H = hurwitz_matrix(p)
        minors = [np.linalg.det(H[:k, :k]) for k in range(1, H.shape[0] + 1)]
        assert (min(minors) > 0) == roots_stable(p)


def sampled_stable(p0, p1, lam):
    """Stability of (1 - lam) p0 + lam p1 at each lam, by the companion eigenvalues."""
    P = (1 - lam)[:, None] * p0 + lam[:, None] * p1
    c = P[:, 1:] / P[:, :1]
    n = c.shape[1]
    comp = np.zeros((lam.size, n, n))
    comp[:, 0, :] = -c
    comp[:, np.arange(1, n), np.arange(n - 1)] = 1.0
    return np.linalg.eigvals(comp).real.max(axis=1) < 0


def test_segment_test_matches_dense_sampling():
    rng = np.random.default_rng(1)
    lam = np.linspace(0.0, 1.0, 2001)
    n_unstable = 0
    for _ in range(250):
        p0, p1 = random_stable(rng), random_stable(rng)
        sampled = sampled_stable(p0, p1, lam)
        ok, bad = segment_stable(p0, p1)
        if all(sampled):
            assert ok  # no instability the sampling sees is missed, and no false alarm
        else:
            n_unstable += 1
            assert not ok
            first = lam[np.argmin(sampled)]
            # The crossing found lies in the sampled unstable stretch's closure.
            unstable = lam[~sampled]
            assert unstable.min() - 1e-3 <= bad <= unstable.max() + 1e-3, (bad, first)
    assert n_unstable > 3  # the test saw some unstable segments


def test_instability_between_grid_points_is_found():
    """Two stable quartics whose segment is unstable in its interior: the grid of the
    two ends says stable, the edge theorem says not."""
    p0 = np.array([1.0, 0.356, 3.355, 0.593, 2.773])
    p1 = np.array([1.0, 0.932, 15.991, 4.609, 43.702])
    assert roots_stable(p0) and roots_stable(p1)
    assert not roots_stable(0.5 * (p0 + p1))
    plant = qft.UncertainPlant(lambda k: ([1.0], (1 - k) * p0 + k * p1),
                               {"k": qft.interval(0.0, 1.0, 2)}, {"k": 0.0})
    G = qft.Compensator([0.0], [1.0])  # the open-loop polynomial itself
    assert qft.closed_loop_stability(G, plant).stable
    r = qft.robust_stability(G, plant)
    assert not r.stable and r.edges == 1 and 0 < r.unstable[0]["lambda"] < 1


@pytest.mark.parametrize("name", ["three-story-g1", "three-story-g2", "six-story-g1",
                                  "six-story-g2"])
@pytest.mark.parametrize("signs", [(-1, 1), (1,)])
def test_seed_designs_edges_agree_with_the_grid(name, signs):
    d = presets.design(name, z0_signs=signs)
    grid = qft.closed_loop_stability(d.loop_controller, d.plant)
    edge = qft.robust_stability(d.loop_controller, d.plant)
    assert edge.intervals == d.plant.ranges
    if not grid.stable:
        assert not edge.stable
    # A dense grid over the same box agrees with the certificate.
    dense = qft.UncertainPlant(d.plant.model, {
        k: (qft.interval(*d.plant.ranges[k], 9) if k in d.plant.ranges else v)
        for k, v in d.plant.parameters.items()}, d.plant.nominal)
    assert qft.closed_loop_stability(d.loop_controller, dense).stable == edge.stable


def test_seed_positive_z0_sets_are_certified():
    """On the |z_0| sets the 6-story G1, G2 and the 3-story G2 are stable over the whole
    intervals; the 3-story G1 (6.29) is unstable everywhere (docs/seed-readings.md #19)."""
    for name, want in (("six-story-g1", True), ("six-story-g2", True),
                       ("three-story-g2", True), ("three-story-g1", False)):
        d = presets.design(name, z0_signs=(1,))
        assert qft.robust_stability(d.loop_controller, d.plant).stable is want


def test_non_affine_model_is_refused():
    plant = qft.UncertainPlant(lambda k: ([1.0], [1.0, k, k * k]),
                               {"k": qft.interval(1.0, 2.0)}, {"k": 1.5})
    with pytest.raises(SettingError, match="affine"):
        qft.robust_stability(qft.Compensator([1.0], [1.0]), plant)
    two = qft.UncertainPlant(lambda a, b: ([1.0], [1.0, a * b, 1.0]),
                             {"a": qft.interval(1.0, 2.0), "b": qft.interval(1.0, 2.0)},
                             {"a": 1.5, "b": 1.5})
    with pytest.raises(SettingError, match="interact"):
        qft.robust_stability(qft.Compensator([1.0], [1.0]), two)


def test_intervals_are_remembered():
    assert qft.interval(1.0, 3.0).lo == 1.0 and qft.interval(1.0, 3.0).hi == 3.0
    assert isinstance(qft.percent(10.0, 5.0), qft.IntervalSamples)
    plant = presets.design("six-story-g1").plant
    assert set(plant.ranges) == {"a1", "c", "k"}  # z_0 is a discrete set
