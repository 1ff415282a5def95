"""Result figures with Agg: the hysteresis loop, small multiples, distinct colours."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from mrctl import records, simulate, structures  # noqa: E402
from mrctl.closed_loop.plot import colors, compare, elongation, hysteresis  # noqa: E402
from mrctl.dampers import presets  # noqa: E402
from mrctl.exceptions import ParameterError, SettingError  # noqa: E402

S_L, S_F = 7.25, 60.0  # 4.3.4


@pytest.fixture(scope="module")
def runs():
    rec = records.bundled("el-centro").scaled(0.4)
    ex = (rec.t[:400], rec.acc[:400])
    b = structures.presets.three_story()
    return {c: simulate(b, [presets.rd1005()], c, ex, s_l=S_L, s_f=S_F, decimate=5)
            for c in ("passive-off", "passive-on", "uncontrolled")}


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def _line_colors(ax):
    return [tuple(matplotlib.colors.to_rgba(ln.get_color())) for ln in ax.get_lines()]


@pytest.mark.parametrize("n", [1, 3, 10, 11, 20, 27])
def test_colors_do_not_repeat(n):
    c = colors(n)
    assert len(c) == n and len(set(c)) == n
    assert all(len(x) == 4 for x in c)
    with pytest.raises(ParameterError):
        colors(-1)


def test_plot_with_hysteresis_loop(runs):
    r = runs["passive-on"]
    ax = r.plot(hysteresis=True, structure=structures.presets.three_story(), s_l=S_L)
    assert len(ax) == 3
    assert ax[0].get_ylabel() == "1st-floor drift (cm)"
    assert ax[1].get_xlabel() == "time t (s)"
    assert ax[2].get_xlabel() == "damper elongation (mm)"
    assert ax[2].get_ylabel() == "damper force (N)"
    x, f = ax[2].get_lines()[0].get_data()
    # the loop is force against the physical elongation D_s q / S_L (damper on floor 1)
    np.testing.assert_allclose(x, 1e3 * r.q[:, 0] / S_L)
    np.testing.assert_array_equal(f, r.force_physical[:, 0])
    # a loop: the force at a given elongation differs between loading and unloading,
    # so the enclosed area (the energy dissipated, N mm) is positive
    area = abs(np.sum(np.diff(x) * 0.5 * (f[1:] + f[:-1])))
    assert area > 0
    assert len(r.plot()) == 2  # the default stays two panels


def test_elongation_needs_a_structure_or_the_rtht_piston(runs):
    with pytest.raises(ParameterError, match="structure"):
        elongation(runs["passive-on"])
    rec = records.bundled("el-centro").scaled(0.4)
    rt = simulate(structures.presets.three_story(), [presets.rd1005()], "passive-on",
                  (rec.t[:100], rec.acc[:100]), s_l=S_L, s_f=S_F, actuator="rtht", decimate=5)
    np.testing.assert_array_equal(elongation(rt)[:, 0], np.asarray(rt.extra["x_p"])[:, 0])
    ax = hysteresis(rt)
    assert ax.get_title() == "hysteresis loop" and len(ax.get_lines()) == 1


def test_small_multiples_one_panel_per_result(runs):
    fig = compare(runs, "drift", by="result")
    assert [a.get_title() for a in fig.axes] == list(runs)
    for k, a in enumerate(fig.axes):
        lines = a.get_lines()
        assert len(lines) == len(runs) + 1  # the others in grey, this one in colour
        assert _line_colors(a)[-1] == colors(3)[k]
    assert fig.axes[0].get_ylabel() == "drift (cm)"
    assert all(a.get_xlabel() == "time t (s)" for a in fig.axes)
    assert "floor 1" in fig._suptitle.get_text()


def test_small_multiples_one_panel_per_floor_with_20_distinct_colours(runs):
    r = runs["passive-on"]
    many = {f"controller {i}": r for i in range(20)}
    fig = compare(many, "acc", by="floor")
    assert [a.get_title() for a in fig.axes] == ["floor 1", "floor 2", "floor 3"]
    for a in fig.axes:
        assert len(set(_line_colors(a))) == 20
    assert fig.axes[0].get_ylabel() == "abs. acceleration (m/s2)"
    fig = compare(list(runs.values()), "force", by="floor")
    assert [a.get_title() for a in fig.axes] == ["damper 1"]
    assert [t.get_text() for t in fig.axes[0].get_legend().get_texts()] == \
        ["run 1", "run 2", "run 3"]


def test_compare_bad_input(runs):
    with pytest.raises(SettingError):
        compare(runs, "jerk")
    with pytest.raises(SettingError):
        compare(runs, by="story")
    with pytest.raises(ParameterError):
        compare(runs, floor=3)
    with pytest.raises(ParameterError):
        compare({})
    with pytest.raises(ParameterError):
        compare({"a": 1})
