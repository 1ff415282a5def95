"""Fuzz the damper models: constructors, `simulate`, `force`, `derivative` (Python and
the compiled classes of ``mrctl._core`` behind them)."""

from __future__ import annotations

import inspect

import numpy as np
import pytest
from fuzzkit import BAD_NUMBERS, JUNK, arrays, assert_finite, clean, fuzz, numbers
from hypothesis import strategies as st

import mrctl.dampers as dampers
from mrctl.dampers import Damper, presets


def _classes():
    return [getattr(dampers, n) for n in dampers.__all__
            if inspect.isclass(getattr(dampers, n)) and getattr(dampers, n) is not Damper
            and callable(getattr(getattr(dampers, n), "simulate", None))]


CLASSES = _classes()


def _valid(cls) -> dict:
    for make in presets.PRESETS.values():
        d = make()
        if type(d) is cls:
            return dict(d.params)
    if cls.__name__ == "NARX":
        rng = np.random.default_rng(0)
        return dict(W1=rng.normal(size=(10, 16)), b1=np.zeros(10), W2=rng.normal(size=(4, 10)),
                    b2=np.zeros(4), W3=rng.normal(size=(1, 4)), b3=np.zeros(1))
    kw = {}
    for name, par in list(inspect.signature(cls.__init__).parameters.items())[1:]:
        kw[name] = par.default if par.default is not inspect.Parameter.empty else \
            (2.0 if name == "n" else 1.0)
    return kw


def _history(rng, n):
    return 1e-2 * np.sin(np.linspace(0, 6, n)) + 1e-3 * rng.standard_normal(n)


def _times(rng, n):
    return np.arange(n) * 1e-3


OPTIONS = {
    "method": st.one_of(st.sampled_from(["rk4", "dopri5", "rosenbrock", "rosenbrock-fixed",
                                         "RK4", "euler", ""]), JUNK),
    "substeps": st.one_of(st.integers(-2, 4), JUNK),
    "rtol": st.one_of(st.sampled_from([1e-6, 1e-3, 1e-13, 1e-300]), BAD_NUMBERS),
    "atol": st.one_of(st.sampled_from([1e-9, 1e-6, 1e-300, 1e-320]), BAD_NUMBERS),
    "h_max": st.one_of(st.sampled_from([np.inf, 1e-3, 1e-5]), BAD_NUMBERS),
    "state0": st.one_of(st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=5),
                        JUNK),
    "return_states": st.one_of(st.booleans(), JUNK),
}


def _short(model, n=12):
    t = np.arange(n) * 1e-3
    x = 1e-3 * np.sin(200 * t)
    return model.simulate(t, x, 0.2 * np.cos(200 * t), 1.0)


@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.__name__)
@fuzz(data=st.data())
def test_constructor(cls, data):
    kw = _valid(cls)
    for name in data.draw(st.lists(st.sampled_from(sorted(kw)), min_size=1, max_size=3,
                                   unique=True), label="replaced"):
        kw[name] = data.draw(st.one_of(numbers(-1e4, 1e4), arrays()), label=name)
    model = clean(cls, **kw)
    if model is not None:
        assert_finite(clean(_short, model))


@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.__name__)
@fuzz(data=st.data())
def test_simulate(cls, data):
    model = cls(**_valid(cls))
    n = data.draw(st.integers(0, 30), label="n")
    t = data.draw(arrays(n, _times), label="t")
    x, xd, v = (data.draw(arrays(n, _history), label=k) for k in ("x", "xdot", "v"))
    opts = {}
    sig = inspect.signature(cls.simulate).parameters
    for name, p in sig.items():
        if p.kind is inspect.Parameter.KEYWORD_ONLY and data.draw(st.booleans()):
            opts[name] = data.draw(OPTIONS.get(name, st.one_of(arrays(n, _history), JUNK)),
                                   label=name)
    out = clean(model.simulate, t, x, xd, v, **opts)
    if out is not None:
        assert_finite(out)
        f = out[0] if isinstance(out, tuple) else out
        assert np.shape(f) == (np.size(t),)


@pytest.mark.parametrize("cls", [c for c in CLASSES if issubclass(c, Damper)],
                         ids=lambda c: c.__name__)
@fuzz(data=st.data())
def test_force_and_derivative(cls, data):
    model = cls(**_valid(cls))
    k = len(model.state_names)
    state = data.draw(st.one_of(
        st.lists(st.floats(-1e3, 1e3), min_size=k, max_size=k),
        st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=k + 2),
        arrays(k), JUNK), label="state")
    x, xd, v = (data.draw(numbers(-1.0, 1.0), label=n) for n in ("x", "xdot", "v"))
    for method in (model.force, model.derivative, model._model.force, model._model.derivative):
        assert_finite(clean(method, state, x, xd, v), method.__name__)


@pytest.mark.parametrize("name", ["Guo", "SuspensionTanh", "Gavin"])
def test_simulate_whose_first_force_overflows(name):
    """Found by the soak run: one sample with xdot = v = 1.26e296 returned the force of
    sample 0 (before any step) as inf; now a DivergenceError at t = 0."""
    from mrctl.exceptions import DivergenceError

    cls = next(c for c in CLASSES if c.__name__ == name)
    big = np.array([1.25730221e296])
    with pytest.raises(DivergenceError) as e:
        cls(**_valid(cls)).simulate(np.array([0.0]), np.array([1.2573e-4]), big, big)
    assert e.value.t == 0.0
