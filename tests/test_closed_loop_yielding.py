"""The closed loop on yielding structures: story springs in the engine's plant.

A yielding structure (`Structure.with_stories`, `presets.six_story_yielding`) runs in
`mrctl.simulate`, `simulate_batch` and `ClosedLoop` with any device and controller: its
story states are appended to the loop's state, the bilinear kinks located as events in
each step. Checked here against the plain scipy reference of the yielding shear
building with the seed's 6-story Bouc-Wen dampers (4.9-4.11) in the loop at a constant
command, written from the equations (tests/reference/yielding_shear_building.py);
against OpenSees in tests/test_structures_yielding_opensees.py.
"""

from __future__ import annotations

import numpy as np
import pytest
from reference import yielding_shear_building as ref

from mrctl import ClosedLoop, records, simulate, simulate_batch
from mrctl.dampers import presets as damper_presets
from mrctl.structures import BilinearStory, BoucWenStory, PDelta, presets

T_END = 4.0  # s of El Centro x 0.4 (its strong part)
CM = 0.01
# The seed's 6-story dampers (4.9-4.11), SI: N/m, N/(m V), N s/m, N s/(m V), m^-2.
SEED_DAMPER = dict(alpha_a=8.66 / CM, alpha_b=8.66 / CM, c_a=0.0064 / CM, c_b=0.0052 / CM,
                   phi=300.0 / CM**2, beta=300.0 / CM**2, kappa=120.0)
V = 2.25  # V: a constant command, part of v_max
# The stiff dampers (phi = beta = 3e6 m^-2) need a small step: the case files' 2.5e-4 s
# with 4 RK4 substeps.
RUN = dict(dt=2.5e-4, substeps=4, with_uncontrolled=False)


@pytest.fixture(scope="module")
def record():
    rec = records.bundled("el-centro").scaled(0.4)
    t, ag = np.asarray(rec.t), np.asarray(rec.acc)
    keep = t <= T_END + 1e-9
    return t[keep], ag[keep]


def ref_stories(structure):
    out = []
    for s in structure.stories:
        if isinstance(s, BilinearStory):
            out.append(ref.bilinear(s.k0, s.fy, s.b))
        else:
            out.append(ref.bouc_wen(s.k0, s.alpha, s.phi, s.beta, s.kappa, s.n))
    return out


def seed_dampers(D, v):
    """The seed's Bouc-Wen dampers at elongations D q, command v (4.9-4.11), n = 2."""
    p = SEED_DAMPER

    def fn(q, qd, z):
        xd = D @ qd
        f = (p["c_a"] + p["c_b"] * v) * xd + (p["alpha_a"] + p["alpha_b"] * v) * z
        zd = -p["phi"] * np.abs(xd) * z * np.abs(z) - p["beta"] * xd * z**2 + p["kappa"] * xd
        return f, zd

    return D.shape[0], np.zeros(D.shape[0]), fn


def relative(a, b):
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


def run(structure, record, controller="passive", **kw):
    from mrctl.controllers import Passive

    dampers = [damper_presets.six_story_damper()] * structure.n_dampers
    ctl = Passive(V) if controller == "passive" else controller
    return simulate(structure, dampers, ctl, record, **{**RUN, **kw})


@pytest.mark.parametrize("model", ["bilinear", "bouc-wen"])
def test_closed_loop_matches_reference(model, record):
    """Drifts, story shears, ductility and hysteretic energy of a run with two dampers
    in the loop equal the reference's (DOP853 at 1e-11, scipy's event location)."""
    t, ag = record
    s = presets.six_story_yielding(model=model)
    r = run(s, (t, ag), decimate=40)  # every 0.01 s, El Centro's samples
    R = ref.respond(s.M, s.C, s.K, s.G_s, s.L_s, t, ag, ref_stories(s),
                    device=seed_dampers(np.asarray(s.D_s), V), rtol=1e-10, atol=1e-13)
    drift_ref = R["q"] @ s.drift_matrix.T
    assert r.drift.shape == drift_ref.shape
    # Measured: 6e-8 / 7e-8 (drift), 7e-8 / 6e-8 (shear), 2e-6 / 1e-6 (force: its
    # z saturates sharply), energy 2e-7 / 9e-8 (bilinear / Bouc-Wen).
    assert relative(r.drift, drift_ref) < 1e-6
    assert relative(r.extra["shear"], R["shear"]) < 1e-6
    assert relative(r.force, R["device_force"]) < 2e-5
    mu = r.peaks["ductility"]
    assert np.sum(mu > 1.0) >= 5 and np.max(mu) > 1.5  # the comparison is nonlinear
    # Peaks over every step against the reference's on its 0.01 s grid: a bound.
    mu_ref = np.max(np.abs(drift_ref), axis=0) / s.yield_drifts
    assert np.all(mu >= mu_ref * (1 - 1e-5)) and np.all(mu < mu_ref * 1.01)
    k_i = [st.initial_stiffness for st in s.stories]
    e_ref = ref.dissipated_energy(R["work"][-1], R["shear"][-1], k_i)
    np.testing.assert_allclose(r.peaks["energy"], e_ref, rtol=2e-6)
    assert np.all(r.peaks["energy"] > 0)
    if model == "bilinear":  # the same yield and unloading events as scipy finds
        assert r.extra["events"] == R["events"] > 0


def test_uncontrolled_reference_is_the_yielding_structure(record):
    """J1, J2 compare with the same yielding structure, uncontrolled: its ductility and
    energy are those of the open-loop response without forces."""
    t, ag = record
    s = presets.six_story_yielding()
    r = run(s, (t, ag), with_uncontrolled=True, decimate=0)
    unc = r.extra["uncontrolled"]
    open_loop = s.respond((t, ag), dt=RUN["dt"] / RUN["substeps"], decimate=10**9)
    # The same integration (RK4 at 6.25e-5 s); the loop's peaks are over its 2.5e-4 s
    # steps, the open loop's over its 6.25e-5 s ones: (omega dt)^2 / 2 ~ 2e-5 apart.
    np.testing.assert_allclose(unc["ductility"], open_loop.ductility, rtol=1e-4)
    np.testing.assert_allclose(unc["energy"], open_loop.energy, rtol=1e-5)
    # The controlled run is another response of the same building (J1, J2 against it).
    assert not np.allclose(r.peaks["ductility"], unc["ductility"], rtol=1e-2)
    assert np.isfinite(r.indices["J1"]) and np.isfinite(r.indices["J2"])


def test_elastic_stories_are_the_linear_loop(record):
    """Stories that never yield give the linear structure's run (a controller designed on
    the linear model sees the same plant at small drifts), with any controller."""
    t, ag = record
    s = presets.six_story_yielding(fraction=1e3)
    lin = s.linear()
    for ctl in ("passive-on", "lyapunov"):
        a = run(s, (t, ag), controller=ctl, decimate=20)
        b = run(lin, (t, ag), controller=ctl, decimate=20)
        assert relative(a.drift, b.drift) < 1e-11
        assert relative(a.force, b.force) < 1e-11
        assert np.all(a.peaks["ductility"] < 1) and np.all(np.abs(a.peaks["energy"]) < 1e-9)
        assert "ductility" not in b.peaks


def test_semiactive_controller_from_the_linear_model(record):
    """A controller designed on the linear model (by name, for the structure) runs on
    the yielding one and changes its nonlinear response."""
    t, ag = record
    s = presets.six_story_yielding()
    on = run(s, (t, ag), controller="passive-on", decimate=0)
    ly = run(s, (t, ag), controller="lyapunov", decimate=0)
    assert ly.peaks["ductility"].shape == (6,) and np.all(np.isfinite(ly.peaks["energy"]))
    assert not np.allclose(ly.peaks["ductility"], on.peaks["ductility"])


def test_batch_and_stepping_give_the_same_bits(record):
    t, ag = record
    s = presets.six_story_yielding(model="bilinear", story_height=0.3)
    dampers = [damper_presets.six_story_damper()] * 2
    a = simulate(s, dampers, "passive-on", (t, ag), **RUN, decimate=1)
    (b,) = simulate_batch([dict(structure=s, dampers=dampers, controller="passive-on",
                                excitation=(t, ag), **RUN)], threads=2)
    for k in ("ductility", "energy", "drift"):
        np.testing.assert_array_equal(a.peaks[k], np.asarray(b["peaks"][k]))
    loop = ClosedLoop(s, dampers, "passive-on", excitation=(t, ag), **RUN, decimate=1)
    loop.advance_to_end()
    c = loop.result()
    assert loop.state_names[-4:] == ["story[5].v_c", "story[5].d_c", "story[5].regime",
                                     "story[5].w"]
    assert loop.state.size == len(loop.state_names)
    np.testing.assert_array_equal(a.q, c.q)
    np.testing.assert_array_equal(a.peaks["ductility"], c.peaks["ductility"])
    np.testing.assert_array_equal(a.peaks["energy"], c.peaks["energy"])


def test_mixed_stories_and_p_delta(record):
    """Linear and Bouc-Wen stories mixed, with P-Delta, against the reference."""
    t, ag = record
    base = presets.six_story_yielding(model="bouc-wen")
    s = base.with_stories([None, *base.stories[1:]], p_delta=PDelta([0.3] * 6))
    r = run(s, (t, ag), decimate=40)
    assert np.isnan(r.peaks["ductility"][0]) and r.peaks["energy"][0] == 0.0
    assert np.all(r.extra["shear"][:, 0] == 0.0)
    R = ref.respond(s.M, s.C, s.K, s.G_s, s.L_s, t, ag, [None, *ref_stories(base)[1:]],
                    theta=s.p_delta_theta, device=seed_dampers(np.asarray(s.D_s), V),
                    rtol=1e-10, atol=1e-13)
    assert relative(r.drift, R["q"] @ s.drift_matrix.T) < 1e-6
    # P-Delta is in: without it the drifts differ by far more.
    bare = run(s.with_stories(s.stories), (t, ag), decimate=40)
    assert relative(bare.drift, r.drift) > 1e-2


def test_rtht_actuator_with_stories():
    """With the RTHT actuator the story states follow the actuator's: stories that stay
    elastic give the linear RTHT run, and the uncontrolled reference is the open-loop
    response of the yielding structure."""
    rec = records.bundled("el-centro").scaled(0.4)
    t, ag = np.asarray(rec.t), np.asarray(rec.acc)
    keep = t <= 3.0 + 1e-9
    t, ag = t[keep], ag[keep]
    s3 = presets.three_story()
    k = [4271e3, 5661e3, 5661e3]  # N/m, story stiffnesses of 4.18
    kw = dict(actuator="rtht", s_l=7.25, s_f=60.0, decimate=10)
    d = [damper_presets.rd1005()]
    elastic = s3.with_stories([BilinearStory(k0=ki, fy=1e9, b=0.05) for ki in k])
    a = simulate(s3, d, "passive-on", (t, ag), with_uncontrolled=False, **kw)
    b = simulate(elastic, d, "passive-on", (t, ag), with_uncontrolled=False, **kw)
    assert relative(b.drift, a.drift) < 1e-12
    np.testing.assert_array_equal(b.extra["x_p"], a.extra["x_p"])
    peak = s3.respond((t, ag), dt=5e-4).peak_drift
    y = s3.with_stories([BilinearStory(k0=ki, fy=0.5 * ki * p, b=0.05)
                         for ki, p in zip(k, peak)])
    r = simulate(y, d, "passive-on", (t, ag), with_uncontrolled=True, **kw)
    open_loop = y.respond((t, ag), dt=5e-4, decimate=10**9)
    np.testing.assert_allclose(r.extra["uncontrolled"]["ductility"], open_loop.ductility,
                               rtol=1e-12)
    assert np.all(open_loop.ductility > 1)
    assert np.all(np.isfinite(r.peaks["ductility"])) and np.all(r.peaks["energy"] >= 0)


def test_case_file_and_command_line():
    """The preset in a case file (its keys, units converted) and on the command line."""
    import json

    from click.testing import CliRunner

    from mrctl.cases import build, parse_case
    from mrctl.cli.main import cli
    from mrctl.cli.simulate import _table

    c = parse_case({"structure": {"preset": "six-story-yielding", "story_model": "bouc-wen",
                                  "yield_fraction": 0.6, "story_height": "30 cm"},
                    "controller": {"name": "passive-on"},
                    "excitation": {"record": "el-centro", "scale": 0.4, "duration": "3 s"},
                    "integration": {"dt": "2.5e-4 s", "substeps": 4}})
    args = build(c)
    want = presets.six_story_yielding(model="bouc-wen", fraction=0.6, story_height=0.3)
    assert args.structure.stories == want.stories and args.structure.p_delta == want.p_delta
    assert all(isinstance(st, BoucWenStory) for st in args.structure.stories)
    r = args.run()
    assert r.peaks["ductility"].shape == (6,) and np.all(r.peaks["energy"] >= 0)
    out = CliRunner().invoke(cli, ["simulate", "--structure", "six-story-yielding",
                                   "--controller", "passive-on", "--record", "el-centro",
                                   "--scale", "0.4", "--dt", "2.5e-4", "--substeps", "4",
                                   "--json"])
    assert out.exit_code == 0, out.output
    d = json.loads(out.stdout)
    assert len(d["peak_ductility"]) == 6 and len(d["hysteretic_energy"]) == 6
    assert d["dampers"] == ["six-story", "six-story"]
    table = _table(d, want.floor_names)  # the text output of the same run
    assert "ductility" in table and "hyst. energy (J)" in table
