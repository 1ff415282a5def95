//! `mrctl._core.MaximumEnergyDissipation`: maximum energy dissipation (Jansen & Dyke
//! 2000, after McClamroch & Gavin 1995).

use super::controller_pyclass;
use crate::convert::{matrix, ArrayLike};
use crate::errors::IntoPyResult;
use mr_core::control::MaximumEnergyDissipation;
use pyo3::prelude::*;

controller_pyclass!(
    /// `v_i = V_max H(xdot_i f_i)`, `xdot_i = D_s,i q'`: the damper rows `d_s`
    /// `(n_d, n)`.
    MaximumEnergyDissipationPy, "MaximumEnergyDissipation", MaximumEnergyDissipation, {
    #[new]
    #[pyo3(signature = (d_s, *, period))]
    fn new(py: Python<'_>, d_s: ArrayLike<'_>, period: Option<f64>) -> PyResult<Self> {
        let (n_d, n, d) = matrix(py, "D_s", &d_s, false)?;
        let inner = MaximumEnergyDissipation::new(d, n_d, n, period).py_err(py)?;
        Ok(Self { inner, period })
    }
});
