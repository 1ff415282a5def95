"""mrctl.analysis: peak reductions, the Hinf and H2 indices of Tables 7.1-7.2, Welch
PSDs and the J1..J6 table, on analytic signals and on the seed's 3-story building."""

import numpy as np
import pytest

from mrctl import analysis, records, structures
from mrctl.closed_loop import simulate
from mrctl.dampers import presets
from mrctl.exceptions import NonFiniteError, ParameterError, ShapeError, TimeVectorError

RTHT = dict(s_l=7.25, s_f=60.0)  # 4.3.4


# ---------------------------------------------------------------- PSD (Welch)

def test_psd_of_bin_centred_sine_integrates_to_variance():
    dt = 1.0 / 1024
    t = np.arange(0.0, 64.0, dt)  # 65536 samples -> nperseg 16384, df = 1/16 Hz
    A, f0 = 2.0, 5.0
    f, P = analysis.psd(A * np.sin(2 * np.pi * f0 * t) + 0.7, dt)  # mean removed
    assert f[1] - f[0] == pytest.approx(1.0 / 16, rel=1e-12)
    assert f[-1] == pytest.approx(512.0)  # Nyquist
    assert f[np.argmax(P)] == pytest.approx(f0, abs=1e-12)
    # Whole cycles per segment and a periodic Hann window: the windowed power is exactly
    # A^2/2 (the cross term sum w^2 cos(2 w t) vanishes); only rounding is left.
    assert np.trapezoid(P, f) == pytest.approx(A ** 2 / 2, rel=1e-9)


def test_psd_of_off_bin_sine_and_noise():
    rng = np.random.default_rng(3)
    dt = 1e-3
    t = np.arange(0.0, 60.0, dt)
    x = 1.5 * np.sin(2 * np.pi * 3.3 * t)
    f, P = analysis.psd(x, dt)
    df = f[1] - f[0]
    assert abs(f[np.argmax(P)] - 3.3) <= df / 2
    # Off-bin, the segments' window cross term is O(1 / cycles per segment) ~ 1e-2 at
    # most; averaged over segments it is well below 1 %.
    assert np.trapezoid(P, f) == pytest.approx(1.5 ** 2 / 2, rel=1e-2)
    # White noise of variance s^2: flat one-sided level 2 s^2 dt; 8 averaged segments
    # leave ~1/sqrt(8 * bins) scatter on the mean level, so 2 % is 10 sigma.
    s = 0.3
    noise = s * rng.standard_normal(t.size)
    f, P = analysis.psd(np.column_stack([noise, 2 * noise]), dt)
    assert P.shape == (f.size, 2)
    assert np.mean(P[1:-1, 0]) == pytest.approx(2 * s ** 2 * dt, rel=2e-2)
    assert np.allclose(P[:, 1], 4 * P[:, 0], rtol=1e-12)


def test_psd_bad_input():
    with pytest.raises(ParameterError):
        analysis.psd(np.ones(100), 0.0)
    with pytest.raises(NonFiniteError):
        analysis.psd(np.array([0.0, np.nan, 1.0]), 0.1)
    with pytest.raises(ShapeError):
        analysis.psd(np.ones((3, 3, 3)), 0.1)
    with pytest.raises(ParameterError):
        analysis.psd(np.ones(100), 0.1, nperseg=1)
    assert analysis.default_nperseg(10) == 8 and analysis.default_nperseg(5) == 5


# ---------------------------------------------------------------- Hinf, H2

def test_hinf_index_of_scaled_output():
    t = np.linspace(0.0, 5.0, 5001)
    w = np.column_stack([np.sin(3 * t), np.cos(7 * t)])
    # ||2w|| = 2 ||w||, so the index sqrt(||y||) / sqrt(||w||) is sqrt(2) (SPEC-NOTES 12).
    assert analysis.hinf_index(2 * w, w, t) == pytest.approx(np.sqrt(2), rel=1e-13)
    # One channel against the two: ||y||^2 = int sin^2(3t) dt, ||w||^2 adds cos^2(7t).
    num = np.trapezoid(np.sin(3 * t) ** 2, t)
    den = num + np.trapezoid(np.cos(7 * t) ** 2, t)
    assert analysis.hinf_index(w[:, 0], w, t) == pytest.approx((num / den) ** 0.25, rel=1e-13)
    with pytest.raises(ParameterError):
        analysis.hinf_index(w, np.zeros_like(w), t)
    with pytest.raises(ShapeError):
        analysis.hinf_index(w[:-1], w, t)
    with pytest.raises(TimeVectorError):
        analysis.hinf_index(w, w, t[::-1])


def test_h2_cost_analytic():
    t = np.linspace(0.0, 2 * np.pi, 20001)
    x = np.column_stack([np.ones_like(t), 2 * np.ones_like(t)])
    u = np.sin(t)
    # int (1 + 4) dt + int sin^2 dt = 5 * 2 pi + pi (trapezoidal error ~ h^2, tiny)
    assert analysis.h2_cost(x, u, t) == pytest.approx(11 * np.pi, rel=1e-9)
    # Weights: S1 = diag(3, 0), S2 = 10 -> 3 * 2 pi + 10 pi
    assert analysis.h2_cost(x, u, t, S1=[3.0, 0.0], S2=[[10.0]]) == pytest.approx(
        16 * np.pi, rel=1e-9)
    with pytest.raises(ShapeError):
        analysis.h2_cost(x, u, t, S1=np.eye(3))
    with pytest.raises(ParameterError):
        analysis.h2_cost(x, u)


# ---------------------------------------------------------------- reductions

PEAKS = {"drift": [0.02, 0.01, 0.005], "q": [0.02, 0.03, 0.035], "qd": [0.2, 0.3, 0.35],
         "acc": [3.0, 4.0, 5.0]}


def test_reductions_analytic():
    same = analysis.reductions(PEAKS, PEAKS)
    assert all(np.array_equal(v, np.zeros(3)) for v in same.vs_uncontrolled.values())
    assert same.vs_passive is None
    half = {k: np.asarray(v) / 2 for k, v in PEAKS.items()}
    quarter = {k: np.asarray(v) / 4 for k, v in PEAKS.items()}
    red = analysis.reductions(quarter, PEAKS, passive=half)
    for q in analysis.QUANTITIES:
        assert red.vs_uncontrolled[q] == pytest.approx(np.full(3, 75.0), abs=1e-12)
        assert red.vs_passive[q] == pytest.approx(np.full(3, 50.0), abs=1e-12)
    rows = red.rows()
    assert len(rows) == 4 * 3 and rows[0]["floor"] == 1
    assert red.markdown().count("\n") == 1 + 12
    # A larger peak is a negative reduction.
    assert analysis.reduction_percent([3.0], [2.0]).tolist() == [-50.0]


def test_reductions_bad_input():
    zero = dict(PEAKS, acc=[0.0, 1.0, 1.0])
    with pytest.raises(ParameterError):
        analysis.reductions(PEAKS, zero)
    with pytest.raises(ShapeError):
        analysis.reductions(PEAKS, dict(PEAKS, q=[1.0, 2.0]))
    with pytest.raises(ParameterError):
        analysis.reductions(PEAKS, {"drift": [1.0]})


# ---------------------------------------------------------------- real runs

@pytest.fixture(scope="module")
def el_centro():
    return records.bundled("el-centro").scaled(0.4)


@pytest.fixture(scope="module")
def runs(el_centro):
    b, d = structures.presets.three_story(), [presets.rd1005()]
    return {c: simulate(b, d, c, el_centro, **RTHT)
            for c in ("uncontrolled", "passive-off", "passive-on")}


def test_passive_reductions(runs):
    unc = runs["uncontrolled"]
    off = analysis.reductions(runs["passive-off"], unc)
    on = analysis.reductions(runs["passive-on"], unc, passive=runs["passive-off"])
    assert on.vs_uncontrolled["drift"][0] > off.vs_uncontrolled["drift"][0] > 0
    assert on.vs_passive["drift"][0] > 0
    # Consistent with J3 of the runs (peak first-floor drift).
    j3u, j3 = unc.indices["J3"], runs["passive-on"].indices["J3"]
    assert on.vs_uncontrolled["drift"][0] == pytest.approx(100 * (1 - j3 / j3u), rel=1e-12)
    # Bundled El Centro x 0.4: 5.03 cm -> 0.61 cm, an 88 % reduction.
    assert on.vs_uncontrolled["drift"][0] == pytest.approx(88.0, abs=0.5)


def test_uncontrolled_acceleration_psd_peaks_at_first_mode(runs):
    b = structures.presets.three_story()
    f1 = np.sqrt(np.min(np.linalg.eigvals(np.linalg.solve(b.M, b.K)).real)) / (2 * np.pi)
    assert f1 == pytest.approx(1.094, abs=1e-3)  # SPEC-NOTES 1
    f, P = analysis.output_psd(runs["uncontrolled"], "acc", 0)
    df = f[1] - f[0]
    assert df == pytest.approx(2000.0 / 16384)  # dt = 5e-4 s, nperseg 16384: 0.122 Hz
    assert abs(f[np.argmax(P)] - f1) <= df / 2
    # Units (m/s^2)^2/Hz: with one boxcar segment (a periodogram) Parseval makes the
    # density sum to the variance exactly. (Welch's default segments weight the
    # non-stationary record unevenly, so there the integral is only near the variance.)
    a = runs["uncontrolled"].acc[:, 0]
    f, P = analysis.output_psd(runs["uncontrolled"], "acc", 0, nperseg=a.size, window="boxcar")
    assert np.sum(P) * (f[1] - f[0]) == pytest.approx(np.var(a), rel=1e-9)
    with pytest.raises(ParameterError):
        analysis.output_psd(runs["uncontrolled"], "jerk")
    with pytest.raises(ParameterError):
        analysis.output_psd(runs["uncontrolled"], "acc", 3)


def test_hinf_and_h2_of_runs(runs, el_centro):
    w = {c: np.interp(r.t, el_centro.t, el_centro.acc) for c, r in runs.items()}
    hinf = {c: analysis.hinf_index(analysis.controlled_output(r), w[c], r.t)
            for c, r in runs.items()}
    # Order of Table 7.1 (uncontrolled largest); uncontrolled magnitude 94.7 (seed: 207).
    assert hinf["uncontrolled"] > hinf["passive-off"] > hinf["passive-on"]
    assert hinf["uncontrolled"] == pytest.approx(94.71, abs=0.01)
    # The uncontrolled building is linear: the index does not depend on the scale.
    b, d = structures.presets.three_story(), [presets.rd1005()]
    r2 = simulate(b, d, "uncontrolled", el_centro.scaled(2.0), **RTHT)
    w2 = np.interp(r2.t, el_centro.t, 2.0 * el_centro.acc)
    assert analysis.hinf_index(analysis.controlled_output(r2), w2, r2.t) == pytest.approx(
        hinf["uncontrolled"], rel=1e-9)
    h2 = {c: analysis.h2_cost(r) for c, r in runs.items()}
    assert h2["passive-on"] > h2["passive-off"] > h2["uncontrolled"] > 0
    off = runs["passive-off"]
    manual = np.trapezoid(np.sum(off.q ** 2, 1) + np.sum(off.qd ** 2, 1)
                          + np.sum(off.force ** 2, 1), off.t)
    assert h2["passive-off"] == pytest.approx(manual, rel=1e-12)
    assert 1e8 < h2["passive-off"] < 1e9  # the order of Table 7.2


def test_indices_table(runs):
    table = analysis.indices_table(runs)
    assert [r["name"] for r in table] == list(runs)
    for row, r in zip(table, runs.values()):
        assert all(row[j] == r.indices[j] for j in analysis.INDICES)
    md = table.markdown()
    assert md.splitlines()[0].startswith("| controller | J1 | J2 | J3 (cm)")
    assert len(md.splitlines()) == 2 + 3
    assert str(table) == md and len(table.text().splitlines()) == 5
    assert table.text().splitlines()[-1] == analysis.indices_table.__globals__["NOTE"]
    with pytest.raises(ParameterError):
        analysis.indices_table({})
