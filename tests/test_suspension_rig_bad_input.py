"""Bad input to the suspension rig's single-step entry points (issue 16).

`SuspensionRig.derivative` and the core's ``derivative`` / ``torques`` refuse, as the
dampers' ``force`` / ``derivative`` do: booleans and complex numbers (in the state or as
``e``, ``edot``, ``i``), NaN and infinities (a `NonFiniteError` naming the argument), a
state of the wrong shape or length (a `ShapeError`). Before, ``True`` was taken as 1.0,
a complex state was cast with a ``ComplexWarning``, NaN came back as a NaN derivative,
and a ``(1, 5)`` state was flattened.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from mrctl import ClosedLoop, structures
from mrctl.controllers import Passive
from mrctl.devices import ExternalForce
from mrctl.exceptions import MrctlError, NonFiniteError, ShapeError
from mrctl.suspension import preset

ARGS = ("state", "e", "edot", "i")


@pytest.fixture(scope="module")
def rig():
    return preset()


def entry_points(rig):
    """(name, callable) of the wrapper's and the core's single-step methods."""
    c = rig._core
    return [("SuspensionRig.derivative", rig.derivative), ("_core.derivative", c.derivative),
            ("_core.torques", c.torques)]


def call(f, rig, arg, value):
    y = list(rig._core.equilibrium_state())
    kw = dict(zip(ARGS, (y, 0.001, 0.01, 0.5)))
    kw[arg] = [value] + y[1:] if arg == "state" else value
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a ComplexWarning is a failure
        return f(*kw.values())


@pytest.mark.parametrize("arg", ARGS)
@pytest.mark.parametrize("value", [True, False, np.bool_(True), 1 + 2j, np.complex128(1.0)],
                         ids=["True", "False", "np.True_", "complex", "np.complex128"])
def test_booleans_and_complex_refused(rig, arg, value):
    for name, f in entry_points(rig):
        with pytest.raises((TypeError, ShapeError)) as e:
            call(f, rig, arg, value)
        if isinstance(e.value, ShapeError):  # the wrapper names the argument
            assert e.value.argument == arg, name
        else:  # the core's TypeError, as the dampers' core ``force`` gives
            assert "boolean" in str(e.value) or "complex" in str(e.value), name


@pytest.mark.parametrize("arg", ARGS)
@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf, 10**400])
def test_non_finite_refused_by_name(rig, arg, value):
    for name, f in entry_points(rig):
        if name == "SuspensionRig.derivative" and arg == "state" and value == 10**400:
            with pytest.raises(ShapeError):  # numpy cannot hold it: not a float array
                call(f, rig, arg, value)
            continue
        with pytest.raises(NonFiniteError) as e:
            call(f, rig, arg, value)
        assert e.value.argument == arg, name


@pytest.mark.parametrize("state", [np.zeros(4), np.zeros(6), [], np.zeros((1, 5)),
                                   np.zeros((5, 1)), "abcde", np.zeros(5, complex)])
def test_wrong_shapes_and_lengths_refused(rig, state):
    for name, f in entry_points(rig):
        with pytest.raises((TypeError, ShapeError)) as e:
            f(state, 0.0, 0.0, 0.0)
        if isinstance(e.value, ShapeError):
            assert e.value.argument == "state", name


def test_huge_state_is_refused_not_allocated(rig):
    """A 10**7-entry state is a ShapeError of its length, at once."""
    big = np.zeros(10**7)
    for _, f in entry_points(rig):
        with pytest.raises(ShapeError, match="length 10000000"):
            f(big, 0.0, 0.0, 0.0)


def test_state_outside_the_range_is_a_named_error_not_inf(rig):
    """A finite state whose derivative overflows: a NonFiniteError, never inf returned."""
    y = list(rig._core.equilibrium_state())
    y[1] = 1e300
    for name, f in entry_points(rig):
        try:
            out = f(y, 0.0, 0.0, 0.0)
        except MrctlError:
            continue
        vals = out if name != "_core.torques" else [out[0], out[1], *out[2].values()]
        assert np.all(np.isfinite(vals)), name


def test_valid_input_unchanged(rig):
    y = rig._core.equilibrium_state()
    ref = rig._core.derivative(list(y), 0.001, 0.01, 0.5)
    assert rig.derivative(np.array(y), 0.001, 0.01, 0.5).tolist() == ref
    assert rig.derivative(tuple(y), np.float32(0.001), 0.01, 1).tolist() == \
        rig._core.derivative(list(y), float(np.float32(0.001)), 0.01, 1.0)


# the sweep of the other single-step entry points: ClosedLoop.step took True as 1.0
# (ag and the external forces) and let complex / 10**400 through as builtin errors

def loop():
    return ClosedLoop(structures.presets.three_story(), [ExternalForce()],
                      Passive(3.0, period=1e-3), s_l=7.25, s_f=60.0)


@pytest.mark.parametrize("arg", ["ag", "force"])
@pytest.mark.parametrize("value", [True, np.bool_(False), 1 + 2j, "1.0", 10**400],
                         ids=["True", "np.False_", "complex", "str", "10**400"])
def test_closed_loop_step_refuses_booleans_complex(arg, value):
    cl = loop()
    kw = {"ag": 0.1, "force": [1.0]}
    kw[arg] = value if arg == "ag" else [value]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(MrctlError) as e:
            cl.step(**kw)
        assert e.value.argument == arg
        with pytest.raises((TypeError, MrctlError)):
            loop()._cl.step(kw["ag"], kw["force"])
    cl.step(ag=0.1, force=[1.0])  # still usable


def test_closed_loop_step_refuses_a_2d_force():
    with pytest.raises(ShapeError) as e:
        loop().step(ag=0.1, force=[[1.0]])
    assert e.value.argument == "force"


# SuspensionTanh.current_for, the rig controllers' per-sample inverse: took True as
# 1.0 (i_max and the arrays) and cast complex arrays with a ComplexWarning

@pytest.mark.parametrize("arg", ["f_desired", "x_p", "xdot_p", "i_max"])
@pytest.mark.parametrize("value", [True, np.bool_(True), 1 + 2j],
                         ids=["True", "np.True_", "complex"])
def test_current_for_refuses_booleans_and_complex(arg, value):
    from mrctl.dampers import presets

    d = presets.rd1097()
    kw = {"f_desired": 10.0, "x_p": 0.0, "xdot_p": 0.1, "i_max": 1.0}
    kw[arg] = value if arg == "i_max" else [value, 0.5]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(MrctlError) as e:
            d.current_for(**kw)
    assert e.value.argument == arg
    if arg == "i_max":
        with pytest.raises(TypeError, match="boolean|complex"):
            d._model.current_for(np.array([10.0]), np.array([0.0]), np.array([0.1]), value)
    assert d.current_for(10.0, 0.0, 0.1, 1) == d.current_for(10.0, 0.0, 0.1, 1.0)


def test_current_for_at_a_huge_velocity_is_finite():
    """current_for(0, 0, 1e308, 1) returned NaN (inf / inf of the viscous terms; found by
    tests/fuzz/test_fuzz_suspension.py): now the same ratio scaled by |s|."""
    from mrctl.dampers import presets

    d = presets.rd1097()
    for xd in (1e308, -1e308, 1.7e308):
        for f in (0.0, 1e308, -1e308):
            i = d.current_for(f, 0.0, xd, 1.0)
            assert np.isfinite(i) and 0.0 <= i <= 1.0
    # the force grows with i at s > 0: a desired force of 0 at s > 0 needs i = 0 (clipped)
    assert d.current_for(0.0, 0.0, 1e308, 1.0) == 0.0


def test_current_for_refuses_nan_broadcast_against_an_empty_array():
    """current_for(0, nan, []) returned an empty array (the NaN broadcast away; found by
    tests/fuzz/test_fuzz_suspension.py): the inputs are checked before broadcasting."""
    from mrctl.dampers import presets

    with pytest.raises(NonFiniteError) as e:
        presets.rd1097().current_for(0.0, np.nan, np.array([]), 1.0)
    assert e.value.argument == "x_p"
