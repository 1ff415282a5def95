"""Linear structures: presets against the seed, damping builders, validation, state space."""

import numpy as np
import pytest
import scipy.linalg as sla
from reference import shear_building as ref
from scipy.signal import lsim

from mrctl import structures as st
from mrctl.exceptions import NonFiniteError, ParameterError, ShapeError
from mrctl.structures import presets


def ground_motion(duration=10.0, dt=0.01, seed=3, amp=3.0):
    """A seeded band-limited ground acceleration (m/s^2) with a smooth envelope."""
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, duration + 0.5 * dt, dt)
    f = rng.uniform(0.5, 8.0, 12)
    ph = rng.uniform(0, 2 * np.pi, 12)
    a = np.sin(2 * np.pi * np.outer(t, f) + ph).sum(axis=1)
    env = np.sin(np.pi * t / duration) ** 2
    return t, amp * env * a / np.abs(a).max()


# ---------------------------------------------------------------- presets vs the seed
def test_three_story_frequencies_and_damping():
    s = presets.three_story()
    m = s.modes()
    # SPEC-NOTES 1 (K in kN/m): 1.094 / 3.169 / 4.738 Hz; seed 4.3.3: 1.09 / 3.17 / 4.74 Hz.
    np.testing.assert_allclose(m.frequencies, [1.094, 3.169, 4.738], atol=5e-4)
    np.testing.assert_allclose(m.frequencies, [1.09, 3.17, 4.74], atol=5e-3)
    # Seed: 0.31 / 0.62 / 0.63 %, printed to 0.01 %.
    np.testing.assert_allclose(100 * m.damping_ratios, [0.31, 0.62, 0.63], atol=5e-3)
    np.testing.assert_array_equal(s.G_s, [[-1.0], [0.0], [0.0]])  # 4.19
    np.testing.assert_array_equal(s.D_s, [[1.0, 0.0, 0.0]])
    np.testing.assert_array_equal(s.L_s, [1.0, 1.0, 1.0])
    assert s.coordinates == "relative"
    assert s.K[0, 0] == 9932e3 and s.C[0, 0] == 7243.2 and s.M[2, 2] == 20253.0
    assert not m.classical  # the printed C is not of Caughey form


def test_six_story_frequencies_and_modal_damping():
    s = presets.six_story()
    m = s.modes()
    # SPEC-NOTES 14: 1.33 / 3.91 / 6.27 / 8.26 / 9.77 / 10.72 Hz.
    np.testing.assert_allclose(m.frequencies, [1.33, 3.91, 6.27, 8.26, 9.77, 10.72],
                               atol=5e-3)
    # C from the measured h_e (4.2): the ratios come back from the poles exactly.
    np.testing.assert_allclose(m.damping_ratios, [0.0138, 0.0071, 0.0064, 0.0056, 0.0048,
                                                  0.0091], rtol=0, atol=1e-9)
    assert m.classical
    np.testing.assert_allclose(s.M, 22.7 * np.eye(6), rtol=1e-14)
    assert s.K[5, 5] == pytest.approx(27300.0, rel=1e-14)
    # 4.13 places the dampers' forces on floors 1 and 2 (resisting force: -1, 6.12-6.13).
    expected = np.zeros((6, 2))
    expected[0, 0] = expected[1, 1] = -1.0
    np.testing.assert_array_equal(s.G_s, expected)
    between = presets.six_story(dampers=[(0, 1), (1, 2)])
    np.testing.assert_array_equal(between.G_s[:3], [[-1, 1], [0, -1], [0, 0]])


def test_base_isolated_linear_part():
    s = presets.base_isolated()
    m0, k0 = 6e5, 1.184e7
    assert s.coordinates == "absolute" and s.n_dof == 11 and s.dampers == ((0, 1),)
    np.testing.assert_array_equal(np.diag(s.M), np.full(11, m0))
    k = np.concatenate([[k0], np.linspace(9e8, 4.5e8, 10)])
    c = 2 * 0.05 * np.sqrt(k * m0)
    c[0] = 2 * 0.1 * np.sqrt(k0 * 11 * m0)
    # Ground enters at the base only (4.4): C L_s = [c_0, 0...], K L_s = [k_0, 0...].
    np.testing.assert_allclose(s.K @ s.L_s, np.r_[k0, np.zeros(10)], atol=1e-6)
    np.testing.assert_allclose(s.C @ s.L_s, np.r_[c[0], np.zeros(10)], atol=1e-8)
    # Coupling of 4.1 / 4.5: the base-floor-1 spring and dashpot are k_1 = 9e8, c_1.
    assert s.K[0, 1] == -9e8 and s.C[0, 1] == pytest.approx(-c[1], rel=1e-14)
    assert s.K[10, 10] == 4.5e8 and s.C[10, 10] == pytest.approx(c[10], rel=1e-14)
    m = s.modes()
    # Isolation mode. Rigid superstructure: w_b^2 = k_0 / m_T. Flexibilities add
    # (base spring + fixed-base superstructure), so by Weyl's inequality
    # 1/w_b^2 <= 1/w_1^2 <= 1/w_b^2 + 1/w_fixed^2.
    f_b = np.sqrt(k0 / (11 * m0)) / (2 * np.pi)
    f_fixed = np.sqrt(sla.eigh(s.K[1:, 1:], s.M[1:, 1:], eigvals_only=True)[0]) / (2 * np.pi)
    assert f_fixed == pytest.approx(0.8405, abs=1e-4)
    lower = (f_b**-2 + f_fixed**-2) ** -0.5
    assert lower < m.frequencies[0] < f_b
    assert m.frequencies[0] == pytest.approx(0.2081, abs=1e-4)
    # The isolation mode carries nearly all the mass and about zeta_0 = 0.1 (0.093:
    # the base moves a little less than the floors, and c_0 only acts on the base).
    assert m.effective_masses[0] / s.total_mass > 0.99
    assert 0.09 < m.damping_ratios[0] < 0.1
    assert s.weight == pytest.approx(9.80665 * 6.6e6, rel=1e-14)


def test_friction_isolator_formula():
    iso = presets.base_isolator()
    Q = 9.80665 * 10 * 6e5  # SPEC-NOTES 4, the seed's sum over the 10 floors
    assert iso.Q == pytest.approx(Q, rel=1e-15)
    v = np.array([-2.0, -0.3, -1e-6, 0.0, 1e-6, 0.05, 0.3, 1.0, 10.0])
    expected = -np.sign(v) * (0.185 - 0.09 * np.exp(-2.0 * np.abs(v))) * Q  # 4.3
    np.testing.assert_allclose(iso.force(v), expected, rtol=1e-15)
    assert iso.force(1e-12) == pytest.approx(-0.095 * Q, rel=1e-10)  # mu at rest
    assert iso.force(-50.0) == pytest.approx(0.185 * Q, rel=1e-15)  # mu_max
    assert float(iso.force(0.0)) == 0.0
    with pytest.raises(ParameterError) as e:
        st.FrictionIsolator(mu_max=0.1, delta_mu=0.2, nu=2.0, Q=1.0)
    assert e.value.argument == "delta_mu"
    with pytest.raises(ParameterError) as e:
        st.FrictionIsolator(mu_max=0.1, delta_mu=0.05, nu=2.0, Q=-1.0)
    assert e.value.argument == "Q"


def test_preset_registry():
    assert set(presets.PRESETS) == {"three-story", "six-story", "six-story-yielding",
                                    "base-isolated"}
    assert presets.get("six-story").n_dampers == 2
    with pytest.raises(ParameterError) as e:
        presets.get("suspension")
    assert e.value.argument == "name"


# ---------------------------------------------------------------- damping builders
MASSES = [3.1e5, 2.9e5, 2.6e5, 2.2e5]
STIFF = [4.0e8, 3.5e8, 3.0e8, 2.2e8]


def test_rayleigh_gives_requested_ratios():
    s = st.shear_building(MASSES, STIFF, damping=st.Rayleigh(ratios=(0.02, 0.05), modes=(1, 3)))
    m = s.modes()
    assert m.classical
    assert m.damping_ratios[0] == pytest.approx(0.02, abs=1e-12)
    assert m.damping_ratios[2] == pytest.approx(0.05, abs=1e-12)
    assert 0.02 < m.damping_ratios[1] < 0.05  # zeta(w) between the anchors
    # By frequencies, and alpha/beta directly.
    f1, f2 = 1.5, 6.0
    r = st.Rayleigh(ratios=0.03, frequencies=(f1, f2))
    s2 = st.shear_building(MASSES, STIFF, damping=r)
    alpha, beta = r.coefficients(s2.M, s2.K)
    for f in (f1, f2):
        w = 2 * np.pi * f
        assert alpha / (2 * w) + beta * w / 2 == pytest.approx(0.03, rel=1e-13)
    s3 = st.shear_building(MASSES, STIFF, damping=st.Rayleigh(alpha=alpha, beta=beta))
    np.testing.assert_allclose(s3.C, s2.C, rtol=1e-14)
    w = 2 * np.pi * s2.modes().frequencies
    np.testing.assert_allclose(s2.modes().damping_ratios, alpha / (2 * w) + beta * w / 2,
                               rtol=1e-10)


def test_modal_and_story_damping():
    zeta = [0.01, 0.02, 0.035, 0.07]
    s = st.shear_building(MASSES, STIFF, damping=st.ModalDamping(zeta))
    np.testing.assert_allclose(s.modes().damping_ratios, zeta, rtol=0, atol=1e-12)
    np.testing.assert_allclose(s.modes().pole_frequencies, s.modes().frequencies, rtol=1e-12)
    s1 = st.shear_building(MASSES, STIFF, damping=st.ModalDamping(0.05))
    np.testing.assert_allclose(s1.modes().damping_ratios, 0.05, rtol=1e-12)
    c = [1e6, 2e6, 3e6, 4e6]
    sd = st.shear_building(MASSES, STIFF, damping=st.StoryDampers(c))
    expected = np.array([[3e6, -2e6, 0, 0], [-2e6, 5e6, -3e6, 0], [0, -3e6, 7e6, -4e6],
                         [0, 0, -4e6, 4e6]])
    np.testing.assert_array_equal(sd.C, expected)  # 4.7
    # Participation factors: effective masses sum to the total mass.
    assert s.modes().effective_masses.sum() == pytest.approx(sum(MASSES), rel=1e-12)


def test_non_classical_damping_poles():
    # 2 DOF, a dashpot in story 1 only: non-classical. Poles are the roots of
    # det(lambda^2 M + lambda C + K) = 0, expanded by hand.
    m1, m2, k1, k2, c1 = 2.0, 1.0, 300.0, 100.0, 8.0
    s = st.shear_building([m1, m2], [k1, k2], damping=st.StoryDampers([c1, 0.0]))
    m = s.modes()
    assert not m.classical
    roots = np.roots([m1 * m2, c1 * m2, (k1 + k2) * m2 + m1 * k2, c1 * k2,
                      (k1 + k2) * k2 - k2**2])
    up = np.sort_complex(roots[roots.imag > 0])
    up = up[np.argsort(np.abs(up))]
    np.testing.assert_allclose(m.poles[:, 0], up, rtol=1e-10)
    np.testing.assert_allclose(m.damping_ratios, -up.real / np.abs(up), rtol=1e-10)
    # Poles differ from the undamped frequencies when damping is non-classical.
    assert abs(m.pole_frequencies[0] - m.frequencies[0]) > 1e-4


def test_overdamped_mode():
    # One DOF with zeta = 2: two real poles, paired into one mode.
    s = st.from_matrices([[1.0]], [[4.0 * 10.0]], [[100.0]])
    m = s.modes()
    assert m.damping_ratios[0] == pytest.approx(2.0, rel=1e-12)
    assert m.pole_frequencies[0] == pytest.approx(10 / (2 * np.pi), rel=1e-12)
    assert m.damped_frequencies[0] == 0.0


# ---------------------------------------------------------------- validation
GOOD = dict(M=np.eye(2), C=np.zeros((2, 2)), K=np.array([[2.0, -1.0], [-1.0, 1.0]]))


@pytest.mark.parametrize(
    "change, exc, argument",
    [
        (dict(M=np.eye(3)), ShapeError, "C"),
        (dict(K=np.eye(3)), ShapeError, "K"),
        (dict(M=np.ones((2, 3))), ShapeError, "M"),
        (dict(C=np.zeros(2)), ShapeError, "C"),
        (dict(M=np.diag([1.0, -1.0])), ParameterError, "M"),
        (dict(M=np.array([[1.0, 2.0], [2.0, 1.0]])), ParameterError, "M"),
        (dict(K=np.array([[1.0, -1.0], [-1.0, 1.0]])), ParameterError, "K"),  # singular
        (dict(K=np.array([[2.0, -1.0], [-1.5, 1.0]])), ParameterError, "K"),  # asymmetric
        (dict(C=np.array([[1.0, -2.0], [-2.0, 1.0]])), ParameterError, "C"),  # indefinite
        (dict(C=np.array([[1.0, 0.5], [0.0, 1.0]])), ParameterError, "C"),
        (dict(K=np.array([[np.nan, -1.0], [-1.0, 1.0]])), NonFiniteError, "K"),
        (dict(M=np.diag([1.0, np.inf])), NonFiniteError, "M"),
        (dict(dampers=[(0, 3)]), ParameterError, "dampers"),
        (dict(dampers=[(-1, 1)]), ParameterError, "dampers"),
        (dict(dampers=[(1, 1)]), ParameterError, "dampers"),
        (dict(dampers=[(0, 1.5)]), ParameterError, "dampers"),
        (dict(dampers=[1]), ParameterError, "dampers"),
        (dict(L_s=[1.0, 1.0, 1.0]), ShapeError, "L_s"),
        (dict(coordinates="modal"), ParameterError, "coordinates"),
        (dict(floor_names=["a"]), ShapeError, "floor_names"),
    ],
)
def test_structure_validation(change, exc, argument):
    with pytest.raises(exc) as e:
        st.Structure(**{**GOOD, **change})
    assert e.value.argument == argument
    assert argument in str(e.value)


@pytest.mark.parametrize(
    "call, exc, argument",
    [
        (lambda: st.shear_building([1.0, -1.0], [1.0, 1.0], damping=None),
         ParameterError, "masses"),
        (lambda: st.shear_building([1.0, 1.0], [1.0, 0.0], damping=None),
         ParameterError, "stiffnesses"),
        (lambda: st.shear_building([1.0, 1.0], [1.0], damping=None), ShapeError, "stiffnesses"),
        (lambda: st.shear_building([1.0], [1.0], damping=0.05), ParameterError, "damping"),
        (lambda: st.shear_building([1.0, 1.0], [1.0, 1.0], damping=None, dampers=[(2, 3)]),
         ParameterError, "dampers"),
        (lambda: st.shear_building([1.0, 1.0], [1.0, 1.0], damping=st.ModalDamping([0.1] * 3)),
         ShapeError, "ratios"),
        (lambda: st.shear_building([1.0, 1.0], [1.0, 1.0], damping=st.StoryDampers([1.0])),
         ShapeError, "c"),
        (lambda: st.shear_building([1.0, 1.0], [1.0, 1.0],
                                   damping=st.Rayleigh(ratios=0.05, modes=(1, 3))),
         ParameterError, "modes"),
        (lambda: st.ModalDamping([0.1, -0.1]), ParameterError, "ratios"),
        (lambda: st.StoryDampers([1.0, -1.0]), ParameterError, "c"),
        (lambda: st.Rayleigh(alpha=0.1), ParameterError, "beta"),
        (lambda: st.Rayleigh(ratios=0.05), ParameterError, "ratios"),
        (lambda: st.Rayleigh(ratios=0.05, frequencies=(1.0, 1.0)), ParameterError,
         "frequencies"),
        (lambda: st.Rayleigh(ratios=0.05, modes=(0, 2)), ParameterError, "modes"),
        (lambda: st.from_matrices([[1.0]], [[0.0]], [[-1.0]]), ParameterError, "K"),
        (lambda: presets.three_story().to_state_space(outputs=["jerk"]), ParameterError,
         "outputs"),
        (lambda: presets.three_story().to_state_space(coordinates="polar"), ParameterError,
         "coordinates"),
    ],
)
def test_builder_validation(call, exc, argument):
    with pytest.raises(exc) as e:
        call()
    assert e.value.argument == argument


def test_structure_is_frozen():
    s = presets.three_story()
    with pytest.raises(AttributeError):
        s.M = np.eye(3)
    with pytest.raises(ValueError):
        s.K[0, 0] = 1.0
    assert s.with_dampers([(1, 2)]).D_s.tolist() == [[-1.0, 1.0, 0.0]]


# ---------------------------------------------------------------- state space
def test_state_space_layout():
    s = presets.six_story()
    ss = s.to_state_space()
    A, B, C, D = ss
    assert A.shape == (12, 12) and B.shape == (12, 3) and C.shape == (24, 12)
    assert ss.input_names == ("a_g", "f[0-1]", "f[0-2]")
    blocks = [name.split("[")[0] for name in ss.output_names]
    assert blocks == ["displacement"] * 6 + ["velocity"] * 6 + ["drift"] * 6 + \
        ["acceleration"] * 6
    assert ss.output_slice("drift") == slice(12, 18)
    dd = s.to_state_space(outputs=["damper_displacement", "damper_velocity"])
    np.testing.assert_array_equal(dd.C[:, :6], np.vstack([s.D_s, np.zeros((2, 6))]))
    np.testing.assert_array_equal(dd.C[:, 6:], np.vstack([np.zeros((2, 6)), s.D_s]))


def test_free_vibration_against_modal_superposition():
    # Classical damping (six-story, modal h_e): expm of the state-space model against
    # the sum of damped modal responses computed here from scipy's eigh.
    s = presets.six_story()
    A, _, C, _ = s.to_state_space(outputs=["displacement", "velocity"])
    rng = np.random.default_rng(7)
    q0, v0 = rng.normal(size=6) * 1e-2, rng.normal(size=6) * 1e-1
    w2, Phi = sla.eigh(s.K, s.M)
    w = np.sqrt(w2)
    zeta = np.array(presets.SIX_STORY_H_E)
    wd = w * np.sqrt(1 - zeta**2)
    a = Phi.T @ s.M @ q0
    b = (Phi.T @ s.M @ v0 + zeta * w * a) / wd
    for t in (0.0, 0.137, 1.0, 4.2, 10.0):
        e = np.exp(-zeta * w * t)
        eta = e * (a * np.cos(wd * t) + b * np.sin(wd * t))
        etad = e * ((-zeta * w * a + wd * b) * np.cos(wd * t)
                    + (-zeta * w * b - wd * a) * np.sin(wd * t))
        y = C @ sla.expm(A * t) @ np.r_[q0, v0]
        np.testing.assert_allclose(y[:6], Phi @ eta, atol=1e-10 * np.abs(q0).max())
        np.testing.assert_allclose(y[6:], Phi @ etad, atol=1e-10 * np.abs(v0).max())


def _peaks_agree(y, yref, rtol):
    peak, peak_ref = np.abs(y).max(axis=0), np.abs(yref).max(axis=0)
    np.testing.assert_allclose(peak, peak_ref, rtol=rtol)
    # And the whole history, against each output's peak.
    assert np.max(np.abs(y - yref) / peak_ref) < 10 * rtol


def test_ground_response_lsim_against_reference():
    # 3-story (non-classical C), ground acceleration only: lsim (exact for inputs
    # linear between samples) against the direct integration of tests/reference.
    s = presets.three_story()
    t, ag = ground_motion()
    ss = s.to_state_space()
    _, y, _ = lsim(tuple(ss), ag[:, None] * np.r_[1.0, 0.0][None, :], t)
    q, qd, acc = ref.respond(s.M, s.C, s.K, s.G_s, s.L_s, t, ag)
    drift = np.column_stack([q[:, 0], np.diff(q, axis=1)])
    _peaks_agree(y, np.hstack([q, qd, drift, acc]), rtol=1e-6)
    assert np.abs(drift[:, 0]).max() > 1e-3  # a response worth comparing (m)


def test_ground_and_damper_forces_lsim_against_reference():
    # 6-story with both dampers driven by prescribed force histories (checks G_s in B).
    s = presets.six_story()
    t, ag = ground_motion(duration=4.0, dt=0.005, seed=11, amp=0.5)
    f = np.column_stack([3.0 * np.sin(2 * np.pi * 1.3 * t), 2.0 * np.cos(2 * np.pi * 4.1 * t)])
    ss = s.to_state_space()
    _, y, _ = lsim(tuple(ss), np.column_stack([ag, f]), t)
    q, qd, acc = ref.respond(s.M, s.C, s.K, s.G_s, s.L_s, t, ag, forces=f)
    drift = np.column_stack([q[:, 0], np.diff(q, axis=1)])
    _peaks_agree(y, np.hstack([q, qd, drift, acc]), rtol=1e-6)


def test_absolute_and_relative_coordinates_agree():
    # Same motion: with x_g = X, v_g = s X, a_g = s^2 X the transfer functions match.
    s = presets.base_isolated()
    rel = s.to_state_space(coordinates="relative")
    ab = s.to_state_space()  # the preset's absolute coordinates
    assert ab.input_names == ("x_g", "v_g", "f[0-1]")
    assert ab.state_names[0] == "q_a[base]"
    for f in (0.05, 0.21, 1.0, 3.3, 12.0):
        z = 2j * np.pi * f

        def H(m):
            return m.C @ np.linalg.solve(z * np.eye(22) - m.A, m.B) + m.D

        h_rel, h_abs = H(rel), H(ab)
        lhs = h_abs[:, 0] + z * h_abs[:, 1]
        np.testing.assert_allclose(lhs, z**2 * h_rel[:, 0], rtol=1e-7,
                                   atol=1e-9 * np.abs(z**2 * h_rel[:, 0]).max())
        np.testing.assert_allclose(h_abs[:, 2], h_rel[:, 1], rtol=1e-7,
                                   atol=1e-9 * np.abs(h_rel[:, 1]).max())


def test_passive_damper_sign_dissipates():
    # Closing f = c_d x' (resisting force of a viscous damper, as mrctl.dampers) through
    # G_s must equal adding c_d D_s^T D_s to C: positive damping, not negative.
    base = st.shear_building(MASSES, STIFF, damping=st.ModalDamping(0.01))
    s = base.with_dampers([(0, 1), (2, 3)])
    c_d = np.diag([2e6, 5e5])
    ss = s.to_state_space(outputs=["damper_velocity"])
    A_cl = ss.A + ss.B[:, 1:] @ c_d @ ss.C
    added = st.from_matrices(s.M, s.C + s.D_s.T @ c_d @ s.D_s, s.K)
    np.testing.assert_allclose(A_cl, added.to_state_space().A, rtol=1e-12, atol=1e-9)
    assert np.all(added.modes().damping_ratios > base.modes().damping_ratios)
    assert np.all(np.linalg.eigvals(A_cl).real < 0)
