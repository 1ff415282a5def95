"""Type stubs of the compiled extension ``mrctl._core`` (Rust, crates/mr_py)."""

from collections.abc import Sequence
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

__version__: str

class _DamperCore:
    """Methods every compiled damper class has (see ``damper_pyclass!``)."""

    def simulate(
        self,
        t: NDArray[np.float64],
        x: NDArray[np.float64],
        xdot: NDArray[np.float64],
        v: NDArray[np.float64],
        *,
        method: str = "rk4",
        substeps: int = 1,
        rtol: float = 1e-6,
        atol: float = 1e-9,
        h_max: float = ...,
        state0: Sequence[float] | None = None,
        return_states: bool = False,
    ) -> NDArray[np.float64] | tuple[NDArray[np.float64], NDArray[np.float64]]: ...
    def derivative(self, state: Sequence[float], x: float, xdot: float,
                   v: float) -> list[float]: ...
    def force(self, state: Sequence[float], x: float, xdot: float, v: float) -> float: ...
    def initial_state(self) -> list[float]: ...
    @property
    def state_names(self) -> list[str]: ...
    def params(self) -> dict[str, Any]: ...

class BoucWen(_DamperCore):
    def __init__(
        self, *, alpha_a: float, alpha_b: float, c_a: float, c_b: float, k_a: float,
        k_b: float, x0: float, phi: float, beta: float, kappa: float, n: float,
        eta: float | None = None,
    ) -> None: ...
    def z_bound(self) -> float: ...

class Gavin(_DamperCore):
    def __init__(
        self, *, k0_a: float, k0_b: float, k1_a: float, k1_b: float, c1_a: float,
        c1_b: float, f0_a: float, f0_b: float, c0: float, m0: float, v_ref: float,
        eta: float | None = None,
    ) -> None: ...

class Bingham(_DamperCore):
    def __init__(
        self, *, f_ca: float, f_cb: float, c_0a: float, c_0b: float, f_0: float,
        eta: float | None = None,
    ) -> None: ...

class ExtendedBingham(_DamperCore):
    def __init__(
        self, *, f_ca: float, f_cb: float, c_0a: float, c_0b: float, k1: float, c1: float,
        k2: float, f_0: float, eta: float | None = None,
    ) -> None: ...

class SpencerBoucWen(_DamperCore):
    def __init__(
        self, *, alpha_a: float, alpha_b: float, c0_a: float, c0_b: float, c1_a: float,
        c1_b: float, k0: float, k1: float, x0: float, phi: float, beta: float, kappa: float,
        n: float, eta: float | None = None,
    ) -> None: ...
    def z_bound(self) -> float: ...

class Guo(_DamperCore):
    def __init__(
        self, *, a1_a: float, a1_b: float, a2_a: float, a2_b: float, a3: float, v0: float,
        x0: float, eta: float | None = None,
    ) -> None: ...

class Dahl(_DamperCore):
    def __init__(
        self, *, k_xa: float, k_xb: float, k_wa: float, k_wb: float, rho: float,
        sigma: float = 1.0, eta: float | None = None,
    ) -> None: ...
    def w_bound(self) -> float: ...

class LuGre(_DamperCore):
    def __init__(
        self, *, sigma_a: float, sigma_0: float, sigma_1: float, sigma_2: float,
        sigma_b: float, a_0: float, eta: float | None = None,
    ) -> None: ...
    def z_bound(self) -> float: ...

class SuspensionTanh(_DamperCore):
    def __init__(
        self, *, f_c1: float, f_c2: float, c_mr1: float, c_mr2: float, mu: float, p: float,
        eta: float | None = None,
    ) -> None: ...
    def current_for(
        self, f_desired: NDArray[np.float64], x_p: NDArray[np.float64],
        xdot_p: NDArray[np.float64], i_max: float,
    ) -> NDArray[np.float64]: ...

class FrictionIsolator(_DamperCore):
    """Friction isolator of 4.3 (passive; ignores the command); ``v_s`` regularizes sgn."""

    def __init__(
        self, *, mu_max: float, delta_mu: float, nu: float, Q: float, v_s: float = 0.0,
    ) -> None: ...

class NARX:
    """NARX network damper model (discrete time; not a ``_DamperCore``)."""

    def __init__(
        self, *, W1: NDArray[np.float64], b1: NDArray[np.float64], W2: NDArray[np.float64],
        b2: NDArray[np.float64], W3: NDArray[np.float64], b3: NDArray[np.float64],
        input_delays: Sequence[int], feedback_delays: Sequence[int],
        hidden_sizes: Sequence[int], input_gain: Sequence[float] | None = None,
        input_offset: Sequence[float] | None = None, input_ymin: float = -1.0,
        output_gain: float | None = None, output_offset: float | None = None,
        output_ymin: float = -1.0, sample_period: float | None = None,
    ) -> None: ...
    def simulate(
        self,
        t: NDArray[np.float64],
        x: NDArray[np.float64],
        xdot: NDArray[np.float64],
        v: NDArray[np.float64],
        f_measured: NDArray[np.float64] | None = None,
        u_past: NDArray[np.float64] | None = None,
        f_past: NDArray[np.float64] | None = None,
    ) -> NDArray[np.float64]: ...
    def params(self) -> dict[str, Any]: ...
    @property
    def n_inputs(self) -> int: ...
    @property
    def input_memory(self) -> int: ...
    @property
    def feedback_memory(self) -> int: ...

class IdealActuator(_DamperCore):
    """Ideal force actuator: command = force (N), saturated to [-f_max, f_max], lag tau."""

    def __init__(self, *, f_max: float, tau: float) -> None: ...

class ExternalForce(_DamperCore):
    """External device slot: its force (N) is the input v, given by the caller."""

    def __init__(self) -> None: ...

class _ControllerCore:
    """What every compiled controller class has (see ``controller_pyclass!``)."""

    @property
    def period(self) -> float | None: ...

class Passive(_ControllerCore):
    def __init__(self, v: float | Sequence[float], *, period: float | None) -> None: ...
    @property
    def v(self) -> list[float]: ...

class Scheduled(_ControllerCore):
    def __init__(
        self, t: Sequence[float], v: NDArray[np.float64], *, period: float | None
    ) -> None: ...

class LinearFeedback(_ControllerCore):
    def __init__(
        self, outputs: Sequence[tuple[str, int]], a: NDArray[np.float64],
        b: NDArray[np.float64], c: NDArray[np.float64], d: NDArray[np.float64], *,
        law: Literal["clipped", "modified-clipped", "bouc-wen-inverse", "magnitude", "direct"],
        period: float | None, f_max: Sequence[float] | None, models: Sequence[Any] | None,
        eps: float, alpha_a: Sequence[float] | None, alpha_b: Sequence[float] | None,
        x0: Sequence[float] | None,
    ) -> None: ...
    @property
    def n_dampers(self) -> int: ...

class Lyapunov(_ControllerCore):
    def __init__(self, pb: NDArray[np.float64], *, period: float | None) -> None: ...

class BangBang(_ControllerCore):
    def __init__(
        self, d_s: NDArray[np.float64], g: Sequence[float], *, period: float | None
    ) -> None: ...

class SlidingMode(_ControllerCore):
    def __init__(
        self, s: NDArray[np.float64], g: NDArray[np.float64], k: NDArray[np.float64],
        phi: Sequence[float], *, law: str, models: Sequence[Any] | None, eps: float,
        period: float | None,
    ) -> None: ...

class Backstepping(_ControllerCore):
    def __init__(
        self, m_1: float, k_row: Sequence[float], c_row: Sequence[float], *, h_1: float,
        h_2: float, law: Literal["clipped", "model-based", "direct"], model: Any | None,
        eps: float, period: float | None,
    ) -> None: ...

class AdaptiveBackstepping(_ControllerCore):
    def __init__(
        self, *, theorem: int, damper_velocity: Literal["relative", "absolute"], m0: float,
        h1: float, h2: float, lam: float, r: Sequence[float], theta0: Sequence[float],
        c0: float, k0: float,
        friction: tuple[float, float, float, float, float, float, float] | None,
        base: int, first: int, mr: int, isolator: int | None, model: Any, eps: float,
        period: float | None,
    ) -> None: ...

class SuspensionBackstepping(_ControllerCore):
    def __init__(
        self, *, h_1: float, h_2: float, period: float, eps: float, alpha_eq: float | None
    ) -> None: ...

class MaximumEnergyDissipation(_ControllerCore):
    """``v_i = V_max H(xdot_i f_i)``, ``xdot_i = D_s,i q'`` (Jansen & Dyke 2000)."""

    def __init__(self, d_s: NDArray[np.float64], *, period: float | None) -> None: ...

class ModulatedHomogeneousFriction(_ControllerCore):
    """``v_i = V_max H(g_n,i |P[D_s,i q]| - |f_i|)`` (Inaudi 1997)."""

    def __init__(
        self, d_s: NDArray[np.float64], g_n: Sequence[float], *, period: float | None
    ) -> None: ...
    @property
    def n_dampers(self) -> int: ...

class Estimated(_ControllerCore):
    """A state law ``inner`` on the estimate ``zhat = [q; q']`` of the discrete filter
    ``(a, b, c, d)`` from the measured ``outputs``."""

    def __init__(
        self, outputs: Sequence[tuple[str, int]], a: NDArray[np.float64],
        b: NDArray[np.float64], c: NDArray[np.float64], d: NDArray[np.float64], inner: Any,
        *, period: float,
    ) -> None: ...

class Skyhook(_ControllerCore):
    """Skyhook of the suspension rig: on-off (``c`` None) or continuous (N s/m)."""

    def __init__(self, *, c: float | None, period: float) -> None: ...

class Groundhook(_ControllerCore):
    """Groundhook of the suspension rig: on-off (``c`` None) or continuous (N s/m)."""

    def __init__(self, *, c: float | None, period: float) -> None: ...

class Callback(_ControllerCore):
    """A Python callable ``fn(t, y) -> v`` as the controller (GIL taken per call)."""

    def __init__(
        self, fn_: Any, *, period: float | None, outputs: Sequence[tuple[str, int | None]]
    ) -> None: ...
    @property
    def outputs(self) -> list[tuple[str, int | None]]: ...

def simulate(run: dict[str, Any]) -> dict[str, Any]:
    """One closed-loop run, one crossing: ``run`` holds ``m, c, k, g_s, l_s, d_s``
    (the structure, 4.15), ``stories`` and ``p_delta`` (a yielding structure's story
    models, one `BilinearStory` / `BoucWenStory` / None per floor, and ``P / h`` per
    story; None for a linear one), ``devices`` (compiled damper / device models), ``t_record``,
    ``ag`` (and ``vg``, ``xg`` or None), ``controller`` (a compiled controller, a
    design whose ``_law`` is one, or None: uncontrolled), ``settings`` (the canonical
    form of `mrctl.Settings`) and ``with_uncontrolled``. The uncontrolled reference
    (J1, J2) and the controlled run both in the core. Returns histories ``t, q, qd, acc,
    force_physical, force, v`` (``x_d, x_c, x_p`` with the RTHT actuator), per-floor /
    per-damper peaks, ``J1..J6``, ``steps``, ``weight`` and ``uncontrolled`` (the
    reference's ``peak_drift, peak_acc, acc_rms, J3, J4``); a yielding structure adds
    ``ductility``, ``energy`` per story (also to ``uncontrolled``), ``shear`` histories
    and ``events``."""
    ...

def simulate_batch(
    runs: Sequence[dict[str, Any]], *, threads: int | None, histories: bool
) -> list[dict[str, Any]]:
    """Independent runs (each as for `simulate`) on ``threads`` threads with the GIL
    released; results in case order (same bits for any thread count), histories only
    when ``histories``. An error carries the failing case's index as ``case``."""
    ...

def lane_width() -> int:
    """The runs a batch steps at a time on one core in SIMD lanes (8 with AVX-512,
    else 4)."""
    ...

class ClosedLoop:
    """The closed loop stepped by the caller (one controller period at a time)."""

    def __init__(self, run: dict[str, Any], *, ag0: float) -> None: ...
    def reset(self) -> None: ...
    def step(self, ag: float | None, force: Sequence[float] | None) -> dict[str, Any]: ...
    def advance(
        self, n: int, ag: NDArray[np.float64] | None, force: NDArray[np.float64] | None
    ) -> dict[str, Any]: ...
    def advance_to_end(self) -> dict[str, Any]: ...
    def outputs(self) -> dict[str, Any]: ...
    def result(self) -> dict[str, Any]: ...
    @property
    def state(self) -> NDArray[np.float64]: ...
    @property
    def t(self) -> float: ...
    @property
    def steps(self) -> int: ...
    @property
    def steps_per_period(self) -> int: ...
    @property
    def external(self) -> list[bool]: ...

def controller_samples(
    controller: Any,
    *,
    n: int,
    n_d: int,
    dt: float,
    v_max: Sequence[float],
    s_l: Sequence[float],
    s_f: Sequence[float],
    d_s: NDArray[np.float64],
    l_s: Sequence[float],
    t: NDArray[np.float64],
    q: NDArray[np.float64],
    qd: NDArray[np.float64],
    acc: NDArray[np.float64],
    ag: NDArray[np.float64],
    vg: NDArray[np.float64],
    xg: NDArray[np.float64],
    force: NDArray[np.float64],
    force_physical: NDArray[np.float64],
) -> NDArray[np.float64]:
    """A testing aid: a copy of ``controller``'s law bound to a run of ``n`` floors and
    ``n_d`` devices, reset, then sampled on each row of the measurements in order; its
    raw commands ``(k, n_d)`` before the loop's clipping."""
    ...

def state_space(
    num: Sequence[float], den: Sequence[float]
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Controllable canonical ``(A, B, C, D)`` of the proper ``num(s) / den(s)``
    (descending powers); ParameterError if not proper."""
    ...

def rtht_actuator_blocks() -> dict[str, Any]:
    """The RTHT blocks used by ``actuator="rtht"``: ``G_V0``, ``G_Vmax``, ``G_ff_V0``,
    ``G_ff_Vmax`` as ``(A, B, C, D)``, and ``tau_t`` (s), ``k_t`` (1/V)."""
    ...

class SuspensionRig:
    """Semiactive suspension rig (seed 4.36-4.51, SPEC-NOTES 7) with the RD-1097-01
    tanh damper (4.52-4.54), SI. State ``[alpha_1, omega_1, alpha_2, omega_2, i_f]``."""
    def __init__(
        self, *, J_1: float, J_2: float, k_1: float, k_2: float, m_u: float, m_l: float,
        K_s: float, K_g: float, l_0s: float, f_g: float, beta: float, r_1f: float,
        r_2f: float, r_1s: float, r_2s: float, R_1: float, R_2: float, D_x: float,
        l_0: float, r: float, b: float, alpha_1f: float, alpha_2f: float, alpha_1s: float,
        alpha_2s: float, f_c1: float, f_c2: float, c_mr1: float, c_mr2: float, mu: float,
        p: float, eta: float | None = None, e_0: float = 0.0,
    ) -> None: ...
    @staticmethod
    def assumed_parameters() -> dict[str, float]: ...
    def params(self) -> dict[str, Any]: ...
    def equilibrium(self) -> tuple[float, float]: ...
    def equilibrium_state(self) -> list[float]: ...
    def derivative(self, state: Sequence[float], e: float, edot: float,
                   i: float) -> list[float]: ...
    def torques(
        self, state: Sequence[float], e: float, edot: float, i: float
    ) -> tuple[float, float, dict[str, float]]: ...
    def simulate(
        self, t: NDArray[np.float64], e: NDArray[np.float64], edot: NDArray[np.float64],
        i: NDArray[np.float64], *, substeps: int = 1, state0: Sequence[float] | None = None,
    ) -> dict[str, NDArray[np.float64]]: ...
    def simulate_controlled(
        self, t: NDArray[np.float64], e: NDArray[np.float64], edot: NDArray[np.float64],
        controller: Any, *, i_max: float, substeps: int,
        state0: Sequence[float] | None,
    ) -> dict[str, NDArray[np.float64]]:
        """`simulate` with the current from ``controller`` (a compiled
        ``SuspensionBackstepping``, ``Skyhook`` or ``Groundhook``, or a design holding
        one), sampled (ZOH), clipped to [0, i_max]."""
        ...
    def controller_samples(
        self, controller: Any, states: NDArray[np.float64], *, i_max: float
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """``(f_desired, i)`` of the rig controller on rows ``[a1, w1, a2, w2]``."""
        ...

def eccentric_input(
    t: NDArray[np.float64], omega: NDArray[np.float64], eps: float
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """``(e, edot, phi)`` of the eccentric wheel: ``phi`` the trapezoidal integral of
    ``omega``, ``e = eps (1 - cos phi)``, ``edot = eps omega sin phi``."""
    ...

# Yielding stories (mr_core::structures).

class BilinearStory:
    """Bilinear story spring, kinematic hardening (OpenSees Steel01, a1..a4 = 0)."""
    def __init__(self, *, k0: float, fy: float, b: float) -> None: ...
    def params(self) -> dict[str, float]: ...
    def yield_drift(self) -> float: ...
    def initial_stiffness(self) -> float: ...
    def drive(self, drift: ArrayLike, substeps: int = 1) -> NDArray[np.float64]: ...

class BoucWenStory:
    """Bouc-Wen story spring: V = alpha k0 d + (1 - alpha) k0 z, z by the seed's 2.4."""
    def __init__(
        self, *, k0: float, alpha: float, phi: float, beta: float, kappa: float, n: float
    ) -> None: ...
    def params(self) -> dict[str, float]: ...
    def yield_drift(self) -> float: ...
    def initial_stiffness(self) -> float: ...
    def drive(self, drift: ArrayLike, substeps: int = 1) -> NDArray[np.float64]: ...

def structure_response(
    m: ArrayLike, c: ArrayLike, k: ArrayLike, g_s: ArrayLike, l_s: ArrayLike, d_s: ArrayLike,
    stories: Sequence[BilinearStory | BoucWenStory | None], p_delta: Sequence[float],
    t_record: ArrayLike, ag: ArrayLike, *, forces: ArrayLike | None = None, dt: float,
    decimate: int = 1,
) -> dict[str, Any]:
    """Open-loop response of a (yielding) structure to a record and prescribed forces:
    ``t``, ``q``, ``qd``, ``acc``, ``shear``, ``peak_drift``, ``ductility``, ``energy``,
    ``steps``, ``events``, ``state_names``."""
    ...
