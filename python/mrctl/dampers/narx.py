"""NARX neural-network damper model, inference only (seed 3.2.4)."""

from __future__ import annotations

import operator
from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import _core
from .._validate import float_array, is_bool, real
from ..exceptions import ParameterError, ShapeError
from ._base import as_history

__all__ = ["NARX"]


def _array(name: str, a: ArrayLike, ndim: int) -> NDArray[np.float64]:
    """``a`` as a float64 array with ``ndim`` dimensions (a bias may be a column)."""
    arr = float_array(name, a)
    if ndim == 1 and arr.ndim == 2 and arr.shape[1] == 1:
        arr = arr[:, 0]  # MATLAB stores biases as columns
    if arr.ndim != ndim:
        raise ShapeError(
            f"argument `{name}` must be {ndim}-D, got shape {arr.shape}", argument=name
        )
    return arr


def _ints(name: str, seq: Sequence[int]) -> list[int]:
    out = None
    try:
        items = list(seq)
        if not any(is_bool(d) for d in items):  # True is not a delay of 1
            out = [operator.index(d) for d in items]
    except TypeError:
        pass
    if out is None or any(abs(d) >= 2**62 for d in out):
        raise ParameterError(
            f"argument `{name}` must be a sequence of integers, got {seq!r}", argument=name
        )
    return out


def _float(name: str, a: Any) -> float | None:
    if a is None:
        return None
    return real(name, a, finite=False)


class NARX:
    r"""NARX neural-network model of an MR damper (seed 3.2.4, Fig. 3.6b), inference.

    A discrete-time network at the sample period of its training data. At sample
    ``k`` its input is

    .. math::

        \big[u_{k-d}\ \text{for } d \in \text{input\_delays}\big] \,\Vert\,
        \big[y_{k-d}\ \text{for } d \in \text{feedback\_delays}\big],
        \qquad u = (x, \dot x, v),

    each ``u`` contributing its three channels in that order, and the layers are
    ``a_1 = tanh(W1 in + b1)``, ``a_2 = tanh(W2 a_1 + b2)``, ``y = W3 a_2 + b3``
    (the seed: 10-4-1 neurons, tanh, tanh, linear, delay lines of 4 samples; MATLAB
    ``narxnet(0:3, 1:4, [10 4])``). With a normalization (MATLAB ``mapminmax``), each
    input channel is mapped as ``gain * (u - offset) + ymin`` and the output back by
    the inverse of the output map; the fed-back ``y`` is the normalized force.
    Training is not part of mrctl: the weights come from elsewhere.

    Parameters
    ----------
    W1, b1, W2, b2, W3, b3 : array_like
        Weights, shapes ``(h1, 3 len(input_delays) + len(feedback_delays))``,
        ``(h2, h1)``, ``(1, h2)``, and biases of lengths ``h1, h2, 1`` (columns accepted).
        The columns of ``W1`` follow the input order above (MATLAB's ``[IW{1,1} LW{1,2}]``).
    input_delays : sequence of int
        Taps of the ``(x, xdot, v)`` delay line (samples, >= 0, increasing).
    feedback_delays : sequence of int
        Taps of the force delay line (samples, >= 1, increasing).
    hidden_sizes : sequence of int
        Sizes ``(h1, h2)`` of the hidden layers; the weights must match.
    input_gain, input_offset : array_like of 3 floats, optional
        ``mapminmax`` gain (> 0) and ``xoffset`` of ``x, xdot, v``; both or neither.
    input_ymin : float
        ``mapminmax`` ``ymin`` of the inputs (default -1).
    output_gain, output_offset : float, optional
        ``mapminmax`` gain (> 0) and ``xoffset`` of the force; both or neither.
    output_ymin : float
        ``mapminmax`` ``ymin`` of the force (default -1).
    sample_period : float, optional
        Sample period of the training data (s); if given, `simulate` checks ``t``.

    Raises
    ------
    ShapeError
        If a weight or bias does not fit the delays and layer sizes (it is named).
    NonFiniteError
        If a weight or bias holds NaN or infinity.
    ParameterError
        If a delay, layer size, normalization or the sample period is invalid.

    Examples
    --------
    >>> import numpy as np
    >>> rng = np.random.default_rng(0)
    >>> net = NARX(rng.normal(size=(10, 16)), np.zeros(10), rng.normal(size=(4, 10)),
    ...            np.zeros(4), rng.normal(size=(1, 4)), np.zeros(1))
    >>> t = np.arange(0.0, 1.0, 1e-3)
    >>> f = net.simulate(t, np.sin(t), np.cos(t), 1.0)
    >>> f.shape
    (1000,)
    """

    #: What the command ``v`` is.
    command = "voltage"

    def __init__(
        self,
        W1: ArrayLike,
        b1: ArrayLike,
        W2: ArrayLike,
        b2: ArrayLike,
        W3: ArrayLike,
        b3: ArrayLike,
        *,
        input_delays: Sequence[int] = (0, 1, 2, 3),
        feedback_delays: Sequence[int] = (1, 2, 3, 4),
        hidden_sizes: Sequence[int] = (10, 4),
        input_gain: ArrayLike | None = None,
        input_offset: ArrayLike | None = None,
        input_ymin: float = -1.0,
        output_gain: float | None = None,
        output_offset: float | None = None,
        output_ymin: float = -1.0,
        sample_period: float | None = None,
    ) -> None:
        weights = {name: _array(name, a, 2) for name, a in (("W1", W1), ("W2", W2), ("W3", W3))}
        biases = {name: _array(name, a, 1) for name, a in (("b1", b1), ("b2", b2), ("b3", b3))}
        def vec(name: str, a: ArrayLike | None) -> list[float] | None:
            return None if a is None else as_history(name, a).tolist()

        self._model = _core.NARX(
            **weights,
            **biases,
            input_delays=_ints("input_delays", input_delays),
            feedback_delays=_ints("feedback_delays", feedback_delays),
            hidden_sizes=_ints("hidden_sizes", hidden_sizes),
            input_gain=vec("input_gain", input_gain),
            input_offset=vec("input_offset", input_offset),
            input_ymin=real("input_ymin", input_ymin, finite=False),
            output_gain=_float("output_gain", output_gain),
            output_offset=_float("output_offset", output_offset),
            output_ymin=real("output_ymin", output_ymin, finite=False),
            sample_period=_float("sample_period", sample_period),
        )

    @property
    def params(self) -> dict[str, Any]:
        """The parameters as constructor keywords (weights as arrays)."""
        return dict(self._model.params())

    @property
    def input_memory(self) -> int:
        """Samples of ``(x, xdot, v)`` history needed before the first sample."""
        return int(self._model.input_memory)

    @property
    def feedback_memory(self) -> int:
        """Samples of force history needed before the first sample."""
        return int(self._model.feedback_memory)

    def simulate(
        self,
        t: ArrayLike,
        x: ArrayLike,
        xdot: ArrayLike,
        v: ArrayLike | float,
        *,
        f_measured: ArrayLike | None = None,
        u_past: ArrayLike | None = None,
        f_past: ArrayLike | None = None,
    ) -> NDArray[np.float64]:
        """Force history of the network on uniformly sampled inputs.

        Parameters
        ----------
        t : array_like, shape (N,)
            Uniform sample times (s), at the network's sample period.
        x, xdot : array_like, shape (N,)
            Damper displacement (m) and velocity (m/s).
        v : array_like, shape (N,), or float
            Command voltage (V).
        f_measured : array_like, shape (N,), optional
            Measured force (N). If given, the series-parallel (open-loop) mode: the
            measured force is fed back and the result is the one-step-ahead
            prediction. Otherwise the parallel (closed-loop) mode: the network's own
            output is fed back.
        u_past : array_like, shape (input_memory, 3), optional
            ``(x, xdot, v)`` at the samples before ``t[0]``, oldest first (default 0).
        f_past : array_like, shape (feedback_memory,), optional
            Force at the samples before ``t[0]``, oldest first (default 0).

        Returns
        -------
        ndarray, shape (N,)
            Damper force (N) at each sample.

        Raises
        ------
        TimeVectorError
            If ``t`` is not strictly increasing, not uniform (relative 1e-6), or not
            at ``sample_period``.
        ShapeError, NonFiniteError
            For inputs of the wrong length or holding NaN or infinity.
        """
        tt = as_history("t", t)
        n = tt.size
        up = None
        if u_past is not None:
            arr = _array("u_past", u_past, 2)
            if arr.shape[1] != 3:
                raise ShapeError(
                    f"argument `u_past` must have 3 columns (x, xdot, v), got shape {arr.shape}",
                    argument="u_past",
                )
            up = np.ascontiguousarray(arr).ravel()
        return self._model.simulate(
            tt,
            as_history("x", x),
            as_history("xdot", xdot),
            as_history("v", v, n),
            None if f_measured is None else as_history("f_measured", f_measured),
            up,
            None if f_past is None else as_history("f_past", f_past),
        )

    def __repr__(self) -> str:
        p = self.params
        sizes = "-".join(str(s) for s in [*p["hidden_sizes"], 1])
        return (
            f"NARX({sizes}, input_delays={p['input_delays']}, "
            f"feedback_delays={p['feedback_delays']})"
        )
