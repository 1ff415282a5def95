"""LTI interop (issue 12): structures as python-control / scipy systems, controllers from
python-control / scipy systems (`LinearFeedback.from_lti`, `qft.Compensator.from_lti`),
checked against python-control and scipy: frequency responses, the discretizations'
defining identities (Tustin's frequency warping, ZOH exact at the samples), step
responses, and the Rust loop running the discretized system."""

from __future__ import annotations

import control
import numpy as np
import pytest
import scipy.signal
from ctl_common import core_commands, random_measurements

from mrctl import structures
from mrctl.controllers import LinearFeedback
from mrctl.controllers.lti_interop import discrete_matrices, sampling_time
from mrctl.exceptions import ParameterError, SettingError, ShapeError
from mrctl.qft import Compensator

T = 1e-3


def freq(A, B, C, D, s):
    """``C (s I - A)^-1 B + D`` at each ``s``, shape ``(len(s), n_out, n_in)``."""
    n = A.shape[0]
    return np.array([C @ np.linalg.solve(si * np.eye(n) - A, B) + D for si in s])


LAG_LEAD = (np.polymul([1.0, 30.0], [1.0, 4.0, 400.0]) * 50.0,
            np.polymul(np.polymul([1.0, 2.0], [1.0, 300.0]), [1.0, 12.0, 900.0]))


def lag_lead() -> scipy.signal.StateSpace:
    """A stable 4th-order SISO compensator with poles from 2 to 300 rad/s."""
    return scipy.signal.TransferFunction(*LAG_LEAD).to_ss()


# ----------------------------------------------------------------- structures as LTI


@pytest.mark.filterwarnings("ignore::scipy.signal.BadCoefficients")
@pytest.mark.parametrize("preset", ["three_story", "six_story"])
def test_structure_as_control_and_scipy_systems(preset):
    s = getattr(structures.presets, preset)()
    outs = ["drift", "acceleration", "damper_velocity"]
    ss = s.to_state_space(outs)
    csys, ssys = s.to_control(outs), s.to_scipy(outs)
    n, nd = s.n_dof, s.n_dampers
    assert csys.input_labels == ["ag"] + [f"f[{j}]" for j in range(nd)]
    assert csys.output_labels[:n] == [f"drift[{i}]" for i in range(n)]
    assert csys.output_labels[n:2 * n] == [f"acc[{i}]" for i in range(n)]
    assert csys.output_labels[2 * n:] == [f"stroke_velocity[{j}]" for j in range(nd)]
    w = 2 * np.pi * np.geomspace(0.1, 30, 60)
    want = freq(ss.A, ss.B, ss.C, ss.D, 1j * w)
    got_c = np.moveaxis(csys.frequency_response(w).complex, -1, 0)
    _, got_s = zip(*(scipy.signal.freqresp(
        scipy.signal.StateSpace(ssys.A, ssys.B[:, [j]], ssys.C[[i]], ssys.D[[i]][:, [j]]), w)
        for i in range(ss.C.shape[0]) for j in range(ss.B.shape[1])))
    got_s = np.array(got_s).T.reshape(len(w), ss.C.shape[0], ss.B.shape[1])
    scale = np.abs(want).max(axis=0, keepdims=True)
    assert np.max(np.abs(got_c - want) / scale) < 1e-9
    # scipy evaluates a state space through its transfer-function coefficients
    # (badly conditioned for a lightly damped building): a looser bound.
    assert np.max(np.abs(got_s - want) / scale) < 1e-6
    # Static response to a constant ground acceleration: K q = -M L_s a_g.
    q0 = -np.linalg.solve(s.K, s.M @ s.L_s)
    dc = csys.dcgain()[:n, 0]
    assert np.allclose(dc, s.drift_matrix @ q0, rtol=1e-9, atol=0)
    # Resonance: the first drift's response peaks at the first natural frequency.
    f1 = s.modes().frequencies[0]
    w = 2 * np.pi * np.linspace(0.8 * f1, 1.2 * f1, 4001)
    mag = np.abs(csys[0, 0].frequency_response(w).complex).ravel()
    assert abs(w[np.argmax(mag)] / (2 * np.pi) - f1) < 0.01 * f1


def test_structure_step_responses_agree():
    s = structures.presets.three_story()
    csys, ssys = s.to_control(["drift"]), s.to_scipy(["drift"])
    t = np.linspace(0, 5, 5001)
    yc = control.step_response(csys[0, 0], t).outputs
    _, ys = scipy.signal.step(scipy.signal.StateSpace(ssys.A, ssys.B[:, [0]], ssys.C[[0]],
                                                      ssys.D[[0]][:, [0]]), T=t)
    assert np.max(np.abs(yc - ys)) < 1e-8 * np.max(np.abs(ys))
    # The step of a_g overshoots the static drift (light damping: about twice it).
    q0 = (s.drift_matrix @ -np.linalg.solve(s.K, s.M @ s.L_s))[0]
    assert 1.8 < ys.min() / q0 < 2.0


def test_absolute_coordinates_names():
    s = structures.presets.three_story()
    sys = s.to_control(["displacement"], coordinates="absolute")
    assert sys.input_labels[:2] == ["xg", "vg"]
    assert sys.state_labels[0] == "qa[0]" and sys.state_labels[3] == "qad[0]"


# ----------------------------------------------------------------- discretizations


def test_tustin_is_the_bilinear_map_and_agrees_with_python_control():
    sysc = lag_lead()
    A, B, C, D = discrete_matrices(sysc, T, "tustin")
    w = np.geomspace(0.5, 0.9 * np.pi / T, 50)
    z = np.exp(1j * w * T)
    hd = freq(A, B, C, D, z)[:, 0, 0]
    # Tustin: H_d(e^{jwT}) = H_c(j (2/T) tan(wT/2)) exactly.
    hc = freq(sysc.A, sysc.B, sysc.C, sysc.D, 1j * (2 / T) * np.tan(w * T / 2))[:, 0, 0]
    assert np.max(np.abs(hd - hc) / np.abs(hc)) < 1e-9
    ref = control.sample_system(control.ss(sysc.A, sysc.B, sysc.C, sysc.D), T, "tustin")
    href = ref.frequency_response(w).complex.ravel()
    assert np.max(np.abs(hd - href) / np.abs(href)) < 1e-9
    # Prewarped: exact at w0, and as python-control's prewarp.
    w0 = 2 * np.pi * 120.0
    Ap, Bp, Cp, Dp = discrete_matrices(sysc, T, "tustin", prewarp=w0)
    hp = freq(Ap, Bp, Cp, Dp, [np.exp(1j * w0 * T)])[0, 0, 0]
    hc0 = freq(sysc.A, sysc.B, sysc.C, sysc.D, [1j * w0])[0, 0, 0]
    assert abs(hp - hc0) < 1e-10 * abs(hc0)
    refp = control.sample_system(control.ss(sysc.A, sysc.B, sysc.C, sysc.D), T, "tustin",
                                 prewarp_frequency=w0)
    hrefp = refp.frequency_response(w).complex.ravel()
    assert np.max(np.abs(freq(Ap, Bp, Cp, Dp, z)[:, 0, 0] - hrefp) / np.abs(hrefp)) < 1e-9


def test_zoh_is_exact_at_the_samples():
    sysc = lag_lead()
    A, B, C, D = discrete_matrices(sysc, T, "zoh")
    k = 2000
    t = np.arange(k) * T
    _, yc = scipy.signal.step(sysc, T=t)
    x, yd = np.zeros(A.shape[0]), np.zeros(k)
    for i in range(k):
        yd[i] = (C @ x + D[:, 0])[0]
        x = A @ x + B[:, 0]
    assert np.max(np.abs(yd - yc)) < 1e-9 * np.max(np.abs(yc))
    ref = control.sample_system(control.ss(sysc.A, sysc.B, sysc.C, sysc.D), T, "zoh")
    w = np.geomspace(0.5, 0.9 * np.pi / T, 40)
    hd = freq(A, B, C, D, np.exp(1j * w * T))[:, 0, 0]
    href = ref.frequency_response(w).complex.ravel()
    assert np.max(np.abs(hd - href) / np.abs(href)) < 1e-9


@pytest.mark.parametrize("form", ["control-ss", "control-tf", "scipy-ss", "scipy-tf",
                                  "scipy-zpk"])
def test_every_form_gives_the_same_discrete_response(form):
    sysc = lag_lead()
    num, den = LAG_LEAD
    sys = {"control-ss": lambda: control.ss(sysc.A, sysc.B, sysc.C, sysc.D),
           "control-tf": lambda: control.tf(num, den),
           "scipy-ss": lambda: sysc,
           "scipy-tf": lambda: scipy.signal.TransferFunction(num, den),
           "scipy-zpk": lambda: scipy.signal.TransferFunction(num, den).to_zpk()}[form]()
    w = np.geomspace(1.0, 1000.0, 30)
    z = np.exp(1j * w * T)
    want = freq(*discrete_matrices(sysc, T, "zoh"), z)[:, 0, 0]
    got = freq(*discrete_matrices(sys, T, "zoh"), z)[:, 0, 0]
    assert np.max(np.abs(got - want) / np.abs(want)) < 1e-8


def test_discrete_systems_are_checked_against_the_period():
    sysc = lag_lead()
    Ad, Bd, Cd, Dd, _ = scipy.signal.cont2discrete((sysc.A, sysc.B, sysc.C, sysc.D), T, "zoh")
    for sys in (control.ss(Ad, Bd, Cd, Dd, T), scipy.signal.dlti(Ad, Bd, Cd, Dd, dt=T),
                control.ss(Ad, Bd, Cd, Dd, True)):
        assert sampling_time(sys) in (T, True)
        A, B, C, D = discrete_matrices(sys, T, "tustin")  # method ignored: already discrete
        assert np.array_equal(A, Ad) and np.array_equal(D, Dd)
    for sys in (control.ss(Ad, Bd, Cd, Dd, 2 * T), scipy.signal.dlti(Ad, Bd, Cd, Dd, dt=5e-4)):
        with pytest.raises(SettingError, match="sampling time") as e:
            discrete_matrices(sys, T)
        assert e.value.argument == "period"


def test_bad_input_is_named():
    sysc = lag_lead()
    for args, err, arg in [((np.eye(2), T), ParameterError, "sys"),
                           (("not a system", T), ParameterError, "sys"),
                           ((sysc, 0.0), SettingError, "period"),
                           ((sysc, "x"), SettingError, "period"),
                           ((sysc, T, "euler"), SettingError, "method"),
                           ((sysc, T, "zoh", 10.0), SettingError, "prewarp"),
                           ((sysc, T, "tustin", 1e5), SettingError, "prewarp")]:
        with pytest.raises(err) as e:
            discrete_matrices(*args)
        assert e.value.argument == arg, args


# ----------------------------------------------------------------- controllers from LTI


def test_from_lti_runs_the_discretized_system_in_the_loop():
    """The Rust LinearFeedback built from a python-control system gives, sample by
    sample, python-control's own simulation of the discretized system."""
    s = structures.presets.three_story()
    sysc = lag_lead()
    # Two inputs (drift 0, acceleration 2) -> one force.
    B2 = np.hstack([sysc.B, 0.3 * sysc.B])
    D2 = np.hstack([sysc.D, 0.3 * sysc.D])
    sys = control.ss(sysc.A, B2, sysc.C, D2, inputs=["drift[0]", "acc[2]"], outputs=["f"])
    c = LinearFeedback.from_lti(sys, T, "tustin", law="direct")
    assert c.outputs == [("drift", 0), ("acc", 2)]
    m = random_measurements(3, 1, seed=5)
    got = core_commands(c, s, m, period=T)[:, 0]
    y = np.vstack([m["q"][:, 0], m["acc"][:, 2]])
    ref = control.sample_system(sys, T, "tustin")
    want = control.forced_response(ref, U=y).outputs
    assert np.max(np.abs(got - want)) <= 1e-9 * np.max(np.abs(want))


def test_from_lti_needs_outputs_when_the_system_does_not_name_them():
    with pytest.raises(SettingError) as e:
        LinearFeedback.from_lti(lag_lead(), T, law="direct")
    assert e.value.argument == "outputs"
    with pytest.raises(SettingError) as e:
        LinearFeedback.from_lti(control.ss([], [], [], [[1.0]], inputs=["u"]), T, law="direct")
    assert e.value.argument == "outputs"
    c = LinearFeedback.from_lti(control.ss([], [], [], [[2.0]], inputs=["ag"]), T,
                                law="direct")
    assert c.outputs == [("ag", 0)] and c.D.tolist() == [[2.0]]
    with pytest.raises(ShapeError):  # two inputs, one output named
        LinearFeedback.from_lti(control.ss([], [], [], [[1.0, 2.0]]), T, law="direct",
                                outputs=[("qd", 0)])


def test_qft_compensator_from_lti():
    num, den = [0.5, 2.0, 1.0], [0.01, 1.0, 3.0, 2.0]
    for sys in (control.tf(num, den), scipy.signal.TransferFunction(num, den)):
        G = Compensator.from_lti(sys, name="G")  # scipy normalizes den[0] to 1
        assert np.allclose(G.num / G.den[0], np.divide(num, den[0]), rtol=1e-14, atol=0)
        assert np.allclose(G.den / G.den[0], np.divide(den, den[0]), rtol=1e-14, atol=0)
    ss = scipy.signal.TransferFunction(num, den).to_ss()
    G = Compensator.from_lti(control.ss(ss.A, ss.B, ss.C, ss.D))
    w = np.geomspace(0.1, 1e3, 25)
    want = np.polyval(num, 1j * w) / np.polyval(den, 1j * w)
    assert np.max(np.abs(G.freqresp(w) - want) / np.abs(want)) < 1e-10
    with pytest.raises(ParameterError) as e:
        Compensator.from_lti(control.tf(num, den, 1e-3))
    assert e.value.argument == "sys"
    with pytest.raises(ShapeError) as e:
        Compensator.from_lti(control.ss(np.eye(1) * -1, np.ones((1, 2)), np.ones((1, 1)),
                                        np.zeros((1, 2))))
    assert e.value.argument == "sys"
