"""Bad input to mrctl.lmi: only mrctl.exceptions, naming the argument."""

from __future__ import annotations

import numpy as np
import pytest
from reference import lmi_cvxpy

from mrctl.exceptions import (
    DesignVerificationError,
    InfeasibleDesign,
    NonFiniteError,
    ParameterError,
    ShapeError,
)
from mrctl.lmi import mixed_h2_hinf_sof, presets
from mrctl.lmi.problem import Layout, Plant
from mrctl.lmi.scaling import auto_scaling
from mrctl.lmi.verify import hinf_norm, verify_design


def args():
    return list(lmi_cvxpy.two_story_plant())


NAMES = ["A", "B1", "B2", "C1", "D11", "D12", "C2", "D21", "S1", "S2"]


@pytest.mark.parametrize("i", range(10))
def test_mismatched_dimensions(i):
    a = args()
    a[i] = np.vstack([a[i], np.zeros((1, a[i].shape[1]))])
    with pytest.raises(ShapeError) as err:
        mixed_h2_hinf_sof(*a)
    # C1 and C2 set the output sizes, so a row added to them is reported on D11, D21.
    assert err.value.argument == {"C1": "D11", "C2": "D21"}.get(NAMES[i], NAMES[i])


def test_non_finite_and_bad_matrices():
    a = args()
    a[0] = a[0].copy()
    a[0][0, 0] = np.nan
    with pytest.raises(NonFiniteError):
        mixed_h2_hinf_sof(*a)
    a = args()
    a[6] = np.vstack([a[6][0], a[6][0]])  # rank-deficient C2
    with pytest.raises(ParameterError) as err:
        mixed_h2_hinf_sof(*a)
    assert err.value.argument == "C2"
    a = args()
    a[8] = -np.eye(4)
    with pytest.raises(ParameterError) as err:
        mixed_h2_hinf_sof(*a)
    assert err.value.argument == "S1"


def test_bad_options():
    with pytest.raises(ParameterError):
        mixed_h2_hinf_sof(*args(), mode="h2")
    with pytest.raises(ParameterError):
        mixed_h2_hinf_sof(*args(), gamma=50.0)  # no x0
    with pytest.raises(ParameterError):
        mixed_h2_hinf_sof(*args(), mode="hinf", gamma=50.0, x0=np.ones(4))
    with pytest.raises(ShapeError):
        mixed_h2_hinf_sof(*args(), x0=np.ones(3))
    with pytest.raises(ParameterError):
        mixed_h2_hinf_sof(*args(), scaling="balanced")


@pytest.mark.parametrize("mode", ["hinf", "mixed"])
def test_infeasible_lmis(mode):
    """An unstable mode no input reaches: no static gain stabilizes the loop."""
    A = np.diag([1.0, -1.0])
    with pytest.raises(InfeasibleDesign) as err:
        mixed_h2_hinf_sof(A, [[0.0], [1.0]], [[1.0], [1.0]], np.eye(2), np.zeros((2, 1)),
                          np.zeros((2, 1)), [[0.0, 1.0]], [[0.0]], np.eye(2), np.eye(1),
                          mode=mode)
    assert isinstance(err.value.status, str) and err.value.status


def test_gamma_below_the_optimum_is_infeasible():
    a = args()
    with pytest.raises(InfeasibleDesign) as err:
        mixed_h2_hinf_sof(*a, x0=np.ones(4), gamma=1.0)
    assert "Infeasible" in err.value.status


def test_verification_rejects_a_false_design():
    """The seed's gamma = 131 with its own K fails (its Hinf norm is 2.048e5), whatever
    LMI variables come with it."""
    prob = presets.three_story_problem()
    s = auto_scaling(prob.plant)
    lay = Layout(6, 1, 3)
    vs = lay.unpack(np.random.default_rng(0).standard_normal(lay.size))
    with pytest.raises(DesignVerificationError) as err:
        verify_design(prob.plant, s, vs, presets.SEED_K, presets.SEED_GAMMA, "hinf")
    assert "hinf_norm<=gamma" in err.value.checks and "lmi_7.22" in err.value.checks
    assert err.value.verification.hinf_norm > 2e5


def test_hinf_norm_of_unstable_system_is_inf():
    assert hinf_norm([[1.0]], [[1.0]], [[1.0]], [[0.0]])[0] == np.inf


def test_plant_validation_direct():
    a = args()
    p = Plant(*a)
    assert p.dims == (4, 1, 1, 4, 2)
    assert auto_scaling(p).sc > 0
