"""Constrained nonlinear least squares of a damper model on force (seed ch. 3).

The residual is the force error of a Rust simulation of the model (``simulate`` of
`mrctl.dampers`) on each test, divided by the test's force standard deviation and the
square root of its sample count, so that the cost is ``0.5 sum_tests E_t^2`` (3.3-3.4).
`scipy.optimize.least_squares` (trust-region reflective, bounds) is started from the
first guess and from Latin-hypercube points of the bounds (multi-start), optionally
after a differential-evolution stage (Storn & Price 1997, J. Glob. Optim. 11:341-359),
since Bouc-Wen fits have local minima; the best start is polished to convergence.
"""

from __future__ import annotations

import inspect
import threading
import time
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..exceptions import ConvergenceError, MrctlError, ParameterError
from ..metrics import ErrorNorms, error_norms
from .data import DamperTest
from .forms import Coord, Form, get_form, scales_of
from .identifiability import Identifiability, analyze

__all__ = ["FitResult", "FitWarning", "Objective", "fit", "predict", "initial_state_for"]

_FILTER_SLOTS = ("v_f", "u", "i_f")
_DISPLACEMENT_SLOTS = ("y", "x1", "x2")
_FAIL = 10.0  # residual of a failed simulation (E_t of 10 per sample)


class FitWarning(RuntimeWarning):
    """A fit stopped without converging; the result holds its best point and status."""


def initial_state_for(model: Any, test: DamperTest) -> NDArray[np.float64]:
    """The model's rest state with the filtered command at ``v[0]`` and internal
    displacements (Spencer's ``y``, the extended Bingham's nodes) at ``x[0]``."""
    s = model.initial_state().copy()
    for k, name in enumerate(model.state_names):
        if name in _FILTER_SLOTS:
            s[k] = test.v[0]
        elif name in _DISPLACEMENT_SLOTS:
            s[k] = test.x[0]
    return s


def predict(model: Any, test: DamperTest, **sim: Any) -> NDArray[np.float64]:
    """Force of ``model`` on ``test`` (Rust simulation from `initial_state_for`);
    ``sim`` are `Damper.simulate` settings (default: Dormand-Prince, rtol 1e-9)."""
    sim = {"method": "dopri5", "rtol": 1e-9, "atol": 1e-12, **sim}
    return model.simulate(test.t, test.x, test.xdot, test.v,
                          state0=initial_state_for(model, test), **sim)


class Objective:
    """The scaled force residual of a form over tests, in fit variables ``theta``.

    ``theta`` is ``ln p`` for logarithmic coordinates and ``p / (upper - lower)`` for
    the others. Samples with ``t < t[0] + transient`` are left out (the start-up of
    the internal states).
    """

    def __init__(self, form: Form, tests: Sequence[DamperTest], coords: Sequence[Coord],
                 fixed: Mapping[str, Any], transient: float = 0.0) -> None:
        self.form, self.tests, self.coords = form, list(tests), list(coords)
        self.fixed = dict(fixed)
        self.scales = scales_of(self.tests)
        self.masks = [d.t >= d.t[0] + transient for d in self.tests]
        self.norm = []
        for d, m in zip(self.tests, self.masks):
            if m.sum() < 10:
                raise ParameterError(f"argument `transient` = {transient!r} leaves fewer than "
                                     f"10 samples of test {d.name!r}", argument="transient")
            sd = float(np.std(d.f[m]))
            self.norm.append(1.0 / (sd * np.sqrt(m.sum() * len(self.tests))))
        self.span = np.array([c.upper - c.lower for c in self.coords])
        self.nfev = 0
        self._count = threading.Lock()  # residuals may run on several threads (`fit`)

    # --- variables
    def lower(self) -> NDArray[np.float64]:
        return np.array([np.log(c.lower) if c.log else c.lower / s
                         for c, s in zip(self.coords, self.span)])

    def upper(self) -> NDArray[np.float64]:
        return np.array([np.log(c.upper) if c.log else c.upper / s
                         for c, s in zip(self.coords, self.span)])

    def theta(self, values: Mapping[str, float]) -> NDArray[np.float64]:
        out = []
        for c, s in zip(self.coords, self.span):
            p = float(np.clip(values[c.name], c.lower, c.upper))
            out.append(np.log(p) if c.log else p / s)
        return np.array(out)

    def values(self, theta: NDArray[np.float64]) -> dict[str, float]:
        vals = {c.name: float(np.exp(th) if c.log else th * s)
                for c, th, s in zip(self.coords, theta, self.span)}
        return {**self.fixed, **vals}

    def dvalues_dtheta(self, theta: NDArray[np.float64]) -> NDArray[np.float64]:
        return np.array([np.exp(th) if c.log else s
                         for c, th, s in zip(self.coords, theta, self.span)])

    # --- simulation
    def simulate(self, values: Mapping[str, float], test: DamperTest) -> NDArray[np.float64]:
        return predict(self.form.model(values), test, **self.form.sim_options())

    def residuals(self, theta: NDArray[np.float64]) -> NDArray[np.float64]:
        with self._count:
            self.nfev += 1
        vals = self.values(theta)
        out = []
        try:
            model = self.form.model(vals)
        except (MrctlError, ValueError):
            return np.full(sum(int(m.sum()) for m in self.masks), _FAIL)
        for d, m, w in zip(self.tests, self.masks, self.norm):
            try:
                f = predict(model, d, **self.form.sim_options())
                r = (f[m] - d.f[m]) * w
                if not np.all(np.isfinite(r)):
                    raise ValueError
            except (MrctlError, ValueError, ArithmeticError):
                r = np.full(int(m.sum()), _FAIL * w * float(np.std(d.f[m])) * np.sqrt(m.sum()))
            out.append(r)
        return np.concatenate(out)

    def cost(self, theta: NDArray[np.float64]) -> float:
        r = self.residuals(theta)
        return 0.5 * float(r @ r)


@dataclass
class FitResult:
    """A fitted model with its statistics.

    Attributes
    ----------
    model_name : str
        Name of the form (`mrctl.identify.forms.FORMS`).
    model : Damper
        The fitted damper.
    coordinates : dict
        Fitted coordinates (`forms`); ``coordinate_stderr`` their standard errors.
    params, stderr : dict
        Constructor keywords of the model (SI) and their standard errors (delta method).
    norms : list of ErrorNorms
        E_t, E_x, E_xdot (3.3-3.7) of each test; ``E_t``, ``E_x``, ``E_xdot`` their means.
    status : int
        `scipy.optimize.least_squares` status of the polished start (> 0 converged).
    converged : bool
        ``status > 0``.
    identifiability : Identifiability
        Correlations, singular values and flags.
    """

    model_name: str
    model: Any
    coordinates: dict[str, float]
    coordinate_stderr: dict[str, float]
    params: dict[str, Any]
    stderr: dict[str, float]
    norms: list[ErrorNorms]
    test_names: list[str]
    cost: float
    status: int
    message: str
    converged: bool
    nfev: int
    start_costs: list[float]
    identifiability: Identifiability
    fixed: dict[str, Any]
    wall_s: float
    command: str = "voltage"
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def E_t(self) -> float:
        return float(np.mean([e.E_t for e in self.norms]))

    @property
    def E_x(self) -> float:
        return float(np.mean([e.E_x for e in self.norms]))

    @property
    def E_xdot(self) -> float:
        return float(np.mean([e.E_xdot for e in self.norms]))

    def predict(self, test: DamperTest) -> NDArray[np.float64]:
        """Force of the fitted model on ``test``."""
        return predict(self.model, test, **get_form(self.model_name).sim_options())

    def evaluate(self, test: DamperTest, transient: float = 0.0) -> ErrorNorms:
        """Error norms (3.3-3.7) of the fitted model on ``test`` (after ``transient`` s)."""
        f = self.predict(test)
        m = test.t >= test.t[0] + transient
        return error_norms(test.t[m], test.f[m], f[m], test.x[m], test.xdot[m])

    def as_dict(self) -> dict[str, Any]:
        """A JSON-able summary (SI units)."""
        def clean(d: Mapping[str, float | None]) -> dict[str, float | None]:
            return {k: (None if v is None else float(v)) for k, v in d.items()}

        return {
            "model": self.model_name, "params": clean(self.params),
            "stderr": clean(self.stderr), "coordinates": clean(self.coordinates),
            "coordinate_stderr": clean(self.coordinate_stderr),
            "E_t": self.E_t, "E_x": self.E_x, "E_xdot": self.E_xdot,
            "per_test": [{"test": n, **e.as_dict()} for n, e in zip(self.test_names, self.norms)],
            "status": self.status, "converged": self.converged, "message": self.message,
            "nfev": self.nfev, "starts": len(self.start_costs),
            "flags": list(self.identifiability.flags),
            "fixed": {k: v for k, v in self.fixed.items() if v is None or np.isscalar(v)},
            "command": self.command, "wall_s": self.wall_s,
        }


def _finite_stderr(a: float) -> float:
    return float(a) if np.isfinite(a) else float("inf")


def fit(model: str | Form, tests: DamperTest | Sequence[DamperTest], *,
        voltage_dependent: bool | None = None, filtered: bool = False,
        fixed: Mapping[str, Any] | None = None, initial: Mapping[str, float] | None = None,
        bounds: Mapping[str, tuple[float, float]] | None = None,
        starts: int = 8, global_stage: str | None = None, de_maxiter: int = 30,
        seed: int = 0, max_nfev: int | None = None, start_nfev: int | None = None,
        transient: float = 0.0, on_failure: str = "warn",
        workers: int | None = None) -> FitResult:
    """Fit a damper model to tests by bounded nonlinear least squares on force.

    Parameters
    ----------
    model : str or Form
        ``bingham``, ``extended-bingham``, ``bouc-wen``, ``spencer``, ``gavin``, ``guo``,
        ``dahl``, ``lugre``, ``suspension-tanh`` (`forms.FORMS`).
    tests : DamperTest or sequence of DamperTest
        The data, fitted together (one parameter set).
    voltage_dependent : bool, optional
        Fit the slopes of the command-dependent parameters (3.1, 3.2); default: when
        the command differs between or within the tests.
    filtered : bool
        Also fit the rate ``eta`` of the command filter (4.22).
    fixed : mapping, optional
        Coordinates (or other constructor keywords, e.g. ``x0``) held at a value.
    initial : mapping, optional
        First guess of some coordinates (default: from the data's scales).
    bounds : mapping, optional
        ``{coordinate: (lower, upper)}`` overriding the default bounds.
    starts : int
        Number of starts (the first guess plus Latin-hypercube points).
    global_stage : {None, "de"}
        Run differential evolution over the bounds first (its best joins the starts).
    de_maxiter : int
        Generations of the differential evolution.
    seed : int
        Seed of the start points and of the differential evolution.
    max_nfev : int, optional
        Evaluations of the polishing stage (default ``100 * (p + 1)``).
    start_nfev : int, optional
        Evaluations of each start (default ``10 * (p + 1)``).
    transient : float
        Seconds at the start of each test left out of the residual.
    on_failure : {"warn", "raise"}
        On non-convergence, warn (`FitWarning`) and return the best, or raise
        `ConvergenceError` with ``best`` (the `FitResult`) and ``status``.
    workers : int, optional
        Threads for the simulations (the Rust core releases the GIL): the starts run
        side by side, and each least-squares step evaluates its finite-difference
        Jacobian's columns in parallel (``least_squares(workers=...)``, scipy >= 1.16).
        The same evaluations in the same arithmetic: the result does not depend on it.
        Default 1.

    Returns
    -------
    FitResult
    """
    t_wall = time.perf_counter()
    from scipy.optimize import differential_evolution, least_squares
    from scipy.stats import qmc

    form = get_form(model)
    tests = [tests] if isinstance(tests, DamperTest) else list(tests)
    if not tests:
        raise ParameterError("argument `tests` is empty", argument="tests")
    if on_failure not in ("warn", "raise"):
        raise ParameterError(f"argument `on_failure` = {on_failure!r}: 'warn' or 'raise'",
                             argument="on_failure")
    if global_stage not in (None, "de"):
        raise ParameterError(f"argument `global_stage` = {global_stage!r}: None or 'de'",
                             argument="global_stage")
    if int(starts) < 1:
        raise ParameterError(f"argument `starts` = {starts!r}: must be >= 1", argument="starts")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int)
                                or workers < 1):
        raise ParameterError(f"argument `workers` = {workers!r}: an integer >= 1",
                             argument="workers")
    levels = np.concatenate([d.v for d in tests])
    if voltage_dependent is None:
        voltage_dependent = bool(np.ptp(levels) > 1e-9)
    scales = scales_of(tests)
    coords = form.coords(scales, voltage_dependent, filtered)
    fixed = dict(fixed or {})
    known = {c.name for c in coords} | set(form.defaults) | set(form.slopes)
    for k in fixed:
        if k not in known:
            raise ParameterError(f"argument `fixed`: {k!r} is not a coordinate of {form.name} "
                                 f"({', '.join(sorted(known))})", argument="fixed")
    for k, (b_lo, b_hi) in (bounds or {}).items():
        idx = [c.name for c in coords].index(k) if k in [c.name for c in coords] else None
        if idx is None or not b_lo < b_hi:
            raise ParameterError(f"argument `bounds`: bad entry {k!r}: ({b_lo}, {b_hi})",
                                 argument="bounds")
        c = coords[idx]
        coords[idx] = Coord(c.name, b_lo, float(np.clip(c.guess, b_lo, b_hi)), b_hi,
                            c.log and b_lo > 0,
                            c.slope_of)
    coords = [c for c in coords if c.name not in fixed]
    if not coords:
        raise ParameterError("every coordinate is fixed: nothing to fit", argument="fixed")
    base = {**form.defaults, **{s: 0.0 for s in form.slopes}, **fixed}
    obj = Objective(form, tests, coords, base, transient)
    lo, hi = obj.lower(), obj.upper()
    pad = 1e-9 * (hi - lo)
    guess = {c.name: c.guess for c in coords}
    guess.update({k: v for k, v in (initial or {}).items() if k in guess})
    th0 = np.clip(obj.theta(guess), lo + pad, hi - pad)
    p = len(coords)
    start_nfev = start_nfev or 10 * (p + 1)
    max_nfev = max_nfev or 100 * (p + 1)

    points = [th0]
    if starts > 1:
        lhs = qmc.LatinHypercube(d=p, seed=seed).random(int(starts) - 1)
        points += list(lo + pad + lhs * (hi - lo - 2 * pad))
    if global_stage == "de":
        de = differential_evolution(obj.cost, list(zip(lo + pad, hi - pad)), maxiter=de_maxiter,
                                    popsize=8, seed=seed, polish=False, init="latinhypercube",
                                    tol=1e-8, x0=th0)
        points.append(np.clip(de.x, lo + pad, hi - pad))
    n_workers = 1 if workers is None else int(workers)
    pool = None
    lsq: dict[str, Any] = {}  # least_squares' workers (scipy >= 1.16) only when used
    if n_workers > 1:
        from concurrent.futures import ThreadPoolExecutor

        pool = ThreadPoolExecutor(max_workers=n_workers)
        if "workers" in inspect.signature(least_squares).parameters:
            lsq["workers"] = pool.map  # map-like: the same evaluations in the same order

    def start(th: NDArray[np.float64]) -> Any:
        return least_squares(obj.residuals, th, bounds=(lo, hi), method="trf", x_scale=1.0,
                             max_nfev=start_nfev, diff_step=1e-6, **lsq)

    try:
        if pool is None or len(points) == 1:
            runs = [start(th) for th in points]
        else:  # the starts side by side, their Jacobians on the same threads
            from concurrent.futures import ThreadPoolExecutor

            with ThreadPoolExecutor(max_workers=min(n_workers, len(points))) as starts_pool:
                runs = list(starts_pool.map(start, points))
        start_costs = [float(r.cost) for r in runs]
        best = runs[int(np.argmin(start_costs))]
        final = least_squares(obj.residuals, best.x, bounds=(lo, hi), method="trf",
                              max_nfev=max_nfev, diff_step=1e-6, **lsq)
    finally:
        if pool is not None:
            pool.shutdown()
    if final.cost > best.cost:  # never worse than a start
        final.x, final.cost, final.jac = best.x, best.cost, best.jac
    values = obj.values(final.x)
    damper = form.model(values)

    # Statistics (coordinates, then constructor keywords by the delta method).
    names = [c.name for c in coords]
    dv = obj.dvalues_dtheta(final.x)
    ident = analyze(final.jac * (1.0 / dv)[None, :] if final.jac is not None else None,
                    obj.residuals(final.x), names, [values[n] for n in names],
                    at_bound=[bool(final.active_mask[k]) if hasattr(final, "active_mask")
                              else False for k in range(p)],
                    typical=[max(abs(c.guess), 1e-3 * (c.upper - c.lower)) for c in coords])
    coord_se = {n: _finite_stderr(s) for n, s in zip(names, ident.stderr)}
    params = form.params(values)
    stderr = _param_stderr(form, values, names, ident.covariance, params)
    norms = []
    for d, m in zip(tests, obj.masks):
        f = obj.simulate(values, d)
        norms.append(error_norms(d.t[m], d.f[m], f[m], d.x[m], d.xdot[m]))
    status = int(final.status)
    result = FitResult(
        model_name=form.name, model=damper, coordinates={n: values[n] for n in names},
        coordinate_stderr=coord_se, params=params, stderr=stderr, norms=norms,
        test_names=[d.name for d in tests], cost=float(final.cost), status=status,
        message=str(final.message), converged=status > 0, nfev=obj.nfev,
        start_costs=start_costs, identifiability=ident, fixed=base,
        wall_s=time.perf_counter() - t_wall, command=tests[0].command)
    if not result.converged:
        msg = (f"{form.name} fit did not converge (least_squares status {status}: "
               f"{final.message}); returning its best point, E_t = {result.E_t:.4g}")
        if on_failure == "raise":
            raise ConvergenceError(msg, best=result, status=status)
        warnings.warn(msg, FitWarning, stacklevel=2)
    return result


def _param_stderr(form: Form, values: Mapping[str, float], names: Sequence[str],
                  cov: NDArray[np.float64], params: Mapping[str, Any]) -> dict[str, float]:
    """Standard errors of the constructor keywords: ``G cov G^T`` with ``G`` the
    forward-difference derivative of the keywords in the coordinates."""
    keys = [k for k, v in params.items() if v is not None]
    base = np.array([float(params[k]) for k in keys])
    G = np.zeros((len(keys), len(names)))
    for j, n in enumerate(names):
        h = 1e-6 * max(abs(values[n]), 1e-12)
        pv = form.params({**values, n: values[n] + h})
        G[:, j] = (np.array([float(pv[k]) for k in keys]) - base) / h
    with np.errstate(invalid="ignore", over="ignore"):
        var = np.einsum("ij,jk,ik->i", G, cov, G)
    return {k: (float(np.sqrt(v)) if np.isfinite(v) and v >= 0 else float("inf"))
            for k, v in zip(keys, var)}
