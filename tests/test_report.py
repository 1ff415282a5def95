"""The reproduction report: each figure type renders with Agg to a non-empty PNG with
the expected axis labels; sections plug in through the registry; a section that
needs an unregistered controller or data that are not there says so, and computes once
it is there (Figs. 5.3-5.4 with and without Taft, Table 3.1 with and without the real
damper tests, Nichols charts, suspension responses)."""

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

from mrctl import report
from mrctl.cases import build, load_shipped
from mrctl.controllers import Passive
from mrctl.controllers import _registry
from mrctl.exceptions import DivergenceError, SimulationError
from mrctl.report import base_isolated, figures, registry, seed_values, table_3_1

PNG = b"\x89PNG\r\n\x1a\n"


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
    assert "| El Centro | 207.15 | 94.71 |" in md  # seed vs mrctl, uncontrolled Hinf index
    assert "Not computed: the column 'H2/Hinf (with MRD dyn.)'" in md
    assert "needs controller `h2hinf-model`" in md.lower()
    html = (tmp_path / "report.html").read_text()
    assert html.startswith("<!DOCTYPE html>") and "<td>207.15</td>" in html
    assert {r["controller"] for r in res.runs} == {"uncontrolled", "passive-off", "passive-on"}


def test_registered_controller_fills_its_rows(tmp_path, baselines_only):
    # A stand-in controller: the row is computed as soon as its name is registered.
    baselines_only["clipped-backstepping"] = \
        lambda structure, dampers, *, v_max=5.0, period=None: Passive(2.0)
    report.reproduce(tmp_path, only=["5.2"])
    md = (tmp_path / "report.md").read_text()
    assert "| El Centro | Clipped BS. | mrctl (clipped-backstepping) |" in md
    assert "Not computed: the rows 'Clipped BS.'" not in md
    assert "Not computed: the rows 'Mod. based BS.'" in md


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
    assert "| Northridge | Clipped QFT | mrctl (qft-clipped) | failed |" in md
    assert "The run failed: DivergenceError: diverged on purpose." in md
    assert "| Northridge | passive-on | mrctl (baseline, not in the seed) | 0.50 |" in md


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
    assert labels(fig) == [("peak absolute displacement (cm)", "floor"),
                           ("peak absolute velocity (cm/s)", "")]
    assert [t.get_text() for t in fig.axes[0].get_yticklabels()][:2] == ["base", "floor 1"]
    widths = [p.get_width() for p in fig.axes[0].patches]
    np.testing.assert_allclose(widths[22:33], 100 * res.peaks["hybrid"]["abs_q"])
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
    assert ax.get_xlim() == (-360.0, 0.0)
    # The loop's markers sit at L0 of the design frequencies.
    chk = qft.check_loop(d.loop_controller, bl)
    dots = ax.lines[-1]
    np.testing.assert_allclose(dots.get_ydata(), chk.gain_db, rtol=1e-9)
    check_png(fig, tmp_path / "nichols.png")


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
    monkeypatch.setattr(base_isolated, "_repo_root", lambda: tmp_path / "repo")
    assert base_isolated.taft_path() is None
    res = report.reproduce(tmp_path, only=["5.3"])
    md = (tmp_path / "report.md").read_text()
    assert res.status == {"5.3": "partial"}
    assert "figures/base_isolated_peaks_el_centro.png" in res.files
    assert "The seed gives no numeric values for Figs. 5.3-5.4" in md
    assert "Not computed: the Taft rows (Fig. 5.4).** The Taft record" in md
    assert "is not bundled (licence)" in md and "examples/base_isolated_figs53_54.py" in md
    assert "| floor | Unc. (cm) | Pas. (isolator) (cm) | Ad. BS (hybrid) (cm) |" in md
    assert "| floor 10 |" in md
    assert res.runs[0]["controller"] == "uncontrolled, passive-off, adaptive-backstepping"


def test_base_isolated_section_with_taft(tmp_path, monkeypatch, short_isolated):
    taft = tmp_path / "repo" / base_isolated.TAFT
    taft.parent.mkdir(parents=True)
    # A stand-in Taft file (one column in g at 0.01 s): the section reads it when present.
    taft.write_text("\n".join(f"{0.05 * np.sin(2 * np.pi * k / 80):.6f}" for k in range(800)))
    monkeypatch.setattr(base_isolated, "_repo_root", lambda: tmp_path / "repo")
    res = report.reproduce(tmp_path, only=["5.3"])
    md = (tmp_path / "report.md").read_text()
    assert res.status == {"5.3": "computed"}
    assert "figures/base_isolated_peaks_taft.png" in res.files
    assert "Taft was read from `../shared/data/ground_motions/reference/" in md
    assert "taft-1952-s69e: peak absolute displacement per floor" in md


def test_qft_section(tmp_path):
    res = report.reproduce(tmp_path, only=["qft"])
    md = (tmp_path / "report.md").read_text()
    assert res.status == {"qft": "computed"}
    assert {f"figures/nichols_{n}.png" for n in ("three_story_g1", "six_story_g1",
                                                  "six_story_g2")} <= set(res.files)
    # What each meets or fails (README `## QFT design`).
    assert "| 3-story G1 (6.29) | (no z_0) | met (worst/W 0.50) | met (worst/W 0.00) | " \
           "25/25 unstable |" in md
    assert "| 6-story G2 (6.21) | z_0 > 0 only | met" in md
    assert "| 6-story G1 (6.20) | z_0 > 0 only | fails at 9.64, 10.81 Hz" in md
    assert "45/90 unstable" in md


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
    real = table_3_1.utfsm_folder()
    monkeypatch.setattr(table_3_1, "_MODELS", {**table_3_1._MODELS,
                                               "Hyperbolic Tangent": ("gavin", dict(
                                                   starts=1, max_nfev=5))})
    if real is None:
        monkeypatch.setattr(table_3_1, "_repo_root", lambda: tmp_path / "repo")
    res = report.reproduce(tmp_path, only=["3.1"])
    md = (tmp_path / "report.md").read_text()
    row: dict[str, list[str]] = {}
    for ln in md.splitlines():  # the first table: the simulated data
        if ln.startswith("| B"):
            row.setdefault(ln.split("|")[1].strip(), [c.strip() for c in ln.strip("|").split("|")])
    # Bouc-Wen fitted to its own model's data: small; Bingham far from the loop (seed
    # 0.47 against the real damper).
    assert float(row["Bouc-Wen"][2]) < 0.02 and float(row["Bingham"][2]) > 0.2
    assert "| Neural Network | NARX 3.2.4" in md and "| 0.0188 |" in md
    if real is None:
        assert res.status == {"3.1": "partial"}
        assert "Not computed: the fits on a real damper test" in md
    else:
        assert res.status == {"3.1": "computed"}
        assert "On a real test: `../shared/data/mr_damper/utfsm2022_sinusoidal/" \
               "25mm0x5Hz1A.txt`" in md
        real_rows = [ln for ln in md.splitlines() if ln.startswith("| B") and "status" in ln
                     and "start" not in ln]
        e_t = {r.split("|")[1].strip(): float(r.split("|")[3]) for r in real_rows}
        # examples/identify_utfsm.py: Bouc-Wen 0.096 against Bingham 0.185 on this test.
        assert e_t["Bouc-Wen"] < 0.12 and 0.15 < e_t["Bingham"] < 0.22


def test_table_3_1_without_the_real_tests(tmp_path, monkeypatch):
    monkeypatch.setattr(table_3_1, "_repo_root", lambda: tmp_path / "repo")
    assert table_3_1.utfsm_folder() is None
    (tmp_path / "repo" / table_3_1.UTFSM).mkdir(parents=True)
    assert table_3_1.utfsm_folder() is None  # the folder without the test file
