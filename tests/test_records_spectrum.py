"""Response spectra and intensity measures (issue 14): the Nigam-Jennings recurrence
against an independent expm reference, closed forms, and eqsig; bad input."""

from __future__ import annotations

import numpy as np
import pytest
from reference import sdof_spectrum as ref

from mrctl import records
from mrctl.exceptions import NonFiniteError, ParameterError, ShapeError, TimeVectorError
from mrctl.records import intensity, spectrum

G0 = records.G0


@pytest.fixture(scope="module")
def far_field():
    return records.record_set("far-field")


@pytest.mark.parametrize("zeta", [0.0, 0.02, 0.05, 0.2, 0.7])
def test_recurrence_matches_expm_reference(zeta):
    rec = records.bundled("el-centro")
    periods = np.array([0.03, 0.1, 0.5, 1.0, 3.0, 10.0])
    s = records.response_spectrum(rec, periods, zeta)
    sd, sv, sa, psa = ref.spectrum(rec.acc, rec.dt, periods, zeta)
    np.testing.assert_allclose(s.sd, sd, rtol=1e-9)
    np.testing.assert_allclose(s.sv, sv, rtol=1e-9)
    np.testing.assert_allclose(s.sa, sa, rtol=1e-9)
    np.testing.assert_allclose(s.psa, psa, rtol=1e-9)
    np.testing.assert_allclose(s.psv, s.sd * 2 * np.pi / periods, rtol=1e-15)


def test_undamped_step_closed_form():
    # u'' + w^2 u = -a0 from rest: u = -(a0/w^2)(1 - cos w t), peak 2 a0 / w^2 at t = T/2
    T, dt, a0 = 1.0, 1e-3, 2.0
    acc = np.full(2001, a0)
    u, v = spectrum.sdof_response(acc, dt, np.array([T]), 0.0)
    t = dt * np.arange(acc.size)
    w = 2 * np.pi / T
    np.testing.assert_allclose(u[0], -(a0 / w**2) * (1 - np.cos(w * t)), rtol=0,
                               atol=1e-11 * a0 / w**2)
    np.testing.assert_allclose(v[0], -(a0 / w) * np.sin(w * t), rtol=0, atol=1e-11 * a0 / w)
    s = records.response_spectrum(acc, T, 0.0, dt=dt)
    assert s.sd[0] == pytest.approx(2 * a0 / w**2, rel=1e-12)
    assert s.psa[0] == pytest.approx(2 * a0, rel=1e-12)


def test_damped_ramp_closed_form():
    # a_g = c t (exactly piecewise linear): u = u_p + u_h, u_p = -(c/w^2)(t - 2 z/w)
    T, z, c, dt = 0.7, 0.05, 3.0, 0.01
    t = dt * np.arange(1500)
    w = 2 * np.pi / T
    wd = w * np.sqrt(1 - z * z)
    A = -2 * z * c / w**3                       # u_h(0) = -u_p(0)
    B = (c / w**2 + z * w * A) / wd             # u_h'(0) = -u_p'(0) = c / w^2
    exact = -(c / w**2) * (t - 2 * z / w) + np.exp(-z * w * t) * (A * np.cos(wd * t)
                                                                   + B * np.sin(wd * t))
    u, _ = spectrum.sdof_response(c * t, dt, np.array([T]), z)
    np.testing.assert_allclose(u[0], exact, rtol=0, atol=1e-12 * np.max(np.abs(exact)))


def test_resonant_sine_converges_to_closed_form():
    # undamped at resonance: u'' + w^2 u = -A sin(w t): u = -A/(2 w^2) (sin w t - w t cos w t)
    T, amp = 0.5, 1.0
    w = 2 * np.pi / T
    for dt, tol in ((2e-3, 2e-4), (5e-4, 2e-5)):
        t = np.arange(0, 5.0 + dt / 2, dt)
        u, _ = spectrum.sdof_response(amp * np.sin(w * t), dt, np.array([T]), 0.0)
        exact = -amp / (2 * w**2) * (np.sin(w * t) - w * t * np.cos(w * t))
        assert np.max(np.abs(u[0] - exact)) / np.max(np.abs(exact)) < tol


def test_against_eqsig(far_field):
    eqsig = pytest.importorskip("eqsig")
    from eqsig import sdof

    periods = np.geomspace(0.05, 5.0, 25)
    for rec in far_field.records[:6]:
        s = records.response_spectrum(rec, periods, 0.05)
        sd, psv, psa = sdof.pseudo_response_spectra(rec.acc, rec.dt, periods, 0.05)
        np.testing.assert_allclose(s.sd, sd, rtol=1e-6)
        np.testing.assert_allclose(s.psv, psv, rtol=1e-6)
        long = periods >= 6 * rec.dt        # eqsig puts the PGA below 6 dt
        np.testing.assert_allclose(s.psa[long], psa[long], rtol=1e-6)
    assert eqsig is not None


def test_intensity_measures_against_eqsig(far_field):
    eqsig = pytest.importorskip("eqsig")
    from eqsig import im

    for rec in far_field.records[:4]:
        sig = eqsig.AccSignal(rec.acc, rec.dt)
        assert records.pga(rec) == pytest.approx(sig.pga, rel=1e-15)
        assert records.pgv(rec) == pytest.approx(sig.pgv, rel=1e-12)   # trapezoid is exact
        # Arias, CAV, PGD: exact integrals of the linear interpolant; eqsig's trapezoid
        # rule converges to them on the same interpolant resampled 16 times finer (and
        # ours does not change under that resampling).
        fine = rec.resampled(rec.dt / 16)
        fsig = eqsig.AccSignal(fine.acc, fine.dt)
        ia = records.arias_intensity(rec)
        assert records.arias_intensity(fine) == pytest.approx(ia, rel=1e-11)
        # eqsig takes g = 9.81 m/s^2 in pi / (2 g); mrctl g_0 = 9.80665
        assert im.calc_arias_intensity(fsig)[-1] * 9.81 / G0 == pytest.approx(ia, rel=2e-4)
        cav = records.cav(rec)
        assert records.cav(fine) == pytest.approx(cav, rel=1e-11)
        assert im.calc_cav(fsig)[-1] == pytest.approx(cav, rel=2e-4)
        assert fsig.pgd == pytest.approx(records.pgd(rec), rel=2e-4)
        for lo, hi in ((0.05, 0.95), (0.05, 0.75)):
            d = records.significant_duration(rec, lo, hi)
            theirs = im.calc_sig_dur_vals(rec.acc, rec.dt, lo, hi)
            assert abs(d - theirs) <= 2 * rec.dt


def test_intensity_closed_forms():
    dt = 1e-3
    t = np.arange(0, 10.0 + dt / 2, dt)
    a = 2.0 * np.sin(2 * np.pi * t)                 # 10 cycles, amplitude 2 m/s^2, 1 Hz
    # Arias: pi/(2g) * A^2 * T/2; the linear interpolant's integral differs by O(dt^2)
    assert records.arias_intensity(a, dt=dt) == pytest.approx(np.pi / (2 * G0) * 4 * 5,
                                                              rel=1e-5)
    assert records.cav(a, dt=dt) == pytest.approx(10 * 2 * 2 / np.pi, rel=1e-5)
    # v = A/w (1 - cos w t): PGV = 2A/w
    assert records.pgv(a, dt=dt) == pytest.approx(2 * 2.0 / (2 * np.pi), rel=1e-5)
    # constant: Husid linear in t, 5-95 % duration = 0.9 T exactly
    assert records.significant_duration(np.ones(1001), dt=0.01) == pytest.approx(9.0,
                                                                                rel=1e-12)
    assert records.significant_duration(np.ones(1001), 0.05, 0.75, dt=0.01) == \
        pytest.approx(7.0, rel=1e-12)
    assert intensity.cav([1.0, -1.0, 1.0], dt=2.0) == pytest.approx(2.0)


def test_scale_to_sa_and_spectrum(far_field):
    recs = far_field.records[:8]
    T1, target = 1.2, 0.4 * G0
    s = records.scale_to_sa(recs, T1, target)
    got = [records.response_spectrum(r, T1).psa[0] for r in s.records]
    np.testing.assert_allclose(got, target, rtol=1e-12)
    np.testing.assert_allclose([r.pga / o.pga for r, o in zip(s.records, recs)], s.factors,
                               rtol=1e-12)
    sa = records.asce7_spectrum(sds=1.0 * G0, sd1=0.6 * G0)
    for method in ("log", "linear"):
        m = records.scale_to_spectrum(recs, sa, (0.2 * T1, 2.0 * T1), method=method)
        assert np.all(m.mean_psa >= 0.9 * m.target * (1 - 1e-12))
        assert m.suite_factor >= 1.0
        # the individual fit: the scaled spectrum solves its least-squares problem
        S = np.array([records.response_spectrum(r, m.periods).psa for r in recs])
        f = m.factors / m.suite_factor
        if method == "log":
            np.testing.assert_allclose(np.mean(np.log(m.target) - np.log(S * f[:, None]),
                                               axis=1), 0, atol=1e-12)
        else:
            np.testing.assert_allclose(np.sum((S * f[:, None] - m.target) * S, axis=1), 0,
                                       atol=1e-9 * np.max(m.target) ** 2)
    # a record scaled to a target it already matches keeps factor 1
    one = records.scale_to_spectrum([recs[0]], (m.periods, S[0]), (m.periods[0],
                                                                     m.periods[-1]),
                                    suite=False)
    assert one.factors[0] == pytest.approx(1.0, rel=1e-9)


def test_bad_input():
    rec = records.bundled("el-centro")
    with pytest.raises(ShapeError, match="record"):
        records.response_spectrum([], 1.0, dt=0.01)
    with pytest.raises(ShapeError, match="record"):
        records.response_spectrum([0.1], 1.0, dt=0.01)
    with pytest.raises(TimeVectorError, match="uniform"):
        records.response_spectrum([0.0, 0.1, 0.2, 0.1], 1.0, t=[0.0, 0.01, 0.03, 0.04])
    with pytest.raises(TimeVectorError, match="increase"):
        records.response_spectrum([0.0, 0.1, 0.2], 1.0, t=[0.0, 0.01, 0.01])
    for p in (0.0, -1.0, np.nan, [0.5, 0.0]):
        with pytest.raises(ParameterError, match="period"):
            records.response_spectrum(rec, p)
    for z in (-0.01, 1.0, 1.5, np.nan, True):
        with pytest.raises(ParameterError, match="damping"):
            records.response_spectrum(rec, 1.0, z)
    with pytest.raises(NonFiniteError):
        records.response_spectrum([0.0, np.nan, 0.0], 1.0, dt=0.01)
    with pytest.raises(ParameterError, match="dt"):
        records.pga([0.0, 1.0])
    with pytest.raises(ParameterError, match="dt"):
        records.pga(rec, dt=0.01)
    with pytest.raises(ParameterError, match="lower"):
        records.significant_duration(rec, 0.95, 0.05)
    with pytest.raises(ParameterError, match="zeros"):
        records.significant_duration(np.zeros(10), dt=0.01)
    with pytest.raises(ParameterError, match="target"):
        records.scale_to_sa(rec, 1.0, -1.0)
    with pytest.raises(ParameterError, match="method"):
        records.scale_to_spectrum(rec, records.asce7_spectrum(1.0, 0.5), (0.2, 2.0),
                                  method="cubic")
    with pytest.raises(ParameterError, match="t_lower"):
        records.scale_to_spectrum(rec, records.asce7_spectrum(1.0, 0.5), (2.0, 0.2))


def test_fuzzed_input_gives_only_mrctl_errors():
    from hypothesis import given, settings
    from hypothesis import strategies as st

    from mrctl.exceptions import MrctlError

    junk = st.one_of(st.none(), st.booleans(), st.text(max_size=3),
                     st.floats(allow_nan=True, allow_infinity=True),
                     st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=6),
                     st.lists(st.lists(st.floats(-1, 1), min_size=2, max_size=2),
                              max_size=3))

    @settings(max_examples=60, deadline=None, derandomize=True)
    @given(rec=junk, periods=junk, damping=junk, dt=junk)
    def run(rec, periods, damping, dt):
        calls = [lambda: records.response_spectrum(rec, periods, damping, dt=dt),
                 lambda: records.arias_intensity(rec, dt=dt),
                 lambda: records.significant_duration(rec, dt=dt),
                 lambda: records.cav(rec, dt=dt), lambda: records.pgd(rec, dt=dt)]
        for call in calls:
            try:
                call()
            except MrctlError:
                pass

    run()
