"""The reproduction report: each figure type renders with Agg to a non-empty PNG with
the expected axis labels; sections plug in through the registry; a section that
needs an unregistered controller or data that are not there says so, and computes once
it is there (Figs. 5.3-5.4 with and without Taft, Table 3.1 with and without the real
damper tests, Nichols charts, suspension responses)."""

import matplotlib

matplotlib.use("Agg")

from pathlib import Path

import numpy as np
import pytest
from conftest import data_root

from mrctl import report
from mrctl.cases import build, load_shipped
from mrctl.controllers import Passive, _registry
from mrctl.exceptions import DivergenceError, SimulationError
from mrctl.report import base_isolated, figures, registry, seed_values, table_3_1

PNG = b"\x89PNG\r\n\x1a\n"

#: The data folder of the real records and damper tests (not bundled), if present.
DATA = data_root()  # ../shared/data, or $MRCTL_DATA (tests/conftest.py)
HAVE_DATA = (DATA / "mr_damper" / "utfsm2022_sinusoidal").is_dir()

#: The record cells of the tables.
EC = "El Centro `el-centro-ns-nga` 180 (NS) x 0.4"
NR = "Northridge `northridge-syl032` SYL_032 x 0.4"


@pytest.fixture(scope="module")
def runs():
    out = {}
    for c in ("uncontrolled", "passive-off", "passive-on"):
        case = load_shipped(f"three-story-{c}-el-centro").replace("excitation", duration=5.0)
        out[c] = build(case).run()
    return out


@pytest.fixture
def baselines_only(monkeypatch):
    """The registry with the baselines only, whatever the other issues have registered."""
    keep = {k: v for k, v in _registry._FACTORIES.items()
            if k in ("uncontrolled", "passive-off", "passive-on")}
    monkeypatch.setattr(_registry, "_FACTORIES", keep)
    return keep


def labels(fig):
    return [(a.get_xlabel(), a.get_ylabel()) for a in fig.axes]


def check_png(fig, path):
    figures.save(fig, path, dpi=60)
    data = path.read_bytes()
    assert data[:8] == PNG and len(data) > 5000
    import matplotlib.image as mpimg
    img = mpimg.imread(path)
    # Not blank: many distinct colours (lines, text) on the white background.
    assert img.shape[0] > 120 and len(np.unique(img.reshape(-1, img.shape[-1]), axis=0)) > 20


def test_time_history_figure(runs, tmp_path):
    fig = figures.time_history(runs, "t")
    assert labels(fig) == [("", "1st-floor drift (cm)"), ("", "1st-floor abs. acc. (m/s2)"),
                           ("time t (s)", "damper force (N)")]
    line = fig.axes[0].lines[2]  # passive-on drift in cm
    np.testing.assert_allclose(line.get_ydata(), 100 * runs["passive-on"].drift[:, 0])
    check_png(fig, tmp_path / "th.png")


def test_report_figures_do_not_repeat_colours(runs):
    """Twelve runs in one figure: twelve colours (the default cycle repeats after 10)."""
    from matplotlib.colors import to_rgba

    many = {f"{k} #{i}": r for i in range(4) for k, r in runs.items()}
    fig = figures.time_history(many)
    assert len(fig.axes[0].lines) == 12
    assert len({to_rgba(ln.get_color()) for ln in fig.axes[0].lines}) == 12
    fig = figures.peak_per_floor(many)
    assert len({p.get_facecolor() for p in fig.axes[0].patches}) == 12
    figures._plt().close("all")


def test_hysteresis_figure(runs, tmp_path):
    damped = {k: runs[k] for k in ("passive-off", "passive-on")}
    fig = figures.hysteresis(damped, s_l=7.25)
    assert labels(fig) == [("damper displacement (mm)", "damper force (N)"),
                           ("damper velocity (mm/s)", "damper force (N)")]
    x = fig.axes[0].lines[1].get_xdata()
    np.testing.assert_allclose(x, 1e3 * runs["passive-on"].drift[:, 0] / 7.25)
    check_png(fig, tmp_path / "hy.png")


def test_peak_per_floor_figure(runs, tmp_path):
    fig = figures.peak_per_floor(runs)
    assert [x for x, _ in labels(fig)] == [
        "peak interstory drift (cm)", "peak relative displacement (cm)",
        "peak relative velocity (cm/s)", "peak absolute acceleration (m/s2)"]
    assert fig.axes[0].get_ylabel() == "floor"
    # The bars are the per-floor peaks (cm) of each run.
    widths = [p.get_width() for p in fig.axes[0].patches]
    np.testing.assert_allclose(widths[6:9], 100 * np.asarray(runs["passive-on"].peaks["drift"]))
    check_png(fig, tmp_path / "pk.png")


@pytest.mark.parametrize("output,ylabel", [("acc", "PSD of abs. acc. ((m/s2)^2/Hz)"),
                                           ("q", "PSD of rel. disp. (cm^2/Hz)")])
def test_psd_figures(runs, tmp_path, output, ylabel):
    fig = figures.psd_figure(runs, output)
    assert len(fig.axes) == 3
    assert fig.axes[-1].get_xlabel() == "frequency (Hz)"
    for i, a in enumerate(fig.axes):
        assert a.get_ylabel() == f"floor {i + 1}\n{ylabel}"
        assert a.get_yscale() == "log"
    check_png(fig, tmp_path / f"psd_{output}.png")


def test_result_plot_and_dataframe(runs, tmp_path):
    r = runs["passive-on"]
    ax = r.plot()
    assert ax[0].get_ylabel() == "1st-floor drift (cm)" and ax[1].get_xlabel() == "time t (s)"
    check_png(ax[0].figure, tmp_path / "plot.png")
    df = r.to_dataframe()
    assert len(df) == r.t.size and df.index.name == "t"
    np.testing.assert_array_equal(df["acc_3"].to_numpy(), r.acc[:, 2])
    np.testing.assert_array_equal(df["force_physical_1"].to_numpy(), r.force_physical[:, 0])
    assert df.attrs["units"]["acc"] == "m/s2"


def test_seed_values_transcribed():
    # Spot checks against the seed's text.
    assert seed_values.TABLE_5_2["El Centro", "Clipped BS."]["J6"] == 338.71
    assert seed_values.TABLE_6_2["Northridge", "Clipped QFT"]["J3"] == 6.27
    assert seed_values.TABLE_7_3["El Centro", "H2/Hinf (with MRD dyn.)"]["J1"] == 1.14
    assert seed_values.TABLE_7_1["Loma Prieta"] == (188.11, 103.88, 98.41)
    assert seed_values.TABLE_7_2["Northridge"] == (5.43e8, 2.78e8)
    assert seed_values.TABLE_6_1["Northridge"]["J4,2"] == 863.4917
    assert seed_values.TABLE_3_1["Neural Network"]["E_xdot"] == 0.2232
    ids = [s.id for s in report.sections()]
    for table in ("3.1", "5.2", "5.3", "peaks", "6.1", "6.2", "7.1", "7.2", "7.3", "fig", "qft",
                  "susp"):
        assert table in ids


def test_sections_report_what_they_need_and_the_seed_values(tmp_path, baselines_only):
    res = report.reproduce(tmp_path, only=["7.1"])
    md = (tmp_path / "report.md").read_text()
    assert res.status == {"7.1": "partial"}
    # The seed's printed value and ours, each labelled, with the convention-free ratio.
    assert f"| {EC} | Uncontrolled | seed (printed) | convention not stated | 207.15 | - | " \
           "1.00 |" in md
    assert f"| {EC} | Uncontrolled | as the seed | the building without the damper | 94.71 |" \
           in md
    assert f"| {EC} | H2/Hinf (with MRD dyn.) | seed (printed) | convention not stated | " \
           "120.14 | - | 1.72 |" in md
    assert "Not computed: the row 'H2/Hinf (with MRD dyn.)' (as the seed)" in md
    assert "needs controller `h2hinf-model`" in md.lower()
    assert "gamma = 131 satisfied" not in md
    html = (tmp_path / "report.html").read_text()
    assert html.startswith("<!DOCTYPE html>") and "<td>207.15</td>" in html
    # A table of contents, and the results before the list of runs.
    assert '<nav class="toc">' in html and 'href="#sec-7-1"' in html
    assert md.index("## Table 7.1") < md.index("## What ran")
    assert {r["controller"] for r in res.runs} == {"uncontrolled", "passive-off", "passive-on"}


def test_registered_controller_fills_its_rows(tmp_path, baselines_only):
    # A stand-in controller: the row is computed as soon as its name is registered.
    baselines_only["clipped-backstepping"] = \
        lambda structure, dampers, *, v_max=5.0, period=None: Passive(2.0)
    report.reproduce(tmp_path, only=["5.2"])
    md = (tmp_path / "report.md").read_text()
    assert f"| {EC} | Clipped BS. | as the seed | 5.42 with the clipped law 5.48 |" in md
    assert "Not computed: the row 'Clipped BS.'" not in md
    assert "Not computed: the row 'Mod. based BS.' (as the seed)" in md


def test_new_section_and_failure_are_reported(tmp_path, monkeypatch):
    monkeypatch.setattr(registry, "_SECTIONS", dict(registry._SECTIONS))

    @report.register("x.1", "Extra section", order=1)
    def _extra(ctx):
        return [report.Text("hello **there**"), report.Table(["a"], [["1"]])]

    @report.register("x.2", "Broken section", order=2)
    def _broken(ctx):
        raise SimulationError("diverged on purpose")

    res = report.reproduce(tmp_path, only=["x.1", "x.2"])
    assert res.status["x.1"] == "computed" and res.failed == ["x.2"]
    md = (tmp_path / "report.md").read_text()
    assert "## Extra section" in md and "hello **there**" in md
    assert "It failed: SimulationError: diverged on purpose." in md
    assert "<strong>there</strong>" in (tmp_path / "report.html").read_text()


def test_failing_controller_marks_its_rows(tmp_path, baselines_only):
    class Diverging:
        period = None

        @property
        def _law(self):
            raise DivergenceError("diverged on purpose", argument=None)

    baselines_only["qft-clipped"] = lambda structure, dampers, *, v_max=5.0, period=None: \
        Diverging()
    res = report.reproduce(tmp_path, only=["6.2"])
    md = (tmp_path / "report.md").read_text()
    assert res.status["6.2"] == "partial"
    assert f"| {NR} | Clipped QFT | as the seed | G1 (6.29), input x_r1 in m, force F_mr " \
           "with the clipped law 5.48 | failed |" in md
    assert "The run failed: DivergenceError: diverged on purpose." in md
    assert f"| {NR} | passive-on | not in the seed | baseline: 5 V | 0.50 |" in md


#: Every figure type of the issue and the test that renders it.
FIGURE_TESTS = {"time_history": "test_time_history_figure",
                "hysteresis": "test_hysteresis_figure",
                "peak_per_floor": "test_peak_per_floor_figure",
                "isolated_peaks": "test_isolated_peaks_figure",
                "psd_figure": "test_psd_figures",
                "nichols": "test_nichols_figure",
                "suspension_response": "test_suspension_figure"}


def test_every_figure_type_has_a_rendering_test():
    assert set(figures.__all__) - {"save"} == set(FIGURE_TESTS)
    for name in FIGURE_TESTS.values():
        assert callable(globals()[name])


def _fake_isolated():
    from mrctl.analysis.base_isolation import BaseIsolationResult

    n = 11
    floors = ("base", *(f"floor {i}" for i in range(1, n)))
    peaks = {c: {q: (k + 1) * np.linspace(0.1, 0.2, n) for q in ("abs_q", "abs_qd", "q", "qd")}
             for k, c in enumerate(("uncontrolled", "passive", "hybrid"))}
    zero = {q: np.zeros(n) for q in ("abs_q", "abs_qd", "q", "qd")}
    return BaseIsolationResult("test", floors, peaks, {"passive": zero, "hybrid": zero}, zero,
                               {}, 0.0)


def test_isolated_peaks_figure(tmp_path):
    res = _fake_isolated()
    fig = figures.isolated_peaks(res, "t")
    # Relative (the figures' captions) on top, absolute (the text) below.
    assert labels(fig) == [("peak relative displacement (cm)", "floor"),
                           ("peak relative velocity (cm/s)", ""),
                           ("peak absolute displacement (cm)", "floor"),
                           ("peak absolute velocity (cm/s)", "")]
    assert [t.get_text() for t in fig.axes[0].get_yticklabels()][:2] == ["base", "floor 1"]
    widths = [p.get_width() for p in fig.axes[2].patches]
    np.testing.assert_allclose(widths[22:33], 100 * res.peaks["hybrid"]["abs_q"])
    widths = [p.get_width() for p in fig.axes[0].patches]
    np.testing.assert_allclose(widths[22:33], 100 * res.peaks["hybrid"]["q"])
    check_png(fig, tmp_path / "iso.png")


def test_nichols_figure(tmp_path):
    from mrctl import qft
    from mrctl.qft import presets

    d = presets.design("three-story-g1")
    bl = [qft.combine([qft.bounds(t, spec=s) for s in d.specs])
          for t in qft.templates(d.plant, d.omegas)]
    fig = figures.nichols(bl, d.loop_controller, d.plant, "G1")
    assert labels(fig) == [("open-loop phase (deg)", "open-loop gain (dB)")]
    ax = fig.axes[0]
    # The loop's markers sit at L0 of the design frequencies, on the unwrapped curve.
    chk = qft.check_loop(d.loop_controller, bl)
    curve = next(ln for ln in ax.lines if ln.get_label() == "L0")
    dots = next(ln for ln in ax.lines if ln.get_marker() == "o")
    np.testing.assert_allclose(dots.get_ydata(), chk.gain_db, rtol=1e-9)
    np.testing.assert_allclose(np.mod(dots.get_xdata() - chk.phase_deg, 360.0) % 360.0, 0.0,
                               atol=1e-6)
    ph = curve.get_xdata()
    assert np.all(np.isfinite(ph)) and np.max(np.abs(np.diff(ph))) < 20.0  # unwrapped
    lo, hi = ax.get_xlim()
    assert lo <= ph.min() and ph.max() <= hi and (hi - lo) % 360.0 == 0.0
    # Every bound named in the legend is drawn (a line with finite points).
    named = {ln.get_label() for ln in ax.lines if ln.get_label().endswith("rad/s")}
    assert named == {f"{b.omega:.3g} rad/s" for b in bl}
    for ln in ax.lines:
        if ln.get_label().endswith("rad/s"):
            assert np.any(np.isfinite(ln.get_ydata()))
    check_png(fig, tmp_path / "nichols.png")


def test_nichols_samples_resonances_densely():
    """L0 is sampled within a fraction of the bandwidth of every light resonance."""
    from mrctl.qft import nichols, presets

    d = presets.design("three-story-g1")
    w = nichols.loop_frequencies(d.loop_controller, d.plant, 0.1, 500.0)
    num, den = d.plant.tf(dict(d.plant.nominal))
    for p in np.roots(den):
        wn, zeta = abs(p), -p.real / abs(p)
        if zeta < 0.05:
            near = w[np.abs(w - wn) < 3 * zeta * wn]
            assert near.size >= 20


def test_suspension_figure(tmp_path):
    from mrctl.suspension import SuspensionBackstepping, preset

    rig = preset()
    t = np.arange(0.0, 3.0, 1e-3)
    runs = {"a": {"0 A": rig.simulate_wheel(t, 2 * np.pi * 1.6, 0.0),
                  "BS": rig.simulate_wheel(t, 2 * np.pi * 1.6,
                                           controller=SuspensionBackstepping())},
            "b": {"0 A": rig.simulate_wheel(t, 2 * np.pi * 1.0, 0.0)}}
    a_eq = rig.equilibrium()[1]
    fig = figures.suspension_response(runs, a_eq, "t")
    assert labels(fig)[:2] == [("", "upper lever alpha_2 - alpha_2eq (deg)"),
                               ("", "upper lever alpha_2 - alpha_2eq (deg)")]
    assert labels(fig)[2:] == [("time t (s)", "damper current (A)")] * 2
    np.testing.assert_allclose(fig.axes[0].lines[1].get_ydata(),
                               np.degrees(runs["a"]["BS"]["alpha_2"] - a_eq))
    check_png(fig, tmp_path / "susp.png")


@pytest.fixture
def short_isolated(monkeypatch):
    """`base_isolated_cases` on the first 6 s of its record (the section's logic, fast)."""
    from mrctl.analysis import base_isolation
    from mrctl.records import Record

    full = base_isolation.base_isolated_cases

    def short(record, **kw):
        n = int(round(6.0 / record.dt)) + 1
        return full(Record(record.acc[:n], dt=record.dt, units="m/s2", name=record.name), **kw)

    monkeypatch.setattr(base_isolation, "base_isolated_cases", short)


def test_base_isolated_section_without_taft(tmp_path, monkeypatch, short_isolated):
    monkeypatch.delenv("MRCTL_DATA", raising=False)
    res = report.reproduce(tmp_path, only=["5.3"])
    md = (tmp_path / "report.md").read_text()
    assert res.status == {"5.3": "partial"}
    for q in ("printed", "physical"):
        assert f"figures/base_isolated_peaks_el_centro_q_{q}.png" in res.files
    assert "The seed gives no numeric values for Figs. 5.3-5.4" in md
    assert "Not computed: the Taft rows (Fig. 5.4).** The Taft record" in md
    assert "is not bundled (licence)" in md and "--data ../shared/data" in md
    assert "| floor | Unc. (cm) | Pas. (isolator) (cm) | Ad. BS (hybrid) (cm) |" in md
    assert "| floor 10 |" in md
    # Both readings of Q, side by side, relative and absolute.
    assert "el-centro-ns-nga, Q printed (as the seed): peak relative displacement" in md
    assert "el-centro-ns-nga, Q physical (not in the seed): peak absolute displacement" in md
    assert "| el-centro-ns-nga | printed (6e+06 N) | as the seed |" in md
    assert "| el-centro-ns-nga | physical (5.88e+07 N) | not in the seed |" in md
    assert {r["options"] for r in res.runs} == {"Q=printed", "Q=physical"}


def test_base_isolated_section_with_taft(tmp_path, short_isolated):
    taft = tmp_path / "data" / Path(*base_isolated.TAFT)
    taft.parent.mkdir(parents=True)
    # A stand-in Taft file (one column in g at 0.01 s): the section reads it when given.
    taft.write_text("\n".join(f"{0.05 * np.sin(2 * np.pi * k / 80):.6f}" for k in range(800)))
    res = report.reproduce(tmp_path / "out", only=["5.3"], data=tmp_path / "data")
    md = (tmp_path / "out" / "report.md").read_text()
    assert res.status == {"5.3": "computed"}
    assert "figures/base_isolated_peaks_taft_q_printed.png" in res.files
    assert "Taft was read from the data folder: `ground_motions/reference/" in md
    assert "taft-1952-s69e, Q printed (as the seed): peak absolute displacement per floor" in md


def test_both_q_readings_tell_the_two_stories():
    """docs/seed-readings.md #4: with Q = g sum m_i the isolator sticks most of the time
    and the MR damper changes little; with the printed sum m_i (read as N) it slides and
    the hybrid changes the passive response by more (first 15 s of El Centro)."""
    from mrctl import records
    from mrctl.analysis.base_isolation import base_isolated_cases
    from mrctl.records import Record

    rec = records.bundled("el-centro")
    n = int(round(15.0 / rec.dt)) + 1
    rec = Record(rec.acc[:n], dt=rec.dt, units="m/s2", name=rec.name)
    printed = base_isolated_cases(rec, Q="printed")
    physical = base_isolated_cases(rec, Q="physical",
                                   uncontrolled=printed.runs["uncontrolled"])
    assert printed.Q == 6e6 and physical.Q == pytest.approx(5.88399e7)
    # 0.78 against 0.35 on these 15 s (90 % against 59 % over the whole record).
    assert physical.stick_fraction > 0.7 and physical.stick_fraction > 2 * printed.stick_fraction
    # Hybrid against passive, peak relative displacement per floor: up to 8.3 % with the
    # printed Q, 2.8 % with the physical one.
    hp_print = np.max(np.abs(printed.hybrid_vs_passive["q"]))
    hp_phys = np.max(np.abs(physical.hybrid_vs_passive["q"]))
    assert hp_print > 2 * hp_phys and hp_print > 5.0
    # The reused uncontrolled run is the one the second call would have made.
    again = base_isolated_cases(rec, Q="physical")
    np.testing.assert_array_equal(again.peaks["uncontrolled"]["q"],
                                  physical.peaks["uncontrolled"]["q"])
    np.testing.assert_array_equal(again.peaks["hybrid"]["q"], physical.peaks["hybrid"]["q"])


def test_qft_section(tmp_path):
    res = report.reproduce(tmp_path, only=["qft"])
    md = (tmp_path / "report.md").read_text()
    assert res.status == {"qft": "computed"}
    assert {f"figures/nichols_{n}.png" for n in ("three_story_g1", "six_story_g1",
                                                  "six_story_g2")} <= set(res.files)
    # What each meets or fails (README `## QFT design`).
    assert "| 3-story G1 (6.29) | (no z_0) | met (worst/W 0.50) | met (worst/W 0.00) | " \
           "25/25 unstable | unstable (4 of 4 edges) |" in md
    # The |z_0| plant sets; the z_0 < 0 remark once; G1's miss as the seed's own.
    assert "| 6-story G2 (6.21) | \\|z_0\\| (z_0 > 0) | met" in md
    assert "| 6-story G1 (6.20) | \\|z_0\\| (z_0 > 0) | fails at 9.64, 10.81 Hz" in md
    assert "6-story G1 (6.20) 45 of 90 plants unstable" in md
    assert md.count("right-half-plane pole") == 1
    assert "misses W_s1 at 9.64 and 10.81 Hz on the |z_0| set: the seed's own design's" in md


def test_suspension_section(tmp_path):
    res = report.reproduce(tmp_path, only=["susp"])
    md = (tmp_path / "report.md").read_text()
    assert res.status == {"susp": "computed"} and "figures/suspension_responses.png" in res.files
    rows = [ln for ln in md.splitlines() if ln.startswith("| chirp") or
            ln.startswith("| resonance") or ln.startswith("| frequency step")]
    assert len(rows) == 3
    for ln in rows:
        cells = [c.strip() for c in ln.strip("|").split("|")]
        # tests/test_suspension_backstepping.py: 71-73 % peak reduction, force <= 100 N.
        assert float(cells[4]) > 60.0 and float(cells[7]) > 50.0 and float(cells[8]) <= 100.0
    assert len(res.runs) == 3 and all(r["steps"] == 40000 for r in res.runs)


def test_table_3_1_section(tmp_path, monkeypatch):
    monkeypatch.setattr(table_3_1, "_MODELS", {**table_3_1._MODELS,
                                               "Hyperbolic Tangent": ("gavin", dict(
                                                   starts=1, max_nfev=5))})
    res = report.reproduce(tmp_path, only=["3.1"], data=DATA if HAVE_DATA else None,
                           workers=1)
    md = (tmp_path / "report.md").read_text()
    row: dict[str, list[str]] = {}
    for ln in md.splitlines():  # the first table: the simulated data
        if ln.startswith("| B"):
            row.setdefault(ln.split("|")[1].strip(), [c.strip() for c in ln.strip("|").split("|")])
    # Bouc-Wen fitted to its own model's data: small; Bingham far from the loop (seed
    # 0.47 against the real damper).
    assert float(row["Bouc-Wen"][2]) < 0.02 and float(row["Bingham"][2]) > 0.2
    assert "| Neural Network | NARX 3.2.4" in md and "| 0.0188 |" in md
    assert "E_x (cm-s)" in md
    # A second run into the same folder reuses the fits (same numbers, marked cached).
    report.reproduce(tmp_path, only=["3.1"], data=DATA if HAVE_DATA else None, workers=1)
    md2 = (tmp_path / "report.md").read_text()
    strip = [ln.rsplit("|", 2)[0] for ln in md.splitlines() if ln.startswith("| B")]
    assert strip == [ln.rsplit("|", 2)[0] for ln in md2.splitlines() if ln.startswith("| B")]
    assert "(cached)" in md2
    if not HAVE_DATA:
        assert res.status == {"3.1": "partial"}
        assert "Not computed: the fits on a real damper test" in md
        assert "--data ../shared/data" in md
    else:
        assert res.status == {"3.1": "computed"}
        assert "On a real test: `mr_damper/utfsm2022_sinusoidal/5mm3Hz0x75A.txt`" in md
        real_rows = [ln for ln in md.splitlines() if ln.startswith("| B") and "status" in ln
                     and "start" not in ln]
        cells = {r.split("|")[1].strip(): [float(c) for c in r.split("|")[3:6]]
                 for r in real_rows}
        # 5 mm, 3 Hz, 0.75 A: the hysteretic model beats Bingham clearly.
        assert cells["Bouc-Wen"][0] < 0.1 and 0.15 < cells["Bingham"][0] < 0.3
        assert cells["Bouc-Wen"][0] < 0.5 * cells["Bingham"][0]
        # In cm-s (the seed's units) E_xdot is several times E_t, as the seed's 12-20;
        # in SI it would be below E_t (docs/seed-readings.md #22).
        for e_t, _e_x, e_xdot in cells.values():
            assert e_xdot / e_t > 5


def test_table_3_1_without_the_real_tests(tmp_path):
    assert table_3_1.utfsm_folder(None) is None
    assert table_3_1.utfsm_folder(tmp_path) is None
    (tmp_path / table_3_1.UTFSM).mkdir(parents=True)
    assert table_3_1.utfsm_folder(tmp_path) is None  # the folder without the test file
