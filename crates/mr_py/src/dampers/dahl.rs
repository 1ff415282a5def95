//! `mrctl._core.Dahl`.

use crate::dampers::common::{real, real_opt};
use crate::errors::IntoPyResult;
use mr_core::dampers::Dahl;
use pyo3::prelude::*;
use pyo3::types::PyDict;

damper_pyclass!(
    /// Viscous + Dahl damper (seed 2.13-2.14; Ikhouane & Dyke 2007), SI units.
    DahlPy, "Dahl", Dahl, {
    #[new]
    #[pyo3(signature = (*, k_xa, k_xb, k_wa, k_wb, rho, sigma=1.0, eta=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        #[pyo3(from_py_with = real)] k_xa: f64,
        #[pyo3(from_py_with = real)] k_xb: f64,
        #[pyo3(from_py_with = real)] k_wa: f64,
        #[pyo3(from_py_with = real)] k_wb: f64,
        #[pyo3(from_py_with = real)] rho: f64,
        #[pyo3(from_py_with = real)] sigma: f64,
        #[pyo3(from_py_with = real_opt)] eta: Option<f64>,
    ) -> PyResult<Self> {
        let inner = Dahl::new(k_xa, k_xb, k_wa, k_wb, rho, sigma, eta).py_err(py)?;
        Ok(Self { inner })
    }

    /// The parameters as a dict of constructor keywords.
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let m = &self.inner;
        let d = PyDict::new(py);
        for (k, v) in [
            ("k_xa", m.k_xa), ("k_xb", m.k_xb), ("k_wa", m.k_wa), ("k_wb", m.k_wb),
            ("rho", m.rho), ("sigma", m.sigma),
        ] {
            d.set_item(k, v)?;
        }
        d.set_item("eta", m.eta())?;
        Ok(d)
    }

    /// Bound 1 / sigma of |w|.
    fn w_bound(&self) -> f64 {
        self.inner.w_bound()
    }
});
