"""mrctl.risk (issue 14): IDA on a grid and by hunt-and-fill, resumable stores,
divergence as collapse, lognormal MLE fragilities against an independent fit, bad input."""

from __future__ import annotations

import numpy as np
import pytest
from reference import fragility_mle
from scipy import stats

from mrctl import records, risk, structures
from mrctl.dampers import presets as dp
from mrctl.exceptions import ParameterError, SettingError
from mrctl.records import Record
from mrctl.structures.damping import ModalDamping

G0 = records.G0
H = 3.0


@pytest.fixture(scope="module")
def sdof():
    return structures.shear_building([1e4], [4e6], damping=ModalDamping([0.05]))


@pytest.fixture(scope="module")
def short_records():
    ff = records.record_set("far-field")
    return [Record(r.acc[: int(8 / r.dt)], dt=r.dt, units="m/s2", name=r.name)
            for r in ff.records[:4]]


def _ida(sdof, recs, **kw):
    kw.setdefault("settings", {"dt": 0.005})
    kw.setdefault("threads", 2)
    return risk.ida(sdof, [], ["uncontrolled"], recs, im="pga", story_heights=H, **kw)


def test_grid_ida_is_linear_for_a_linear_building(sdof, short_records):
    levels = [0.5, 1.0, 2.0]
    res = _ida(sdof, short_records, levels=levels)
    assert len(res.frame) == 12 and res.executed == 12
    for r in res.records:
        x, d = res.curve("uncontrolled", r)
        np.testing.assert_allclose(d / x, d[0] / x[0], rtol=1e-9)
    # each record was scaled to its level: factor x PGA = level
    pga = {r.name: r.pga for r in short_records}
    np.testing.assert_allclose(res.frame["factor"] * res.frame["record"].map(pga),
                               res.frame["level"], rtol=1e-12)


def test_hunt_fill_finds_the_known_collapse_intensity(sdof, short_records):
    # Linear building: drift = s * PGA, so collapse (10 % drift) is at 0.1 H / s exactly.
    one = _ida(sdof, short_records, levels=[1.0])
    slope = one.frame.set_index("record")["max_drift_ratio"]          # per m/s^2
    known = risk.COLLAPSE_DRIFT / slope
    hf = risk.HuntFill(first=0.5 * G0, step=0.5 * G0, increment=0.25 * G0, runs=20,
                       resolution=0.01)
    res = _ida(sdof, short_records, hunt_fill=hf)
    cap = res.capacities("uncontrolled")
    for name, c in zip(res.records, cap):
        g = res.frame[(res.frame.record == name)]
        below = g.loc[~g.collapsed, "level"].max()
        above = g.loc[g.collapsed, "level"].min()
        assert below < known[name] <= above                    # bracketed
        assert (above - below) / below < 0.01 + 1e-12          # to the resolution
        assert c == pytest.approx(known[name], rel=1e-9)       # linear: interpolation exact
        assert len(g) <= 20
    # the fill used the remaining budget below the capacity
    assert (res.frame.groupby("record").size() == 20).all()
    assert res.median_collapse("uncontrolled") == pytest.approx(float(np.median(cap)))
    assert res.collapse_margin_ratio("uncontrolled", 0.5 * G0) == \
        pytest.approx(np.median(cap) / (0.5 * G0))


def test_resume_skips_finished_runs_and_survives_a_kill(sdof, short_records, tmp_path):
    levels = [0.25, 0.5, 1.0, 2.0]
    full = _ida(sdof, short_records, levels=levels)
    store = tmp_path / "study"
    part = _ida(sdof, short_records, levels=levels[:2], store=store, chunk_size=2)
    assert part.executed == 8

    class Kill(Exception):
        pass

    seen = []

    def progress(n):
        seen.append(n)
        if sum(seen) >= 8 + 4:   # 8 from the store, then two chunks of 2 runs: kill
            raise Kill

    with pytest.raises(Kill):
        _ida(sdof, short_records, levels=levels, store=store, chunk_size=2,
             progress=progress, threads=1)
    assert not [p for p in store.iterdir() if p.name.endswith(".tmp")]
    again = _ida(sdof, short_records, levels=levels, store=store, chunk_size=2)
    assert again.executed == 16 - 8 - 4                   # only the runs never finished
    a = again.frame.sort_values(["record", "level"]).reset_index(drop=True)
    b = full.frame.sort_values(["record", "level"]).reset_index(drop=True)
    np.testing.assert_array_equal(a["max_drift_ratio"], b["max_drift_ratio"])  # same bits
    done = _ida(sdof, short_records, levels=levels, store=store)
    assert done.executed == 0
    with pytest.raises(SettingError, match="another study"):
        _ida(sdof, short_records, levels=levels, store=store, collapse_drift=0.05)


def test_divergence_is_a_collapse_and_the_rest_of_the_chunk_runs():
    # The 6-story building's stiff Bouc-Wen dampers: plain RK4 at 5e-4 s diverges at 5 V
    # under the stronger levels of El Centro (the shipped cases use substeps for that).
    s = structures.presets.six_story()
    d = [dp.six_story_damper(), dp.six_story_damper()]
    el = records.bundled("el-centro")
    rec = Record(el.acc[:800], dt=el.dt, units="m/s2", name="el-centro-8s")
    levels = np.array([0.01, 0.1, 0.4, 1.0]) * rec.pga
    res = risk.ida(s, d, ["passive-on"], [rec], levels=levels, im="pga", story_heights=0.3,
                   settings={"dt": 5e-4}, threads=1, chunk_size=4)
    f = res.frame.sort_values("level")
    assert list(f["status"]) == ["ok", "ok", "ok", "diverged"]
    assert list(f["collapsed"]) == [False, False, False, True]
    assert f["t_diverged"].iloc[-1] > 0
    assert np.isinf(res.drift_at("passive-on", levels[-1])[0])
    # the curve reaches the collapse drift between the last two levels
    assert levels[-2] < res.capacities("passive-on")[0] <= levels[-1]
    assert f["peak_force"].iloc[:3].is_monotonic_increasing


def test_mle_against_an_independent_fit_and_known_parameters():
    rng = np.random.default_rng(7)
    theta, beta = 0.6, 0.35
    x = np.repeat(np.linspace(0.2, 1.6, 15), 400)
    y = rng.random(x.size) < stats.norm.cdf(np.log(x / theta) / beta)
    t1, b1 = risk.fit_lognormal(x, y)
    t2, b2 = fragility_mle.fit(x, y)
    assert t1 == pytest.approx(t2, rel=1e-5) and b1 == pytest.approx(b2, rel=1e-5)
    # known parameters within ~3 standard errors of 6,000 Bernoulli draws
    assert t1 == pytest.approx(theta, rel=0.03) and b1 == pytest.approx(beta, rel=0.08)
    # IDA data: each record's capacity C_i; on a fine grid the binomial fit of
    # "x >= C_i" equals scipy's lognormal fit of the capacities themselves
    cap = stats.lognorm.rvs(s=beta, scale=theta, size=200, random_state=3)
    grid = np.geomspace(0.05, 5.0, 400)
    xx = np.tile(grid, cap.size)
    yy = xx >= np.repeat(cap, grid.size)
    t3, b3 = risk.fit_lognormal(xx, yy)
    s_, _, scale = stats.lognorm.fit(cap, floc=0)
    assert t3 == pytest.approx(scale, rel=0.01) and b3 == pytest.approx(s_, rel=0.03)
    assert risk.fit_lognormal([0.1, 0.2], [False, False])[0] == np.inf
    assert risk.fit_lognormal([0.1, 0.2], [True, True])[0] == 0.0


def test_capacity_fit_against_scipy_with_censoring():
    rng = np.random.default_rng(11)
    cap = np.exp(np.log(0.5) + 0.3 * rng.standard_normal(300))
    t1, b1 = risk.fit_capacities(cap)
    s_, _, scale = stats.lognorm.fit(cap, floc=0)
    assert t1 == pytest.approx(scale, rel=1e-12) and b1 == pytest.approx(s_, rel=1e-6)
    top = 0.7                                   # the highest level run: right-censored
    cen = cap > top
    obs = np.where(cen, top, cap)
    t2, b2 = risk.fit_capacities(obs, cen)
    data = stats.CensoredData(uncensored=obs[~cen], right=obs[cen])
    s2, _, scale2 = stats.lognorm.fit(data, floc=0)

    def loglik(theta, beta):   # scipy's lognormal, censored terms by its survival function
        return (np.sum(stats.lognorm.logpdf(obs[~cen], beta, scale=theta))
                + np.sum(stats.lognorm.logsf(obs[cen], beta, scale=theta)))

    # scipy's censored fit stops a little short of the maximum (5e-5 relative): ours is
    # at least as likely, and equals a tight BFGS on scipy's likelihood
    assert loglik(t2, b2) >= loglik(scale2, s2)
    assert t2 == pytest.approx(scale2, rel=1e-3) and b2 == pytest.approx(s2, rel=1e-3)
    from scipy import optimize
    r = optimize.minimize(lambda p: -loglik(*np.exp(p)), np.log([scale2, s2]), method="BFGS",
                          options={"gtol": 1e-10})
    np.testing.assert_allclose([t2, b2], np.exp(r.x), rtol=1e-6)
    assert t2 == pytest.approx(0.5, rel=0.05) and b2 == pytest.approx(0.3, rel=0.12)


def test_capacities_are_the_interpolated_crossings(sdof, short_records):
    # linear building: drift = s_i x, so the capacity for limit L is L / s_i exactly,
    # from the two bracketing runs (or from the origin below the first)
    res = _ida(sdof, short_records, levels=[0.5, 1.0, 2.0, 4.0])
    slope = res.frame[res.frame.level == 1.0].set_index("record")["max_drift_ratio"]
    for lim in (0.5 * slope.min(), 2.5 * slope.min(), 3.0 * slope.max()):
        caps, cen = risk.capacities(res, "uncontrolled", lim)
        want = lim / slope[res.records].to_numpy()
        np.testing.assert_allclose(caps[~cen], want[~cen], rtol=1e-9)
        assert np.all(want[cen] > 4.0) and np.all(caps[cen] == 4.0)


def test_fragility_bands_and_summary(sdof, short_records):
    levels = np.array([0.25, 0.5, 1.0, 2.0, 4.0, 8.0]) * G0 / 4
    res = _ida(sdof, short_records, levels=levels)
    limits = [0.005, 0.01, 0.02]
    binom = res.fragility(limits, bootstrap=10, seed=1, method="binomial")
    assert set(binom.table["method"]) == {"binomial"}
    frag = res.fragility(limits, bootstrap=50, seed=1)
    again = res.fragility(limits, bootstrap=50, seed=1)
    np.testing.assert_array_equal(frag.table["theta_lo"], again.table["theta_lo"])
    t = frag.table
    assert list(t["limit"]) == limits
    finite = t[np.isfinite(t["theta"]) & (t["theta"] > 0)]
    assert finite["theta"].is_monotonic_increasing        # a higher limit needs more
    x = np.array([levels[2]])
    for lim in finite["limit"]:
        lo, hi = frag.band("uncontrolled", lim, x)
        p = frag.probability("uncontrolled", lim, x)
        assert lo[0] <= p[0] + 1e-9 and p[0] <= hi[0] + 1e-9
    summary = risk.design_level_summary(res, frag, float(levels[2]))
    row = summary.iloc[0]
    np.testing.assert_allclose(row["median_drift"],
                               np.median(res.drift_at("uncontrolled", levels[2])))
    assert row["median_drift_lo"] <= row["median_drift"] <= row["median_drift_hi"]


def test_plots(sdof, short_records):
    import matplotlib

    matplotlib.use("Agg")
    res = _ida(sdof, short_records, levels=[1.0, 2.0, 4.0])
    axes = res.plot_curves()
    assert len(np.atleast_1d(axes)) == 1
    assert res.plot_force().get_ylabel().startswith("median peak damper force")
    frag = res.fragility([0.002, 0.004], bootstrap=10)
    assert np.atleast_1d(frag.plot())[0].get_ylabel() == "P(drift > limit)"
    assert frag.plot("uncontrolled").get_title() == "uncontrolled"


def test_bad_input(sdof, short_records):
    with pytest.raises(ParameterError, match="increase strictly"):
        _ida(sdof, short_records, levels=[1.0, 0.5])
    with pytest.raises(ParameterError, match="increase strictly"):
        _ida(sdof, short_records, levels=[1.0, 1.0])
    with pytest.raises(ParameterError, match="> 0"):
        _ida(sdof, short_records, levels=[0.0, 1.0])
    with pytest.raises(ParameterError, match="exactly one"):
        _ida(sdof, short_records)
    with pytest.raises(ParameterError, match="unknown intensity measure"):
        risk.ida(sdof, [], ["uncontrolled"], short_records, levels=[1.0], im="sd-t2",
                 story_heights=H)
    with pytest.raises(ParameterError, match="story_heights"):
        risk.ida(sdof, [], ["uncontrolled"], short_records, levels=[1.0], im="pga")
    with pytest.raises(ParameterError, match="two records"):
        _ida(sdof, [short_records[0], short_records[0]], levels=[1.0])
    res = _ida(sdof, short_records[:1], levels=[1.0, 2.0])
    with pytest.raises(ParameterError, match="out of order"):
        res.fragility([0.015, 0.005])
    with pytest.raises(ParameterError, match="limit_states"):
        res.fragility([0.5, 1.5])         # percent given as ratio > 1? 1.5 is out of (0, 1)
    with pytest.raises(ParameterError, match="controller"):
        res.curve("passive-on", short_records[0].name)
    with pytest.raises(ParameterError, match="runs"):
        risk.HuntFill(first=1.0, step=1.0, runs=1)
    with pytest.raises(ParameterError, match="sa:"):
        risk.intensity_measure("sa:-1")
    with pytest.raises(ParameterError, match="structure"):
        risk.intensity_measure("sa-t1")
