"""Streams of bad input to every damper class: only ``mrctl.exceptions`` come out.

The classes are discovered from ``mrctl.dampers.__all__`` (anything with a
``simulate``), so models added later are covered. A valid instance of each comes
from a preset of that class, else from its docstring-free defaults (see
`valid_kwargs`). Hypothesis then replaces arguments with junk: wrong lengths,
non-increasing times, NaN/inf anywhere, 2-D arrays, strings, negative or zero
parameters, n < 1, unknown methods, substeps <= 0, negative tolerances, wrong
state lengths. Whatever happens, the only exceptions allowed are the
``mrctl.exceptions`` classes; a pyo3 ``PanicException`` (a ``BaseException``) or a
plain ``TypeError``/``ValueError`` fails the test.
"""

from __future__ import annotations

import inspect
import math
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import mrctl.dampers as dampers
from mrctl.dampers import Damper, presets
from mrctl.exceptions import MrctlError, ParameterError

EXAMPLES = 40  # per class and test: ~10 classes x 3 tests stays well under 30 s
# Random streams locally (to keep finding new cases); a fixed stream in CI (CI=true), so
# that CI is reproducible.
SETTINGS = settings(max_examples=EXAMPLES, deadline=None, database=None,
                    derandomize=bool(os.environ.get("CI")),
                    suppress_health_check=[HealthCheck.too_slow])


def damper_classes():
    out = []
    for name in dampers.__all__:
        obj = getattr(dampers, name)
        if inspect.isclass(obj) and obj is not Damper and callable(getattr(obj, "simulate", None)):
            out.append(obj)
    return out


CLASSES = damper_classes()


def narx_kwargs():
    """A valid NARX of the seed's shape (10-4-1, delays 0..3 and 1..4), random weights."""
    rng = np.random.default_rng(0)
    return dict(W1=rng.normal(size=(10, 16)), b1=np.zeros(10), W2=rng.normal(size=(4, 10)),
                b2=np.zeros(4), W3=rng.normal(size=(1, 4)), b3=np.zeros(1))


def valid_kwargs(cls) -> dict:
    """Constructor keywords of a valid instance of cls."""
    for make in presets.PRESETS.values():
        d = make()
        if type(d) is cls:
            return dict(d.params)
    if cls.__name__ == "NARX":
        return narx_kwargs()
    # No preset: every parameter 1.0 (or its default), n = 2.
    sig = inspect.signature(cls.__init__)
    kw = {}
    for name, par in list(sig.parameters.items())[1:]:
        if par.default is not inspect.Parameter.empty:
            kw[name] = par.default
        else:
            kw[name] = 2.0 if name == "n" else 1.0
    cls(**kw)
    return kw


def check(fn, *args, **kwargs):
    """Call fn; return its result, or None if it raised an mrctl exception; fail on
    anything else (including BaseExceptions such as a pyo3 panic)."""
    try:
        return fn(*args, **kwargs)
    except MrctlError:
        return None
    except BaseException as exc:  # noqa: BLE001 - the point of the test
        pytest.fail(f"{type(exc).__module__}.{type(exc).__qualname__} escaped: {exc!r}")


# --- strategies ------------------------------------------------------------------------
NONFINITE = st.sampled_from([math.nan, math.inf, -math.inf])
BAD_NUMBERS = st.sampled_from([math.nan, math.inf, -math.inf, -1.0, 0.0, -1e300, 1e300,
                               5e-324, -5e-324, 0.5, -0.0])
JUNK = st.one_of(
    BAD_NUMBERS,
    st.sampled_from(["abc", "", None, [], [1.0, 2.0], [[1.0], [2.0, 3.0]], {"a": 1},
                     1 + 2j, True, np.zeros((2, 2)), np.zeros((2, 2, 2)), [-1, 2], [3, 1],
                     (0.5, 1.5), object()]),
    st.integers(min_value=-(2**70), max_value=2**70),
    st.floats(allow_nan=True, allow_infinity=True),
)


def uniform_t(n, dt=1e-3):
    return np.arange(n) * dt


@st.composite
def history(draw, n, name):
    """A valid array of length n, or a bad variant of it."""
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    good = uniform_t(n) if name == "t" else 1e-3 * rng.standard_normal(n)
    kind = draw(st.sampled_from(["good", "good", "good", "short", "long", "empty",
                                 "nonfinite", "2d", "string", "strings", "none",
                                 "scalar", "decreasing", "repeated", "object", "huge"]))
    if kind == "good":
        return good
    if kind == "short":
        return good[: max(n - draw(st.integers(1, n)), 0)]
    if kind == "long":
        return np.concatenate([good, good[-1:] + 1.0])
    if kind == "empty":
        return np.array([])
    if kind == "nonfinite":
        a = good.copy()
        a[draw(st.integers(0, n - 1))] = draw(NONFINITE)
        return a
    if kind == "2d":
        return np.column_stack([good, good])
    if kind == "string":
        return "abc"
    if kind == "strings":
        return ["a"] * n
    if kind == "none":
        return None
    if kind == "scalar":
        return draw(BAD_NUMBERS)
    if kind == "decreasing":
        return good[::-1].copy()
    if kind == "repeated":
        a = good.copy()
        if n > 1:
            i = draw(st.integers(1, n - 1))
            a[i] = a[i - 1]
        return a
    if kind == "object":
        return np.array([object()] * n, dtype=object)
    return good * 1e300  # "huge": finite but absurd


# keyword-only simulate options, by name; unknown names get JUNK
OPTION_STRATEGIES = {
    "method": st.one_of(st.sampled_from(["rk4", "dopri5", "rosenbrock", "rosenbrock-fixed",
                                         "RK4", "euler", "", "rk4 "]), JUNK),
    "substeps": st.one_of(st.integers(-3, 3), JUNK),
    "rtol": st.one_of(st.sampled_from([1e-6, 1e-3]), BAD_NUMBERS, JUNK),
    "atol": st.one_of(st.sampled_from([1e-9, 1e-6]), BAD_NUMBERS, JUNK),
    "h_max": st.one_of(st.sampled_from([math.inf, 1e-3]), BAD_NUMBERS, JUNK),
    "state0": st.one_of(st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=6),
                        JUNK),
    "return_states": st.one_of(st.booleans(), JUNK),
}


def simulate_options(cls):
    sig = inspect.signature(cls.simulate)
    return [n for n, p in sig.parameters.items() if p.kind is inspect.Parameter.KEYWORD_ONLY]


@st.composite
def options(draw, cls, n):
    out = {}
    for name in simulate_options(cls):
        if draw(st.booleans()):
            continue
        if name in OPTION_STRATEGIES:
            out[name] = draw(OPTION_STRATEGIES[name])
        elif name.endswith("_past") or name.startswith("f_"):
            out[name] = draw(st.one_of(history(n, name), JUNK))
        else:
            out[name] = draw(JUNK)
    # keep adaptive runs bounded: a tiny h_max on an adaptive method is only slow
    h = out.get("h_max")
    if isinstance(h, float) and 0 < h < 1e-6:
        out["h_max"] = 1e-6
    for tol in ("rtol", "atol"):
        v = out.get(tol)
        if isinstance(v, float) and 0 < v < 1e-12:
            out[tol] = 1e-12
    return out


# --- tests -----------------------------------------------------------------------------
@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.__name__)
@SETTINGS
@given(data=st.data())
def test_constructor_rejects_junk_cleanly(cls, data):
    kw = valid_kwargs(cls)
    names = sorted(kw)
    bad = data.draw(st.lists(st.sampled_from(names), min_size=1, max_size=3, unique=True))
    for name in bad:
        kw[name] = data.draw(st.one_of(BAD_NUMBERS, JUNK), label=name)
    model = check(cls, **kw)
    if model is not None:  # accepted: it must still simulate or fail cleanly
        t = uniform_t(20)
        x = 1e-3 * np.sin(50 * t)
        check(model.simulate, t, x, 50e-3 * np.cos(50 * t), 1.0)


@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.__name__)
def test_nonfinite_parameters_are_rejected(cls):
    kw = valid_kwargs(cls)
    for name, value in kw.items():
        if not isinstance(value, float):
            continue
        for bad in (math.nan, math.inf, -math.inf):
            with pytest.raises(MrctlError):
                cls(**{**kw, name: bad})


@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.__name__)
@SETTINGS
@given(data=st.data())
def test_simulate_rejects_junk_cleanly(cls, data):
    model = cls(**valid_kwargs(cls))
    n = data.draw(st.integers(1, 12), label="n")
    args = [data.draw(history(n, name), label=name) for name in ("t", "x", "xdot", "v")]
    kw = data.draw(options(cls, n), label="options")
    out = check(model.simulate, *args, **kw)
    if out is not None:
        f = out[0] if isinstance(out, tuple) else out
        assert np.asarray(f).shape == (np.size(args[0]),)


@pytest.mark.parametrize("cls", [c for c in CLASSES if issubclass(c, Damper)],
                         ids=lambda c: c.__name__)
@SETTINGS
@given(data=st.data())
def test_state_methods_reject_junk_cleanly(cls, data):
    model = cls(**valid_kwargs(cls))
    k = len(model.state_names)
    state = data.draw(st.one_of(
        st.lists(st.floats(allow_nan=True, allow_infinity=True), min_size=0, max_size=k + 2),
        JUNK), label="state")
    x, xd, v = (data.draw(st.one_of(st.floats(-1, 1), BAD_NUMBERS, JUNK)) for _ in range(3))
    check(model.derivative, state, x, xd, v)
    check(model.force, state, x, xd, v)


# --- what must be refused, model by model ------------------------------------------------
def test_bouc_wen_forbidden_parameters():
    from mrctl.dampers import BoucWen

    kw = presets.rd1005().params
    for name, value in [("kappa", 0.0), ("kappa", -1.0), ("n", 0.999), ("n", 0.0),
                        ("n", -2.0), ("alpha_a", -1.0), ("c_a", -1.0), ("k_a", -1.0),
                        ("eta", 0.0), ("eta", -57.0), ("beta", -kw["phi"]),
                        ("beta", -kw["phi"] - 1.0), ("kappa", "1.0"), ("n", None)]:
        with pytest.raises(ParameterError):
            BoucWen(**{**kw, name: value})


def test_bouc_wen_forbidden_settings():
    from mrctl.exceptions import SettingError, ShapeError

    d = presets.rd1005()
    t = uniform_t(5)
    z = np.zeros(5)
    for kw in [dict(method="euler"), dict(method=3), dict(substeps=0), dict(substeps=-1),
               dict(substeps=2**70), dict(substeps=10**6 + 1), dict(substeps=2**62),
               dict(substeps="2"), dict(substeps=1.5),
               dict(method="dopri5", rtol=-1e-6), dict(method="dopri5", atol=0.0),
               dict(method="dopri5", rtol=math.nan), dict(method="dopri5", h_max=0.0),
               dict(method="dopri5", rtol="small")]:
        with pytest.raises(SettingError):
            d.simulate(t, z, z, 0.0, **kw)
    with pytest.raises(ShapeError):
        d.simulate(t, z, z, 0.0, state0=[0.0])
