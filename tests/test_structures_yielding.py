"""Yielding stories (mrctl.structures.BilinearStory, BoucWenStory, PDelta; respond)
against the independent plain-numpy/scipy reference of
tests/reference/yielding_shear_building.py, and their bad input."""

from __future__ import annotations

import numpy as np
import pytest
from reference import yielding_shear_building as ref

from mrctl import records
from mrctl.exceptions import ParameterError, SettingError, ShapeError
from mrctl.structures import BilinearStory, BoucWenStory, PDelta, Rayleigh, presets, shear_building

N = 6
MASS, K_STORY = 22.7, 27300.0  # the seed's 6-story model (4.12-4.14), kg and N/m
T_END = 4.0  # s of El Centro: the strong part, where the stories yield


@pytest.fixture(scope="module")
def record():
    rec = records.bundled("el-centro")
    t, ag = np.asarray(rec.t), np.asarray(rec.acc)
    keep = t <= T_END + 1e-9
    return t[keep], ag[keep]


@pytest.fixture(scope="module")
def linear():
    return shear_building([MASS] * N, [K_STORY] * N, damping=Rayleigh(ratios=0.02, modes=(1, 3)))


@pytest.fixture(scope="module")
def yield_force(linear, record):
    """Half the peak story shear of the linear building: every story yields."""
    return 0.5 * K_STORY * linear.respond(record, dt=5e-4).peak_drift


def cases(fy):
    bil = [BilinearStory(k0=K_STORY, fy=float(f), b=0.05) for f in fy]
    bil_ref = [ref.bilinear(K_STORY, float(f), 0.05) for f in fy]
    # Bouc-Wen with n = 2 and yield drift F_y / k0: phi = beta = 0.5 / d_y^2.
    bw, bw_ref = [], []
    for f in fy:
        p = 0.5 / (float(f) / K_STORY) ** 2
        bw.append(BoucWenStory(k0=K_STORY, alpha=0.05, phi=p, beta=p, kappa=1.0, n=2.0))
        bw_ref.append(ref.bouc_wen(K_STORY, 0.05, p, p, 1.0, 2.0))
    mixed = [bil[0], bw[1], None, bil[3], None, bw[5]]
    mixed_ref = [bil_ref[0], bw_ref[1], None, bil_ref[3], None, bw_ref[5]]
    return {"bilinear": (bil, bil_ref), "bouc-wen": (bw, bw_ref), "mixed": (mixed, mixed_ref)}


def relative(a, b):
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


@pytest.mark.parametrize("kind,tol", [("bilinear", 1e-7), ("bouc-wen", 1e-5), ("mixed", 1e-5)])
def test_matches_reference(kind, tol, linear, record, yield_force):
    """Drifts, story shears and energies equal the reference's (RK4 at the seed's 5e-4 s
    against DOP853 at rtol 1e-11 with scipy's event location)."""
    stories, stories_ref = cases(yield_force)[kind]
    t, ag = record
    y = linear.with_stories(stories)
    r = y.respond(record, dt=5e-4, decimate=int(round((t[1] - t[0]) / 5e-4)))
    R = ref.respond(linear.M, linear.C, linear.K, np.zeros((N, 0)), linear.L_s, t, ag,
                    stories_ref)
    drift = R["q"] @ linear.drift_matrix.T
    assert relative(r.drift, drift) < tol
    assert relative(r.shear, R["shear"]) < tol
    yielded = [j for j, s in enumerate(stories) if s is not None]
    assert np.all(r.ductility[yielded] > 1.0)  # every spring went past yield
    assert np.all(np.isnan(r.ductility[[j for j in range(N) if j not in yielded]]))
    k_i = [ref.initial_stiffness(s) for s in stories_ref]
    energy = ref.dissipated_energy(R["work"][-1], R["shear"][-1], k_i)
    assert np.allclose(r.energy, energy, rtol=10 * tol, atol=1e-9 * np.max(energy))
    assert np.all(r.energy[yielded] > 0)
    if kind == "bilinear":
        assert r.events == R["events"]


def test_p_delta_and_forces_match_reference(linear, record, yield_force):
    """P-Delta (P / h per story) and prescribed damper forces at the record's samples."""
    stories, stories_ref = cases(yield_force)["bilinear"]
    t, ag = record
    structure = linear.with_dampers([(0, 1), (1, 2)]).with_stories(
        stories, p_delta=PDelta([0.3] * N))  # 30 cm stories of the laboratory model
    theta = structure.p_delta_theta
    assert np.allclose(theta, 9.80665 * MASS * np.arange(N, 0, -1) / 0.3)
    f = np.column_stack([40.0 * np.sin(2 * np.pi * 1.3 * t), 25.0 * np.sign(np.cos(5 * t))])
    r = structure.respond(record, forces=f, dt=5e-4, decimate=int(round((t[1] - t[0]) / 5e-4)))
    R = ref.respond(structure.M, structure.C, structure.K, structure.G_s, structure.L_s, t, ag,
                    stories_ref, theta=theta, forces=f)
    assert relative(r.drift, R["q"] @ structure.drift_matrix.T) < 1e-7
    # P-Delta and the forces change the response (the check is not vacuous).
    plain = linear.with_stories(stories).respond(record, dt=5e-4)
    assert abs(plain.peak_drift[0] - r.peak_drift[0]) > 0.01 * r.peak_drift[0]


def test_bilinear_is_fourth_order(linear, record, yield_force):
    """The kinks are located as events: RK4 keeps its order (a return map committed per
    step would fall to second order)."""
    stories, _ = cases(yield_force)["bilinear"]
    y = linear.with_stories(stories)
    t = record[0]
    base = 2e-3
    fine = y.respond(record, dt=base / 16, decimate=16 * int(round((t[1] - t[0]) / base)))
    errs = []
    for k in (1, 2, 4):
        r = y.respond(record, dt=base / k, decimate=k * int(round((t[1] - t[0]) / base)))
        errs.append(relative(r.drift, fine.drift))
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(orders > 3.5), (errs, orders)


def test_elastic_springs_are_the_linear_structure(linear, record):
    """Springs that never yield leave the linear response bit for bit."""
    strong = [BilinearStory(k0=K_STORY, fy=1e9, b=0.05)] * N
    a = linear.respond(record, dt=5e-4)
    b = linear.with_stories(strong).respond(record, dt=5e-4)
    assert np.array_equal(a.q, b.q) and b.events == 0
    assert not linear.is_yielding and linear.with_stories(strong).is_yielding
    assert linear.with_stories(strong).linear().stories is None


def test_partial_spring_leaves_a_linear_frame(record):
    """A spring of half the story stiffness is in parallel with the other half: a
    structure whose K carries both and one built as springs + frame agree."""
    k0 = 0.5 * K_STORY
    s = shear_building([MASS] * N, [K_STORY] * N, damping=Rayleigh(ratios=0.02, modes=(1, 3)),
                       stories=[BilinearStory(k0=k0, fy=100.0, b=0.1)] * N)
    r = s.respond(record, dt=5e-4, decimate=20)
    t, ag = record
    R = ref.respond(s.M, s.C, s.K, np.zeros((N, 0)), s.L_s, t, ag,
                    [ref.bilinear(k0, 100.0, 0.1)] * N)
    assert relative(r.drift, R["q"] @ s.drift_matrix.T) < 1e-7


def test_structure_keeps_its_linear_model():
    s = presets.six_story()
    y = s.with_stories([BilinearStory(k0=K_STORY, fy=100.0, b=0.05)] * N)
    assert np.array_equal(y.K, s.K) and np.array_equal(y.C, s.C)
    assert np.allclose(y.modes().frequencies, s.modes().frequencies)
    assert np.allclose(y.yield_drifts, 100.0 / K_STORY)
    assert y.with_dampers([]).stories == y.stories


def test_bad_input(linear, record):
    with pytest.raises(ParameterError, match="fy"):
        BilinearStory(k0=1.0, fy=0.0, b=0.1)
    with pytest.raises(ParameterError, match="b"):
        BilinearStory(k0=1.0, fy=1.0, b=1.0)
    with pytest.raises(ParameterError, match="k0"):
        BilinearStory(k0=float("nan"), fy=1.0, b=0.1)
    with pytest.raises(ParameterError, match="alpha"):
        BoucWenStory(k0=1.0, alpha=1.5, phi=1.0, beta=1.0)
    with pytest.raises(ParameterError, match="phi"):
        BoucWenStory(k0=1.0, alpha=0.1, phi=0.1, beta=1.0)
    with pytest.raises(ParameterError, match="n"):
        BoucWenStory(k0=1.0, alpha=0.1, phi=1.0, beta=1.0, n=0.5)
    with pytest.raises(ParameterError, match="finite number"):
        BilinearStory(k0="1", fy=1.0, b=0.1)  # type: ignore[arg-type]
    with pytest.raises(ShapeError, match="stories"):
        linear.with_stories([None] * (N - 1))
    with pytest.raises(ParameterError, match="story model"):
        linear.with_stories([1.0] * N)
    with pytest.raises(ParameterError, match="exceed"):
        linear.with_stories([BilinearStory(k0=2 * K_STORY, fy=1.0, b=0.1)] * N)
    with pytest.raises(ParameterError, match="heights"):
        linear.with_stories(None, p_delta=PDelta([0.0] * N))
    with pytest.raises(ShapeError, match="heights"):
        linear.with_stories(None, p_delta=PDelta([1.0] * 2))
    with pytest.raises(ParameterError, match="loads"):
        linear.with_stories(None, p_delta=PDelta([1.0] * N, loads=[-1.0] * N))
    with pytest.raises(ParameterError, match="p_delta"):
        linear.with_stories(None, p_delta=[1.0] * N)  # type: ignore[arg-type]
    y = linear.with_stories([BilinearStory(k0=K_STORY, fy=100.0, b=0.05)] * N)
    with pytest.raises(SettingError, match="stability"):
        y.respond(record, dt=0.05)  # omega_max dt = 3.4
    with pytest.raises(SettingError, match="dt"):
        y.respond(record, dt=-1.0)
    with pytest.raises(SettingError, match="decimate"):
        y.respond(record, decimate=0)
    with pytest.raises(ShapeError, match="forces"):
        y.with_dampers([(0, 1)]).respond(record, forces=np.zeros((3, 1)))
    with pytest.raises(ParameterError, match="structure"):
        from mrctl.structures import respond
        respond("not a structure", record)  # type: ignore[arg-type]
