"""NARX training (3.2.4): series-parallel training, parallel test, the inverse model.

Synthetic data from a known command-dependent Bouc-Wen damper (random displacement
and random piecewise-constant command at 500 Hz) keep this fast; the real utfsm
network is in examples/identify_utfsm.py.
"""

import numpy as np
import pytest

from mrctl.dampers import BoucWen
from mrctl.identify.data import DamperTest
from mrctl.identify.fit import predict
from mrctl.identify.narx_train import (
    evaluate_parallel,
    simulate_parallel,
    track,
    train_inverse,
    train_narx,
)

DAMPER = BoucWen(alpha_a=2e5, alpha_b=3e5, c_a=2000.0, c_b=1500.0, k_a=0.0, k_b=0.0, x0=0.0,
                 phi=5e5, beta=3e5, kappa=1.0, n=2.0)


def _record(seed, duration=4.0, dt=0.002):
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, duration, dt)
    fr = rng.uniform(0.5, 3.0, 4)
    ph = rng.uniform(0, 2 * np.pi, 4)
    a = rng.uniform(0.3, 1.0, 4)
    a *= 0.01 / a.sum()
    w = 2 * np.pi * fr
    x = (a * np.sin(np.outer(t, w) + ph)).sum(axis=1)
    xd = (a * w * np.cos(np.outer(t, w) + ph)).sum(axis=1)
    hold = int(0.1 / dt)  # a new command level every 0.1 s
    v = np.repeat(rng.uniform(0.0, 1.0, t.size // hold + 1), hold)[: t.size]
    f = predict(DAMPER, DamperTest(t=t, x=x, xdot=xd, f=np.sin(t), v=v))
    return DamperTest(t=t, x=x, xdot=xd, f=f, v=v, name=f"seed {seed}")


@pytest.fixture(scope="module")
def records():
    return [_record(s) for s in range(4)]


@pytest.fixture(scope="module")
def forward(records):
    return train_narx(records[:3], max_nfev=30, feedback_noise=0.05, max_rows=2000)


def test_training_layout_matches_the_rust_network(forward, records):
    """The series-parallel regression (numpy) and the Rust network agree: the one-step
    prediction from numpy's own forward pass equals NARX.simulate(f_measured=...)."""
    net, d = forward.net, records[3]
    p = net.params
    g, o = np.asarray(p["input_gain"]), np.asarray(p["input_offset"])
    u = np.column_stack([d.x, d.xdot, d.v])
    un = g * (u - o) + p["input_ymin"]
    yn = p["output_gain"] * (d.f - p["output_offset"]) + p["output_ymin"]
    k = np.arange(4, d.n)
    X = np.hstack([un[k - j] for j in p["input_delays"]] + [yn[k - j][:, None]
                                                              for j in p["feedback_delays"]])
    W1, b1, W2, b2, W3, b3 = (np.asarray(p[n], float) for n in ("W1", "b1", "W2", "b2", "W3",
                                                                 "b3"))
    y = (np.tanh(np.tanh(X @ W1.T + b1) @ W2.T + b2) @ W3.T)[:, 0] + b3[0]
    f_np = (y - p["output_ymin"]) / p["output_gain"] + p["output_offset"]
    f_rust = net.simulate(d.t, d.x, d.xdot, d.v, f_measured=d.f)
    np.testing.assert_allclose(f_rust[4:], f_np, rtol=1e-9, atol=1e-9 * np.max(np.abs(d.f)))


def test_parallel_mode_on_a_held_out_record(forward, records):
    assert forward.series_parallel_E_t < 0.05
    val = evaluate_parallel(forward.net, records[3:], forward.memory)[0]
    # closed loop on a record it never saw: the network runs on its own output
    assert val.E_t < 0.25, val
    f = simulate_parallel(forward.net, records[3], forward.memory)
    assert f.shape == records[3].f.shape and np.all(np.isfinite(f))


def test_inverse_model_tracks_a_desired_force(records):
    inv = train_inverse(records[:3], max_nfev=30, max_rows=2000)
    d = records[3]  # desired force: what the damper gave under an unseen command
    tr = track(inv, DAMPER, d.t, d.x, d.xdot, d.f)
    assert np.all((tr.v >= inv.v_min) & (tr.v <= inv.v_max))
    passive = predict(DAMPER, DamperTest(t=d.t, x=d.x, xdot=d.xdot, f=d.f, v=0.5))
    from mrctl.metrics import error_norms
    e_passive = error_norms(d.t, d.f, passive, d.x, d.xdot).E_t
    # the inverse model follows the force far better than the best constant command
    assert tr.norms.E_t < 0.5 * e_passive, (tr.norms.E_t, e_passive)
    assert tr.norms.E_t < 0.2
