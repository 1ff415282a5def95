//! `mrctl._core.ExtendedBingham`.

use crate::dampers::common::{real, real_opt};
use crate::errors::IntoPyResult;
use mr_core::dampers::ExtendedBingham;
use pyo3::prelude::*;
use pyo3::types::PyDict;

damper_pyclass!(
    /// Extended Bingham damper (Gamota & Filisko 1991; seed 2.2), SI units.
    ExtendedBinghamPy, "ExtendedBingham", ExtendedBingham, {
    #[new]
    #[pyo3(signature = (*, f_ca, f_cb, c_0a, c_0b, k1, c1, k2, f_0, eta=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        #[pyo3(from_py_with = real)] f_ca: f64,
        #[pyo3(from_py_with = real)] f_cb: f64,
        #[pyo3(from_py_with = real)] c_0a: f64,
        #[pyo3(from_py_with = real)] c_0b: f64,
        #[pyo3(from_py_with = real)] k1: f64,
        #[pyo3(from_py_with = real)] c1: f64,
        #[pyo3(from_py_with = real)] k2: f64,
        #[pyo3(from_py_with = real)] f_0: f64,
        #[pyo3(from_py_with = real_opt)] eta: Option<f64>,
    ) -> PyResult<Self> {
        let inner = ExtendedBingham::new(f_ca, f_cb, c_0a, c_0b, k1, c1, k2, f_0, eta)
            .py_err(py)?;
        Ok(Self { inner })
    }

    /// The parameters as a dict of constructor keywords.
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let m = &self.inner;
        let d = PyDict::new(py);
        for (k, v) in [
            ("f_ca", m.f_ca), ("f_cb", m.f_cb), ("c_0a", m.c_0a), ("c_0b", m.c_0b),
            ("k1", m.k1), ("c1", m.c1), ("k2", m.k2), ("f_0", m.f_0),
        ] {
            d.set_item(k, v)?;
        }
        d.set_item("eta", m.eta())?;
        Ok(d)
    }
});
