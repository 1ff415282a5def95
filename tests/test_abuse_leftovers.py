"""Issue 16, what was left: IDA levels checked for size before they are built, the
IDA quantities' errors as mrctl exceptions naming the argument, lmi's infeasibility in
words (no "nan"), and the finds of the soak fuzz run (tests/fuzz/README.md), one
reproducer each."""

from __future__ import annotations

import numpy as np
import pytest
from click.testing import CliRunner

from mrctl import exceptions as ex
from mrctl import limits, qft, records
from mrctl.cli.main import cli
from mrctl.risk import intensity_measure
from mrctl.risk.case import im_levels, im_quantity

PGA = intensity_measure("pga")


def _one_line_error(argv: list[str], code: int = 2) -> str:
    r = CliRunner().invoke(cli, argv, prog_name="mrctl")
    assert r.exit_code == code, (r.exit_code, r.output)
    lines = [ln for ln in r.stderr.splitlines() if not ln.startswith("warning: ")]
    assert len(lines) == 1 and lines[0].startswith("mrctl: error: "), r.stderr
    return lines[0]


# --- IDA levels and quantities -----------------------------------------------------------
@pytest.mark.parametrize("text", ["0:1e12:1e-12 g", "0.1:1e308:1e-308 g", "1:2:1e-300 g"])
def test_huge_level_ranges_are_refused_before_they_are_built(text):
    with pytest.raises(ex.SizeLimitError, match="levels") as e:
        im_levels(text, PGA)
    assert e.value.argument == "levels" and isinstance(e.value, ex.SettingError)
    with limits.override(max_samples=3):
        with pytest.raises(ex.SizeLimitError):
            im_levels("0.1:0.4:0.1 g", PGA)  # 4 levels
        assert im_levels("0.1:0.3:0.1 g", PGA).size == 3


@pytest.mark.parametrize("text, error", [
    ("0.1:inf:0.1 g", ex.ParameterError), ("nan:1:0.1 g", ex.ParameterError),
    ("0.1:0.5:0 g", ex.ParameterError), ("0.1:0.5:-0.1 g", ex.ParameterError),
    ("a,b g", ex.ParameterError), ("0.1:0.2 g", ex.ParameterError),
    ("0.1,0.2", ex.UnitsError), ("0.1,0.2 m", ex.UnitsError), (None, ex.ParameterError)])
def test_bad_levels_name_the_argument(text, error):
    with pytest.raises(error) as e:
        im_levels(text, PGA)
    assert e.value.argument == "levels" and isinstance(e.value, ValueError)


@pytest.mark.parametrize("text, error", [("0.4", ex.UnitsError), ("0.4 m", ex.UnitsError),
                                         ("x g", ex.UnitsError), (None, ex.UnitsError),
                                         ("1e400 g", ex.ParameterError)])
def test_im_quantity_errors_are_mrctl_errors(text, error):
    with pytest.raises(error) as e:
        im_quantity(text, PGA, "design_level")
    assert e.value.argument == "design_level" and isinstance(e.value, ValueError)
    assert im_quantity("0.4 g", PGA, "design_level") == pytest.approx(0.4 * 9.80665)


@pytest.mark.parametrize("option, words", [
    ("--levels=0:1e12:1e-12 g", "--levels '0:1e12:1e-12 g' is 1e+24 levels"),
    ("--levels=0.1:0.5:0 g", "step > 0"),
    ("--levels=0.1,0.2 m", "'m' is not a unit of acceleration"),
])
def test_cli_ida_levels_one_line(option, words):
    line = _one_line_error(["ida", "six-story-passive-on-el-centro", option, "--n-records",
                            "1", "--no-progress"])
    assert words in line and "--levels --levels" not in line


def test_cli_ida_quantities_name_their_option_once():
    line = _one_line_error(["ida", "six-story-passive-on-el-centro", "--levels", "0.1,0.2 g",
                            "--design-level", "0.4 xx", "--no-progress"])
    assert line.startswith("mrctl: error: --design-level '0.4 xx': 'xx' is not a unit")


def test_case_file_level_ranges_are_checked(tmp_path):
    """``[ida] levels = {value = "start:stop:step", unit = "g"}``: the same check."""
    from mrctl import cases
    from mrctl.risk.case import ida_spec

    src = cases.shipped("six-story-passive-on-el-centro").read_text()
    assert "[ida]" not in src
    for value, ok in (('"0.1:0.3:0.1"', True), ('"0:1e12:1e-12"', False),
                      ('"0.1:0.3:0"', False), ("[0.1, 0.2, 0.3]", True)):
        p = tmp_path / "ida.toml"
        p.write_text(src + f'\n[ida]\nim = "pga"\nlevels = {{value = {value}, unit = "g"}}\n')
        case = cases.load_case(p)
        if ok:
            assert np.allclose(ida_spec(case).levels / 9.80665, [0.1, 0.2, 0.3])
        else:
            with pytest.raises(ex.CaseFileError) as e:
                ida_spec(case)
            assert e.value.key == "ida.levels"


# --- lmi -----------------------------------------------------------------------------
def test_lmi_infeasible_message_has_no_nan(monkeypatch):
    """Every solve stalls (no converged margin): the message says so in words; it
    printed "the largest margin t ... is nan"."""
    import mrctl.lmi.design as design
    from mrctl.lmi.conic import ConicSolution

    def stalled(c, cons, tol=None):
        return ConicSolution(x=np.zeros(len(c)), status="MaxIterations",
                             objective=float("nan"), iterations=200, solve_time=0.0,
                             assembly_time=0.0)

    monkeypatch.setattr(design, "solve_conic", stalled)
    rng = np.random.default_rng(3)
    n, m, q, r, p = 2, 1, 1, 1, 1
    plant = [rng.standard_normal((n, n)), rng.standard_normal((n, m)),
             rng.standard_normal((n, q)), rng.standard_normal((r, n)), np.zeros((r, m)),
             np.zeros((r, q)), rng.standard_normal((p, n)), np.zeros((p, m)), np.eye(n),
             np.eye(m)]
    with pytest.raises(ex.InfeasibleDesign, match="no margin-maximizing solve converged") \
            as e:
        design.mixed_h2_hinf_sof(*plant, mode="mixed")
    assert "nan" not in str(e.value).lower()


# --- finds of the soak run -------------------------------------------------------------
def test_generator_with_an_int_step_beyond_int64():
    """records.sine(duration=2**63 - 2**13, dt=2**63): numpy's OverflowError ("Python
    int too large to convert to C long") escaped; an int dt is taken as its float."""
    for make in (lambda dt: records.sine(1.0, 0.0, 9223372036845551104, dt),
                 lambda dt: records.chirp(duration=2 * dt, dt=dt)):
        rec = make(9223372036854775808)
        assert np.all(np.isfinite(rec.acc)) and rec.dt == 2.0**63
    assert records.sine(duration=1, dt=1).npts == 2  # ints as before


def test_intensity_measures_that_overflow_are_errors():
    """pgd((0.5, 1.5), dt=1e300) returned inf (the double integral overflows)."""
    for f in (records.pgd, records.pgv, records.arias_intensity, records.cav):
        try:
            v = f((0.5, 1.5), dt=1e300)
        except ex.ParameterError as e:
            assert e.argument == "record" and "overflows" in str(e)
        else:
            assert np.isfinite(v)
    with pytest.raises(ex.ParameterError, match="PGD .* overflows"):
        records.pgd((0.5, 1.5), dt=1e300)


def test_qft_values_beyond_the_float_range_or_complex():
    """qft.plants.values(0.0, 10**400): a builtin OverflowError escaped; complex values
    were cast with a ComplexWarning."""
    for bad in ((0.0, 10**400), (1 + 1j,), (True,)):
        with pytest.raises(ex.ParameterError) as e:
            qft.plants.values(*bad)
        assert e.value.argument == "values"


def test_qft_interval_of_a_billion_samples_is_refused():
    """qft.interval(1, 2, 1_221_621_964) built a 9.8 GB grid (the fuzz run's hang)."""
    with pytest.raises(ex.SizeLimitError) as e:
        qft.interval(1.0, 2.0, 1_221_621_964)
    assert e.value.argument == "n"
    assert qft.interval(1.0, 2.0, 3).tolist() == [1.0, 1.5, 2.0]


@pytest.mark.parametrize("record, kw, error, argument", [
    (10**400, {}, ex.ShapeError, "record"),
    (np.ones(60), {"dt": 10**400}, ex.ParameterError, "dt"),
    (np.array([1 + 1j, 2.0]), {"dt": 0.1}, ex.ShapeError, "record"),
    ([True, False, True], {"dt": 0.1}, ex.ShapeError, "record")])
def test_record_measures_refuse_ints_beyond_float_complex_and_booleans(record, kw, error,
                                                                        argument):
    """pga(10**400) and pga(a, dt=10**400): OverflowError escaped; complex samples were
    cast with a ComplexWarning, booleans taken as 0/1."""
    for f in (records.pga, records.pgd, lambda r, **k: records.response_spectrum(r, 1.0,
                                                                               **k)):
        with pytest.raises(error) as e:
            f(record, **kw)
        assert e.value.argument == argument
    with pytest.raises(ex.ParameterError) as e:
        records.response_spectrum(np.ones(50), 1.0, 10**400, dt=0.01)
    assert e.value.argument == "damping"


@pytest.mark.parametrize("state", [np.array([1 + 1j, 0.0]), np.array([1 + 0j, 2 + 0j]),
                                   [True, False], [True, 0.0], [0.0, np.bool_(False)],
                                   "ab"])
def test_damper_state_refuses_complex_and_booleans(state):
    """BoucWen.force(complex state, ...) cast the state with a ComplexWarning; a boolean
    among floats (``[True, 0.0]``) was taken as 1.0 by the wrapper."""
    import warnings

    from mrctl.dampers import presets

    d = presets.rd1005()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for method in (d.force, d.derivative, d._model.force, d._model.derivative):
            with pytest.raises((TypeError, ex.MrctlError)):
                method(state, 0.1, 0.1, 0.1)
    assert d.force(np.zeros(2), 0.1, 0.1, 0.1) == d.force([0, 0], 0.1, 0.1, 0.1)


@pytest.mark.parametrize("B1, C2, words", [
    ([[0.0], [1.0]], [[0.0, 1.0]], "not reachable from the control input B1"),
    ([[1.0], [1.0]], [[0.0, 1.0]], "not seen by the measured output C2")])
def test_lmi_unstabilizable_plant_is_infeasible_before_solving(B1, C2, words):
    """An unstable mode no input reaches (or no output sees): InfeasibleDesign by the
    PBH test, not a DesignVerificationError of the solver's near-boundary point (which
    is what test_lmi_bad_input.test_infeasible_lmis[hinf] got with clarabel 0.11)."""
    from mrctl.lmi import mixed_h2_hinf_sof

    with pytest.raises(ex.InfeasibleDesign, match=words) as e:
        mixed_h2_hinf_sof(np.diag([1.0, -1.0]), B1, [[1.0], [1.0]], np.eye(2),
                          np.zeros((2, 1)), np.zeros((2, 1)), C2, [[0.0]], np.eye(2),
                          np.eye(1), mode="hinf")
    assert e.value.status == "NotStabilizable" and e.value.eigenvalue == 1.0


# --- found re-running the reproducers (defect 10) ---------------------------------
@pytest.mark.parametrize("command", ["batch", "ida"])
def test_tls_scheduler_without_certificates_is_a_usage_error(command):
    """``--scheduler tls://...`` without the TLS files ended in "internal error:
    TypeError: TLS expects a `ssl_context` ..." (exit 1) after the 10 s wait; now one
    usage line at once."""
    argv = [command, "three-story-monte-carlo", "--scheduler", "tls://localhost:8786",
            "--no-progress"] + (["--levels", "0.1,0.2 g"] if command == "ida" else [])
    line = _one_line_error(argv)
    assert "tls://" in line and "internal error" not in line


def test_run_study_tls_scheduler_needs_security():
    from mrctl.batch import Sweep, run_study
    from mrctl.cases import load_shipped

    case = load_shipped("three-story-monte-carlo")
    with pytest.raises(ex.SettingError) as e:
        run_study(case, Sweep.from_case(case, samples=1), scheduler="tls://localhost:8786")
    assert e.value.argument == "security"


# --- finds of the third soak run (1,000 examples a test) ---------------------------------
def test_records_inspect_does_not_echo_a_file_that_is_not_a_record():
    """``records inspect /etc/passwd --values-per-line 1`` quoted its first line."""
    passwd = "/etc/passwd"
    import os

    if not os.path.isfile(passwd):
        pytest.skip("no /etc/passwd")
    line = _one_line_error(["records", "inspect", passwd, "--values-per-line", "1",
                            "--dt-record", "0.01", "--units", "g"])
    assert "line 1: value 1 is not a number" in line and "root" not in line


def test_lmi_string_matrix_is_a_shape_error():
    from mrctl.lmi import mixed_h2_hinf_sof

    rng = np.random.default_rng(0)
    with pytest.raises(ex.ShapeError) as e:
        mixed_h2_hinf_sof("abc", rng.standard_normal((2, 1)), rng.standard_normal((2, 1)),
                          rng.standard_normal((1, 2)), [[0.0]], [[0.0]],
                          rng.standard_normal((1, 2)), [[0.0]], np.eye(2), np.eye(1),
                          mode="hinf")
    assert e.value.argument == "A"


def test_qft_weight_of_a_bad_frequency_or_a_failing_function():
    """RobustStability(float).weight('abc'): a builtin ValueError escaped."""
    spec = qft.RobustStability(float)
    with pytest.raises(ex.ParameterError) as e:
        spec.weight("abc")
    assert e.value.argument == "omega"

    def boom(w):
        raise ZeroDivisionError("no")

    with pytest.raises(ex.ParameterError, match=r"W\(2.0\)` raised ZeroDivisionError"):
        qft.specs._weight(boom, 2.0)


def test_size_limit_message_of_an_int_beyond_float():
    """qft.interval(0, 0, 10**400): formatting the count raised OverflowError."""
    with pytest.raises(ex.SizeLimitError, match="inf samples"):
        qft.interval(0.0, 0.0, 10**400)
    with pytest.raises(ex.SizeLimitError):
        limits.check_runs(10**400, "study")


@pytest.mark.parametrize("T", [1e300, 1e10, 7e4])
def test_spectrum_periods_too_long_for_the_recurrence(T):
    """response_spectrum(rec, 1e300): NaN (and 0 at 1e10 s, 2.5 % off at 1e6 s)."""
    rec = records.Record(np.sin(np.linspace(0, 20, 400)) * 0.3, dt=0.01, units="g")
    with pytest.raises(ex.ParameterError, match="too long for the recurrence") as e:
        records.response_spectrum(rec, [1.0, T])
    assert e.value.argument == "periods" and e.value.index == 1
    sd = records.response_spectrum(rec, 6e4, 0.05).sd[0]  # still resolved: ~ PGD
    assert sd == pytest.approx(records.pgd(rec), rel=1e-3)


def test_ground_motion_rest_at_end_must_be_a_bool():
    """Record.ground_motion(rest_at_end=array): numpy's "truth value ... ambiguous"."""
    rec = records.Record(np.array([0.1, -0.1]), dt=0.01, units="g")
    with pytest.raises(ex.ParameterError) as e:
        rec.ground_motion(0, np.zeros((2, 2)))
    assert e.value.argument == "rest_at_end"


# --- finds of the fourth soak run ------------------------------------------------------
def test_damper_test_file_with_a_string_voltage(tmp_path):
    """identify.data.load(..., voltage='abc'): float('abc') raised a builtin ValueError."""
    from mrctl.identify import data

    p = tmp_path / "test.csv"
    p.write_text("t,x,f\n0,0,0\n0.01,0.001,1\n0.02,0.002,2\n")
    with pytest.raises(ex.ParameterError) as e:
        data.load(p, "t,x,f", "s,m,N", voltage="abc")
    assert e.value.argument == "voltage"


def test_scale_to_spectrum_period_range_not_a_pair():
    """scale_to_spectrum(recs, target, 'abc'): "too many values to unpack"."""
    rec = records.Record(np.sin(np.linspace(0, 20, 400)) * 0.3, dt=0.01, units="g")
    target = records.asce7_spectrum(sds=1.0 * records.G0, sd1=0.6 * records.G0)
    for bad in ("abc", 1.0, (0.2, 1.0, 2.0)):
        with pytest.raises(ex.ParameterError) as e:
            records.scale_to_spectrum([rec], target, bad)
        assert e.value.argument == "period_range"


def test_friction_isolator_whose_force_overflows():
    """FrictionIsolator(mu_max=2, Q=1e308).force(0.13) returned -inf."""
    from mrctl import structures

    with pytest.raises(ex.ParameterError) as e:
        structures.FrictionIsolator(mu_max=2.0, delta_mu=0.0, nu=0.0, Q=1e308)
    assert e.value.argument == "Q"
    assert np.isfinite(structures.FrictionIsolator(0.185, 0.09, 2.0, 1e300).force([1.0])).all()


# --- find of the fifth soak run ----------------------------------------------------------
def test_lmi_without_disturbance_input():
    """B2 = 0: the auto scaling took 1 / 1e-300 for its disturbance scale and
    (s_w / s_c)^2 raised a builtin OverflowError; now a ParameterError naming B2, and a
    zero column no longer sets a scale (`mrctl.lmi.scaling.auto_scaling`)."""
    from mrctl.lmi import mixed_h2_hinf_sof
    from mrctl.lmi.problem import Plant
    from mrctl.lmi.scaling import auto_scaling

    A = np.array([[0.12573022, -0.13210486], [0.64042265, 0.10490012]])
    args = [A, [[-0.53566937], [0.36159505]], np.zeros((2, 1)), [[-0.70373524, -1.26542147]],
            [[0.0]], [[0.0]], [[-2.32503077, -0.21879166]], [[0.0]], np.eye(2), np.eye(1)]
    with pytest.raises(ex.ParameterError) as e:
        mixed_h2_hinf_sof(*args, mode="hinf")
    assert e.value.argument == "B2"
    names = ("A", "B1", "B2", "C1", "D11", "D12", "C2", "D21", "S1", "S2")
    sc = auto_scaling(Plant(**dict(zip(names, args))), states="uniform")
    assert sc.sw == 1.0 and np.isfinite((sc.sw / sc.sc) ** 2)


# --- finds of the sixth soak run ---------------------------------------------------------
def test_hinf_norm_whose_gain_squared_overflows():
    """hinf_norm with D = 1.34e154: gamma ** 2 raised a builtin OverflowError."""
    from mrctl.lmi.verify import hinf_norm

    A = np.array([[0.00123015, 0.29874554], [-0.27413786, -0.89059184]])
    with pytest.raises(ex.ParameterError) as e:
        hinf_norm(A, [[-0.45467079], [-0.99164655]], [[-0.49220652, -0.6204749]],
                  [[1.3407807661786443e154]])
    assert e.value.argument == "A"


def test_spectrum_of_a_step_of_1e308():
    """response_spectrum(a, 1.0, 0.0, dt=1e308): psa came back NaN."""
    rng = np.random.default_rng(0)
    with pytest.raises(ex.ParameterError, match="overflows") as e:
        records.response_spectrum(rng.standard_normal(60), 1.0, 0.0, dt=1e308)
    assert e.value.argument == "record"
