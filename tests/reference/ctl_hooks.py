"""Reference of skyhook (Karnopp, Crosby & Harwood 1974) and groundhook (Valasek et al.
1997) control of the suspension rig, plain numpy, on the rig reference's geometry
(reference.suspension_rig): the damper takes power from the body (lever 2) when
``-f_mr dL_f/dalpha_2 omega_2 < 0``, from the wheel (lever 1) when
``-f_mr dL_f/dalpha_1 omega_1 < 0``, for the dissipative force ``sign(f_mr) =
sign(xdot_p)``; the continuous laws ask ``c v`` of the damper, the current from the
reference's inverse of 4.52-4.54."""

from __future__ import annotations

import numpy as np

from . import suspension_tanh
from .suspension_rig import _line


def current(p, L_f0, state, *, hook, i_max, c=None):
    """The current at ``state = [alpha_1, omega_1, alpha_2, omega_2]`` for ``hook`` in
    ``("sky", "ground")``; on-off when ``c`` is None."""
    a1, w1, a2, w2 = state
    L_f, d1, d2 = _line(p, a1, a2, "f")
    xdot_p = d1 * w1 + d2 * w2
    x_p = L_f - L_f0
    arm, w = (d2, w2) if hook == "sky" else (d1, w1)
    power_in = -np.sign(xdot_p) * arm * w       # into the hooked lever per unit |f_mr|
    if not power_in < 0:
        return 0.0
    if c is None:
        return i_max
    return float(suspension_tanh.current(p, c * arm * w, x_p, xdot_p, i_max))
