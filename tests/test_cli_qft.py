"""`mrctl qft list|check`: the seed's QFT designs against their bounds, from the command
line (JSON, Nichols chart as PNG, one-line errors)."""

import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import numpy as np  # noqa: E402
from click.testing import CliRunner  # noqa: E402

from mrctl import qft  # noqa: E402
from mrctl.cli.main import cli  # noqa: E402


def run(*args):
    return CliRunner().invoke(cli, ["qft", *args])


def test_list():
    r = run("list", "--json")
    assert r.exit_code == 0
    names = {d["name"] for d in json.loads(r.stdout)}
    assert names == {"six-story-g1", "six-story-g2", "three-story-g1", "three-story-g2"}


def test_check_matches_the_library(tmp_path):
    png = tmp_path / "g1.png"
    r = run("check", "three-story-g1", "--json", "--plot", str(png))
    assert r.exit_code == 0, r.output
    out = json.loads(r.stdout)
    d = qft.presets.design("three-story-g1")
    res = d.check()
    assert out["specs"]["robust stability"]["met"] == res["robust stability"].ok
    assert np.isclose(out["specs"]["robust stability"]["worst_ratio"],
                      np.max(res["robust stability"].ratio), rtol=1e-12)
    # 6.29 meets its specs at the design frequencies, but its linear loop is unstable
    # for every plant of the set (see README, QFT design).
    assert out["specs"]["robust stability"]["met"] and not out["stable"]
    assert out["unstable_plants"] == 25
    img = mpimg.imread(png)
    assert img.shape[0] > 100 and img.std() > 0.01


def test_check_json_has_no_null_where_the_text_says_free():
    """Where no bound lies at L0's phase, the margin is the string "free" (as the text
    output says) and ``bound_at_L0`` is false; the JSON holds no null."""
    for name in ("three-story-g1", "three-story-g2", "six-story-g1", "six-story-g2"):
        r = run("check", name, "--json")
        assert r.exit_code == 0, r.output
        assert "null" not in r.stdout
        out = json.loads(r.stdout)
        for m, has in zip(out["margin_db"], out["bound_at_L0"]):
            assert (m == "free") == (not has)
            assert m == "free" or isinstance(m, float)
        text = run("check", name).stdout
        assert text.count(" free") == out["margin_db"].count("free")
        assert out["intervals"]["method"] == "edge theorem"


def test_check_six_story_positive_z0():
    both = json.loads(run("check", "six-story-g2", "--json").stdout)
    pos = json.loads(run("check", "six-story-g2", "--positive-z0", "--json").stdout)
    assert pos["plants"] == both["plants"] // 2
    assert pos["stable"] and all(s["met"] for s in pos["specs"].values())


def test_bad_input():
    r = run("check", "nope")
    assert r.exit_code == 2 and "nope" in r.output and "Traceback" not in r.output
    r = run("check", "three-story-g1", "--plot", "/nonexistent-dir/x.png")
    assert r.exit_code == 1 and r.output.count("\n") == 1
