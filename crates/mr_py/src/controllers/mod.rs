//! The controllers of the core as Python classes, one a file, each holding its
//! `mr_core` law built (and validated) at construction, the way `dampers/` holds the
//! damper models. The closed loop extracts a controller by its type ([`law_of`]),
//! cloning the law for each run (the run binds and resets it); no kind strings.

mod adaptive_backstepping;
mod backstepping;
mod bang_bang;
mod baseline;
mod callback;
mod linear_feedback;
mod lyapunov;
pub(crate) mod samples;
mod sliding_mode;
mod suspension_backstepping;
mod voltage_law;

pub(crate) use callback::ErrorSlot;
pub(crate) use suspension_backstepping::SuspensionBacksteppingPy;

use crate::errors::binding_error;
use mr_core::closed_loop::Controller;
use pyo3::prelude::*;

/// A law extracted for one run, and where a Python controller leaves its error.
pub(crate) struct Extracted {
    pub law: Box<dyn Controller + Send>,
    pub errors: Option<ErrorSlot>,
}

/// Define a Python controller class `$py` (Python name `$name`) around the core law
/// `$core`; `$($body)*` holds its constructor and getters. Every class gets the
/// `period` getter (s; None: every integration step).
macro_rules! controller_pyclass {
    ($(#[$meta:meta])* $py:ident, $name:literal, $core:ty, { $($body:tt)* }) => {
        $(#[$meta])*
        #[pyclass(name = $name, module = "mrctl._core", frozen)]
        pub struct $py {
            pub inner: $core,
            pub period: Option<f64>,
        }

        #[pymethods]
        impl $py {
            $($body)*

            /// The sampling period (s), or None: every integration step.
            #[getter]
            fn period(&self) -> Option<f64> {
                self.period
            }
        }
    };
}
pub(crate) use controller_pyclass;

/// The law of `obj` for one run: a `mrctl._core` controller, or an object (a
/// `mrctl.controllers` design) whose `_law` is one; `None` for no controller (`obj`
/// None, or a design whose `_law` is None: the uncontrolled structure).
pub(crate) fn law_of(py: Python<'_>, obj: &Bound<'_, PyAny>) -> PyResult<Option<Extracted>> {
    if obj.is_none() {
        return Ok(None);
    }
    if let Some(e) = direct(py, obj) {
        return Ok(Some(e));
    }
    if let Ok(inner) = obj.getattr("_law") {
        if inner.is_none() {
            return Ok(None);
        }
        if let Some(e) = direct(py, &inner) {
            return Ok(Some(e));
        }
    }
    Err(binding_error(
        py,
        "ParameterError",
        "controller",
        format!(
            "argument `controller` must be a controller of mrctl.controllers, got {}",
            obj.get_type()
                .name()
                .map(|s| s.to_string())
                .unwrap_or_default()
        ),
    ))
}

/// The law of a `mrctl._core` controller instance.
fn direct(py: Python<'_>, obj: &Bound<'_, PyAny>) -> Option<Extracted> {
    macro_rules! try_class {
        ($($py:ty),* $(,)?) => {
            $(
                if let Ok(c) = obj.cast::<$py>() {
                    return Some(Extracted {
                        law: Box::new(c.get().inner.clone()),
                        errors: None,
                    });
                }
            )*
        };
    }
    try_class!(
        baseline::PassivePy,
        baseline::ScheduledPy,
        linear_feedback::LinearFeedbackPy,
        lyapunov::LyapunovPy,
        bang_bang::BangBangPy,
        sliding_mode::SlidingModePy,
        backstepping::BacksteppingPy,
        adaptive_backstepping::AdaptiveBacksteppingPy,
        suspension_backstepping::SuspensionBacksteppingPy,
    );
    if let Ok(c) = obj.cast::<callback::CallbackPy>() {
        let (law, errors) = c.get().law(py);
        return Some(Extracted {
            law: Box::new(law),
            errors: Some(errors),
        });
    }
    None
}

/// Add every controller class and the testing aid to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<baseline::PassivePy>()?;
    m.add_class::<baseline::ScheduledPy>()?;
    m.add_class::<linear_feedback::LinearFeedbackPy>()?;
    m.add_class::<lyapunov::LyapunovPy>()?;
    m.add_class::<bang_bang::BangBangPy>()?;
    m.add_class::<sliding_mode::SlidingModePy>()?;
    m.add_class::<backstepping::BacksteppingPy>()?;
    m.add_class::<adaptive_backstepping::AdaptiveBacksteppingPy>()?;
    m.add_class::<suspension_backstepping::SuspensionBacksteppingPy>()?;
    m.add_class::<callback::CallbackPy>()?;
    m.add_function(wrap_pyfunction!(samples::controller_samples, m)?)?;
    Ok(())
}
