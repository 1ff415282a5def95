"""The 3-story backstepping controllers (clipped-backstepping, model-backstepping; seed
5.35-5.49): the laws against the numpy reference on random states, the Lyapunov
property of the ideal force law, the seed's comparisons on the three records at 0.4,
and the checks before a run."""

from __future__ import annotations

import numpy as np
import pytest
from reference import ctl_backstepping as ref

import mrctl
from mrctl import _core, records, structures
from mrctl.controllers import Backstepping, make
from mrctl.dampers import presets
from mrctl.exceptions import ParameterError, SettingError, ShapeError

S_L, S_F = 7.25, 60.0
N, K = 3, 400
D_S = np.array([[1.0, 0.0, 0.0]])
G = 9.81
#: RD-1005 capacity (seed 4.3: "forces up to 3000 N approximately"), applied at S_F.
F_CAPACITY = 3000.0


@pytest.fixture(scope="module")
def building():
    return structures.presets.three_story()


def random_measurements(seed: int, k: int = K) -> dict:
    rng = np.random.default_rng(seed)
    t = np.arange(k) * 1e-3
    q = np.cumsum(rng.normal(size=(k, N)), axis=0) * 2e-4  # cm-scale drifts
    return {"t": t, "q": q, "qd": np.gradient(q, t, axis=0), "acc": rng.normal(size=(k, N)),
            "ag": rng.normal(size=k), "vg": rng.normal(size=k) * 0.1,
            "xg": rng.normal(size=k) * 0.01, "force": rng.normal(size=(k, 1)) * 2e4,
            "force_physical": rng.normal(size=(k, 1)) * 300.0}


def run_core(c, m: dict, period=1e-3):
    return _core.controller_samples(c, n=N, n_d=1, dt=period, v_max=[5.0], s_l=[S_L],
                                    s_f=[S_F], d_s=D_S, l_s=[1.0] * N, **m)[:, 0]


def design(building, law, **kw):
    return Backstepping(building.M[0, 0], building.K[0], building.C[0], law=law, period=1e-3,
                        **kw)


@pytest.mark.parametrize("law", ["direct", "clipped", "model-based"])
@pytest.mark.parametrize("gains", [(1e-3, 1e-6), (2.0, 7.0)])
def test_laws_match_the_reference(building, law, gains):
    h1, h2 = gains
    damper = presets.rd1005()
    c = design(building, law, h1=h1, h2=h2, model=damper if law == "model-based" else None)
    m = random_measurements(int(10 * h1) + len(law))
    got = run_core(c, m)
    want = ref.commands(building.M[0, 0], building.K[0], building.C[0], h1, h2, law, m,
                        v_max=5.0, period=1e-3, s_l=S_L, s_f=S_F, model=damper.params)
    scale = max(1.0, np.max(np.abs(want)))
    assert np.max(np.abs(got - want)) <= 1e-9 * scale
    if law != "direct":  # on part of the time, off (or below Vmax) the rest
        assert 0.05 < np.mean(got > 0) < 0.95, np.mean(got > 0)
        assert np.all((got >= 0) & (got <= 5.0))


def _ground(a=0.02, w=2 * np.pi * 1.1, T=6.0):
    """A smooth ground motion x_g = a sin^2(pi t / T) sin(w t) with exact vg, ag."""
    s = np.pi / T

    def xg(t):
        return a * np.sin(s * t) ** 2 * np.sin(w * t)

    def vg(t):
        return a * (2 * s * np.sin(s * t) * np.cos(s * t) * np.sin(w * t)
                    + np.sin(s * t) ** 2 * w * np.cos(w * t))

    def ag(t):
        e, de = np.sin(s * t) ** 2, s * np.sin(2 * s * t)
        dde = 2 * s * s * np.cos(2 * s * t)
        return a * (dde * np.sin(w * t) + 2 * de * w * np.cos(w * t)
                    - e * w * w * np.sin(w * t))

    return xg, vg, ag


@pytest.mark.parametrize("gains", [(1e-3, 1e-6), (2.0, 7.0)])
def test_lyapunov_function_does_not_increase_with_the_ideal_force(building, gains):
    # Test-only numpy loop with an ideal force actuator: f_mr of 5.42 applied exactly.
    # Then V' = -h1 e1^2 - h2 e2^2 <= 0 (5.47) although the ground moves (5.42 cancels it).
    h1, h2 = gains
    xg, vg, ag = _ground()
    t = np.linspace(0.0, 6.0, 1201)
    q0, qd0 = np.array([0.01, 0.015, 0.02]), np.array([-0.05, 0.0, 0.05])
    y, V, dissipated = ref.ideal_loop(building.M, building.C, building.K, h1, h2, t, xg, vg, ag,
                                q0, qd0)
    # integration accuracy: rtol 1e-12 on states of 1e-2 -> V to about 1e-12 V(0)
    assert np.max(np.diff(V)) <= 1e-10 * V[0]
    # V(t) = V(0) - int_0^t (h1 e1^2 + h2 e2^2): the equality of 5.47 (the integral is
    # integrated with the states, same tolerance)
    assert np.max(np.abs(V - V[0] + dissipated)) <= 1e-9 * V[0]
    if h1 > 1:
        assert V[-1] < 1e-3 * V[0]  # the larger gains drive e -> 0 within the window
    # The core's force law on these states is the one integrated.
    c = design(building, "direct", h1=h1, h2=h2)
    m = {"t": t, "q": y[:, :3], "qd": y[:, 3:], "acc": np.zeros((t.size, 3)),
         "ag": ag(t), "vg": vg(t), "xg": xg(t), "force": np.zeros((t.size, 1)),
         "force_physical": np.zeros((t.size, 1))}
    f_core = run_core(c, m)
    f_ref = [ref.force_law(building.M[0, 0], building.K[0], building.C[0], h1, h2, y[k, :3],
                           y[k, 3:], xg(t[k]), vg(t[k])) for k in range(t.size)]
    assert np.max(np.abs(f_core - f_ref)) <= 1e-9 * np.max(np.abs(f_ref))


RECORDS = ("el-centro", "loma-prieta", "northridge")


@pytest.fixture(scope="module")
def runs(building):
    """Clipped and model-based backstepping on the three records at 0.4 (full records:
    the Rust loop takes about 0.1 s each)."""
    out = {}
    for rec in RECORDS:
        r = records.bundled(rec).scaled(0.4)
        for name in ("clipped-backstepping", "model-backstepping"):
            out[rec, name] = mrctl.simulate(building, [presets.rd1005()], name, r, s_l=S_L,
                                            s_f=S_F, decimate=50)
    return out


@pytest.mark.parametrize("rec", RECORDS)
@pytest.mark.parametrize("name", ["clipped-backstepping", "model-backstepping"])
def test_direction_of_the_seed_comparison(building, runs, rec, name):
    r = runs[rec, name]
    J = r.indices
    assert J["J1"] < 1 and J["J2"] < 1, J
    assert J["J3"] < r.extra["uncontrolled"]["J3"], (J, r.extra["uncontrolled"])
    W = G * building.total_mass
    assert J["J5"] <= S_F * F_CAPACITY / W, J  # 0.30: the damper's capacity
    assert np.max(np.abs(r.force_physical)) <= F_CAPACITY


def test_model_based_uses_less_control_effort(runs):
    # Table 5.2: J6 of the model-based law below the clipped law's on every record.
    for rec in RECORDS:
        j6c = runs[rec, "clipped-backstepping"].indices["J6"]
        j6m = runs[rec, "model-backstepping"].indices["J6"]
        assert j6m < j6c, (rec, j6m, j6c)


def test_by_name_with_noise_delay_and_sampling(building):
    r = records.bundled("el-centro").scaled(0.4)
    res = mrctl.simulate(building, [presets.rd1005()], "model-backstepping", r, s_l=S_L,
                         s_f=S_F, noise={"q": 1e-4, "qd": 1e-3}, delay={"steps": 2},
                         decimate=50)
    assert res.indices["J1"] < 1 and np.all(np.isfinite(res.v))
    # sampled at 2 ms (4 integration steps), the observer integrating over each period
    c = make("model-backstepping", building, [presets.rd1005()], period=2e-3)
    res = mrctl.simulate(building, [presets.rd1005()], c, r, s_l=S_L, s_f=S_F, decimate=1)
    v = np.asarray(res.v)[:, 0]
    assert res.indices["J1"] < 1 and res.indices["J2"] < 1
    assert np.all(v[: (v.size - 1) // 4 * 4].reshape(-1, 4)[:, 1:] ==
                  v[: (v.size - 1) // 4 * 4].reshape(-1, 4)[:, :1])


def test_bad_input(building):
    k, c, m1 = building.K[0], building.C[0], building.M[0, 0]
    for kw, arg in [({"h1": -1.0}, "h1"), ({"h2": 0.0}, "h2"), ({"h1": np.nan}, "h1")]:
        with pytest.raises(ParameterError) as e:
            Backstepping(m1, k, c, **kw)
        assert e.value.argument == arg
    with pytest.raises(ParameterError):
        Backstepping(-1.0, k, c)
    with pytest.raises(ShapeError):
        Backstepping(m1, k, c[:2])
    with pytest.raises(ParameterError) as e:
        Backstepping(m1, k, c, law="model-based")
    assert e.value.argument == "model"
    with pytest.raises(SettingError):
        Backstepping(m1, k, c, law="bang")
    r = records.bundled("el-centro").scaled(0.4)
    # Vmax <= 0: the core rejects it before the run
    with pytest.raises(ParameterError):
        mrctl.simulate(building, [presets.rd1005()], "clipped-backstepping", r, v_max=0.0)
    # a measurement the law needs and the sensors lack
    with pytest.raises(SettingError) as e:
        mrctl.simulate(building, [presets.rd1005()], "clipped-backstepping", r,
                       measured=("q", "qd", "vg", "xg", "acc"))
    assert "force" in str(e.value)
    with pytest.raises(SettingError) as e:
        mrctl.simulate(building, [presets.rd1005()], "model-backstepping", r,
                       measured=("q", "qd", "force"))
    # the model-based law inverts a Bouc-Wen damper; two dampers are not 5.36's building
    with pytest.raises(ParameterError):
        make("model-backstepping", building, [presets.rd1097()])
    six = structures.presets.six_story()
    with pytest.raises(ParameterError):
        make("clipped-backstepping", six, [presets.six_story_damper()] * 2)
    # bound to a run with the wrong number of dampers
    with pytest.raises(ShapeError) as e:
        _core.controller_samples(Backstepping(m1, k, c), n=N, n_d=2, dt=1e-3,
                                 v_max=[5.0] * 2, s_l=[1.0] * 2, s_f=[1.0] * 2,
                                 d_s=np.vstack([D_S, D_S]), l_s=[1.0] * N,
                                 **{**random_measurements(0, 2),
                                    "force": np.zeros((2, 2)),
                                    "force_physical": np.zeros((2, 2))})
    assert e.value.argument == "controller"
    # the core checks the gains of its law when it is built
    with pytest.raises(ParameterError) as e:
        _core.Backstepping(m1, list(k), list(c), h_1=1.0, h_2=0.0, law="clipped", model=None,
                           eps=1e-6, period=None)
    assert e.value.argument == "h_2"
