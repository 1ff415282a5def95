//! Classic fixed-step fourth-order Runge-Kutta (Kutta 1901), the seed's solver
//! (4.3.6: RK4 at T_s = 5e-4 s).

use super::state::{axpy_into, first_non_finite, StateVec};
use super::{Integrator, OdeSystem};
use crate::error::{MrError, MrResult};

/// Fixed-step RK4 with its stage buffers preallocated.
#[derive(Debug, Clone)]
pub struct Rk4<S: StateVec> {
    substeps: usize,
    k1: S,
    k2: S,
    k3: S,
    k4: S,
    tmp: S,
    n_evals: usize,
}

impl<S: StateVec> Rk4<S> {
    /// An RK4 integrator for states shaped like `template`, taking `substeps` equal
    /// steps in each call of [`Integrator::advance`] (at least 1).
    pub fn new(template: &S, substeps: usize) -> Self {
        Self {
            substeps: substeps.max(1),
            k1: template.zeros_like(),
            k2: template.zeros_like(),
            k3: template.zeros_like(),
            k4: template.zeros_like(),
            tmp: template.zeros_like(),
            n_evals: 0,
        }
    }

    /// One RK4 step of size `h` from `(t, y)`; `y` is overwritten with the result.
    #[inline(always)]
    pub fn step<Sys: OdeSystem<State = S>>(&mut self, sys: &Sys, t: f64, y: &mut S, h: f64) {
        let h2 = 0.5 * h;
        sys.rhs(t, y, &mut self.k1);
        axpy_into(&mut self.tmp, y, h2, &self.k1);
        sys.rhs(t + h2, &self.tmp, &mut self.k2);
        axpy_into(&mut self.tmp, y, h2, &self.k2);
        sys.rhs(t + h2, &self.tmp, &mut self.k3);
        axpy_into(&mut self.tmp, y, h, &self.k3);
        sys.rhs(t + h, &self.tmp, &mut self.k4);
        combine(
            y.as_mut_slice(),
            h,
            self.k1.as_slice(),
            self.k2.as_slice(),
            self.k3.as_slice(),
            self.k4.as_slice(),
        );
        self.n_evals += 4;
    }
}

/// The RK4 update `y += h/6 (k1 + 2 (k2 + k3) + k4)` from the four stages (shared by
/// [`Rk4::step`] and the closed loop's RK4, which computes `k1` with its outputs).
#[inline(always)]
pub(crate) fn combine(y: &mut [f64], h: f64, k1: &[f64], k2: &[f64], k3: &[f64], k4: &[f64]) {
    let h6 = h / 6.0;
    for ((((yi, &a), &b), &c), &d) in y.iter_mut().zip(k1).zip(k2).zip(k3).zip(k4) {
        *yi += h6 * (a + 2.0 * (b + c) + d);
    }
}

impl<S: StateVec> Integrator<S> for Rk4<S> {
    // Inlined into the caller's sample loop: otherwise the stage buffers and the state
    // go through memory at every sample (about 2x slower for the cheap damper models).
    #[inline(always)]
    fn advance<Sys: OdeSystem<State = S>>(
        &mut self,
        sys: &Sys,
        t0: f64,
        t1: f64,
        y: &mut S,
    ) -> MrResult<()> {
        let h = (t1 - t0) / self.substeps as f64;
        for i in 0..self.substeps {
            self.step(sys, t0 + i as f64 * h, y, h);
        }
        if let Some((component, value)) = first_non_finite(y) {
            return Err(MrError::Diverged {
                t: t1,
                component,
                value,
            });
        }
        Ok(())
    }

    fn n_evals(&self) -> usize {
        self.n_evals
    }

    fn n_steps(&self) -> usize {
        self.n_evals / 4
    }
}
