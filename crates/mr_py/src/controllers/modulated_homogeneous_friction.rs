//! `mrctl._core.ModulatedHomogeneousFriction`: modulated homogeneous friction (Inaudi
//! 1997; Jansen & Dyke 2000).

use super::controller_pyclass;
use crate::convert::{matrix, ArrayLike};
use crate::errors::IntoPyResult;
use mr_core::control::ModulatedHomogeneousFriction;
use pyo3::prelude::*;

controller_pyclass!(
    /// `v_i = V_max H(g_n,i |P[D_s,i q]| - |f_i|)`: the damper rows `d_s` `(n_d, n)` and
    /// the gains `g_n` (N/m, one per damper).
    ModulatedHomogeneousFrictionPy, "ModulatedHomogeneousFriction", ModulatedHomogeneousFriction, {
    #[new]
    #[pyo3(signature = (d_s, g_n, *, period))]
    fn new(py: Python<'_>, d_s: ArrayLike<'_>, g_n: Vec<f64>, period: Option<f64>) -> PyResult<Self> {
        let (n_d, n, d) = matrix(py, "D_s", &d_s, false)?;
        if g_n.len() != n_d {
            return Err(crate::errors::binding_error(
                py,
                "ShapeError",
                "g_n",
                format!("argument `g_n` has {} values, expected {n_d} (one per damper)", g_n.len()),
            ));
        }
        let inner = ModulatedHomogeneousFriction::new(d, g_n, n, period).py_err(py)?;
        Ok(Self { inner, period })
    }

    /// Dampers commanded.
    #[getter]
    fn n_dampers(&self) -> usize {
        self.inner.peaks().len()
    }
});
