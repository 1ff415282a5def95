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

/// Smallest relative tolerance of the adaptive methods: 100 machine epsilons
/// (2.2e-14). Below it the error test asks for more digits than a float holds and the
/// step size collapses (scipy's `solve_ivp` raises tighter requests to the same bound).
pub const MIN_RTOL: f64 = 100.0 * f64::EPSILON;

/// Check the settings of an adaptive method: `MIN_RTOL <= rtol` (finite), `atol`
/// finite and at least the smallest normal float, `h_max > 0` (may be infinite).
pub(crate) fn check_tolerances(rtol: f64, atol: f64, h_max: f64) -> MrResult<()> {
    use crate::error::MrError;
    for (name, value) in [("rtol", rtol), ("atol", atol)] {
        if !(value.is_finite() && value > 0.0) {
            return Err(MrError::Setting {
                name,
                value,
                reason: "must be finite and > 0",
            });
        }
    }
    if rtol < MIN_RTOL {
        return Err(MrError::Setting {
            name: "rtol",
            value: rtol,
            reason: "is below machine precision: must be >= 2.2e-14 (100 x the float \
                     epsilon); ask for at most ~13 significant digits",
        });
    }
    if atol < f64::MIN_POSITIVE {
        return Err(MrError::Setting {
            name: "atol",
            value: atol,
            reason: "is below the smallest normal float (2.2e-308): use a larger atol",
        });
    }
    if h_max.is_nan() || h_max <= 0.0 {
        return Err(MrError::Setting {
            name: "h_max",
            value: h_max,
            reason: "must be > 0 (infinity for no limit)",
        });
    }
    Ok(())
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
    /// Check the settings: tolerances of [`check_tolerances`], step bounds, at least one
    /// substep.
    pub fn validate(&self) -> MrResult<()> {
        use crate::error::MrError;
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
        match *self {
            Method::Rk4 { substeps } | Method::RosenbrockFixed { substeps } => check_sub(substeps),
            Method::Dopri5 { rtol, atol, h_max } | Method::Rosenbrock { rtol, atol, h_max } => {
                check_tolerances(rtol, atol, h_max)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::MrError;

    fn setting_name(e: MrError) -> &'static str {
        match e {
            MrError::Setting { name, .. } => name,
            other => panic!("expected a setting error, got {other:?}"),
        }
    }

    #[test]
    fn tolerances_below_machine_precision_are_setting_errors() {
        for m in [
            Method::Dopri5 {
                rtol: 1e-300,
                atol: 1e-300,
                h_max: f64::INFINITY,
            },
            Method::Rosenbrock {
                rtol: 1e-15,
                atol: 1e-9,
                h_max: f64::INFINITY,
            },
        ] {
            assert_eq!(setting_name(m.validate().unwrap_err()), "rtol");
        }
        let m = Method::Dopri5 {
            rtol: 1e-6,
            atol: 1e-310,
            h_max: 1.0,
        };
        assert_eq!(setting_name(m.validate().unwrap_err()), "atol");
        let ok = Method::Dopri5 {
            rtol: MIN_RTOL,
            atol: 1e-300,
            h_max: 1.0,
        };
        assert!(ok.validate().is_ok());
        let y = vec![0.0; 2];
        assert_eq!(
            setting_name(Dopri5::new(&y, 1e-300, 1e-300, 1.0).err().unwrap()),
            "rtol"
        );
        assert_eq!(
            setting_name(Rosenbrock::adaptive(&y, 1e-300, 1e-300, 1.0).err().unwrap()),
            "rtol"
        );
    }
}
