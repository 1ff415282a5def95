"""Fuzz identification: `DamperTest`, `load` of generated test files, the velocity
estimate, and `fit` on short junk-laced tests (one start, few evaluations)."""

from __future__ import annotations

import warnings

import numpy as np
from fuzzkit import JUNK, arrays, assert_finite, clean, fuzz, numbers
from hypothesis import strategies as st

from mrctl import identify
from mrctl.identify import data as id_data
from mrctl.identify.fit import FitWarning


def _times(rng, n):
    return np.arange(n) * 1e-3


def _motion(rng, n):
    return 1e-2 * np.sin(np.linspace(0, 12, n))


def _force(rng, n):
    return 1e3 * np.cos(np.linspace(0, 12, n)) + rng.standard_normal(n)


@st.composite
def damper_tests(draw):
    n = draw(st.integers(0, 60))
    return dict(t=draw(arrays(n, _times)), x=draw(arrays(n, _motion)),
                xdot=draw(arrays(n, _motion)), f=draw(arrays(n, _force)),
                v=draw(st.one_of(numbers(-1, 5), arrays(n))),
                command=draw(st.one_of(st.sampled_from(["voltage", "current", "x"]), JUNK)))


@fuzz(kw=damper_tests(), data=st.data())
def test_damper_test_and_fit(kw, data):
    test = clean(identify.DamperTest, **kw)
    if test is None:
        return
    assert_finite(test.t), assert_finite(test.f)
    assert_finite(clean(test.decimate, data.draw(st.one_of(st.integers(-1, 5), JUNK))))
    assert_finite(clean(test.window, data.draw(numbers(-1, 1)), data.draw(numbers(-1, 1))))
    model = data.draw(st.one_of(st.sampled_from(["bingham", "bouc-wen", "dahl", "x"]), JUNK))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FitWarning)
        result = clean(identify.fit, model, test, starts=1, max_nfev=20,
                       transient=data.draw(numbers(-1, 1), label="transient"),
                       fixed=data.draw(st.one_of(st.none(), st.dictionaries(
                           st.sampled_from(["n", "x0", "zz"]), numbers(-2, 2), max_size=2),
                           JUNK), label="fixed"))
    if result is not None:
        assert_finite(result.params, "params")


@fuzz(data=st.data())
def test_velocity_estimate(data):
    n = data.draw(st.integers(0, 60))
    assert_finite(clean(id_data.central_difference_velocity, data.draw(arrays(n, _times)),
                        data.draw(arrays(n, _motion)),
                        data.draw(st.one_of(st.none(), numbers(-10, 500)))))


ROWS = st.sampled_from(["t,x,f,v", "0,0,0,0", "0.001,0.1,5,1", "0.002,-0.1,-5,1", "a,b",
                        "1;2;3;4", "nan,1,2,3", "# c", "", "0.003 0.2 7 1",
                        "root:x:0:0:root:/root:/bin/bash", "1e999,0,0,0"])


@fuzz(lines=st.lists(ROWS, max_size=40), data=st.data())
def test_load_generated_files(tmp_path_factory, lines, data):
    p = tmp_path_factory.mktemp("test") / "test.csv"
    p.write_text("\n".join(lines))
    cols = data.draw(st.one_of(st.sampled_from(["t,x,f,v", "t,x,f", "t=t,x=x,f=f,v=v", "t,_,x,f",
                                                "q", ""]), JUNK), label="columns")
    units = data.draw(st.one_of(st.sampled_from(["s,mm,N,V", "s,m,N", "s,parsec,N,V", ""]),
                                JUNK), label="units")
    test = clean(id_data.load, p, cols, units, voltage=data.draw(st.one_of(st.none(),
                                                                           numbers(-1, 5))))
    if test is not None:
        assert_finite(test.f)
    else:
        try:
            id_data.load(p, cols, units)
        except Exception as exc:  # noqa: BLE001
            assert "root:x" not in str(exc)
