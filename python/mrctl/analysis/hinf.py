r"""The Hinf performance of a run, as Table 7.1 reports it (SPEC-NOTES 12).

The seed measures it "as :math:`\sqrt{\|y_c\|}/\sqrt{\|w\|}`" of the time histories
of the controlled output and the disturbance. Implemented literally, with
:math:`\|y\| = (\int_0^\tau y^T y\,dt)^{1/2}` the L2 norm over the record
(trapezoidal rule on the output times):

.. math:: \mathrm{index} = \sqrt{\|y_c\|_2 / \|w\|_2}

i.e. the square root of the L2 gain the run realizes. It is *not* the quantity
bounded by the LMI's gamma (7.5 bounds :math:`\|y_c\|_2/\|w\|_2` itself); the
literal reading is what gives the seed's order of magnitude: uncontrolled 3-story
building, El Centro x 0.4, ``y_c`` of 7.30, ``w`` in m/s^2: 94.7 (Table 7.1: 207.15),
against an L2 ratio of 8970.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import finite_array
from ..closed_loop import SimulationResult
from ..exceptions import ParameterError, ShapeError
from ._arrays import energy, finite_result, history, time_vector

__all__ = ["hinf_index", "controlled_output", "LAMBDA_1", "LAMBDA_2"]

#: Weights of the relative velocities in y_c (7.30): Lambda_1 = diag{500, 500, 500}.
LAMBDA_1 = (500.0, 500.0, 500.0)
#: Weights of the absolute accelerations in y_c (7.30): Lambda_2 = diag{500, 150, 1000}.
LAMBDA_2 = (500.0, 150.0, 1000.0)


def hinf_index(y_c: ArrayLike, w: ArrayLike, t: ArrayLike) -> float:
    r"""Table 7.1's Hinf performance :math:`\sqrt{\|y_c\|_2}/\sqrt{\|w\|_2}`.

    Parameters
    ----------
    y_c : array_like, shape (N,) or (N, m)
        Controlled output history (e.g. `controlled_output`).
    w : array_like, shape (N,) or (N, p)
        Disturbance history on the same times (the ground acceleration, m/s^2).
    t : array_like, shape (N,)
        Times (s), strictly increasing.

    Returns
    -------
    float
        The square root of the ratio of the L2 norms over ``t``,
        :math:`\|y\|_2 = (\int y^T y\,dt)^{1/2}`, trapezoidal (SPEC-NOTES 12).

    Raises
    ------
    ShapeError, NonFiniteError, TimeVectorError
        On malformed histories.
    ParameterError
        If ``w`` is identically zero.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0.0, 10.0, 1001)
    >>> w = np.sin(2 * np.pi * t)
    >>> round(hinf_index(4.0 * w, w, t), 12)    # sqrt(4) = 2
    2.0
    """
    t = time_vector("t", t)
    yc = history("y_c", y_c, t.size)
    wv = history("w", w, t.size)
    ew = energy(t, wv, "w")
    if ew == 0.0:
        raise ParameterError("argument `w` is identically zero: the Hinf index is undefined",
                             argument="w")
    with np.errstate(over="ignore"):
        ratio = float(np.sqrt(np.sqrt(energy(t, yc, "y_c")) / np.sqrt(ew)))
    return finite_result("w", ratio)


def controlled_output(result: SimulationResult, lambda_1: ArrayLike = LAMBDA_1,
                      lambda_2: ArrayLike = LAMBDA_2) -> NDArray[np.float64]:
    r"""The controlled output of 7.30, :math:`[(\Lambda_1 \dot x_r)^T\;(\Lambda_2 \ddot x_a)^T]^T`.

    The seed's text names the relative displacements for the first block, but its
    :math:`C_1` (7.30) weights the relative velocities; this follows :math:`C_1`.

    Parameters
    ----------
    result : SimulationResult
        A closed-loop run.
    lambda_1, lambda_2 : array_like, shape (n,)
        Diagonals of the weights (defaults: the seed's, for the 3-story building).

    Returns
    -------
    ndarray, shape (N, 2 n)
        ``[lambda_1 * qd, lambda_2 * acc]`` per output time.

    Examples
    --------
    >>> import numpy as np
    >>> from mrctl import records, structures
    >>> from mrctl.closed_loop import simulate
    >>> from mrctl.dampers import presets
    >>> rec = records.bundled("el-centro").scaled(0.4)
    >>> r = simulate(structures.presets.three_story(), [presets.rd1005()],
    ...              "uncontrolled", rec)
    >>> y_c = controlled_output(r)
    >>> y_c.shape[1]
    6
    >>> round(hinf_index(y_c, np.interp(r.t, rec.t, rec.acc), r.t), 1)
    94.7
    """
    if not isinstance(result, SimulationResult):
        raise ParameterError("argument `result` must be a SimulationResult", argument="result")
    n = result.qd.shape[1]
    l1 = finite_array("lambda_1", lambda_1)
    l2 = finite_array("lambda_2", lambda_2)
    for name, lam in (("lambda_1", l1), ("lambda_2", l2)):
        if lam.shape != (n,):
            raise ShapeError(f"argument `{name}` has shape {lam.shape}, expected ({n},)",
                             argument=name)
    return np.hstack([result.qd * l1, result.acc * l2])
