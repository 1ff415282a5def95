"""mrctl.identify.data: the test-data type, loaders, velocity, and bad input."""

import numpy as np
import pytest

from mrctl.exceptions import (
    ConvergenceError,
    NonFiniteError,
    ParameterError,
    ShapeError,
    TimeVectorError,
    UnitsError,
)
from mrctl.identify import data as idd
from mrctl.identify.fit import FitWarning, fit


@pytest.fixture(scope="module")
def utfsm(shared_file):
    """The UTFSM 2022 sinusoidal tests (folder)."""
    return shared_file("mr_damper", "utfsm2022_sinusoidal")


@pytest.fixture(scope="module")
def dyke(shared_file):
    """Dyke's 1996 prototype under white noise (CSV)."""
    return shared_file("mr_damper", "dyke1996_prototype_white_noise", "ranran_50_converted.csv")


def _sine(n=400, dt=0.005, amp=0.01, freq=1.0):
    t = np.arange(n) * dt
    w = 2 * np.pi * freq
    return t, amp * np.sin(w * t), amp * w * np.cos(w * t)


def test_units_and_columns_of_a_text_file(tmp_path):
    t, x, xd = _sine()
    f = 1000 * np.tanh(xd / 0.01)
    p = tmp_path / "test.txt"
    np.savetxt(p, np.column_stack([t, 1e3 * x, 1e3 * xd, f / 1e3]))
    d = idd.load(p, "t,x,xdot,f", "s,mm,mm/s,kN", current=0.5)
    assert d.command == "current" and d.command_level == 0.5
    np.testing.assert_allclose(d.x, x, rtol=1e-6, atol=1e-12)
    np.testing.assert_allclose(d.f, f, rtol=1e-6, atol=1e-9)


def test_csv_header_mapping_and_velocity_by_central_differences(tmp_path):
    t, x, xd = _sine(n=2000, dt=0.001, freq=2.0)
    p = tmp_path / "test.csv"
    with open(p, "w") as fh:
        fh.write("time,disp,volt,force\n")
        for row in zip(t, 100 * x, 1.5 + 0 * t, 50 * xd):
            fh.write(",".join(f"{v:.9g}" for v in row) + "\n")
    d = idd.load(p, "t=time,x=disp,v=volt,f=force", "s,cm,V,N")
    assert "central differences" in d.meta["velocity"]
    inner = slice(100, -100)  # the zero-phase filter's edges
    # 4th-order Butterworth at 80 Hz on a 2 Hz sine: gain 1 - 1e-9; central difference
    # error (w dt)^2 / 6 = 2.6e-5 relative.
    np.testing.assert_allclose(d.xdot[inner], xd[inner], rtol=0, atol=1e-4 * np.max(xd))


def test_bad_input_gives_clear_errors(tmp_path):
    t, x, xd = _sine()
    f = 100 * xd
    with pytest.raises(ShapeError, match="equal lengths"):
        idd.DamperTest(t=t, x=x[:-1], xdot=xd, f=f, v=0.0)
    tt = t.copy()
    tt[10] = tt[9]
    with pytest.raises(TimeVectorError, match="not strictly increasing"):
        idd.DamperTest(t=tt, x=x, xdot=xd, f=f, v=0.0)
    with pytest.raises(ParameterError, match="zero motion"):
        idd.DamperTest(t=t, x=0 * x, xdot=0 * xd, f=f, v=0.0)
    bad = f.copy()
    bad[3] = np.nan
    with pytest.raises(NonFiniteError):
        idd.DamperTest(t=t, x=x, xdot=xd, f=bad, v=0.0)
    p = tmp_path / "a.txt"
    np.savetxt(p, np.column_stack([t, x, xd, f]))
    with pytest.raises(UnitsError, match="one unit per column"):
        idd.load(p, "t,x,xdot,f", "s,mm,mm/s", voltage=0.0)
    with pytest.raises(UnitsError, match="no unit given for column `f`"):
        idd.load(p, "t,x,xdot,f", {"t": "s", "x": "m", "xdot": "m/s"}, voltage=0.0)
    with pytest.raises(UnitsError, match="not a unit of `x`"):
        idd.load(p, "t,x,xdot,f", "s,furlong,mm/s,N", voltage=0.0)
    with pytest.raises(ParameterError, match="no command"):
        idd.load(p, "t,x,xdot,f", "s,m,m/s,N")
    ragged = tmp_path / "ragged.csv"
    ragged.write_text("t,x,f\n0,0,1\n1,1,2\n2,2\n3,3,3\n")
    with pytest.raises(ShapeError, match="mismatched column lengths"):
        idd.load(ragged, "t,x,f", "s,m,N", voltage=0.0)


def test_non_convergence_is_reported_with_status():
    t, x, xd = _sine(n=300)
    f = 300 * np.tanh(xd / 0.005) + 2000 * xd
    d = idd.DamperTest(t=t, x=x, xdot=xd, f=f, v=0.0)
    with pytest.warns(FitWarning, match="did not converge"):
        r = fit("bouc-wen", d, starts=1, start_nfev=2, max_nfev=2)
    assert not r.converged and r.status == 0 and np.isfinite(r.E_t)
    with pytest.raises(ConvergenceError) as info:
        fit("bouc-wen", d, starts=1, start_nfev=2, max_nfev=2, on_failure="raise")
    assert info.value.status == 0 and info.value.best.E_t == pytest.approx(r.E_t)


def test_real_loaders(utfsm, dyke):
    d = idd.load_utfsm(utfsm / "25mm0x5Hz1A.txt")
    assert d.command == "current" and d.command_level == 1.0
    assert d.meta["case"] == "25mm0x5Hz" and d.meta["amplitude"] == pytest.approx(0.025)
    assert 0.024 < np.max(d.x) < 0.025 and 1400 < np.max(d.f) < 1600
    tests = idd.load_utfsm_set(utfsm)
    assert len(tests) == 30
    train, val = idd.split_cases(tests, ["2mm5Hz"])
    assert len(val) == 5 and len(train) == 25
    dyke = idd.load_dyke(dyke, decimate=10)
    assert dyke.dt == pytest.approx(10 / 3004.8, rel=1e-9)
    assert dyke.command == "voltage" and dyke.command_level is None
    assert -0.5 < dyke.v.min() and dyke.v.max() < 2.8  # the raw command spans -0.43-2.69 V


def test_global_stage_and_loop_plot(tmp_path):
    """Differential evolution over the bounds then least squares; the loop plot file."""
    from mrctl.identify.table import plot_loops

    t, x, xd = _sine(n=400, freq=2.0)
    f = 300 * np.sign(xd) + 2000 * xd + 20
    d = idd.DamperTest(t=t, x=x, xdot=xd, f=f, v=0.0)
    r = fit("bingham", d, starts=1, global_stage="de", de_maxiter=5,
            initial={"f_ca": 10.0, "c_0a": 10.0})
    assert r.converged and r.E_t < 1e-6
    assert r.coordinates["f_ca"] == pytest.approx(300, rel=1e-6)
    out = tmp_path / "loops.png"
    plot_loops(d, {"bingham": r.predict(d)}, out)
    assert out.stat().st_size > 1000
