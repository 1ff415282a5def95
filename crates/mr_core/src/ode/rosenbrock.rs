//! The L-stable Rosenbrock method RODAS3 of Sandu, Verwer, Blom, Spee, Carmichael &
//! Potra (1997), "Benchmarking stiff ODE solvers for atmospheric chemistry problems
//! II: Rosenbrock solvers", Atmos. Environ. 31(20):3459-3472: 4 stages (3 function
//! evaluations), order 3, stiffly accurate, with an embedded order-2 solution for
//! error control; one Jacobian and one LU factorization per step. For stiff models
//! such as Gavin's damper (seed 2.8-2.11), where explicit methods need steps of
//! about 1e-6 s (seed 3.3).
//!
//! Form of Hairer & Wanner (1996), "Solving ODEs II", Springer, IV.7 (7.25), with
//! `t` treated exactly through `df/dt` (non-autonomous systems keep the order):
//!
//! ```text
//! (I/(h gamma) - J) K_i = f(t + alpha_i h, y + sum_j a_ij K_j) + sum_j (c_ij/h) K_j
//!                         + gamma_i h df/dt
//! y_new = y + sum_i m_i K_i,   error estimate = sum_i e_i K_i
//! ```
//! with `J = df/dy(t, y)`. Coefficients as tabulated in KPP (Sandu & Sander 2006,
//! Atmos. Chem. Phys. 6:187-195). Checked here: the stability function
//! `R(z) = e^z + O(z^4)`, the embedded one `e^z + O(z^3)`, `R(z) -> 0` as `z -> -inf`
//! (L-stable) and the measured convergence order (tests/integrators.rs).

use super::controller::{error_norm, initial_step, too_small, PiController};
use super::finite_diff::{jacobian_fd, time_derivative_fd};
use super::linalg::{Lu, LuError};
use super::state::{first_non_finite, StateVec};
use super::{Integrator, OdeSystem, Stats};
use crate::error::{MrError, MrResult};

/// Diagonal coefficient `gamma`.
const GAMMA: f64 = 0.5;
/// `a_ij`, row-major strictly lower triangle: a21, a31, a32, a41, a42, a43.
const A: [f64; 6] = [0.0, 2.0, 0.0, 2.0, 0.0, 1.0];
/// `c_ij`, same layout.
const C: [f64; 6] = [4.0, 1.0, -1.0, 1.0, -1.0, -8.0 / 3.0];
/// Weights of the order-3 solution.
const M: [f64; 4] = [2.0, 0.0, 1.0, 1.0];
/// Weights of the error estimate (order 3 minus embedded order 2).
const E: [f64; 4] = [0.0, 0.0, 0.0, 1.0];
/// Stage times `alpha_i`.
const ALPHA: [f64; 4] = [0.0, 0.0, 1.0, 1.0];
/// `gamma_i = sum_j gamma_ij`, the weights of `h df/dt`.
const GAMMA_I: [f64; 4] = [0.5, 1.5, 0.0, 0.0];
/// Whether stage `i` needs a new evaluation (stage 2 has the point of stage 1).
const NEW_F: [bool; 4] = [true, false, true, true];

/// Default step budget of one [`Integrator::advance`] call (attempted steps).
pub const DEFAULT_MAX_STEPS: usize = 100_000;
/// Consecutive singular matrices tolerated (the step is halved each time).
const MAX_SINGULAR: usize = 5;

/// How the step size is chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Mode {
    Adaptive { rtol: f64, atol: f64, h_max: f64 },
    Fixed { substeps: usize },
}

/// Outcome of one attempted step.
enum Attempt {
    /// Finite solution with this scaled error (0 in fixed mode).
    Done(f64),
    /// The iteration matrix is singular.
    Singular,
    /// A non-finite value: component and value.
    NonFinite(usize, f64),
}

/// The RODAS3 integrator, adaptive or with fixed steps, its buffers preallocated.
#[derive(Debug, Clone)]
pub struct Rosenbrock<S: StateVec> {
    mode: Mode,
    max_steps: usize,
    controller: PiController,
    k: [S; 4],
    f0: S,
    fcn: S,
    ytmp: S,
    ynew: S,
    dfdt: S,
    jac: Vec<f64>,
    lu: Lu,
    h_next: Option<f64>,
    stats: Stats,
}

impl<S: StateVec> Rosenbrock<S> {
    fn with_mode(template: &S, mode: Mode) -> Self {
        let n = template.len();
        let z = template.zeros_like();
        Self {
            mode,
            max_steps: DEFAULT_MAX_STEPS,
            controller: PiController::new(3, 6.0),
            k: std::array::from_fn(|_| z.clone()),
            f0: z.clone(),
            fcn: z.clone(),
            ytmp: z.clone(),
            ynew: z.clone(),
            dfdt: z,
            jac: vec![0.0; n * n],
            lu: Lu::new(n),
            h_next: None,
            stats: Stats::default(),
        }
    }

    /// An adaptive integrator for states shaped like `template`, with tolerances
    /// `rtol`, `atol` (> 0) and largest step `h_max` (> 0, may be infinite).
    pub fn adaptive(template: &S, rtol: f64, atol: f64, h_max: f64) -> MrResult<Self> {
        super::check_tolerances(rtol, atol, h_max)?;
        Ok(Self::with_mode(
            template,
            Mode::Adaptive { rtol, atol, h_max },
        ))
    }

    /// A fixed-step integrator taking `substeps` (>= 1) equal steps in each call of
    /// [`Integrator::advance`].
    pub fn fixed(template: &S, substeps: usize) -> MrResult<Self> {
        if substeps == 0 {
            return Err(MrError::Setting {
                name: "substeps",
                value: 0.0,
                reason: "must be >= 1",
            });
        }
        Ok(Self::with_mode(template, Mode::Fixed { substeps }))
    }

    /// Set the step budget of one [`Integrator::advance`] call (attempted steps, >= 1).
    pub fn with_max_steps(mut self, max_steps: usize) -> Self {
        self.max_steps = max_steps.max(1);
        self
    }

    /// Set the first adaptive step size (otherwise chosen by [`initial_step`]).
    pub fn with_initial_step(mut self, h: f64) -> Self {
        if h.is_finite() && h > 0.0 {
            self.h_next = Some(h);
        }
        self
    }

    /// The step size the next adaptive step will try, if known.
    pub fn next_step_size(&self) -> Option<f64> {
        self.h_next
    }

    /// Counters of the work done so far.
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// `f0 = f(t, y)`, the Jacobian and `df/dt` at `(t, y)` (analytic if the system
    /// provides them, else by finite differences on the time scale `h`).
    fn prepare<Sys: OdeSystem<State = S>>(&mut self, sys: &Sys, t: f64, y: &mut S, h: f64) {
        sys.rhs(t, y, &mut self.f0);
        self.stats.n_evals += 1;
        if !sys.jacobian(t, y, &mut self.jac) {
            self.stats.n_evals += jacobian_fd(sys, t, y, &self.f0, &mut self.fcn, &mut self.jac);
        }
        self.stats.n_jac += 1;
        if !sys.time_derivative(t, y, &mut self.dfdt) {
            self.stats.n_evals += time_derivative_fd(sys, t, h, y, &self.f0, &mut self.dfdt);
        }
    }

    /// One attempt of size `h` from the prepared point `(t, y)`: the stages, the
    /// solution in `ynew` and, with tolerances, the scaled error.
    fn attempt<Sys: OdeSystem<State = S>>(
        &mut self,
        sys: &Sys,
        t: f64,
        y: &S,
        h: f64,
        tol: Option<(f64, f64)>,
    ) -> Attempt {
        let n = y.len();
        let inv = 1.0 / (h * GAMMA);
        {
            let a = self.lu.matrix_mut();
            for (ai, &ji) in a.iter_mut().zip(&self.jac) {
                *ai = -ji;
            }
            for i in 0..n {
                a[i * n + i] += inv;
            }
        }
        self.stats.n_lu += 1;
        match self.lu.factor() {
            Ok(()) => {}
            Err(LuError::Singular) => return Attempt::Singular,
            Err(LuError::NonFinite) => {
                let (c, v) = first_non_finite(&self.f0)
                    .or_else(|| {
                        let i = self.jac.iter().position(|v| !v.is_finite())?;
                        Some((i / n.max(1), self.jac[i]))
                    })
                    .unwrap_or((0, f64::NAN));
                return Attempt::NonFinite(c, v);
            }
        }
        for s in 0..4 {
            if s > 0 && NEW_F[s] {
                let (ys, yt) = (y.as_slice(), self.ytmp.as_mut_slice());
                yt.copy_from_slice(ys);
                for j in 0..s {
                    let a = A[s * (s - 1) / 2 + j];
                    if a != 0.0 {
                        for (o, &kj) in yt.iter_mut().zip(self.k[j].as_slice()) {
                            *o += a * kj;
                        }
                    }
                }
                sys.rhs(t + ALPHA[s] * h, &self.ytmp, &mut self.fcn);
                self.stats.n_evals += 1;
            } else if s == 0 {
                self.fcn.as_mut_slice().copy_from_slice(self.f0.as_slice());
            }
            let (head, tail) = self.k.split_at_mut(s);
            let ks = tail[0].as_mut_slice();
            ks.copy_from_slice(self.fcn.as_slice());
            for (j, kj) in head.iter().enumerate() {
                let c = C[s * (s - 1) / 2 + j] / h;
                for (o, &v) in ks.iter_mut().zip(kj.as_slice()) {
                    *o += c * v;
                }
            }
            if GAMMA_I[s] != 0.0 {
                let g = GAMMA_I[s] * h;
                for (o, &d) in ks.iter_mut().zip(self.dfdt.as_slice()) {
                    *o += g * d;
                }
            }
            self.lu.solve(ks);
        }
        let yn = self.ynew.as_mut_slice();
        yn.copy_from_slice(y.as_slice());
        for (m, k) in M.iter().zip(&self.k) {
            for (o, &v) in yn.iter_mut().zip(k.as_slice()) {
                *o += m * v;
            }
        }
        if let Some((c, v)) = first_non_finite(&self.ynew) {
            return Attempt::NonFinite(c, v);
        }
        match tol {
            None => Attempt::Done(0.0),
            Some((rtol, atol)) => {
                let er = self.ytmp.as_mut_slice();
                er.fill(0.0);
                for (e, k) in E.iter().zip(&self.k) {
                    if *e != 0.0 {
                        for (o, &v) in er.iter_mut().zip(k.as_slice()) {
                            *o += e * v;
                        }
                    }
                }
                let err = error_norm(&self.ytmp, y, &self.ynew, rtol, atol);
                if err.is_finite() {
                    Attempt::Done(err)
                } else {
                    Attempt::NonFinite(0, err)
                }
            }
        }
    }

    /// One step of size `h` from `(t, y)` without error control; `y` is advanced.
    ///
    /// Errors: [`MrError::SingularMatrix`] if `I/(h gamma) - J` is singular,
    /// [`MrError::Diverged`] (at `t + h`) if the result is not finite.
    pub fn fixed_step<Sys: OdeSystem<State = S>>(
        &mut self,
        sys: &Sys,
        t: f64,
        y: &mut S,
        h: f64,
    ) -> MrResult<()> {
        self.prepare(sys, t, y, h);
        match self.attempt(sys, t, y, h, None) {
            Attempt::Done(_) => {
                y.as_mut_slice().copy_from_slice(self.ynew.as_slice());
                self.stats.n_steps += 1;
                Ok(())
            }
            Attempt::Singular => Err(MrError::SingularMatrix { t, h }),
            Attempt::NonFinite(component, value) => Err(MrError::Diverged {
                t: t + h,
                component,
                value,
            }),
        }
    }

    /// One accepted adaptive step from `(t, y)` towards `t_end > t`, never beyond
    /// it; rejected attempts are retried with a smaller step. `y` is advanced and the
    /// step taken is returned (exactly `t_end - t` when the step ends at `t_end`).
    /// A fixed-step integrator takes one step of `(t_end - t) / substeps`.
    ///
    /// Errors: [`MrError::StepSizeTooSmall`], [`MrError::Diverged`] (attempts keep
    /// producing non-finite values), [`MrError::SingularMatrix`] (5 consecutive
    /// singular matrices), [`MrError::MaxStepsReached`].
    pub fn step<Sys: OdeSystem<State = S>>(
        &mut self,
        sys: &Sys,
        t: f64,
        y: &mut S,
        t_end: f64,
    ) -> MrResult<f64> {
        super::check_step_end(t, t_end)?;
        let mut budget = self.max_steps;
        self.step_with_budget(sys, t, y, t_end, &mut budget)
    }

    fn step_with_budget<Sys: OdeSystem<State = S>>(
        &mut self,
        sys: &Sys,
        t: f64,
        y: &mut S,
        t_end: f64,
        budget: &mut usize,
    ) -> MrResult<f64> {
        let (rtol, atol, h_max) = match self.mode {
            Mode::Fixed { substeps } => {
                let h = (t_end - t) / substeps as f64;
                self.fixed_step(sys, t, y, h)?;
                return Ok(h);
            }
            Mode::Adaptive { rtol, atol, h_max } => (rtol, atol, h_max),
        };
        let span = t_end - t;
        let mut h = match self.h_next {
            Some(h) => h,
            None => {
                sys.rhs(t, y, &mut self.f0);
                self.stats.n_evals += 2;
                let [k1, k2, ..] = &mut self.k;
                initial_step(sys, t, y, &self.f0, 3, rtol, atol, k1, k2)
            }
        };
        h = h.min(h_max);
        self.prepare(sys, t, y, h.min(span));
        let mut non_finite: Option<(usize, f64)> = None;
        let mut n_singular = 0;
        loop {
            let h_wanted = h;
            let last = span <= h || (span <= 1.01 * h && span <= h_max);
            if last {
                h = span;
            }
            if !last && too_small(t, t_end, h) {
                return Err(match non_finite {
                    Some((component, value)) => MrError::Diverged {
                        t,
                        component,
                        value,
                    },
                    None => MrError::StepSizeTooSmall { t, h },
                });
            }
            if *budget == 0 {
                return Err(MrError::MaxStepsReached {
                    t,
                    n_steps: self.max_steps,
                });
            }
            *budget -= 1;
            let err = match self.attempt(sys, t, y, h, Some((rtol, atol))) {
                Attempt::Done(err) => {
                    non_finite = None;
                    n_singular = 0;
                    err
                }
                Attempt::Singular => {
                    n_singular += 1;
                    if n_singular > MAX_SINGULAR {
                        return Err(MrError::SingularMatrix { t, h });
                    }
                    self.stats.n_rejected += 1;
                    h *= 0.5;
                    continue;
                }
                Attempt::NonFinite(c, v) => {
                    non_finite = Some((c, v));
                    self.stats.n_rejected += 1;
                    h *= self.controller.reject(f64::NAN);
                    continue;
                }
            };
            if err <= 1.0 {
                let g = self.controller.accept(err);
                let mut h_new = h * g;
                if last && g >= 1.0 {
                    h_new = h_new.max(h_wanted);
                }
                self.h_next = Some(h_new.min(h_max));
                y.as_mut_slice().copy_from_slice(self.ynew.as_slice());
                self.stats.n_steps += 1;
                return Ok(h);
            }
            self.stats.n_rejected += 1;
            h *= self.controller.reject(err);
        }
    }
}

impl<S: StateVec> Integrator<S> for Rosenbrock<S> {
    /// Advance to exactly `t1`: `substeps` equal steps (fixed mode), or adaptive
    /// steps whose size carries over to the next call.
    fn advance<Sys: OdeSystem<State = S>>(
        &mut self,
        sys: &Sys,
        t0: f64,
        t1: f64,
        y: &mut S,
    ) -> MrResult<()> {
        match self.mode {
            Mode::Fixed { substeps } => {
                let h = (t1 - t0) / substeps as f64;
                for i in 0..substeps {
                    self.fixed_step(sys, t0 + i as f64 * h, y, h)?;
                }
                Ok(())
            }
            Mode::Adaptive { .. } => {
                let mut budget = self.max_steps;
                let mut t = t0;
                while t < t1 {
                    let h = self.step_with_budget(sys, t, y, t1, &mut budget)?;
                    t = if h >= t1 - t { t1 } else { t + h };
                }
                Ok(())
            }
        }
    }

    fn n_evals(&self) -> usize {
        self.stats.n_evals
    }

    fn n_steps(&self) -> usize {
        self.stats.n_steps
    }
}
