//! Adaptive explicit Runge-Kutta method of Dormand & Prince (1980), "A family of
//! embedded Runge-Kutta formulae", J. Comput. Appl. Math. 6(1):19-26: order 5 with
//! an embedded order-4 error estimate, 7 stages of which the last is the first of
//! the next step (FSAL), so an accepted step costs 6 evaluations. Local
//! extrapolation (the order-5 solution is propagated), the error norm of Hairer,
//! Norsett & Wanner (1993, II.4.11) and the PI controller of [`PiController`].

use super::controller::{error_norm, initial_step, too_small, PiController};
use super::state::{first_non_finite, StateVec};
use super::{Integrator, OdeSystem, Stats};
use crate::error::{MrError, MrResult};

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
// Order-5 weights (row 7 of A: FSAL).
const B1: f64 = 35.0 / 384.0;
const B3: f64 = 500.0 / 1113.0;
const B4: f64 = 125.0 / 192.0;
const B5: f64 = -2187.0 / 6784.0;
const B6: f64 = 11.0 / 84.0;
// b - b_hat (order 5 minus order 4).
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;

/// `out = y + h sum_j c_j k_j` (`y = 0` if `None`).
#[inline(always)]
fn combine<S: StateVec>(out: &mut S, y: Option<&S>, h: f64, terms: &[(f64, &S)]) {
    for (i, o) in out.as_mut_slice().iter_mut().enumerate() {
        let mut acc = 0.0;
        for (c, k) in terms {
            acc += c * k.as_slice()[i];
        }
        *o = y.map_or(0.0, |y| y.as_slice()[i]) + h * acc;
    }
}

/// Default step budget of one [`Integrator::advance`] call (attempted steps).
pub const DEFAULT_MAX_STEPS: usize = 100_000;

/// The Dormand-Prince 5(4) integrator with its stage buffers preallocated.
#[derive(Debug, Clone)]
pub struct Dopri5<S: StateVec> {
    rtol: f64,
    atol: f64,
    h_max: f64,
    max_steps: usize,
    controller: PiController,
    k: [S; 7],
    ytmp: S,
    ynew: S,
    /// `(t, y)` at which `k[0] = f(t, y)` is valid (FSAL), if any.
    fsal_t: Option<f64>,
    y_fsal: S,
    h_next: Option<f64>,
    stats: Stats,
}

impl<S: StateVec> Dopri5<S> {
    /// An integrator for states shaped like `template` with relative and absolute
    /// tolerances `rtol`, `atol` (> 0) and largest step `h_max` (> 0, may be infinite).
    pub fn new(template: &S, rtol: f64, atol: f64, h_max: f64) -> MrResult<Self> {
        super::check_tolerances(rtol, atol, h_max)?;
        let z = template.zeros_like();
        Ok(Self {
            rtol,
            atol,
            h_max,
            max_steps: DEFAULT_MAX_STEPS,
            controller: PiController::new(5, 10.0),
            k: std::array::from_fn(|_| z.clone()),
            ytmp: z.clone(),
            ynew: z.clone(),
            fsal_t: None,
            y_fsal: z,
            h_next: None,
            stats: Stats::default(),
        })
    }

    /// Set the step budget of one [`Integrator::advance`] call (attempted steps, >= 1).
    pub fn with_max_steps(mut self, max_steps: usize) -> Self {
        self.max_steps = max_steps.max(1);
        self
    }

    /// Set the first step size (otherwise chosen by [`initial_step`]).
    pub fn with_initial_step(mut self, h: f64) -> Self {
        if h.is_finite() && h > 0.0 {
            self.h_next = Some(h);
        }
        self
    }

    /// The step size the next step will try, if known.
    pub fn next_step_size(&self) -> Option<f64> {
        self.h_next
    }

    /// Counters of the work done so far.
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// Forget the stored `f(t, y)` of the FSAL property. Call it when the system
    /// changes between two calls of [`Dopri5::step`] at the same `(t, y)`.
    pub fn invalidate(&mut self) {
        self.fsal_t = None;
    }

    /// Record that `k[0] = f(t, y)` after an accepted step to `(t, y)`.
    fn set_fsal(&mut self, t: f64, y: &S) {
        self.k.swap(0, 6);
        self.y_fsal.as_mut_slice().copy_from_slice(y.as_slice());
        self.fsal_t = Some(t);
    }

    /// The six stages after `k[0] = f(t, y)` and the order-5 solution `ynew`
    /// (`k[6] = f(t + h, ynew)`); returns the scaled error norm.
    fn attempt<Sys: OdeSystem<State = S>>(&mut self, sys: &Sys, t: f64, y: &S, h: f64) -> f64 {
        let [k1, k2, k3, k4, k5, k6, k7] = &mut self.k;
        combine(&mut self.ytmp, Some(y), h, &[(A21, k1)]);
        sys.rhs(t + C2 * h, &self.ytmp, k2);
        combine(&mut self.ytmp, Some(y), h, &[(A31, k1), (A32, k2)]);
        sys.rhs(t + C3 * h, &self.ytmp, k3);
        combine(
            &mut self.ytmp,
            Some(y),
            h,
            &[(A41, k1), (A42, k2), (A43, k3)],
        );
        sys.rhs(t + C4 * h, &self.ytmp, k4);
        let terms = [(A51, &*k1), (A52, k2), (A53, k3), (A54, k4)];
        combine(&mut self.ytmp, Some(y), h, &terms);
        sys.rhs(t + C5 * h, &self.ytmp, k5);
        let terms = [(A61, &*k1), (A62, k2), (A63, k3), (A64, k4), (A65, k5)];
        combine(&mut self.ytmp, Some(y), h, &terms);
        sys.rhs(t + h, &self.ytmp, k6);
        let terms = [(B1, &*k1), (B3, k3), (B4, k4), (B5, k5), (B6, k6)];
        combine(&mut self.ynew, Some(y), h, &terms);
        sys.rhs(t + h, &self.ynew, k7);
        self.stats.n_evals += 6;
        let terms = [(E1, &*k1), (E3, k3), (E4, k4), (E5, k5), (E6, k6), (E7, k7)];
        combine(&mut self.ytmp, None, h, &terms);
        error_norm(&self.ytmp, y, &self.ynew, self.rtol, self.atol)
    }

    /// Make `k[0] = f(t, y)` valid, reusing the last stage of the previous step.
    fn ensure_f0<Sys: OdeSystem<State = S>>(&mut self, sys: &Sys, t: f64, y: &S) {
        let valid = self.fsal_t == Some(t) && self.y_fsal.as_slice() == y.as_slice();
        if !valid {
            sys.rhs(t, y, &mut self.k[0]);
            self.stats.n_evals += 1;
        }
    }

    /// One fixed step of size `h` from `(t, y)` without error control (for
    /// convergence studies and fixed-step use); `y` becomes the order-5 solution.
    /// Returns the scaled error estimate of the step.
    pub fn fixed_step<Sys: OdeSystem<State = S>>(
        &mut self,
        sys: &Sys,
        t: f64,
        y: &mut S,
        h: f64,
    ) -> f64 {
        self.ensure_f0(sys, t, y);
        let err = self.attempt(sys, t, y, h);
        y.as_mut_slice().copy_from_slice(self.ynew.as_slice());
        self.set_fsal(t + h, y);
        self.stats.n_steps += 1;
        err
    }

    /// One accepted adaptive step from `(t, y)` towards `t_end > t`, never beyond
    /// it; rejected attempts are retried with a smaller step. `y` is advanced and the
    /// step taken is returned (exactly `t_end - t` when the step ends at `t_end`).
    ///
    /// Errors: [`MrError::StepSizeTooSmall`] when the step falls below what floating
    /// point resolves at `t`, [`MrError::Diverged`] when the attempts keep producing
    /// non-finite values, [`MrError::MaxStepsReached`] after `budget` attempts.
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
        self.ensure_f0(sys, t, y);
        let span = t_end - t;
        let mut h = match self.h_next {
            Some(h) => h,
            None => {
                let [k1, .., k7] = &mut self.k;
                self.stats.n_evals += 1;
                initial_step(sys, t, y, k1, 5, self.rtol, self.atol, &mut self.ytmp, k7)
            }
        };
        h = h.min(self.h_max);
        let mut non_finite: Option<(usize, f64)> = None;
        loop {
            let h_wanted = h;
            let last = span <= h || (span <= 1.01 * h && span <= self.h_max);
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
            let err = self.attempt(sys, t, y, h);
            // A non-finite state is a blow-up; a non-finite error norm of finite states
            // (the squares overflowing with a tiny atol) is only a failed error test.
            non_finite = first_non_finite(&self.ynew).or(if err.is_finite() {
                None
            } else {
                first_non_finite(&self.k[6])
            });
            if non_finite.is_some() {
                self.stats.n_rejected += 1;
                h *= self.controller.reject(f64::NAN);
                continue;
            }
            if err <= 1.0 {
                let g = self.controller.accept(err);
                let mut h_new = h * g;
                if last && g >= 1.0 {
                    h_new = h_new.max(h_wanted);
                }
                self.h_next = Some(h_new.min(self.h_max));
                y.as_mut_slice().copy_from_slice(self.ynew.as_slice());
                self.set_fsal(if last { t_end } else { t + h }, y);
                self.stats.n_steps += 1;
                return Ok(h);
            }
            self.stats.n_rejected += 1;
            h *= self.controller.reject(err);
        }
    }
}

impl<S: StateVec> Integrator<S> for Dopri5<S> {
    /// Advance to exactly `t1` with adaptive steps; the step size carries over to the
    /// next call. `f(t0, y)` is evaluated afresh at the start of each call (the system
    /// may have changed), then reused between steps (FSAL).
    fn advance<Sys: OdeSystem<State = S>>(
        &mut self,
        sys: &Sys,
        t0: f64,
        t1: f64,
        y: &mut S,
    ) -> MrResult<()> {
        self.fsal_t = None;
        let mut budget = self.max_steps;
        let mut t = t0;
        while t < t1 {
            let h = self.step_with_budget(sys, t, y, t1, &mut budget)?;
            t = if h >= t1 - t { t1 } else { t + h };
        }
        Ok(())
    }

    fn n_evals(&self) -> usize {
        self.stats.n_evals
    }

    fn n_steps(&self) -> usize {
        self.stats.n_steps
    }
}
