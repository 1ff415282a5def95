r"""Horowitz-Sidi bounds on the Nichols chart (seed 6.1, "Bound generation").

At one frequency, the bound of a specification is the set of nominal loop values
``L_0 = G P_0`` (phase, gain) for which some plant of the template violates it. For
each phase of ``L_0`` on a grid, `bounds` returns the *forbidden* gain intervals in dB:
a lower-type bound (``L_0`` must lie above) is ``(-inf, g]``, an upper-type bound
(``L_0`` must lie below) ``[g, +inf)``, a two-sided bound (the closed "island" of robust
stability around -180 deg) ``[g_lo, g_hi]``; a union of such intervals in general.
``Bound.lower`` and ``Bound.upper`` are the
lowest and highest forbidden gains per phase (``-inf``/``+inf`` when the forbidden set
is unbounded, NaN where no gain is forbidden).

Magnitude specifications are solved in closed form: per template point and phase the
spec is a quadratic inequality in the loop gain (Chait & Yaniv 1993, Int. J. Robust
Nonlinear Control 3(1):47-54), whose roots are the bound; the forbidden set of the
template is the union over its points. Specifications without a closed form
(`Tracking`) are found by a scan of the gain (``scan_step_db``) and bisection of each
sign change to 1e-6 dB; like the QFT toolbox (Borghesani, Chait & Yaniv 1995) and
openQsyn, the scan can miss a forbidden sliver thinner than the scan step.
`combine` keeps, per frequency, the union of the forbidden sets of several
specifications: the most restrictive bound.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._typing import FloatArray
from ..exceptions import ParameterError, SettingError, ShapeError
from .specs import (
    ControlEffort,
    InputDisturbance,
    OutputDisturbance,
    RobustStability,
    Spec,
    Tracking,
)
from .templates import Template

__all__ = ["Bound", "bounds", "combine", "default_phases", "SPEC_NAMES"]

#: Short names accepted by `bounds` for ``spec``.
SPEC_NAMES = {"stability": RobustStability, "output": OutputDisturbance,
              "input": InputDisturbance, "effort": ControlEffort}

_BISECT_TOL_DB = 1e-6


def default_phases(step_deg: float = 1.0) -> NDArray[np.float64]:
    """The phase grid ``-360, -360 + step, ..., 0`` degrees."""
    if not (np.isfinite(step_deg) and 0 < step_deg <= 90):
        raise ParameterError(f"argument `step_deg` = {step_deg!r} must be in (0, 90]",
                             argument="step_deg")
    n = int(round(360.0 / step_deg))
    return np.linspace(-360.0, 0.0, n + 1)


def _merge(iv: NDArray[np.float64]) -> NDArray[np.float64]:
    """Union of intervals ``iv`` (k, 2) (NaN rows dropped), sorted, disjoint."""
    iv = iv[~np.isnan(iv[:, 0])]
    if iv.shape[0] == 0:
        return np.empty((0, 2))
    iv = iv[np.argsort(iv[:, 0], kind="stable")]
    out = [iv[0].copy()]
    for lo, hi in iv[1:]:
        if lo <= out[-1][1]:
            out[-1][1] = max(out[-1][1], hi)
        else:
            out.append(np.array([lo, hi]))
    return np.array(out)


def _pack(per_phase: list[NDArray[np.float64]]) -> NDArray[np.float64]:
    m = max([1] + [p.shape[0] for p in per_phase])
    out = np.full((len(per_phase), m, 2), np.nan)
    for j, p in enumerate(per_phase):
        out[j, :p.shape[0]] = p
    return out


def _nan_reduce(f: Callable[..., Any], a: NDArray[np.float64]) -> NDArray[np.float64]:
    empty = np.all(np.isnan(a), axis=1)
    filled = np.where(empty[:, None], 0.0, a)
    out = f(filled, axis=1)
    out[empty] = np.nan
    return out


def _db(k: NDArray[np.float64]) -> NDArray[np.float64]:
    with np.errstate(divide="ignore", invalid="ignore"):
        return 20.0 * np.log10(k)


def _quadratic_forbidden(a: ArrayLike, b: ArrayLike, c: ArrayLike) -> NDArray[np.float64]:
    """Forbidden intervals (dB) of ``a k^2 + b k + c < 0`` over ``k > 0``: shape (..., 2, 2)."""
    a, b, c = np.broadcast_arrays(np.asarray(a, float), np.asarray(b, float), np.asarray(c, float))
    out = np.full(a.shape + (2, 2), np.nan)
    inf = np.inf
    scale = np.maximum(np.abs(b), 1e-300)
    lin = np.abs(a) * np.maximum(np.abs(c), 1e-300) <= 1e-24 * scale**2  # a ~ 0 at k ~ -c/b
    lin &= ~((b == 0) & (a != 0))
    disc = b * b - 4 * a * c
    with np.errstate(divide="ignore", invalid="ignore"):
        sq = np.sqrt(np.maximum(disc, 0.0))
        qq = -0.5 * (b + np.where(b >= 0, 1.0, -1.0) * sq)
        r_a = qq / a
        r_b = np.where(qq != 0, c / qq, 0.0)
    r1, r2 = np.minimum(r_a, r_b), np.maximum(r_a, r_b)
    d1, d2 = _db(r1), _db(r2)
    # a > 0: forbidden between the roots.
    m = (~lin) & (a > 0) & (disc > 0) & (r2 > 0)
    out[m, 0, 0] = np.where(r1[m] > 0, d1[m], -inf)
    out[m, 0, 1] = d2[m]
    # a < 0: forbidden outside the roots.
    m_all = (~lin) & (a < 0) & ((disc <= 0) | (r2 <= 0))
    out[m_all, 0] = (-inf, inf)
    m = (~lin) & (a < 0) & (disc > 0) & (r2 > 0)
    m_up = m & (r1 <= 0)
    out[m_up, 0] = np.stack([d2[m_up], np.full(m_up.sum(), inf)], axis=-1)
    m_two = m & (r1 > 0)
    out[m_two, 0] = np.stack([np.full(m_two.sum(), -inf), d1[m_two]], axis=-1)
    out[m_two, 1] = np.stack([d2[m_two], np.full(m_two.sum(), inf)], axis=-1)
    # a ~ 0: b k + c < 0.
    with np.errstate(divide="ignore", invalid="ignore"):
        k0 = -c / b
    m = lin & (b > 0) & (k0 > 0)
    out[m, 0] = np.stack([np.full(m.sum(), -inf), _db(k0[m])], axis=-1)
    m = lin & (b < 0)
    mp = m & (k0 > 0)
    out[mp, 0] = np.stack([_db(k0[mp]), np.full(mp.sum(), inf)], axis=-1)
    mn = m & (k0 <= 0)
    out[mn, 0] = (-inf, inf)
    m = lin & (b == 0) & (c < 0)
    out[m, 0] = (-inf, inf)
    return out


def _closed_form(spec: Spec, t: Template, P0: complex,
                 phases_deg: NDArray[np.float64]) -> NDArray[np.float64]:
    W = spec.weight(t.omega)
    ph = np.radians(phases_deg)
    alpha, beta = spec.alpha_beta(t.points, P0, ph)
    q = np.exp(1j * ph)[:, None] * (t.points / P0)[None, :]
    a = W * W * np.abs(q) ** 2 - np.abs(beta) ** 2
    b = 2.0 * (W * W * q.real - (np.conj(alpha) * beta).real)
    c = W * W - np.abs(alpha) ** 2
    iv = _quadratic_forbidden(a, b, c)  # (phase, point, 2, 2)
    iv = iv.reshape(phases_deg.size, -1, 2)
    return _pack([_merge(iv[j]) for j in range(phases_deg.size)])


def _violation(spec: Spec | Tracking, t: Template, P0: complex, phase_rad: NDArray[np.float64],
               gain_db: NDArray[np.float64]) -> NDArray[np.float64]:
    """Spec violation (dB, > 0 forbidden) at L_0 = 10^(g/20) e^{j phi}; broadcast phase x gain."""
    k = 10.0 ** (gain_db / 20.0)
    L0 = k * np.exp(1j * phase_rad)
    L = L0[..., None] * (t.points / P0)
    if isinstance(spec, Tracking):
        return spec.violation(L, t.omega)
    G = L0[..., None] / P0
    mag = spec.magnitude(L, t.points, G)
    with np.errstate(divide="ignore"):
        return (20 * np.log10(mag)).max(axis=-1) - 20 * np.log10(spec.weight(t.omega))


def _bisection(spec: Spec | Tracking, t: Template, P0: complex, phases_deg: NDArray[np.float64],
               gain_range_db: tuple[float, float], scan_step_db: float) -> NDArray[np.float64]:
    g = np.arange(gain_range_db[0], gain_range_db[1] + 0.5 * scan_step_db, scan_step_db)
    ph = np.radians(phases_deg)
    chunk = max(1, int(2e6 // (g.size * t.points.size)))
    v = np.concatenate([_violation(spec, t, P0, ph[j:j + chunk, None], g[None, :])
                        for j in range(0, ph.size, chunk)])  # (phase, gain)
    bad = v > 0
    jj, ii = np.nonzero(bad[:, 1:] != bad[:, :-1])
    lo, hi = g[ii].copy(), g[ii + 1].copy()
    lo_bad = bad[jj, ii]
    for _ in range(int(np.ceil(np.log2(scan_step_db / _BISECT_TOL_DB)))):
        mid = 0.5 * (lo + hi)
        vb = _violation(spec, t, P0, ph[jj], mid) > 0
        same = vb == lo_bad
        lo = np.where(same, mid, lo)
        hi = np.where(same, hi, mid)
    edge = 0.5 * (lo + hi)
    per_phase = []
    for j in range(phases_deg.size):
        e = edge[jj == j]
        starts_bad = bool(bad[j, 0])
        pts = np.concatenate([[-np.inf] if starts_bad else [], e,
                              [np.inf] if (bad[j, -1]) else []])
        per_phase.append(pts.reshape(-1, 2) if pts.size else np.empty((0, 2)))
    return _pack(per_phase)


@dataclass(frozen=True, eq=False)
class Bound:
    """The bound of one or several specifications at one frequency.

    Attributes
    ----------
    omega : float
        Frequency, rad/s.
    phases : ndarray
        Phase grid of ``L_0``, degrees.
    intervals : ndarray, shape (n_phases, m, 2)
        Forbidden gain intervals of ``L_0`` in dB per phase (NaN rows: none);
        ``-inf``/``+inf`` for unbounded ones.
    specs : tuple
        The specifications (and templates) it was computed from, to evaluate it at any
        phase (`at`).
    """

    omega: float
    phases: NDArray[np.float64]
    intervals: NDArray[np.float64]
    name: str
    _parts: tuple[tuple[Any, ...], ...] = field(repr=False, default=())

    @property
    def lower(self) -> NDArray[np.float64]:
        """Lowest forbidden gain per phase, dB (``-inf``: down to zero gain; NaN: none)."""
        return _nan_reduce(np.nanmin, self.intervals[:, :, 0])

    @property
    def upper(self) -> NDArray[np.float64]:
        """Highest forbidden gain per phase, dB (``+inf``: unbounded above; NaN: none)."""
        return _nan_reduce(np.nanmax, self.intervals[:, :, 1])

    @property
    def kind(self) -> NDArray[np.str_]:
        """Per phase: ``"none"``, ``"lower"`` (L_0 must be above), ``"upper"`` (below),
        ``"two-sided"`` (outside a closed interval), ``"band"`` (between two gains; with
        more intervals, ``"multiple"``) or ``"all"`` (nothing allowed)."""
        lo, hi = self.lower, self.upper
        n = np.sum(~np.isnan(self.intervals[:, :, 0]), axis=1)
        out = np.full(self.phases.size, "multiple", dtype=object)
        one = n == 1
        out[n == 0] = "none"
        out[one & (lo == -np.inf) & (hi < np.inf)] = "lower"
        out[one & (lo > -np.inf) & (hi == np.inf)] = "upper"
        out[one & (lo > -np.inf) & (hi < np.inf)] = "two-sided"
        out[one & (lo == -np.inf) & (hi == np.inf)] = "all"
        out[(n == 2) & (lo == -np.inf) & (hi == np.inf)] = "band"
        return out.astype(str)

    def at(self, phase_deg: ArrayLike) -> list[NDArray[np.float64]]:
        """Forbidden intervals (dB) at arbitrary phases, recomputed exactly (not interpolated)."""
        ph = np.atleast_1d(np.asarray(phase_deg, dtype=np.float64))
        ph = np.mod(ph, 360.0) - 360.0
        pieces = [_compute(spec, t, P0, ph, rng, step) for spec, t, P0, rng, step in self._parts]
        return [_merge(np.concatenate([p[j] for p in pieces])) for j in range(ph.size)]

    def margin_db(self, phase_deg: ArrayLike, gain_db: ArrayLike) -> NDArray[np.float64]:
        """Signed distance (dB, along the gain) of ``L_0`` from the forbidden set at its phase:
        > 0 outside (allowed), < 0 inside; ``+inf`` where nothing is forbidden."""
        ph = np.atleast_1d(np.asarray(phase_deg, dtype=np.float64))
        g = np.broadcast_to(np.asarray(gain_db, dtype=np.float64), ph.shape)
        out = np.empty(ph.shape)
        for j, iv in enumerate(self.at(ph)):
            m = np.inf
            for lo, hi in iv:
                if lo < g[j] < hi:
                    m = -min(g[j] - lo, hi - g[j])
                    break
                m = min(m, max(lo - g[j], g[j] - hi))
            out[j] = m
        return out

    def allows(self, phase_deg: ArrayLike, gain_db: ArrayLike) -> NDArray[np.bool_]:
        """Whether ``L_0`` at (phase, gain) meets the specifications (on the edge counts)."""
        return self.margin_db(phase_deg, gain_db) >= 0


def _compute(spec: Spec | Tracking, t: Template, P0: complex, phases: FloatArray,
             gain_range_db: tuple[float, float] | None, scan_step_db: float) -> FloatArray:
    if getattr(spec, "closed_form", False) and gain_range_db is None:
        assert isinstance(spec, Spec)  # Tracking has no closed form
        return _closed_form(spec, t, P0, phases)
    return _bisection(spec, t, P0, phases, gain_range_db or (-150.0, 150.0), scan_step_db)


def _resolve_spec(spec: Any, W: Any) -> Spec | Tracking:
    if isinstance(spec, (Spec, Tracking)):
        if W is not None:
            raise ParameterError("give `W` only with a spec name or class, not with a spec "
                                 "instance", argument="W")
        return spec
    if isinstance(spec, str):
        try:
            cls = SPEC_NAMES[spec]
        except KeyError:
            raise ParameterError(f"unknown spec {spec!r}; choose from {sorted(SPEC_NAMES)} "
                                 "or pass a Spec", argument="spec") from None
    elif isinstance(spec, type) and issubclass(spec, Spec):
        cls = spec
    else:
        raise ParameterError(f"argument `spec` = {spec!r} is not a specification",
                             argument="spec")
    if W is None:
        raise ParameterError("argument `W` is required with a spec name or class",
                             argument="W")
    return cls(W)  # type: ignore[abstract]  # a concrete spec: SPEC_NAMES, or the user's class


def bounds(template: Template, nominal: complex | None = None, spec: Any = "stability",
           W: Any = None,
           phases_deg: ArrayLike | None = None, *, method: str = "auto",
           gain_range_db: tuple[float, float] = (-150.0, 150.0),
           scan_step_db: float = 0.25) -> Bound:
    """The Horowitz-Sidi bound of ``spec`` for ``template`` at its frequency.

    Parameters
    ----------
    template : Template
        Plant values at one frequency.
    nominal : complex, optional
        Nominal plant value ``P_0`` (default ``template.nominal``).
    spec : Spec, Tracking, str or Spec subclass
        The specification; a name (``"stability"``, ``"output"``, ``"input"``,
        ``"effort"``) or class is combined with ``W``.
    W : float or callable, optional
        The weight, with a spec name or class.
    phases_deg : array_like, optional
        Phase grid of ``L_0`` in degrees (default -360 to 0 by 1 deg).
    method : {"auto", "closed-form", "bisection"}
        ``"auto"``: closed form for magnitude specs, bisection for tracking.
    gain_range_db, scan_step_db : optional
        Gain range and scan step (dB) of the bisection method.

    Returns
    -------
    Bound

    Raises
    ------
    ParameterError
        Unknown spec, bad weight, zero nominal.
    SettingError
        Unknown ``method``, closed form for tracking, bad scan settings.
    ShapeError
        ``phases_deg`` not 1-D.

    Examples
    --------
    >>> import numpy as np
    >>> from mrctl.qft import Template
    >>> P = 1 / (1j * (1j + 1))
    >>> t = Template(1.0, np.array([P, 10 * P]), P)
    >>> b = bounds(t, spec="stability", W=1.2, phases_deg=[-180.0])
    >>> str(b.kind[0])
    'two-sided'
    """
    if not isinstance(template, Template):
        raise ParameterError("argument `template` must be a Template", argument="template")
    spec = _resolve_spec(spec, W)
    P0 = template.nominal if nominal is None else complex(nominal)
    if not np.isfinite(P0) or P0 == 0:
        raise ParameterError(f"argument `nominal` = {nominal!r} must be finite and non-zero",
                             argument="nominal")
    ph = default_phases() if phases_deg is None else np.asarray(phases_deg, dtype=np.float64)
    if ph.ndim != 1 or ph.size == 0:
        raise ShapeError("argument `phases_deg` must be a non-empty 1-D array",
                         argument="phases_deg")
    if not np.all(np.isfinite(ph)):
        raise ParameterError("argument `phases_deg` holds NaN or infinity", argument="phases_deg")
    if method not in ("auto", "closed-form", "bisection"):
        raise SettingError(f"argument `method` = {method!r}: choose 'auto', 'closed-form' or "
                           "'bisection'", argument="method")
    closed = getattr(spec, "closed_form", False)
    if method == "closed-form" and not closed:
        raise SettingError(f"{spec.name} has no closed form: use method='bisection'",
                           argument="method")
    use_closed = closed and method != "bisection"
    if not use_closed:
        lo, hi = (float(x) for x in gain_range_db)
        if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
            raise SettingError(f"argument `gain_range_db` = {gain_range_db!r} must be "
                               "finite and increasing", argument="gain_range_db")
        if not (np.isfinite(scan_step_db) and 0 < scan_step_db <= (hi - lo)):
            raise SettingError(f"argument `scan_step_db` = {scan_step_db!r} must be in "
                               "(0, range]", argument="scan_step_db")
        part: tuple[Any, Template, complex, tuple[float, float] | None, float] = (
            spec, template, P0, (lo, hi), float(scan_step_db))
    else:
        part = (spec, template, P0, None, 0.0)
    iv = _compute(*part[:2], P0, ph, part[3], part[4])
    return Bound(template.omega, ph, iv, spec.name, (part,))


def combine(bound_list: Sequence[Bound]) -> Bound:
    """The most restrictive bound of several at one frequency: union of forbidden sets.

    Raises
    ------
    ParameterError
        If the list is empty or the bounds differ in frequency.
    ShapeError
        If their phase grids differ.
    """
    bl = list(bound_list)
    if not bl:
        raise ParameterError("argument `bound_list` is empty", argument="bound_list")
    w = bl[0].omega
    if any(not np.isclose(b.omega, w, rtol=1e-12, atol=0) for b in bl):
        raise ParameterError("bounds at different frequencies cannot be combined",
                             argument="bound_list")
    ph = bl[0].phases
    if any(b.phases.shape != ph.shape or not np.allclose(b.phases, ph) for b in bl):
        raise ShapeError("bounds on different phase grids cannot be combined",
                         argument="bound_list")
    per_phase = [_merge(np.concatenate([b.intervals[j] for b in bl])) for j in range(ph.size)]
    return Bound(w, ph, _pack(per_phase), " + ".join(b.name for b in bl),
                 tuple(p for b in bl for p in b._parts))
