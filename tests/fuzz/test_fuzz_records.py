"""Fuzz the records: `Record` and its methods, the generators, the envelopes, `load` on
generated files (text, CSV, AT2, binary), `bundled`, `canonical_units`."""

from __future__ import annotations

import numpy as np
from fuzzkit import JUNK, arrays, assert_finite, clean, fuzz, numbers
from hypothesis import strategies as st

from mrctl import limits, records
from mrctl.records import Record, envelopes

UNITS = st.one_of(st.sampled_from(["g", "m/s2", "cm/s2", "gal", "m/s^2", "G", "furlong", ""]),
                  JUNK)
METHODS = st.one_of(st.sampled_from(["linear", "bandlimited", "cubic"]), JUNK)
#: Small limits while fuzzing: the limits are what is tested, not the machine's memory.
SMALL = dict(max_samples=200_000, max_file_bytes=1 << 20)


def _steps(rng, n):
    return np.arange(n) * 0.01


@fuzz(data=st.data())
def test_record_and_methods(data):
    n = data.draw(st.integers(0, 40), label="n")
    acc = data.draw(arrays(n), label="acc")
    kw = {"units": data.draw(UNITS, label="units")}
    if data.draw(st.booleans()):
        kw["dt"] = data.draw(numbers(-1.0, 1.0), label="dt")
    else:
        kw["t"] = data.draw(arrays(n, _steps), label="t")
    with limits.override(**SMALL):
        rec = clean(Record, acc, **kw)
        if rec is None:
            return
        assert_finite(rec)
        for method, arg in (("scaled", numbers(-10, 10)), ("time_scaled", numbers(-10, 10)),
                            ("in_units", UNITS)):
            assert_finite(clean(getattr(rec, method), data.draw(arg, label=method)), method)
        assert_finite(clean(rec.resampled, data.draw(numbers(1e-9, 1.0), label="resample dt"),
                            data.draw(METHODS, label="method")), "resampled")
        assert_finite(clean(rec.ground_motion, data.draw(st.one_of(st.integers(-1, 6), JUNK)),
                            data.draw(st.one_of(st.booleans(), JUNK))), "ground_motion")


@fuzz(data=st.data())
def test_generators(data):
    d = lambda label, lo=-10.0, hi=100.0: data.draw(numbers(lo, hi), label=label)  # noqa: E731
    seed = data.draw(st.one_of(st.integers(0, 10), JUNK), label="seed")
    with limits.override(**SMALL):
        calls = [
            lambda: records.sine(d("frequency"), d("amplitude"), d("duration", -1, 50),
                                 d("dt", -1e-3, 0.1), d("phase")),
            lambda: records.chirp(d("f0"), d("f1"), d("duration", -1, 50), d("dt", -1e-3, 0.1),
                                  d("amplitude")),
            lambda: records.stepped_sine(data.draw(st.one_of(
                st.lists(numbers(-1, 10), max_size=3), JUNK), label="frequencies"),
                data.draw(st.one_of(numbers(-1, 20), st.lists(numbers(-1, 20), max_size=3)),
                          label="durations"), d("dt", -1e-3, 0.1), d("amplitude")),
            lambda: records.white_noise(d("duration", -1, 50), d("dt", -1e-3, 0.1), seed=seed,
                                        band=data.draw(st.one_of(
                                            st.tuples(numbers(-1, 50), st.one_of(
                                                st.none(), numbers(-1, 100))), JUNK),
                                            label="band"), rms=d("rms")),
            lambda: records.kanai_tajimi(d("duration", -1, 50), d("dt", -1e-3, 0.1),
                                         S0=d("S0"), omega_g=d("omega_g"),
                                         zeta_g=d("zeta_g", -1, 2), seed=seed),
            lambda: records.kanai_tajimi_psd(data.draw(arrays(), label="omega"), S0=d("S0"),
                                             omega_g=d("omega_g"), zeta_g=d("zeta_g", -1, 2)),
            lambda: envelopes.jennings(data.draw(arrays(), label="t"), d("t1"), d("t2"), d("c")),
            lambda: envelopes.saragoni_hart(data.draw(arrays(), label="t"), d("t_eta"),
                                            d("eps", -1, 2), d("eta", -1, 2)),
        ]
        call = data.draw(st.sampled_from(range(len(calls))), label="generator")
        assert_finite(clean(calls[call]))


LINES = st.sampled_from([
    "0.0", "1.5, -2.0", "0.01 0.3", "  .1000000E+00  -.2000000E+00   .0000000E+00",
    "-.1234E-02-.5678E-02", "nan", "inf", "1e400", "t,acc (g)", "time (s);a [gal]",
    "# comment", "% comment", "", "   ", "root:x:0:0:root:/root:/bin/bash", "1.2.3",
    "PEER NGA STRONG MOTION DATABASE RECORD", "ACCELERATION TIME SERIES IN UNITS OF G",
    "VELOCITY TIME SERIES IN UNITS OF CM/SEC", "NPTS=    3, DT=   .0100 SEC,",
    "NPTS= 100000000000, DT= .01 SEC", "NPTS= 2, DT= 0 SEC", "NPTS= 2, DT= -1",
    "    4    0.01000    NPTS, DT", "1D-3 2d-3", "0x10", "\u00e9\u00e8", "1,2,3", "1;2",
])


@st.composite
def record_files(draw):
    kind = draw(st.sampled_from(["lines", "lines", "at2", "bytes"]))
    if kind == "bytes":
        return draw(st.binary(max_size=200))
    lines = draw(st.lists(LINES, max_size=25))
    if kind == "at2":
        n = draw(st.integers(0, 12))
        vals = draw(st.lists(st.floats(-1, 1), min_size=n, max_size=n))
        npts = draw(st.sampled_from([n, max(n - 1, 0), n + 1, 10**12]))
        lines = ["PEER STRONG MOTION RECORD", "Toy, 1/1/2000, Somewhere, 0",
                 draw(st.sampled_from(["ACCELERATION TIME SERIES IN UNITS OF G",
                                       "ACCELERATION IN UNITS OF CM/SEC/SEC",
                                       "UNITS OF FURLONG", "ACCELERATION"])),
                 f"NPTS= {npts}, DT= {draw(st.sampled_from(['.01', '0', '-1', 'nan']))} SEC",
                 *["".join(f"{v:15.7E}" for v in vals[i:i + 5]) for i in range(0, n, 5)],
                 *lines[:3]]
    sep = draw(st.sampled_from(["\n", "\r\n", "\r"]))
    return sep.join(lines).encode(draw(st.sampled_from(["utf-8", "latin-1", "utf-16"])),
                                  errors="replace")


@fuzz(content=record_files(), data=st.data())
def test_load_generated_files(tmp_path_factory, content, data):
    p = tmp_path_factory.mktemp("rec") / data.draw(st.sampled_from(["a.txt", "a.AT2", "a.csv"]))
    p.write_bytes(content)
    kw = {}
    for key, strat in (("units", UNITS), ("dt", numbers(-1, 1)),
                       ("column", st.one_of(st.integers(-1, 3), st.text(max_size=5), JUNK)),
                       ("time_column", st.one_of(st.booleans(), JUNK)),
                       ("format", st.one_of(st.sampled_from(["auto", "at2", "text", "csv"]),
                                            JUNK))):
        if data.draw(st.booleans()):
            kw[key] = data.draw(strat, label=key)
    with limits.override(**SMALL):
        rec = clean(records.load, p, **kw)
    assert_finite(rec)
    if rec is None:  # the error must not quote a line that is not numbers
        try:
            records.load(p, **kw)
        except Exception as exc:  # noqa: BLE001
            assert "root:x" not in str(exc)


@fuzz(name=st.one_of(st.sampled_from(["el-centro", "Loma Prieta", "northridge-syl032", "x"]),
                     JUNK))
def test_bundled_and_units(name):
    assert_finite(clean(records.bundled, name))
    clean(records.canonical_units, name)
