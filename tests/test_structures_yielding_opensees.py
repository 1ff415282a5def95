"""Yielding shear buildings against OpenSees (openseespy): zeroLength story springs with
Steel01 and BoucWen materials (tests/opensees_shear.py), same record, same dt.

OpenSees integrates with Newmark's average acceleration (second order) and Newton at a
1e-12 displacement-increment test; its BoucWen material integrates z by backward Euler
in the strain increment (first order; see tests/test_dampers_bouc_wen_opensees.py).
"Matched accuracy": each comparison runs OpenSees at two steps and extrapolates
(Richardson) at the order it converges at, checked here, and compares with mrctl at the
seed's 5e-4 s (RK4, bilinear kinks located as events: ~1e-8 from its converged answer,
tests/test_structures_yielding.py).
Drifts are compared as max |difference| over the largest |drift|, every record sample,
every story. Material-level checks drive each story model and its OpenSees material
with the same drift history.
"""

from __future__ import annotations

import numpy as np
import pytest

ops = pytest.importorskip("openseespy.opensees")

import opensees_shear as osh  # noqa: E402
from reference import yielding_shear_building as ref  # noqa: E402

from mrctl import records, simulate  # noqa: E402
from mrctl.dampers import presets as damper_presets  # noqa: E402
from mrctl.structures import BilinearStory, BoucWenStory, PDelta, Rayleigh, shear_building  # noqa: E402

N = 6
MASS, K_STORY = 22.7, 27300.0  # the seed's 6-story model (4.12-4.14), kg and N/m
T_END = 6.0  # s of El Centro (its strong part)
DT = 5e-4
TOL = 1e-3
OUT = 0.01  # s: the comparison grid (El Centro's samples)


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
def fy(linear, record):
    """Half the peak story shear of the linear building: every story yields."""
    return 0.5 * K_STORY * linear.respond(record, dt=DT).peak_drift


def models(kind, fy):
    if kind == "linear":
        return [None] * N, [None] * N
    if kind == "bilinear":
        return ([BilinearStory(k0=K_STORY, fy=float(f), b=0.05) for f in fy],
                [ref.bilinear(K_STORY, float(f), 0.05) for f in fy])
    out, out_ref = [], []
    for f in fy:
        p = 0.5 / (float(f) / K_STORY) ** 2  # yield drift F_y / k0 with n = 2
        out.append(BoucWenStory(k0=K_STORY, alpha=0.05, phi=p, beta=p, kappa=1.0, n=2.0))
        out_ref.append(ref.bouc_wen(K_STORY, 0.05, p, p, 1.0, 2.0))
    return out, out_ref


def relative(a, b):
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


# Steps of the two OpenSees runs and the order of their error.
STEPS = {"linear": ((1e-3, 5e-4), 2), "bilinear": ((1e-3, 5e-4), 2),
         "bouc-wen": ((5e-4, 2.5e-4), 1)}


def opensees_extrapolated(structure, stories_ref, t, ag, kind, **kw):
    """OpenSees drifts every OUT s at two steps, and their Richardson extrapolation."""
    (h1, h2), p = STEPS[kind]
    alpha, beta = Rayleigh(ratios=0.02, modes=(1, 3)).coefficients(structure.M, structure.K)
    d1, d2 = (osh.run([MASS] * N, [K_STORY] * N, stories_ref, t, ag, h, rayleigh=(alpha, beta),
                      **kw)[::int(round(OUT / h))] for h in (h1, h2))
    rich = (2**p * d2 - d1) / (2**p - 1)
    return d1, d2, rich


def mrctl_drift(structure, t, ag, forces=None):
    """mrctl's response at 5e-4 s, drifts every OUT s."""
    r = structure.respond((t, ag), forces=forces, dt=DT, decimate=int(round(OUT / DT)))
    assert r.drift.shape[0] == int(round((t[-1] - t[0]) / OUT)) + 1
    return r


@pytest.mark.parametrize("kind", ["linear", "bilinear", "bouc-wen"])
def test_drifts_match_opensees(kind, linear, record, fy):
    t, ag = record
    stories, stories_ref = models(kind, fy)
    structure = linear.with_stories(stories)
    r = mrctl_drift(structure, t, ag)
    d1, d2, rich = opensees_extrapolated(structure, stories_ref, t, ag, kind)
    e1, e2, er = relative(d1, r.drift), relative(d2, r.drift), relative(rich, r.drift)
    p = STEPS[kind][1]
    # OpenSees converges towards mrctl at its order; its extrapolation lands within 1e-3.
    assert 0.7 * p < np.log2(e1 / e2) < 1.5 * p, (e1, e2)
    assert er < TOL, (e1, e2, er)
    assert er < 0.3 * e2
    if kind != "linear":
        assert np.all(r.ductility > 1.0)  # the comparison is in the nonlinear range


def test_p_delta_matches_opensees(linear, record, fy):
    """P-Delta as a negative (geometric) spring per story in OpenSees."""
    t, ag = record
    stories, stories_ref = models("bilinear", fy)
    structure = linear.with_stories(stories, p_delta=PDelta([0.3] * N))
    r = mrctl_drift(structure, t, ag)
    _, _, rich = opensees_extrapolated(structure, stories_ref, t, ag, "bilinear",
                                       theta=structure.p_delta_theta)
    assert relative(rich, r.drift) < TOL


@pytest.fixture(scope="module")
def damper_forces(linear, record):
    """The applied forces of a passive-on run of the seed's 6-story dampers (4.9-4.11) at
    floors 1 and 2 (the case file's RK4 at 2.5e-4 s with 4 substeps), on a 5e-4 s grid."""
    t, ag = record
    structure = linear.with_dampers([(0, 1), (0, 2)])
    dampers = [damper_presets.six_story_damper()] * 2
    run = simulate(structure, dampers, "passive-on", (t, ag), dt=2.5e-4, substeps=4,
                   with_uncontrolled=False)
    fine = np.arange(0.0, t[-1] + DT / 2, DT)
    f = np.column_stack([np.interp(fine, run.t, run.force[:, j]) for j in range(2)])
    assert np.max(np.abs(f)) > 5.0  # N: the dampers act (peak ~ 0.05 of the story shear)
    return structure, fine, np.interp(fine, t, ag), f


@pytest.mark.parametrize("kind", ["bilinear", "bouc-wen"])
def test_drifts_with_damper_force_match_opensees(kind, record, fy, damper_forces):
    """The same with the dampers' forces as nodal loads (Path series, G_s pattern)."""
    structure, t, ag, f = damper_forces
    stories, stories_ref = models(kind, fy)
    y = structure.with_stories(stories)
    r = mrctl_drift(y, t, ag, forces=f)
    _, _, rich = opensees_extrapolated(y, stories_ref, t, ag, kind, dampers=structure.dampers,
                                       forces=f)
    assert relative(rich, r.drift) < TOL
    # The forces matter at this tolerance: without them the drifts differ by more.
    bare = mrctl_drift(y, t, ag)
    assert relative(bare.drift, r.drift) > 10 * TOL


@pytest.mark.parametrize("kind", ["bilinear", "bouc-wen"])
def test_closed_loop_drifts_match_opensees(kind, linear, record, fy):
    """mrctl's closed loop on the yielding building with the seed's two dampers in it
    (passive-on): OpenSees, given the run's damper forces as nodal loads (Path series at
    5e-4 s), gives the same drifts (the structure side of the loop checked against a
    peer; the damper side is the damper models' own tests)."""
    t, ag = record
    stories, stories_ref = models(kind, fy)
    y = linear.with_dampers([(0, 1), (0, 2)]).with_stories(stories)
    dampers = [damper_presets.six_story_damper()] * 2
    h = 2.5e-4  # the case files' step for these stiff dampers, with 4 substeps
    run = simulate(y, dampers, "passive-on", (t, ag), dt=h, substeps=4,
                   with_uncontrolled=False, decimate=1)
    fine = np.arange(0.0, t[-1] + DT / 2, DT)
    f = np.column_stack([np.interp(fine, run.t, run.force[:, j]) for j in range(2)])
    _, _, rich = opensees_extrapolated(y, stories_ref, fine, np.interp(fine, t, ag), kind,
                                       dampers=y.dampers, forces=f)
    drift = run.drift[::int(round(OUT / h))]
    assert drift.shape == rich.shape
    assert relative(rich, drift) < TOL
    mu = run.peaks["ductility"]
    assert np.sum(mu > 1.0) >= 5 and np.max(mu) > 1.5  # the comparison is nonlinear
    assert np.max(np.abs(f)) > 5.0  # N: the dampers act


def drift_history(n=2000, seed=3):
    """A drift history with reversals at several amplitudes (m), up to ~4 yield drifts."""
    rng = np.random.default_rng(seed)
    s = np.linspace(0.0, 1.0, n)
    d = 0.02 * np.sin(2 * np.pi * 3 * s) * (0.3 + s) + 0.004 * np.sin(2 * np.pi * 17 * s)
    return d + 1e-4 * rng.standard_normal(n).cumsum() / np.sqrt(n)


def test_bilinear_material_equals_steel01():
    """BilinearStory.drive and Steel01 under the same drift increments: the same return
    map, equal to rounding."""
    d = drift_history()
    s = BilinearStory(k0=K_STORY, fy=150.0, b=0.05)
    mine = s.drive(d)
    theirs = osh.material_stress(ref.bilinear(K_STORY, 150.0, 0.05), d)
    assert np.max(np.abs(d)) > 3 * s.yield_drift
    assert np.max(np.abs(mine - theirs)) <= 1e-9 * np.max(np.abs(theirs))


def test_bouc_wen_material_converges_to_opensees():
    """BoucWenStory.drive against OpenSees' BoucWen with ever finer strain increments:
    OpenSees (backward Euler) converges at order 1, its Richardson extrapolation to 1e-3."""
    p = 0.5 / (150.0 / K_STORY) ** 2
    s = BoucWenStory(k0=K_STORY, alpha=0.05, phi=p, beta=p, kappa=1.0, n=2.0)
    s_ref = ref.bouc_wen(K_STORY, 0.05, p, p, 1.0, 2.0)
    d = drift_history(500)
    mine = s.drive(d, substeps=64)
    # Converged far below OpenSees' error (z |z| is C^1 at z = 0: RK4 at order ~3 there).
    assert relative(s.drive(d, substeps=128), mine) < 1e-9
    errs, outs = [], []
    for r in (4, 8, 16):
        # r equal strain increments between the samples (linear in between).
        fine = np.concatenate([np.linspace(a, b, r + 1)[1:]
                               for a, b in zip(np.r_[0.0, d[:-1]], d)])
        o = osh.material_stress(s_ref, fine)[r - 1::r]
        outs.append(o)
        errs.append(relative(o, mine))
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all((orders > 0.8) & (orders < 1.2)), (errs, orders)
    assert relative(2 * outs[-1] - outs[-2], mine) < min(TOL, 0.1 * errs[-1])
