"""Tanh model of the suspension rig's RD-1097-01 damper, driven by current (seed 4.52-4.54)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import _core
from .._validate import finite_array, real
from ._base import Damper, as_history

__all__ = ["SuspensionTanh"]


class SuspensionTanh(Damper):
    r"""Hyperbolic-tangent model of the Lord RD-1097-01 damper, SI units.

    .. math::

        f &= f_c \tanh(\mu(\dot x_p + p x_p)) + c_{mr}(\dot x_p + p x_p) \\
        f_c &= f_{c1} i_f + f_{c2}, \qquad c_{mr} = c_{mr1} i_f + c_{mr2} \\
        \dot i_f &= -\eta (i_f - i) \quad \text{(optional; else } i_f = i)

    (seed 4.52-4.54, read as in SPEC-NOTES item 8: the seed's ``S_d`` is the piston
    displacement, with ``p x_p`` in both terms). The command is the coil **current**:
    in `simulate`, ``x`` is the piston displacement ``x_p`` (m), ``xdot`` its velocity
    and ``v`` the current ``i`` **in A** (``command = "current"``). State ``[i_f]``.
    `current_for` inverts the model for the current law of the backstepping
    controller (5.62). Preset: ``presets.rd1097()``.

    Parameters
    ----------
    f_c1, f_c2 : float
        Dry-friction force per ampere (N/A) and at zero current (N), >= 0.
    c_mr1, c_mr2 : float
        Viscous coefficient per ampere (N s/(A m)) and at zero current (N s/m), >= 0.
    mu : float
        Slope scale of the tanh (s/m, > 0); ``mu -> inf`` gives the Bingham model.
    p : float
        Hysteresis scale (1/s, >= 0).
    eta : float, optional
        Rate of the first-order filter of the current (1/s); ``None`` for no filter.

    Examples
    --------
    >>> from mrctl.dampers import presets
    >>> d = presets.rd1097()
    >>> f = d.force(d.initial_state(), 0.0, 0.1, 1.0)  # 0.1 m/s at 1 A
    >>> round(f, 2)
    69.7
    >>> round(float(d.current_for(f, 0.0, 0.1, i_max=1.0)), 9)
    1.0
    """

    _core_class = _core.SuspensionTanh
    command = "current"

    def __init__(
        self,
        f_c1: float,
        f_c2: float,
        c_mr1: float,
        c_mr2: float,
        mu: float,
        p: float,
        eta: float | None = None,
    ) -> None:
        super().__init__(f_c1=f_c1, f_c2=f_c2, c_mr1=c_mr1, c_mr2=c_mr2, mu=mu, p=p, eta=eta)

    def current_for(
        self,
        f_desired: ArrayLike,
        x_p: ArrayLike,
        xdot_p: ArrayLike,
        i_max: float,
    ) -> float | NDArray[np.float64]:
        r"""Current giving a desired force, saturated to ``[0, i_max]``.

        Solves 4.52-4.54 for the current (the corrected 5.62):

        .. math::

            i = \frac{f_d - f_{c2}\tanh(\mu s) - c_{mr2} s}{f_{c1}\tanh(\mu s) + c_{mr1} s},
            \qquad s = \dot x_p + p x_p,

        clipped to ``[0, i_max]``; this is the admissible current whose force is closest
        to ``f_d``. Where ``s = 0`` the force does not depend on the current and the
        answer is 0. The filter, if any, is ignored (this is the static inverse).

        Parameters
        ----------
        f_desired : float or array_like
            Desired damper force (N).
        x_p, xdot_p : float or array_like
            Piston displacement (m) and velocity (m/s); broadcast with ``f_desired``.
        i_max : float
            Largest admissible current (A, > 0).

        Returns
        -------
        float or ndarray
            The current (A), a float if all inputs are scalars.

        Raises
        ------
        ParameterError
            If ``i_max`` is not a finite positive real number (a boolean is refused).
        NonFiniteError
            If an input is NaN or infinite.
        ShapeError
            If the inputs do not broadcast together, or are not real numbers (complex,
            booleans, strings).
        """
        i_max = real("i_max", i_max, finite=False)  # NaN/inf: the core names it
        # finite before broadcasting: a NaN broadcast against an empty array vanishes
        arrays = (finite_array("f_desired", f_desired), finite_array("x_p", x_p),
                  finite_array("xdot_p", xdot_p))
        try:
            f, x, xd = np.broadcast_arrays(*arrays)
        except ValueError as exc:
            from ..exceptions import ShapeError

            raise ShapeError(f"arguments do not broadcast: {exc}", argument="f_desired") from None
        shape = f.shape
        i = self._model.current_for(
            as_history("f_desired", f.ravel()),
            as_history("x_p", x.ravel()),
            as_history("xdot_p", xd.ravel()),
            float(i_max),
        )
        return float(i[0]) if shape == () else np.asarray(i).reshape(shape)
