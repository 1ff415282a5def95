"""Story models and yielding structures pickle (by their parameters; the core model is
rebuilt), as Dask needs to ship them to workers: `mrctl.risk.ida` on a cluster ran into
``cannot pickle 'mrctl._core.BilinearStory'`` before."""

from __future__ import annotations

import pickle

import numpy as np

from mrctl.structures import BilinearStory, BoucWenStory, presets


def test_stories_round_trip():
    for s in (BilinearStory(k0=1e6, fy=1e4, b=0.05),
              BoucWenStory(k0=1e6, alpha=0.05, phi=0.5e4, beta=0.5e4, kappa=1.0, n=2.0)):
        back = pickle.loads(pickle.dumps(s))
        assert back == s and back is not s
        d = np.array([0.005, 0.02, 0.0])
        np.testing.assert_array_equal(back.drive(d), s.drive(d))


def test_yielding_structure_round_trips():
    s = presets.six_story_yielding()
    back = pickle.loads(pickle.dumps(s))
    assert [repr(x) for x in back.stories] == [repr(x) for x in s.stories]
    np.testing.assert_array_equal(back.K, s.K)
