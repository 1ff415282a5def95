"""Identifiability of a fit: standard errors, correlations and over-parametrization.

From the Jacobian ``J`` of the residual at the fit (in the coordinates' own units) the
Gauss-Newton covariance is ``s^2 (J^T J)^{-1}`` with ``s^2 = |r|^2 / (m - p)``
(e.g. Bates & Watts 1988, Nonlinear Regression Analysis, ch. 2). The singular values
of ``J`` with columns scaled by the coordinates' magnitudes show directions the data
do not determine: a ratio below ``1e-6`` flags an over-parametrized model (the
Bouc-Wen model's ``(alpha, kappa, phi, beta)`` is one: scaling ``z`` by ``a`` leaves
the force unchanged with ``(alpha/a, a kappa, a^(1-n) phi, a^(1-n) beta)``, so with
``n = 1`` the pair ``(alpha, kappa)`` is undetermined; Ikhouane & Rodellar 2005,
Nonlinear Dyn. 42:63-95). The residuals of filtered test data are
correlated in time, so these standard errors are lower bounds of the real scatter.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = ["Identifiability", "analyze", "jacobian", "check_parametrization"]

#: Thresholds: singular-value ratio of an over-parametrized model, correlation of two
#: coordinates the data barely separate, relative standard error of a poorly
#: determined coordinate.
RANK_TOL = 1e-6
CORR_TOL = 0.99
REL_SE_TOL = 0.5


@dataclass
class Identifiability:
    """Standard errors, correlation matrix, scaled singular values and flags."""

    names: list[str]
    values: NDArray[np.float64]
    stderr: NDArray[np.float64]
    covariance: NDArray[np.float64]
    correlation: NDArray[np.float64]
    singular_values: NDArray[np.float64]
    null_directions: list[dict[str, float]]
    flags: list[str] = field(default_factory=list)

    @property
    def over_parametrized(self) -> bool:
        """Whether some direction of the coordinates is not determined by the data."""
        return bool(self.null_directions)

    def rel_stderr(self) -> dict[str, float]:
        """Standard error over ``|value|`` per coordinate."""
        with np.errstate(divide="ignore", invalid="ignore"):
            return {n: float(s / abs(v)) if v != 0 else float("inf")
                    for n, s, v in zip(self.names, self.stderr, self.values)}


def analyze(jac: NDArray[np.float64] | None, residuals: NDArray[np.float64],
            names: Sequence[str], values: Sequence[float],
            at_bound: Sequence[bool] | None = None,
            typical: Sequence[float] | None = None) -> Identifiability:
    """Identifiability of a least-squares point.

    Parameters
    ----------
    jac : ndarray, shape (m, p)
        Derivative of the residuals in the coordinates.
    residuals : ndarray, shape (m,)
        Residuals at the point.
    names, values : sequence
        The coordinates and their values.
    at_bound : sequence of bool, optional
        Coordinates on a bound (their standard errors are not meaningful).
    typical : sequence of float, optional
        Typical magnitudes of the coordinates that scale the Jacobian's columns
        (default ``|values|``; a coordinate at 0 needs one).

    Returns
    -------
    Identifiability
    """
    names = list(names)
    vals = np.asarray(values, dtype=float)
    p = len(names)
    m = residuals.size
    if jac is None or not np.all(np.isfinite(jac)):
        nan = np.full(p, np.inf)
        return Identifiability(names, vals, nan, np.full((p, p), np.inf), np.full((p, p), np.nan),
                               np.zeros(p), [], ["no finite Jacobian at the fit"])
    scale = np.abs(vals) if typical is None else np.maximum(np.abs(vals), np.abs(typical))
    scale = np.where(scale > 0, scale, 1.0)
    Js = jac * scale[None, :]
    U, S, Vt = np.linalg.svd(Js, full_matrices=False)
    s2 = float(residuals @ residuals) / max(m - p, 1)
    smax = S[0] if S.size and S[0] > 0 else 1.0
    null = []
    flags = []
    good = S > RANK_TOL * smax
    for k in np.nonzero(~good)[0]:
        v = Vt[k]
        big = {names[j]: float(v[j]) for j in np.argsort(-np.abs(v)) if abs(v[j]) > 0.1}
        null.append(big)
        flags.append("over-parametrized: the data do not determine the combination of "
                     + ", ".join(big) + f" (scaled singular value ratio {S[k] / smax:.1e})")
    # covariance in scaled coordinates from the determined directions only
    inv = np.zeros_like(S)
    inv[good] = 1.0 / S[good] ** 2
    cov_s = (Vt.T * inv) @ Vt * s2
    cov = cov_s * np.outer(scale, scale)
    se = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    undetermined = np.zeros(p, dtype=bool)
    for k in np.nonzero(~good)[0]:
        undetermined |= np.abs(Vt[k]) > 0.1
    se[undetermined] = np.inf
    with np.errstate(divide="ignore", invalid="ignore"):
        d = np.sqrt(np.diag(cov))
        corr = cov / np.outer(d, d)
    corr[~np.isfinite(corr)] = np.nan
    for i in range(p):
        for j in range(i + 1, p):
            if np.isfinite(corr[i, j]) and abs(corr[i, j]) > CORR_TOL:
                flags.append(f"correlated: {names[i]} and {names[j]} (r = {corr[i, j]:+.4f})")
    for i, n in enumerate(names):
        if at_bound is not None and at_bound[i]:
            flags.append(f"at bound: {n} = {vals[i]:.6g}")
        elif np.isfinite(se[i]) and vals[i] != 0 and se[i] / abs(vals[i]) > REL_SE_TOL:
            flags.append(f"poorly determined: {n} (relative standard error "
                         f"{100 * se[i] / abs(vals[i]):.0f} %)")
    return Identifiability(names, vals, se, cov, corr, S / smax, null, flags)


def jacobian(fun: Callable[[Mapping[str, float]], NDArray[np.float64]],
             values: Mapping[str, float], names: Sequence[str],
             rel_step: float = 1e-6) -> NDArray[np.float64]:
    """Central-difference Jacobian of ``fun(values)`` in the coordinates ``names``."""
    cols = []
    for n in names:
        h = rel_step * max(abs(values[n]), 1e-12)
        up = fun({**values, n: values[n] + h})
        dn = fun({**values, n: values[n] - h})
        cols.append((up - dn) / (2 * h))
    return np.column_stack(cols)


def check_parametrization(model_cls: type, params: Mapping[str, Any], names: Sequence[str],
                          t: NDArray[np.float64], x: NDArray[np.float64],
                          xdot: NDArray[np.float64], v: NDArray[np.float64] | float,
                          **sim: Any) -> Identifiability:
    """Identifiability of the constructor keywords ``names`` of a model on an input.

    Simulates ``model_cls(**params)`` and its perturbations on ``(t, x, xdot, v)`` and
    analyzes the force's Jacobian with unit residual variance; an over-parametrized
    set (e.g. Bouc-Wen's ``alpha, kappa, phi, beta`` together) is flagged. ``sim`` are
    `Damper.simulate` settings (default Dormand-Prince at rtol 1e-10).
    """
    sim = {"method": "dopri5", "rtol": 1e-10, "atol": 1e-14, **sim}

    def force(p: Mapping[str, float]) -> NDArray[np.float64]:
        return model_cls(**{**params, **p}).simulate(t, x, xdot, v, **sim)

    vals = {n: float(params[n]) for n in names}
    J = jacobian(force, vals, names)
    f0 = force(vals)
    r = 1e-3 * np.std(f0) * np.ones_like(f0)
    return analyze(J, r, names, [vals[n] for n in names])
