"""Fuzz the suspension rig's single-step entry points (`SuspensionRig.derivative`, the
core's ``derivative`` / ``torques``, its damper's ``current_for``) and the caller-driven
`ClosedLoop.step`.

Stricter than `clean` alone: an argument that is not a real finite number where one is
expected (a boolean, a complex number, NaN/inf, a string, a state that is not a 1-D
sequence of 5 numbers) must raise, never be taken (``True`` as 1.0, ``1+2j`` as 1.0).
"""

from __future__ import annotations

import math
import numbers as pynumbers

import numpy as np
import pytest
from fuzzkit import JUNK, arrays, assert_finite, clean, fuzz, numbers
from hypothesis import strategies as st

from mrctl import ClosedLoop, structures
from mrctl.controllers import Passive
from mrctl.devices import ExternalForce
from mrctl.suspension import preset

RIG = preset()
Y0 = list(RIG._core.equilibrium_state())


def is_good_number(v) -> bool:
    """A real finite number (not a bool): what a float argument must be to be taken."""
    if isinstance(v, np.ndarray) and v.ndim == 0 and v.dtype.kind in "iuf":
        v = v.item()
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, pynumbers.Real):
        return False
    try:
        return math.isfinite(float(v))
    except OverflowError:
        return False


def is_good_vector(a, n: int | None) -> bool:
    """A 1-D sequence of good numbers (of length ``n`` if given)."""
    if isinstance(a, (str, bytes)):
        return False
    if isinstance(a, np.ndarray):
        if a.ndim != 1 or a.dtype.kind not in "iuf":
            return False
        items = a.tolist()
    elif isinstance(a, (list, tuple)):
        items = list(a)
    else:
        return False
    return (n is None or len(items) == n) and all(is_good_number(v) for v in items)


@st.composite
def rig_state(draw):
    """A rig state near equilibrium, or one entry replaced by junk, or a bad array."""
    kind = draw(st.sampled_from(["good", "good", "entry", "array", "junk"]))
    y = [v + draw(st.floats(-0.1, 0.1)) for v in Y0]
    if kind == "good":
        return y
    if kind == "entry":
        y[draw(st.integers(0, 4))] = draw(JUNK)
        return y if draw(st.booleans()) else tuple(y)
    if kind == "array":
        return draw(arrays(5, good=lambda rng, n: np.array(Y0) + 0.01 * rng.standard_normal(n)))
    return draw(JUNK)


@fuzz(data=st.data())
def test_rig_derivative_and_torques(data):
    state = data.draw(rig_state(), label="state")
    e, edot, i = (data.draw(numbers(-0.01, 0.01), label=n) for n in ("e", "edot", "i"))
    good = is_good_vector(state, 5) and all(is_good_number(v) for v in (e, edot, i))
    c = RIG._core
    for method in (RIG.derivative, c.derivative, c.torques):
        out = clean(method, state, e, edot, i)
        assert_finite(out, method.__name__)
        if not good:
            assert out is None, f"{method.__qualname__} took {state!r}, {e!r}, {edot!r}, {i!r}"


@pytest.fixture(scope="module")
def loop():
    return ClosedLoop(structures.presets.three_story(), [ExternalForce()],
                      Passive(3.0, period=1e-3), s_l=7.25, s_f=60.0)


@fuzz(data=st.data())
def test_closed_loop_step(loop, data):
    ag = data.draw(st.one_of(numbers(-10.0, 10.0), st.none()), label="ag")
    force = data.draw(st.one_of(st.lists(numbers(-1e3, 1e3), min_size=1, max_size=2),
                                arrays(1), st.none()), label="force")
    ag_ok = ag is None or is_good_number(ag)
    vector = force is None or is_good_vector(force, None)
    loop.reset()
    # the wrapper also takes one number as the force (array_like), the core a sequence
    for method, good in ((loop.step, ag_ok and (vector or is_good_number(force))),
                         (loop._cl.step, ag_ok and vector)):
        out = clean(method, ag, force)
        if out is not None:  # a good value may still be refused (a force's length)
            assert_finite(out, method.__name__)
        if not good:
            assert out is None, f"{method.__qualname__} took ag={ag!r}, force={force!r}"


TANH = RIG.damper


@fuzz(data=st.data())
def test_suspension_tanh_current_for(data):
    """`SuspensionTanh.current_for` (the rig controllers' inverse): numbers or 1-D arrays
    that broadcast; a boolean, complex or non-finite entry must raise."""
    vals = [data.draw(st.one_of(numbers(-100.0, 100.0),
                                st.lists(numbers(-100.0, 100.0), min_size=1, max_size=3),
                                arrays(3)), label=n) for n in ("f_desired", "x_p", "xdot_p")]
    i_max = data.draw(numbers(0.0, 2.0), label="i_max")
    def good_array(v) -> bool:  # any shape (an empty (1, 0) too): current_for broadcasts
        if isinstance(v, (str, bytes)):
            return False
        try:
            a = np.asarray(v, dtype=object)
        except ValueError:  # ragged
            return False
        return all(is_good_number(x) for x in a.flat)

    good = all(good_array(v) for v in vals) and is_good_number(i_max)
    out = clean(TANH.current_for, *vals, i_max)
    assert_finite(out, "current_for")
    if not good:
        assert out is None, f"current_for took {vals!r}, i_max={i_max!r}"
