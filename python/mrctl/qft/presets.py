"""The seed's QFT controllers (6.20, 6.21, 6.29, 6.37) with their plants and specs.

Each preset function returns the controller that runs in the closed loop, a
`Compensator` in SI whose input is the measured displacement of the damper's floor
relative to the ground, ``x_ri`` in m, and whose output is a desired damper force in N
(which force is stated per preset); its `Compensator.discretize` output is ready for a
discrete state-space controller. `design` returns a `SeedDesign` with the same
controller in the units of its QFT loop (the plant's input per m), the uncertain plant,
the specs and the design frequencies (the natural frequencies), for `SeedDesign.check`.

Sign: the seed closes ``U = -G X`` (Fig. 6.1, H = 1); with ``U_1 = -F_mr + ...``
(6.15, 6.27) or ``U = -U_d + ...`` (6.15, 6.36) the damper's resisting force (mrctl's
sign, ``G_s = -e_i``) is ``+G x``: the coupling terms of 6.15, 6.18, 6.27, 6.36 are left
out, as in the seed's controllers.

What the printed specs give at the natural frequencies (``SeedDesign.check()``; worst
case over the seed's plant sets, ratio to the bound, <= 1 met; tests/test_qft_presets.py):

- 6-story G1 (6.20) on P1 (6.14), W_s1 = 1.2, W_s3 = 3.4e-4 cm/(N/cm): **fails** W_s1 at
  1.29, 3.85, 9.64, 10.81 Hz (ratio up to 1.20) and W_s3 at 1.29, 3.85, 10.81 Hz (up to
  1.14); 45 of the 90 plants (all with z_0 < 0) are closed-loop unstable. With z_0 > 0
  only it still fails both at 9.64 and 10.81 Hz (W_s1 up to 1.20) and is stable.
- 6-story G2 (6.21) on P2 (6.17 with a_1): fails W_s1 at 1.29-6.11 Hz (up to 1.07) and
  W_s3 at 6.11 Hz (1.03), the z_0 < 0 half unstable; with z_0 > 0 only it meets both
  (W_s1 ratio <= 0.91, W_s3 <= 0.84) and is stable.
- 3-story G1 (6.29) on P1 (6.26), W_s1 = 2, W_s3 = 3e-2 m/N: meets both at the three
  frequencies (W_s1 ratio <= 0.51; W_s3 = 3e-2 m/N is inactive, |P_1| <= 7.1e-7 m/N),
  but the linear loop is **unstable** for every plant of the set (nominal closed-loop
  poles 12.49 +- 33.54j): L_0 crosses -180 deg at +46 dB near 22.2 rad/s, the resonance of P_1
  between the design frequencies, where no bound is computed. It is a force reference for
  the clipped algorithm, not a stabilizing linear feedback.
- 3-story G2 (6.37) on P2 (6.35): meets both (|L| < 0.003 at the design frequencies:
  the loop is nearly open) and is stable over the set.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from ..exceptions import ParameterError
from . import plants as _plants
from .controller import Compensator
from .specs import InputDisturbance, RobustStability
from .validation import SpecResult, validate

__all__ = ["SeedDesign", "design", "six_story_g1", "six_story_g2", "three_story_g1",
           "three_story_g2", "PRESETS", "SIX_STORY_HZ", "THREE_STORY_HZ"]

CM = 1e-2  # m per cm

#: Design frequencies of the 6-story building (measured natural frequencies, 6.2.1), Hz.
SIX_STORY_HZ = (1.29, 3.85, 6.11, 8.22, 9.64, 10.81)
#: Design frequencies of the 3-story building (6.3.1), Hz.
THREE_STORY_HZ = (1.09, 3.17, 4.74)

_Z0_6 = 0.448 * CM  # nominal z_0 of the 6-story dampers, 0.448 cm
_Z0_3 = 1.11  # nominal z_0 of the RD-1005 (6.35 text), m


def _g1_6_cm() -> Compensator:
    # 6.20: x_r1 in cm -> U_d1 in N/cm (6.11: F = a_1 s X + z_0 U_d, z_0 in cm, F in N;
    # the seed says "Newton-centimeter").
    return Compensator.from_tf([7735.14 * 1.44e-6, 7735.14 * 0.0011, 7735.14 * 0.192, 7735.14],
                               [3.887e-7, 2.3762e-4, 0.405, 1.0], name="G1 (6.20)",
                               input_unit="cm", output_unit="N/cm")


def _g2_6_cm() -> Compensator:
    # 6.21, same units as 6.20.
    return Compensator.from_tf([6574 * 7.05e-6, 6574 * 7.16e-4, 6574 * 0.0320, 6574.0],
                               [2.045e-6, 5.225e-4, 0.044, 1.0], name="G2 (6.21)",
                               input_unit="cm", output_unit="N/cm")


def _g1_3() -> Compensator:
    # 6.29: x_r1 in m -> U_1 in N (already SI).
    return Compensator.from_factors(27541034.0, real_zeros=[-1 / 0.002, -1 / 0.068, -1 / 1.960],
                                    real_poles=[-1 / 0.151, -1 / 0.188, -1 / 0.188],
                                    name="G1 (6.29)", input_unit="m", output_unit="N")


def _g2_3() -> Compensator:
    # 6.37: x_r1 in m -> U (u_d of 6.33, N/m; the seed says "Newton-meter").
    # (a s^2 + b s + 1) = (s^2/wn^2 + 2 zeta s/wn + 1) with wn = 1/sqrt(a), zeta = b wn / 2.
    def pair(a: float, b: float) -> tuple[float, float]:
        wn = 1.0 / np.sqrt(a)
        return (wn, 0.5 * b * wn)
    return Compensator.from_factors(
        298.0, complex_zeros=[pair(0.016, 0.073), pair(7.3e-4, 0.051), pair(4.7e-3, 2.15e-3)],
        real_poles=[-1 / 0.017, -1 / 0.033],
        complex_poles=[pair(0.015, 0.095), pair(4.65e-3, 0.060)],
        name="G2 (6.37)", input_unit="m", output_unit="N/m (u_d)")


@dataclass(frozen=True)
class SeedDesign:
    """A seed QFT design: loop controller, running controller, plant set and specs.

    Attributes
    ----------
    name, equation : str
    loop_controller : Compensator
        ``G`` in the loop's units (plant output m -> plant input), ``L = G P``.
    controller : Compensator
        The running controller: x_ri (m) -> desired damper force (N); see its ``notes``.
    plant : UncertainPlant
    specs : tuple of Spec
    omegas : ndarray
        Design frequencies, rad/s.
    """

    name: str
    equation: str
    loop_controller: Compensator
    controller: Compensator
    plant: _plants.UncertainPlant
    specs: tuple[RobustStability | InputDisturbance, ...]
    omegas: np.ndarray = field(repr=False)

    def check(self) -> dict[str, SpecResult]:
        """`validate` the loop controller at the design frequencies."""
        return validate(self.loop_controller, self.plant, self.specs, self.omegas)


def _six(floor: int, z0_signs: tuple[int, ...] = (-1, 1)) -> SeedDesign:
    g_cm = _g1_6_cm() if floor == 1 else _g2_6_cm()
    eq = "6.20" if floor == 1 else "6.21"
    # Loop units: x in m -> u_d in N/m: 100 cm/m in, 100 (N/m)/(N/cm) out.
    loop = g_cm.with_units(1.0 / CM, 1.0 / CM, "m", "N/m (u_d)", name=f"G{floor} ({eq}) SI")
    run = g_cm.with_units(
        1.0 / CM, 0.448, "m", "N", name=f"six-story G{floor} ({eq})",
        notes=f"input: x_r{floor} (m, floor {floor} relative to the ground); output: the "
              f"desired controllable damper force f* = z_0 U_d{floor} (N) with the nominal "
              "z_0 = 0.448 cm (6.9, 6.11): U_d (N/cm) = G(s) x (cm). Physical force (no RTHT "
              "scale in this building).")
    specs = (RobustStability(1.2),  # W_s1 = 1.2
             InputDisturbance(3.4e-4 * CM**2))  # W_s3 = 3.4e-4 cm/(N/cm) = 3.4e-8 m/(N/m)
    return SeedDesign(f"six-story G{floor}", eq, loop, run,
                      _plants.six_story(floor, z0_signs=z0_signs), specs,
                      2 * np.pi * np.array(SIX_STORY_HZ))


def _three(which: int, z0_signs: tuple[int, ...] = (-1, 1)) -> SeedDesign:
    if which == 1:
        g = _g1_3()
        run = Compensator(g.num, g.den, name="three-story G1 (6.29)", input_unit="m",
                          output_unit="N",
                          notes="input: x_r1 (m, first floor relative to the ground); output: "
                                "the desired damper force on the structure F_mr (N) of 6.24-6.27, "
                                "i.e. the applied (RTHT-scaled) force S_F f*: divide by S_F = 60 "
                                "for the physical RD-1005 force (Measurements.force is the "
                                "applied one).")
        plant = _plants.three_story_clipped()
        specs = (RobustStability(2.0),  # W_s1 = 2
                 InputDisturbance(3e-2))  # W_s3 = 3e-2, m/N as printed
        return SeedDesign("three-story G1", "6.29", g, run, plant, specs,
                          2 * np.pi * np.array(THREE_STORY_HZ))
    g = _g2_3()
    run = g.with_units(1.0, _plants.RTHT_S_F * _Z0_3, "m", "N", name="three-story G2 (6.37)",
                       notes="input: x_r1 (m); output: the desired controllable part of the "
                             "applied damper force S_F z_0 u_d (N) of 6.33 with the nominal "
                             "z_0 = 1.11 m and S_F = 60: u_d = output / 66.6 (N/m) is the "
                             "alpha_mra + alpha_mrb v demand of 6.31 for the model inversion.")
    specs = (RobustStability(2.0),  # W_s1 = 2
             InputDisturbance(3e-2))  # W_s3 = 3e-2, plant units m/(N/m) as printed
    return SeedDesign("three-story G2", "6.37", g, run,
                      _plants.three_story_model(z0_signs=z0_signs), specs,
                      2 * np.pi * np.array(THREE_STORY_HZ))


def six_story_g1() -> Compensator:
    """6-story G1 (6.20): x_r1 (m) -> desired damper force z_0 U_d1 (N), z_0 = 0.448 cm.

    The seed's 6.20 takes x in cm and gives U_d1 in N/cm; here ``f* = 44.8 G_1(s) x``.
    """
    return _six(1).controller


def six_story_g2() -> Compensator:
    """6-story G2 (6.21): x_r2 (m) -> desired damper force z_0 U_d2 (N), z_0 = 0.448 cm."""
    return _six(2).controller


def three_story_g1() -> Compensator:
    """3-story clipped QFT G1 (6.29): x_r1 (m) -> applied desired force F_mr (N, S_F f*)."""
    return _three(1).controller


def three_story_g2() -> Compensator:
    """3-story model-based QFT G2 (6.37): x_r1 (m) -> applied S_F z_0 u_d (N), z_0 = 1.11 m."""
    return _three(2).controller


_DESIGNS: dict[str, Callable[..., SeedDesign]] = {
    "six-story-g1": lambda s: _six(1, s), "six-story-g2": lambda s: _six(2, s),
    "three-story-g1": lambda s: _three(1, s), "three-story-g2": lambda s: _three(2, s)}

#: Preset name -> running-controller function.
PRESETS: dict[str, Callable[[], Compensator]] = {
    "six-story-g1": six_story_g1, "six-story-g2": six_story_g2,
    "three-story-g1": three_story_g1, "three-story-g2": three_story_g2}


def design(name: str, z0_signs: tuple[int, ...] = (-1, 1)) -> SeedDesign:
    """The `SeedDesign` called ``name`` (keys of ``PRESETS``).

    ``z0_signs=(1,)`` keeps only z_0 > 0 in the plant sets that carry z_0 (the seed's
    sets hold both signs; ignored for "three-story-g1").

    Raises
    ------
    ParameterError
        Unknown name.
    """
    try:
        factory = _DESIGNS[name]
    except KeyError:
        raise ParameterError(f"unknown QFT preset {name!r}; choose from {sorted(_DESIGNS)}",
                             argument="name") from None
    return factory(z0_signs)
