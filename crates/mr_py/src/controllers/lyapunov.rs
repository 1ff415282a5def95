//! `mrctl._core.Lyapunov`: Lyapunov control (Jansen & Dyke 2000).

use super::controller_pyclass;
use crate::convert::{matrix, ArrayLike};
use crate::errors::{binding_error, IntoPyResult};
use mr_core::control::Lyapunov;
use pyo3::prelude::*;

controller_pyclass!(
    /// `v_i = V_max H(-z^T P B_i f_i)` from `PB = (P B)^T`, shape `(n_d, 2 n)`.
    LyapunovPy, "Lyapunov", Lyapunov, {
    #[new]
    #[pyo3(signature = (pb, *, period))]
    fn new(py: Python<'_>, pb: ArrayLike<'_>, period: Option<f64>) -> PyResult<Self> {
        let (r, c, w) = matrix(py, "PB", &pb, false)?;
        if c % 2 != 0 || c == 0 {
            return Err(binding_error(
                py,
                "ShapeError",
                "PB",
                format!("argument `PB` has {c} columns, expected 2 n (z = [q; q'])"),
            ));
        }
        let inner = Lyapunov::new(w, r, c / 2, period).py_err(py)?;
        Ok(Self { inner, period })
    }
});
