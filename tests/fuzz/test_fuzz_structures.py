"""Fuzz the structures: `shear_building`, `from_matrices`, the damping models, modal
analysis, state space, the friction isolator and the presets."""

from __future__ import annotations

import numpy as np
from fuzzkit import JUNK, arrays, assert_finite, clean, fuzz, numbers
from hypothesis import strategies as st

from mrctl import structures
from mrctl.structures import presets


def _positive(rng, n):
    return 1e3 * (1.0 + rng.random(n))


@st.composite
def matrices(draw, n):
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    a = rng.standard_normal((n, n))
    good = a @ a.T + n * np.eye(n)
    kind = draw(st.sampled_from(["good"] * 5 + ["asym", "singular", "neg", "nan", "shape",
                                                "complex", "bool", "huge", "junk"]))
    if kind == "good":
        return good
    if kind == "asym":
        return good + np.triu(np.ones((n, n)), 1)
    if kind == "singular":
        return np.zeros((n, n))
    if kind == "neg":
        return -good
    if kind == "nan":
        good[0, 0] = np.nan
        return good
    if kind == "shape":
        return good[:, :-1]
    if kind == "complex":
        return good + 0j
    if kind == "bool":
        return good > 0
    if kind == "huge":
        return good * 1e300
    return draw(JUNK)


DAMPERS = st.one_of(st.sampled_from([(), [(0, 1)], [(1, 0)], [(0, 0)], [(0, 9)], [(-1, 1)],
                                     [(True, 1)], [(0.5, 1)], [(0, 1, 2)], "x"]), JUNK)
DAMPING = st.one_of(
    st.builds(structures.ModalDamping, st.one_of(numbers(-0.1, 0.5), st.lists(numbers(-0.1, 0.5),
                                                                           max_size=4))),
    st.builds(structures.Rayleigh, ratios=numbers(-0.1, 0.5),
              frequencies=st.one_of(st.none(), st.lists(numbers(-1, 10), max_size=3))),
    JUNK)


def _try(build, *args, **kwargs):
    """Build a damping spec or structure; a spec's own refusal counts as clean."""
    return clean(build, *args, **kwargs)


@fuzz(data=st.data())
def test_shear_building_and_analyses(data):
    n = data.draw(st.integers(0, 5), label="n")
    m = data.draw(arrays(n, _positive), label="masses")
    k = data.draw(arrays(n, _positive), label="stiffnesses")
    try:
        damping = data.draw(DAMPING, label="damping")
    except (TypeError, ValueError):  # the spec refused its own junk (checked elsewhere)
        damping = structures.ModalDamping(0.02)
    s = clean(structures.shear_building, m, k, damping=damping,
              dampers=data.draw(DAMPERS, label="dampers"),
              floor_names=data.draw(st.one_of(st.none(), st.lists(st.text(max_size=3),
                                                                  max_size=6), JUNK)))
    if s is None:
        return
    assert_finite(s)
    assert_finite(clean(s.modes), "modes")
    assert_finite(clean(structures.state_space, s), "state_space")
    assert_finite(clean(structures.chain_matrix, k), "chain_matrix")


@fuzz(data=st.data())
def test_from_matrices(data):
    n = data.draw(st.integers(1, 4), label="n")
    M, C, K = (data.draw(matrices(n), label=x) for x in "MCK")
    s = clean(structures.from_matrices, M, C, K, dampers=data.draw(DAMPERS, label="dampers"),
              L_s=data.draw(st.one_of(st.none(), arrays(n)), label="L_s"),
              coordinates=data.draw(st.one_of(st.sampled_from(["relative", "absolute", "x"]),
                                              JUNK), label="coordinates"))
    assert_finite(s)
    assert_finite(clean(structures.modal_analysis, M, C, K, np.ones(n)), "modal_analysis")
    assert_finite(clean(structures.undamped_modes, M, K), "undamped_modes")


@fuzz(data=st.data())
def test_friction_isolator_and_presets(data):
    iso = clean(structures.FrictionIsolator, *(data.draw(numbers(-1, 10), label=x)
                                               for x in ("mu_max", "delta_mu", "nu", "Q")))
    if iso is not None:
        v = data.draw(arrays(), label="sliding_velocity")
        assert_finite(clean(iso.coefficient, v), "coefficient")
        assert_finite(clean(iso.force, v), "force")
    name = data.draw(st.one_of(st.sampled_from(["three-story", "six-story", "x"]), JUNK))
    assert_finite(clean(presets.get, name))
