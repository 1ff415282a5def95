//! Conversions between Python arguments and core types, written once: the integrator
//! choice, array views and matrices, the per-damper broadcast, histories as arrays.

use crate::errors::binding_error;
use mr_core::ode::Method;
use numpy::ndarray::Array2;
use numpy::{AllowTypeChange, IntoPyArray, PyArrayLikeDyn, PyReadonlyArray1};
use pyo3::prelude::*;

/// An array-like converted to float64 (lists, integer arrays, ...).
pub type ArrayLike<'py> = PyArrayLikeDyn<'py, f64, AllowTypeChange>;

/// Parse an integrator name and its settings into a typed [`Method`].
pub fn method(
    py: Python<'_>,
    name: &str,
    substeps: usize,
    rtol: f64,
    atol: f64,
    h_max: f64,
) -> PyResult<Method> {
    let m = match name {
        "rk4" => Method::Rk4 { substeps },
        "dopri5" => Method::Dopri5 { rtol, atol, h_max },
        "rosenbrock" => Method::Rosenbrock { rtol, atol, h_max },
        "rosenbrock-fixed" => Method::RosenbrockFixed { substeps },
        other => {
            return Err(binding_error(
                py,
                "SettingError",
                "method",
                format!(
                    "argument `method` = {other:?}: expected one of \"rk4\", \"dopri5\", \"rosenbrock\", \"rosenbrock-fixed\""
                ),
            ))
        }
    };
    Ok(m)
}

/// A contiguous view of a 1-D float64 array, or a `ShapeError` naming it.
pub fn slice<'a>(
    py: Python<'_>,
    name: &str,
    a: &'a PyReadonlyArray1<'_, f64>,
) -> PyResult<&'a [f64]> {
    a.as_slice().map_err(|_| {
        binding_error(
            py,
            "ShapeError",
            name,
            format!("argument `{name}` must be a contiguous 1-D float64 array"),
        )
    })
}

/// A float array of at most two dimensions as `(rows, cols, row-major values)`: a 1-D
/// array is one column when `column`, else one row; an empty 1-D array is `(0, 0)`.
pub fn matrix(
    py: Python<'_>,
    name: &str,
    a: &ArrayLike<'_>,
    column: bool,
) -> PyResult<(usize, usize, Vec<f64>)> {
    let v = a.as_array();
    let values: Vec<f64> = v.iter().copied().collect();
    match *v.shape() {
        [r, c] => Ok((r, c, values)),
        [0] => Ok((0, 0, values)),
        [n] if column => Ok((n, 1, values)),
        [n] => Ok((1, n, values)),
        _ => Err(binding_error(
            py,
            "ShapeError",
            name,
            format!(
                "argument `{name}` must be a 1-D or 2-D float array, got {} dimensions",
                v.ndim()
            ),
        )),
    }
}

/// [`matrix`] of the given shape `(rows, cols)`, or a `ShapeError` naming it.
pub fn sized(
    py: Python<'_>,
    name: &str,
    a: &ArrayLike<'_>,
    shape: (usize, usize),
) -> PyResult<Vec<f64>> {
    let (r, c, m) = matrix(py, name, a, false)?;
    if (r, c) != shape && !(r * c == 0 && shape.0 * shape.1 == 0) {
        return Err(binding_error(
            py,
            "ShapeError",
            name,
            format!(
                "argument `{name}` has shape ({r}, {c}), expected ({}, {})",
                shape.0, shape.1
            ),
        ));
    }
    Ok(m)
}

/// A float or one float per damper.
#[derive(FromPyObject, Debug, Clone)]
pub enum PerDamper {
    One(f64),
    Each(Vec<f64>),
}

impl PerDamper {
    /// The values for `n_d` dampers: one broadcast, or exactly `n_d`.
    pub fn values(self, py: Python<'_>, name: &str, n_d: usize) -> PyResult<Vec<f64>> {
        match self {
            PerDamper::One(v) => Ok(vec![v; n_d]),
            PerDamper::Each(v) if v.len() == n_d => Ok(v),
            PerDamper::Each(v) => Err(binding_error(
                py,
                "ShapeError",
                name,
                format!(
                    "argument `{name}` has {} values, expected {n_d} (one per damper)",
                    v.len()
                ),
            )),
        }
    }

    /// The values as given (one, or several).
    pub fn raw(self) -> Vec<f64> {
        match self {
            PerDamper::One(v) => vec![v],
            PerDamper::Each(v) => v,
        }
    }
}

/// A row-major history as a 2-D numpy array.
pub fn array2(py: Python<'_>, rows: usize, cols: usize, v: Vec<f64>) -> PyResult<Py<PyAny>> {
    let a = Array2::from_shape_vec((rows, cols), v)
        .map_err(|e| binding_error(py, "ShapeError", "result", format!("history: {e}")))?;
    Ok(a.into_pyarray(py).into_any().unbind())
}
