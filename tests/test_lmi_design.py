"""Mixed H2/Hinf static output feedback (7.22, 7.27, 7.28) on the seed's 3-story
problem (7.30), against an independent cvxpy formulation and the seed's 7.31.

docs/seed-readings.md #12: for any stabilizing static gain the loop's static gain from a_g to y_c is
||Lambda_2 L_s|| = 1128 (every floor's absolute acceleration equals the ground's at
w = 0), so the seed's gamma = 131 cannot hold; the LMIs' gamma is reported, verified,
and compared, not tuned to it.
"""

from __future__ import annotations

import numpy as np
import pytest
from reference import lmi_cvxpy

from mrctl.lmi import auto_scaling, hinf_norm, mixed_h2_hinf_sof, presets
from mrctl.lmi.problem import Layout, Plant, lmi_h2, lmi_hinf, plant_data
from mrctl.lmi.scaling import congruence_h2, congruence_hinf, scale, unscale_variables
from mrctl.lmi.verify import closed_loop

DC_BOUND = float(np.linalg.norm(np.diag(presets.LAMBDA_2)))  # ||Lambda_2 L_s|| = 1128


@pytest.fixture(scope="module")
def prob():
    return presets.three_story_problem()


@pytest.fixture(scope="module")
def designs(prob):
    return {mode: mixed_h2_hinf_sof(*prob.matrices(), mode=mode, x0=prob.x0)
            for mode in ("mixed", "hinf")}


def static_gain(plant, K):
    Acl, B, C, D, _ = closed_loop(plant, K)
    return np.linalg.norm(D - C @ np.linalg.solve(Acl, B), 2)


@pytest.mark.parametrize("mode", ["mixed", "hinf"])
def test_three_story_design_is_verified(designs, prob, mode):
    d = designs[mode]
    v = d.verification
    print(f"\n7.30 {mode}: K = {d.K.ravel()} N per m/s^2, gamma = {d.gamma:.4g} "
          f"(solver optimum {d.optimum_gamma:.4g}, {d.optimum_status}; verified after a "
          f"{100 * d.backoff:.0f} % back-off), closed-loop Hinf = {v.hinf_norm:.4g} at "
          f"{v.hinf_peak_rad_s:.3f} rad/s, J0 = {d.J0}, J_H2 = {v.h2_cost:.4g}, "
          f"LMI max eig (relative) = {v.lmi_hinf_max_eig:.2e} / {v.lmi_h2_max_eig}")
    assert v.failed == []
    assert v.lmi_hinf_max_eig < 0 and v.x1_min_eig > 0 and v.closed_loop_max_real < 0
    assert v.hamiltonian_at_gamma_imaginary == 0
    assert DC_BOUND * (1 - 1e-9) <= v.hinf_norm <= d.gamma
    assert d.K.shape == (1, 3) and np.all(np.isfinite(d.K))
    # The loop's static gain is 1128 whatever K (docs/seed-readings.md #12).
    assert abs(static_gain(prob.plant, d.K) / DC_BOUND - 1) < 1e-9
    # The Hinf norm recomputed here (B-S on the SI realization) agrees.
    Acl, B, C, D, _ = closed_loop(prob.plant, d.K)
    assert abs(hinf_norm(Acl, B, C, D)[0] / v.hinf_norm - 1) < 1e-6
    # Lemma 1 holds for the returned variables, in the plant's own coordinates.
    C2 = prob.plant.C2
    lhs, rhs = C2 @ d.X1, d.X1hat @ C2
    assert np.abs(lhs - rhs).max() < 1e-10 * np.abs(lhs).max()
    if mode == "mixed":
        assert v.lmi_h2_max_eig < 0
        assert 0 < v.h2_cost <= d.J0
        assert abs(d.J0 - prob.x0 @ np.linalg.solve(d.X1, prob.x0)) < 1e-6 * d.J0


def test_seed_result_reported(designs, prob):
    """7.31 beside ours: the seed's K barely changes the open loop; its gamma = 131 is
    below the static-gain bound and cannot be an Hinf bound."""
    p = prob.plant
    open_norm = hinf_norm(p.A, p.B2, p.C1, p.D12)[0]
    Acl, B, C, D, _ = closed_loop(p, presets.SEED_K)
    seed_norm = hinf_norm(Acl, B, C, D)[0]
    print(f"\nseed 7.31: K = {presets.SEED_K.ravel()}, gamma = {presets.SEED_GAMMA}; "
          f"its closed loop: Hinf = {seed_norm:.4g} (open loop {open_norm:.4g}), "
          f"static gain {static_gain(p, presets.SEED_K):.1f}; "
          f"ours (mixed): gamma = {designs['mixed'].gamma:.4g}, "
          f"K = {designs['mixed'].K.ravel()}")
    assert presets.SEED_GAMMA < DC_BOUND <= seed_norm
    assert abs(seed_norm / open_norm - 1) < 1e-3


def test_scaling_is_an_exact_congruence(prob):
    """The scaled LMIs are D L D of the plant's own, and the gain maps back exactly."""
    p = prob.plant
    s = auto_scaling(p)
    ds, d0 = scale(p, s), plant_data(p)
    n, m, q, r, pp = p.dims
    rng = np.random.default_rng(3)
    vs = Layout(n, m, pp).unpack(rng.standard_normal(Layout(n, m, pp).size))
    v = unscale_variables(vs, s)
    for lmi, D in ((lmi_hinf, congruence_hinf(s, q, r)), (lmi_h2, congruence_h2(s))):
        Ls, L0 = lmi(ds, vs), lmi(d0, v)
        assert np.abs(Ls - D[:, None] * L0 * D).max() <= 1e-14 * np.abs(Ls).max()
    from mrctl.lmi.problem import gain_from_variables

    K0 = gain_from_variables(d0, v)
    Ks = s.su[:, None] * gain_from_variables(ds, vs) / s.so
    assert np.abs(Ks - K0).max() <= 1e-10 * np.abs(K0).max()


@pytest.mark.parametrize("mode", ["hinf", "mixed"])
def test_cvxpy_agrees_on_a_well_conditioned_plant(mode):
    """Same LMIs, independent formulation (X1hat free with C2 X1 = X1hat C2), through
    cvxpy with SCS and clarabel: gamma within 1 %."""
    args = lmi_cvxpy.two_story_plant()
    ours = mixed_h2_hinf_sof(*args, mode=mode)
    s = ours.scaling
    sd = {"t": s.t, "su": s.su, "so": s.so, "sw": s.sw, "sc": s.sc}
    for solver in ("CLARABEL", "SCS"):
        gamma, K, status = lmi_cvxpy.solve(*args, mode=mode, solver=solver, scaling=sd)
        assert status == "optimal", (solver, status)
        assert abs(gamma / ours.gamma - 1) < 0.01, (solver, gamma, ours.gamma)
        Acl, B, C, D, _ = closed_loop(Plant(*args), K)
        assert np.linalg.eigvals(Acl).real.max() < 0
        assert hinf_norm(Acl, B, C, D)[0] <= gamma * (1 + 1e-6)
    assert ours.verification.hinf_norm <= ours.gamma


@pytest.mark.parametrize("mode", ["mixed", "hinf"])
def test_cvxpy_on_the_three_story_problem(designs, prob, mode):
    """7.30 through the independent cvxpy formulation, solved by clarabel with the
    scaling of our design: gamma within 1 % of ours, verified (for hinf the solver's
    optimum fails verification by a hair and the verified gamma is refined to within
    1 % of it; docs/seed-readings.md #27). cvxpy calls its points "optimal_inaccurate"
    and does not verify them."""
    d = designs[mode]
    s = d.scaling
    sd = {"t": s.t, "su": s.su, "so": s.so, "sw": s.sw, "sc": s.sc}
    gamma, K, status = lmi_cvxpy.solve(*prob.matrices(), mode=mode, solver="CLARABEL",
                                       scaling=sd)
    print(f"\ncvxpy/clarabel 7.30 {mode}: {status}, gamma = {gamma:.5g}; ours {d.gamma:.5g} "
          f"verified (solver optimum {d.optimum_gamma:.5g})")
    assert status in ("optimal", "optimal_inaccurate")
    assert abs(gamma / d.gamma - 1) < 0.01
    assert d.gamma >= gamma * (1 - 0.01)


def test_hinf_verified_gamma_is_within_one_percent_of_the_optimum(designs, prob):
    """The hinf mode's verified gamma (LMI 7.22 negative definite at the returned point,
    Hamiltonian check at gamma) lies within 1 % of the solver's optimum; an independent
    design found 3.263e6. The mixed design is the one bisection gives (unchanged)."""
    d = designs["hinf"]
    assert d.verification.failed == []
    assert d.gamma >= d.optimum_gamma * (1 - 1e-6)
    assert d.gamma / d.optimum_gamma - 1 < 0.01
    assert abs(d.gamma / 3.263e6 - 1) < 0.01
    # Independently of the LMIs: the closed loop's Hinf norm is below the bound.
    Acl, B, C, D, _ = closed_loop(prob.plant, d.K)
    assert hinf_norm(Acl, B, C, D)[0] <= d.gamma
    m = designs["mixed"]
    assert m.backoff < 1e-3
    # K at the solver's tolerance: the factorization (qdldl or faer) and the CPU move it by
    # ~1e-3 relative while gamma and J0 stay within the tolerance.
    np.testing.assert_allclose(m.K, [[3794.9973725293853, 1451.547840617466,
                                      1068.7962537432884]], rtol=5e-3)


def test_unscaled_solvers_return_false_optima(designs, prob):
    """docs/seed-readings.md #12: unscaled, SCS reports "optimal" at a gamma below the bound 1128
    that no static gain reaches; the gain it returns has the open loop's norm."""
    gamma, K, status = lmi_cvxpy.solve(*prob.matrices(), mode="mixed", solver="SCS")
    line = f"\ncvxpy/SCS 7.30 mixed unscaled: {status}, gamma = {gamma:.4g}"
    if K is not None and np.all(np.isfinite(K)):
        Acl, B, C, D, _ = closed_loop(prob.plant, K)
        stable = np.linalg.eigvals(Acl).real.max() < 0
        true_norm = hinf_norm(Acl, B, C, D)[0] if stable else np.inf
        line += f"; its K's closed-loop Hinf is {true_norm:.4g}"
        if gamma < DC_BOUND:
            assert true_norm > gamma  # a gamma below 1128 is never true
    print(line + f"; ours {designs['mixed'].gamma:.4g} (verified)")
    assert designs["mixed"].gamma >= DC_BOUND


def test_j0_at_fixed_gamma():
    """7.6: at a fixed gamma, J0 minimized; larger gamma, smaller (or equal) J0; each
    verified with the true H2 cost below it."""
    args = lmi_cvxpy.two_story_plant()
    x0 = np.array([0.01, 0.02, 0.1, 0.2])
    free = mixed_h2_hinf_sof(*args, mode="mixed", x0=x0)
    j = []
    for gamma in (1.05 * free.gamma, 3 * free.gamma):
        d = mixed_h2_hinf_sof(*args, mode="mixed", x0=x0, gamma=gamma)
        assert d.gamma == gamma and d.verification.failed == []
        assert d.verification.h2_cost <= d.J0 <= free.J0 * (1 + 1e-6)
        j.append(d.J0)
    assert j[1] <= j[0] * (1 + 1e-6)


def test_gain_signals_document_k():
    sig = presets.gain_signals()
    assert sig["inputs"] == tuple(f"acceleration[floor {i}] (m/s^2, absolute)"
                                  for i in (1, 2, 3))
    assert "N" in sig["output"] and "damper force" in sig["output"]
    p = presets.three_story_problem()
    np.testing.assert_allclose(p.x0[:3], np.array([0.005, 0.008, 0.01]) * 0.0254)
    # y_o = C2 x + D21 u is the absolute acceleration of the structures' state space.
    from mrctl.structures import presets as sp

    ss = sp.three_story().to_state_space(outputs=["acceleration"])
    np.testing.assert_allclose(p.plant.C2, ss.C, rtol=1e-14, atol=0)
    np.testing.assert_allclose(p.plant.D21, ss.D[:, 1:], rtol=1e-14, atol=0)
