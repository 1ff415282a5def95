"""Bouc-Wen damper (seed 2.3-2.4, 4.20-4.22) against independent references.

Smooth exponents (n > 1) are checked against a tight scipy solve
(``reference.bouc_wen``); n = 1 against the exact piecewise-exponential solution
(``reference.bouc_wen_exact``), since its right-hand side has kinks.
"""

from __future__ import annotations

import numpy as np
import pytest
from checks import energy, rel_err
from reference import bouc_wen as ref
from reference import bouc_wen_exact as exact
from reference.common import random_histories, sine_histories

from mrctl.dampers import BoucWen, presets

DT = 2e-4  # sample interval (s) of the test histories
DURATION = 0.5  # s: two cycles of the 4 Hz sine


def histories(kind: str):
    if kind == "sine":
        return sine_histories(freq=4.0, amp=0.01, duration=DURATION, dt=DT)
    return random_histories(seed=3, duration=DURATION, dt=DT, amp=0.01)


def smooth_model(name: str, n: float, filtered: bool) -> BoucWen:
    """A preset with exponent n (phi, beta keep their values in m^-n) and the
    filter on (eta = 57 1/s, the RD-1005's) or off."""
    d = presets.get(name)
    return d.with_params(n=n, eta=57.0 if filtered else None)


# --- n > 1: relative force error <= 1e-6 ------------------------------------------
# The substeps make h * lambda <= 0.05, where lambda = n kappa |xdot|max / z_bound is
# the largest rate of the z equation (its linearization at the bound); the error is
# then 1e-8 .. 2e-7, the upper end being the scipy reference's own (mrctl at 64 and
# 128 substeps agree to ~1e-9). |xdot| is still kinked at reversals and, for n = 1.5,
# |z|^n has an unbounded second derivative at z = 0, so the convergence is irregular:
# hence the margin, not a tight substep count.


def smooth_substeps(d: BoucWen, xd) -> int:
    p = d.params
    lam = p["n"] * p["kappa"] * np.max(np.abs(xd)) / d.z_bound()
    return int(np.ceil(lam * DT / 0.05))

SMOOTH_CASES = [
    (name, n, filtered, kind)
    for name in ("rd1005", "six-story")
    for n in (2.0, 1.5)
    for filtered in (False, True)
    for kind in ("sine", "random")
    if not (n == 1.5 and kind == "random" and filtered)  # keep the file well under 60 s
]


@pytest.mark.parametrize("name,n,filtered,kind", SMOOTH_CASES)
def test_smooth_against_reference(name, n, filtered, kind):
    d = smooth_model(name, n, filtered)
    t, x, xd, v = histories(kind)
    fref, yref = ref.simulate(d.params, t, x, xd, v)
    f, s = d.simulate(t, x, xd, v, substeps=smooth_substeps(d, xd), return_states=True)
    assert rel_err(f, fref) <= 1e-6
    assert np.max(np.abs(s[:, 0] - yref[:, 0])) <= 1e-6 * np.max(np.abs(yref[:, 0]))
    if filtered:
        # the filter state against its exact solution (scipy's is only good to ~1e-8)
        vf = exact.filtered_command(t, v, d.params["eta"])
        assert np.max(np.abs(s[:, 1] - vf)) <= 1e-12 * np.max(np.abs(vf))


def test_default_step_is_already_close():
    # The seed's use: one RK4 step per sample. RD-1005 at 1e-4 s is within 1e-5.
    d = presets.rd1005()
    t, x, xd, v = sine_histories(freq=4.0, amp=0.01, duration=DURATION, dt=1e-4)
    fref, _ = ref.simulate(d.params, t, x, xd, v)
    assert rel_err(d.simulate(t, x, xd, v), fref) <= 1e-5


# --- n = 1: kinks at z = 0 and xdot = 0 ---------------------------------------------
# With n = 1 the right-hand side is Lipschitz but not differentiable at z = 0 and at
# xdot = 0, so z'' jumps there by J = 2 beta kappa xdot^2 (crossing z = 0) or
# J = 2 phi |xddot| |z| (reversal). An RK4 step across a jump J in z'' commits a local
# error of at most ~J h^2 / 24 (the Simpson quadrature error of a kinked integrand,
# max over the kink's position in the step), instead of O(h^5); the dissipative z
# equation then contracts it. The global error is thus O(h^2), and we take as the
# tolerance twice that bound, alpha_max * J_max * h^2 / 12 in force, valid where
# the step resolves the z equation (h * lambda <= 0.5, lambda = (phi+beta)|xdot|max;
# beyond it RK4 loses accuracy and near 2.8 stability).
N1_PRESETS = ("shear-mode-prototype-bouc-wen", "base-isolated")
SUBSTEPS = (1, 2, 4, 8, 16, 32, 64, 128, 256)


def kink_bound(p, t, xd, v, z):
    """Largest jump of z'' over the kinks of one history (see above)."""
    xdd = np.gradient(xd, t)
    cross = np.nonzero(z[:-1] * z[1:] < 0)[0]
    rev = np.nonzero(xd[:-1] * xd[1:] < 0)[0]
    j_cross = 2 * p["beta"] * p["kappa"] * (0.5 * (xd[cross] + xd[cross + 1])) ** 2
    j_rev = 2 * p["phi"] * np.abs(xdd[rev]) * np.abs(z[rev])
    return float(np.max(np.concatenate([j_cross, j_rev, [0.0]])))


@pytest.mark.parametrize("name", N1_PRESETS)
@pytest.mark.parametrize("filtered", [False, True])
@pytest.mark.parametrize("kind", ["sine", "random"])
def test_n1_against_exact_solution(name, filtered, kind):
    d = presets.get(name).with_params(eta=57.0 if filtered else None)
    p = d.params
    t, x, xd, v = histories(kind)
    fex, yex = exact.simulate(p, t, x, xd, v)
    J = kink_bound(p, t, xd, v, yex[:, 0])
    alpha_max = p["alpha_a"] + p["alpha_b"] * np.max(v)
    lam = (p["phi"] + p["beta"]) * np.max(np.abs(xd))
    hs, errs = [], []
    for sub in SUBSTEPS:
        h = DT / sub
        err = rel_err(d.simulate(t, x, xd, v, substeps=sub), fex)
        if h * lam <= 0.5:
            tol = alpha_max * J * h**2 / 12 / np.max(np.abs(fex))
            assert err <= tol, (sub, err, tol)
            hs.append(h)
            errs.append(err)
    assert len(hs) >= 4
    # Converges at least like h^2: least-squares slope of log(err) against log(h)
    # (individual points scatter, as the kinks fall anywhere within a step).
    order = np.polyfit(np.log(hs), np.log(errs), 1)[0]
    assert order >= 1.8, order
    assert errs[-1] <= errs[0] * (hs[-1] / hs[0]) ** 1.8


def test_exact_reference_agrees_with_scipy():
    # The two references are independent; they agree where scipy is reliable.
    d = presets.shear_mode_prototype_bouc_wen()
    t, x, xd, v = histories("random")
    fex, _ = exact.simulate(d.params, t, x, xd, v)
    fsp, _ = ref.simulate(d.params, t, x, xd, v)
    assert rel_err(fsp, fex) <= 1e-6


# --- physical sanity -----------------------------------------------------------------
ALL_PRESETS = tuple(k for k, make in presets.PRESETS.items() if type(make()) is BoucWen)


def steady_cycle(d, v, amp=0.01, freq=2.0, cycles=3, dt=1e-4, substeps=4):
    """The last full cycle of a sinusoidal test at constant command v."""
    t, x, xd, _ = sine_histories(freq=freq, amp=amp, duration=cycles / freq, dt=dt, v=v)
    state0 = [0.0, v]  # filter (if any) already settled
    f, s = d.simulate(t, x, xd, v, substeps=substeps, state0=state0, return_states=True)
    last = t >= t[-1] - 1.0 / freq - 0.5 * dt
    return t[last], x[last], xd[last], f[last], s[last]


@pytest.mark.parametrize("name", ALL_PRESETS)
@pytest.mark.parametrize("n", [None, 1.5])
def test_energy_per_cycle_positive_and_growing_with_voltage(name, n):
    d = presets.get(name)
    if n is not None:
        d = d.with_params(n=n)
    e = []
    for v in np.linspace(0.0, 5.0, 6):
        t, x, xd, f, _ = steady_cycle(d, v)
        e.append(energy(t, xd, f))
    assert e[0] > 0
    assert np.all(np.diff(e) > 0), e


@pytest.mark.parametrize("name", ALL_PRESETS)
@pytest.mark.parametrize("n", [None, 1.5])
def test_z_bounded_and_saturating(name, n):
    # phi >= beta in every preset: |z| <= (kappa/(phi+beta))^(1/n) (Ikhouane &
    # Rodellar 2007), and a large stroke drives z onto the bound.
    d = presets.get(name)
    if n is not None:
        d = d.with_params(n=n)
    p = d.params
    assert p["phi"] >= p["beta"]
    zb = (p["kappa"] / (p["phi"] + p["beta"])) ** (1 / p["n"])
    assert d.z_bound() == pytest.approx(zb, rel=1e-14)
    t, x, xd, v = sine_histories(freq=2.0, amp=0.05, duration=1.0, dt=1e-4, v=2.0)
    _, s = d.simulate(t, x, xd, v, substeps=8, return_states=True)
    z = np.abs(s[:, 0])
    assert z.max() <= zb * (1 + 1e-12)
    assert z.max() >= zb * (1 - 1e-6)


@pytest.mark.parametrize("name", ALL_PRESETS)
def test_loops_shift_up_with_voltage(name):
    # f = c(v) xdot + k(v)(x - x0) + alpha(v) z, and z does not depend on v: on the
    # part of the loop where z has reversed and grown past half its bound, the upper
    # branch (xdot > 0) rises and the lower branch falls monotonically with voltage.
    # (Near the reversals the k_b (x - x0) term of the RD-1005 can win: the loop
    # also turns, which is why the test looks where z has built up.)
    d = presets.get(name)
    curves = [steady_cycle(d, v) for v in np.linspace(0.0, 5.0, 6)]
    t, x, xd, _, s = curves[0]
    for c in curves[1:]:
        np.testing.assert_array_equal(c[4][:, 0], s[:, 0])  # same z history
    f = np.array([c[3] for c in curves])
    z = s[:, 0] / d.z_bound()
    up = (xd > 0) & (z > 0.5)
    down = (xd < 0) & (z < -0.5)
    assert up.sum() > 0.3 * t.size and down.sum() > 0.3 * t.size
    assert np.all(np.diff(f[:, up], axis=0) > 0)
    assert np.all(np.diff(f[:, down], axis=0) < 0)
    # and the peaks of the loop grow both ways
    assert np.all(np.diff(f.max(axis=1)) > 0) and np.all(np.diff(f.min(axis=1)) < 0)


def test_filter_lags_the_command():
    # v_f' = -eta (v_f - v) (4.22): a step from 0 to 5 V reaches 1 - e^-1 after 1/eta.
    d = presets.rd1005()
    eta = d.params["eta"]
    t = np.arange(0.0, 0.1 + 1e-12, 1e-4)
    zero = np.zeros_like(t)
    _, s = d.simulate(t, zero, zero, 5.0, substeps=2, return_states=True)
    i = int(round(1 / eta / 1e-4))
    assert s[i, 1] == pytest.approx(5.0 * (1 - np.exp(-eta * t[i])), rel=1e-9)
