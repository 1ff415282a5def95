//! The one place where core errors become Python exceptions. Each `MrError` variant
//! maps to a class of `mrctl.exceptions` (all subclass `ValueError` or
//! `RuntimeError`), with the offending argument and values as attributes.

use mr_core::MrError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Build the Python exception of `mrctl.exceptions` named `class` with `message`
/// and keyword attributes `attrs`.
fn raise(py: Python<'_>, class: &str, message: String, attrs: &[(&str, Py<PyAny>)]) -> PyErr {
    let build = || -> PyResult<PyErr> {
        let module = py.import("mrctl.exceptions")?;
        let cls = module.getattr(class)?;
        let kwargs = PyDict::new(py);
        for (k, v) in attrs {
            kwargs.set_item(*k, v)?;
        }
        let exc = cls.call((message.clone(),), Some(&kwargs))?;
        Ok(PyErr::from_value(exc))
    };
    build().unwrap_or_else(|e| e)
}

/// Convert a core error to the matching `mrctl.exceptions` class.
pub fn to_py(py: Python<'_>, e: MrError) -> PyErr {
    let msg = e.to_string();
    let o = |v: f64| v.into_pyobject(py).map(|b| b.into_any().unbind());
    let s = |v: &str| v.into_pyobject(py).map(|b| b.into_any().unbind());
    let u = |v: usize| v.into_pyobject(py).map(|b| b.into_any().unbind());
    let attrs: PyResult<Vec<(&str, Py<PyAny>)>> = (|| {
        Ok(match &e {
            MrError::Parameter { name, value, .. } => {
                vec![("argument", s(name)?), ("value", o(*value)?)]
            }
            MrError::Shape {
                name,
                got,
                expected,
            } => vec![
                ("argument", s(name)?),
                ("got", u(*got)?),
                ("expected", u(*expected)?),
            ],
            MrError::NonFinite { name, index, value } => vec![
                ("argument", s(name)?),
                ("index", u(*index)?),
                ("value", o(*value)?),
            ],
            MrError::NonIncreasingTime { index, .. } => {
                vec![("argument", s("t")?), ("index", u(*index)?)]
            }
            MrError::MatrixShape {
                name,
                got,
                expected,
            } => vec![
                ("argument", s(name)?),
                ("got", got.into_pyobject(py)?.into_any().unbind()),
                ("expected", expected.into_pyobject(py)?.into_any().unbind()),
            ],
            MrError::NonUniformTime { index, .. } => {
                vec![("argument", s("t")?), ("index", u(*index)?)]
            }
            MrError::Setting { name, value, .. } => {
                vec![("argument", s(name)?), ("value", o(*value)?)]
            }
            MrError::StepSizeTooSmall { t, h } => vec![("t", o(*t)?), ("h", o(*h)?)],
            MrError::Diverged {
                t,
                component,
                value,
            } => vec![
                ("t", o(*t)?),
                ("component", u(*component)?),
                ("value", o(*value)?),
            ],
            MrError::SingularMatrix { t, h } => vec![("t", o(*t)?), ("h", o(*h)?)],
            MrError::MaxStepsReached { t, n_steps } => {
                vec![("t", o(*t)?), ("n_steps", u(*n_steps)?)]
            }
            MrError::Mismatch { law, run, .. } => vec![
                ("argument", s("controller")?),
                ("got", u(*law)?),
                ("expected", u(*run)?),
            ],
            MrError::ControllerFailed { t }
            | MrError::Stepping { t, .. }
            | MrError::Interrupted { t } => vec![("t", o(*t)?)],
            MrError::Implausible {
                t,
                component,
                value,
                ..
            } => vec![
                ("t", o(*t)?),
                ("component", u(*component)?),
                ("value", o(*value)?),
            ],
            MrError::HistoryMemory { every, .. } => {
                vec![("argument", s("decimate")?), ("value", u(*every)?)]
            }
        })
    })();
    let attrs = match attrs {
        Ok(a) => a,
        Err(err) => return err,
    };
    let class = match e {
        MrError::Parameter { .. } => "ParameterError",
        MrError::Shape { .. } => "ShapeError",
        MrError::NonFinite { .. } => "NonFiniteError",
        MrError::NonIncreasingTime { .. } | MrError::NonUniformTime { .. } => "TimeVectorError",
        MrError::MatrixShape { .. } => "ShapeError",
        MrError::Setting { .. } => "SettingError",
        MrError::Diverged { .. } | MrError::Implausible { .. } => "DivergenceError",
        MrError::HistoryMemory { .. } => "SettingError",
        MrError::Interrupted { .. } => {
            return pyo3::exceptions::PyKeyboardInterrupt::new_err(msg);
        }
        MrError::StepSizeTooSmall { .. }
        | MrError::SingularMatrix { .. }
        | MrError::MaxStepsReached { .. } => "IntegrationError",
        MrError::Mismatch { .. } => "ShapeError",
        MrError::ControllerFailed { .. } => "ControllerError",
        MrError::Stepping { .. } => "SimulationError",
    };
    raise(py, class, msg, &attrs)
}

/// Raise `mrctl.exceptions.<class>` for an error found in the bindings themselves.
pub fn binding_error(py: Python<'_>, class: &str, argument: &str, message: String) -> PyErr {
    let arg = match argument.into_pyobject(py) {
        Ok(a) => a.into_any().unbind(),
        Err(e) => return PyErr::from(e),
    };
    raise(py, class, message, &[("argument", arg)])
}

/// A `mrctl.exceptions.ControllerError` at time `t` with `message`, chained from
/// `cause` (the exception a user's controller raised).
pub fn controller_error(py: Python<'_>, message: String, t: f64, cause: PyErr) -> PyErr {
    let attrs = match t.into_pyobject(py) {
        Ok(v) => vec![("t", v.into_any().unbind())],
        Err(e) => return PyErr::from(e),
    };
    let err = raise(py, "ControllerError", message, &attrs);
    err.set_cause(py, Some(cause));
    err
}

/// The error of a run: a controller's own exception when it left one in `slot`,
/// else the core error.
pub fn run_error(
    py: Python<'_>,
    e: MrError,
    slot: Option<&crate::controllers::ErrorSlot>,
) -> PyErr {
    if let (MrError::ControllerFailed { .. }, Some(slot)) = (&e, slot) {
        if let Some(err) = slot.lock().ok().and_then(|mut s| s.take()) {
            return err;
        }
    }
    to_py(py, e)
}

/// Extension trait: `core_result.py_err(py)?`.
pub trait IntoPyResult<T> {
    fn py_err(self, py: Python<'_>) -> PyResult<T>;
}

impl<T> IntoPyResult<T> for Result<T, MrError> {
    fn py_err(self, py: Python<'_>) -> PyResult<T> {
        self.map_err(|e| to_py(py, e))
    }
}
