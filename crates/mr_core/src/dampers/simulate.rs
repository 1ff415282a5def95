//! Open-loop simulation of a damper model on sampled input histories.
//!
//! Between samples the inputs `x`, `xdot`, `v` are interpolated linearly, so the ODE
//! integrated is defined exactly by the samples; RK4 with one step per sample interval
//! then evaluates its midpoint stages on that same interpolant. Every method advances
//! one sample interval at a time, so no step crosses a kink of the interpolant; the
//! Rosenbrock methods get the model's analytic Jacobian and input derivative (times
//! the constant input rate of the interval) when it provides them.

use super::{DamperInput, DamperModel};
use crate::error::{all_finite, strictly_increasing, MrError, MrResult};
use crate::ode::{Dopri5, Integrator, Method, OdeSystem, Rk4, Rosenbrock, StateVec};

/// A damper model driven by inputs interpolated linearly on one sample interval.
pub(crate) struct Interval<'a, M: DamperModel> {
    pub model: &'a M,
    pub t0: f64,
    pub inv_h: f64,
    pub u0: DamperInput,
    pub u1: DamperInput,
}

impl<M: DamperModel> OdeSystem for Interval<'_, M> {
    type State = M::State;

    #[inline(always)]
    fn rhs(&self, t: f64, y: &M::State, dy: &mut M::State) {
        let u = DamperInput::lerp(&self.u0, &self.u1, (t - self.t0) * self.inv_h);
        self.model.derivative(y, &u, dy);
    }

    fn jacobian(&self, t: f64, y: &M::State, jac: &mut [f64]) -> bool {
        let u = DamperInput::lerp(&self.u0, &self.u1, (t - self.t0) * self.inv_h);
        self.model.jacobian(y, &u, jac)
    }

    fn time_derivative(&self, t: f64, y: &M::State, dfdt: &mut M::State) -> bool {
        let u = DamperInput::lerp(&self.u0, &self.u1, (t - self.t0) * self.inv_h);
        let du = DamperInput {
            x: (self.u1.x - self.u0.x) * self.inv_h,
            xdot: (self.u1.xdot - self.u0.xdot) * self.inv_h,
            v: (self.u1.v - self.u0.v) * self.inv_h,
        };
        self.model.input_derivative(y, &u, &du, dfdt)
    }
}

/// Result of [`simulate`].
#[derive(Debug, Clone, PartialEq)]
pub struct Simulation {
    /// Force at each sample (N).
    pub force: Vec<f64>,
    /// States at each sample, row-major `(n_samples, n_states)`; empty unless kept.
    pub states: Vec<f64>,
    /// Number of state components.
    pub n_states: usize,
    /// Right-hand-side evaluations used (finite-difference ones included).
    pub n_evals: usize,
    /// Accepted integration steps.
    pub n_steps: usize,
}

/// Validate sampled input histories: equal lengths (at least one sample), finite
/// values, strictly increasing time.
pub fn validate_histories(t: &[f64], x: &[f64], xdot: &[f64], v: &[f64]) -> MrResult<()> {
    if t.is_empty() {
        return Err(MrError::Shape {
            name: "t",
            got: 0,
            expected: 1,
        });
    }
    for (name, a) in [("x", x), ("xdot", xdot), ("v", v)] {
        if a.len() != t.len() {
            return Err(MrError::Shape {
                name,
                got: a.len(),
                expected: t.len(),
            });
        }
        all_finite(name, a)?;
    }
    strictly_increasing(t)
}

/// Simulate `model` on the histories `t, x, xdot, v` (SI units) with `method`,
/// starting from `state0` (or the model's rest state). Returns the force at every
/// sample and, if `keep_states`, the state history.
#[allow(clippy::too_many_arguments)]
pub fn simulate<M: DamperModel>(
    model: &M,
    t: &[f64],
    x: &[f64],
    xdot: &[f64],
    v: &[f64],
    method: Method,
    state0: Option<&[f64]>,
    keep_states: bool,
) -> MrResult<Simulation> {
    validate_histories(t, x, xdot, v)?;
    method.validate()?;
    let mut s = model.initial_state();
    if let Some(s0) = state0 {
        if s0.len() != s.len() {
            return Err(MrError::Shape {
                name: "state0",
                got: s0.len(),
                expected: s.len(),
            });
        }
        all_finite("state0", s0)?;
        s.as_mut_slice().copy_from_slice(s0);
    }
    match method {
        Method::Rk4 { substeps } => {
            let integ = Rk4::new(&s, substeps);
            run(model, t, x, xdot, v, s, integ, keep_states)
        }
        Method::Dopri5 { rtol, atol, h_max } => {
            let integ = Dopri5::new(&s, rtol, atol, h_max)?;
            run(model, t, x, xdot, v, s, integ, keep_states)
        }
        Method::Rosenbrock { rtol, atol, h_max } => {
            let integ = Rosenbrock::adaptive(&s, rtol, atol, h_max)?;
            run(model, t, x, xdot, v, s, integ, keep_states)
        }
        Method::RosenbrockFixed { substeps } => {
            let integ = Rosenbrock::fixed(&s, substeps)?;
            run(model, t, x, xdot, v, s, integ, keep_states)
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn run<M: DamperModel, I: Integrator<M::State>>(
    model: &M,
    t: &[f64],
    x: &[f64],
    xdot: &[f64],
    v: &[f64],
    mut s: M::State,
    mut integ: I,
    keep_states: bool,
) -> MrResult<Simulation> {
    let n = t.len();
    let ns = s.len();
    let mut force = Vec::with_capacity(n);
    let mut states = Vec::with_capacity(if keep_states { n * ns } else { 0 });
    let input = |i: usize| DamperInput {
        x: x[i],
        xdot: xdot[i],
        v: v[i],
    };
    let mut u0 = input(0);
    let f0 = model.force(&s, &u0);
    if !f0.is_finite() {
        // the first sample's inputs alone overflow the force (before any step)
        return Err(MrError::Diverged {
            t: t[0],
            component: ns,
            value: f0,
        });
    }
    force.push(f0);
    if keep_states {
        states.extend_from_slice(s.as_slice());
    }
    for i in 1..n {
        let u1 = input(i);
        let sys = Interval {
            model,
            t0: t[i - 1],
            inv_h: 1.0 / (t[i] - t[i - 1]),
            u0,
            u1,
        };
        integ.advance(&sys, t[i - 1], t[i], &mut s)?;
        let f = model.force(&s, &u1);
        if !f.is_finite() {
            return Err(MrError::Diverged {
                t: t[i],
                component: ns,
                value: f,
            });
        }
        force.push(f);
        if keep_states {
            states.extend_from_slice(s.as_slice());
        }
        u0 = u1;
    }
    Ok(Simulation {
        force,
        states,
        n_states: ns,
        n_evals: integ.n_evals(),
        n_steps: integ.n_steps(),
    })
}
