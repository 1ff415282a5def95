//! `mrctl._core.SlidingMode`: sliding mode control with a voltage law.

use super::controller_pyclass;
use super::voltage_law::voltage_law;
use crate::convert::{matrix, sized, ArrayLike};
use crate::errors::IntoPyResult;
use mr_core::control::SlidingMode;
use pyo3::prelude::*;

controller_pyclass!(
    /// `f_c = -G z - K sat(S z / Phi)` over `z = [q; q']` (`S`, `G` of shape
    /// `(n_d, 2 n)`, `K` `(n_d, n_d)`, `phi` one per surface), then a voltage law.
    SlidingModePy, "SlidingMode", SlidingMode, {
    #[new]
    #[pyo3(signature = (s, g, k, phi, *, law, models, eps, period))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        s: ArrayLike<'_>,
        g: ArrayLike<'_>,
        k: ArrayLike<'_>,
        phi: Vec<f64>,
        law: &str,
        models: Option<Vec<Bound<'_, PyAny>>>,
        eps: f64,
        period: Option<f64>,
    ) -> PyResult<Self> {
        let n_d = phi.len();
        let (_, c, _) = matrix(py, "S", &s, false)?;
        let n = c / 2;
        let s = sized(py, "S", &s, (n_d, 2 * n))?;
        let g = sized(py, "G", &g, (n_d, 2 * n))?;
        let k = sized(py, "K", &k, (n_d, n_d))?;
        let law = voltage_law(py, law, None, models, eps, (None, None))?;
        let inner = SlidingMode::new(s, g, k, phi, law, n, period).py_err(py)?;
        Ok(Self { inner, period })
    }
});
