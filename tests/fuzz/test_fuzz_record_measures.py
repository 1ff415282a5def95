"""Fuzz what is computed from records: response spectra, intensity measures (PGA, PGV,
PGD, Arias, Husid, significant duration, CAV), scaling to a spectral ordinate or a
target spectrum (ASCE 7), and record sets / folders."""

from __future__ import annotations

import numpy as np
from fuzzkit import JUNK, arrays, assert_finite, clean, fuzz, numbers
from hypothesis import strategies as st

from mrctl import records
from mrctl.records import Record

REC = Record(np.sin(np.linspace(0, 20, 400)) * 0.3, dt=0.01, units="g", name="fuzz")
RECORDS = st.one_of(st.just(REC), arrays(n=60), JUNK)
STEPS = st.one_of(st.none(), numbers(1e-4, 1.0))
PERIODS = st.one_of(numbers(0.01, 5.0), arrays(n=4, good=lambda rng, n: rng.uniform(0.05, 3, n)))


@fuzz(record=RECORDS, dt=STEPS, periods=PERIODS, damping=numbers(0, 0.5))
def test_response_spectrum(record, dt, periods, damping):
    kw = {} if dt is None else {"dt": dt}
    s = clean(records.response_spectrum, record, periods, damping, **kw)
    if s is not None:
        assert_finite(np.asarray(s.psa), "psa")


@fuzz(record=RECORDS, dt=STEPS, lower=numbers(0, 1), upper=numbers(0, 1))
def test_intensity_measures(record, dt, lower, upper):
    kw = {} if dt is None else {"dt": dt}
    for f in (records.pga, records.pgv, records.pgd, records.arias_intensity, records.cav,
              records.husid):
        r = clean(f, record, **kw)
        if r is not None:
            assert_finite(r, f.__name__)
    r = clean(records.significant_duration, record, lower, upper, **kw)
    if r is not None:
        assert_finite(r, "significant_duration")


@fuzz(period=numbers(0.01, 5), target=numbers(0.01, 10), sds=numbers(0, 3),
      sd1=numbers(0, 3), tl=numbers(0, 20), which=st.sampled_from(["sa", "spectrum"]),
      recs=st.one_of(st.just([REC]), st.just(REC), st.just([]), JUNK), cost=2)
def test_scaling(period, target, sds, sd1, tl, which, recs):
    if which == "sa":
        r = clean(records.scale_to_sa, recs, period, target)
    else:
        spec = clean(records.asce7_spectrum, sds, sd1, tl)
        if spec is None:
            return
        r = clean(records.scale_to_spectrum, recs, spec, (0.2 * period, 1.5 * period)
                  if isinstance(period, float) else period, n_periods=8)
    if r is not None:
        assert_finite(r.factors, "factors")


@fuzz(name=st.one_of(st.sampled_from(["far-field", "near-field", "x", "", "/", "/dev/null"]),
                     JUNK),
      pattern=st.one_of(st.sampled_from(["*.AT2", "*", "", "[", "**"]), JUNK))
def test_record_sets_and_folders(tmp_path_factory, name, pattern):
    if isinstance(name, str) and name in ("far-field", "near-field"):
        s = clean(records.record_set, name)
        assert s is not None and len(s) > 0
        return
    clean(records.record_set, name)
    d = tmp_path_factory.mktemp("folder")
    (d / "a.AT2").write_text("junk\n")
    clean(records.load_folder, d, pattern)
    clean(records.load_folder, d, "*.AT2", metadata=name)
