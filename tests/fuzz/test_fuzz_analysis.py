"""Fuzz the analysis functions that take arrays and the error norms of `mrctl.metrics`."""

from __future__ import annotations

import numpy as np
from fuzzkit import JUNK, arrays, assert_finite, clean, fuzz, numbers
from hypothesis import strategies as st

from mrctl import analysis, metrics


def _times(rng, n):
    return np.arange(n) * 1e-2


@fuzz(data=st.data())
def test_error_norms(data):
    n = data.draw(st.integers(0, 30), label="n")
    args = [data.draw(arrays(n, _times if k == "t" else None), label=k)
            for k in ("t", "f_exp", "f_pre", "x", "xdot")]
    assert_finite(clean(metrics.error_norms, *args))


@fuzz(data=st.data())
def test_array_analyses(data):
    n = data.draw(st.integers(0, 40), label="n")
    t = data.draw(arrays(n, _times), label="t")
    x = data.draw(arrays(n), label="x")
    w = data.draw(arrays(n), label="w")
    which = data.draw(st.sampled_from(["hinf", "h2", "psd", "reduction", "nperseg"]))
    if which == "hinf":
        out = clean(analysis.hinf_index, x, w, t)
    elif which == "h2":
        out = clean(analysis.h2_cost, x, data.draw(st.one_of(st.none(), arrays(n))), t,
                    S1=data.draw(st.one_of(st.none(), arrays(), JUNK)),
                    S2=data.draw(st.one_of(st.none(), arrays(), JUNK)))
    elif which == "psd":
        out = clean(analysis.psd, x, data.draw(numbers(-1, 1), label="dt"),
                    nperseg=data.draw(st.one_of(st.none(), st.integers(-2, 50), JUNK)),
                    window=data.draw(st.one_of(st.sampled_from(["hann", "boxcar", "x"]), JUNK)))
    elif which == "reduction":
        out = clean(analysis.reduction_percent, x, w)
    else:
        out = clean(analysis.default_nperseg, data.draw(st.one_of(st.integers(-5, 10**6),
                                                                  JUNK)))
    assert_finite(out)
