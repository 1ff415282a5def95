r"""Lognormal fragility curves by maximum likelihood, with bootstrap confidence bands.

A run *exceeds* a limit state (a peak interstory drift ratio, e.g. 0.5 / 1.5 / 2.5 / 5 %)
when its largest drift ratio reaches it or it collapsed. The fragility
:math:`P(\text{exceed} \mid IM = x) = \Phi(\ln(x/\theta)/\beta)` is fitted to the
outcomes :math:`y_j` of all runs at their levels :math:`x_j` by maximizing the binomial
likelihood (Baker 2015, "Efficient analytical fragility function fitting using dynamic
structural analysis", Earthq. Spectra 31(1), 579-599, eq. 11),

.. math::

    \ln L(\theta, \beta) = \sum_j y_j \ln\Phi(z_j) + (1 - y_j)\ln\Phi(-z_j),\qquad
    z_j = \frac{\ln(x_j/\theta)}{\beta},

which serves a fixed grid (multiple stripes) and hunt-and-fill levels alike
(``method="binomial"``). The default for an IDA, ``method="capacity"``, uses the curves
themselves: each record's capacity for a limit is the level at which its IDA curve
reaches it, interpolated linearly between the two runs that bracket it (from the origin
below the first run; a diverged run counts as reaching the collapse drift), right-censored
at the highest level run when the curve never reaches it; the lognormal is fitted to these
capacities by maximum likelihood with censoring (Vamvatsikos & Cornell 2002 sec. 7; FEMA
P695 7.2 for collapse), which a coarse grid resolves far better than the binomial fit of
its stripes. Confidence
bands resample the *records* with replacement (each record's runs go together, the
records being the independent draws) and refit; the band at each level is the
percentile interval of the refitted probabilities.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import special

from ..exceptions import ParameterError, ShapeError

if TYPE_CHECKING:
    import pandas as pd

    from .result import IdaResult

__all__ = ["fit_lognormal", "fit_capacities", "capacities", "fragility", "Fragility",
           "check_limit_states"]

_LN_BETA = (np.log(0.01), np.log(5.0))


def check_limit_states(limit_states: Any) -> NDArray[np.float64]:
    """Limit states (drift ratios) as an array: finite, in (0, 1), strictly increasing.

    Raises
    ------
    ParameterError
        Empty, out of (0, 1), or out of order (``index`` says where).

    Examples
    --------
    >>> check_limit_states([0.005, 0.015, 0.025, 0.05])
    array([0.005, 0.015, 0.025, 0.05 ])
    """
    try:
        x = np.atleast_1d(np.asarray(limit_states, dtype=np.float64))
    except (TypeError, ValueError):
        raise ParameterError("argument `limit_states` must be a sequence of drift ratios",
                             argument="limit_states") from None
    if x.ndim != 1 or x.size == 0:
        raise ParameterError("argument `limit_states` must be a non-empty 1-D sequence",
                             argument="limit_states")
    bad = np.flatnonzero(~(np.isfinite(x) & (x > 0) & (x < 1)))
    if bad.size:
        i = int(bad[0])
        raise ParameterError(f"argument `limit_states`[{i}] = {x[i]!r}: a drift ratio in "
                             "(0, 1) (0.015 is 1.5 %)", argument="limit_states", index=i)
    down = np.flatnonzero(np.diff(x) <= 0)
    if down.size:
        i = int(down[0]) + 1
        raise ParameterError(f"argument `limit_states` out of order: {x[i]!r} after "
                             f"{x[i - 1]!r}; give them increasing", argument="limit_states",
                             index=i)
    return x


def _terms(p: NDArray[np.float64], lx: NDArray[np.float64], y: NDArray[np.float64],
           w: NDArray[np.float64]) -> tuple[float, NDArray[np.float64], NDArray[np.float64]]:
    """Negative log-likelihood, gradient and Hessian in ``(ln theta, ln beta)``."""
    a, b = p
    e = np.exp(-b)
    z = (lx - a) * e
    lp, lq = special.log_ndtr(z), special.log_ndtr(-z)
    f = -float(np.sum(w * (y * lp + (1 - y) * lq)))
    logphi = -0.5 * z * z - 0.5 * np.log(2 * np.pi)
    lam = np.exp(logphi - lp)            # phi / Phi(z)
    mu = np.exp(logphi - lq)             # phi / Phi(-z)
    g1 = w * np.where(y > 0, -lam, mu)                         # d f_j / d z
    g2 = w * np.where(y > 0, lam * (z + lam), mu * (mu - z))   # d2 f_j / d z2
    grad = np.array([np.sum(-g1 * e), np.sum(-g1 * z)])
    h_ab = np.sum(g2 * z * e + g1 * e)
    hess = np.array([[np.sum(g2) * e * e, h_ab], [h_ab, np.sum(g2 * z * z + g1 * z)]])
    return f, grad, hess


def _newton(p: NDArray[np.float64], lx: NDArray[np.float64], y: NDArray[np.float64],
            w: NDArray[np.float64]) -> NDArray[np.float64]:
    """Levenberg-damped Newton iterations on `_terms`, ``ln beta`` kept in `_LN_BETA`."""
    f, g, h = _terms(p, lx, y, w)
    damp = 1e-6
    for _ in range(100):
        try:
            step = np.linalg.solve(h + damp * np.eye(2) * (1 + np.abs(np.diag(h))), -g)
        except np.linalg.LinAlgError:
            damp *= 10
            continue
        q = p + step
        q[1] = np.clip(q[1], *_LN_BETA)
        fq, gq, hq = _terms(q, lx, y, w)
        if fq <= f:
            # converged: the log-likelihood moves by < 1e-10 with a step < 1e-4 in
            # (ln theta, ln beta), or the step itself vanishes
            move = np.max(np.abs(q - p))
            done = (f - fq < 1e-10 and move < 1e-4) or move < 1e-12
            p, f, g, h = q, fq, gq, hq
            damp = max(damp / 10, 1e-12)
            if done:
                break
        else:
            damp *= 10
            if damp > 1e12:
                break
    return p


def fit_lognormal(levels: ArrayLike, exceeded: ArrayLike, weights: ArrayLike | None = None
                  ) -> tuple[float, float]:
    """Maximum-likelihood lognormal fragility ``(theta, beta)`` of binary outcomes.

    Parameters
    ----------
    levels : array_like
        IM level of each run (> 0).
    exceeded : array_like of bool
        Whether each run exceeded the limit state.
    weights : array_like, optional
        A count per run (bootstrap); ones by default.

    Returns
    -------
    theta, beta : float
        Median (units of ``levels``) and log-standard deviation; ``(inf, nan)`` when no
        run exceeded, ``(0, nan)`` when all did. ``beta`` is kept in [0.01, 5]; when the
        outcomes are separable (every run below some level passes, every run above fails)
        the likelihood has no maximum: ``theta`` is then the geometric midpoint of the two
        levels (the level itself when the two meet at one, with both outcomes there) and
        ``beta`` 0.01.

    Examples
    --------
    >>> import numpy as np
    >>> from scipy.stats import norm
    >>> x = np.repeat([0.2, 0.4, 0.6, 0.8, 1.0], 2000)
    >>> rng = np.random.default_rng(1)
    >>> y = rng.random(x.size) < norm.cdf(np.log(x / 0.5) / 0.4)
    >>> theta, beta = fit_lognormal(x, y)
    >>> bool(abs(theta / 0.5 - 1) < 0.03 and abs(beta / 0.4 - 1) < 0.05)
    True
    """
    x = np.asarray(levels, dtype=np.float64).ravel()
    y = np.asarray(exceeded, dtype=bool).ravel().astype(float)
    w = np.ones_like(x) if weights is None else np.asarray(weights, float).ravel()
    if x.shape != y.shape or w.shape != x.shape:
        raise ShapeError("arguments `levels`, `exceeded` (and `weights`) must have one value "
                         "per run", argument="exceeded")
    if x.size == 0 or not np.all(np.isfinite(x) & (x > 0)):
        raise ParameterError("argument `levels` must be non-empty, finite and > 0",
                             argument="levels")
    keep = w > 0
    x, y, w = x[keep], y[keep], w[keep]
    if not np.any(y):
        return float("inf"), float("nan")
    if np.all(y):
        return 0.0, float("nan")
    lx = np.log(x)
    top_ok, low_hit = np.max(lx[y == 0]), np.min(lx[y == 1])
    if top_ok <= low_hit:
        # (quasi-)separable outcomes: the likelihood grows as beta -> 0, for any theta
        # between the two levels (at the level itself when they meet there); report that
        # and the lower bound of beta
        return float(np.exp(0.5 * (top_ok + low_hit))), float(np.exp(_LN_BETA[0]))
    a0 = float(np.average(lx, weights=w))
    b0 = float(np.log(np.clip(np.sqrt(np.average((lx - a0) ** 2, weights=w)) or 0.3, 0.05,
                              2.0)))
    a, b = _newton(np.array([a0, b0]), lx, y, w)
    return float(np.exp(a)), float(np.exp(b))


def fit_capacities(capacities: ArrayLike, censored: ArrayLike | None = None
                   ) -> tuple[float, float]:
    """Maximum-likelihood lognormal ``(theta, beta)`` of capacities, some right-censored.

    Uncensored ones are observed values; a censored one is only known to exceed its
    value. Without censoring, ``theta = exp(mean ln c)`` and ``beta = std ln c`` (the MLE,
    ddof 0); with it, the censored likelihood is maximized (Nelder-Mead). ``(inf, nan)``
    when every capacity is censored; ``beta`` is kept >= 0.01.

    Examples
    --------
    >>> theta, beta = fit_capacities([0.3, 0.6, 1.2])
    >>> round(theta, 6), round(beta, 6)
    (0.6, 0.565952)
    """
    c = np.asarray(capacities, dtype=np.float64).ravel()
    cen = np.zeros(c.shape, bool) if censored is None else \
        np.asarray(censored, bool).ravel()
    if c.size == 0 or cen.shape != c.shape or not np.all(np.isfinite(c) & (c > 0)):
        raise ParameterError("argument `capacities` must be non-empty, finite and > 0, with "
                             "one `censored` flag each", argument="capacities")
    if np.all(cen):
        return float("inf"), float("nan")
    lc = np.log(c)
    lo = float(np.exp(_LN_BETA[0]))
    a0, b0 = float(np.mean(lc[~cen])), float(np.std(lc[~cen]))
    if not np.any(cen):
        return float(np.exp(a0)), max(b0, lo)

    from scipy import optimize

    def nll(p: NDArray[np.float64]) -> float:
        a, b = p[0], np.clip(p[1], *_LN_BETA)
        beta = np.exp(b)
        z = (lc - a) / beta
        obs = -0.5 * z[~cen] ** 2 - b - 0.5 * np.log(2 * np.pi)
        return -float(np.sum(obs) + np.sum(special.log_ndtr(-z[cen])))

    r = optimize.minimize(nll, [a0, np.log(max(b0, 0.1))], method="Nelder-Mead",
                          options={"xatol": 1e-10, "fatol": 1e-12, "maxiter": 4000})
    return float(np.exp(r.x[0])), float(np.exp(np.clip(r.x[1], *_LN_BETA)))


def capacities(result: IdaResult, controller: str, limit: float
               ) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """Per record (in order), the IM at which its IDA curve reaches ``limit`` (drift
    ratio), and whether that is censored (never reached: the highest level run)."""
    g = result._rows(controller)
    caps = np.empty(len(result.records))
    cen = np.zeros(len(result.records), bool)
    reach = max(result.collapse_drift, limit)
    for i, r in enumerate(result.records):
        h = g[g["record"] == r].sort_values("level")
        x = h["level"].to_numpy(float)
        d = h["max_drift_ratio"].to_numpy(float)
        d = np.where(h["collapsed"].to_numpy(bool) & ~np.isfinite(d), reach, d)
        hit = np.flatnonzero(d >= limit)
        if hit.size == 0:
            caps[i], cen[i] = x[-1], True
            continue
        k = int(hit[0])
        x0, d0 = (0.0, 0.0) if k == 0 else (x[k - 1], d[k - 1])
        caps[i] = x0 + (x[k] - x0) * (limit - d0) / (d[k] - d0)
    return caps, cen


def _probability(theta: float, beta: float, x: NDArray[np.float64]) -> NDArray[np.float64]:
    if np.isinf(theta):
        return np.zeros_like(x)
    if theta == 0:
        return np.ones_like(x)
    return special.ndtr(np.log(x / theta) / beta)


@dataclass
class Fragility:
    """Fitted fragilities per controller and limit state, with bootstrap bands.

    Attributes
    ----------
    table : pandas.DataFrame
        One row per controller and limit: ``controller``, ``limit`` (drift ratio),
        ``theta`` (median, SI units of the IM), ``beta``, ``theta_lo``, ``theta_hi``
        (bootstrap percentile interval of the median), ``runs``, ``exceeded``, ``method``.
    confidence : float
        Level of the bands (0.9: the 5-95 % interval).
    boot : dict
        ``(controller, limit) -> (B, 2)`` array of the bootstrap ``(theta, beta)``.
    im : IntensityMeasure or None
    """

    table: pd.DataFrame
    confidence: float
    boot: dict[tuple[str, float], NDArray[np.float64]] = field(repr=False)
    im: Any = None

    def _row(self, controller: str, limit: float) -> pd.Series:
        t = self.table
        m = t[(t["controller"] == controller) & np.isclose(t["limit"], limit, rtol=1e-12)]
        if m.empty:
            raise ParameterError(f"no fragility for controller {controller!r} and limit "
                                 f"{limit!r}", argument="limit")
        return m.iloc[0]

    def probability(self, controller: str, limit: float, x: ArrayLike) -> NDArray[np.float64]:
        """The fitted ``P(exceed limit | IM = x)``."""
        r = self._row(controller, limit)
        return _probability(float(r["theta"]), float(r["beta"]), np.asarray(x, float))

    def band(self, controller: str, limit: float, x: ArrayLike
             ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """The bootstrap percentile band ``(low, high)`` of the probability at ``x``."""
        self._row(controller, limit)
        xs = np.atleast_1d(np.asarray(x, float))
        key = next(k for k in self.boot if k[0] == controller and np.isclose(k[1], limit))
        p = np.array([_probability(t, b, xs) for t, b in self.boot[key]])
        q = 50 * (1 - self.confidence)
        return np.percentile(p, q, axis=0), np.percentile(p, 100 - q, axis=0)

    def plot(self, controller: str | None = None, ax: Any = None, x_max: float | None = None
             ) -> Any:
        """Fragility curves with their bands (`mrctl.risk.plot.plot_fragility`)."""
        from .plot import plot_fragility

        return plot_fragility(self, controller=controller, ax=ax, x_max=x_max)


def fragility(result: IdaResult, limit_states: Sequence[float], *,
              controllers: Sequence[str] | None = None, bootstrap: int = 200,
              confidence: float = 0.9, seed: int = 0, method: str = "capacity"
              ) -> Fragility:
    """Lognormal fragilities of an IDA for drift limit states, with bootstrap bands.

    Parameters
    ----------
    result : IdaResult
    limit_states : sequence of float
        Peak interstory drift ratios, increasing (e.g. ``[0.005, 0.015, 0.025, 0.05]``).
    controllers : sequence of str, optional
        Default: all of the IDA's.
    bootstrap : int
        Resamples of the records (0: no bands).
    confidence : float
        Level of the bands, in (0, 1).
    seed : int
        Seed of the resampling (same seed, same bands).
    method : {"capacity", "binomial"}
        Fit the records' interpolated capacities (default) or the binary outcomes of the
        runs (Baker 2015); see the module docstring.

    Returns
    -------
    Fragility

    Raises
    ------
    ParameterError
        Limit states out of order or out of (0, 1); an unknown controller; bad
        ``bootstrap`` or ``confidence``.
    """
    import pandas as pd

    limits = check_limit_states(limit_states)
    if method not in ("capacity", "binomial"):
        raise ParameterError(f"argument `method` = {method!r}: expected 'capacity' or "
                             "'binomial'", argument="method")
    if isinstance(bootstrap, bool) or not isinstance(bootstrap, (int, np.integer)) \
            or bootstrap < 0:
        raise ParameterError(f"argument `bootstrap` = {bootstrap!r}: an integer >= 0",
                             argument="bootstrap")
    if not (isinstance(confidence, float) and 0 < confidence < 1):
        raise ParameterError(f"argument `confidence` = {confidence!r}: a number in (0, 1)",
                             argument="confidence")
    ctls = list(result.controllers if controllers is None else controllers)
    rng = np.random.default_rng(seed)
    recs = list(result.records)
    picks = [rng.integers(0, len(recs), len(recs)) for _ in range(bootstrap)]
    rows, boot = [], {}
    for c in ctls:
        g = result._rows(c)
        rec_index = g["record"].map({r: i for i, r in enumerate(recs)}).to_numpy()
        x = g["level"].to_numpy(float)
        for lim in limits:
            y = (g["collapsed"].to_numpy(bool) | (g["max_drift_ratio"].to_numpy(float) >= lim))
            if method == "binomial":
                theta, beta = fit_lognormal(x, y)
                fits = np.array([fit_lognormal(x, y, np.bincount(p, minlength=len(recs))
                                               [rec_index]) for p in picks]).reshape(-1, 2)
            else:
                caps, cen = capacities(result, c, float(lim))
                theta, beta = fit_capacities(caps, cen)
                fits = np.array([fit_capacities(caps[p], cen[p]) for p in picks]
                                ).reshape(-1, 2)
            boot[(c, float(lim))] = fits
            q = 50 * (1 - confidence)
            # nearest order statistics: a resample that never exceeds has theta = inf
            lo, hi = (np.percentile(fits[:, 0], [q, 100 - q], method="nearest")
                      if len(fits) else (np.nan, np.nan))
            rows.append(dict(controller=c, limit=float(lim), theta=theta, beta=beta,
                             theta_lo=float(lo), theta_hi=float(hi), runs=int(len(y)),
                             exceeded=int(np.sum(y)), method=method))
    return Fragility(pd.DataFrame(rows), float(confidence), boot, result.im)
