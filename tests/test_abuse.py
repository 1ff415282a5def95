"""Issue 16, one test a reproducer: size limits, files a case may read, one-line CLI
errors, refused non-finite/complex/boolean input, tolerances below machine precision."""

from __future__ import annotations

import inspect
import math
import os
import warnings
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from mrctl import _core, cases, limits, records
from mrctl import dampers as D
from mrctl import exceptions as ex
from mrctl.batch import Sweep
from mrctl.cli.main import cli
from mrctl.dampers import presets
from mrctl.records import Record


def _runner() -> CliRunner:
    if "mix_stderr" in inspect.signature(CliRunner).parameters:
        return CliRunner(mix_stderr=False)
    return CliRunner()


def run(*args: str, env: dict | None = None):
    return _runner().invoke(cli, list(args), prog_name="mrctl", env=env)


def one_line_error(result, code: int, *words: str) -> str:
    assert result.exit_code == code, (result.exit_code, result.stdout, result.stderr)
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("mrctl: error: "), result.stderr
    for w in words:
        assert w in lines[0], (w, lines[0])
    return lines[0]


# --- item 1: generators and sweeps that would exhaust memory ---------------------------
@pytest.mark.parametrize("make, words", [
    (lambda: records.bundled("el-centro").resampled(1e-12), ["5.371e+13 samples", "430 TB"]),
    (lambda: records.white_noise(1e6, 1e-6, seed=1), ["1e+12 samples", "8 TB"]),
    (lambda: records.sine(duration=1e9), ["1e+12 samples", "larger dt"]),
    (lambda: records.kanai_tajimi(1e9, 1e-3, S0=1.0, omega_g=15.6, zeta_g=0.6, seed=1),
     ["1e+12 samples"]),
    (lambda: records.stepped_sine([1.0, 2.0], durations=1e12, dt=1e-3), ["2e+15 samples"]),
])
def test_huge_generators_are_size_limit_errors(make, words):
    with pytest.raises(ex.SizeLimitError) as e:
        make()
    msg = str(e.value)
    assert "mrctl.limits.max_samples" in msg and "MRCTL_MAX_SAMPLES" in msg
    for w in words:
        assert w in msg
    assert isinstance(e.value, ex.SettingError) and e.value.limit == "max_samples"
    assert e.value.requested > e.value.maximum == limits.max_samples


def test_limits_can_be_raised_and_lowered():
    rec = records.bundled("el-centro")
    with limits.override(max_samples=rec.npts):
        rec.resampled(rec.dt)  # exactly at the limit
        with pytest.raises(ex.SizeLimitError):
            rec.resampled(rec.dt / 2)
    assert rec.resampled(rec.dt / 2).npts == 2 * rec.npts - 1  # restored
    with pytest.raises(ex.SettingError):
        with limits.override(max_samples=0):
            pass
    with pytest.raises(ex.SettingError, match="unknown limit"):
        with limits.override(max_memory=1):
            pass


def test_limits_from_the_environment(monkeypatch):
    monkeypatch.setenv("MRCTL_MAX_SAMPLES", "1e3")
    assert limits._from_env("max_samples") == 1000
    monkeypatch.setenv("MRCTL_MAX_SAMPLES", "lots")
    with pytest.raises(ex.SettingError, match="MRCTL_MAX_SAMPLES"):
        limits._from_env("max_samples")


def test_huge_sweep_is_a_size_limit_error():
    case = cases.load_shipped("three-story-monte-carlo")
    with pytest.raises(ex.SizeLimitError, match="3e\\+13 runs") as e:
        Sweep.from_case(case, samples=10_000_000_000_000)
    assert e.value.argument == "samples"
    line = one_line_error(run("batch", "three-story-monte-carlo", "--sweep",
                              "samples=10000000000000", "--no-progress"), 2, "max_runs")
    assert "Traceback" not in line


# --- item 4: what a case file may read ------------------------------------------------
HEAD = ('[structure]\npreset = "three-story"\n[controller]\nname = "passive-on"\n'
        '[excitation]\nunits = "g"\ndt = "0.01 s"\n')


def _case(folder: Path, file: str, name: str = "case.toml") -> Path:
    p = folder / name
    p.write_text(HEAD + f'file = "{file}"\n')
    return p


def test_record_paths_are_relative_to_the_case_file(tmp_path, monkeypatch):
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "acc.txt").write_text("0.0\n0.1\n-0.2\n0.0\n")
    p = _case(tmp_path, "sub/acc.txt")
    monkeypatch.chdir("/")
    case = cases.load_case(p)
    assert case.get("excitation", "file") == str((tmp_path / "sub" / "acc.txt").resolve())
    assert cases.build_record(case).npts == 4


def test_case_files_cannot_read_outside_their_folder(tmp_path):
    for target in ("/etc/passwd", "../outside.txt", str(tmp_path.parent / "x.txt")):
        with pytest.raises(ex.CaseFileError) as e:
            cases.load_case(_case(tmp_path, target))
        msg = str(e.value)
        assert "outside the folders" in msg and "--allow-path" in msg
        assert e.value.key == "excitation.file" and e.value.reason == "outside the allowed folders"
        assert "root:" not in msg
    # a symbolic link inside the folder that points out is followed, then refused
    (tmp_path / "link.txt").symlink_to("/etc/passwd")
    with pytest.raises(ex.CaseFileError, match="outside the folders"):
        cases.load_case(_case(tmp_path, "link.txt"))


def test_allow_paths_opens_a_folder(tmp_path):
    data = tmp_path / "data"
    data.mkdir()
    (data / "acc.txt").write_text("0.0\n0.1\n-0.2\n0.0\n")
    folder = tmp_path / "cases"
    folder.mkdir()
    p = _case(folder, "../data/acc.txt")
    with pytest.raises(ex.CaseFileError, match="outside the folders"):
        cases.load_case(p)
    case = cases.load_case(p, allow_paths=[data])
    assert cases.build_record(case).npts == 4
    import tomllib

    raw = tomllib.loads(p.read_text())
    assert cases.parse_case(raw, p, allow_paths=[str(data)]).get("excitation", "file") \
        == str(data / "acc.txt")
    os.environ["MRCTL_ALLOW_PATH"] = str(data)
    try:
        assert cases.load_case(p).get("excitation", "file")
    finally:
        del os.environ["MRCTL_ALLOW_PATH"]
    # on the command line, before the subcommand; it never leaks into the next call
    one_line_error(run("simulate", "--case", str(p)), 2, "outside the folders")
    ok = run("--allow-path", str(data), "simulate", "--case", str(p), "--json")
    assert ok.exit_code == 0, ok.stderr
    one_line_error(run("simulate", "--case", str(p)), 2, "outside the folders")
    one_line_error(run("--allow-path", str(tmp_path / "nope"), "batch", "--list"), 2, "nope")



def test_ida_folders_follow_the_same_rule(tmp_path):
    """``ida.records`` (a folder of AT2 files) and ``ida.store`` (written to) are case
    paths too: relative to the case file, inside the allowed folders."""
    (tmp_path / "recs").mkdir()

    def ida_case(body: str) -> Path:
        p = _case(tmp_path, "acc.txt", "ida.toml")
        p.write_text(p.read_text() + "[ida]\n" + body + "\n")
        return p

    case = cases.load_case(ida_case('records = "recs"\nstore = "runs"'))
    assert case.get("ida", "records") == str((tmp_path / "recs").resolve())
    assert case.get("ida", "store") == str((tmp_path / "runs").resolve())
    assert cases.load_case(ida_case('records = "far-field"')).get("ida", "records") \
        == "far-field"
    for body, key in (('records = "/etc"', "ida.records"), ('records = "../"', "ida.records"),
                      (f'store = "{(tmp_path.parent / "elsewhere").as_posix()}"', "ida.store"),
                      ('store = "../runs"', "ida.store")):
        with pytest.raises(ex.CaseFileError, match="outside the folders") as e:
            cases.load_case(ida_case(body))
        assert e.value.key == key
    allowed = cases.load_case(ida_case('store = "../runs"'), allow_paths=[tmp_path.parent])
    assert allowed.get("ida", "store") == str((tmp_path.parent / "runs").resolve())


def test_hostile_result_files_are_result_file_errors(tmp_path):
    """`mrctl.io.load` of a truncated, foreign or rewritten file: a `ResultFileError`
    naming the file (not a KeyError/ValueError of the reader); special files by kind."""
    xr = pytest.importorskip("xarray")
    from mrctl import io

    data = Path(__file__).parent / "data"
    good = (data / "result_format_v1.nc").read_bytes()
    p = tmp_path / "bad.nc"
    p.write_bytes(good[:200])
    with pytest.raises(ex.ResultFileError, match="not a netCDF-4 file"):
        io.load(p)
    ds = io.read_dataset(data / "result_format_v1.nc")
    study = io.read_dataset(data / "study_format_v1.nc")
    edits = [
        (ds, lambda d: d.attrs.pop("steps"), "'steps' is missing"),
        (ds, lambda d: d.attrs.update(indices="{"), "JSONDecodeError"),
        (ds, lambda d: d.attrs.update(mrctl_format_version="x"), "is not an integer"),
        (ds, lambda d: d.attrs.update(peaks='["zz"]'), "'peak_zz' is missing"),
        (study, lambda d: d.attrs.update(wall_s="abc"), "could not convert"),
    ]
    for base, edit, words in edits:
        d = base.copy()
        edit(d)
        d.to_netcdf(p, engine="h5netcdf")
        with pytest.raises(ex.ResultFileError, match=words) as e:
            io.load(p)
        assert e.value.path == str(p) and e.value.argument == "path"
    d = ds.drop_vars("q").assign(q=xr.Variable(("z",), np.zeros(3)))
    d.to_netcdf(p, engine="h5netcdf")
    with pytest.raises(ex.ResultFileError, match="'q' has shape"):
        io.load(p)
    with limits.override(max_samples=10):  # a file declaring a huge variable
        with pytest.raises(ex.SizeLimitError, match="max_samples"):
            io.load(data / "result_format_v1.nc")
    with pytest.raises(ex.NotARegularFileError, match="is a directory"):
        io.load(tmp_path)
    with pytest.raises(ex.FileMissingError):
        io.load(tmp_path / "none.nc")
    if hasattr(os, "mkfifo"):
        os.mkfifo(tmp_path / "fifo.nc")
        with pytest.raises(ex.NotARegularFileError, match="named pipe"):
            io.load(tmp_path / "fifo.nc")

def test_special_files_are_refused_by_kind(tmp_path):
    assert isinstance(ex.NotARegularFileError("x"), ex.FileAccessError)
    with pytest.raises(ex.NotARegularFileError, match="is a directory") as e:
        records.load(tmp_path)
    assert e.value.kind == "directory" and e.value.argument == "path"
    if Path("/dev/zero").exists():
        with pytest.raises(ex.NotARegularFileError, match="character device"):
            records.load("/dev/zero", units="g", dt=0.01)
        case = cases.load_case(_case(tmp_path, "/dev/zero"), allow_paths=["/dev"])
        with pytest.raises(ex.CaseFileError, match="character device"):
            cases.build_record(case)  # allowed folder, but not a regular file: not read
        with pytest.raises(ex.CaseFileError, match="character device"):
            cases.load_case("/dev/zero")
    if hasattr(os, "mkfifo"):
        fifo = tmp_path / "fifo"
        os.mkfifo(fifo)
        with pytest.raises(ex.NotARegularFileError, match="named pipe"):
            records.load(fifo)  # refused, not waited on
        one_line_error(run("records", "inspect", str(fifo)), 2, "named pipe (FIFO)")
        one_line_error(run("simulate", "--structure", "three-story", "--controller",
                           "passive-on", "--record", str(fifo)), 2, "named pipe")
        one_line_error(run("simulate", "--case", str(fifo)), 2, "named pipe")
    one_line_error(run("records", "inspect", str(tmp_path)), 2, "is a directory")


def test_missing_record_is_a_file_missing_error(tmp_path):
    with pytest.raises(ex.FileMissingError) as e:
        records.load(tmp_path / "nope.txt", units="g", dt=0.01)
    assert isinstance(e.value, FileNotFoundError) and isinstance(e.value, ex.MrctlError)
    assert str(e.value) == f"record file not found: {tmp_path / 'nope.txt'}"
    assert e.value.argument == "path" and e.value.reason == "missing"
    with pytest.raises(ex.FileAccessError):
        records.load(3)


def test_file_size_cap(tmp_path):
    p = tmp_path / "big.txt"
    p.write_text("0.0\n" * 1000)
    with limits.override(max_file_bytes=1000):
        with pytest.raises(ex.SizeLimitError, match="max_file_bytes") as e:
            records.load(p, units="g", dt=0.01)
        assert e.value.requested == 4000
        big = tmp_path / "big.toml"
        big.write_text(HEAD + 'file = "big.txt"\n' + "# padding\n" * 200)
        with pytest.raises(ex.CaseFileError, match="max_file_bytes"):
            cases.load_case(big)
    assert records.load(p, units="g", dt=0.01).npts == 1000


def test_errors_never_quote_what_is_not_a_record(tmp_path):
    p = tmp_path / "secrets.txt"
    p.write_text("user: alice\npassword: hunter2\n")
    with pytest.raises(ex.RecordFormatError) as e:
        records.load(p, units="g", dt=0.01)
    assert "hunter2" not in str(e.value) and "line 2: field 1" in str(e.value)
    p.write_text("0.1\n1.2.3\n")
    with pytest.raises(ex.RecordFormatError, match="'1.2.3'"):  # a mistyped number is shown
        records.load(p, units="g", dt=0.01)
    at2 = tmp_path / "x.AT2"
    at2.write_text("PEER\nToy\nACCELERATION IN UNITS OF G\nNPTS= 2, DT= .01 SEC\n"
                   "0.1 password=hunter2\n")
    with pytest.raises(ex.RecordFormatError) as e:
        records.load(at2)
    assert "hunter2" not in str(e.value) and "line 5" in str(e.value)


# --- item 5: one-line CLI errors ------------------------------------------------------
def test_binary_and_deeply_nested_case_files(tmp_path):
    b = tmp_path / "binary.toml"
    b.write_bytes(b"\xff\xfe\x00\x01[case]" * 20)
    one_line_error(run("simulate", "--case", str(b)), 2, "not a UTF-8 text file")
    deep = tmp_path / "deep.toml"
    deep.write_bytes(b"a = " + b"[" * 3000 + b"]" * 3000)
    one_line_error(run("simulate", "--case", str(deep)), 2, "nested too deeply")
    deep.write_bytes(b"a = " + b"[" * 200 + b"]" * 200)  # parses, but deeper than 64
    one_line_error(run("batch", str(deep)), 2, "nested more than 64 levels deep")
    with pytest.raises(ex.CaseFileError, match="nested"):
        cases.load_case(deep)


def test_unexpected_exceptions_are_one_line_with_a_hint(monkeypatch):
    import mrctl.cli.records as cli_records

    def boom():
        raise ZeroDivisionError("division by zero")

    monkeypatch.setattr(cli_records._records, "list_bundled", boom)
    line = one_line_error(run("records", "list"), 1, "internal error: ZeroDivisionError")
    assert "--traceback" in line and "MRCTL_DEBUG=1" in line
    r = run("--traceback", "records", "list")
    assert isinstance(r.exception, ZeroDivisionError)
    r = run("records", "list", env={"MRCTL_DEBUG": "1"})
    assert isinstance(r.exception, ZeroDivisionError)
    monkeypatch.setattr(cli_records._records, "list_bundled",
                        lambda: (_ for _ in ()).throw(MemoryError()))
    one_line_error(run("records", "list"), 1, "out of memory")
    monkeypatch.setattr(cli_records._records, "list_bundled",
                        lambda: (_ for _ in ()).throw(ex.ParameterError("bad thing")))
    one_line_error(run("records", "list"), 2, "bad thing")


# --- item 6: silently wrong data --------------------------------------------------------
def _at2(npts: int, values) -> str:
    body = "".join(f"{v:15.7E}" for v in values)
    return (f"PEER\nToy\nACCELERATION TIME SERIES IN UNITS OF G\nNPTS= {npts}, DT= .01 SEC\n"
            f"{body}\n")


def test_at2_npts_rules_the_count(tmp_path):
    p = tmp_path / "x.AT2"
    p.write_text(_at2(3, [0.1, -0.2, 0.05, 0.4, 0.5]))
    with pytest.warns(ex.RecordWarning, match="NPTS = 3 but 5 values follow; the first 3"):
        rec = records.load(p)
    assert rec.npts == 3 and rec.pga_g == pytest.approx(0.2)
    p.write_text(_at2(6, [0.1, -0.2, 0.05, 0.4, 0.5]))
    with pytest.raises(ex.RecordFormatError, match="NPTS = 6 but 5 values"):
        records.load(p)


def _models():
    out = []
    for make in presets.PRESETS.values():
        d = make()
        if isinstance(d, D.Damper) and type(d) not in {type(m) for m in out}:
            out.append(d)
    return out


@pytest.mark.parametrize("model", _models(), ids=lambda d: type(d).__name__)
def test_single_step_entry_points_refuse_non_finite_input(model):
    s = model.initial_state()
    for method in (model.force, model.derivative, model._model.force, model._model.derivative):
        for bad in (math.nan, math.inf, -math.inf, 10**400):
            for i, name in enumerate(("x", "xdot", "v")):
                u = [0.001, 0.01, 1.0]
                u[i] = bad
                with pytest.raises(ex.NonFiniteError) as e:
                    method(s, *u)
                assert e.value.argument == name
        with pytest.raises((ex.NonFiniteError, ex.ShapeError)):
            method([math.nan] * len(s), 0.0, 0.0, 0.0)
        assert np.all(np.isfinite(method(s, 0.001, 0.01, 1.0)))


@pytest.mark.parametrize("model", _models(), ids=lambda d: type(d).__name__)
def test_booleans_and_complex_are_refused(model):
    p = model.params
    name = next(k for k, v in p.items() if isinstance(v, float))
    for bad in (True, np.bool_(False), 1 + 0j, np.complex128(2)):
        with pytest.raises(ex.ParameterError) as e:
            type(model)(**{**p, name: bad})
        assert e.value.argument == name
        with pytest.raises(TypeError, match=name):  # the compiled class refuses it too
            type(model._model)(**{**p, name: bad})
    s = model.initial_state()
    with pytest.raises(ex.ShapeError):
        model.force(s, True, 0.0, 0.0)
    with pytest.raises(TypeError):
        model._model.force(list(s), 1 + 0j, 0.0, 0.0)
    t = np.linspace(0.0, 0.01, 11)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no ComplexWarning: refused before any cast
        with pytest.raises(ex.ShapeError, match="complex"):
            model.simulate(t, 1e-3 * np.sin(t) + 0j, np.zeros(11), 1.0)
        with pytest.raises(ex.ShapeError, match="booleans"):
            model.simulate(t, np.zeros(11), np.zeros(11), t > 0)


def test_complex_and_bools_elsewhere():
    from mrctl import metrics, structures
    from mrctl.analysis import psd

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(ex.ShapeError, match="complex"):
            Record(np.array([0.0, 1.0 + 1e-17j]), dt=0.01, units="g")
        with pytest.raises(ex.ParameterError, match="boolean"):
            Record([0.0, 1.0], dt=True, units="g")
        with pytest.raises(ex.ShapeError, match="complex"):
            structures.from_matrices(np.eye(2) + 0j, np.zeros((2, 2)), np.eye(2))
        with pytest.raises(ex.ShapeError, match="booleans"):
            structures.shear_building([True, True], [1.0, 1.0],
                                      damping=structures.ModalDamping(0.02))
        t = np.linspace(0, 1, 11)
        with pytest.raises(ex.ShapeError, match="complex"):
            metrics.error_norms(t, np.sin(t) + 0j, np.sin(t), t, t)
        with pytest.raises(ex.ShapeError, match="complex"):
            psd(np.sin(t) + 0j, 0.1)
        with pytest.raises(ex.ParameterError, match="boolean"):
            psd(np.sin(t), True)
        with pytest.raises(ex.ShapeError, match="not a numeric array"):
            Record(["0.1", "0.2"], dt=0.01, units="g")  # strings are not parsed silently


# --- item 7: builtin exceptions that leaked -------------------------------------------
def test_kanai_tajimi_overflow_and_bad_seeds():
    for kw, arg in ((dict(S0=10**400), "S0"), (dict(S0=1e307), "S0"),
                    (dict(duration=10**400), "duration"), (dict(seed=-1), "seed"),
                    (dict(seed=1.5), "seed"), (dict(seed="x"), "seed")):
        args = dict(duration=10.0, dt=0.01, S0=0.01, omega_g=15.6, zeta_g=0.6, seed=1, **{})
        args.update(kw)
        with pytest.raises(ex.ParameterError) as e:
            records.kanai_tajimi(args.pop("duration"), args.pop("dt"), **args)
        assert e.value.argument == arg
    assert np.all(np.isfinite(records.kanai_tajimi_psd(np.array([0.0, 15.6, 1e200]), S0=1.0,
                                                       omega_g=15.6, zeta_g=0.6)))
    with pytest.raises(ex.ParameterError, match="seed"):
        records.white_noise(1.0, 0.01, seed=-3)


# --- item 9: tolerances below machine precision ---------------------------------------
def test_tolerances_below_machine_precision_are_setting_errors():
    d = presets.rd1005()
    t = np.linspace(0.0, 0.05, 51)
    x = 0.01 * np.sin(40 * t)
    for method in ("dopri5", "rosenbrock"):
        with pytest.raises(ex.SettingError, match="below machine precision") as e:
            d.simulate(t, x, 0.4 * np.cos(40 * t), 1.0, method=method, rtol=1e-300, atol=1e-300)
        assert e.value.argument == "rtol"
        with pytest.raises(ex.SettingError, match="smallest normal float"):
            d.simulate(t, x, 0.4 * np.cos(40 * t), 1.0, method=method, atol=1e-310)
    # a tiny atol with a sound rtol runs (pure relative control)
    f = d.simulate(t, x, 0.4 * np.cos(40 * t), 1.0, method="dopri5", rtol=1e-6, atol=1e-300)
    assert np.all(np.isfinite(f))


def test_core_classes_are_what_the_wrappers_wrap():
    assert D.BoucWen._core_class is _core.BoucWen
