"""Case files: every shipped case loads, builds and runs; units convert to SI; bad files
give one-line CaseFileErrors naming the key and the file."""

import textwrap

import numpy as np
import pytest

import mrctl
from mrctl import cases, structures
from mrctl.cases import build, load_case, load_shipped, parse_case
from mrctl.controllers import Passive, _registry
from mrctl.exceptions import CaseFileError

GOOD = """\
[case]
name = "small"

[structure]
preset = "three-story"

[dampers]
preset = "rd1005"
s_l = 7.25
s_f = 60.0
v_max = "5 V"

[controller]
name = "passive-on"

[excitation]
record = "el-centro"
scale = 0.4
duration = "5 s"

[integration]
dt = "5e-4 s"
"""


def write(tmp_path, text, name="case.toml"):
    p = tmp_path / name
    p.write_text(textwrap.dedent(text))
    return p


#: The seed's examples shipped as files, per building (issue 7).
THREE_STORY = ("clipped-optimal", "modified-clipped-optimal", "lyapunov", "bang-bang",
               "sliding-mode", "clipped-backstepping", "model-backstepping", "qft-clipped",
               "qft-model", "h2hinf-model", "h2hinf-clipped")
SIX_STORY = ("qft-clipped", "qft-model")


def test_every_shipped_case_loads_builds_and_runs():
    names = cases.names()
    files = {p.stem for p in cases.shipped("three-story-monte-carlo").parent.glob("*.toml")}
    for rec in cases.RECORDS:
        for c in (*cases.BASELINES, *THREE_STORY):
            assert f"three-story-{c}-{rec}" in files
        for c in (*cases.BASELINES, *SIX_STORY):
            assert f"six-story-{c}-{rec}" in files
    assert {"three-story-monte-carlo", "three-story-bouc-wen-model-el-centro"} <= files
    assert files <= set(names)
    for n in names:
        case = load_shipped(n)
        args = build(case)
        assert args.structure.n_dampers == len(args.dampers)
        assert args.excitation.npts > 100
        if n.startswith("six-story"):  # the stiff damper: 4 RK4 substeps (see below)
            assert (args.kwargs["method"], args.kwargs["substeps"]) == ("rk4", 4)
        # Each runs (its first 2 s): finite indices, commands within [0, v_max].
        r = build(case.replace("excitation", duration=2.0)).run()
        assert all(np.isfinite(v) for v in r.indices.values()), n
        assert r.v.min() >= 0.0 and r.v.max() <= args.kwargs["v_max"] + 1e-12, n


@pytest.mark.parametrize("name", ["six-story-passive-off-loma-prieta",
                                  "six-story-qft-clipped-loma-prieta"])
def test_six_story_integration_agrees_with_rosenbrock(name):
    """The shipped 6-story setting (2.5e-4 s steps in 4 RK4 substeps) against the
    adaptive Rosenbrock method: peaks within 1e-6 relative under passive-off and 5e-5
    under the switching QFT law (one switching instant moves by a step; 2.1e-5 found);
    plain RK4 at 2.5e-4 s is off by a factor (force spikes, or diverges)."""
    case = load_shipped(name)
    shipped = build(case).run()
    ros = build(case.replace("integration", method="rosenbrock", substeps=1, rtol=1e-7,
                             atol=1e-10))
    ros.kwargs.pop("substeps")
    ros = ros.run()
    tol = 1e-6 if "passive" in name else 5e-5
    for key in ("drift", "acc", "force"):
        rel = np.max(np.abs(shipped.peaks[key] - ros.peaks[key]) / ros.peaks[key])
        assert rel < tol, (key, rel)
    plain = build(case.replace("integration", substeps=1))
    try:
        bad = plain.run()
    except mrctl.exceptions.DivergenceError:
        return
    assert np.max(bad.peaks["force"] / ros.peaks["force"]) > 2.0


INTEGRATION_BAD = [
    ('dt = "5e-4 s"', 'dt = "5e-4 s"\nmethod = "euler"', "integration.method", "expected one of"),
    ('dt = "5e-4 s"', 'dt = "5e-4 s"\nmethod = "dopri5"\nsubsteps = 4', "integration.substeps",
     "applies to method"),
    ('dt = "5e-4 s"', 'dt = "5e-4 s"\nsubsteps = 0', "integration.substeps", ">= 1"),
    ('dt = "5e-4 s"', 'dt = "5e-4 s"\nrtol = 1e-6', "integration.rtol", "applies to method"),
    ('dt = "5e-4 s"', 'dt = "5e-4 s"\nmethod = "rosenbrock"\natol = -1.0', "integration.atol",
     "> 0"),
    ('dt = "5e-4 s"', 'dt = "5e-4 s"\nmethod = "rosenbrock"\nh_max = 1e-3', "integration.h_max",
     "unit missing"),
    ('preset = "rd1005"', 'model = "Spring"\n[dampers.parameters]\nk = 1.0',
     "dampers.model", "not a damper class"),
    ('preset = "rd1005"', 'model = "BoucWen"', "dampers.parameters", "required"),
    ('preset = "rd1005"', 'preset = "rd1005"\nmodel = "BoucWen"\n[dampers.parameters]\nn = 2',
     "dampers.model", "not both"),
    ('preset = "rd1005"', 'model = "Bingham"\n[dampers.parameters]\nf_c = "3 furlongs"',
     "dampers.parameters.f_c", "unknown unit"),
    ('preset = "rd1005"', 'model = "Bingham"\n[dampers.parameters]\nf_c = true',
     "dampers.parameters.f_c", "expected a number"),
    ('preset = "rd1005"', 'model = "Bingham"\n[dampers.parameters]\nspeed = 1.0',
     "dampers.parameters", "unexpected keyword"),
]


@pytest.mark.parametrize("old,new,key,words", INTEGRATION_BAD, ids=[b[2] + ":" + b[3]
                                                                    for b in INTEGRATION_BAD])
def test_bad_integration_and_damper_model_keys(tmp_path, old, new, key, words):
    path = write(tmp_path, GOOD.replace(old, new, 1))
    with pytest.raises(CaseFileError) as e:
        build(load_case(path))
    msg = str(e.value)
    assert "\n" not in msg and f"`{key}`" in msg and str(path) in msg and words in msg, msg
    assert e.value.key == key


def test_integration_keys_reach_the_engine(tmp_path):
    text = GOOD.replace('dt = "5e-4 s"', 'dt = "5e-4 s"\nmethod = "rosenbrock"\nrtol = 1e-8\n'
                                         'atol = 1e-11\nh_max = "0.1 ms"')
    args = build(load_case(write(tmp_path, text)))
    assert {k: args.kwargs[k] for k in ("method", "rtol", "atol", "h_max")} == {
        "method": "rosenbrock", "rtol": 1e-8, "atol": 1e-11, "h_max": pytest.approx(1e-4)}
    ros = args.run()
    rk4 = build(load_case(write(tmp_path, GOOD, "rk4.toml"))).run()
    # tests/test_closed_loop_settings.py: RK4 at 5e-4 s within 2e-5 of a tight reference.
    for key in ("drift", "acc"):
        assert np.max(np.abs(ros.peaks[key] - rk4.peaks[key]) / rk4.peaks[key]) < 5e-5


def test_damper_model_and_parameters_equal_the_preset():
    """The shipped BoucWen case (the RD-1005's parameters, some in cm units) is the
    passive-on preset case: the converted parameters match to rounding, the forces to
    1e-9 relative."""
    model = load_shipped("three-story-bouc-wen-model-el-centro")
    preset = load_shipped("three-story-passive-on-el-centro")
    a, b = build(model), build(preset)
    pa, pb = a.dampers[0].params, b.dampers[0].params
    assert type(a.dampers[0]) is type(b.dampers[0]) and pa.keys() == pb.keys()
    for k in pa:
        assert pa[k] == pytest.approx(pb[k], rel=1e-12, abs=1e-12), k
    ra = build(model.replace("excitation", duration=5.0)).run()
    rb = build(preset.replace("excitation", duration=5.0)).run()
    f = np.max(np.abs(rb.force_physical))
    assert np.max(np.abs(ra.force_physical - rb.force_physical)) <= 1e-9 * f


def test_shipped_case_runs_as_the_api_call():
    # The shipped case is the seed's 3-story setting: same bits as the direct call.
    r = build(load_shipped("three-story-passive-on-el-centro")).run()
    ref = mrctl.simulate(structures.presets.three_story(), [mrctl.dampers.presets.rd1005()],
                         "passive-on", mrctl.records.bundled("el-centro").scaled(0.4),
                         dt=5e-4, s_l=7.25, s_f=60.0)
    assert r.indices == ref.indices
    # SPEC-NOTES reference: J5 about 0.11 passive-on (peak force / weight).
    assert 0.09 < r.indices["J5"] < 0.13


def test_units_convert_to_si(tmp_path):
    text = GOOD.replace('dt = "5e-4 s"', 'dt = "0.25 ms"').replace('v_max = "5 V"',
                                                                   'v_max = "2.5 V"')
    c = load_case(write(tmp_path, text))
    assert c.get("integration", "dt") == pytest.approx(2.5e-4, rel=1e-15)
    assert c.get("dampers", "v_max") == 2.5
    assert c.get("excitation", "duration") == 5.0
    args = build(c)
    assert args.excitation.duration == pytest.approx(5.0, abs=1e-12)
    assert args.kwargs["dt"] == pytest.approx(2.5e-4)


def test_matrix_structure_equals_the_preset(tmp_path):
    s = structures.presets.three_story()
    def mat(a, k):
        return "[" + ", ".join("[" + ", ".join(f"{float(v / k)!r}" for v in row) + "]"
                               for row in a) + "]"

    text = GOOD.replace('preset = "three-story"', textwrap.dedent(f"""\
        M = {{value = {mat(s.M, 1e3)}, unit = "t"}}
        C = {{value = {mat(s.C, 1.0)}, unit = "N s/m"}}
        K = {{value = {mat(s.K, 1e3)}, unit = "kN/m"}}
        dampers = [[0, 1]]"""))
    c = load_case(write(tmp_path, text))
    np.testing.assert_allclose(c.get("structure", "K"), s.K, rtol=1e-15)
    np.testing.assert_allclose(c.get("structure", "M"), s.M, rtol=1e-15)
    a = build(c).run()
    b = build(load_case(write(tmp_path, GOOD, "b.toml"))).run()
    for k in a.indices:
        assert a.indices[k] == pytest.approx(b.indices[k], rel=1e-12)


def test_record_file_relative_to_the_case(tmp_path):
    rec = mrctl.records.bundled("el-centro")
    data = np.column_stack([rec.t[:600], rec.acc[:600] / 9.80665])
    np.savetxt(tmp_path / "quake.txt", data)
    text = GOOD.replace('record = "el-centro"', 'file = "quake.txt"\nunits = "g"')
    c = load_case(write(tmp_path, text))
    assert c.get("excitation", "file") == str((tmp_path / "quake.txt").resolve())
    args = build(c)
    np.testing.assert_allclose(args.excitation.acc, 0.4 * rec.acc[:args.excitation.npts],
                               rtol=1e-12, atol=1e-12)


def test_sensors_and_failures(tmp_path):
    text = GOOD + textwrap.dedent("""\
        [sensors]
        noise = {acc = "1 cm/s2"}
        quantization = {q = "0.01 mm"}
        delay_steps = 2
        seed = 7

        [[failures]]
        damper = 0
        mode = "stuck"
        t_f = "2 s"
        v = "0 V"
        """)
    args = build(load_case(write(tmp_path, text)))
    assert args.kwargs["noise"] == {"acc": pytest.approx(0.01)}
    assert args.kwargs["quantization"] == {"q": pytest.approx(1e-5)}
    assert args.kwargs["delay"] == {"steps": 2}
    assert args.kwargs["failures"] == {0: {"mode": "stuck", "t_f": 2.0, "v": 0.0}}
    assert np.isfinite(args.run().indices["J3"])


BAD = [
    # (replace, with, key named, words in the message)
    ('scale = 0.4', 'scale = 0.4\nspeed = 2', "excitation.speed", "unknown key"),
    ('scale = 0.4', 'scale = "0.4"', "excitation.scale", "expected a number"),
    ('dt = "5e-4 s"', 'dt = 5e-4', "integration.dt", "unit missing"),
    ('dt = "5e-4 s"', 'dt = "5e-4"', "integration.dt", "unit missing"),
    ('dt = "5e-4 s"', 'dt = "5e-4 m"', "integration.dt", "not a unit of time"),
    ('v_max = "5 V"', 'v_max = "5"', "dampers.v_max", "unit missing"),
    ('name = "passive-on"', 'name = 3', "controller.name", "expected a string"),
    ('[controller]\nname = "passive-on"', '[controller]', "controller.name", "required"),
    ('[integration]', '[integrator]', "integrator", "unknown table"),
    ('preset = "three-story"', 'preset = "ten-story"', "structure.preset", "expected one of"),
    ('record = "el-centro"', 'record = "el-centro"\nunits = "g"', "excitation.units",
     "applies to excitation.file"),
    ('record = "el-centro"', 'record = "no-such-quake"', "excitation.record", "no-such-quake"),
    ('name = "passive-on"', 'name = "no-such-law"', "controller.name", "no-such-law"),
    ('preset = "rd1005"', 'preset = ["rd1005", "rd1005"]', "dampers.preset", "1 damper"),
]


@pytest.mark.parametrize("old,new,key,words", BAD, ids=[b[2] for b in BAD])
def test_bad_case_files_name_the_key_and_the_file(tmp_path, old, new, key, words):
    assert old in GOOD
    path = write(tmp_path, GOOD.replace(old, new, 1))
    with pytest.raises(CaseFileError) as e:
        build(load_case(path))
    msg = str(e.value)
    assert "\n" not in msg
    assert f"`{key}`" in msg and str(path) in msg and words in msg
    assert e.value.key == key and e.value.path == str(path) and e.value.argument == key


def test_file_not_found_and_not_toml(tmp_path):
    missing = tmp_path / "nope.toml"
    with pytest.raises(CaseFileError, match="nope.toml: file not found") as e:
        load_case(missing)
    assert e.value.path == str(missing)
    bad = write(tmp_path, "[structure\npreset = 1\n", "bad.toml")
    with pytest.raises(CaseFileError, match="not valid TOML") as e:
        load_case(bad)
    assert "\n" not in str(e.value)


def test_array_needs_its_unit(tmp_path):
    text = GOOD.replace('preset = "three-story"', textwrap.dedent("""\
        M = [[1.0]]
        C = {value = [[1.0]], unit = "N s/m"}
        K = {value = [[1.0]], unit = "N/m"}
        dampers = [[0, 1]]"""))
    with pytest.raises(CaseFileError, match="`structure.M`.*value = ") as e:
        load_case(write(tmp_path, text))
    assert e.value.key == "structure.M"
    text = text.replace("M = [[1.0]]", 'M = {value = [[1.0]]}')
    with pytest.raises(CaseFileError, match="`structure.M`: unit missing"):
        load_case(write(tmp_path, text))


def test_parse_case_from_a_dict():
    c = parse_case({"structure": {"preset": "three-story"}, "controller": {"name": "passive-off"},
                    "excitation": {"record": "northridge", "scale": 0.4}})
    assert build(c).controller == Passive(0.0)
    with pytest.raises(CaseFileError, match="<string>: key `excitation`"):
        parse_case({"structure": {"preset": "three-story"},
                    "controller": {"name": "passive-off"}})


def test_controller_cases_follow_the_registry(monkeypatch):
    # A controller registered later gets its shipped cases without a new file.
    assert "three-story-hold-half-el-centro" not in cases.names()
    monkeypatch.setitem(_registry._FACTORIES, "hold-half",
                        lambda structure, dampers, *, v_max=5.0, period=None: Passive(v_max / 2))
    assert {f"three-story-hold-half-{r}" for r in cases.RECORDS} <= set(cases.names())
    args = build(load_shipped("three-story-hold-half-loma-prieta"))
    assert args.controller == Passive(2.5) and args.excitation.name.startswith("loma-prieta")
