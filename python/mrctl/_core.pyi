"""Type stubs of the compiled extension ``mrctl._core`` (Rust, crates/mr_py)."""

from typing import Any, Literal, Sequence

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
    def derivative(self, state: Sequence[float], x: float, xdot: float, v: float) -> list[float]: ...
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

def simulate_closed_loop(
    m: NDArray[np.float64],
    c: NDArray[np.float64],
    k: NDArray[np.float64],
    g_s: NDArray[np.float64],
    l_s: NDArray[np.float64],
    d_s: NDArray[np.float64],
    dampers: Sequence[Any],
    t_record: Sequence[float] | NDArray[np.float64],
    ag: Sequence[float] | NDArray[np.float64],
    *,
    vg: Sequence[float] | NDArray[np.float64] | None = None,
    xg: Sequence[float] | NDArray[np.float64] | None = None,
    dt: float = 5e-4,
    controller: tuple[Any, ...] | None = None,
    v_max: float | Sequence[float] = 5.0,
    decimate: int = 1,
    s_l: float | Sequence[float] = 1.0,
    s_f: float | Sequence[float] = 1.0,
    period: float | None = None,
    uncontrolled_peak_acc: Sequence[float] | None = None,
    uncontrolled_acc_rms: Sequence[float] | None = None,
    actuator: Literal["ideal", "rtht"] = "ideal",
    compensator: bool = True,
    noise: dict[str, float | Sequence[float]] | None = None,
    quantization: dict[str, float | Sequence[float]] | None = None,
    delay_samples: int = 0,
    delay_steps: int = 0,
    seed: int = 0,
    failures: Sequence[tuple[Any, ...] | None] | None = None,
    method: Literal["rk4", "dopri5", "rosenbrock", "rosenbrock-fixed"] = "rk4",
    substeps: int = 1,
    rtol: float = 1e-6,
    atol: float = 1e-9,
    h_max: float = ...,
) -> dict[str, Any]:
    """Closed-loop run of M q'' + C q' + K q = G_s f - M L_s a_g (4.15) with RK4 at dt
    (or ``method`` over each step dt); ``vg``, ``xg`` the ground velocity and
    displacement at the record's samples (default: exact integrals of ``ag``).

    Sensors of the controller's measurements: ``noise`` (standard deviations) and
    ``quantization`` (steps) map a channel group (``q, qd, acc, ag, vg, xg, force,
    force_physical``) to one value or one per channel; a delay in controller samples
    or in steps (not both); ``seed`` of the noise. ``failures``: one ``None``,
    ``("stuck", t_f, v)`` or ``("lost", t_f)`` per damper.

    ``controller`` is ``("passive", v)``, ``("scheduled", t_table, v_table)``,
    ``(kind, dict)`` of a `mrctl.controllers` controller (its ``_spec``), or ``None``
    (uncontrolled: no damper force). Returns histories ``t, q, qd, acc,
    force_physical, force, v``, per-floor/per-damper peaks, ``J3..J6`` (and ``J1``,
    ``J2`` when the uncontrolled peaks/RMS are given), ``steps`` and ``weight``.
    ``actuator="rtht"`` drives each piston through the RTHT hydraulic actuator with
    bumpless transfer (4.25-4.29) and, unless ``compensator=False`` (then
    ``x_c = x_d``), the feed-forward compensator (4.30-4.35); the result then also
    holds the histories ``x_d`` (= x_1r / S_L), ``x_c`` and ``x_p``, shape
    ``(n_kept, n_d)``. An unknown ``actuator`` raises SettingError.
    """
    ...

def simulate_batch(
    cases: Sequence[dict[str, Any]], *, threads: int | None = None, histories: bool = False
) -> list[dict[str, Any]]:
    """Independent closed-loop runs, each a dict of the keywords of
    `simulate_closed_loop` (positional ones by name) plus ``with_uncontrolled``, on
    ``threads`` threads with the GIL released; results in case order (same bits for
    any thread count) with J1-J6, peaks, and histories only when ``histories``. An
    error carries the failing case's index as its ``case`` attribute."""
    ...

def controller_samples(
    spec: tuple[Any, ...],
    *,
    n: int,
    n_d: int,
    period: float,
    v_max: Sequence[float],
    s_l: Sequence[float],
    s_f: Sequence[float],
    d_s: NDArray[np.float64],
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
    """The controller described by ``spec`` for ``n`` floors and ``n_d`` dampers,
    reset, then sampled on each row of the measurements in order; its raw commands
    ``(k, n_d)`` before the loop's clipping to ``[0, v_max]``."""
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
    def derivative(self, state: Sequence[float], e: float, edot: float, i: float) -> list[float]: ...
    def torques(
        self, state: Sequence[float], e: float, edot: float, i: float
    ) -> tuple[float, float, dict[str, float]]: ...
    def simulate(
        self, t: NDArray[np.float64], e: NDArray[np.float64], edot: NDArray[np.float64],
        i: NDArray[np.float64], *, substeps: int = 1, state0: Sequence[float] | None = None,
    ) -> dict[str, NDArray[np.float64]]: ...
    def simulate_controlled(
        self, t: NDArray[np.float64], e: NDArray[np.float64], edot: NDArray[np.float64],
        spec: tuple[Any, ...], *, i_max: float = 1.0, substeps: int = 1,
        state0: Sequence[float] | None = None,
    ) -> dict[str, NDArray[np.float64]]:
        """`simulate` with the current from the rig controller ``spec``
        (``("suspension_backstepping", {...})``), sampled (ZOH), clipped to [0, i_max]."""
        ...
    def controller_samples(
        self, spec: tuple[Any, ...], states: NDArray[np.float64], *, i_max: float = 1.0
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
