"""Damper parameter sets of the seed and the literature, converted to SI once, here.

Each function returns a new model; the seed's units are given in a comment beside
each value. ``PRESETS`` maps a preset name to its function.
"""

from __future__ import annotations

from collections.abc import Callable

from ._base import Damper
from .bingham import Bingham
from .bouc_wen import BoucWen
from .friction_isolator import FrictionIsolator
from .gavin import Gavin
from .spencer_bouc_wen import SpencerBoucWen
from .suspension_tanh import SuspensionTanh

__all__ = [
    "PRESETS",
    "get",
    "shear_mode_prototype_bouc_wen",
    "shear_mode_prototype_gavin",
    "rd1005",
    "six_story_damper",
    "base_isolated_damper",
    "base_isolator",
    "shear_mode_prototype_bingham",
    "spencer1997_prototype",
    "rd1097",
]

CM = 1e-2  # m per cm


def shear_mode_prototype_bouc_wen() -> BoucWen:
    """Lord shear-mode prototype, Bouc-Wen fit of the seed's 3.2.2 (3.1), n = 1.

    The seed prints beta and phi in cm^-2, but with n = 1 they have units of
    1/length (z has units of length when kappa is dimensionless); read as cm^-1,
    which gives forces up to about 20 N at 3 V as the seed's device produces.
    """
    return BoucWen(
        alpha_a=1.8079 / CM,  # 1.8079 N/cm
        alpha_b=8.0802 / CM,  # 8.0802 N/(cm V)
        c_a=0.0055 / CM,  # 0.0055 N s/cm
        c_b=0.0055 / CM,  # 0.0055 N s/(cm V)
        k_a=0.0,  # k0 = 0 (shear mode, no accumulator)
        k_b=0.0,
        x0=0.0,
        phi=84.0253 / CM,  # 84.0253 cm^-1 (printed cm^-2, see above)
        beta=46.0 / CM,  # 46 cm^-1 (printed cm^-2)
        kappa=80.7337,
        n=1.0,
    )


def shear_mode_prototype_gavin() -> Gavin:
    """Lord shear-mode prototype, Gavin hyperbolic-tangent fit of the seed's 3.2.3 (3.2).

    In 3.2 the ``a`` coefficients are slopes per volt and the ``b`` ones intercepts.
    The fit covers the seed's tests at 0.6-4 V (3.1); it is unphysical near 0 V
    (``k1 < 0``, ``f0 < 0``). Stiff: use a Rosenbrock method (see `Gavin`).
    """
    return Gavin(
        k0_a=0.0193 / CM,  # 0.0193 N/(cm V)
        k0_b=0.5383 / CM,  # 0.5383 N/cm
        k1_a=148.4435 / CM,  # 148.4435 N/(cm V)
        k1_b=-47.4474 / CM,  # -47.4474 N/cm
        c1_a=0.0385 / CM,  # 0.0385 N s/(cm V)
        c1_b=0.0044 / CM,  # 0.0044 N s/cm
        f0_a=4.9328,  # 4.9328 N/V
        f0_b=-1.3704,  # -1.3704 N
        c0=0.7494 / CM,  # 0.7494 N s/cm
        m0=0.00008 / CM,  # 0.00008 N s^2/cm (= 0.008 kg)
        v_ref=0.330 * CM,  # 0.330 cm/s
    )


def rd1005() -> BoucWen:
    """Lord RD-1005 of the 3-story RTHT test (4.20-4.22), already in SI in the seed."""
    return BoucWen(
        alpha_a=33.27,  # N/m
        alpha_b=182.65,  # N/(m V)
        c_a=754.41,  # N s/m
        c_b=712.73,  # N s/(m V)
        k_a=1137.57,  # N/m
        k_b=1443.50,  # N/(m V)
        x0=0.0,  # m
        phi=4209.8,  # m^-2
        beta=4205.2,  # m^-2
        kappa=10246.0,
        n=2.0,
        eta=57.0,  # 1/s
    )


def six_story_damper() -> BoucWen:
    """Shear-mode dampers of the 6-story building (4.2, model 4.9-4.11), n = 2."""
    return BoucWen(
        alpha_a=8.66 / CM,  # 8.66 N/cm
        alpha_b=8.66 / CM,  # 8.66 N/(cm V)
        c_a=0.0064 / CM,  # 0.0064 N s/cm
        c_b=0.0052 / CM,  # 0.0052 N s/(cm V)
        k_a=0.0,
        k_b=0.0,
        x0=0.0,
        phi=300.0 / CM**2,  # 300 cm^-2
        beta=300.0 / CM**2,  # 300 cm^-2
        kappa=120.0,
        n=2.0,
    )


def base_isolated_damper() -> BoucWen:
    """MR damper of the base-isolated 10-story building (4.1, model 4.9-4.11), n = 1."""
    return BoucWen(
        alpha_a=4.5e4,  # N/m
        alpha_b=3.6e4,  # N/(m V)
        c_a=3e2 * 1e3,  # 3e2 kN s/m
        c_b=1.8e2 * 1e3,  # 1.8e2 kN s/(m V)
        k_a=0.0,
        k_b=0.0,
        x0=0.0,
        phi=3e2 / CM,  # 3e2 cm^-1
        beta=3e2 / CM,  # 3e2 cm^-1
        kappa=120.0,
        n=1.0,
    )


def base_isolator(v_s: float = 1e-3, Q: float | str = "physical") -> FrictionIsolator:
    """Friction isolator of the base-isolated building (4.3) as a passive device.

    The parameters of `mrctl.structures.presets.base_isolator` (``Q`` physical ``g sum
    m_i`` by default, ``"printed"`` for the seed's ``sum m_i`` read as N, or N;
    docs/seed-readings.md #4) with the signum regularized over ``v_s`` (m/s; 1 mm/s by default,
    small beside the building's sliding velocities of 0.1-0.5 m/s). Not in
    ``PRESETS`` (those are MR dampers): it ignores the command.

    Examples
    --------
    >>> base_isolator().params["Q"], base_isolator(Q="printed").params["Q"]
    (58839900.0, 6000000.0)
    """
    from ..structures.presets import base_isolator as isolator

    return FrictionIsolator.from_isolator(isolator(Q), v_s=v_s)


def shear_mode_prototype_bingham() -> Bingham:
    """Lord shear-mode prototype, Bingham fit of the seed's 3.2.1 (2.1) at 3 V.

    The seed fits the 4 Hz, 3 V test only, so the parameters do not depend on the
    command (``f_cb = c_0b = 0``): the preset is the damper at 3 V.
    """
    return Bingham(
        f_ca=10.0,  # f_c = 10 N (at 3 V)
        f_cb=0.0,
        c_0a=0.2 / CM,  # c_0 = 0.2 N s/cm (at 3 V)
        c_0b=0.0,
        f_0=0.0,  # shear mode, no accumulator
    )


def spencer1997_prototype(accumulator_offset: bool = True) -> SpencerBoucWen:
    """Prototype damper of Spencer, Dyke, Sain & Carlson (1997), Table 1 (2.5-2.7).

    J. Eng. Mech. 123(3):230-238; their ``gamma`` is ``phi`` and ``A`` is ``kappa``.
    The values could not be checked against the paper with the tools at hand.

    The accumulator's initial displacement ``x0 = 14.3 cm`` makes the spring ``k1 (x -
    x0)`` push with ``k1 x0 = 71.5 N`` at rest: fitted to the damper test, it is part of
    the device, but in a building it is a constant force on the floor (a static
    offset of the equilibrium). Structural examples of that paper are often run without
    it: ``accumulator_offset=False`` sets ``x0 = 0`` (docs/seed-readings.md #29).

    Examples
    --------
    >>> spencer1997_prototype().params["x0"], spencer1997_prototype(False).params["x0"]
    (0.14300000000000002, 0.0)
    """
    return SpencerBoucWen(
        alpha_a=140.0 / CM,  # 140 N/cm
        alpha_b=695.0 / CM,  # 695 N/(cm V)
        c0_a=21.0 / CM,  # 21.0 N s/cm
        c0_b=3.50 / CM,  # 3.50 N s/(cm V)
        c1_a=283.0 / CM,  # 283 N s/cm
        c1_b=2.95 / CM,  # 2.95 N s/(cm V)
        k0=46.9 / CM,  # 46.9 N/cm
        k1=5.00 / CM,  # 5.00 N/cm
        x0=14.3 * CM if accumulator_offset else 0.0,  # 14.3 cm (accumulator offset)
        phi=363.0 / CM**2,  # gamma = 363 cm^-2
        beta=363.0 / CM**2,  # 363 cm^-2
        kappa=301.0,  # A = 301
        n=2.0,
        eta=190.0,  # 190 s^-1
    )


def rd1097() -> SuspensionTanh:
    """Lord RD-1097-01 of the semiactive suspension rig (4.52-4.54), driven by current.

    The seed's values are already SI (its ``N-s/A-m`` is N s/(A m)); the command ``v``
    of this model is the coil current in A (up to 1 A, about 100 N).
    """
    return SuspensionTanh(
        f_c1=62.0,  # 62 N/A
        f_c2=1.5,  # 1.5 N
        c_mr1=48.0,  # 48 N s/(A m)
        c_mr2=14.0,  # 14 N s/m
        mu=130.0,  # 130 s/m
        p=1.0,  # 1 s^-1
    )


PRESETS: dict[str, Callable[[], Damper]] = {
    "shear-mode-prototype-bouc-wen": shear_mode_prototype_bouc_wen,
    "gavin-prototype": shear_mode_prototype_gavin,
    "rd1005": rd1005,
    "six-story": six_story_damper,
    "base-isolated": base_isolated_damper,
    "bingham-prototype-3v": shear_mode_prototype_bingham,
    "spencer1997": spencer1997_prototype,
    "rd1097": rd1097,
}


def get(name: str) -> Damper:
    """The preset called ``name`` (see ``PRESETS``).

    Raises
    ------
    ParameterError
        If there is no such preset.
    """
    from ..exceptions import ParameterError

    try:
        return PRESETS[name]()
    except KeyError:
        raise ParameterError(
            f"argument `name` = {name!r}: unknown preset; known: {sorted(PRESETS)}",
            argument="name",
        ) from None
