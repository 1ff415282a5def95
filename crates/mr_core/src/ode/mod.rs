//! ODE integrators, driven one step (or one interval) at a time by a caller.
//!
//! The problem is described apart from the method (as in diffsol): an [`OdeSystem`]
//! says what `dy/dt` is; an [`Integrator`] advances it. A closed-loop stepper calls
//! [`Integrator::advance`] between controller samples.

mod state;
mod system;

pub mod controller;
pub mod dopri5;
pub mod finite_diff;
pub mod linalg;
pub mod rk4;
pub mod rosenbrock;

pub use controller::PiController;
pub use dopri5::Dopri5;
pub use rk4::Rk4;
pub use rosenbrock::Rosenbrock;
pub(crate) use state::axpy;
pub use state::StateVec;
pub use system::OdeSystem;

use crate::error::MrResult;

/// Something that advances an [`OdeSystem`] from `t0` to `t1`.
pub trait Integrator<S: StateVec> {
    /// Advance `y` from `t0` to exactly `t1 > t0`, taking as many internal steps as the
    /// method needs. Adaptive methods keep their step size from one call to the next.
    fn advance<Sys: OdeSystem<State = S>>(
        &mut self,
        sys: &Sys,
        t0: f64,
        t1: f64,
        y: &mut S,
    ) -> MrResult<()>;

    /// Number of right-hand-side evaluations so far (including those of
    /// finite-difference Jacobians).
    fn n_evals(&self) -> usize;

    /// Number of accepted steps so far.
    fn n_steps(&self) -> usize;
}

/// Work counters of an integrator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Stats {
    /// Accepted steps.
    pub n_steps: usize,
    /// Rejected attempts (error too large, non-finite values, singular matrix).
    pub n_rejected: usize,
    /// Right-hand-side evaluations, finite-difference ones included.
    pub n_evals: usize,
    /// Jacobian evaluations (analytic or by finite differences).
    pub n_jac: usize,
    /// LU factorizations.
    pub n_lu: usize,
}

/// Check that a caller-driven step towards `t_end` can be taken from `t`.
pub(crate) fn check_step_end(t: f64, t_end: f64) -> MrResult<()> {
    if t_end.is_finite() && t_end > t {
        Ok(())
    } else {
        Err(crate::error::MrError::Setting {
            name: "t_end",
            value: t_end,
            reason: "must be finite and after t",
        })
    }
}

/// Most fixed steps allowed in one sample interval: a bound that keeps a mistyped
/// setting from running for hours.
pub const MAX_SUBSTEPS: usize = 1_000_000;

/// The integration method of a simulation, as a typed choice.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Method {
    /// Classic fixed-step fourth-order Runge-Kutta (the seed's choice, 5e-4 s),
    /// with `substeps` equal steps per sample interval.
    Rk4 { substeps: usize },
    /// Adaptive Dormand-Prince 5(4) with error control.
    Dopri5 { rtol: f64, atol: f64, h_max: f64 },
    /// L-stable Rosenbrock method for stiff models (e.g. Gavin's, 2.8-2.11), adaptive.
    Rosenbrock { rtol: f64, atol: f64, h_max: f64 },
    /// The same Rosenbrock method with `substeps` fixed steps per sample interval.
    RosenbrockFixed { substeps: usize },
}

impl Method {
    /// Check the settings: positive tolerances and step bounds, at least one substep.
    pub fn validate(&self) -> MrResult<()> {
        use crate::error::{positive, MrError};
        let check_sub = |n: usize| {
            if n == 0 {
                Err(MrError::Setting {
                    name: "substeps",
                    value: 0.0,
                    reason: "must be >= 1",
                })
            } else if n > MAX_SUBSTEPS {
                Err(MrError::Setting {
                    name: "substeps",
                    value: n as f64,
                    reason: "must be <= 1e6 per sample interval (resample the input instead)",
                })
            } else {
                Ok(())
            }
        };
        let check_tol = |rtol: f64, atol: f64, h_max: f64| -> MrResult<()> {
            for (name, value) in [("rtol", rtol), ("atol", atol)] {
                positive(name, value).map_err(|_| MrError::Setting {
                    name,
                    value,
                    reason: "must be finite and > 0",
                })?;
            }
            if h_max.is_nan() || h_max <= 0.0 {
                return Err(MrError::Setting {
                    name: "h_max",
                    value: h_max,
                    reason: "must be > 0 (infinity for no limit)",
                });
            }
            Ok(())
        };
        match *self {
            Method::Rk4 { substeps } | Method::RosenbrockFixed { substeps } => check_sub(substeps),
            Method::Dopri5 { rtol, atol, h_max } | Method::Rosenbrock { rtol, atol, h_max } => {
                check_tol(rtol, atol, h_max)
            }
        }
    }
}
