//! Typed errors of the core. Nothing reachable from user input panics: every
//! failure is one of these variants, carrying the data needed to explain it.
//! The bindings map each variant to one Python exception in `mrctl.exceptions`.

use thiserror::Error;

/// Every error the core can return.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MrError {
    /// A model parameter is out of its admissible range.
    #[error("parameter `{name}` = {}: {reason}", num(.value))]
    Parameter {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
    /// An input array has the wrong length.
    #[error("argument `{name}` has length {got}, expected {expected}")]
    Shape {
        name: &'static str,
        got: usize,
        expected: usize,
    },
    /// An input value is NaN or infinite.
    #[error("argument `{name}` is not finite at index {index} (value {value})")]
    NonFinite {
        name: &'static str,
        index: usize,
        value: f64,
    },
    /// The time vector is not strictly increasing.
    #[error(
        "argument `t` is not strictly increasing at index {index} (t[{index}] = {t1} after {t0})"
    )]
    NonIncreasingTime { index: usize, t0: f64, t1: f64 },
    /// A matrix argument has the wrong shape (rows, columns).
    #[error("argument `{name}` has shape ({}, {}), expected ({}, {})", .got.0, .got.1, .expected.0, .expected.1)]
    MatrixShape {
        name: &'static str,
        got: (usize, usize),
        expected: (usize, usize),
    },
    /// The time vector is not uniformly sampled (for discrete-time models).
    #[error("argument `t` is not uniformly sampled at index {index} (step {dt} s, expected {expected} s)")]
    NonUniformTime {
        index: usize,
        dt: f64,
        expected: f64,
    },
    /// An integrator setting is invalid (non-positive step, tolerance, ...).
    #[error("integrator setting `{name}` = {}: {reason}", num(.value))]
    Setting {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
    /// The adaptive step size fell below what floating point can resolve.
    #[error("step size too small ({h:e} s) at t = {t} s")]
    StepSizeTooSmall { t: f64, h: f64 },
    /// An integration produced a non-finite state: the simulation diverged.
    #[error("simulation diverged at t = {t} s: state component {component} = {value}")]
    Diverged {
        t: f64,
        component: usize,
        value: f64,
    },
    /// A linear system inside an implicit method was singular.
    #[error("singular iteration matrix at t = {t} s (step {h:e} s)")]
    SingularMatrix { t: f64, h: f64 },
    /// The adaptive integrator hit its step budget.
    #[error("maximum number of steps ({n_steps}) reached at t = {t} s")]
    MaxStepsReached { t: f64, n_steps: usize },
    /// A controller's design does not fit the run it is bound to.
    #[error("controller `{name}` is designed for {law} {what}, the run has {run}")]
    Mismatch {
        name: &'static str,
        what: &'static str,
        law: usize,
        run: usize,
    },
    /// A controller outside the core (a user's callback) failed at a sample; the
    /// caller holds its own error.
    #[error("the controller failed at t = {t} s")]
    ControllerFailed { t: f64 },
    /// A caller-driven loop was stepped past what it can do (the end of its record).
    #[error("cannot step: {reason} (at t = {t} s)")]
    Stepping { t: f64, reason: &'static str },
    /// A run was asked to stop from outside (Ctrl-C) and stopped at `t`.
    #[error("interrupted at t = {t} s")]
    Interrupted { t: f64 },
    /// The structure's energy passed the physical plausibility bound: a numerical
    /// blow-up caught while the state is still finite.
    #[error(
        "simulation diverged at t = {t} s: the structure's energy {energy:.3e} J exceeds the \
         plausibility bound {bound:.3e} J ({factor}^2 x what the ground motion and device \
         forces up to the structure's weight can give); largest state component {component} \
         = {value:.3e} (a smaller dt, another method, or the setting `plausibility` = None \
         to disable the bound)"
    )]
    Implausible {
        t: f64,
        energy: f64,
        bound: f64,
        factor: f64,
        component: usize,
        value: f64,
    },
    /// The histories a run would keep do not fit in memory.
    #[error(
        "the histories of {rows} kept steps need {bytes:.3e} bytes, more than the \
         {available:.3e} bytes of memory available: keep every {every}-th step \
         (decimate = {every}) or indices only (decimate = 0)"
    )]
    HistoryMemory {
        rows: usize,
        bytes: f64,
        available: f64,
        every: usize,
    },
}

/// A value as a person writes it: `0.0005`, `2.5`, `1e-300`, `1e300` (Rust's `{}`
/// prints every digit of 1e-300).
struct Num(f64);

/// [`Num`] of a field, for the messages above.
fn num(v: &f64) -> Num {
    Num(*v)
}

impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let a = self.0.abs();
        if self.0 == 0.0 || !self.0.is_finite() || (1e-4..1e15).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

/// Result alias of the core.
pub type MrResult<T> = Result<T, MrError>;

/// Check that a parameter is finite.
pub fn finite(name: &'static str, value: f64) -> MrResult<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(MrError::Parameter {
            name,
            value,
            reason: "must be finite",
        })
    }
}

/// Check that a parameter is finite and strictly positive.
pub fn positive(name: &'static str, value: f64) -> MrResult<f64> {
    finite(name, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(MrError::Parameter {
            name,
            value,
            reason: "must be > 0",
        })
    }
}

/// Check that a parameter is finite and non-negative.
pub fn non_negative(name: &'static str, value: f64) -> MrResult<f64> {
    finite(name, value)?;
    if value >= 0.0 {
        Ok(value)
    } else {
        Err(MrError::Parameter {
            name,
            value,
            reason: "must be >= 0",
        })
    }
}

/// Check that every element of an input array is finite.
pub fn all_finite(name: &'static str, values: &[f64]) -> MrResult<()> {
    // A fast path without early exit, which vectorizes; the search below names the index.
    if values.iter().fold(true, |ok, v| ok & v.is_finite()) {
        return Ok(());
    }
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(index) => Err(MrError::NonFinite {
            name,
            index,
            value: values[index],
        }),
    }
}

/// Check a row-major matrix argument: `rows * cols` values, all finite.
pub fn matrix(name: &'static str, a: &[f64], rows: usize, cols: usize) -> MrResult<()> {
    if a.len() != rows * cols {
        return Err(MrError::MatrixShape {
            name,
            got: (a.len() / cols.max(1), cols),
            expected: (rows, cols),
        });
    }
    all_finite(name, a)
}

/// Check that a time vector is finite and strictly increasing.
pub fn strictly_increasing(t: &[f64]) -> MrResult<()> {
    all_finite("t", t)?;
    let next = t.get(1..).unwrap_or_default();
    if t.iter().zip(next).fold(true, |ok, (a, b)| ok & (b > a)) {
        return Ok(());
    }
    for i in 1..t.len() {
        if t[i] <= t[i - 1] {
            return Err(MrError::NonIncreasingTime {
                index: i,
                t0: t[i - 1],
                t1: t[i],
            });
        }
    }
    Ok(())
}
