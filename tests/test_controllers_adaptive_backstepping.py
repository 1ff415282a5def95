"""Adaptive backstepping of the base-isolated building (Theorems 1 and 2, 5.6-5.34):
the Rust law against a numpy implementation on random state sequences, the Lyapunov
property with the ideal force law (a numpy/scipy reference simulation: the property is
one of the continuous-time design, not of the sampled, saturated damper loop), the
three cases of Figs. 5.3-5.4 in the engine, and bad input."""

from __future__ import annotations

import numpy as np
import pytest
from reference import ctl_adaptive_backstepping as ref

import mrctl
from mrctl import _core, controllers, records, structures
from mrctl.analysis.base_isolation import base_isolated_cases
from mrctl.controllers import AdaptiveBackstepping
from mrctl.controllers.adaptive_backstepping import base_parameters
from mrctl.dampers import presets
from mrctl.exceptions import ParameterError, SettingError, ShapeError

TAFT = ("ground_motions", "reference", "RSN15_KERN_TAF111_S69E_dt0.01_g.txt")
N, N_D = 11, 2
# Adaptation gains large enough that the estimates move visibly within a sequence
# (the seed's r = (10, 1, 10, 1) over m0 = 6e5 kg barely move them).
R_BIG = (1e11, 1e13, 1e11, 1e16)


def structure():
    return structures.presets.base_isolated("relative", dampers=[(0, 1), (0, 1)])


def dampers():
    return [presets.base_isolator(), presets.base_isolated_damper()]


def design_of(c):
    """The design of an `AdaptiveBackstepping` with the keys the reference reads."""
    return {"theorem": c.theorem, "damper_velocity": c.damper_velocity, "m0": c.m0,
            "h1": c.h1, "h2": c.h2, "lambda": c.lam, "r": list(c.r),
            "theta0": list(c.theta0), "c0": c.c0, "k0": c.k0, "base": c.base,
            "first": c.first, "mr": c.mr_index, "isolator": c.isolator_index, "eps": c.eps,
            "friction": c.friction}


def random_states(k, seed):
    rng = np.random.default_rng(seed)
    q = rng.normal(0.0, 0.1, (k, N))
    qd = rng.normal(0.0, 0.3, (k, N))
    return dict(t=np.arange(k) * 1e-3, q=q, qd=qd, acc=rng.normal(0, 1, (k, N)),
                ag=rng.normal(0, 1, k), vg=rng.normal(0, 0.3, k), xg=rng.normal(0, 0.1, k),
                force=np.column_stack([rng.normal(0, 5e6, k), rng.normal(0, 2e5, k)]),
                force_physical=np.column_stack([rng.normal(0, 5e6, k),
                                                rng.normal(0, 2e5, k)]))


@pytest.mark.parametrize("theorem, velocity, phi", [
    (1, "relative", None), (1, "absolute", None), (2, "relative", None),
    (2, "absolute", None),
    # phi < |beta|: no bound on z, so Theorem 1's z from the force is not clipped.
    (1, "relative", 1e4)])
def test_law_matches_reference(theorem, velocity, phi):
    s, ds = structure(), dampers()
    if phi is not None:
        ds[1] = ds[1].with_params(phi=phi)
    period, v_max = 1e-3, 1e6
    c = controllers.make("adaptive-backstepping", s, ds, v_max=v_max, period=period,
                         theorem=theorem, damper_velocity=velocity, r=R_BIG,
                         theta0=(1.5e6, 1.0e7, 2.0e7, 8.0e8))
    spec = design_of(c)
    st = random_states(80, seed=theorem + 10 * (velocity == "absolute"))
    got = _core.controller_samples(c, n=N, n_d=N_D, dt=period, v_max=[v_max] * N_D,
                                   s_l=[1.0] * N_D, s_f=[1.0] * N_D, d_s=s.D_s,
                                   l_s=[1.0] * N, **st)
    model = ds[1].params
    law = ref.Controller(spec, model, s.D_s[1], period, v_max)
    want = np.array([law.sample(st["q"][i], st["qd"][i], st["xg"][i], st["vg"][i],
                                st["force"][i], st["force_physical"][i])
                     for i in range(st["t"].size)])
    assert np.all(got[:, 0] == 0.0)  # the isolator ignores its command; 0 is sent
    np.testing.assert_allclose(got[:, 1], want, rtol=1e-9, atol=1e-9)
    active = np.mean((want > 0) & (want < v_max))
    assert active > 0.2, active  # the unsaturated law is exercised, not only the clip
    # The estimates moved within the sequence (so the later commands test them).
    assert not np.allclose(law.theta, spec["theta0"], rtol=1e-6, atol=0)


T_LYAP = 5.0  # s of El Centro for the Lyapunov runs


def lyapunov_inputs():
    rec = records.bundled("el-centro")
    n = int(T_LYAP / rec.dt) + 1
    s = structures.presets.base_isolated("relative")
    m = np.diag(s.M)
    c = np.concatenate([[base_parameters(s)["c0"]], -np.diag(s.C, 1)])
    k = np.concatenate([[base_parameters(s)["k0"]], -np.diag(s.K, 1)])
    true = np.array([c[0], k[0], c[1], k[1]])
    return rec.t[:n] - rec.t[0], rec.acc[:n], m, c, k, true


def test_lyapunov_ideal_force_theorem_1():
    """With the force of Theorem 1 applied directly (no damper, no limits), V of 5.16
    never increases, V' = -h1 e1^2 - h2 e2^2 (5.21), and the estimates stay within
    |theta~_i| <= sqrt(2 r_i V(0)). Estimates start 30 % off, the base displaced by
    5 cm at 0.2 m/s; friction included."""
    t_rec, ag, m, c, k, true = lyapunov_inputs()
    iso = presets.base_isolator(v_s=1e-2)
    t, V, D, th = ref.lyapunov_run(t_rec, ag, T_LYAP, m=m, c=c, k=k, theta0=0.7 * true,
                                   h1=1.5, h2=86.3, r=R_BIG,
                                   friction=lambda s: iso.force([], 0.0, s, 0.0),
                                   base0=(0.05, 0.2))
    assert np.max(np.diff(V)) <= 1e-9 * V[0]
    # 5.21 integrated: V(0) - V(t) = int (h1 e1^2 + h2 e2^2) dt, to the integration's
    # accuracy (rtol 1e-11 on V ~ 8).
    assert np.max(np.abs(V[0] - V - D)) <= 1e-6 * (V[0] - V[-1])
    assert V[-1] < 0.99 * V[0]
    bound = np.sqrt(2 * np.asarray(R_BIG) * V[0])
    assert np.all(np.abs(true - th) <= bound * (1 + 1e-9))


def test_printed_adaptation_sign_breaks_5_21():
    """The sign printed in 5.9-5.12 makes V grow: the reading used here is needed."""
    t_rec, ag, m, c, k, true = lyapunov_inputs()
    t, V, D, th = ref.lyapunov_run(t_rec, ag, T_LYAP, m=m, c=c, k=k, theta0=0.7 * true,
                                   h1=1.5, h2=86.3, r=R_BIG, sign=-1.0, base0=(0.05, 0.2))
    assert np.max(np.diff(V)) > 1e-4 * V[0]  # the correct sign: < 1e-9 V(0)


def test_three_cases_direction():
    """Figs. 5.3-5.4 on 20 s of El Centro: the isolator reduces the base's peak
    displacement and velocity relative to the ground against the building without
    dampers, the hybrid reduces the base's relative displacement further; the MR
    command stays within [0, v_max]. (Absolute peaks are not asserted: the sticking
    isolator carries the base with the ground, so over the whole record they grow
    against the softly isolated building; see the example's tables.)"""
    rec = records.bundled("el-centro")
    n = int(20.0 / rec.dt) + 1
    short = records.Record(rec.acc[:n], dt=rec.dt, units="m/s2", name="el-centro-20s")
    for theorem in (1, 2):
        res = base_isolated_cases(short, theorem=theorem, decimate=20)
        p = res.peaks
        for q in ("q", "qd"):
            assert p["passive"][q][0] < p["uncontrolled"][q][0]
            assert p["hybrid"][q][0] < p["uncontrolled"][q][0]
        assert res.hybrid_vs_passive["q"][0] > 0.0
        assert 0.0 < res.mean_command <= 5.0
        # The MR force stays within the damper's capacity at 5 V: c(5) |q_b'| + alpha(5) z.
        cap = (3e5 + 5 * 1.8e5) * p["hybrid"]["qd"][0] + (4.5e4 + 5 * 3.6e4) * 2e-3
        assert res.peak_force["mr_hybrid"] <= cap * (1 + 1e-9)
    table = res.table("abs_q")
    assert table.count("\n") == 12 and "| base |" in table


def test_three_cases_taft(shared_file):
    """Fig. 5.4 (Taft 1952 S69E, one column in g at 0.01 s), Theorem 2: the isolator
    cuts the base's relative displacement to about a tenth of the building without
    dampers; the hybrid cuts it further."""
    taft = records.load(shared_file(*TAFT), units="g", dt=0.01, name="taft")
    res = base_isolated_cases(taft, theorem=2, decimate=20)
    p = res.peaks
    assert p["passive"]["q"][0] < 0.2 * p["uncontrolled"]["q"][0]
    assert p["hybrid"]["q"][0] < p["passive"]["q"][0]
    assert np.all(res.reduction["hybrid"]["q"] > 0)  # every floor, relative displacement


def test_requires_and_measured():
    s, ds = structure(), dampers()
    c1 = controllers.make("adaptive-backstepping", s, ds, theorem=1)
    c2 = controllers.make("adaptive-backstepping", s, ds, theorem=2)
    assert c1.requires == ("force", "force_physical", "q", "qd", "vg", "xg")
    assert c2.requires == ("q", "qd", "vg", "xg")
    rec = records.bundled("el-centro")
    with pytest.raises(SettingError):
        mrctl.simulate(s, ds, c2, rec, dt=1e-4, measured=("q", "qd", "acc"))


@pytest.mark.parametrize("bad, err", [
    (dict(h1=-1.5), ParameterError), (dict(h2=0.0), ParameterError),
    (dict(h2=-86.3), ParameterError), (dict(lam=-1.0), ParameterError),
    (dict(r=(10.0, 1.0, 10.0)), ShapeError), (dict(r=(10.0, -1.0, 10.0, 1.0)), ParameterError),
    (dict(theta0=(1.0, 2.0)), ShapeError), (dict(theorem=3), SettingError),
    (dict(damper_velocity="inertial"), SettingError), (dict(v_max=0.0), ParameterError),
    (dict(v_max=-5.0), ParameterError), (dict(D_v=-0.1), ParameterError),
])
def test_bad_input(bad, err):
    with pytest.raises(err):
        controllers.make("adaptive-backstepping", structure(), dampers(), **bad)


def test_bad_input_before_the_run():
    s, ds = structure(), dampers()
    rec = records.bundled("el-centro")
    c = controllers.make("adaptive-backstepping", s, ds)
    with pytest.raises(ParameterError):  # v_max <= 0 for the MR damper
        mrctl.simulate(s, ds, c, rec, dt=1e-4, v_max=[5.0, 0.0])
    with pytest.raises(ParameterError):  # Theorem 2 needs the isolator's bounds
        controllers.make("adaptive-backstepping", structures.presets.base_isolated(
            "relative"), [presets.base_isolated_damper()], theorem=2)
    with pytest.raises(ParameterError):  # no MR damper
        controllers.make("adaptive-backstepping", structures.presets.base_isolated(
            "relative"), [presets.base_isolator()])
    with pytest.raises(ParameterError):
        AdaptiveBackstepping(model=presets.rd1005(), m0=6e5, c0=1.0, k0=1.0,
                             theta0=(0, 0, 0, 0), theorem=1)  # filtered model (eta)


@pytest.mark.parametrize("theorem", [1, 2])
def test_noisy_delayed_sampled_measurements(theorem):
    """5 % noise on every channel it reads (of the channels' peak scale), 10 ms delay,
    sampling at 1 ms: the run completes, commands stay in [0, v_max], the base's peak
    relative displacement stays within 10 % of the ideal-sensor hybrid run."""
    rec = records.bundled("el-centro")
    n = int(10.0 / rec.dt) + 1
    short = records.Record(rec.acc[:n], dt=rec.dt, units="m/s2", name="el-centro-10s")
    s, ds = structure(), dampers()
    c = controllers.make("adaptive-backstepping", s, ds, theorem=theorem, period=1e-3)
    kw = dict(dt=1e-4, decimate=50, with_uncontrolled=False, ground_motion="baseline")
    ideal = mrctl.simulate(s, ds, c, short, **kw)
    noise = {"q": 0.05 * 0.1, "qd": 0.05 * 0.2, "xg": 0.05 * 0.1, "vg": 0.05 * 0.3,
             "force": [0.05 * 7e6, 0.05 * 2e5], "force_physical": [0.05 * 7e6, 0.05 * 2e5]}
    r = mrctl.simulate(s, ds, c, short, noise=noise, delay={"steps": 100}, seed=7, **kw)
    v = np.asarray(r.v)[:, 1]
    assert np.all((v >= 0) & (v <= 5.0)) and np.all(np.isfinite(r.q))
    assert abs(r.peaks["q"][0] / ideal.peaks["q"][0] - 1) < 0.1
