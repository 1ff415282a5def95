"""Issue 16, the finds of the second pass, one reproducer each: lmi's LinAlgError,
unvalidated QFT weights, h2hinf's order of checks, Dask scheduler addresses and TLS."""

from __future__ import annotations

import numpy as np
import pytest
from click.testing import CliRunner

from mrctl import exceptions as ex
from mrctl import qft
from mrctl.batch.scheduler import check_address, tls_security
from mrctl.cli.main import cli


def _plant(rng: np.random.Generator, B1: np.ndarray | None = None) -> list[np.ndarray]:
    n, m, q, r, p = 2, 1, 1, 1, 1
    return [rng.standard_normal((n, n)), rng.standard_normal((n, m)) if B1 is None else B1,
            rng.standard_normal((n, q)), rng.standard_normal((r, n)), np.zeros((r, m)),
            np.zeros((r, q)), rng.standard_normal((p, n)), np.zeros((p, m)), np.eye(n),
            np.eye(m)]


def test_lmi_singular_solver_point_is_a_mrctl_error():
    """A plant with no control input (B1 = 0): the solver's point has a singular X1hat,
    so the gain 7.28 does not exist; that was a numpy LinAlgError."""
    from mrctl.lmi import mixed_h2_hinf_sof

    args = _plant(np.random.default_rng(1), B1=np.zeros((2, 1)))
    with pytest.raises((ex.InfeasibleDesign, ex.DesignVerificationError)):
        mixed_h2_hinf_sof(*args, mode="mixed")


def test_lmi_x0_and_gamma_are_checked_by_name():
    from mrctl.lmi import mixed_h2_hinf_sof

    args = _plant(np.random.default_rng(2))
    for x0, words in (("x", "not a numeric array"), ([1j, 1.0], "complex"),
                      ([True, False], "booleans")):
        with pytest.raises(ex.ShapeError, match=words) as e:
            mixed_h2_hinf_sof(*args, x0=x0)
        assert e.value.argument == "x0"
    for gamma in ("x", True, 1 + 1j, -1.0, float("nan")):
        with pytest.raises(ex.ParameterError) as e:
            mixed_h2_hinf_sof(*args, x0=[1.0, 1.0], gamma=gamma)
        assert e.value.argument == "gamma"


@pytest.mark.parametrize("W", ["x", True, 1 + 2j, None, [1.0], -1.0, 0.0, float("inf")])
def test_qft_weights_are_validated(W):
    with pytest.raises((ex.ParameterError, ex.NonFiniteError)) as e:
        qft.InputDisturbance(W)
    assert e.value.argument == "W"
    spec = qft.OutputDisturbance(lambda w: "high")
    with pytest.raises(ex.ParameterError, match=r"W\(2.0\)"):
        spec.weight(2.0)
    with pytest.raises(ex.ParameterError) as e:
        qft.Tracking("x", 1.0)
    assert e.value.argument == "upper"
    assert qft.InputDisturbance(np.float64(2.0)).weight(1.0) == 2.0


def test_h2hinf_checks_cheap_arguments_before_the_design(monkeypatch):
    """``dt = -5e-4`` (or a bad period, eps, f_max, design) is refused before the LMI
    design of `gain` runs: the design is replaced by one that fails the test."""
    from mrctl import controllers
    from mrctl.controllers import h2hinf
    from mrctl.dampers import presets as dp
    from mrctl.structures import presets

    def no_design(*a, **k):
        raise AssertionError("the LMI design ran before the arguments were checked")

    monkeypatch.setattr(h2hinf, "_lmi_gain", no_design)
    s, d = presets.three_story(), [dp.rd1005()]
    for name in ("h2hinf-model", "h2hinf-clipped"):
        with pytest.raises(ex.SettingError) as e:
            controllers.make(name, s, d, dt=-5e-4)
        assert e.value.argument == "dt"
        with pytest.raises(ex.SettingError) as e:
            controllers.make(name, s, d, period="x")
        assert e.value.argument == "period"
    with pytest.raises(ex.ParameterError) as e:
        h2hinf.H2Hinf(s, d, law="model", eps=-1.0)
    assert e.value.argument == "eps"
    with pytest.raises(ex.ParameterError) as e:
        h2hinf.H2Hinf(s, d, law="clipped", f_max=True)
    assert e.value.argument == "f_max"
    with pytest.raises(ex.ParameterError) as e:
        h2hinf.H2Hinf(s, d, law="model", design="nope")
    assert e.value.argument == "design"
    with pytest.raises(ex.ParameterError) as e:
        h2hinf.H2Hinf("three-story", d, law="model")
    assert e.value.argument == "structure"


@pytest.mark.parametrize("address", ["tcp://h:99999", "tcp://h:x", "tcp://h:0", "tcp://h:",
                                     "tcp://:8786", "ftp://h:1", "tcp://h:8786/x", "", 5,
                                     "tcp://h 1"])
def test_bad_scheduler_addresses_are_refused_at_once(address):
    with pytest.raises(ex.SettingError) as e:
        check_address(address)
    assert e.value.argument == "scheduler"


def test_scheduler_addresses_that_dask_takes():
    for a in ("tcp://127.0.0.1:8786", "h:8786", "tls://host:1", "tcp://[::1]:8786",
              "inproc://x", "tcp://host"):
        assert check_address(a) == a


def test_batch_scheduler_and_tls_on_the_command_line(tmp_path):
    run = CliRunner().invoke
    r = run(cli, ["batch", "three-story-monte-carlo", "--scheduler", "tcp://localhost:99999",
                  "--no-progress"])
    assert r.exit_code == 2 and "port must be an integer in 1-65535" in r.stderr
    r = run(cli, ["batch", "three-story-monte-carlo", "--tls-cert", "c.pem"])
    assert r.exit_code == 2 and "apply to a --scheduler" in r.stderr
    r = run(cli, ["batch", "three-story-monte-carlo", "--scheduler", "tls://h:1",
                  "--tls-ca-file", str(tmp_path), "--tls-cert", str(tmp_path)])
    assert r.exit_code == 2 and "is a directory" in r.stderr
    r = run(cli, ["ida", "three-story-passive-on-el-centro", "--scheduler", "tcp://h:70000"])
    assert r.exit_code == 2 and "port must be" in r.stderr
    with pytest.raises(ex.SettingError, match="CA file and the client certificate"):
        tls_security(None, "cert.pem", None)
    assert tls_security(None, None, None) is None
    with pytest.raises(ex.FileMissingError):
        tls_security(tmp_path / "ca.pem", tmp_path / "cert.pem", None)
