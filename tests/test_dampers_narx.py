"""NARX network damper model (seed 3.2.4) against a plain-numpy loop."""

from __future__ import annotations

import numpy as np
import pytest
from reference import narx as ref
from reference.common import random_histories, sine_histories

from mrctl.dampers import NARX
from mrctl.exceptions import NonFiniteError, ParameterError, ShapeError, TimeVectorError

DT = 1e-3  # sample period of the test histories (s)


def weights(rng, n_in, sizes=(10, 4), n_fb=4, scale=0.5):
    """Random weights of a stable network, as a trained damper model is.

    The feedback columns of W1 (the last ``n_fb``) are scaled so that the closed
    loop is a contraction: its Lipschitz constant in the fed-back outputs is at most
    sqrt(n_fb) ||W3|| ||W2|| ||W1_fb|| (tanh' <= 1), set to 0.5. An unscaled random
    network is often chaotic in closed loop, and then rounding differences of
    summation order (1e-16) grow to O(1) in a few hundred samples: no reference
    could agree with it.
    """
    dims = [n_in, *sizes, 1]
    W = [rng.normal(scale=scale, size=(dims[k + 1], dims[k])) for k in range(len(dims) - 1)]
    b = [rng.normal(scale=scale, size=dims[k + 1]) for k in range(len(dims) - 1)]
    if n_fb:
        fb = W[0][:, n_in - n_fb:]
        gain = np.sqrt(n_fb) * np.prod([np.linalg.norm(w, 2) for w in W[1:]])
        fb *= 0.5 / (gain * np.linalg.norm(fb, 2))
    return W, b


def kwargs(W, b):
    return dict(W1=W[0], b1=b[0], W2=W[1], b2=b[1], W3=W[2], b3=b[2])


# mapminmax settings for |x| <= 1 cm, |xdot| <= 0.25 m/s, 0..5 V, |f| <= 1500 N
IN_NORM = (np.array([2 / 0.02, 2 / 0.5, 2 / 5.0]), np.array([-0.01, -0.25, 0.0]), -1.0)
OUT_NORM = (2 / 3000.0, -1500.0, -1.0)


def norm_kwargs(norm):
    if not norm:
        return {}
    return dict(input_gain=IN_NORM[0], input_offset=IN_NORM[1], input_ymin=IN_NORM[2],
                output_gain=OUT_NORM[0], output_offset=OUT_NORM[1], output_ymin=OUT_NORM[2])


def histories(kind):
    if kind == "sine":
        return sine_histories(freq=4.0, amp=0.01, duration=1.0, dt=DT)
    return random_histories(seed=2, duration=1.0, dt=DT, amp=0.01)


# The network is evaluated, not integrated: mrctl and the reference do the same
# floating-point operations up to summation order, so they agree to rounding; 1e-12
# leaves room for the accumulation of rounding through the fed-back output.
@pytest.mark.parametrize("kind", ["sine", "random"])
@pytest.mark.parametrize("norm", [False, True])
@pytest.mark.parametrize(
    "in_d,fb_d,sizes",
    [((0, 1, 2, 3), (1, 2, 3, 4), (10, 4)), ((0, 2, 5), (1, 3), (6, 3)), ((1,), (2, 7), (5, 2))],
)
def test_closed_loop_against_reference(kind, norm, in_d, fb_d, sizes):
    rng = np.random.default_rng([len(in_d), len(fb_d), int(norm), len(kind)])
    W, b = weights(rng, 3 * len(in_d) + len(fb_d), sizes, n_fb=len(fb_d))
    if norm:
        W[-1] *= 0.3  # keep the normalized output within the training range
    net = NARX(**kwargs(W, b), input_delays=in_d, feedback_delays=fb_d, hidden_sizes=sizes,
               sample_period=DT, **norm_kwargs(norm))
    t, x, xd, v = histories(kind)
    f = net.simulate(t, x, xd, v)
    fref = ref.simulate(W, b, in_d, fb_d, x, xd, v,
                        in_norm=IN_NORM if norm else None, out_norm=OUT_NORM if norm else None)
    assert np.max(np.abs(f - fref)) <= 1e-12 * np.max(np.abs(fref))


@pytest.mark.parametrize("norm", [False, True])
def test_series_parallel_against_reference(norm):
    rng = np.random.default_rng(5)
    W, b = weights(rng, 16)
    net = NARX(**kwargs(W, b), **norm_kwargs(norm))
    t, x, xd, v = histories("random")
    f_meas = 800 * xd / 0.25 + 300 * np.tanh(xd / 0.02) + rng.normal(scale=5.0, size=t.size)
    f = net.simulate(t, x, xd, v, f_measured=f_meas)
    fref = ref.simulate(W, b, (0, 1, 2, 3), (1, 2, 3, 4), x, xd, v, f_measured=f_meas,
                        in_norm=IN_NORM if norm else None, out_norm=OUT_NORM if norm else None)
    assert np.max(np.abs(f - fref)) <= 1e-12 * np.max(np.abs(fref))
    # fed its own closed-loop output, the open loop reproduces the closed loop (exactly
    # without normalization; with it, to the rounding of mapping f back and forth)
    g = net.simulate(t, x, xd, v)
    np.testing.assert_allclose(net.simulate(t, x, xd, v, f_measured=g), g,
                               rtol=0, atol=(1e-12 if norm else 0.0) * np.max(np.abs(g)))


def test_initial_history():
    rng = np.random.default_rng(6)
    W, b = weights(rng, 16)
    net = NARX(**kwargs(W, b))
    assert (net.input_memory, net.feedback_memory) == (3, 4)
    t, x, xd, v = histories("sine")
    u_past = rng.normal(size=(3, 3)) * [0.01, 0.2, 2.0]
    f_past = rng.normal(size=4) * 100
    f = net.simulate(t, x, xd, v, u_past=u_past, f_past=f_past)
    fref = ref.simulate(W, b, (0, 1, 2, 3), (1, 2, 3, 4), x, xd, v, u_past=u_past,
                        f_past=f_past)
    assert np.max(np.abs(f - fref)) <= 1e-12 * np.max(np.abs(fref))
    # the history matters, and defaults to zeros
    assert not np.allclose(f[:4], net.simulate(t, x, xd, v)[:4])
    np.testing.assert_array_equal(
        net.simulate(t, x, xd, v, u_past=np.zeros((3, 3)), f_past=np.zeros(4)),
        net.simulate(t, x, xd, v))
    # a time shift: running on samples 10.. with the true history reproduces the tail
    k = 10
    tail = net.simulate(t[k:], x[k:], xd[k:], v[k:],
                        u_past=np.column_stack([x, xd, v])[k - 3:k], f_past=f[k - 4:k])
    np.testing.assert_allclose(tail, f[k:], rtol=0, atol=1e-12 * np.max(np.abs(f)))


def test_params_round_trip():
    rng = np.random.default_rng(7)
    W, b = weights(rng, 3 * 3 + 2, (6, 3), n_fb=2)
    net = NARX(**kwargs(W, b), input_delays=[0, 2, 5], feedback_delays=[1, 3],
               hidden_sizes=[6, 3], sample_period=DT, **norm_kwargs(True))
    p = net.params
    W_ = p.pop("W1"), p.pop("W2"), p.pop("W3")
    b_ = p.pop("b1"), p.pop("b2"), p.pop("b3")
    for a, c in zip(W_ + b_, W + b):
        np.testing.assert_array_equal(a, c)
    again = NARX(*[m for pair in zip(W_, b_) for m in pair], **p)
    t, x, xd, v = histories("sine")
    np.testing.assert_array_equal(again.simulate(t, x, xd, v), net.simulate(t, x, xd, v))
    assert "6-3-1" in repr(net)


def test_matlab_layouts_accepted():
    # biases as columns, non-contiguous (Fortran-ordered) weights
    rng = np.random.default_rng(8)
    W, b = weights(rng, 16)
    net = NARX(**kwargs(W, b))
    alt = NARX(W1=np.asfortranarray(W[0]), b1=b[0][:, None], W2=W[1].T.copy().T, b2=b[1][:, None],
               W3=W[2], b3=b[2].reshape(1, 1))
    t, x, xd, v = histories("sine")
    np.testing.assert_array_equal(alt.simulate(t, x, xd, v), net.simulate(t, x, xd, v))


# --- validation ------------------------------------------------------------------------
def base():
    W, b = weights(np.random.default_rng(9), 16)
    return kwargs(W, b)


@pytest.mark.parametrize(
    "name,shape",
    [("W1", (10, 15)), ("W1", (9, 16)), ("W2", (4, 9)), ("W2", (3, 10)), ("W3", (2, 4)),
     ("W3", (1, 5)), ("b1", (9,)), ("b2", (5,)), ("b3", (2,))],
)
def test_shape_errors_name_the_weight(name, shape):
    k = base()
    k[name] = np.zeros(shape)
    with pytest.raises(ShapeError) as e:
        NARX(**k)
    assert e.value.argument == name


def test_shape_errors_from_delays_and_sizes():
    # the seed's weights no longer fit once the taps or layer sizes change
    with pytest.raises(ShapeError) as e:
        NARX(**base(), input_delays=(0, 1, 2))
    assert e.value.argument == "W1" and e.value.got == (10, 16) and e.value.expected == (10, 13)
    with pytest.raises(ShapeError) as e:
        NARX(**base(), feedback_delays=(1, 2))
    assert e.value.argument == "W1"
    with pytest.raises(ShapeError) as e:
        NARX(**base(), hidden_sizes=(8, 4))
    assert e.value.argument == "W1"
    with pytest.raises(ShapeError) as e:
        NARX(**{**base(), "W1": np.zeros(16)})  # not 2-D
    assert e.value.argument == "W1"
    with pytest.raises(ShapeError) as e:
        NARX(**base(), input_gain=[1.0, 1.0], input_offset=[0.0, 0.0])
    assert e.value.argument == "input_gain"


@pytest.mark.parametrize("name", ["W1", "b1", "W2", "b2", "W3", "b3"])
@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_non_finite_weights(name, bad):
    k = base()
    a = np.array(k[name], dtype=float)
    a.flat[-1] = bad
    k[name] = a
    with pytest.raises(NonFiniteError) as e:
        NARX(**k)
    assert e.value.argument == name and e.value.index == a.size - 1


@pytest.mark.parametrize(
    "kw,name",
    [(dict(input_delays=(0, 1, 2, -3)), "input_delays"),
     (dict(input_delays=(0, 2, 1, 3)), "input_delays"),
     (dict(input_delays=(0, 1, 1, 3)), "input_delays"),
     (dict(input_delays=(0.0, 1, 2, 3)), "input_delays"),
     (dict(feedback_delays=(0, 1, 2, 3)), "feedback_delays"),
     (dict(feedback_delays=(1, 2, 3, 10**7)), "feedback_delays"),
     (dict(hidden_sizes=(10, 0)), "hidden_sizes"),
     (dict(hidden_sizes=(10, 4, 2)), "hidden_sizes"),
     (dict(input_delays=(0, 2**70)), "input_delays"),
     (dict(output_gain=[1.0, 2.0], output_offset=0.0), "output_gain"),
     (dict(input_gain=[1.0, 0.0, 1.0], input_offset=[0, 0, 0]), "input_gain"),
     (dict(input_gain=[1.0, 1.0, 1.0], input_offset=[0, np.nan, 0]), "input_offset"),
     (dict(input_gain=[1.0, 1.0, 1.0], input_offset=[0, 0, 0], input_ymin=np.inf), "input_ymin"),
     (dict(input_gain=[1.0, 1.0, 1.0]), "input_offset"),
     (dict(output_offset=0.0), "output_gain"),
     (dict(output_gain=-1.0, output_offset=0.0), "output_gain"),
     (dict(sample_period=0.0), "sample_period")],
)
def test_parameter_errors_name_the_parameter(kw, name):
    with pytest.raises(ParameterError) as e:
        NARX(**base(), **kw)
    assert e.value.argument == name


def test_time_vector_errors():
    net = NARX(**base(), sample_period=DT)
    t, x, xd, v = histories("sine")
    bad = t.copy()
    bad[100] += 0.3 * DT
    with pytest.raises(TimeVectorError) as e:
        net.simulate(bad, x, xd, v)
    assert e.value.index == 100
    bad = t.copy()
    bad[50] = bad[49]
    with pytest.raises(TimeVectorError):
        net.simulate(bad, x, xd, v)
    with pytest.raises(TimeVectorError):  # uniform, but not the training period
        net.simulate(2 * t, x, xd, v)
    # without a stated period any uniform sampling is accepted
    NARX(**base()).simulate(2 * t, x, xd, v)


def test_input_errors():
    net = NARX(**base())
    t, x, xd, v = histories("sine")
    with pytest.raises(ShapeError) as e:
        net.simulate(t, x, xd, v, f_measured=x[:-1])
    assert e.value.argument == "f_measured"
    with pytest.raises(NonFiniteError) as e:
        net.simulate(t, x, xd, v, f_measured=np.where(t > 0.5, np.nan, 0.0))
    assert e.value.argument == "f_measured"
    with pytest.raises(ShapeError) as e:
        net.simulate(t, x, xd, v, u_past=np.zeros((2, 3)))
    assert e.value.argument == "u_past"
    with pytest.raises(ShapeError) as e:
        net.simulate(t, x, xd, v, u_past=np.zeros((3, 2)))
    assert e.value.argument == "u_past"
    with pytest.raises(ShapeError) as e:
        net.simulate(t, x, xd, v, f_past=np.zeros(3))
    assert e.value.argument == "f_past"
    with pytest.raises(NonFiniteError) as e:
        net.simulate(t, np.where(t > 0.5, np.inf, x), xd, v)
    assert e.value.argument == "x"
