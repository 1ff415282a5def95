//! `mrctl._core.Passive` and `mrctl._core.Scheduled`: a constant command per damper,
//! and a command table in time.

use super::controller_pyclass;
use crate::convert::{matrix, ArrayLike, PerDamper};
use crate::errors::{binding_error, IntoPyResult};
use mr_core::closed_loop::{Passive, Scheduled};
use pyo3::prelude::*;

controller_pyclass!(
    /// A constant command `v` per damper (one value for every damper, or one each).
    PassivePy, "Passive", Passive, {
    #[new]
    #[pyo3(signature = (v, *, period))]
    fn new(py: Python<'_>, v: PerDamper, period: Option<f64>) -> PyResult<Self> {
        let inner = Passive::new(v.raw(), period).py_err(py)?;
        Ok(Self { inner, period })
    }

    /// The commands as given.
    #[getter]
    fn v(&self) -> Vec<f64> {
        self.inner.commands().to_vec()
    }
});

controller_pyclass!(
    /// Commands `v` at times `t` (s, strictly increasing), linear in between and held
    /// outside; `v` of shape `(len(t), n_d)`, or `(len(t),)` for every damper.
    ScheduledPy, "Scheduled", Scheduled, {
    #[new]
    #[pyo3(signature = (t, v, *, period))]
    fn new(py: Python<'_>, t: Vec<f64>, v: ArrayLike<'_>, period: Option<f64>) -> PyResult<Self> {
        let one_dim = v.as_array().ndim() == 1;
        let (rows, cols, values) = matrix(py, "v", &v, true)?;
        if rows != t.len() {
            return Err(binding_error(
                py,
                "ShapeError",
                "v",
                format!(
                    "argument `v` has {rows} rows, expected {} (one per time of `t`)",
                    t.len()
                ),
            ));
        }
        let inner = if one_dim {
            Scheduled::every(t, values, period)
        } else {
            Scheduled::new(t, values, cols, period)
        }
        .py_err(py)?;
        Ok(Self { inner, period })
    }
});
