"""The seed's QFT controllers in the closed loop (ch. 6): the compensators of
`mrctl.qft.presets` (6.20, 6.21 for the 6-story building, 6.29, 6.37 for the 3-story
one) discretized at the controller period and run in Rust as a `LinearFeedback`.

Each compensator takes the displacement of its damper's floor relative to the ground
(``x_ri``, m; the engine's ``q`` of that floor) and the voltage comes from one of two laws:

- ``qft-model``: the compensator's output is the demand ``u_d`` of 6.9 (6-story) or
  6.31 (3-story, 6.37; N/m, physical). ``u_d = alpha_mra + alpha_mrb v`` is never below
  ``alpha_mra > 0`` and the force's sign comes from ``z_0`` ("either the maximum or the
  minimum value depending on the signs of velocity", 6.2.1), so ``U_d`` is a magnitude:
  ``v = clip((|U_d| - alpha_mra) / alpha_mrb, 0, V_max)`` (docs/seed-readings.md, "QFT
  voltage laws"; the ``"magnitude"`` law of `LinearFeedback`). The linear part 6.30
  (``a_1``, ``a_2``) is the plant's uncertainty in the design (6.35), not a command.
- ``qft-clipped``: the compensator's output is a desired damper force ``f_c`` (N,
  applied). For the 3-story G1 (6.29) it is the force ``F_mr`` of 6.24-6.27, signed, and
  ``v = V_max H((f_c - f) f)`` (Dyke et al. 1996, Smart Mater. Struct. 5: 565-575; seed
  5.48). Where it is ``z_0 U_d`` (the 6-story 6.20, 6.21; the 3-story 6.37 with
  ``design="G2"``), the same magnitude reading gives the clipped law on magnitudes,
  ``v = V_max H(|f_c| - |f|)``.

``input_unit`` reads the compensator's input in another unit than the seed prints: the
3-story 6.37 in SI (input m, K in kN/m) never lifts ``|u_d|`` above ``alpha_mra`` and
commands 0 V throughout; read in cm it acts (its DC loop gain is ~1 on the plant with K
in N/m, docs/seed-readings.md, "3-story QFT controllers"): a reconstruction, not the
seed's stated units.

Sign (which reading is implemented): the seed closes ``U = -G X`` with ``U_1 = -F_mr +
...`` (6.27) or ``U = -U_d + ...`` (6.15, 6.36), so ``F_mr = +G x`` and ``u_d = +G x``;
``F_mr`` is the damper force on the floor with ``-F_mr`` in 6.23, i.e. the damper's
resisting force, the sign of `LinearFeedback`'s ``f_c`` (positive resists a positive
elongation velocity, elongation ``D_s q = x_ri``). The compensators feed back a
displacement, not a velocity, so ``f_c`` is not dissipative by itself (6.29 even
destabilizes its own linear loop, `mrctl.qft.presets`); the semiactive laws only
choose ``v`` in ``[0, V_max]``, and the damper cannot inject energy:
tests/test_controllers_qft.py checks that J3 stays below the uncontrolled building's.

Structures: 3 floors with one damper between the ground and floor 1 (the 3-story
presets; ``design="G1"`` (6.29, default of ``qft-clipped``) or ``"G2"`` (6.37, default
and only choice of ``qft-model``)); 6 floors with dampers between the ground and floors
1 and 2 (G1 of 6.20 on damper 1, G2 of 6.21 on damper 2).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ..dampers import BoucWen
from ..exceptions import ParameterError
from ..qft import presets as qft_presets
from ..structures import Structure
from ._registry import register
from .linear_feedback import LinearFeedback

__all__ = ["QftController", "DEFAULT_PERIOD", "DESIGNS"]

#: Default controller period (s): the seed's T_s = 5e-4 s (6.3.2).
DEFAULT_PERIOD = 5e-4

#: The compensators' input unit as the seed prints it (6.20, 6.21: cm; 6.29, 6.37: m).
PRINTED_INPUT_UNIT = {3: "m", 6: "cm"}

_M_PER = {"m": 1.0, "cm": 1e-2}

#: Preset names per (floors, design); the 6-story runs both compensators.
DESIGNS = {(3, "G1"): ("three-story-g1",), (3, "G2"): ("three-story-g2",),
           (6, "G1+G2"): ("six-story-g1", "six-story-g2")}


def _presets(structure: Structure, design: str | None, law: str) -> tuple[str, ...]:
    n, nd = structure.n_dof, structure.n_dampers
    d_s = np.asarray(structure.D_s, dtype=float)
    if n == 3:
        want = np.eye(1, 3)
        default = "G1" if law == "clipped" else "G2"
    elif n == 6:
        want = np.eye(2, 6)
        default = "G1+G2"
    else:
        raise ParameterError(f"the QFT controllers are designed for the seed's 3-story and "
                             f"6-story buildings; this structure has {n} floors",
                             argument="structure")
    if nd != want.shape[0] or not np.array_equal(d_s, want):
        where = "the ground and floor 1" if n == 3 else "the ground and floors 1 and 2"
        raise ParameterError(f"the {n}-story QFT controllers need {want.shape[0]} damper(s) "
                             f"between {where} (D_s = {want.tolist()}), got D_s = "
                             f"{d_s.tolist()}", argument="structure")
    design = default if design is None else design
    if (n, design) not in DESIGNS:
        choices = sorted(k[1] for k in DESIGNS if k[0] == n)
        raise ParameterError(f"argument `design` = {design!r}: the {n}-story building has "
                             f"{', '.join(choices)}", argument="design")
    if law == "model" and (n, design) == (3, "G1"):
        raise ParameterError("argument `design` = 'G1': 6.29 gives a force for the clipped "
                             "law, not the demand u_d of 6.31; qft-model uses G2 (6.37)",
                             argument="design")
    return DESIGNS[n, design]


class QftController(LinearFeedback):
    """The seed's QFT compensators on ``structure`` with a clipped or model-based law.

    Parameters
    ----------
    structure : mrctl.structures.Structure
        The 3-story building (one damper, ground-floor 1) or the 6-story one (dampers
        ground-floor 1 and ground-floor 2).
    dampers : sequence of mrctl.dampers.Damper
        The damper models; ``BoucWen`` for ``law="model"`` (its ``alpha_a``,
        ``alpha_b`` invert 6.31).
    law : {"clipped", "model"}
        Clipped algorithm 5.48 on the compensator's force, or the inversion of 6.31.
    design : {"G1", "G2"}, optional
        3-story only: 6.29 (default for ``"clipped"``) or 6.37 (default and only choice
        for ``"model"``).
    period : float
        Controller period (s) the compensators are discretized at.
    method : {"tustin", "zoh"}
        Discretization (`mrctl.qft.Compensator.discretize`).
    input_unit : {"m", "cm"}, optional
        The unit the compensator's input is read in (default: as the seed prints it, m
        for 6.29 and 6.37, cm for 6.20 and 6.21); another unit scales the measured
        displacement by the ratio (a reconstruction, see the module notes).

    Attributes
    ----------
    presets : tuple of str
        The `mrctl.qft.presets` names in the loop, one per damper.
    voltage_law : str
        ``"magnitude-inverse"`` (|U_d| inverted), ``"clipped"`` (5.48 on a signed force)
        or ``"magnitude-clipped"`` (5.48 on magnitudes).
    input_unit : str
        The unit the input is read in.

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> from mrctl.dampers import presets as dp
    >>> c = QftController(presets.three_story(), [dp.rd1005()], law="clipped")
    >>> c.presets, c.requires
    (('three-story-g1',), ('force', 'q'))
    """

    def __init__(self, structure: Structure, dampers: Sequence[Any], *, law: str,
                 design: str | None = None, period: float = DEFAULT_PERIOD,
                 method: str = "tustin", input_unit: str | None = None) -> None:
        if law not in ("clipped", "model"):
            raise ParameterError(f"argument `law` = {law!r}: expected 'clipped' or 'model'",
                                 argument="law")
        names = _presets(structure, design, law)
        printed = PRINTED_INPUT_UNIT[structure.n_dof]
        unit = printed if input_unit is None else input_unit
        if unit not in _M_PER:
            raise ParameterError(f"argument `input_unit` = {input_unit!r}: expected 'm' or "
                                 "'cm'", argument="input_unit")
        # x read in `unit` instead of `printed`: the input is scaled by m_printed / m_unit.
        k_in = _M_PER[printed] / _M_PER[unit]
        if len(dampers) != len(names):
            raise ParameterError(f"argument `dampers` has {len(dampers)} models, the "
                                 f"structure {len(names)} dampers", argument="dampers")
        blocks, alpha_a, alpha_b = [], [], []
        for j, name in enumerate(names):
            if law == "clipped":
                comp = qft_presets.PRESETS[name]()  # x_ri (m) -> desired force (N)
            else:
                m = dampers[j]
                if not isinstance(m, BoucWen):
                    raise ParameterError(f"argument `dampers`[{j}] must be a mrctl.dampers."
                                         "BoucWen for the inversion of 6.9/6.31",
                                         argument="dampers")
                alpha_a.append(m.params["alpha_a"])
                alpha_b.append(m.params["alpha_b"])
                comp = qft_presets.design(name).loop_controller  # x_ri (m) -> u_d (N/m)
            A, B, C, D = comp.discretize(period, method)
            blocks.append((A, B * k_in, C, D * k_in))
        import scipy.linalg as sla  # on first use: slow to import

        A = sla.block_diag(*(b[0] for b in blocks))
        B = sla.block_diag(*(b[1] for b in blocks))
        C = sla.block_diag(*(b[2] for b in blocks))
        D = sla.block_diag(*(b[3] for b in blocks))
        signed_force = law == "clipped" and names == ("three-story-g1",)  # 6.29: F_mr
        kw: dict[str, Any]
        if law == "model":
            self.voltage_law = "magnitude-inverse"
            kw = dict(law="magnitude", alpha_a=alpha_a, alpha_b=alpha_b)
        elif signed_force:
            self.voltage_law = "clipped"
            kw = dict(law="clipped")
        else:
            self.voltage_law = "magnitude-clipped"
            kw = dict(law="magnitude")
        super().__init__([("q", j) for j in range(len(names))], A, B, C, D, period=period,
                         name=f"qft-{law}", **kw)
        self.presets = names
        self.method = method
        self.input_unit = unit


def _period(period: float | None, dt: float | None) -> float:
    if period is not None:
        return period
    return DEFAULT_PERIOD if dt is None else max(dt, DEFAULT_PERIOD)


@register("qft-clipped")
def _qft_clipped(structure: Any, dampers: Any, *, v_max: float = 5.0, period: float | None = None,
                 dt: float | None = None, design: Any = None, method: Any = "tustin",
                 input_unit: Any = None) -> QftController:
    """Clipped QFT (6.3): the force of 6.29 (3-story) with ``v = V_max H((f_c - f) f)``,
    or z_0 U_d of 6.20/6.21 (6-story; 6.37 with ``design="G2"``) with the clipped law on
    magnitudes ``v = V_max H(|f_c| - |f|)``, from the floor displacement.

    Options: ``design`` ("G1" | "G2", 3-story), ``method`` ("tustin" | "zoh"),
    ``input_unit`` ("m" | "cm"; default as printed); ``period`` defaults to 5e-4 s (or
    the run's ``dt`` if longer).
    """
    return QftController(structure, dampers, law="clipped", design=design,
                         period=_period(period, dt), method=method, input_unit=input_unit)


@register("qft-model")
def _qft_model(structure: Any, dampers: Any, *, v_max: float = 5.0, period: float | None = None,
               dt: float | None = None, design: Any = None, method: Any = "tustin",
               input_unit: Any = None) -> QftController:
    """Model-based QFT (6.3): ``U_d`` of 6.37 (3-story) or 6.20/6.21 (6-story) from the
    floor displacement, ``v = (|U_d| - alpha_mra) / alpha_mrb`` (6.9, 6.31 inverted on
    the magnitude), clipped to ``[0, V_max]``.

    Options: ``method`` ("tustin" | "zoh"), ``input_unit`` ("m" | "cm": 3-story 6.37 read
    in cm is the reconstruction of docs/seed-readings.md); ``period`` as ``qft-clipped``.
    """
    return QftController(structure, dampers, law="model", design=design,
                         period=_period(period, dt), method=method, input_unit=input_unit)
