//! Advancing the loop's state over one step `dt`: the loop's own classic RK4 (Kutta
//! 1901, the seed's solver, 4.3.6), whose first stage is the one the outputs were
//! computed from, or any integrator of `crate::ode` ([`Settings::method`]); and the
//! one check that a step left the state finite.
//!
//! [`Settings::method`]: super::Settings::method

use super::damper_set::DamperEval;
use super::rhs::Rhs;
use crate::error::{MrError, MrResult};
use crate::ode::rk4::combine;
use crate::ode::{axpy, Dopri5, Integrator, Method, Rk4, Rosenbrock};

/// Stop the run if a component of the state `y` at time `t` is no longer finite (the
/// one per-step divergence check of the loop).
#[inline(always)]
pub(crate) fn check_finite(t: f64, y: &[f64]) -> MrResult<()> {
    if let Some(component) = y.iter().position(|v| !v.is_finite()) {
        return Err(MrError::Diverged {
            t,
            component,
            value: y[component],
        });
    }
    Ok(())
}

/// Classic RK4 stage buffers for the loop, the first stage given by
/// [`Rhs::first_stage`]; the arithmetic of [`crate::ode::Rk4`].
#[derive(Debug, Clone)]
pub(crate) struct Stages {
    pub k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    tmp: Vec<f64>,
}

impl Stages {
    pub fn new(len: usize) -> Self {
        Self {
            k1: vec![0.0; len],
            k2: vec![0.0; len],
            k3: vec![0.0; len],
            k4: vec![0.0; len],
            tmp: vec![0.0; len],
        }
    }

    /// Finish the step of size `h` from `(t, y)` whose first stage is in `k1`; `y` is
    /// overwritten with the result.
    #[inline(always)]
    pub fn finish<E: DamperEval, const N: usize, const ND: usize>(
        &mut self,
        sys: &Rhs<'_, E, N, ND>,
        t: f64,
        y: &mut [f64],
        h: f64,
    ) {
        let len = sys.len(y.len());
        let y = &mut y[..len];
        let (k1, k2) = (&self.k1[..len], &mut self.k2[..len]);
        let (k3, k4, tmp) = (
            &mut self.k3[..len],
            &mut self.k4[..len],
            &mut self.tmp[..len],
        );
        let h2 = 0.5 * h;
        let (ag_half, ag_end) = (sys.ground.at(t + h2), sys.ground.at(t + h));
        axpy(tmp, y, h2, k1);
        sys.stage(ag_half, tmp, k2);
        axpy(tmp, y, h2, k2);
        sys.stage(ag_half, tmp, k3);
        axpy(tmp, y, h, k3);
        sys.stage(ag_end, tmp, k4);
        combine(y, h, k1, k2, k3, k4);
    }

    /// [`Stages::finish`] of the loop compiled for its sizes (`L` state components,
    /// [`Rhs::stage_fixed`]): the stages and the intermediate state on the stack, the
    /// same arithmetic.
    #[inline(always)]
    pub fn finish_fixed<E: DamperEval, const N: usize, const ND: usize, const L: usize>(
        &mut self,
        sys: &Rhs<'_, E, N, ND>,
        t: f64,
        y: &mut [f64],
        h: f64,
    ) {
        let y: &mut [f64; L] = (&mut y[..L]).try_into().expect("the state's length");
        let k1: &[f64; L] = self.k1[..L].try_into().expect("the stage's length");
        let (mut k2, mut k3, mut k4, mut tmp) = ([0.0; L], [0.0; L], [0.0; L], [0.0; L]);
        let (mut fp, mut f) = ([0.0; ND], [0.0; ND]);
        let h2 = 0.5 * h;
        let (ag_half, ag_end) = (sys.ground.at(t + h2), sys.ground.at(t + h));
        axpy(&mut tmp, y, h2, k1);
        sys.stage_fixed(ag_half, &tmp, &mut k2, &mut fp, &mut f);
        axpy(&mut tmp, y, h2, &k2);
        sys.stage_fixed(ag_half, &tmp, &mut k3, &mut fp, &mut f);
        axpy(&mut tmp, y, h, &k3);
        sys.stage_fixed(ag_end, &tmp, &mut k4, &mut fp, &mut f);
        combine(y, h, k1, &k2, &k3, &k4);
    }
}

/// An integrator of `crate::ode` for [`super::Settings::method`].
#[derive(Debug, Clone)]
pub(crate) enum General {
    Rk4(Rk4<Vec<f64>>),
    Dopri5(Dopri5<Vec<f64>>),
    Rosenbrock(Rosenbrock<Vec<f64>>),
}

impl General {
    pub fn new(method: &Method, y: &Vec<f64>) -> MrResult<Self> {
        method.validate()?;
        Ok(match *method {
            Method::Rk4 { substeps } => General::Rk4(Rk4::new(y, substeps)),
            Method::Dopri5 { rtol, atol, h_max } => {
                General::Dopri5(Dopri5::new(y, rtol, atol, h_max)?)
            }
            Method::Rosenbrock { rtol, atol, h_max } => {
                General::Rosenbrock(Rosenbrock::adaptive(y, rtol, atol, h_max)?)
            }
            Method::RosenbrockFixed { substeps } => {
                General::Rosenbrock(Rosenbrock::fixed(y, substeps)?)
            }
        })
    }

    /// Advance `y` from `t` to `t + h`.
    pub fn step<E: DamperEval, const N: usize, const ND: usize>(
        &mut self,
        sys: &Rhs<'_, E, N, ND>,
        t: f64,
        y: &mut Vec<f64>,
        h: f64,
    ) -> MrResult<()> {
        match self {
            General::Rk4(i) => i.advance(sys, t, t + h, y),
            General::Dopri5(i) => i.advance(sys, t, t + h, y),
            General::Rosenbrock(i) => i.advance(sys, t, t + h, y),
        }
    }
}
