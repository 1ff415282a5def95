//! `mrctl._core.SuspensionBackstepping`: backstepping 5.60 of the suspension rig with
//! the current of the inverted 4.52-4.54 (run by `SuspensionRig.simulate_controlled`).

use super::controller_pyclass;
use crate::errors::IntoPyResult;
use mr_core::suspension::SuspensionBackstepping;
use pyo3::prelude::*;

controller_pyclass!(
    /// Gains `h_1`, `h_2` (1/s), the guard `eps` on `|g|` and the upper lever's
    /// equilibrium `alpha_eq` (rad; None: the rig's own); the rig model and the current
    /// limit come from the run.
    SuspensionBacksteppingPy, "SuspensionBackstepping", SuspensionBackstepping, {
    #[new]
    #[pyo3(signature = (*, h_1, h_2, period, eps, alpha_eq))]
    fn new(
        py: Python<'_>,
        h_1: f64,
        h_2: f64,
        period: f64,
        eps: f64,
        alpha_eq: Option<f64>,
    ) -> PyResult<Self> {
        let inner = SuspensionBackstepping::new(h_1, h_2, period, eps, alpha_eq).py_err(py)?;
        Ok(Self {
            inner,
            period: Some(period),
        })
    }
});
